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
    si("A.s/rad", [0, 0, 1, 1, 0, 0, 0, -1]),
    si("A/rad", [0, 0, 0, 1, 0, 0, 0, -1]),
    si("m/(s.Pa)", [-1, 2, 1, 0, 0, 0, 0, 0]),
    UnitDef { name: "m3/(s.Pa0.5)", base: None },
];

pub fn lookup(name: &str) -> Option<&'static UnitDef> {
    UNITS.iter().find(|u| u.name == name)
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
