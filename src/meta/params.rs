//! Parameter metadata shared by components, effects and the plant: a name, an SI unit, a default,
//! the physically admissible range and a description, declared once next to the field it describes.

use std::fmt;

/// The admissible range of a parameter; anything outside is non-physical and rejected.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bound {
    Any,
    Positive,
    NonNegative,
    /// Closed interval [lo, hi].
    Within(f64, f64),
}

impl Bound {
    pub fn admits(self, value: f64) -> bool {
        value.is_finite()
            && match self {
                Bound::Any => true,
                Bound::Positive => value > 0.0,
                Bound::NonNegative => value >= 0.0,
                Bound::Within(lo, hi) => (lo..=hi).contains(&value),
            }
    }
}

impl fmt::Display for Bound {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Bound::Any => write!(f, "finite"),
            Bound::Positive => write!(f, "> 0"),
            Bound::NonNegative => write!(f, ">= 0"),
            Bound::Within(lo, hi) => write!(f, "within [{lo}, {hi}]"),
        }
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
    /// Checks a value against the bound; the message names the parameter, the value and the rule.
    pub fn check(&self, value: f64) -> Result<(), String> {
        if self.bound.admits(value) {
            Ok(())
        } else {
            Err(format!(
                "{} = {value} is not admissible: must be {} ({})",
                self.name, self.bound, self.description
            ))
        }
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
