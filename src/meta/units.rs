//! SI units used by the models, with their exponents of the SI base units, for modelDescription.xml.

/// Exponents of kg, m, s, A, K, mol, cd, rad, and the factor to the base unit (1 if none).
pub struct UnitDef {
    pub name: &'static str,
    /// None when the unit has fractional exponents that FMI 2.0 cannot express.
    pub base: Option<([i32; 8], f64)>,
}

const fn si(name: &'static str, e: [i32; 8]) -> UnitDef {
    UnitDef { name, base: Some((e, 1.0)) }
}

//                                     kg  m   s  A  K mol cd rad
pub const UNITS: &[UnitDef] = &[
    si("1", [0, 0, 0, 0, 0, 0, 0, 0]),
    si("s", [0, 0, 1, 0, 0, 0, 0, 0]),
    si("m", [0, 1, 0, 0, 0, 0, 0, 0]),
    si("m/s", [0, 1, -1, 0, 0, 0, 0, 0]),
    si("m2", [0, 2, 0, 0, 0, 0, 0, 0]),
    si("m3", [0, 3, 0, 0, 0, 0, 0, 0]),
    si("m3/s", [0, 3, -1, 0, 0, 0, 0, 0]),
    UnitDef { name: "m3/rev", base: Some(([0, 3, 0, 0, 0, 0, 0, -1], 1.0 / (2.0 * std::f64::consts::PI))) },
    si("kg", [1, 0, 0, 0, 0, 0, 0, 0]),
    si("kg.m2", [1, 2, 0, 0, 0, 0, 0, 0]),
    si("N", [1, 1, -2, 0, 0, 0, 0, 0]),
    si("N/m", [1, 0, -2, 0, 0, 0, 0, 0]),
    si("N.s/m", [1, 0, -1, 0, 0, 0, 0, 0]),
    si("N/Pa", [0, 2, 0, 0, 0, 0, 0, 0]),
    si("N.m", [1, 2, -2, 0, 0, 0, 0, 0]),
    si("N.m.s/rad", [1, 2, -1, 0, 0, 0, 0, -1]),
    si("Pa", [1, -1, -2, 0, 0, 0, 0, 0]),
    si("rad/s", [0, 0, -1, 0, 0, 0, 0, 1]),
    si("m3/(s.Pa)", [-1, 4, 1, 0, 0, 0, 0, 0]),
    si("m3/(s.Pa.rad/s)", [-1, 4, 2, 0, 0, 0, 0, -1]),
    si("m3/(Pa.rad)", [-1, 4, 2, 0, 0, 0, 0, -1]),
    si("m3/rad", [0, 3, 0, 0, 0, 0, 0, -1]),
    si("N.m.s2/rad2", [1, 2, 0, 0, 0, 0, 0, -2]),
    si("rad", [0, 0, 0, 0, 0, 0, 0, 1]),
    si("K", [0, 0, 0, 0, 1, 0, 0, 0]),
    si("K/J", [-1, -2, 2, 0, 1, 0, 0, 0]),
    si("K/W", [-1, -2, 3, 0, 1, 0, 0, 0]),
    si("kg/m3", [1, -3, 0, 0, 0, 0, 0, 0]),
    si("m2/s", [0, 2, -1, 0, 0, 0, 0, 0]),
    si("W", [1, 2, -3, 0, 0, 0, 0, 0]),
    si("J", [1, 2, -2, 0, 0, 0, 0, 0]),
    si("1/s", [0, 0, -1, 0, 0, 0, 0, 0]),
    si("N.m.s/rad2", [1, 2, -1, 0, 0, 0, 0, -2]),
    si("N.m/rad", [1, 2, -2, 0, 0, 0, 0, -1]),
    si("rad/(s.Pa)", [-1, 1, 1, 0, 0, 0, 0, 1]),
    si("rad/(s2.Pa)", [-1, 1, 0, 0, 0, 0, 0, 1]),
    si("Pa.s", [1, -1, -1, 0, 0, 0, 0, 0]),
    si("Pa/m", [1, -2, -2, 0, 0, 0, 0, 0]),
    si("A", [0, 0, 0, 1, 0, 0, 0, 0]),
    si("V", [1, 2, -3, -1, 0, 0, 0, 0]),
    si("Ohm", [1, 2, -3, -2, 0, 0, 0, 0]),
    si("H", [1, 2, -2, -2, 0, 0, 0, 0]),
    si("Wb", [1, 2, -2, -1, 0, 0, 0, 0]),
    si("V/A", [1, 2, -3, -2, 0, 0, 0, 0]),
    si("V/(A.s)", [1, 2, -4, -2, 0, 0, 0, 0]),
    // Rates of states (the derivatives Model Exchange publishes).
    si("Pa/s", [1, -1, -3, 0, 0, 0, 0, 0]),
    si("m/s2", [0, 1, -2, 0, 0, 0, 0, 0]),
    si("rad/s2", [0, 0, -2, 0, 0, 0, 0, 1]),
    si("K/s", [0, 0, -1, 0, 1, 0, 0, 0]),
    si("A/s", [0, 0, -1, 1, 0, 0, 0, 0]),
    si("A.s", [0, 0, 1, 1, 0, 0, 0, 0]),
    si("A.s/rad", [0, 0, 1, 1, 0, 0, 0, -1]),
    si("A/rad", [0, 0, 0, 1, 0, 0, 0, -1]),
    si("m/(s.Pa)", [-1, 2, 1, 0, 0, 0, 0, 0]),
    UnitDef { name: "m3/(s.Pa0.5)", base: None },
    si("1/K", [0, 0, 0, 0, -1, 0, 0, 0]),
];

/// The largest magnitude a quantity of each unit takes in a hydraulic drive (with a wide margin):
/// lengths up to 10 m, pressures up to 1000 bar, speeds up to 1e4 rad/s, and so on. Parameters
/// and inputs that declare no range of their own are held within +/- this; a value beyond it is
/// refused as non-physical. Units not listed here: 1e6.
pub const LIMITS: &[(&str, f64)] = &[
    ("1", 1e4),
    ("s", 1e4),
    ("1/s", 1e6),
    ("m", 10.0),
    ("m/s", 100.0),
    ("m2", 10.0),
    ("m3", 10.0),
    ("m3/s", 10.0),
    // Any machine's moving mass is below 1e6 kg; the margin lets a test rig lock a rod with a
    // mass far beyond what its pressures can move.
    ("kg", 1e12),
    ("kg.m2", 1e4),
    ("N", 1e8),
    ("N/m", 1e12),
    ("N.s/m", 1e9),
    ("N/Pa", 1.0),
    ("N.m", 1e6),
    ("N.m.s/rad", 1e4),
    ("N.m.s/rad2", 1e4),
    ("N.m.s2/rad2", 10.0),
    ("N.m/rad", 1e8),
    ("Pa", 1e8),
    ("Pa.s", 10.0),
    ("Pa/m", 1e12),
    ("rad", 100.0),
    ("rad/s", 1e4),
    ("m3/rev", 1e-2),
    ("m3/rad", 1e-2),
    ("m3/(s.Pa)", 1e-6),
    ("m3/(s.Pa0.5)", 1e-3),
    ("m3/(s.Pa.rad/s)", 1e-9),
    ("m3/(Pa.rad)", 1e-9),
    ("m/(s.Pa)", 1e-3),
    ("rad/(s.Pa)", 1e3),
    ("rad/(s2.Pa)", 1e3),
    ("K", 1000.0),
    ("K/J", 1.0),
    ("K/W", 1e4),
    ("1/K", 0.1),
    ("kg/m3", 2e4),
    ("m2/s", 1e-2),
    ("W", 1e8),
    ("J", 1e12),
    ("A", 1e5),
    ("V", 1e5),
    ("Ohm", 1e3),
    ("H", 10.0),
    ("Wb", 100.0),
    ("V/A", 1e4),
    ("V/(A.s)", 1e7),
    ("A.s/rad", 1e4),
    ("A/rad", 1e6),
];

/// The physical limit of a unit (see `LIMITS`).
pub fn limit(name: &str) -> f64 {
    LIMITS.iter().find(|(n, _)| *n == name).map_or(1e6, |(_, l)| *l)
}

pub fn lookup(name: &str) -> Option<&'static UnitDef> {
    UNITS.iter().find(|u| u.name == name)
}

/// The unit of the rate of a quantity in `name` (per second): the first declared unit with those
/// exponents and no factor ("J" gives "W", "m" gives "m/s").
pub fn per_second(name: &str) -> Option<&'static str> {
    let (mut e, f) = lookup(name)?.base?;
    e[2] -= 1;
    UNITS.iter().find(|u| u.base == Some((e, f))).map(|u| u.name)
}

/// How a quantity of an SI unit is shown to engineers (text output, plots, reports):
/// `shown = value * per_si - offset`; files and FMU variables stay in SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shown {
    pub unit: &'static str,
    pub per_si: f64,
    pub offset: f64,
}

impl Shown {
    /// A value of the quantity in the shown unit.
    pub fn value(&self, si: f64) -> f64 {
        si * self.per_si - self.offset
    }

    /// A difference (an error, a sigma, a bias) in the shown unit: no offset.
    pub fn difference(&self, si: f64) -> f64 {
        si * self.per_si
    }
}

/// (SI unit, shown unit, shown per SI, offset): the units a hydraulic engineer reads.
const SHOWN: &[(&str, &str, f64, f64)] = &[
    ("Pa", "bar", 1e-5, 0.0),
    ("m", "mm", 1e3, 0.0),
    ("m/s", "mm/s", 1e3, 0.0),
    ("m3", "l", 1e3, 0.0),
    ("m3/s", "l/min", 6e4, 0.0),
    // Displacements per radian (and per revolution, as declared) in cm3 per revolution.
    ("m3/rad", "cm3/rev", 2.0 * std::f64::consts::PI * 1e6, 0.0),
    ("m3/rev", "cm3/rev", 1e6, 0.0),
    ("m3/(s.Pa)", "(l/min)/bar", 6e4 * 1e5, 0.0),
    ("N", "kN", 1e-3, 0.0),
    ("N.m", "N m", 1.0, 0.0),
    ("rad/s", "rpm", 60.0 / (2.0 * std::f64::consts::PI), 0.0),
    ("K", "degC", 1.0, 273.15),
    ("W", "kW", 1e-3, 0.0),
    ("J", "kJ", 1e-3, 0.0),
];

/// How a quantity in the SI unit `si` is shown; units without an engineering form as they are.
pub fn shown(si: &str) -> Shown {
    SHOWN.iter().find(|u| u.0 == si).map_or(
        Shown { unit: UNITS.iter().find(|u| u.name == si).map_or("", |u| u.name), per_si: 1.0, offset: 0.0 },
        |u| Shown { unit: u.1, per_si: u.2, offset: u.3 },
    )
}

#[cfg(test)]
mod limit_tests {
    use super::*;

    #[test]
    fn shown_units_are_the_engineers() {
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1.0);
        assert!(close(shown("Pa").value(2.5e7), 250.0) && shown("Pa").unit == "bar");
        assert!(close(shown("m3/s").value(1e-3 / 60.0), 1.0));
        // 1 rad/s = 60 / (2 pi) rpm.
        assert!(close(shown("rad/s").value(2.0 * std::f64::consts::PI), 60.0));
        // 10 cm3/rev = 1e-5 m3 / (2 pi rad).
        assert!(close(shown("m3/rad").value(1e-5 / (2.0 * std::f64::consts::PI)), 10.0));
        assert!(close(shown("K").value(293.15), 20.0) && close(shown("K").difference(0.5), 0.5));
        assert_eq!((shown("kg").unit, shown("kg").per_si), ("kg", 1.0));
        for (si, ..) in SHOWN {
            assert!(lookup(si).is_some(), "{si} is shown but not declared");
        }
    }

    #[test]
    fn every_limited_unit_is_declared_once() {
        for (i, (n, l)) in LIMITS.iter().enumerate() {
            assert!(lookup(n).is_some(), "{n} is limited but not declared");
            assert!(*l > 0.0 && LIMITS[i + 1..].iter().all(|(m, _)| m != n), "{n}");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_unit_is_declared_once() {
        for (i, u) in UNITS.iter().enumerate() {
            assert!(UNITS[i + 1..].iter().all(|v| v.name != u.name), "{} twice", u.name);
        }
    }

    #[test]
    fn derived_units_match_their_definitions() {
        // Pa = N/m^2: kg m^-1 s^-2; m3/(s.Pa) = m^3 s^-1 / (kg m^-1 s^-2) = kg^-1 m^4 s.
        let pa = lookup("Pa").unwrap().base.unwrap().0;
        let n = lookup("N").unwrap().base.unwrap().0;
        for i in 0..8 {
            let m2 = [0, 2, 0, 0, 0, 0, 0, 0][i];
            assert_eq!(pa[i], n[i] - m2);
            let q = lookup("m3/s").unwrap().base.unwrap().0[i];
            assert_eq!(lookup("m3/(s.Pa)").unwrap().base.unwrap().0[i], q - pa[i]);
        }
    }
}
