//! What the integrator did: its work counters.

use serde::{Deserialize, Serialize};

/// Cumulative work counters (kept across [`Integrator::reset`]).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Stats {
    /// Accepted steps.
    pub steps: u64,
    /// Rejected step attempts (error test, Newton failure or non-finite values).
    pub rejected: u64,
    /// Of those, the attempts whose Newton iteration (or linear system) failed.
    #[serde(default)]
    pub newton_failures: u64,
    /// Calls of [`OdeSystem::rhs`], including those for Jacobians and the starting step.
    pub rhs_evals: u64,
    /// Finite-difference Jacobians.
    pub jacobians: u64,
    /// LU factorizations of `I - gamma h J`.
    pub factorizations: u64,
}

impl std::ops::AddAssign<&Stats> for Stats {
    /// Counter by counter: the work of several integrators over one run.
    fn add_assign(&mut self, b: &Stats) {
        self.steps += b.steps;
        self.rejected += b.rejected;
        self.newton_failures += b.newton_failures;
        self.rhs_evals += b.rhs_evals;
        self.jacobians += b.jacobians;
        self.factorizations += b.factorizations;
    }
}

impl Stats {
    /// One line of solver work at time `t`, for the FMU's solver log category.
    pub fn summary(&self, t: f64) -> String {
        format!(
            "t = {} s: {} steps, {} rejected ({} by Newton), {} rhs evaluations, {} Jacobians, {} LU factorizations",
            t, self.steps, self.rejected, self.newton_failures, self.rhs_evals, self.jacobians, self.factorizations
        )
    }
}
