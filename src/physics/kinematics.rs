//! Luffing kinematics of a crane boom: a cylinder between a pivot A on the base and a pivot B on
//! the boom, both around the boom's pivot O. It turns the boom's gravity moment and inertia into
//! the force and mass that the cylinder sees, so a rod model can carry a boom.
//! Frame: O at the origin, x horizontal, y up; the boom angle theta is measured from the
//! horizontal, positive upwards (counter-clockwise).

use crate::meta::math::Portable;
/// Standard gravity, m/s^2.
pub const G: f64 = 9.80665;

/// Where the cylinder is mounted. The included angle phi = angle(OA, OB) must stay within
/// (0, pi) over the luffing range (the cylinder on one side of O), where extending raises the boom.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoomGeometry {
    /// Base pivot A relative to O, m.
    pub base_pivot: (f64, f64),
    /// |OB|, m.
    pub rod_pivot_radius: f64,
    /// Angle of OB from the boom axis, rad (counter-clockwise).
    pub rod_pivot_angle: f64,
}

impl BoomGeometry {
    fn a(&self) -> f64 {
        self.base_pivot.0.hypot_(self.base_pivot.1)
    }

    /// phi = theta + angle of OB on the boom - angle of OA.
    pub fn included_angle(&self, theta: f64) -> f64 {
        theta + self.rod_pivot_angle - self.base_pivot.1.atan2_(self.base_pivot.0)
    }

    /// Law of cosines: L^2 = a^2 + b^2 - 2 a b cos(phi).
    pub fn cylinder_length(&self, theta: f64) -> f64 {
        let (a, b) = (self.a(), self.rod_pivot_radius);
        (a * a + b * b - 2.0 * a * b * self.included_angle(theta).cos_()).sqrt()
    }

    /// The inverse: phi = acos((a^2 + b^2 - L^2) / (2 a b)) on (0, pi), then theta. Lengths beyond
    /// the geometry's reach are clamped to the folded or stretched position.
    pub fn boom_angle(&self, length: f64) -> f64 {
        let (a, b) = (self.a(), self.rod_pivot_radius);
        let phi = ((a * a + b * b - length * length) / (2.0 * a * b)).clamp(-1.0, 1.0).acos_();
        phi - self.rod_pivot_angle + self.base_pivot.1.atan2_(self.base_pivot.0)
    }

    /// Perpendicular distance from O to the cylinder's line, r = a b sin(phi) / L (twice the area
    /// of OAB over its base AB); it is also dL/dtheta, so the cylinder's moment about O is F r.
    pub fn moment_arm(&self, theta: f64) -> f64 {
        // cylinder_length's expression, with a and phi found once.
        let (a, b, phi) = (self.a(), self.rod_pivot_radius, self.included_angle(theta));
        a * b * phi.sin_() / (a * a + b * b - 2.0 * a * b * phi.cos_()).sqrt()
    }
}

/// A mass on the boom: its centre of gravity at `radius` from O and `angle` from the boom axis,
/// with `inertia` about that centre (0 for a payload hanging rigidly from the tip).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkMass {
    pub mass: f64,
    pub radius: f64,
    pub angle: f64,
    pub inertia: f64,
}

impl LinkMass {
    /// A point mass on the boom axis, e.g. the payload at the tip.
    pub fn point(mass: f64, radius: f64) -> Self {
        Self { mass, radius, angle: 0.0, inertia: 0.0 }
    }
}

/// The boom with its masses (links and payload).
#[derive(Clone, Debug, PartialEq)]
pub struct Boom<'a> {
    pub geometry: BoomGeometry,
    pub masses: &'a [LinkMass],
}

/// What the rod sees of the boom at one cylinder length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OnRod {
    /// Boom angle, rad.
    pub theta: f64,
    /// `Boom::load_force` there, N.
    pub force: f64,
    /// `Boom::effective_mass` there, kg.
    pub mass: f64,
}

impl Boom<'_> {
    /// The boom angle at cylinder length `length`, with the load force and reflected mass there
    /// (the moment arm found once for both).
    pub fn on_rod(&self, length: f64) -> OnRod {
        let theta = self.geometry.boom_angle(length);
        let arm = self.geometry.moment_arm(theta);
        OnRod { theta, force: self.gravity_moment(theta) / arm, mass: self.inertia() / arm.powi(2) }
    }

    /// Gravity moment about O that lowers the boom: sum of m g r cos(theta + angle), N m.
    pub fn gravity_moment(&self, theta: f64) -> f64 {
        self.masses.iter().map(|m| m.mass * G * m.radius * (theta + m.angle).cos_()).sum()
    }

    /// Inertia about O: sum of J_cg + m r^2 (Steiner), kg m^2.
    pub fn inertia(&self) -> f64 {
        self.masses.iter().map(|m| m.inertia + m.mass * m.radius * m.radius).sum()
    }

    /// The rod force that holds the boom at theta, M_g / r (+ pushing), N: the load on the cylinder.
    pub fn load_force(&self, theta: f64) -> f64 {
        self.gravity_moment(theta) / self.geometry.moment_arm(theta)
    }

    /// The boom's inertia reflected to the rod, J / r^2 (the same kinetic energy at v = r w), kg.
    pub fn effective_mass(&self, theta: f64) -> f64 {
        self.inertia() / self.geometry.moment_arm(theta).powi(2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    /// A 0.3 m below O, B 0.4 m out along the boom: at theta = 0 OAB is a 3-4-5 right triangle.
    const RIGHT: BoomGeometry =
        BoomGeometry { base_pivot: (0.0, -0.3), rod_pivot_radius: 0.4, rod_pivot_angle: 0.0 };

    #[test]
    fn right_angle_geometry() {
        assert!((RIGHT.included_angle(0.0) - FRAC_PI_2).abs() < 1e-15);
        assert!((RIGHT.cylinder_length(0.0) - 0.5).abs() < 1e-15);
        // Arm = 0.3 * 0.4 / 0.5 = 0.24 m, the height of the triangle over its hypotenuse.
        assert!((RIGHT.moment_arm(0.0) - 0.24).abs() < 1e-15);
        assert!(RIGHT.boom_angle(0.5).abs() < 1e-15);
        // 100 kg payload 2 m out, horizontal: M = 100 * 9.80665 * 2 = 1961.33 N m,
        // F = 1961.33 / 0.24 = 8172.208 N; J = 100 * 2^2 = 400 kg m^2, m_eff = 400 / 0.0576.
        let boom = Boom { geometry: RIGHT, masses: &[LinkMass::point(100.0, 2.0)] };
        assert!((boom.load_force(0.0) - 1961.33 / 0.24).abs() < 1e-9);
        assert!((boom.effective_mass(0.0) - 400.0 / 0.0576).abs() < 1e-9);
    }

    fn crane() -> Boom<'static> {
        static MASSES: [LinkMass; 2] = [
            LinkMass { mass: 250.0, radius: 1.8, angle: 0.05, inertia: 300.0 },
            LinkMass { mass: 500.0, radius: 3.6, angle: 0.0, inertia: 0.0 },
        ];
        let geometry = BoomGeometry { base_pivot: (0.2, -0.5), rod_pivot_radius: 1.2, rod_pivot_angle: -0.1 };
        Boom { geometry, masses: &MASSES }
    }

    #[test]
    fn on_rod_is_the_angle_force_and_mass_to_the_bit() {
        let b = crane();
        for length in [1.1, 1.3, 1.5] {
            let r = b.on_rod(length);
            let theta = b.geometry.boom_angle(length);
            assert_eq!(r.theta, theta);
            assert_eq!(r.force, b.load_force(theta));
            assert_eq!(r.mass, b.effective_mass(theta));
            // The moment arm is dL/dtheta (the doc's claim), here by central differences.
            let h = 1e-6;
            let d =
                (b.geometry.cylinder_length(theta + h) - b.geometry.cylinder_length(theta - h)) / (2.0 * h);
            assert!((d - b.geometry.moment_arm(theta)).abs() < 1e-8, "{d}");
        }
    }

    #[test]
    fn length_and_angle_invert_each_other() {
        let g = crane().geometry;
        for theta in [-0.5, 0.0, 0.4, 1.0] {
            assert!((g.boom_angle(g.cylinder_length(theta)) - theta).abs() < 1e-12, "{theta}");
        }
    }

    #[test]
    fn virtual_work_of_the_rod_equals_that_of_gravity() {
        // F_rod dL = M_g dtheta for a small motion: central differences of L over +/- 1e-6 rad.
        let b = crane();
        let (theta, h) = (0.4, 1e-6);
        let dl = b.geometry.cylinder_length(theta + h) - b.geometry.cylinder_length(theta - h);
        let work_rod = b.load_force(theta) * dl;
        let work_gravity = b.gravity_moment(theta) * 2.0 * h;
        assert!((work_rod / work_gravity - 1.0).abs() < 1e-8, "{work_rod} vs {work_gravity}");
    }

    #[test]
    fn effective_mass_carries_the_kinetic_energy() {
        // 1/2 m_eff (dL/dt)^2 = 1/2 J w^2 at w = 0.1 rad/s.
        let b = crane();
        let (theta, w, h) = (0.4, 0.1, 1e-6);
        let v =
            (b.geometry.cylinder_length(theta + h) - b.geometry.cylinder_length(theta - h)) / (2.0 * h) * w;
        assert!((b.effective_mass(theta) * v * v / (b.inertia() * w * w) - 1.0).abs() < 1e-8);
        // J = 300 + 250 * 1.8^2 + 500 * 3.6^2 = 300 + 810 + 6480.
        assert!((b.inertia() - 7590.0).abs() < 1e-9);
    }
}
