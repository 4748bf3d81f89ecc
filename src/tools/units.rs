//! Units a data acquisition system writes, and their conversion to the SI units of the FMU's
//! variables: value_SI = factor * value + offset.

/// (unit, factor, offset, the SI unit as the FMU declares it).
const UNITS: &[(&str, f64, f64, &str)] = &[
    ("Pa", 1.0, 0.0, "Pa"),
    ("bar", 1e5, 0.0, "Pa"),
    ("mbar", 1e2, 0.0, "Pa"),
    ("kPa", 1e3, 0.0, "Pa"),
    ("MPa", 1e6, 0.0, "Pa"),
    // 1 psi = 0.45359237 kg * 9.80665 m/s^2 / (0.0254 m)^2 (exact by definition).
    ("psi", 0.45359237 * 9.80665 / (0.0254 * 0.0254), 0.0, "Pa"),
    ("m", 1.0, 0.0, "m"),
    ("mm", 1e-3, 0.0, "m"),
    ("um", 1e-6, 0.0, "m"),
    ("m/s", 1.0, 0.0, "m/s"),
    ("mm/s", 1e-3, 0.0, "m/s"),
    ("rad", 1.0, 0.0, "rad"),
    ("deg", std::f64::consts::PI / 180.0, 0.0, "rad"),
    ("rad/s", 1.0, 0.0, "rad/s"),
    ("rpm", 2.0 * std::f64::consts::PI / 60.0, 0.0, "rad/s"),
    ("m3/s", 1.0, 0.0, "m3/s"),
    ("l/min", 1e-3 / 60.0, 0.0, "m3/s"),
    ("N", 1.0, 0.0, "N"),
    ("kN", 1e3, 0.0, "N"),
    ("N.m", 1.0, 0.0, "N.m"),
    ("N m", 1.0, 0.0, "N.m"),
    ("Nm", 1.0, 0.0, "N.m"),
    ("K", 1.0, 0.0, "K"),
    ("degC", 1.0, 273.15, "K"),
    ("s", 1.0, 0.0, "s"),
    ("ms", 1e-3, 0.0, "s"),
];

/// A unit's conversion to SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unit {
    pub factor: f64,
    pub offset: f64,
    pub si: &'static str,
}

impl Unit {
    pub fn to_si(&self, v: f64) -> f64 {
        self.factor * v + self.offset
    }
}

/// The unit of that name, or an error that lists the known ones.
pub fn unit(name: &str) -> Result<Unit, String> {
    UNITS.iter().find(|u| u.0 == name).map(|u| Unit { factor: u.1, offset: u.2, si: u.3 }).ok_or_else(|| {
        format!(
            "unknown unit \"{name}\" (known: {})",
            UNITS.iter().map(|u| u.0).collect::<Vec<_>>().join(", ")
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_usual_units_convert_to_si() {
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1.0);
        assert!(close(unit("bar").unwrap().to_si(2.5), 2.5e5));
        assert!(close(unit("psi").unwrap().to_si(1.0), 6894.757293168361));
        assert!(close(unit("rpm").unwrap().to_si(60.0), 2.0 * std::f64::consts::PI));
        assert!(close(unit("l/min").unwrap().to_si(60.0), 1e-3));
        assert!(close(unit("degC").unwrap().to_si(20.0), 293.15));
        assert!(close(unit("um").unwrap().to_si(5.0), 5e-6));
        assert_eq!(unit("N m").unwrap().si, "N.m");
        let e = unit("furlong").unwrap_err();
        assert!(e.contains("furlong") && e.contains("bar"), "{e}");
    }
}
