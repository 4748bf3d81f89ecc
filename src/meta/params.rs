//! Parameter metadata shared by components, effects and the plant: a name, an SI unit, a default,
//! the physically admissible range and a description, declared once next to the field it describes.

/// The admissible range of a parameter; anything outside is non-physical and rejected. Besides
/// the sign, `Any`, `Positive` and `NonNegative` keep a value within the physical limit of its
/// unit (`units::limit`); `Within` is the range itself.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bound {
    Any,
    Positive,
    NonNegative,
    /// Closed interval [lo, hi].
    Within(f64, f64),
}

/// The closed range [min, max] a value of `unit` may take under `bound` (Positive also excludes
/// its min, 0).
pub fn range(bound: Bound, unit: &str) -> (f64, f64) {
    let l = super::units::limit(unit);
    match bound {
        Bound::Any => (-l, l),
        Bound::Positive | Bound::NonNegative => (0.0, l),
        Bound::Within(lo, hi) => (lo, hi),
    }
}

/// Whether `value` of `unit` lies in the range `bound` gives it.
pub fn admits(bound: Bound, unit: &str, value: f64) -> bool {
    let (lo, hi) = range(bound, unit);
    value.is_finite() && (lo..=hi).contains(&value) && !(bound == Bound::Positive && value == 0.0)
}

/// How a range reads in a message.
fn describe_range(bound: Bound, unit: &str) -> String {
    let (lo, hi) = range(bound, unit);
    match bound {
        Bound::Positive => format!("> 0 and <= {hi} {unit}"),
        _ => format!("within [{lo}, {hi}] {unit}"),
    }
}

/// How a parameter takes part in fitting a model to measurements.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fit {
    /// The size of an effect: zero means the effect is absent.
    Magnitude,
    /// Shapes the law; estimated together with the magnitude.
    Shape,
    /// A numerical regularisation (e.g. the velocity that smooths a sign): not estimated.
    Fixed,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamSpec {
    pub name: &'static str,
    pub unit: &'static str,
    pub default: f64,
    pub bound: Bound,
    pub description: &'static str,
    pub fit: Fit,
}

impl ParamSpec {
    /// A physical parameter the diagnosis may estimate (`Fit::Shape`).
    pub const fn shape(
        name: &'static str,
        unit: &'static str,
        default: f64,
        bound: Bound,
        description: &'static str,
    ) -> ParamSpec {
        ParamSpec { name, unit, default, bound, description, fit: Fit::Shape }
    }

    /// A numerical or given parameter the diagnosis leaves alone (`Fit::Fixed`).
    pub const fn fixed(
        name: &'static str,
        unit: &'static str,
        default: f64,
        bound: Bound,
        description: &'static str,
    ) -> ParamSpec {
        ParamSpec { name, unit, default, bound, description, fit: Fit::Fixed }
    }

    /// Checks a value against the range; the message names the parameter, the value and the rule.
    pub fn check(&self, value: f64) -> Result<(), String> {
        if self.admits(value) {
            Ok(())
        } else {
            Err(format!(
                "{} = {value} is not admissible: must be {} ({})",
                self.name,
                describe_range(self.bound, self.unit),
                self.description
            ))
        }
    }

    pub fn admits(&self, value: f64) -> bool {
        admits(self.bound, self.unit, value)
    }

    /// The range [min, max] of the parameter.
    pub fn range(&self) -> (f64, f64) {
        range(self.bound, self.unit)
    }
}

/// Declares a struct of f64 parameters together with its defaults and its `SPECS` table, so that
/// a name, its unit and its default are written exactly once.
#[macro_export]
macro_rules! parameters {
    (
        $(#[$meta:meta])*
        pub struct $name:ident {
            $( $(#[$fmeta:meta])* $field:ident : $unit:literal = $default:expr, $bound:expr, $desc:literal; )*
        }
    ) => {
        $(#[$meta])*
        #[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
        #[allow(non_snake_case)]
        pub struct $name { $( $(#[$fmeta])* pub $field: f64, )* }

        impl Default for $name {
            fn default() -> Self { Self { $( $field: $default, )* } }
        }

        #[allow(dead_code)]
        impl $name {
            pub const SPECS: &'static [$crate::meta::params::ParamSpec] = &[
                $( $crate::meta::params::ParamSpec {
                    name: stringify!($field), unit: $unit, default: $default, bound: $bound, description: $desc,
                    fit: $crate::meta::params::Fit::Shape,
                }, )*
            ];
            /// The value of parameter `i` in the order of `SPECS`.
            pub fn get(&self, i: usize) -> f64 { [$( self.$field ),*][i] }
            /// Sets parameter `i` in the order of `SPECS` (unchecked; see `ParamSpec::check`).
            pub fn set(&mut self, i: usize, value: f64) { let fields = [$( &mut self.$field ),*]; *fields[i] = value; }
        }
    };
}
