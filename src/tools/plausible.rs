//! Plausible ranges of the plant's parameters. A least-squares fit will move any parameter that
//! helps, including a piston diameter by 9 % to absorb a friction law the library lacks; a change
//! beyond what manufacturing and assembly make plausible is most likely compensating for
//! something else, and is reported as such rather than applied.
//!
//! The range of a parameter follows from its kind, and its kind from its unit and its role as the
//! component's spec describes it (the variable's description in modelDescription.xml), so that it
//! holds for any user's description, not a list of names. The data file (`# plausible:
//! NAME=LO:HI`) and the command line (`--plausible NAME=LO:HI`) override it.

use serde::Serialize;

use super::fmu_info::{value_of, FmuInfo, VarInfo};
use super::format::g;
use super::settings::Settings;

/// How far a parameter of each kind may plausibly be from the value the model states.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Spread {
    /// Within this share either way (0.02: +/- 2 %).
    Relative(f64),
    /// Within this factor either way (100: a hundredth to a hundred times).
    Factor(f64),
    /// Within this absolute difference either way, in the parameter's unit.
    Absolute(f64),
    /// Only the variable's own bounds.
    Unbounded,
}

/// A kind of parameter and its spread.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Kind {
    pub name: &'static str,
    pub spread: Spread,
}

/// Lengths and angles of the machine (diameters, stroke, pivot positions), and ratios.
pub const GEOMETRY: Kind = Kind { name: "geometry", spread: Spread::Relative(0.02) };
/// Displacements of pumps and motors per revolution.
pub const DISPLACEMENT: Kind = Kind { name: "displacement", spread: Spread::Relative(0.03) };
/// Pressures a valve or an accumulator is set to (cracking, relief, precharge, a tank's).
pub const SETTING: Kind = Kind { name: "valve setting", spread: Spread::Relative(0.15) };
/// Volumes (dead volumes with their hoses, gas volumes).
pub const VOLUME: Kind = Kind { name: "volume", spread: Spread::Relative(0.30) };
/// Moving masses and inertias (a payload is often known only roughly).
pub const MASS: Kind = Kind { name: "mass or inertia", spread: Spread::Relative(0.5) };
/// The oil's bulk modulus (with air and hoses the effective figure is uncertain).
pub const BULK_MODULUS: Kind = Kind { name: "bulk modulus", spread: Spread::Relative(0.5) };
/// The oil's density.
pub const DENSITY: Kind = Kind { name: "density", spread: Spread::Relative(0.05) };
/// A reference temperature, K.
pub const TEMPERATURE: Kind = Kind { name: "temperature", spread: Spread::Absolute(20.0) };
/// The initial value of a state (a position, a pressure): measured, not built.
pub const INITIAL: Kind = Kind { name: "initial state", spread: Spread::Unbounded };
/// Friction, leakage, flow-gain, damping, stiffness and loss coefficients, time constants, and
/// every fitted parameter of an effect: known to a factor at best.
pub const COEFFICIENT: Kind = Kind { name: "coefficient", spread: Spread::Factor(100.0) };

/// The kind of a plant parameter: its unit first, then its role where one unit serves several.
pub fn kind_of(var: &VarInfo) -> Kind {
    let d = var.description.to_lowercase();
    if d.starts_with("initial") || d.contains(" initial ") || d.contains("(initial") {
        return INITIAL;
    }
    match var.unit.as_str() {
        "m" | "rad" => GEOMETRY,
        "1" if d.contains("ratio") => GEOMETRY,
        "m3/rev" | "m3/rad" => DISPLACEMENT,
        "m3" => VOLUME,
        "Pa" if d.contains("bulk modulus") => BULK_MODULUS,
        "Pa" => SETTING,
        "kg" | "kg.m2" => MASS,
        "kg/m3" => DENSITY,
        "K" => TEMPERATURE,
        _ => COEFFICIENT,
    }
}

/// One parameter's plausible range, in SI.
#[derive(Clone, Debug, Serialize)]
pub struct Range {
    pub name: String,
    pub kind: &'static str,
    /// The parameter's SI unit.
    pub unit: String,
    /// The value the model states (its start value, or `--set`).
    pub nominal: f64,
    pub lo: f64,
    pub hi: f64,
    /// Where the range comes from: the kind's rule, the data file (path:line:column) or
    /// `--plausible`.
    pub basis: String,
}

/// A change outside its plausible range.
#[derive(Clone, Debug, Serialize)]
pub struct Implausible {
    pub name: String,
    pub value: f64,
    pub nominal: f64,
    pub lo: f64,
    pub hi: f64,
    pub kind: &'static str,
    pub unit: String,
    pub basis: String,
}

impl Implausible {
    /// One line for the text output, in the units engineers read.
    pub fn text(&self) -> String {
        let shown = crate::meta::units::shown(&self.unit);
        let u = shown.unit;
        let change = if self.nominal != 0.0 {
            format!(", {:+.1} %", 100.0 * (self.value / self.nominal - 1.0))
        } else {
            String::new()
        };
        format!(
            "{} = {} {u} (stated {} {u}{change}) is outside its plausible range {} .. {} {u} ({}, {})",
            self.name,
            g(shown.value(self.value)),
            g(shown.value(self.nominal)),
            g(shown.value(self.lo)),
            g(shown.value(self.hi)),
            self.kind,
            self.basis
        )
    }
}

/// The plausible ranges of a model: every plant parameter and every fitted parameter of an
/// effect that is on, around the value the model states.
#[derive(Clone, Debug, Default)]
pub struct Plausible {
    pub ranges: Vec<Range>,
}

impl Plausible {
    /// The ranges by kind, around the values under `base` (the model as the user states it).
    pub fn of(info: &FmuInfo, base: &Settings) -> Plausible {
        let effect_params = info
            .effects
            .iter()
            .filter(|e| value_of(info, base, &e.switch).unwrap_or(0.0) != 0.0)
            .flat_map(|e| e.fit.iter());
        let mut ranges: Vec<Range> = Vec::new();
        let mut add = |name: &String, kind: Kind| {
            let (Some(var), Some(v)) = (info.var(name), value_of(info, base, name)) else { return };
            if v == 0.0 || ranges.iter().any(|r| &r.name == name) {
                return;
            }
            let (mut lo, mut hi) = match kind.spread {
                Spread::Relative(r) => (v * (1.0 - r), v * (1.0 + r)),
                Spread::Factor(k) => (v / k, v * k),
                Spread::Absolute(a) => (v - a, v + a),
                Spread::Unbounded => (f64::NEG_INFINITY, f64::INFINITY),
            };
            if lo > hi {
                std::mem::swap(&mut lo, &mut hi);
            }
            let (min, max) = var.range();
            lo = lo.max(min);
            hi = hi.min(max);
            let basis = match kind.spread {
                Spread::Relative(r) => format!("+/- {} % by kind", g(100.0 * r)),
                Spread::Factor(k) => format!("within a factor {} by kind", g(k)),
                Spread::Absolute(a) => format!("+/- {} {} by kind", g(a), var.unit),
                Spread::Unbounded => "its bounds only".into(),
            };
            ranges.push(Range {
                name: name.clone(),
                kind: kind.name,
                unit: var.unit.clone(),
                nominal: v,
                lo,
                hi,
                basis,
            });
        };
        for p in effect_params {
            add(p, COEFFICIENT);
        }
        for p in &info.plant_parameters {
            if let Some(var) = info.var(p) {
                add(p, kind_of(var));
            }
        }
        Plausible { ranges }
    }

    /// Overrides (or adds) the range of `name`: LO .. HI in SI, stated where `basis` says.
    pub fn state(&mut self, info: &FmuInfo, base: &Settings, name: &str, lo: f64, hi: f64, basis: &str) {
        let nominal = value_of(info, base, name).unwrap_or(0.0);
        let unit = info.var(name).map(|v| v.unit.clone()).unwrap_or_default();
        let r = Range { name: name.into(), kind: "stated", unit, nominal, lo, hi, basis: basis.into() };
        match self.ranges.iter_mut().find(|r| r.name == name) {
            Some(old) => *old = Range { kind: old.kind, ..r },
            None => self.ranges.push(r),
        }
    }

    pub fn range(&self, name: &str) -> Option<&Range> {
        self.ranges.iter().find(|r| r.name == name)
    }

    /// The values of `estimate` (FMI names) outside their plausible ranges; a margin of 1e-9 of
    /// the value keeps a fit that stops on a bound inside.
    pub fn check<'a>(&self, estimate: impl IntoIterator<Item = (&'a String, &'a f64)>) -> Vec<Implausible> {
        estimate
            .into_iter()
            .filter_map(|(n, &v)| {
                let r = self.range(n)?;
                let tol = 1e-9 * v.abs();
                (v < r.lo - tol || v > r.hi + tol).then(|| Implausible {
                    name: n.clone(),
                    value: v,
                    nominal: r.nominal,
                    lo: r.lo,
                    hi: r.hi,
                    kind: r.kind,
                    unit: r.unit.clone(),
                    basis: r.basis.clone(),
                })
            })
            .collect()
    }
}

/// `LO:HI` in SI (either side may be empty: unbounded there); LO <= HI.
pub fn parse_range(text: &str) -> Result<(f64, f64), String> {
    let (a, b) = text.split_once(':').ok_or_else(|| format!("\"{text}\": expected LO:HI"))?;
    let num = |s: &str, inf: f64| -> Result<f64, String> {
        let s = s.trim();
        if s.is_empty() {
            return Ok(inf);
        }
        s.parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| format!("\"{s}\" is not a number"))
    };
    let (lo, hi) = (num(a, f64::NEG_INFINITY)?, num(b, f64::INFINITY)?);
    if lo > hi {
        return Err(format!("\"{text}\": LO is above HI"));
    }
    Ok((lo, hi))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn crane() -> FmuInfo {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription/eha_crane.xml");
        FmuInfo::parse(Path::new(path), &std::fs::read_to_string(path).unwrap()).unwrap()
    }

    fn ddh() -> FmuInfo {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription/ddh.xml");
        FmuInfo::parse(Path::new(path), &std::fs::read_to_string(path).unwrap()).unwrap()
    }

    #[test]
    fn kinds_follow_the_unit_and_the_role() {
        let (c, d) = (crane(), ddh());
        let kind = |i: &FmuInfo, n: &str| kind_of(i.var(n).unwrap()).name;
        // The contract preset under its own names, and a generated plant under the spec's.
        assert_eq!(kind(&c, "d_piston"), "geometry");
        assert_eq!(kind(&d, "cylinder.d_piston"), "geometry");
        assert_eq!(kind(&d, "boom.angle_B"), "geometry");
        assert_eq!(kind(&d, "gearbox.ratio"), "geometry");
        assert_eq!(kind(&c, "D_A_rev"), "displacement");
        assert_eq!(kind(&d, "pump_A.D"), "displacement");
        assert_eq!(kind(&c, "cv_crack"), "valve setting");
        assert_eq!(kind(&d, "relief_A.p_set"), "valve setting");
        assert_eq!(kind(&c, "V_A0"), "volume");
        assert_eq!(kind(&d, "accumulator.V_gas"), "volume");
        assert_eq!(kind(&c, "B_pump"), "coefficient");
        assert_eq!(kind(&c, "K_leak_A"), "coefficient");
        assert_eq!(kind(&d, "friction.F_c"), "coefficient");
        assert_eq!(kind(&c, "x0"), "initial state");
        assert_eq!(kind(&c, "p_R0"), "initial state");
        assert_eq!(kind(&c, "beta"), "bulk modulus");
        assert_eq!(kind(&d, "fluid.density"), "density");
    }

    #[test]
    fn ranges_are_around_the_stated_value_and_within_the_bounds() {
        let c = crane();
        let base: Settings = vec![("d_piston".into(), 0.05)];
        let p = Plausible::of(&c, &base);
        let r = p.range("d_piston").unwrap();
        assert!((r.lo - 0.049).abs() < 1e-12 && (r.hi - 0.051).abs() < 1e-12, "{r:?}");
        let v = value_of(&c, &base, "V_A0").unwrap();
        let r = p.range("V_A0").unwrap();
        assert!((r.lo - 0.7 * v).abs() < 1e-9 * v && (r.hi - 1.3 * v).abs() < 1e-9 * v);
        // 4 % off the stated diameter is implausible, 1 % is not.
        let out = p.check([(&"d_piston".to_string(), &0.052), (&"V_A0".to_string(), &(1.2 * v))]);
        assert_eq!(out.len(), 1);
        assert_eq!(out[0].name, "d_piston");
        assert!(p.check([(&"d_piston".to_string(), &0.0505)]).is_empty());
        // Unknown names (a sensor's, an effect's that is off) have no range.
        assert!(p.check([(&"sensor.p_A.offset".to_string(), &1e9)]).is_empty());
    }

    #[test]
    fn a_stated_range_overrides_the_kind() {
        let c = crane();
        let mut p = Plausible::of(&c, &Settings::new());
        let v = value_of(&c, &Settings::new(), "d_piston").unwrap();
        p.state(&c, &Settings::new(), "d_piston", 0.5 * v, 2.0 * v, "--plausible");
        assert!(p.check([(&"d_piston".to_string(), &(1.5 * v))]).is_empty());
        let out = p.check([(&"d_piston".to_string(), &(2.5 * v))]);
        assert_eq!(out[0].basis, "--plausible");
        assert_eq!(out[0].kind, "geometry");
    }

    #[test]
    fn ranges_parse_with_open_ends_and_refuse_nonsense() {
        assert_eq!(parse_range("1e-3:2e-3").unwrap(), (1e-3, 2e-3));
        assert_eq!(parse_range(":5").unwrap(), (f64::NEG_INFINITY, 5.0));
        assert_eq!(parse_range("-2:").unwrap(), (-2.0, f64::INFINITY));
        assert!(parse_range("3:1").unwrap_err().contains("LO is above HI"));
        assert!(parse_range("abc").unwrap_err().contains("LO:HI"));
        assert!(parse_range("1:x").unwrap_err().contains("not a number"));
    }
}
