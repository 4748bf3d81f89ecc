//! Why the integrator gave up: typed failures, and the error that carries the last accepted state.

use std::fmt;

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
