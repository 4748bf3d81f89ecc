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

mod tableau;
#[cfg(test)]
mod tests;

use nalgebra::{linalg::LU, DMatrix, Dyn};
use serde::{Deserialize, Serialize};
use std::fmt;
use tableau::{Tableau, ESDIRK32, MAX_STAGES, TRBDF2};

/// A system dy/dt = f(t, y). Inputs are held constant by the caller during a call to advance.
pub trait OdeSystem {
    /// Number of states.
    fn dim(&self) -> usize;
    /// Writes f(t, y) into dydt (len dim). May produce non-finite values where the model is
    /// undefined; the solver then rejects/shrinks the step and never accepts a non-finite state.
    fn rhs(&self, t: f64, y: &[f64], dydt: &mut [f64]);
    /// Number of quadratures: integrals `dq/dt = g(t, y)` that ride along with the states (energy
    /// counters, say) without entering the Newton iteration or the error test.
    fn quadratures(&self) -> usize {
        0
    }
    /// f(t, y) into dydt and g(t, y) into dq (len `quadratures()`): one evaluation for both.
    fn rhs_with_quadratures(&self, t: f64, y: &[f64], dydt: &mut [f64], dq: &mut [f64]) {
        debug_assert!(dq.is_empty());
        self.rhs(t, y, dydt)
    }
}

/// Error tolerance: component `i` is accurate enough when its local error is below
/// `atol[i] + rtol * |y_i|` (in the RMS sense over all components).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tolerance {
    pub rtol: f64,
    /// Per-component absolute tolerance (len dim, each > 0).
    pub atol: Vec<f64>,
}

impl Tolerance {
    /// The same absolute tolerance for every component.
    pub fn uniform(rtol: f64, atol: f64, dim: usize) -> Self {
        Tolerance { rtol, atol: vec![atol; dim] }
    }
}

/// Cumulative work counters (kept across [`Integrator::reset`]).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Stats {
    /// Accepted steps.
    pub steps: u64,
    /// Rejected step attempts (error test, Newton failure or non-finite values).
    pub rejected: u64,
    /// Calls of [`OdeSystem::rhs`], including those for Jacobians and the starting step.
    pub rhs_evals: u64,
    /// Finite-difference Jacobians.
    pub jacobians: u64,
    /// LU factorizations of `I - gamma h J`.
    pub factorizations: u64,
}

impl Stats {
    /// One line of solver work at time `t`, for the FMU's solver log category.
    pub fn summary(&self, t: f64) -> String {
        format!(
            "t = {} s: {} steps, {} rejected, {} rhs evaluations, {} Jacobians, {} LU factorizations",
            t, self.steps, self.rejected, self.rhs_evals, self.jacobians, self.factorizations
        )
    }
}

/// Which ESDIRK tableau to run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Method {
    /// Kennedy & Carpenter `ESDIRK3(2)4L[2]SA`: order 3, 3 implicit stages per step. The default:
    /// at rtol 1e-6..1e-8 it needs fewer rhs evaluations than TR-BDF2 for the same accuracy.
    #[default]
    Esdirk32,
    /// TR-BDF2 (Hosea & Shampine): order 2, 2 implicit stages per step; cheaper per step,
    /// competitive only at loose tolerances.
    TrBdf2,
}

impl Method {
    fn tableau(self) -> &'static Tableau {
        match self {
            Method::Esdirk32 => &ESDIRK32,
            Method::TrBdf2 => &TRBDF2,
        }
    }
}

/// Why [`Integrator::advance`] gave up.
#[derive(Clone, Debug, PartialEq)]
pub enum SolverFailure {
    /// The step size fell below `1e-14 * max(1, |t|)`: the model is undefined or not smooth
    /// enough to continue (e.g. it returns NaN ahead of the state).
    StepSizeTooSmall,
    /// More step attempts in one call than [`Integrator::set_max_steps`] allows.
    TooManySteps,
    /// The initial state, or f at an accepted state, is not finite: nothing to integrate from.
    NonFiniteState,
    /// Finite differences gave a non-finite Jacobian at an accepted state (f is undefined on both
    /// sides of it).
    JacobianFailure,
    /// The arguments are inconsistent (dimensions, time interval, tolerances).
    InvalidArgument(&'static str),
}

impl fmt::Display for SolverFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolverFailure::StepSizeTooSmall => write!(f, "step size too small"),
            SolverFailure::TooManySteps => write!(f, "too many steps"),
            SolverFailure::NonFiniteState => write!(f, "non-finite state or derivative"),
            SolverFailure::JacobianFailure => write!(f, "non-finite Jacobian"),
            SolverFailure::InvalidArgument(why) => write!(f, "invalid argument ({why})"),
        }
    }
}

/// A failed [`Integrator::advance`]: `y` (and the caller's state) is the last accepted state, at
/// time `t`; `h` is the step size being tried.
#[derive(Clone, Debug, PartialEq)]
pub struct SolverError {
    pub t: f64,
    pub h: f64,
    pub kind: SolverFailure,
    pub y: Vec<f64>,
}

impl fmt::Display for SolverError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "ODE solver failed: {} at t = {} with h = {:e}; state y = [", self.kind, self.t, self.h)?;
        for (i, v) in self.y.iter().enumerate() {
            if i > 0 {
                write!(f, ", ")?;
            }
            write!(f, "{v:e}")?;
        }
        write!(f, "]")
    }
}

impl std::error::Error for SolverError {}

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
    /// Last LU factorization (kept to recycle its storage).
    lu: Option<LU<f64, Dyn, Dyn>>,
    /// Inverse of the equilibrated matrix, as computed from the LU.
    inv: DMatrix<f64>,
    /// Row and column equilibration factors (powers of two, so scaling is exact).
    rs: Vec<f64>,
    cs: Vec<f64>,
    /// `(I - lu_gh * jac)^-1`, column-major.
    minv: Vec<f64>,
    /// `minv` is valid for the current serialized `jac` and `lu_gh`...
    minv_valid: bool,
    /// ...and the matrix was not singular.
    minv_ok: bool,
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
            lu: None,
            inv: DMatrix::zeros(n, n),
            rs: vec![1.0; n],
            cs: vec![1.0; n],
            minv: vec![0.0; n * n],
            minv_valid: false,
            minv_ok: false,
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

/// `out += m x` for a column-major `m` of `out.len()` rows and `x.len()` columns.
fn mat_vec_add(m: &[f64], x: &[f64], out: &mut [f64]) {
    let rows = out.len();
    for (col, &xj) in m[..rows * x.len()].chunks_exact(rows).zip(x) {
        for (o, &mij) in out.iter_mut().zip(col) {
            *o += mij * xj;
        }
    }
}

/// `out = m x` for a column-major square `m`.
fn mat_vec(m: &[f64], x: &[f64], out: &mut [f64]) {
    let n = x.len();
    out.fill(0.0);
    for (col, &xj) in m.chunks_exact(n).zip(x) {
        for (o, &mij) in out.iter_mut().zip(col) {
            *o += mij * xj;
        }
    }
}

/// The power of two nearest below `1/x` (exact scaling factor); 1 for 0 or non-finite `x`.
fn pow2_recip(x: f64) -> f64 {
    if !(x > 0.0 && x.is_finite()) {
        return 1.0;
    }
    let e = ((x.to_bits() >> 52) & 0x7ff) as i64 - 1023; // floor(log2 x) for normal x
    let e = e.clamp(-1000, 1000);
    f64::from_bits(((1023 - e) as u64) << 52)
}

fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// RMS of `v[i] * w[i]`.
fn wrms(v: &[f64], w: &[f64]) -> f64 {
    let s: f64 = v.iter().zip(w).map(|(a, b)| (a * b) * (a * b)).sum();
    (s / v.len() as f64).sqrt()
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
            w.minv_valid = false;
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
        let tab = self.method.tableau();
        let s = tab.s;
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

            if self.jac.len() != n * n || self.jac_q.len() != nq * n || self.jac_refresh {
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
            self.ensure_lu(w, tab.gamma * h_step);

            match self.try_step(w, tab, sys, t, h_step, y, tol, NEWTON_KAPPA) {
                Ok(out) if out.err <= 1.0 => {
                    // Accept: y_{n+1} is the last stage value (stiffly accurate).
                    y.copy_from_slice(&w.z);
                    // Quadratures with the same weights (stiffly accurate: b = last row of A).
                    if nq > 0 {
                        for (gj, bj) in w.g.chunks_exact(nq).zip(&tab.a[s - 1][..s]) {
                            for (qc, gc) in q.iter_mut().zip(gj) {
                                *qc += h_step * bj * gc;
                            }
                        }
                        w.g.copy_within((s - 1) * nq..s * nq, 0);
                        // An integral that overflowed (finite states, absurd parameters) is as
                        // unusable as a non-finite state.
                        if !all_finite(q) {
                            return Err(self.fail(SolverFailure::NonFiniteState, t + h_step, h_step, y));
                        }
                    }
                    t = if last { t1 } else { t + h_step };
                    self.stats.steps += 1;
                    // FSAL: the last stage derivative is f(t_{n+1}, y_{n+1}) up to the Newton
                    // tolerance, so the next step needs no evaluation for its explicit stage.
                    w.k.copy_within((s - 1) * n..s * n, 0);
                    k1_exact = false;
                    self.jac_fresh = false;
                    if out.theta > THETA_REFRESH {
                        self.jac_refresh = true;
                    }
                    h = self.propose(tab, h, h_step, out.err, rejected);
                    rejected = false;
                    if last {
                        self.h_next = h;
                        return Ok(());
                    }
                }
                Ok(out) => {
                    // Error test failed; the Jacobian is not to blame.
                    self.stats.rejected += 1;
                    rejected = true;
                    let fac = if out.err.is_finite() {
                        (SAFETY * out.err.powf(-tab.err_exp)).clamp(FAC_MIN, 0.9)
                    } else {
                        0.25
                    };
                    h = h_step * fac;
                }
                Err(StepFail::Newton) => {
                    self.stats.rejected += 1;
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
    fn propose(&mut self, tab: &Tableau, h_plan: f64, h_step: f64, err: f64, rejected: bool) -> f64 {
        let e = err.max(ERR_FLOOR);
        let mut fac = SAFETY * e.powf(-tab.err_exp);
        if self.h_acc > 0.0 {
            // Predictive controller (Gustafsson, as in RADAU5): take the smaller proposal; it
            // anticipates a growing error and so avoids rejections on stiff problems.
            let fac_g = fac * (h_step / self.h_acc) * (self.err_acc / e).powf(tab.err_exp);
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
        let h1 =
            if dm <= 1e-15 { (h0 * 1e-3).max(1e-6) } else { (0.01 / dm).powf(self.method.tableau().err_exp) };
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
        let sqrt_eps = f64::EPSILON.sqrt();
        self.jac.resize(n * n, 0.0);
        self.jac_q.resize(nq * n, 0.0);
        w.ytmp.copy_from_slice(y);
        for j in 0..n {
            let yj = y[j];
            // Scaled increment: relative to |y_j|, but not below the size at which y_j is
            // resolved by the tolerance (atol/rtol), so tiny components get sensible increments.
            let floor = if tol.rtol > 0.0 { tol.atol[j] / tol.rtol } else { tol.atol[j] };
            let mut del = sqrt_eps * yj.abs().max(floor);
            if !(del > 0.0 && del.is_finite()) {
                del = sqrt_eps;
            }
            let mut ok = false;
            for sign in [1.0, -1.0] {
                w.ytmp[j] = yj + sign * del;
                let d = w.ytmp[j] - yj; // the increment actually representable
                sys.rhs_with_quadratures(t, &w.ytmp, &mut w.ftmp, &mut w.gz);
                self.stats.rhs_evals += 1;
                if d != 0.0 && all_finite(&w.ftmp) {
                    let col = &mut self.jac[j * n..(j + 1) * n];
                    for i in 0..n {
                        col[i] = (w.ftmp[i] - w.k[i]) / d;
                    }
                    ok = all_finite(col);
                    let col_q = &mut self.jac_q[j * nq..(j + 1) * nq];
                    for i in 0..nq {
                        col_q[i] = (w.gz[i] - w.g[i]) / d;
                    }
                    ok &= all_finite(col_q);
                    if ok {
                        break;
                    }
                }
            }
            w.ytmp[j] = yj;
            if !ok {
                self.jac.clear();
                return false;
            }
        }
        self.stats.jacobians += 1;
        self.jac_fresh = true;
        self.jac_refresh = false;
        self.lu_stale = true;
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
        } else if w.minv_valid {
            return;
        }
        self.factor(w);
    }

    /// Factor the equilibrated `R (I - lu_gh J) C` with nalgebra's LU and store
    /// `C (R M C)^-1 R = M^-1`. Equilibration keeps partial pivoting meaningful for badly scaled
    /// units (pressures of 1e7 next to positions of 1e-3); the explicit inverse makes each Newton
    /// solve a mat-vec, several times faster than triangular solves at this size.
    fn factor(&self, w: &mut Work) {
        let n = self.dim;
        let gh = self.lu_gh;
        // Recycle the previous factor's storage (l_unpack keeps the buffer).
        let mut m = match w.lu.take() {
            Some(lu) => lu.l_unpack(),
            None => DMatrix::zeros(n, n),
        };
        let ms = m.as_mut_slice();
        for (idx, (mv, jv)) in ms.iter_mut().zip(&self.jac).enumerate() {
            let diag = if idx % (n + 1) == 0 { 1.0 } else { 0.0 };
            *mv = diag - gh * jv;
        }
        for i in 0..n {
            let mx = (0..n).map(|j| ms[j * n + i].abs()).fold(0.0, f64::max);
            w.rs[i] = pow2_recip(mx);
        }
        for j in 0..n {
            let col = &mut ms[j * n..(j + 1) * n];
            let mut mx: f64 = 0.0;
            for i in 0..n {
                col[i] *= w.rs[i];
                mx = mx.max(col[i].abs());
            }
            w.cs[j] = pow2_recip(mx);
            for v in col.iter_mut() {
                *v *= w.cs[j];
            }
        }
        let lu = LU::new(m);
        let mut ok = lu.try_inverse_to(&mut w.inv);
        if ok {
            let inv = w.inv.as_slice();
            for j in 0..n {
                for i in 0..n {
                    let v = w.cs[i] * inv[j * n + i] * w.rs[j];
                    ok &= v.is_finite();
                    w.minv[j * n + i] = v;
                }
            }
        }
        w.lu = Some(lu);
        w.minv_valid = true;
        w.minv_ok = ok;
    }

    /// One ESDIRK step of size h from (t, y) with `w.k[..n] = f(t, y)`; on success `w.z` holds
    /// y_{n+1} and `w.k` the stage derivatives. Requires `w.lu` for `gamma h`.
    #[allow(clippy::too_many_arguments)]
    fn try_step<S: OdeSystem>(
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
        if !w.minv_ok {
            return Err(StepFail::Newton);
        }
        let Work { k, z, psi, fz, dz, wt, ytmp: r, minv, nq, g, gz, .. } = w;
        let nq = *nq;
        for i in 0..n {
            wt[i] = 1.0 / (tol.atol[i] + tol.rtol * y[i].abs());
        }
        // Contraction estimate from earlier steps, relaxed towards 1 so that fast convergence
        // has to be re-confirmed by a second iteration every few steps.
        let mut eta = self.eta.max(f64::EPSILON).powf(0.8);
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
                mat_vec(minv, r, dz);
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
        mat_vec(minv, r, dz);
        let mut sum = 0.0;
        for c in 0..n {
            let sc = tol.atol[c] + tol.rtol * y[c].abs().max(z[c].abs());
            let q = dz[c] / sc;
            sum += q * q;
        }
        let err = (sum / n as f64).sqrt();
        Ok(StepOutcome { err: if err.is_finite() { err } else { f64::INFINITY }, theta: theta_max })
    }

    /// Test-only fixed-step integration (no error control, fresh Jacobian and tight Newton
    /// tolerance every step) to measure the order of the method itself.
    #[cfg(test)]
    fn integrate_fixed<S: OdeSystem>(
        &mut self,
        sys: &S,
        t0: f64,
        t1: f64,
        nsteps: usize,
        y: &mut [f64],
        tol: &Tolerance,
    ) {
        let n = self.dim;
        let tab = self.method.tableau();
        let mut w = self.take_work(0);
        let h = (t1 - t0) / nsteps as f64;
        for i in 0..nsteps {
            let t = t0 + i as f64 * h;
            sys.rhs(t, y, &mut w.k[..n]);
            assert!(self.compute_jacobian(&mut w, sys, t, y, tol));
            self.ensure_lu(&mut w, tab.gamma * h);
            self.eta = 1.0;
            match self.try_step(&mut w, tab, sys, t, h, y, tol, 1e-6) {
                Ok(_) => y.copy_from_slice(&w.z),
                Err(_) => panic!("Newton failed in fixed-step test path"),
            }
        }
        self.work = Some(w);
    }
}
