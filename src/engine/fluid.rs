//! The oil, uniform over a plant: its parameters (`fluid.<name>`) and its effects
//! (`fluid.<effect>.<name>`): air entrained in it, and its heating by the plant's losses, which
//! thins it. The temperature, where a plant has one, is a state; viscosity-dependent effects of
//! the components follow it.

use serde::{Deserialize, Serialize};

use super::library::FluidState;
use crate::meta::params::{Bound, Fit, ParamSpec};
use crate::physics::fluid::nykanen_bulk_modulus;
use crate::physics::viscosity::{OilDensity, Walther};

pub const BETA_OIL: usize = 0;
pub const DENSITY: usize = 1;
pub const EXPANSION: usize = 2;
pub const TEMPERATURE: usize = 3;
pub const NU_1: usize = 4;
pub const T_1: usize = 5;
pub const NU_2: usize = 6;
pub const T_2: usize = 7;

/// The oil's parameters, `fluid.<name>`.
pub const FLUID: &[ParamSpec] = &[
    ParamSpec::shape("beta_oil", "Pa", 1.5e9, Bound::Within(1e7, 1e10), "bulk modulus of the oil without air"),
    ParamSpec::shape("density", "kg/m3", 870.0, Bound::Within(500.0, 2000.0), "oil density at the reference temperature"),
    ParamSpec::fixed("expansion", "1/K", 7e-4, Bound::Within(0.0, 0.01), "volumetric thermal expansion of the oil"),
    ParamSpec::shape(
        "temperature",
        "K",
        313.15,
        Bound::Within(200.0, 500.0),
        "reference temperature: the oil's, unless it heats, and the one at which the viscosity-dependent coefficients hold",
    ),
    ParamSpec::fixed("nu_1", "m2/s", 46e-6, Bound::Within(1e-6, 1e-2), "kinematic viscosity at T_1 (ASTM D341 through two points)"),
    ParamSpec::fixed("T_1", "K", 313.15, Bound::Within(200.0, 500.0), "temperature of nu_1"),
    ParamSpec::fixed("nu_2", "m2/s", 6.8e-6, Bound::Within(1e-6, 1e-2), "kinematic viscosity at T_2"),
    ParamSpec::fixed("T_2", "K", 373.15, Bound::Within(200.0, 500.0), "temperature of nu_2"),
];

/// An effect of the oil itself (`fluid.<name>.*`).
pub struct FluidEffect {
    pub name: &'static str,
    pub description: &'static str,
    pub params: &'static [ParamSpec],
}

pub const ENTRAINED_AIR: usize = 0;
pub const HEATING: usize = 1;

pub const X0: usize = 0;
pub const N_AIR: usize = 1;
pub const P_REF: usize = 2;

pub const INV_C: usize = 0;
pub const R_TH: usize = 1;
pub const T_SUR: usize = 2;
pub const T0: usize = 3;

pub static FLUID_EFFECTS: &[FluidEffect] = &[
    FluidEffect {
        name: "entrained_air",
        description: "entrained air in the oil (Nykanen bulk modulus, floored at 1e-3 beta_oil)",
        params: &[
            ParamSpec {
                name: "X0",
                unit: "1",
                default: 0.02,
                bound: Bound::Within(0.0, 0.5),
                description: "volume fraction of free air at p_ref",
                fit: Fit::Magnitude,
            },
            ParamSpec::fixed("n_air", "1", 1.4, Bound::Within(1.0, 1.67), "polytropic exponent of the air"),
            ParamSpec::fixed(
                "p_ref",
                "Pa",
                1e5,
                Bound::Within(1e4, 1e6),
                "absolute pressure at which X0 is given",
            ),
        ],
    },
    FluidEffect {
        name: "heating",
        description:
            "oil heated by the plant's losses: C dT/dt = P_loss - (T - T_sur)/R_th; it thins (ASTM D341)",
        params: &[
            // 200 J/K is an accelerated test (a tenth of a litre of oil, no housing): the
            // temperature moves within a minute. A unit with its housing is nearer 5 kJ/K.
            ParamSpec {
                name: "inv_C",
                unit: "K/J",
                default: 5e-3,
                bound: Bound::Within(0.0, 1.0),
                description:
                    "inverse heat capacity 1/C of the oil and the parts it heats (0: the oil keeps T0)",
                fit: Fit::Magnitude,
            },
            // Not estimated by default: a run shorter than R_th C hardly shows it.
            ParamSpec::fixed(
                "R_th",
                "K/W",
                1.0,
                Bound::Within(1e-4, 1e4),
                "thermal resistance from the oil to the surroundings",
            ),
            ParamSpec::fixed(
                "T_sur",
                "K",
                313.15,
                Bound::Within(200.0, 500.0),
                "temperature of the surroundings",
            ),
            ParamSpec::fixed("T0", "K", 313.15, Bound::Within(200.0, 500.0), "initial oil temperature"),
        ],
    },
];

/// A fluid effect as configured: its switch and its parameter values.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FluidEffectSetting {
    pub enabled: bool,
    pub values: Vec<f64>,
}

impl FluidEffectSetting {
    pub fn defaults(e: &FluidEffect) -> Self {
        Self { enabled: false, values: e.params.iter().map(|p| p.default).collect() }
    }
}

/// The oil of a plant: parameters and effects.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Fluid {
    pub params: Vec<f64>,
    /// One per `FLUID_EFFECTS`, in its order.
    pub effects: Vec<FluidEffectSetting>,
}

impl Default for Fluid {
    fn default() -> Self {
        Self {
            params: FLUID.iter().map(|p| p.default).collect(),
            effects: FLUID_EFFECTS.iter().map(FluidEffectSetting::defaults).collect(),
        }
    }
}

impl Fluid {
    pub fn heating(&self) -> Option<&[f64]> {
        let h = &self.effects[HEATING];
        h.enabled.then_some(&h.values[..])
    }

    /// The viscosity law, ASTM D341 through the two datasheet points.
    pub fn walther(&self) -> Result<Walther, String> {
        let f = &self.params;
        Walther::from_two_points(f[T_1], f[NU_1], f[T_2], f[NU_2])
            .map_err(|e| format!("fluid viscosity: {e}"))
    }

    fn density_law(&self) -> OilDensity {
        let f = &self.params;
        OilDensity { rho_ref: f[DENSITY], t_ref: f[TEMPERATURE], alpha: f[EXPANSION] }
    }

    /// The oil at absolute temperature `t`, with the viscosity law `w` (from `walther`).
    pub fn state_at(&self, w: &Walther, t: f64) -> FluidState {
        let t_ref = self.params[TEMPERATURE];
        let rho = self.density_law();
        let nu = w.kinematic(t);
        let mu = nu * rho.at(t);
        let fluidity = if t == t_ref { 1.0 } else { w.kinematic(t_ref) * rho.at(t_ref) / mu };
        FluidState { density: rho.at(t), viscosity: mu, kinematic_viscosity: nu, temperature: t, fluidity }
    }

    /// The oil's effective bulk modulus at absolute pressure `p`: the oil's, or with entrained
    /// air Nykanen's, floored at 1e-3 of the oil's (where the air would take it to nothing).
    #[inline]
    pub fn bulk_modulus(&self, p: f64) -> f64 {
        let beta = self.params[BETA_OIL];
        let air = &self.effects[ENTRAINED_AIR];
        if !air.enabled {
            return beta;
        }
        let v = &air.values;
        nykanen_bulk_modulus(p, v[X0], beta, v[N_AIR], v[P_REF]).max(1e-3 * beta)
    }
}

/// dT/dt of the lumped heating effect with parameters `h` at temperature `t` and loss `p_loss`.
pub fn heating_rate(h: &[f64], t: f64, p_loss: f64) -> f64 {
    h[INV_C] * (p_loss - heat_shed(h, t))
}

/// Heat the lumped effect sheds to the surroundings at temperature `t`, W.
pub fn heat_shed(h: &[f64], t: f64) -> f64 {
    (t - h[T_SUR]) / h[R_TH]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_air_no_heat_is_the_oil() {
        let f = Fluid::default();
        assert_eq!(f.bulk_modulus(1e6), 1.5e9);
        let w = f.walther().unwrap();
        let s = f.state_at(&w, 313.15);
        assert_eq!(s.fluidity, 1.0);
        // ISO VG 46 at 40 degC, 870 kg/m^3: mu = 0.04002 Pa s.
        assert!((s.viscosity - 0.04002).abs() < 1e-9);
    }

    #[test]
    fn air_softens_the_oil_and_is_floored() {
        let mut f = Fluid::default();
        f.effects[ENTRAINED_AIR].enabled = true;
        let b = f.bulk_modulus(1e5);
        // X0 = 0.02 at p_ref: about N p0 / X0 = 7 MPa.
        assert!(b < 1e7 && b > 5e6, "{b}");
        assert_eq!(f.bulk_modulus(-1e6), f.bulk_modulus(1e3).max(1.5e6));
    }

    #[test]
    fn warmer_oil_is_more_fluid() {
        // ISO VG 46 at 60 degC: 20.6227 cSt (physics::viscosity); the density falls by
        // 1 + 7e-4 * 20 = 1.014, so mu(40)/mu(60) = 46 / 20.6227 * 1.014 = 2.26178.
        let f = Fluid::default();
        let s = f.state_at(&f.walther().unwrap(), 333.15);
        assert!((s.fluidity / (46.0 / 20.6227 * 1.014) - 1.0).abs() < 1e-5, "{}", s.fluidity);
    }

    #[test]
    fn heat_balance() {
        // C dT/dt = P_loss - (T - T_sur)/R_th: 50 W into 200 J/K at 10 K over the surroundings,
        // R_th = 1 K/W: (50 - 10) / 200 = 0.2 K/s.
        let h = &Fluid::default().effects[HEATING].values;
        assert!((heating_rate(h, 323.15, 50.0) - 0.2).abs() < 1e-12);
        assert!((heating_rate(h, 323.15, 0.0) + 0.05).abs() < 1e-12);
    }
}
