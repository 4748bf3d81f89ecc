//! The linearly implicit method: `ROS34PW2` of Rang & Angermann (BIT 45, 2005), a Rosenbrock-W
//! method with 4 stages, order 3 with an embedded order-2 estimate, L-stable and stiffly accurate.
//! As a W-method it keeps its order with any matrix in place of the Jacobian, so the Jacobian
//! and the factorization of `I - gamma h J` are reused across steps and calls while the error
//! test passes. Each stage is one evaluation of f and one linear solve: no Newton iteration.
//!
//! Written in the transformed variables of Hairer & Wanner (IV.7, eq. 7.25), which need no
//! product of J with a vector: with u_i = sum_j gamma_ij k_j,
//!
//! ```text
//! (I - gamma h J) u_i = gamma h ( f(y + sum_{j<i} a_ij u_j) + sum_{j<i} (c_ij / h) u_j )
//! y_1 = y + sum_i m_i u_i,   the estimate y + sum_i mhat_i u_i
//! ```
//!
//! where A = alpha Gamma^-1, C = diag(1/gamma) - Gamma^-1, m = b Gamma^-1. Quadratures ride along
//! as states with a zero column in the Jacobian (their rows dg/dy are taken with it) and stay
//! out of the error test.

// The coefficients as Rang & Angermann publish them (17 digits), not rounded to f64's shortest form.
#![allow(clippy::excessive_precision)]

use super::linalg::{all_finite, mat_vec_add};
use super::{Integrator, OdeSystem, StepFail, StepOutcome, Tolerance, Work};

pub(crate) const STAGES: usize = 4;

/// The method's coefficients in the transformed variables.
pub(crate) struct RosTableau {
    pub gamma: f64,
    /// Stage times (row sums of alpha) and the row sums of Gamma (the time derivative's weights).
    pub alpha: [f64; STAGES],
    pub gamma_sum: [f64; STAGES],
    pub a: [[f64; STAGES]; STAGES],
    pub c: [[f64; STAGES]; STAGES],
    pub m: [f64; STAGES],
    /// m - mhat: the weights of the error estimate.
    pub e: [f64; STAGES],
    pub err_exp: f64,
}

const GAMMA: f64 = 4.3586652150845900e-1;
/// alpha_ij, Gamma_ij (below the diagonal; the diagonal is gamma), b and bhat of ROS34PW2.
const ALPHA: [[f64; STAGES]; STAGES] = [
    [0.0; 4],
    [8.7173304301691801e-1, 0.0, 0.0, 0.0],
    [8.4457060015369423e-1, -1.1299064236484185e-1, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
];
const GAMMAS: [[f64; STAGES]; STAGES] = [
    [GAMMA, 0.0, 0.0, 0.0],
    [-8.7173304301691801e-1, GAMMA, 0.0, 0.0],
    [-9.0338057013044082e-1, 5.4180672388095326e-2, GAMMA, 0.0],
    [2.4212380706095346e-1, -1.2232505839045147, 5.4526025533510214e-1, GAMMA],
];
const B: [f64; STAGES] = [2.4212380706095346e-1, -1.2232505839045147, 1.5452602553351020, GAMMA];
const BHAT: [f64; STAGES] = [3.7810903145819369e-1, -9.6042292212423178e-2, 0.5, 2.1793326075422950e-1];

/// The inverse of the lower-triangular Gamma, by forward substitution.
const fn gamma_inverse() -> [[f64; STAGES]; STAGES] {
    let mut inv = [[0.0; STAGES]; STAGES];
    let mut col = 0;
    while col < STAGES {
        let mut i = col;
        while i < STAGES {
            let mut s = if i == col { 1.0 } else { 0.0 };
            let mut k = col;
            while k < i {
                s -= GAMMAS[i][k] * inv[k][col];
                k += 1;
            }
            inv[i][col] = s / GAMMAS[i][i];
            i += 1;
        }
        col += 1;
    }
    inv
}

const fn tableau() -> RosTableau {
    let gi = gamma_inverse();
    let mut a = [[0.0; STAGES]; STAGES];
    let mut c = [[0.0; STAGES]; STAGES];
    let mut m = [0.0; STAGES];
    let mut e = [0.0; STAGES];
    let mut alpha = [0.0; STAGES];
    let mut gamma_sum = [0.0; STAGES];
    let mut i = 0;
    while i < STAGES {
        let mut j = 0;
        while j < STAGES {
            alpha[i] += ALPHA[i][j];
            gamma_sum[i] += GAMMAS[i][j];
            j += 1;
        }
        let mut j = 0;
        while j < STAGES {
            let mut s = 0.0;
            let mut k = 0;
            while k < STAGES {
                s += ALPHA[i][k] * gi[k][j];
                k += 1;
            }
            a[i][j] = s;
            c[i][j] = if i == j {
                0.0
            } else if j < i {
                -gi[i][j]
            } else {
                0.0
            };
            m[j] += B[i] * gi[i][j];
            e[j] += (B[i] - BHAT[i]) * gi[i][j];
            j += 1;
        }
        i += 1;
    }
    RosTableau { gamma: GAMMA, alpha, gamma_sum, a, c, m, e, err_exp: 1.0 / 3.0 }
}

pub(crate) const ROS34PW2: RosTableau = tableau();

impl Integrator {
    /// One ROS34PW2 step of size h from (t, y) with `w.k[..n] = f(t, y)` (and `w.g[..nq]` its
    /// quadratures' integrand); on success `w.z` holds y_{n+1} and `w.gz` the quadratures'
    /// increment. Requires `w.lin` for `gamma h`.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn try_step_rosenbrock<S: OdeSystem>(
        &mut self,
        w: &mut Work,
        tab: &RosTableau,
        sys: &S,
        t: f64,
        h: f64,
        y: &[f64],
        tol: &Tolerance,
    ) -> Result<StepOutcome, StepFail> {
        let n = self.dim;
        if !w.lin.ok {
            return Err(StepFail::Newton);
        }
        let Work { k, u, uq, z, fz, dz, ytmp: r, ftmp: ft, lin, nq, g, gz, qtmp, .. } = w;
        let nq = *nq;
        let gh = tab.gamma * h;
        let inv_h = 1.0 / h;
        // df/dt by a forward difference, unless f does not depend on t.
        let timed = !sys.autonomous();
        if timed {
            let dt = f64::EPSILON.sqrt() * t.abs().max(h);
            sys.rhs(t + dt, y, fz);
            self.stats.rhs_evals += 1;
            for c in 0..n {
                ft[c] = (fz[c] - k[c]) / dt;
            }
        }
        for i in 0..STAGES {
            // The stage's f: f(y) for the first (given), else at y + sum a_ij u_j.
            let (f, gi): (&[f64], &[f64]) = if i == 0 {
                (&k[..n], &g[..nq])
            } else {
                for c in 0..n {
                    let mut acc = y[c];
                    for j in 0..i {
                        acc += tab.a[i][j] * u[j * n + c];
                    }
                    z[c] = acc;
                }
                sys.rhs_with_quadratures(t + tab.alpha[i] * h, z, fz, gz);
                self.stats.rhs_evals += 1;
                if !all_finite(fz) {
                    return Err(StepFail::NonFinite);
                }
                (&fz[..], &gz[..])
            };
            for c in 0..n {
                let mut acc = f[c];
                for j in 0..i {
                    acc += tab.c[i][j] * inv_h * u[j * n + c];
                }
                if timed {
                    acc += tab.gamma_sum[i] * h * ft[c];
                }
                r[c] = gh * acc;
            }
            let (done, rest) = u.split_at_mut(i * n);
            let ui = &mut rest[..n];
            lin.solve(r, ui);
            if nq > 0 {
                // u_q,i = gamma h (g + G u_i + sum_j c_ij/h u_q,j): the quadratures as states
                // with a zero column of the Jacobian.
                let qi = &mut qtmp[..nq];
                qi.copy_from_slice(gi);
                mat_vec_add(&self.jac_q, ui, qi);
                for (c, qc) in qi.iter_mut().enumerate() {
                    let mut acc = *qc;
                    for j in 0..i {
                        acc += tab.c[i][j] * inv_h * uq[j * nq + c];
                    }
                    *qc = gh * acc;
                }
                uq[i * nq..(i + 1) * nq].copy_from_slice(qi);
            }
            let _ = done;
        }
        // y_1 and the error estimate, the latter filtered by (I - gamma h J)^-1 (Shampine; as for
        // the ESDIRK methods) so that stiff components the method damps do not reject steps.
        for c in 0..n {
            let (mut y1, mut e) = (y[c], 0.0);
            for i in 0..STAGES {
                y1 += tab.m[i] * u[i * n + c];
                e += tab.e[i] * u[i * n + c];
            }
            z[c] = y1;
            r[c] = e;
        }
        lin.solve(r, dz);
        let mut sum = 0.0;
        for c in 0..n {
            let sc = tol.atol[c] + tol.rtol * y[c].abs().max(z[c].abs());
            sum += (dz[c] / sc) * (dz[c] / sc);
        }
        if !all_finite(z) {
            return Err(StepFail::NonFinite);
        }
        for c in 0..nq {
            gz[c] = (0..STAGES).map(|i| tab.m[i] * uq[i * nq + c]).sum();
        }
        let err = (sum / n.max(1) as f64).sqrt();
        Ok(StepOutcome { err: if err.is_finite() { err } else { f64::INFINITY }, theta: 0.0 })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transformed_coefficients_reproduce_the_method() {
        // m Gamma = b and (m - e) Gamma = bhat; A Gamma = alpha (the definitions, back).
        for j in 0..STAGES {
            let mut b = 0.0;
            let mut bh = 0.0;
            for i in 0..STAGES {
                b += ROS34PW2.m[i] * GAMMAS[i][j];
                bh += (ROS34PW2.m[i] - ROS34PW2.e[i]) * GAMMAS[i][j];
            }
            assert!((b - B[j]).abs() < 1e-14, "b{j}");
            assert!((bh - BHAT[j]).abs() < 1e-14, "bhat{j}");
        }
        // Classical order conditions of the method (Hairer & Wanner IV.7, with beta = alpha +
        // Gamma): sum b = 1, sum b beta = 1/2 - gamma, sum b alpha^2 = 1/3, and so on to 3.
        let beta: Vec<f64> = (0..STAGES).map(|i| (0..i).map(|j| ALPHA[i][j] + GAMMAS[i][j]).sum()).collect();
        let alpha: Vec<f64> = (0..STAGES).map(|i| ALPHA[i].iter().sum()).collect();
        let sb: f64 = B.iter().sum();
        let sbb: f64 = (0..STAGES).map(|i| B[i] * beta[i]).sum();
        let sba2: f64 = (0..STAGES).map(|i| B[i] * alpha[i] * alpha[i]).sum();
        assert!((sb - 1.0).abs() < 1e-14, "{sb}");
        assert!((sbb - (0.5 - GAMMA)).abs() < 1e-14, "{sbb}");
        assert!((sba2 - 1.0 / 3.0).abs() < 1e-14, "{sba2}");
        // R(inf) = 0 (L-stable) for the stiffly accurate method: the last row of alpha + Gamma
        // is b.
        for j in 0..STAGES {
            assert!((ALPHA[3][j] + GAMMAS[3][j] - B[j]).abs() < 1e-14);
        }
    }
}
