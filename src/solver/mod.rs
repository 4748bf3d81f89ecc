//! Embedded stiff ODE integrator.
//!
//! A generic, deterministic integrator for small stiff systems `dy/dt = f(t, y)` that a
//! co-simulation master advances in many short communication steps. It knows nothing about the
//! model it integrates.
//!
//! # Method
//! The L-stable, stiffly accurate `ESDIRK3(2)4L[2]SA` of Kennedy & Carpenter (order 3, embedded
//! order-2 estimate, 3 implicit stages) by default; TR-BDF2 (order 2, 2 implicit stages) through
//! [`Method::TrBdf2`]. At rtol 1e-6..1e-8 ESDIRK3(2) needed fewer rhs evaluations for the same
//! accuracy on every benchmark in `tests.rs`; TR-BDF2 is only cheaper per step (~25%) when both
//! take one step per call anyway.
//!
//! * Stages: simplified Newton with `I - gamma h J`; `J` from forward differences; `J` and the
//!   factorization are reused across steps and calls while Newton converges fast, refreshed
//!   after slow convergence or a Newton failure. The matrix is equilibrated and factored by
//!   nalgebra's LU, and its inverse is kept so each Newton solve is a mat-vec (5x faster than
//!   nalgebra's triangular solves at n = 6).
//! * Stage derivatives come from the stage equations, the last one is reused as the first
//!   stage of the next step (FSAL); f is evaluated afresh at the start of every call because
//!   held inputs may have changed.
//! * Error: RMS of the embedded estimate filtered by `(I - gamma h J)^-1`, weighted by
//!   `atol_i + rtol max(|y_i|, |y_new_i|)`; predictive (Gustafsson) controller, h held when the
//!   proposed increase is below 20% so the factorization is reused.
//! * Each call is split into equal sub-steps (up to 1.1 h each), which keeps `gamma h`, hence
//!   the LU, identical across calls of equal length; the unclipped step size is remembered.
//!
//! * Quadratures (`OdeSystem::quadratures`): integrals `q' = g(t, y)` of the states, such as
//!   energy counters, are summed with the method's weights over g at the stage values, and kept
//!   out of the Newton iteration and the error test, as CVODES does with its quadratures when
//!   their error control is off: they do not change the states' steps. g comes with f from the
//!   same evaluation at the last Newton iterate, carried to the stage value through the last
//!   correction with `dg/dy` (taken with the Jacobian), so quadratures cost no extra evaluation.
//!
//! # Limits
//! f may have kinks (max/ramp functions, end stops); a *jump* in f (e.g. `signum` friction) has
//! no solution for the stage equations: the integrator still terminates, but chatters at the
//! jump with an amplitude of about the step size. Smooth such terms or handle them as events
//! (and call [`Integrator::reset`] after the event).
//!
//! # Determinism and serialization
//! The result of [`Integrator::advance`] depends only on the serialized fields of the
//! [`Integrator`] and the arguments. Work arrays and the factorization are caches skipped by
//! serde; the factorization is always that of `I - lu_gh J` for the serialized `J` and `lu_gh`,
//! so rebuilding it after deserialization gives bit-identical factors. The serializer must
//! round-trip f64 exactly: with serde_json enable its `float_roundtrip` feature (the default
//! parser may be off by one ulp).
//!
//! # Allocation
//! None in `advance` except one small vector per refactorization (nalgebra's LU allocates its
//! pivot sequence); none at all in a steady state where h does not change.

// Index loops over several parallel per-component arrays read more clearly than zipped iterators.
#![allow(clippy::needless_range_loop)]

use crate::meta::math::Portable;

mod error;
mod esdirk;
mod linalg;
mod problem;
mod rosenbrock;
mod stats;
mod tableau;
#[cfg(test)]
mod tests;

use serde::{Deserialize, Serialize};

pub use error::{SolverError, SolverFailure};
use linalg::{all_finite, wrms, Factored};
pub use problem::{OdeSystem, Tolerance};
use rosenbrock::{RosTableau, ROS34PW2};
pub use stats::Stats;
use tableau::{Tableau, ESDIRK32, MAX_STAGES, TRBDF2};

/// Which method to run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Method {
    /// Kennedy & Carpenter `ESDIRK3(2)4L[2]SA`: order 3, 3 implicit stages per step by
    /// simplified Newton. The default: on the reference plant's base cycle at rtol 1e-6 it takes
    /// 1.24 steps and 5.8 evaluations of f per millisecond, ROS34PW2 2.6 steps and 11
    /// (its embedded estimate asks for shorter steps).
    #[default]
    Esdirk32,
    /// TR-BDF2 (Hosea & Shampine): order 2, 2 implicit stages per step; cheaper per step,
    /// competitive only at loose tolerances.
    TrBdf2,
    /// Rang & Angermann's Rosenbrock-W `ROS34PW2`: order 3, 4 linearly implicit stages, one f
    /// evaluation and one linear solve each, no Newton iteration.
    Ros34Pw2,
}

/// A method's tableau.
enum Scheme {
    Esdirk(&'static Tableau),
    Rosenbrock(&'static RosTableau),
}

impl Method {
    fn scheme(self) -> Scheme {
        match self {
            Method::Esdirk32 => Scheme::Esdirk(&ESDIRK32),
            Method::TrBdf2 => Scheme::Esdirk(&TRBDF2),
            Method::Ros34Pw2 => Scheme::Rosenbrock(&ROS34PW2),
        }
    }

    fn gamma(self) -> f64 {
        match self.scheme() {
            Scheme::Esdirk(t) => t.gamma,
            Scheme::Rosenbrock(t) => t.gamma,
        }
    }

    fn err_exp(self) -> f64 {
        match self.scheme() {
            Scheme::Esdirk(t) => t.err_exp,
            Scheme::Rosenbrock(t) => t.err_exp,
        }
    }
}

// ---- tuning constants (measured on stiff linear, Robertson, Van der Pol and a piecewise-smooth
// ---- stiff actuator-like test system; see the benchmarks in tests.rs) ----

/// Safety factor of the step-size controller.
const SAFETY: f64 = 0.9;
/// Largest step shrink per rejected step.
const FAC_MIN: f64 = 0.2;
/// Largest step growth per accepted step.
const FAC_MAX: f64 = 6.0;
/// Proposed changes within [1, HOLD_HI] keep h, so the LU of `I - gamma h J` can be reused.
const HOLD_HI: f64 = 1.2;
/// The rest of a call is split into equal steps of at most this multiple of h.
const STRETCH: f64 = 1.1;
/// Smallest step relative to max(1, |t|) before giving up.
const HMIN_REL: f64 = 1e-14;
/// Reuse the factorization while `gamma h` is within this relative distance of the factored one.
const LU_REUSE_RTOL: f64 = 0.05;
/// Newton stops when the estimated remaining error is below this fraction of the tolerance.
const NEWTON_KAPPA: f64 = 0.05;
/// Newton iterations per stage before the step is retried.
const NEWTON_MAX_ITER: usize = 6;
/// A contraction rate above this in an accepted step triggers a new Jacobian for the next step.
const THETA_REFRESH: f64 = 0.25;
/// Error estimates below this carry no information (round-off), so they do not drive growth.
const ERR_FLOOR: f64 = 1e-10;
/// On a clipped step an error estimate below this is too small to justify shrinking h.
const CLIP_SHRINK_ERR: f64 = 0.2;

/// Persistent integrator state: next step size, Jacobian, reuse flags, statistics.
///
/// Everything that influences results is serialized; the `work` cache is skipped and rebuilt
/// lazily (it holds only scratch arrays and the LU of the serialized `jac` and `lu_gh`).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Integrator {
    dim: usize,
    method: Method,
    max_steps: u64,
    /// Unclipped proposed step size for the next step; 0 = unknown (starting-step algorithm).
    h_next: f64,
    /// Finite-difference Jacobian, column-major `dim x dim`; empty = none yet.
    jac: Vec<f64>,
    /// The quadratures' Jacobian `dg/dy`, column-major `nq x dim`, taken with `jac`.
    #[serde(default)]
    jac_q: Vec<f64>,
    /// `jac` was evaluated at the state of the current step attempt (no step accepted since):
    /// a Newton failure then calls for a smaller step, not for a new Jacobian.
    jac_fresh: bool,
    /// Evaluate a new Jacobian before the next step attempt.
    jac_refresh: bool,
    /// `gamma * h` of the current factorization; 0 = none.
    lu_gh: f64,
    /// `jac` changed since the factorization (refactor even if `gamma h` did not change).
    lu_stale: bool,
    /// Newton contraction estimate theta/(1-theta), carried between stages and steps so that
    /// one iteration may suffice when convergence has been fast.
    eta: f64,
    /// Last accepted step and its (floored) error, for the predictive (Gustafsson) controller.
    h_acc: f64,
    err_acc: f64,
    stats: Stats,
    #[serde(skip)]
    work: Option<Box<Work>>,
}

/// Scratch arrays and the LU cache; never carries information from one call to the next that
/// could not be recomputed bit-identically from the serialized fields.
#[derive(Clone, Debug)]
struct Work {
    n: usize,
    /// Stage derivatives, stage `j` at `k[j*n..(j+1)*n]`.
    k: Vec<f64>,
    /// Number of quadratures, their integrands at the stages (`g[j*nq..(j+1)*nq]`) and at the
    /// current Newton iterate.
    nq: usize,
    g: Vec<f64>,
    gz: Vec<f64>,
    z: Vec<f64>,
    psi: Vec<f64>,
    fz: Vec<f64>,
    dz: Vec<f64>,
    /// Inverse Newton weights `1 / (atol + rtol |y_n|)`.
    wt: Vec<f64>,
    ytmp: Vec<f64>,
    ftmp: Vec<f64>,
    /// The Rosenbrock stages' transformed increments, stage `j` at `u[j*n..(j+1)*n]`, and their
    /// quadratures' (`uq[j*nq..]`), with one stage's worth of scratch for the latter.
    u: Vec<f64>,
    uq: Vec<f64>,
    qtmp: Vec<f64>,
    /// `I - lu_gh * jac` factored (valid for the current serialized `jac` and `lu_gh`).
    lin: Factored,
}

impl Work {
    fn new(n: usize, nq: usize) -> Self {
        Work {
            n,
            k: vec![0.0; MAX_STAGES * n],
            nq,
            g: vec![0.0; MAX_STAGES * nq],
            gz: vec![0.0; nq],
            z: vec![0.0; n],
            psi: vec![0.0; n],
            fz: vec![0.0; n],
            dz: vec![0.0; n],
            wt: vec![0.0; n],
            ytmp: vec![0.0; n],
            ftmp: vec![0.0; n],
            u: vec![0.0; MAX_STAGES * n],
            uq: vec![0.0; MAX_STAGES * nq],
            qtmp: vec![0.0; nq],
            lin: Factored::new(n),
        }
    }
}

/// Why a step attempt failed before its error test.
enum StepFail {
    /// Newton diverged, converged too slowly, or the matrix is singular.
    Newton,
    /// f returned non-finite values at a stage.
    NonFinite,
}

/// Outcome of a successful step attempt (the error test is up to the caller).
struct StepOutcome {
    /// Scaled RMS error estimate (accept if <= 1).
    err: f64,
    /// Largest measured Newton contraction rate.
    theta: f64,
}

/// Groups of columns that share no row of `pattern` (greedy, in column order), when that saves
/// evaluations: None when the groups would be nearly as many as the columns.
fn colouring(pattern: &[Vec<usize>], n: usize) -> Option<Vec<Vec<usize>>> {
    if pattern.len() != n || pattern.iter().flatten().any(|&i| i >= n) {
        return None;
    }
    let mut groups: Vec<(Vec<usize>, Vec<bool>)> = Vec::new();
    for (j, rows) in pattern.iter().enumerate() {
        match groups.iter_mut().find(|(_, used)| rows.iter().all(|&i| !used[i])) {
            Some((cols, used)) => {
                cols.push(j);
                rows.iter().for_each(|&i| used[i] = true);
            }
            None => {
                let mut used = vec![false; n];
                rows.iter().for_each(|&i| used[i] = true);
                groups.push((vec![j], used));
            }
        }
    }
    (2 * groups.len() <= n).then(|| groups.into_iter().map(|(c, _)| c).collect())
}

impl Integrator {
    /// An integrator for `dim` states using the default method ([`Method::Esdirk32`]).
    pub fn new(dim: usize) -> Self {
        Self::with_method(dim, Method::default())
    }

    /// An integrator for `dim` states using `method`.
    pub fn with_method(dim: usize, method: Method) -> Self {
        Integrator {
            dim,
            method,
            max_steps: 500_000,
            h_next: 0.0,
            jac: Vec::new(),
            jac_q: Vec::new(),
            jac_fresh: false,
            jac_refresh: true,
            lu_gh: 0.0,
            lu_stale: true,
            eta: 1.0,
            h_acc: 0.0,
            err_acc: 0.0,
            stats: Stats::default(),
            work: Some(Box::new(Work::new(dim, 0))),
        }
    }

    /// Forget step size and Jacobian (start afresh, as after a discontinuity or a reset).
    /// Statistics and the step limit are kept.
    pub fn reset(&mut self) {
        self.h_next = 0.0;
        self.jac.clear();
        self.jac_q.clear();
        self.jac_fresh = false;
        self.jac_refresh = true;
        self.lu_gh = 0.0;
        self.lu_stale = true;
        self.eta = 1.0;
        self.h_acc = 0.0;
        self.err_acc = 0.0;
        if let Some(w) = self.work.as_mut() {
            w.lin.valid = false;
        }
    }

    /// Work counters accumulated since construction.
    pub fn stats(&self) -> &Stats {
        &self.stats
    }

    /// Limit on step attempts (accepted or not) per advance call, default 500_000.
    pub fn set_max_steps(&mut self, n: u64) {
        self.max_steps = n;
    }

    /// Number of states.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The method in use.
    pub fn method(&self) -> Method {
        self.method
    }

    /// The (unclipped) step size the next advance call will start with, if known.
    pub fn step_size(&self) -> Option<f64> {
        (self.h_next > 0.0).then_some(self.h_next)
    }

    /// Integrate from t0 to exactly t1 (t1 > t0), sub-stepping adaptively; y is updated in place.
    /// On failure y holds the last accepted state and the error says at which time; the step
    /// size is then forgotten so that a retry starts afresh. `t1 == t0` is a no-op.
    pub fn advance<S: OdeSystem>(
        &mut self,
        sys: &S,
        t0: f64,
        t1: f64,
        y: &mut [f64],
        tol: &Tolerance,
    ) -> Result<(), SolverError> {
        self.advance_with_quadratures(sys, t0, t1, y, &mut [], tol)
    }

    /// [`Integrator::advance`] with the system's quadratures `q` (len `sys.quadratures()`)
    /// integrated alongside; on failure q, like y, holds its value at the last accepted step.
    pub fn advance_with_quadratures<S: OdeSystem>(
        &mut self,
        sys: &S,
        t0: f64,
        t1: f64,
        y: &mut [f64],
        q: &mut [f64],
        tol: &Tolerance,
    ) -> Result<(), SolverError> {
        if let Err(why) = self.check_args(sys, t0, t1, y, tol).and_then(|()| {
            if q.len() == sys.quadratures() {
                Ok(())
            } else {
                Err("quadrature length differs from the system's")
            }
        }) {
            return Err(SolverError {
                t: t0,
                h: 0.0,
                kind: SolverFailure::InvalidArgument(why),
                y: y.to_vec(),
            });
        }
        if t1 == t0 || self.dim == 0 {
            return Ok(());
        }
        let mut work = self.take_work(q.len());
        let result = self.run(&mut work, sys, t0, t1, y, q, tol);
        self.work = Some(work);
        if result.is_err() {
            self.h_next = 0.0;
            self.jac_refresh = true;
        }
        result
    }

    fn check_args<S: OdeSystem>(
        &self,
        sys: &S,
        t0: f64,
        t1: f64,
        y: &[f64],
        tol: &Tolerance,
    ) -> Result<(), &'static str> {
        if sys.dim() != self.dim {
            return Err("system dimension differs from integrator dimension");
        }
        if y.len() != self.dim {
            return Err("state length differs from dimension");
        }
        if tol.atol.len() != self.dim {
            return Err("atol length differs from dimension");
        }
        if !(tol.rtol >= 0.0 && tol.rtol.is_finite()) {
            return Err("rtol must be finite and >= 0");
        }
        if !tol.atol.iter().all(|a| *a > 0.0 && a.is_finite()) {
            return Err("atol must be finite and > 0");
        }
        if !(t0.is_finite() && t1.is_finite()) {
            return Err("non-finite time");
        }
        if t1 < t0 {
            return Err("t1 < t0");
        }
        Ok(())
    }

    /// The work cache, rebuilt if missing (after deserialization) or of the wrong size.
    fn take_work(&mut self, nq: usize) -> Box<Work> {
        match self.work.take() {
            Some(w) if w.n == self.dim && w.nq == nq => w,
            _ => Box::new(Work::new(self.dim, nq)),
        }
    }

    fn fail(&self, kind: SolverFailure, t: f64, h: f64, y: &[f64]) -> SolverError {
        SolverError { t, h, kind, y: y.to_vec() }
    }

    #[allow(clippy::too_many_arguments)]
    fn run<S: OdeSystem>(
        &mut self,
        w: &mut Work,
        sys: &S,
        t0: f64,
        t1: f64,
        y: &mut [f64],
        q: &mut [f64],
        tol: &Tolerance,
    ) -> Result<(), SolverError> {
        let n = self.dim;
        let nq = q.len();
        let scheme = self.method.scheme();
        let (gamma, err_exp) = (self.method.gamma(), self.method.err_exp());
        if !all_finite(y) {
            return Err(self.fail(SolverFailure::NonFiniteState, t0, 0.0, y));
        }
        // f at the start is always evaluated: the caller may have changed held inputs.
        sys.rhs_with_quadratures(t0, y, &mut w.k[..n], &mut w.g[..nq]);
        self.stats.rhs_evals += 1;
        if !all_finite(&w.k[..n]) {
            return Err(self.fail(SolverFailure::NonFiniteState, t0, 0.0, y));
        }
        // k[0] is exactly f(t, y) (not the derived last stage derivative): the Jacobian's
        // finite differences need the exact value.
        let mut k1_exact = true;
        // The system may differ from the one the stored Jacobian was taken on.
        self.jac_fresh = false;

        let mut t = t0;
        let mut h = if self.h_next > 0.0 && self.h_next.is_finite() {
            self.h_next
        } else {
            self.initial_step(w, sys, t0, y, tol)
        };
        let mut attempts: u64 = 0;
        let mut rejected = false;

        loop {
            let hmin = HMIN_REL * t.abs().max(1.0);
            if h.is_nan() || h < hmin {
                return Err(self.fail(SolverFailure::StepSizeTooSmall, t, h, y));
            }
            if attempts >= self.max_steps {
                return Err(self.fail(SolverFailure::TooManySteps, t, h, y));
            }
            attempts += 1;

            // Split the rest of the interval into equal steps of about h (up to STRETCH h):
            // no sliver step at the end, and equal steps keep gamma h, hence the LU, unchanged
            // within a call and across calls of the same length. After a rejection no stretch,
            // so that the retried step is really shorter (else a stretch could undo the shrink
            // and repeat the same rejected step forever).
            let rem = t1 - t;
            let stretch = if rejected { 0.0 } else { STRETCH - 1.0 };
            let nsub = (rem / h - stretch).ceil().max(1.0);
            let (h_step, last) = if nsub <= 1.0 { (rem, true) } else { (rem / nsub, false) };

            let rosenbrock = matches!(scheme, Scheme::Rosenbrock(_));
            let jac_needed = self.jac.len() != n * n || self.jac_q.len() != nq * n || self.jac_refresh;
            // A Rosenbrock stage starts from f(y) itself: it has no last stage to carry over.
            if (jac_needed || rosenbrock) && !k1_exact {
                sys.rhs_with_quadratures(t, y, &mut w.k[..n], &mut w.g[..nq]);
                self.stats.rhs_evals += 1;
                if !all_finite(&w.k[..n]) {
                    return Err(self.fail(SolverFailure::NonFiniteState, t, h, y));
                }
                k1_exact = true;
            }
            if jac_needed {
                if !k1_exact {
                    sys.rhs_with_quadratures(t, y, &mut w.k[..n], &mut w.g[..nq]);
                    self.stats.rhs_evals += 1;
                    if !all_finite(&w.k[..n]) {
                        return Err(self.fail(SolverFailure::NonFiniteState, t, h, y));
                    }
                    k1_exact = true;
                }
                if !self.compute_jacobian(w, sys, t, y, tol) {
                    return Err(self.fail(SolverFailure::JacobianFailure, t, h, y));
                }
            }
            self.ensure_lu(w, gamma * h_step);

            let attempt = match scheme {
                Scheme::Esdirk(tab) => self.try_step(w, tab, sys, t, h_step, y, tol, NEWTON_KAPPA),
                Scheme::Rosenbrock(tab) => self.try_step_rosenbrock(w, tab, sys, t, h_step, y, tol),
            };
            match attempt {
                Ok(out) if out.err <= 1.0 => {
                    // Accept: y_{n+1} is in w.z (for ESDIRK the last stage value, stiffly accurate).
                    y.copy_from_slice(&w.z);
                    match scheme {
                        Scheme::Esdirk(tab) => {
                            let s = tab.s;
                            // Quadratures with the same weights (stiffly accurate: b = last row of A).
                            if nq > 0 {
                                for (gj, bj) in w.g.chunks_exact(nq).zip(&tab.a[s - 1][..s]) {
                                    for (qc, gc) in q.iter_mut().zip(gj) {
                                        *qc += h_step * bj * gc;
                                    }
                                }
                                w.g.copy_within((s - 1) * nq..s * nq, 0);
                            }
                            // FSAL: the last stage derivative is f(t_{n+1}, y_{n+1}) up to the
                            // Newton tolerance, so the next step needs no evaluation for its
                            // explicit stage.
                            w.k.copy_within((s - 1) * n..s * n, 0);
                        }
                        Scheme::Rosenbrock(_) => {
                            for (qc, dq) in q.iter_mut().zip(&w.gz[..nq]) {
                                *qc += dq;
                            }
                        }
                    }
                    // An integral that overflowed (finite states, absurd parameters) is as
                    // unusable as a non-finite state.
                    if !all_finite(q) {
                        return Err(self.fail(SolverFailure::NonFiniteState, t + h_step, h_step, y));
                    }
                    t = if last { t1 } else { t + h_step };
                    self.stats.steps += 1;
                    k1_exact = false;
                    self.jac_fresh = false;
                    if out.theta > THETA_REFRESH {
                        self.jac_refresh = true;
                    }
                    h = self.propose(err_exp, h, h_step, out.err, rejected);
                    rejected = false;
                    if last {
                        self.h_next = h;
                        return Ok(());
                    }
                }
                Ok(out) => {
                    self.stats.rejected += 1;
                    rejected = true;
                    if rosenbrock && !self.jac_fresh {
                        // A W-method's order holds with any matrix, but a stale one may misjudge
                        // stiff parts that changed (a valve opening): retry with a fresh one.
                        self.jac_refresh = true;
                    } else {
                        // For ESDIRK the Jacobian is not to blame (Newton converged).
                        let fac = if out.err.is_finite() {
                            (SAFETY * out.err.powf_(-err_exp)).clamp(FAC_MIN, 0.9)
                        } else {
                            0.25
                        };
                        h = h_step * fac;
                    }
                }
                Err(StepFail::Newton) => {
                    self.stats.rejected += 1;
                    self.stats.newton_failures += 1;
                    rejected = true;
                    if self.jac_fresh {
                        h = h_step * 0.5;
                    } else {
                        // A stale Jacobian is the usual culprit: retry the same step with a new one.
                        self.jac_refresh = true;
                    }
                }
                Err(StepFail::NonFinite) => {
                    self.stats.rejected += 1;
                    rejected = true;
                    h = h_step * 0.25;
                }
            }
        }
    }

    /// Next step size after an accepted step of size `h_step` (planned: `h_plan`).
    fn propose(&mut self, err_exp: f64, h_plan: f64, h_step: f64, err: f64, rejected: bool) -> f64 {
        let e = err.max(ERR_FLOOR);
        // The powers by exp2/log2, log2 e taken once (cheaper than two powf, at every step).
        let log_e = e.log2_();
        let mut fac = SAFETY * (-err_exp * log_e).exp2_();
        if self.h_acc > 0.0 {
            // Predictive controller (Gustafsson, as in RADAU5): take the smaller proposal; it
            // anticipates a growing error and so avoids rejections on stiff problems.
            let fac_g = fac * (h_step / self.h_acc) * (err_exp * (self.err_acc.log2_() - log_e)).exp2_();
            fac = fac.min(fac_g);
        }
        self.h_acc = h_step;
        self.err_acc = e.max(1e-2);
        // A step much shorter than planned (cut to reach t1) has a small error that says little
        // about the planned step: judge growth against the plan, and do not shrink unless the
        // error is substantial, so a short call does not shrink the next call's first step.
        let short = h_step < 0.5 * h_plan;
        let base = if short { h_plan } else { h_step };
        let lo = if short && err < CLIP_SHRINK_ERR { h_plan } else { FAC_MIN * base };
        let mut h_new = (h_step * fac).clamp(lo, FAC_MAX * base);
        if rejected {
            h_new = h_new.min(base);
        }
        // Small increases are not worth a new factorization (Hairer & Wanner's quot1/quot2).
        if h_new >= h_step && h_new <= HOLD_HI * h_step {
            h_new = h_step;
        }
        h_new
    }

    /// Starting step (Hairer, Norsett & Wanner, Sec. II.4): one explicit Euler probe.
    /// Expects `w.k[..n] = f(t0, y)`.
    fn initial_step<S: OdeSystem>(
        &mut self,
        w: &mut Work,
        sys: &S,
        t0: f64,
        y: &[f64],
        tol: &Tolerance,
    ) -> f64 {
        let n = self.dim;
        for i in 0..n {
            w.wt[i] = 1.0 / (tol.atol[i] + tol.rtol * y[i].abs());
        }
        let d0 = wrms(y, &w.wt);
        let d1 = wrms(&w.k[..n], &w.wt);
        let h0 = if d0 < 1e-5 || d1 < 1e-5 { 1e-6 } else { 0.01 * d0 / d1 };
        for i in 0..n {
            w.ytmp[i] = y[i] + h0 * w.k[i];
        }
        sys.rhs(t0 + h0, &w.ytmp, &mut w.ftmp);
        self.stats.rhs_evals += 1;
        for i in 0..n {
            w.dz[i] = w.ftmp[i] - w.k[i];
        }
        let d2 = wrms(&w.dz, &w.wt) / h0;
        if !d2.is_finite() {
            return h0;
        }
        let dm = d1.max(d2);
        let h1 = if dm <= 1e-15 { (h0 * 1e-3).max(1e-6) } else { (0.01 / dm).powf_(self.method.err_exp()) };
        (100.0 * h0).min(h1)
    }

    /// Finite-difference Jacobian at (t, y); expects `w.k[..n] = f(t, y)` exactly.
    /// Returns false if no finite column could be formed.
    fn compute_jacobian<S: OdeSystem>(
        &mut self,
        w: &mut Work,
        sys: &S,
        t: f64,
        y: &[f64],
        tol: &Tolerance,
    ) -> bool {
        let n = self.dim;
        let nq = w.nq;
        self.jac.clear();
        self.jac.resize(n * n, 0.0);
        self.jac_q.clear();
        self.jac_q.resize(nq * n, 0.0);
        let colours = sys.jacobian_pattern().and_then(|p| colouring(p, n));
        let ok = match (colours, sys.jacobian_pattern()) {
            (Some(groups), Some(pattern)) => self.coloured_jacobian(w, sys, t, y, tol, &groups, pattern),
            _ => (0..n).all(|j| self.coloured_jacobian(w, sys, t, y, tol, &[vec![j]], &[])),
        };
        if !ok {
            self.jac.clear();
            return false;
        }
        self.stats.jacobians += 1;
        self.jac_fresh = true;
        self.jac_refresh = false;
        self.lu_stale = true;
        true
    }

    /// Forward differences for the columns of each group at once (one evaluation of f per group);
    /// with an empty `pattern` each group is one column, taken whole. Quadrature rows are taken
    /// only for single columns (perturbed together, columns mix in them): with a colouring the
    /// quadratures' integrand is then carried to the stage values without its slope.
    #[allow(clippy::too_many_arguments)]
    fn coloured_jacobian<S: OdeSystem>(
        &mut self,
        w: &mut Work,
        sys: &S,
        t: f64,
        y: &[f64],
        tol: &Tolerance,
        groups: &[Vec<usize>],
        pattern: &[Vec<usize>],
    ) -> bool {
        let n = self.dim;
        let nq = w.nq;
        let sqrt_eps = f64::EPSILON.sqrt();
        let mut del = vec![0.0; n];
        w.ytmp.copy_from_slice(y);
        for group in groups {
            let mut ok = false;
            for sign in [1.0, -1.0] {
                for &j in group {
                    let yj = y[j];
                    // Scaled increment: relative to |y_j|, but not below the size at which y_j is
                    // resolved by the tolerance (atol/rtol), so tiny components get sensible ones.
                    let floor = if tol.rtol > 0.0 { tol.atol[j] / tol.rtol } else { tol.atol[j] };
                    let mut d = sqrt_eps * yj.abs().max(floor);
                    if !(d > 0.0 && d.is_finite()) {
                        d = sqrt_eps;
                    }
                    w.ytmp[j] = yj + sign * d;
                    del[j] = w.ytmp[j] - yj; // the increment actually representable
                }
                sys.rhs_with_quadratures(t, &w.ytmp, &mut w.ftmp, &mut w.gz);
                self.stats.rhs_evals += 1;
                if group.iter().all(|&j| del[j] != 0.0) && all_finite(&w.ftmp) {
                    ok = true;
                    for &j in group {
                        let col = &mut self.jac[j * n..(j + 1) * n];
                        if pattern.is_empty() {
                            for i in 0..n {
                                col[i] = (w.ftmp[i] - w.k[i]) / del[j];
                            }
                        } else {
                            for &i in &pattern[j] {
                                col[i] = (w.ftmp[i] - w.k[i]) / del[j];
                            }
                        }
                        ok &= all_finite(col);
                        if group.len() == 1 {
                            let col_q = &mut self.jac_q[j * nq..(j + 1) * nq];
                            for i in 0..nq {
                                col_q[i] = (w.gz[i] - w.g[i]) / del[j];
                            }
                            ok &= all_finite(col_q);
                        }
                    }
                    if ok {
                        break;
                    }
                }
            }
            for &j in group {
                w.ytmp[j] = y[j];
            }
            if !ok {
                return false;
            }
        }
        true
    }

    /// Make `w.minv` the inverse of `I - gh J`, refactoring only when `J` changed or `gh`
    /// moved more than `LU_REUSE_RTOL` away from the factored value (an approximate matrix only
    /// slows simplified Newton a little; a refactorization costs as much as several iterations).
    /// A missing cache is rebuilt for the stored `lu_gh`: identical bits, not counted.
    fn ensure_lu(&mut self, w: &mut Work, gh: f64) {
        let close = self.lu_gh > 0.0 && (gh - self.lu_gh).abs() <= LU_REUSE_RTOL * self.lu_gh;
        if self.lu_stale || !close {
            self.lu_gh = gh;
            self.lu_stale = false;
            self.stats.factorizations += 1;
        } else if w.lin.valid {
            return;
        }
        w.lin.factor(&self.jac, self.lu_gh);
    }
}
