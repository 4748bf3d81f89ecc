//! Lumped thermal model of a hydraulic circuit: one oil temperature T, heated by the losses and
//! cooled by free convection and radiation from the surfaces of its elements to still air at T_sur:
//!
//!   C(T) dT/dt = P_loss - sum_i (T - T_sur) / R_th,i(T),   R_th,i = 1 / ((h_conv,i + h_rad,i) A_i),
//!
//! as in the wheel-loader EHA source ("Feasibility of Electro-Hydrostatic Actuators in Wheel Loader
//! Application", its Table 4). Each surface is taken at the oil temperature (thin walls, well-mixed
//! oil), which is what makes the model lumped. Air properties are taken at the film temperature.

use crate::meta::math::Portable;
/// W/(m^2 K^4), CODATA 2018 (exact in the 2019 SI).
pub const STEFAN_BOLTZMANN: f64 = 5.670_374_419e-8;
/// m/s^2, standard gravity.
pub const GRAVITY: f64 = 9.806_65;

/// Sea-level standard pressure, Pa: free convection of a machine in the open.
const P_AIR: f64 = 101_325.0;
/// Specific gas constant of dry air, J/(kg K): 8.314462618 / 0.0289644.
const R_AIR: f64 = 287.05;
/// Isobaric specific heat of air, J/(kg K): 1006..1014 over 250..400 K (Incropera & DeWitt,
/// Fundamentals of Heat and Mass Transfer, 6th ed., Table A.4), so a constant is within 0.7 %.
const CP_AIR: f64 = 1007.0;

/// Properties of dry air at 1 atm.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Air {
    /// kg/m^3.
    pub density: f64,
    /// Thermal conductivity, W/(m K).
    pub conductivity: f64,
    /// m^2/s.
    pub kinematic_viscosity: f64,
    pub prandtl: f64,
    /// Volumetric expansion coefficient beta = 1/T of an ideal gas, 1/K.
    pub expansion: f64,
}

impl Air {
    /// Air at `t` K. Ideal gas for the density; Sutherland's law for the viscosity and its
    /// companion for the conductivity, both from the U.S. Standard Atmosphere 1976:
    /// mu = 1.458e-6 T^1.5 / (T + 110.4), k = 2.64638e-3 T^1.5 / (T + 245.4 10^(-12/T)).
    /// Within 2 % of Incropera & DeWitt's Table A.4 over 250..400 K (tested), the range we need.
    pub fn at(t: f64) -> Self {
        let t15 = t * t.sqrt();
        let density = P_AIR / (R_AIR * t);
        let mu = 1.458e-6 * t15 / (t + 110.4);
        let conductivity = 2.646_38e-3 * t15 / (t + 245.4 * 10f64.powf_(-12.0 / t));
        Air {
            density,
            conductivity,
            kinematic_viscosity: mu / density,
            prandtl: mu * CP_AIR / conductivity,
            expansion: 1.0 / t,
        }
    }
}

/// The film temperature at which the boundary layer's properties are taken, K.
pub fn film_temperature(t_s: f64, t_sur: f64) -> f64 {
    0.5 * (t_s + t_sur)
}

/// Rayleigh number Ra_L = g beta |T_s - T_sur| L^3 Pr / nu^2 with air at the film temperature,
/// and that air. |dT|: a surface colder than the air drives the same flow, downwards.
pub fn rayleigh(length: f64, t_s: f64, t_sur: f64) -> (f64, Air) {
    let air = Air::at(film_temperature(t_s, t_sur));
    let nu = air.kinematic_viscosity;
    (GRAVITY * air.expansion * (t_s - t_sur).abs() * length.powi(3) * air.prandtl / (nu * nu), air)
}

/// Long horizontal cylinder, mean Nu_D: Churchill & Chu (1975), Int. J. Heat Mass Transfer 18,
/// 1049; Incropera & DeWitt eq. 9.34, valid Ra_D <= 1e12.
pub fn nusselt_horizontal_cylinder(ra: f64, pr: f64) -> f64 {
    let s = 0.60 + 0.387 * ra.powf_(1.0 / 6.0) / (1.0 + (0.559 / pr).powf_(9.0 / 16.0)).powf_(8.0 / 27.0);
    s * s
}

/// The wheel-loader source's correlation for the pump, a cube-like body, as its Table 3 prints it:
///   Nu = 5.748 + 0.752 (Pr Gr)^0.252 [1 - (0.492/Pr)^(9/16)]^(-0.448),
/// Nu, Gr and Ra = Pr Gr on its characteristic length l_c = A / D, D = sqrt(4 A_proj / pi) the
/// diameter of the body's projected area. It is Hassani & Hollands' body correlation (J. Heat
/// Transfer 111 (1989) 363), Nu = 5.748 + 0.752 (Ra / F(Pr))^0.252 with the Churchill-Usagi
/// F(Pr) = [1 + (0.492/Pr)^(9/16)]^(16/9), except for the sign in the bracket: the table's
/// minus makes the bracket 0.18 instead of 1.82 at Pr = 0.7, and the coefficient 2.7 times
/// larger. Table 4's 12.7 W/(m^2 K) for the pump is what the minus gives (12.86 here, with
/// Table 4's own geometry), so this is the law the source's model used; see
/// `tests::table3_cube_sign` for what the published correlation gives.
pub fn nusselt_cube_table3(ra: f64, pr: f64) -> f64 {
    5.748 + 0.752 * ra.powf_(0.252) * (1.0 - (0.492 / pr).powf_(9.0 / 16.0)).powf_(-0.448)
}

/// The shape that sets an element's free-convection correlation and its characteristic length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// Long horizontal cylinder of outer diameter `diameter`, m (Churchill & Chu, L = D).
    HorizontalCylinder { diameter: f64 },
    /// A compact body such as the pump (the source's "cube"), with its characteristic length
    /// l_c = A / D, m: the source's Table 3 correlation (`nusselt_cube_table3`).
    Cube { length: f64 },
}

impl Shape {
    /// Mean free-convection coefficient h_conv = Nu k / L, W/(m^2 K), of a surface at `t_s` in
    /// still air at `t_sur` (both K).
    pub fn h_conv(&self, t_s: f64, t_sur: f64) -> f64 {
        match *self {
            Shape::HorizontalCylinder { diameter } => {
                let (ra, air) = rayleigh(diameter, t_s, t_sur);
                nusselt_horizontal_cylinder(ra, air.prandtl) * air.conductivity / diameter
            }
            Shape::Cube { length } => {
                let (ra, air) = rayleigh(length, t_s, t_sur);
                nusselt_cube_table3(ra, air.prandtl) * air.conductivity / length
            }
        }
    }
}

/// Linearised radiation to large surroundings, W/(m^2 K): eps sigma (T_s^2 + T_sur^2)(T_s + T_sur),
/// so that h_rad (T_s - T_sur) = eps sigma (T_s^4 - T_sur^4) exactly.
pub fn h_rad(emissivity: f64, t_s: f64, t_sur: f64) -> f64 {
    emissivity * STEFAN_BOLTZMANN * (t_s * t_s + t_sur * t_sur) * (t_s + t_sur)
}

/// One surface of the circuit that sheds heat to the air.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Element {
    pub name: &'static str,
    pub shape: Shape,
    /// Surface in contact with the air, m^2.
    pub area: f64,
    /// Total hemispherical emissivity of the surface.
    pub emissivity: f64,
}

impl Element {
    pub fn h_conv(&self, t_s: f64, t_sur: f64) -> f64 {
        self.shape.h_conv(t_s, t_sur)
    }

    pub fn h_rad(&self, t_s: f64, t_sur: f64) -> f64 {
        h_rad(self.emissivity, t_s, t_sur)
    }

    /// (h_conv convection_factor + h_rad) A, W/K: `convection_factor` scales the convection for a
    /// sensitivity study (1 for the correlations as they are).
    pub fn conductance(&self, t_s: f64, t_sur: f64, convection_factor: f64) -> f64 {
        (convection_factor * self.h_conv(t_s, t_sur) + self.h_rad(t_s, t_sur)) * self.area
    }

    /// R_th = 1 / ((h_conv + h_rad) A), K/W.
    pub fn resistance(&self, t_s: f64, t_sur: f64) -> f64 {
        1.0 / self.conductance(t_s, t_sur, 1.0)
    }
}

/// Ambient of the wheel-loader source, K: 20 degC is the one its Table 4 is consistent with
/// (see `WHEEL_LOADER_LIFT`).
pub const WHEEL_LOADER_AMBIENT: f64 = 293.15;

/// The four elements of the wheel-loader lift EHA, with the geometry its Table 4 gives: surface
/// A_s and characteristic length l_c of the pump (1350 cm^2, 798 mm: l_c = A / D of a
/// 15 cm cube, whose projected 225 cm^2 make D = 169.3 mm), the hoses (3970 cm^2, 16.2 mm),
/// the cylinder (4182 cm^2, 104 mm) and the accumulator (1297 cm^2, 200 mm), the last three as
/// horizontal cylinders (Churchill & Chu), the pump with Table 3's cube correlation.
/// Table 4's h_conv (12.7 / 8.59 / 6.01 / 5.59 W/(m^2 K)), h_rad and R_th are then a check, not
/// an input (`tests::table4_from_its_own_geometry`).
///
/// DERIVED, not given: the emissivities, 0.90 (painted steel) and 0.93 (rubber hoses), which make
/// Table 4's h_rad 7.00 and 7.24 W/(m^2 K) at the temperature its four R_th in parallel reach
/// with 986.4 W from 20 degC (354.73 K).
pub const WHEEL_LOADER_LIFT: [Element; 4] = [
    Element { name: "pump", shape: Shape::Cube { length: 0.798 }, area: 0.1350, emissivity: 0.90 },
    Element {
        name: "hoses",
        shape: Shape::HorizontalCylinder { diameter: 0.0162 },
        area: 0.3970,
        emissivity: 0.93,
    },
    Element {
        name: "cylinder",
        shape: Shape::HorizontalCylinder { diameter: 0.104 },
        area: 0.4182,
        emissivity: 0.90,
    },
    Element {
        name: "accumulator",
        shape: Shape::HorizontalCylinder { diameter: 0.200 },
        area: 0.1297,
        emissivity: 0.90,
    },
];

/// Specific heat of the oil, J/(kg K): 1807 + 4.21 (T - 273.15), T in K (the source, via issue 5).
pub fn oil_specific_heat(t: f64) -> f64 {
    1807.0 + 4.21 * (t - 273.15)
}

/// Specific heat of plain carbon steel, J/(kg K): 434 at 300 K and 487 at 400 K (Incropera &
/// DeWitt Table A.1), linear in between.
pub fn steel_specific_heat(t: f64) -> f64 {
    434.0 + 0.53 * (t - 300.0)
}

/// The thermal mass that the oil temperature carries: the oil and the steel wetted by it, both at
/// the oil temperature.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeatCapacity {
    /// kg.
    pub oil_mass: f64,
    /// kg.
    pub steel_mass: f64,
}

impl HeatCapacity {
    /// C(T) = m_oil c_oil(T) + m_steel c_steel(T), J/K.
    pub fn at(&self, t: f64) -> f64 {
        self.oil_mass * oil_specific_heat(t) + self.steel_mass * steel_specific_heat(t)
    }
}

/// The lumped model: elements sharing one temperature, their ambient and the heat capacity.
#[derive(Clone, Debug, PartialEq)]
pub struct LumpedThermal {
    pub elements: Vec<Element>,
    /// K.
    pub ambient: f64,
    pub capacity: HeatCapacity,
    /// Scales every h_conv (1 as the correlations give it), for sensitivity studies.
    pub convection_factor: f64,
}

impl LumpedThermal {
    /// The wheel-loader lift EHA of `WHEEL_LOADER_LIFT` at its 20 degC ambient.
    pub fn wheel_loader_lift(capacity: HeatCapacity) -> Self {
        Self {
            elements: WHEEL_LOADER_LIFT.to_vec(),
            ambient: WHEEL_LOADER_AMBIENT,
            capacity,
            convection_factor: 1.0,
        }
    }

    /// Heat shed to the air at oil temperature `t`, W: sum (T - T_sur) / R_th,i(T).
    pub fn heat_rejected(&self, t: f64) -> f64 {
        let g: f64 =
            self.elements.iter().map(|e| e.conductance(t, self.ambient, self.convection_factor)).sum();
        g * (t - self.ambient)
    }

    /// dT/dt = (P_loss - heat_rejected(T)) / C(T), K/s.
    pub fn derivative(&self, t: f64, p_loss: f64) -> f64 {
        (p_loss - self.heat_rejected(t)) / self.capacity.at(t)
    }

    /// The temperature at which `p_loss` W are shed, K. heat_rejected grows strictly with T (every
    /// h grows with the temperature difference), so the root is unique: bracketed from the ambient
    /// by doubling, then bisected to 1e-9 K.
    pub fn steady_state(&self, p_loss: f64) -> Result<f64, String> {
        if !p_loss.is_finite() {
            return Err(format!("p_loss = {p_loss} W is not finite"));
        }
        let f = |t: f64| self.heat_rejected(t) - p_loss;
        let dir = if p_loss >= 0.0 { 1.0 } else { -1.0 };
        let (mut lo, mut hi) = (self.ambient, self.ambient);
        let mut step = 1.0;
        // Walk away from the ambient until the balance changes sign; below ambient the walk is
        // capped short of 0 K.
        while f(if dir > 0.0 { hi } else { lo }) * dir < 0.0 {
            if dir > 0.0 {
                lo = hi;
                hi += step;
                if hi > 1e4 {
                    return Err(format!("no steady state below 1e4 K for {p_loss} W"));
                }
            } else {
                hi = lo;
                lo = (lo - step).max(0.5 * lo);
                if lo < 1.0 {
                    return Err(format!("no steady state above 1 K for {p_loss} W"));
                }
            }
            step *= 2.0;
        }
        while hi - lo > 1e-9 {
            let mid = 0.5 * (lo + hi);
            if f(mid) < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Ok(0.5 * (lo + hi))
    }

    /// One classical Runge-Kutta step of `dt` s from `t` K at constant `p_loss` W. The time
    /// constant C/G is of the order of an hour, so steps of seconds are exact enough.
    pub fn step(&self, t: f64, p_loss: f64, dt: f64) -> f64 {
        let k1 = self.derivative(t, p_loss);
        let k2 = self.derivative(t + 0.5 * dt * k1, p_loss);
        let k3 = self.derivative(t + 0.5 * dt * k2, p_loss);
        let k4 = self.derivative(t + dt * k3, p_loss);
        t + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    }

    /// T(t) from `t0` K over [0, `t_end`] s in steps of `dt`, for a loss `p_loss(time)` W held
    /// over each step at its value mid-step: the samples (time s, T K), first (0, t0).
    pub fn trajectory(&self, t0: f64, p_loss: impl Fn(f64) -> f64, dt: f64, t_end: f64) -> Vec<(f64, f64)> {
        assert!(dt > 0.0, "dt = {dt} s must be positive");
        let n = (t_end / dt).ceil() as usize;
        let mut out = Vec::with_capacity(n + 1);
        let (mut time, mut t) = (0.0, t0);
        out.push((time, t));
        for _ in 0..n {
            let h = dt.min(t_end - time);
            t = self.step(t, p_loss(time + 0.5 * h), h);
            time += h;
            out.push((time, t));
        }
        out
    }

    /// The time, s, at which the oil starting at `t0` K passes `target` K under a constant
    /// `p_loss` W (steps of `dt` s, the crossing interpolated linearly); None if the steady state
    /// does not lie beyond `target`, so that it is never passed.
    pub fn time_to_reach(&self, t0: f64, target: f64, p_loss: f64, dt: f64) -> Option<f64> {
        assert!(dt > 0.0, "dt = {dt} s must be positive");
        let t_ss = self.steady_state(p_loss).ok()?;
        let dir = (target - t0).signum();
        if dir == 0.0 {
            return Some(0.0);
        }
        if (t_ss - target) * dir <= 0.0 {
            return None;
        }
        let (mut time, mut t) = (0.0, t0);
        loop {
            let next = self.step(t, p_loss, dt);
            if (next - target) * dir >= 0.0 {
                return Some(time + dt * (target - t) / (next - t));
            }
            time += dt;
            t = next;
        }
    }
}

/// Heat capacity of the wheel-loader lift, bottom-up from the source's Table 1 (issue 5) and its
/// Table 4 geometry; a physical estimate, not fitted.
/// - oil, 8.5 l at 870 kg/m^3 = 7.39 kg: the cylinder at mid-stroke (100.5 + 68.7) cm^2 x 32 cm
///   = 5.41 l; the accumulator holds the rod volume it trades over a stroke, 31.8 cm^2 x 64 cm =
///   2.04 l; the hoses, 7.80 m (area / (pi D)) of 9.5 mm bore (3/8" hose for the 16.2 mm outer
///   diameter), 0.55 l; pump and valves 0.5 l.
/// - steel, 108 kg: the cylinder (bore 113.1 mm from A_a, rod 63.6 mm from A_a - A_b) as a 10 mm
///   tube and a solid rod, each stroke + 0.2 m long, 46.5 kg, + 25 % for piston, head, caps and
///   eyes = 58 kg; pump 20 kg, accumulator shell 15 kg, valve manifold 10 kg, hose fittings 5 kg
///   (typical masses for these sizes, our guesses).
///
/// It gives 61.4 min to 60 degC under 986.4 W, short of the source's 85 min: see
/// `WHEEL_LOADER_CAPACITY_CALIBRATED`.
pub const WHEEL_LOADER_CAPACITY_ESTIMATE: HeatCapacity = HeatCapacity { oil_mass: 7.39, steel_mass: 108.0 };

/// CALIBRATED, not derived: the oil of `WHEEL_LOADER_CAPACITY_ESTIMATE` with the steel mass raised
/// from 108 to 160 kg, the least-known term, so that 986.4 W take the oil from 20 degC past 60 degC
/// in about the source's 85 min (83.9 min with the geometry derived from Table 4 when it was
/// calibrated, 84.0 min with Table 4's own): 82.8 kJ/K at 20 degC, 87.5 at 60 degC. Issue 5 quotes
/// no capacity from the source.
pub const WHEEL_LOADER_CAPACITY_CALIBRATED: HeatCapacity = HeatCapacity { oil_mass: 7.39, steel_mass: 160.0 };

#[cfg(test)]
mod tests {
    use super::*;

    /// The source's mean loss, W (issue 5).
    const P_LOSS: f64 = 986.4;
    const C: f64 = 273.15;

    fn rel(a: f64, b: f64) -> f64 {
        (a / b - 1.0).abs()
    }

    fn lift() -> LumpedThermal {
        LumpedThermal::wheel_loader_lift(WHEEL_LOADER_CAPACITY_CALIBRATED)
    }

    #[test]
    fn air_matches_incropera_table_a4() {
        // Incropera & DeWitt, 6th ed., Table A.4, air at 1 atm: T, rho, k, nu, Pr.
        let table = [
            (250.0, 1.3947, 22.3e-3, 11.44e-6, 0.720),
            (300.0, 1.1614, 26.3e-3, 15.89e-6, 0.707),
            (350.0, 0.9950, 30.0e-3, 20.92e-6, 0.700),
            (400.0, 0.8711, 33.8e-3, 26.41e-6, 0.690),
        ];
        for (t, rho, k, nu, pr) in table {
            let a = Air::at(t);
            assert!(rel(a.density, rho) < 0.02, "rho {t}: {}", a.density);
            assert!(rel(a.conductivity, k) < 0.02, "k {t}: {}", a.conductivity);
            assert!(rel(a.kinematic_viscosity, nu) < 0.02, "nu {t}: {}", a.kinematic_viscosity);
            assert!(rel(a.prandtl, pr) < 0.02, "Pr {t}: {}", a.prandtl);
            assert_eq!(a.expansion, 1.0 / t);
        }
    }

    #[test]
    fn correlations_by_hand() {
        // Ra = 1e6, Pr = 0.7, Ra^1/6 = 10. Cylinder: (0.559/0.7)^(9/16) = 0.881155,
        // 1.881155^(8/27) = 1.205899, (0.60 + 3.87/1.205899)^2 = 3.809224^2 = 14.51019.
        assert!(rel(nusselt_horizontal_cylinder(1e6, 0.7), 14.51019) < 1e-6);
        // Table 3's cube at Ra = 1e9, Pr = 0.7: (0.492/0.7)^(9/16) = 0.820092, 0.179908^-0.448 =
        // 2.156442, Ra^0.252 = 185.3532: 5.748 + 0.752 * 185.3532 * 2.156442 = 306.325.
        assert!(rel(nusselt_cube_table3(1e9, 0.7), 306.325) < 1e-6);
        // No temperature difference, no flow: the cylinder keeps its conduction limit 0.36, the
        // cube its 5.748.
        let (ra, _) = rayleigh(0.1, 300.0, 300.0);
        assert_eq!(ra, 0.0);
        assert!(rel(nusselt_horizontal_cylinder(0.0, 0.7), 0.36) < 1e-12);
        assert_eq!(nusselt_cube_table3(0.0, 0.7), 5.748);
    }

    #[test]
    fn radiation_by_hand_and_exact() {
        // 0.9 sigma (354.73^2 + 293.15^2)(354.73 + 293.15) = 0.9 sigma 211770.30 * 647.88 = 7.00187.
        assert!(rel(h_rad(0.9, 354.73, 293.15), 7.001_867) < 1e-6);
        // The linearisation is exact for the exchanged heat.
        let (ts, tsur) = (380.0, 280.0);
        let q = h_rad(0.8, ts, tsur) * (ts - tsur);
        assert!(rel(q, 0.8 * STEFAN_BOLTZMANN * (ts.powi(4) - tsur.powi(4))) < 1e-12);
    }

    #[test]
    fn oil_and_steel_specific_heat() {
        // 1807 + 4.21 * 20 = 1891.2 and 1807 + 4.21 * 80 = 2143.8 J/(kg K) (issue 5).
        assert!((oil_specific_heat(20.0 + C) - 1891.2).abs() < 1e-9);
        assert!((oil_specific_heat(80.0 + C) - 2143.8).abs() < 1e-9);
        // Incropera Table A.1, plain carbon steel: 434 at 300 K, 487 at 400 K.
        assert!((steel_specific_heat(300.0) - 434.0).abs() < 1e-9);
        assert!((steel_specific_heat(400.0) - 487.0).abs() < 1e-9);
        let c = HeatCapacity { oil_mass: 2.0, steel_mass: 10.0 };
        assert!((c.at(300.0) - (2.0 * oil_specific_heat(300.0) + 4340.0)).abs() < 1e-9);
    }

    #[test]
    fn table4_implies_ambient_and_emissivities() {
        // The source's Table 4 alone: the four R_th in parallel, 986.4 W over them.
        let g: f64 = [0.376, 0.159, 0.184, 0.612].iter().map(|r| 1.0 / r).sum();
        assert!((g - 16.0177).abs() < 1e-4);
        let rise = P_LOSS / g;
        // From 20 degC: 81.6 degC, the source's "about 82"; from 25 degC it would be 86.6.
        assert!((WHEEL_LOADER_AMBIENT + rise - C - 81.58).abs() < 0.01);
        let ts = WHEEL_LOADER_AMBIENT + rise;
        // At that temperature h_rad = 7.00 and 7.24 ask for eps 0.900 and 0.931.
        assert!((7.00 / h_rad(1.0, ts, WHEEL_LOADER_AMBIENT) - 0.900).abs() < 0.001);
        assert!((7.24 / h_rad(1.0, ts, WHEEL_LOADER_AMBIENT) - 0.931).abs() < 0.001);
        // From 25 degC (with its own 86.6 degC) the same h_rad would need 0.860 and 0.889.
        let ts25 = 298.15 + rise;
        assert!((7.00 / h_rad(1.0, ts25, 298.15) - 0.860).abs() < 0.001);
        assert!((7.24 / h_rad(1.0, ts25, 298.15) - 0.889).abs() < 0.001);
    }

    /// The source's Table 4: h_conv, h_rad W/(m^2 K) and R_th K/W of pump, hoses, cylinder and
    /// accumulator.
    const TABLE4: [(&str, f64, f64, f64); 4] = [
        ("pump", 12.7, 7.00, 0.376),
        ("hoses", 8.59, 7.24, 0.159),
        ("cylinder", 6.01, 7.00, 0.184),
        ("accumulator", 5.59, 7.00, 0.612),
    ];

    #[test]
    fn table4_from_its_own_geometry() {
        // Table 4's geometry and Table 3's correlations at the temperature of the table (354.73 K,
        // where its four R_th in parallel carry 986.4 W from 20 degC): h_conv 12.86 / 8.63 /
        // 6.05 / 5.63 against the table's 12.7 / 8.59 / 6.01 / 5.59, within 1.3 %.
        let (ts, tsur) = (354.73, WHEEL_LOADER_AMBIENT);
        let ours = [12.864, 8.634, 6.052, 5.632];
        for (e, ((name, hc, hr, r), h)) in WHEEL_LOADER_LIFT.iter().zip(TABLE4.iter().zip(ours)) {
            assert_eq!(e.name, *name);
            let got = e.h_conv(ts, tsur);
            println!(
                "{name}: h_conv {got:.3} (Table 4: {hc}), h_rad {:.3} ({hr}), R_th {:.4} ({r})",
                e.h_rad(ts, tsur),
                e.resistance(ts, tsur)
            );
            assert!((got - h).abs() < 1e-3, "{name} h_conv {got}");
            assert!(rel(got, *hc) < 0.013, "{name} h_conv {got} vs {hc}");
            assert!(rel(e.h_rad(ts, tsur), *hr) < 0.002, "{name} h_rad");
            assert!(rel(e.resistance(ts, tsur), *r) < 0.01, "{name} R_th {}", e.resistance(ts, tsur));
        }
        // And at the model's own steady state under 986.4 W, a little cooler: still within 1.5 %
        // of the table for h_conv, 1 % for h_rad and R_th.
        let m = lift();
        let ts = m.steady_state(P_LOSS).unwrap();
        for (e, (name, hc, hr, r)) in m.elements.iter().zip(TABLE4) {
            assert!(rel(e.h_conv(ts, m.ambient), hc) < 0.015, "{name} h_conv {}", e.h_conv(ts, m.ambient));
            assert!(rel(e.h_rad(ts, m.ambient), hr) < 0.01, "{name} h_rad {}", e.h_rad(ts, m.ambient));
            assert!(
                rel(e.resistance(ts, m.ambient), r) < 0.01,
                "{name} R_th {}",
                e.resistance(ts, m.ambient)
            );
        }
    }

    #[test]
    fn table3_cube_sign() {
        // Table 4's pump element: l_c = A / D with A = 6 (0.15 m)^2 and D = sqrt(4 (0.15 m)^2 / pi).
        let d = (4.0 * 0.15f64.powi(2) / std::f64::consts::PI).sqrt();
        assert!((0.135 / d - 0.798).abs() < 5e-4);
        // Hassani & Hollands' F(Pr)^-0.252 = [1 + (0.492/Pr)^(9/16)]^-0.448: with the published
        // plus sign the pump's h_conv would be 4.705 W/(m^2 K), not the table's 12.7, and its R_th
        // 0.632 K/W instead of 0.376 (Table 4 matches the minus of Table 3 as printed).
        let (ts, tsur) = (354.73, WHEEL_LOADER_AMBIENT);
        let (ra, air) = rayleigh(0.798, ts, tsur);
        let plus =
            5.748 + 0.752 * ra.powf_(0.252) * (1.0 + (0.492 / air.prandtl).powf_(9.0 / 16.0)).powf_(-0.448);
        let h_plus = plus * air.conductivity / 0.798;
        assert!((h_plus - 4.705).abs() < 1e-3, "{h_plus}");
        let pump = WHEEL_LOADER_LIFT[0];
        let r_plus = 1.0 / ((h_plus + pump.h_rad(ts, tsur)) * pump.area);
        assert!((r_plus - 0.632).abs() < 1e-3, "{r_plus}");
        assert!(pump.h_conv(ts, tsur) / h_plus > 2.7);
    }

    #[test]
    fn steady_state_about_82_celsius() {
        // Source: 986.4 W of mean loss heat the system to about 82 degC at steady state.
        let t = lift().steady_state(P_LOSS).unwrap();
        assert!((t - C - 82.0).abs() < 1.5, "{}", t - C);
        println!("steady state {:.3} degC", t - C);
        assert!((t - C - 81.39).abs() < 0.01, "{}", t - C);
    }

    #[test]
    fn sensitivities_as_the_source() {
        let base = lift().steady_state(P_LOSS).unwrap();
        // Source: +20 % convection lowers the steady temperature by about 5 degC (ours: 4.68).
        let mut more_convection = lift();
        more_convection.convection_factor = 1.2;
        let drop = base - more_convection.steady_state(P_LOSS).unwrap();
        assert!((drop - 5.0).abs() < 1.5, "{drop}");
        println!("+20 % convection: {drop:.3} K lower");
        assert!((drop - 4.68).abs() < 0.01, "{drop}");
        // Source: -20 % heat lowers it by about 10 degC (ours: 10.00).
        let drop = base - lift().steady_state(0.8 * P_LOSS).unwrap();
        assert!((drop - 10.0).abs() < 1.5, "{drop}");
        println!("-20 % heat: {drop:.3} K lower");
        assert!((drop - 10.00).abs() < 0.01, "{drop}");
    }

    #[test]
    fn time_to_pass_60_celsius() {
        // Source: about 85 min from ambient under the mean loss, with the calibrated capacity
        // (oil 7.39 kg, steel 160 kg; see WHEEL_LOADER_CAPACITY_CALIBRATED): ours 84.0 min.
        let m = lift();
        let t = m.time_to_reach(m.ambient, 60.0 + C, P_LOSS, 1.0).unwrap() / 60.0;
        assert!(rel(t, 85.0) < 0.10, "{t} min");
        println!("60 degC after {t:.2} min");
        assert!((t - 84.01).abs() < 0.05, "{t} min");
        // The bottom-up estimate (steel 108 kg) heats faster: 61.4 min, 28 % short of the source.
        let m = LumpedThermal::wheel_loader_lift(WHEEL_LOADER_CAPACITY_ESTIMATE);
        let t = m.time_to_reach(m.ambient, 60.0 + C, P_LOSS, 1.0).unwrap() / 60.0;
        println!("60 degC after {t:.2} min with the estimate");
        assert!((t - 61.40).abs() < 0.05, "{t} min");
    }

    #[test]
    fn steady_state_solver() {
        let m = lift();
        let t = m.steady_state(P_LOSS).unwrap();
        assert!((m.heat_rejected(t) - P_LOSS).abs() < 1e-6);
        assert_eq!(m.steady_state(0.0).unwrap(), m.ambient);
        // A heat sink cools below ambient, the same balance.
        let cold = m.steady_state(-200.0).unwrap();
        assert!(cold < m.ambient && (m.heat_rejected(cold) + 200.0).abs() < 1e-6);
        assert!(m.steady_state(f64::NAN).unwrap_err().contains("not finite"));
    }

    #[test]
    fn transient_reaches_the_steady_state() {
        let m = lift();
        let t_ss = m.steady_state(P_LOSS).unwrap();
        // A day is ~ 17 time constants C/G (83 kJ/K / 16 W/K = 86 min).
        let path = m.trajectory(m.ambient, |_| P_LOSS, 10.0, 24.0 * 3600.0);
        assert_eq!(path[0], (0.0, m.ambient));
        assert!(path.windows(2).all(|w| w[1].1 > w[0].1 && w[1].1 <= t_ss + 1e-9));
        let (t_end, temp_end) = *path.last().unwrap();
        assert!((t_end - 86_400.0).abs() < 1e-6 && (temp_end - t_ss).abs() < 1e-4);
        // RK4 with 60 s steps agrees with 1 s steps on the crossing time to well under a second.
        let fine = m.time_to_reach(m.ambient, 60.0 + C, P_LOSS, 1.0).unwrap();
        let coarse = m.time_to_reach(m.ambient, 60.0 + C, P_LOSS, 60.0).unwrap();
        assert!((fine - coarse).abs() < 1.0, "{fine} {coarse}");
        // Beyond the steady state the temperature is never passed; cooling crosses downwards.
        assert!(m.time_to_reach(m.ambient, t_ss + 0.1, P_LOSS, 10.0).is_none());
        let down = m.time_to_reach(t_ss, 40.0 + C, 0.0, 10.0).unwrap();
        assert!(down > 0.0);
    }

    #[test]
    fn trajectory_follows_a_varying_loss() {
        // Loss on for the first hour, off afterwards: the oil heats, then cools back.
        let m = lift();
        let path = m.trajectory(m.ambient, |t| if t < 3600.0 { P_LOSS } else { 0.0 }, 10.0, 4.0 * 3600.0);
        let peak = path.iter().map(|p| p.1).fold(f64::MIN, f64::max);
        let at_hour = path.iter().find(|p| p.0 >= 3600.0).unwrap().1;
        assert!((peak - at_hour).abs() < 1e-9);
        assert!(path.last().unwrap().1 < at_hour - 20.0);
    }
}
