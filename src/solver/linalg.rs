//! The small dense linear algebra the integrator needs: the factorization of `I - gh J`
//! (equilibrated, with an explicit inverse for small systems, LU solves for larger ones),
//! matrix-vector products, norms and exact power-of-two scaling.

use nalgebra::{linalg::LU, DMatrix, Dyn};

/// Up to this many states the inverse is kept, so that a solve is one mat-vec (5x faster than
/// nalgebra's triangular solves at n = 6); above it the n^3 of an inverse per factorization costs
/// more than the solves it saves (at n = 37 a factorization with its inverse took 470k
/// instructions, most steps of a stiff hose chain refactor).
const INVERSE_UP_TO: usize = 12;

/// `M = I - gh J` factored: `M^-1 = C (R M C)^-1 R` with R, C powers of two equilibrating M.
#[derive(Clone, Debug)]
pub(crate) struct Factored {
    n: usize,
    /// The scratch of an LU solve (its scaled right-hand side, `n` values), then the equilibrated
    /// matrix, column-major (for large systems its LU factors): in one allocation, so that the
    /// solve's loops find the two in the same order in memory whatever the allocator did (their
    /// run-time overlap checks cost more with the scratch above the factors: 1.2 % of the loader
    /// lift's instructions).
    m: Vec<f64>,
    /// The row each pivot came from (LU with partial pivoting).
    piv: Vec<usize>,
    /// M^-1 itself for small systems, column-major.
    minv: Vec<f64>,
    rs: Vec<f64>,
    cs: Vec<f64>,
    lu: Option<LU<f64, Dyn, Dyn>>,
    inv: DMatrix<f64>,
    /// The factors are of the current matrix...
    pub valid: bool,
    /// ...and it was not singular.
    pub ok: bool,
}

impl Factored {
    pub fn new(n: usize) -> Self {
        let small = n <= INVERSE_UP_TO;
        Factored {
            n,
            m: vec![0.0; n * n + n],
            piv: vec![0; n],
            minv: vec![0.0; if small { n * n } else { 0 }],
            rs: vec![1.0; n],
            cs: vec![1.0; n],
            lu: None,
            inv: if small { DMatrix::zeros(n, n) } else { DMatrix::zeros(0, 0) },
            valid: false,
            ok: false,
        }
    }

    /// Factors `I - gh J` for the column-major `jac`.
    pub fn factor(&mut self, jac: &[f64], gh: f64) {
        let n = self.n;
        let ms = &mut self.m[n..];
        for (idx, (mv, jv)) in ms.iter_mut().zip(jac).enumerate() {
            let diag = if idx % (n + 1) == 0 { 1.0 } else { 0.0 };
            *mv = diag - gh * jv;
        }
        for i in 0..n {
            let mx = (0..n).map(|j| ms[j * n + i].abs()).fold(0.0, f64::max);
            self.rs[i] = pow2_recip(mx);
        }
        for j in 0..n {
            let col = &mut ms[j * n..(j + 1) * n];
            let mut mx: f64 = 0.0;
            for i in 0..n {
                col[i] *= self.rs[i];
                mx = mx.max(col[i].abs());
            }
            self.cs[j] = pow2_recip(mx);
            for v in col.iter_mut() {
                *v *= self.cs[j];
            }
        }
        self.ok = if n <= INVERSE_UP_TO { self.invert() } else { self.decompose() };
        self.valid = true;
    }

    /// The explicit inverse by nalgebra's LU (small systems: each solve is then one mat-vec).
    fn invert(&mut self) -> bool {
        let n = self.n;
        // Recycle the previous factor's storage (l_unpack keeps the buffer).
        let mut m = match self.lu.take() {
            Some(lu) => lu.l_unpack(),
            None => DMatrix::zeros(n, n),
        };
        m.as_mut_slice().copy_from_slice(&self.m[n..]);
        let lu = LU::new(m);
        let mut ok = lu.try_inverse_to(&mut self.inv);
        if ok {
            let inv = self.inv.as_slice();
            for j in 0..n {
                for i in 0..n {
                    let v = self.cs[i] * inv[j * n + i] * self.rs[j];
                    ok &= v.is_finite();
                    self.minv[j * n + i] = v;
                }
            }
        }
        self.lu = Some(lu);
        ok
    }

    /// LU with partial pivoting in place (Doolittle, column-major): L below the diagonal (unit
    /// diagonal implied), U on and above it.
    fn decompose(&mut self) -> bool {
        let n = self.n;
        let a = &mut self.m[n..];
        for k in 0..n {
            let (mut p, mut mx) = (k, a[k * n + k].abs());
            for i in k + 1..n {
                let v = a[k * n + i].abs();
                if v > mx {
                    (p, mx) = (i, v);
                }
            }
            self.piv[k] = p;
            if !(mx > 0.0 && mx.is_finite()) {
                return false;
            }
            if p != k {
                for j in 0..n {
                    a.swap(j * n + k, j * n + p);
                }
            }
            let d = 1.0 / a[k * n + k];
            for i in k + 1..n {
                a[k * n + i] *= d;
            }
            for j in k + 1..n {
                let akj = a[j * n + k];
                if akj != 0.0 {
                    let (left, right) = a.split_at_mut(j * n);
                    let lk = &left[k * n..k * n + n];
                    let cj = &mut right[..n];
                    for i in k + 1..n {
                        cj[i] -= lk[i] * akj;
                    }
                }
            }
        }
        true
    }

    /// `out = M^-1 rhs`.
    pub fn solve(&mut self, rhs: &[f64], out: &mut [f64]) {
        let n = self.n;
        if n <= INVERSE_UP_TO {
            mat_vec(&self.minv, rhs, out);
            return;
        }
        let (x, a) = self.m.split_at_mut(n);
        for i in 0..n {
            x[i] = self.rs[i] * rhs[i];
        }
        for k in 0..n {
            x.swap(k, self.piv[k]);
        }
        // L y = P b (unit diagonal), column by column.
        for k in 0..n {
            let xk = x[k];
            if xk != 0.0 {
                let col = &a[k * n..k * n + n];
                for i in k + 1..n {
                    x[i] -= col[i] * xk;
                }
            }
        }
        // U x = y.
        for k in (0..n).rev() {
            let col = &a[k * n..k * n + n];
            x[k] /= col[k];
            let xk = x[k];
            for i in 0..k {
                x[i] -= col[i] * xk;
            }
        }
        for i in 0..n {
            out[i] = self.cs[i] * x[i];
        }
    }
}

/// `out += m x` for a column-major `m` of `out.len()` rows and `x.len()` columns.
pub(crate) fn mat_vec_add(m: &[f64], x: &[f64], out: &mut [f64]) {
    let rows = out.len();
    for (col, &xj) in m[..rows * x.len()].chunks_exact(rows).zip(x) {
        for (o, &mij) in out.iter_mut().zip(col) {
            *o += mij * xj;
        }
    }
}

/// `out = m x` for a column-major square `m`.
pub(crate) fn mat_vec(m: &[f64], x: &[f64], out: &mut [f64]) {
    let n = x.len();
    out.fill(0.0);
    for (col, &xj) in m.chunks_exact(n).zip(x) {
        for (o, &mij) in out.iter_mut().zip(col) {
            *o += mij * xj;
        }
    }
}

/// The power of two nearest below `1/x` (exact scaling factor); 1 for 0 or non-finite `x`.
pub(crate) fn pow2_recip(x: f64) -> f64 {
    if !(x > 0.0 && x.is_finite()) {
        return 1.0;
    }
    let e = ((x.to_bits() >> 52) & 0x7ff) as i64 - 1023; // floor(log2 x) for normal x
    let e = e.clamp(-1000, 1000);
    f64::from_bits(((1023 - e) as u64) << 52)
}

pub(crate) fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// RMS of `v[i] * w[i]`.
pub(crate) fn wrms(v: &[f64], w: &[f64]) -> f64 {
    debug_assert_eq!(v.len(), w.len());
    let s: f64 = v.iter().zip(w).map(|(a, b)| (a * b) * (a * b)).sum();
    (s / v.len().max(1) as f64).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::meta::math::Portable;

    #[test]
    fn large_systems_solve_like_small_ones() {
        // A 20-state chain (tridiagonal, like hoses in series) with a full last row: the LU
        // path's solution satisfies M x = b to round-off.
        let n = 20;
        let mut jac = vec![0.0; n * n];
        for i in 0..n {
            jac[i * n + i] = -1e4 * (1.0 + i as f64);
            if i + 1 < n {
                jac[(i + 1) * n + i] = 3e3;
                jac[i * n + i + 1] = 2e3;
            }
            jac[i * n + n - 1] = 0.5;
        }
        let gh = 1e-3;
        let mut f = Factored::new(n);
        f.factor(&jac, gh);
        assert!(f.ok);
        let b: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).sin_()).collect();
        let mut x = vec![0.0; n];
        f.solve(&b, &mut x);
        for i in 0..n {
            let mx: f64 = (0..n).map(|j| ((i == j) as u8 as f64 - gh * jac[j * n + i]) * x[j]).sum();
            assert!((mx - b[i]).abs() < 1e-12, "row {i}: {mx} vs {}", b[i]);
        }
    }
}
