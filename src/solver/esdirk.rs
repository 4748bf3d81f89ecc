//! The ESDIRK methods' step: the implicit stages by simplified Newton on `I - gamma h J`, the
//! stage derivatives from the stage equations, and the embedded estimate filtered by the same
//! matrix (Shampine). The tableaux are in `tableau`.

use super::linalg::{mat_vec_add, wrms};
use super::tableau::Tableau;
use super::{Integrator, OdeSystem, StepFail, StepOutcome, Tolerance, Work, NEWTON_MAX_ITER};
use crate::meta::math::Portable;

impl Integrator {
    /// One ESDIRK step of size h from (t, y) with `w.k[..n] = f(t, y)`; on success `w.z` holds
    /// y_{n+1} and `w.k` the stage derivatives. Requires `w.lu` for `gamma h`.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn try_step<S: OdeSystem>(
        &mut self,
        w: &mut Work,
        tab: &Tableau,
        sys: &S,
        t: f64,
        h: f64,
        y: &[f64],
        tol: &Tolerance,
        kappa: f64,
    ) -> Result<StepOutcome, StepFail> {
        let n = self.dim;
        let s = tab.s;
        let gh = tab.gamma * h;
        let inv_gh = 1.0 / gh;
        if !w.lin.ok {
            return Err(StepFail::Newton);
        }
        let Work { k, z, psi, fz, dz, wt, ytmp: r, lin, nq, g, gz, .. } = w;
        let nq = *nq;
        for i in 0..n {
            wt[i] = 1.0 / (tol.atol[i] + tol.rtol * y[i].abs());
        }
        // Contraction estimate from earlier steps, relaxed towards 1 so that fast convergence
        // has to be re-confirmed by a second iteration every few steps.
        // eta^0.8, by exp2/log2 (cheaper than powf, once per step).
        let mut eta = (0.8 * self.eta.max(f64::EPSILON).log2_()).exp2_();
        let mut theta_max: f64 = 0.0;
        let mut result = Ok(());

        'stages: for i in 1..s {
            let ai = &tab.a[i];
            // psi = y + h sum_{j<i} a_ij k_j. Predictor z = psi + gh k_pred, with k_pred the
            // linear extrapolation in c of the last two stage derivatives (k_1 for stage 2).
            // Measured: 25-35% fewer Newton iterations than k_pred = k_{i-1} on Robertson and
            // Van der Pol, 9% on a 6-state actuator-like system; a quadratic gains only 1-4%.
            let ext = if i >= 2 { (tab.c[i] - tab.c[i - 1]) / (tab.c[i - 1] - tab.c[i - 2]) } else { 0.0 };
            for c in 0..n {
                let mut acc = 0.0;
                for j in 0..i {
                    acc += ai[j] * k[j * n + c];
                }
                psi[c] = y[c] + h * acc;
                let kb = k[(i - 1) * n + c];
                let k_pred = if i >= 2 { kb + (kb - k[(i - 2) * n + c]) * ext } else { kb };
                z[c] = psi[c] + gh * k_pred;
            }
            let ti = t + tab.c[i] * h;
            let mut nrm_old = 0.0;
            let mut converged = false;
            for it in 0..NEWTON_MAX_ITER {
                sys.rhs_with_quadratures(ti, z, fz, gz);
                self.stats.rhs_evals += 1;
                let mut finite = true;
                for c in 0..n {
                    let v = psi[c] + gh * fz[c] - z[c];
                    finite &= v.is_finite();
                    r[c] = v;
                }
                if !finite {
                    result = Err(StepFail::NonFinite);
                    break 'stages;
                }
                lin.solve(r, dz);
                let nrm = wrms(dz, wt);
                if !nrm.is_finite() {
                    result = Err(StepFail::Newton);
                    break 'stages;
                }
                for c in 0..n {
                    z[c] += dz[c];
                }
                if it > 0 {
                    let theta = nrm / nrm_old;
                    theta_max = theta_max.max(theta);
                    if theta >= 0.99 {
                        result = Err(StepFail::Newton);
                        break 'stages;
                    }
                    eta = theta / (1.0 - theta);
                    // Give up early if the remaining iterations cannot reach the tolerance.
                    let left = (NEWTON_MAX_ITER - 1 - it) as i32;
                    if eta * theta.powi(left) * nrm > kappa {
                        result = Err(StepFail::Newton);
                        break 'stages;
                    }
                }
                if eta * nrm <= kappa {
                    converged = true;
                    break;
                }
                nrm_old = nrm.max(f64::EPSILON);
            }
            if !converged {
                result = Err(StepFail::Newton);
                break 'stages;
            }
            // The quadratures' integrand at the stage value: g at the last iterate, carried
            // through the last Newton correction linearly (often the only iterate is the
            // predictor, too far from the stage value for g there to be accurate).
            if nq > 0 {
                let gi = &mut g[i * nq..(i + 1) * nq];
                gi.copy_from_slice(gz);
                mat_vec_add(&self.jac_q, &dz[..n], gi);
            }
            // Stage derivative from the stage equation (no extra f evaluation).
            let ki = &mut k[i * n..(i + 1) * n];
            for c in 0..n {
                ki[c] = (z[c] - psi[c]) * inv_gh;
            }
        }
        self.eta = eta;
        result?;

        // Embedded estimate h sum e_j k_j, filtered by (I - gamma h J)^-1 (Shampine; Hairer &
        // Wanner IV.8) so that it stays bounded for stiff components instead of rejecting
        // steps the L-stable solution handles well.
        for c in 0..n {
            let mut acc = 0.0;
            for j in 0..s {
                acc += tab.e[j] * k[j * n + c];
            }
            r[c] = h * acc;
        }
        lin.solve(r, dz);
        let mut sum = 0.0;
        for c in 0..n {
            let sc = tol.atol[c] + tol.rtol * y[c].abs().max(z[c].abs());
            let q = dz[c] / sc;
            sum += q * q;
        }
        let err = (sum / n.max(1) as f64).sqrt();
        Ok(StepOutcome { err: if err.is_finite() { err } else { f64::INFINITY }, theta: theta_max })
    }

    /// Test-only fixed-step integration (no error control, fresh Jacobian and tight Newton
    /// tolerance every step) to measure the order of the method itself, for every method.
    #[cfg(test)]
    pub(super) fn integrate_fixed<S: OdeSystem>(
        &mut self,
        sys: &S,
        t0: f64,
        t1: f64,
        nsteps: usize,
        y: &mut [f64],
        tol: &Tolerance,
    ) {
        let n = self.dim;
        let mut w = self.take_work(0);
        let h = (t1 - t0) / nsteps as f64;
        for i in 0..nsteps {
            let t = t0 + i as f64 * h;
            sys.rhs(t, y, &mut w.k[..n]);
            assert!(self.compute_jacobian(&mut w, sys, t, y, tol));
            self.ensure_lu(&mut w, self.method.gamma() * h);
            self.eta = 1.0;
            let step = match self.method.scheme() {
                super::Scheme::Esdirk(tab) => self.try_step(&mut w, tab, sys, t, h, y, tol, 1e-6),
                super::Scheme::Rosenbrock(tab) => self.try_step_rosenbrock(&mut w, tab, sys, t, h, y, tol),
            };
            match step {
                Ok(_) => y.copy_from_slice(&w.z),
                Err(_) => panic!("the step failed in the fixed-step test path"),
            }
        }
        self.work = Some(w);
    }
}
