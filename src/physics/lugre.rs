//! LuGre friction (Canudas de Wit, Olsson, Astrom, Lischinsky, IEEE TAC 40(3), 1995): the contact
//! is a brush of elastic bristles of mean deflection z, which gives presliding (spring-like)
//! displacement, the Stribeck curve and frictional lag with one state and no switching.
//!   dz/dt = v - sigma0 |v| z / g(v),   g(v) = F_c + (F_s - F_c) exp(-(v/v_s)^2)
//!   F     = sigma0 z + sigma1 dz/dt + sigma2 v
//! Written for a slide (N, m/s); the same law holds for a shaft (N m, rad/s). The bristle
//! dynamics relax with the time constant g / (sigma0 |v|): an explicit step must be well below it.

use crate::meta::math::Portable;
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LuGre {
    /// Bristle stiffness, N/m.
    pub sigma0: f64,
    /// Bristle damping, N s/m.
    pub sigma1: f64,
    /// Viscous friction, N s/m.
    pub sigma2: f64,
    /// Coulomb force, N.
    pub f_c: f64,
    /// Static (breakaway) force, N.
    pub f_s: f64,
    /// Stribeck velocity, m/s.
    pub v_s: f64,
}

impl LuGre {
    /// The Stribeck curve g(v) = F_c + (F_s - F_c) exp(-(v/v_s)^2).
    pub fn g(&self, v: f64) -> f64 {
        self.f_c + (self.f_s - self.f_c) * (-(v / self.v_s).powi(2)).exp_()
    }

    /// dz/dt = v - sigma0 |v| z / g(v).
    pub fn z_rate(&self, z: f64, v: f64) -> f64 {
        v - self.sigma0 * v.abs() * z / self.g(v)
    }

    /// Friction force F = sigma0 z + sigma1 dz/dt + sigma2 v, against the motion.
    pub fn force(&self, z: f64, v: f64) -> f64 {
        self.sigma0 * z + self.sigma1 * self.z_rate(z, v) + self.sigma2 * v
    }

    /// The bristle deflection of steady sliding, g(v) sign(v) / sigma0 (0 at rest).
    pub fn steady_state_z(&self, v: f64) -> f64 {
        if v == 0.0 {
            0.0
        } else {
            self.g(v) * v.signum() / self.sigma0
        }
    }

    /// The steady-state friction curve F_ss(v) = g(v) sign(v) + sigma2 v.
    pub fn steady_state_force(&self, v: f64) -> f64 {
        if v == 0.0 {
            0.0
        } else {
            self.g(v) * v.signum() + self.sigma2 * v
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const L: LuGre = LuGre { sigma0: 1e5, sigma1: 300.0, sigma2: 400.0, f_c: 100.0, f_s: 150.0, v_s: 0.01 };

    #[test]
    fn steady_state_law() {
        // At v = v_s: g = 100 + 50 / e, F_ss = g + 400 * 0.01.
        let g = 100.0 + 50.0 * (-1.0f64).exp_();
        assert!((L.g(0.01) - g).abs() < 1e-12);
        assert!((L.steady_state_force(0.01) - (g + 4.0)).abs() < 1e-12);
        assert!((L.steady_state_force(-0.01) + (g + 4.0)).abs() < 1e-12);
        // The steady deflection is a fixed point of dz/dt, where F is F_ss.
        for v in [-0.05, -1e-3, 2e-4, 0.01, 0.3] {
            let z = L.steady_state_z(v);
            assert!(L.z_rate(z, v).abs() < 1e-15, "{v}");
            assert!((L.force(z, v) - L.steady_state_force(v)).abs() < 1e-9, "{v}");
        }
        // Breakaway near rest, Coulomb plus viscous far above v_s.
        assert!((L.steady_state_force(1e-6) - 150.0).abs() < 1e-3);
        assert!((L.steady_state_force(0.2) - (100.0 + 80.0)).abs() < 1e-9);
    }

    #[test]
    fn explicit_integration_converges_to_the_steady_state() {
        // tau = g / (sigma0 |v|) ~ 100.9 / 2000 = 0.05 s; 1 s is 20 tau, dt = 1e-5 s << tau.
        for v in [0.02, -0.02] {
            let (mut z, dt) = (0.0, 1e-5);
            for _ in 0..100_000 {
                z += dt * L.z_rate(z, v);
            }
            let f_ss = L.steady_state_force(v);
            assert!((L.force(z, v) - f_ss).abs() / f_ss.abs() < 1e-6, "{v}: {} vs {f_ss}", L.force(z, v));
        }
    }

    #[test]
    fn presliding_is_a_spring_of_stiffness_sigma0() {
        // 1 um of slow displacement, well below g / sigma0 = 1.5 mm: z = x - sigma0 x^2 / (2 g) to
        // first order, 3.3e-4 below x; F = sigma0 z + (sigma1 + sigma2) v = 0.1 N + 7e-4 N.
        let (mut z, v, dt) = (0.0, 1e-6, 1e-3);
        for _ in 0..1000 {
            z += dt * L.z_rate(z, v);
        }
        assert!((z / 1e-6 - 1.0).abs() < 1e-3);
        assert!((L.force(z, v) - 0.1007).abs() < 1e-4);
    }
}
