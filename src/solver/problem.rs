//! The problem the integrator solves: a system dy/dt = f(t, y) with optional quadratures, and the
//! tolerance its solution must meet.

use serde::{Deserialize, Serialize};

/// A system dy/dt = f(t, y). Inputs are held constant by the caller during a call to advance.
pub trait OdeSystem {
    /// Number of states.
    fn dim(&self) -> usize;
    /// Writes f(t, y) into dydt (len dim). May produce non-finite values where the model is
    /// undefined; the solver then rejects/shrinks the step and never accepts a non-finite state.
    fn rhs(&self, t: f64, y: &[f64], dydt: &mut [f64]);
    /// Whether f does not depend on t (held inputs: within a step it does not). A linearly
    /// implicit method then needs no derivative of f in t; otherwise it takes one by differences.
    fn autonomous(&self) -> bool {
        false
    }
    /// Which rows of the Jacobian each column may have nonzero (`pattern[j]` lists the i with
    /// df_i/dy_j possibly nonzero), if the system knows: the integrator then perturbs several
    /// columns at once (a column colouring), so a Jacobian costs fewer evaluations of f.
    /// Entries outside the pattern are taken as zero.
    fn jacobian_pattern(&self) -> Option<&[Vec<usize>]> {
        None
    }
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
