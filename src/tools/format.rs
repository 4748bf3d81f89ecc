//! Numbers and text as the tools print them.

/// A number with four significant digits, as C's %.4g.
pub fn g(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let e = x.abs().log10().floor() as i32;
    if (-4..6).contains(&e) {
        let decimals = (3 - e).max(0) as usize;
        let s = format!("{x:.decimals$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    } else {
        format!("{x:.3e}")
    }
}

/// A value of a quantity in SI unit `si`, in the unit engineers read: "12.5 bar".
pub fn quantity(x: f64, si: &str) -> String {
    let u = crate::meta::units::shown(si);
    with_unit(g(u.value(x)), u.unit)
}

/// A difference (an error, a sigma) of a quantity in SI unit `si`, in the unit engineers read.
pub fn difference(x: f64, si: &str) -> String {
    let u = crate::meta::units::shown(si);
    with_unit(g(u.difference(x)), u.unit)
}

fn with_unit(v: String, unit: &str) -> String {
    if unit.is_empty() || unit == "1" {
        v
    } else {
        format!("{v} {unit}")
    }
}

/// Text for HTML: the characters markup would take escaped.
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_significant_digits() {
        assert_eq!(g(1234.567), "1235");
        assert_eq!(g(0.012345), "0.01235");
        assert_eq!(g(2.5e-12), "2.500e-12");
        assert_eq!(g(1.0), "1");
    }

    #[test]
    fn quantities_in_engineering_units() {
        assert_eq!(quantity(2.5e7, "Pa"), "250 bar");
        assert_eq!(difference(4.5e-4, "m"), "0.45 mm");
        assert_eq!(quantity(293.15, "K"), "20 degC");
        assert_eq!(difference(0.5, "K"), "0.5 degC");
        assert_eq!(quantity(0.997, "1"), "0.997");
    }

    #[test]
    fn markup_is_escaped() {
        assert_eq!(esc("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
    }
}
