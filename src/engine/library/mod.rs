//! The component types a plant description may use. Each type is one file: its ports, its
//! parameters, the sites where effects of the effect library may act (`physics::effects`), its
//! inputs, outputs and internal states, and the law that turns port values into flows, torques and
//! forces. A type's special part in the network (a boundary, a speed source, a rigid link, a
//! reservoir that holds its node's pressure) is its `role`. Adding a component type means adding a
//! file and one line to `TYPES`.

use crate::meta::params::{Bound, Fit, ParamSpec};
use crate::physics::effects::{self, Point, Site, LIBRARY};

mod accumulator;
mod boom;
mod cylinder;
mod drives;
mod electric;
mod hose;
mod load_holding;
mod machine;
mod servo;
mod valves;

/// The physical domain of a port; ports of one connection share it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Domain {
    /// Pressure (Pa) and volume flow (m^3/s).
    Hydraulic,
    /// Angular speed (rad/s) and torque (N m).
    Rotational,
    /// Position (m), velocity (m/s) and force (N).
    Translational,
}

impl Domain {
    pub fn name(self) -> &'static str {
        match self {
            Domain::Hydraulic => "hydraulic",
            Domain::Rotational => "rotational",
            Domain::Translational => "translational",
        }
    }
}

#[derive(Clone, Copy, Debug)]
pub struct PortDecl {
    pub name: &'static str,
    pub domain: Domain,
    pub description: &'static str,
}

/// An input, output or internal state of a component.
#[derive(Clone, Copy, Debug)]
pub struct SignalDecl {
    pub name: &'static str,
    pub unit: &'static str,
    pub description: &'static str,
}

/// A parameter; `required` ones have no default and must be given in the description.
#[derive(Clone, Copy, Debug)]
pub struct ParamDecl {
    pub spec: ParamSpec,
    pub required: bool,
}

/// A choice between alternatives, made in the description (it changes the equations and the
/// variables, so it is not an FMU parameter). Without a `default`, the description must choose.
#[derive(Clone, Copy, Debug)]
pub struct OptionDecl {
    pub name: &'static str,
    pub choices: &'static [&'static str],
    pub description: &'static str,
    pub default: Option<usize>,
}

/// The part a component type plays in the network beyond its law.
#[derive(Clone, Copy, Debug)]
pub enum Role {
    Plain,
    /// Fixes the pressure of the node at its port 0 to its parameter 0 (the node has no state).
    Tank,
    /// Imposes the speed of the body at its port 0 (its input 0); the network writes its
    /// outputs 0 and 1: the torque or force that holds the speed, and the power.
    SpeedSource,
    /// Joins the bodies at its ports 0 and 1 rigidly: w_1 = parameter 0 times w_0.
    RigidLink,
    /// Holds the pressure of the node at its port 0: its state 0 is the oil volume it holds,
    /// which the node's net inflow fills; the pressure follows from the parameters and that
    /// volume. The node then has no pressure state, and nothing else adds volume to it.
    Reservoir {
        pressure: fn(&[f64], f64) -> f64,
    },
}

/// What a component sees at one instant.
pub struct Ctx<'a> {
    /// Parameter values in the order of the type's `params`.
    pub p: &'a [f64],
    /// The chosen alternative of each option, as an index into its `choices`.
    pub options: &'a [usize],
    pub u: &'a [f64],
    /// Internal states: the type's, then those of the effects with states of their own, term
    /// after term (empty before the states exist: such an effect then sees them at 0).
    pub s: &'a [f64],
    /// What each port sees.
    pub ports: &'a [PortIn],
    pub fluid: &'a FluidState,
    /// The effects this component carries, with their switches, and the indices of those on.
    pub terms: &'a [TermSetting],
    pub active: &'a [usize],
}

/// What a port sees: pressure (hydraulic), speed (rotational: rad/s, translational: m/s) and,
/// for translational ports, position.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PortIn {
    pub p: f64,
    pub w: f64,
    pub x: f64,
}

/// What a component gives through a port. Every field starts at zero.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PortOut {
    /// Flow into the connected node, m^3/s.
    pub flow: f64,
    /// Volume the component adds to the node, m^3.
    pub volume: f64,
    /// Extra compliance dV/dp at the node (an accumulator's gas), m^3/Pa.
    pub compliance: f64,
    /// Torque or force on what the port is connected to, in the port's positive direction.
    pub effort: f64,
    /// Inertia (kg m^2) or mass (kg) the port adds.
    pub inertia: f64,
}

/// The oil where a component sits (uniform over the plant).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FluidState {
    pub density: f64,
    /// Dynamic viscosity, Pa s.
    pub viscosity: f64,
    pub kinematic_viscosity: f64,
    /// Absolute temperature, K.
    pub temperature: f64,
    /// mu_ref / mu: how much more freely the oil flows than at the fluid's reference temperature
    /// (the temperature at which viscosity-dependent coefficients are given); 1 there.
    pub fluidity: f64,
}

/// An effect of the library as configured on a component: its switch and parameter values.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TermSetting {
    /// Index into `physics::effects::LIBRARY`.
    pub term: usize,
    /// Where on the component it acts (one of the type's sites the effect applies at).
    pub site: Site,
    pub enabled: bool,
    pub values: Vec<f64>,
    /// Where its own states start, counted back from the end of its component's states (the
    /// effects' states are the last); kept by `Component::switched`.
    #[serde(skip)]
    pub states_from_end: usize,
}

impl TermSetting {
    /// The effect `term` of the library on a component of type `ty`, if it applies there.
    pub fn new(ty: &ComponentType, term: usize, enabled: bool, values: Vec<f64>) -> Option<Self> {
        LIBRARY.get(term)?.site_in(ty.sites).map(|site| TermSetting {
            term,
            site,
            enabled,
            values,
            states_from_end: 0,
        })
    }

    pub fn effect(&self) -> &'static effects::Effect {
        LIBRARY[self.term]
    }
}

/// What a component contributes. Every slice starts at zero.
pub struct Out<'a> {
    /// What it gives through each port.
    pub ports: &'a mut [PortOut],
    /// The rates of `Ctx::s`; `sum_terms` writes those of the effects that are on.
    pub ds: &'a mut [f64],
    pub y: &'a mut [f64],
    /// Per configured effect: its output (its flow, torque or force; 0 when off) and the part of
    /// it that the oil's viscosity change makes.
    pub term_y: &'a mut [f64],
    /// What the component exchanges with the world outside the network (0 by default).
    pub power: &'a mut Power,
}

/// Power a component exchanges outside its ports, W. Its loss is what its ports take in plus
/// `supplied` minus `delivered` minus `storing`, so a component needs to state only these.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Power {
    /// From a source into the plant (a drive; negative when it regenerates).
    pub supplied: f64,
    /// From the plant to an external load (negative when the load drives the plant).
    pub delivered: f64,
    /// Rate of energy the component keeps (a boom's height, a spring).
    pub storing: f64,
}

pub struct ComponentType {
    pub name: &'static str,
    pub description: &'static str,
    pub ports: &'static [PortDecl],
    pub params: &'static [ParamDecl],
    pub options: &'static [OptionDecl],
    /// Inputs; `has_input` may drop some depending on the options.
    pub inputs: &'static [SignalDecl],
    pub outputs: &'static [SignalDecl],
    /// Internal states with their nominal magnitudes (for the error tolerance).
    pub states: &'static [(SignalDecl, f64)],
    /// Where effects of the library may act on this type.
    pub sites: &'static [Site],
    pub role: Role,
    /// Whether its losses heat the oil (a thermal model sums them); end stops heat themselves.
    pub heats_oil: bool,
    /// Whether input `i` exists for the chosen options.
    pub has_input: fn(&[usize], usize) -> bool,
    /// Checks relations between parameters; the message names them.
    pub check: fn(&[f64], &[usize]) -> Result<(), String>,
    /// Initial internal states, from the parameters, inputs and the ports' initial values.
    pub initial: fn(&Ctx, &mut [f64]),
    /// An initial pressure this component sets for the node at one of its ports, from the other
    /// initial values (a cylinder at rest under its load): (port, pressure).
    pub settle: fn(&Ctx) -> Option<(usize, f64)>,
    /// Checks the initial values its ports see (a reservoir cannot start below its precharge).
    pub check_start: fn(&Ctx) -> Result<(), String>,
    pub eval: fn(&Ctx, &mut Out),
    /// Event indicators of the law's kinks (Model Exchange: an importer's integrator stops where
    /// one changes sign instead of grinding across the kink): how many, and their values, each
    /// crossing zero at a kink (a valve cracking, a rod reaching a stop). docs/fmi.md lists which
    /// laws have them and why the others do not.
    pub indicators: usize,
    pub indicator: fn(&Ctx, &mut [f64]),
}

pub fn all_inputs(_: &[usize], _: usize) -> bool {
    true
}

pub fn no_check(_: &[f64], _: &[usize]) -> Result<(), String> {
    Ok(())
}

pub fn zero_initial(_: &Ctx, s: &mut [f64]) {
    s.iter_mut().for_each(|x| *x = 0.0);
}

pub fn no_settle(_: &Ctx) -> Option<(usize, f64)> {
    None
}

pub fn no_start_check(_: &Ctx) -> Result<(), String> {
    Ok(())
}

/// Shorthands for the parameter tables.
pub const fn required(
    name: &'static str,
    unit: &'static str,
    bound: Bound,
    description: &'static str,
) -> ParamDecl {
    ParamDecl {
        spec: ParamSpec { name, unit, default: f64::NAN, bound, description, fit: Fit::Shape },
        required: true,
    }
}

pub const fn optional(
    name: &'static str,
    unit: &'static str,
    default: f64,
    bound: Bound,
    description: &'static str,
) -> ParamDecl {
    ParamDecl {
        spec: ParamSpec { name, unit, default, bound, description, fit: Fit::Shape },
        required: false,
    }
}

/// A numerical regularisation: has a default and is never a candidate for fitting.
pub const fn numerical(
    name: &'static str,
    unit: &'static str,
    default: f64,
    bound: Bound,
    description: &'static str,
) -> ParamDecl {
    ParamDecl {
        spec: ParamSpec { name, unit, default, bound, description, fit: Fit::Fixed },
        required: false,
    }
}

pub const fn port(name: &'static str, domain: Domain, description: &'static str) -> PortDecl {
    PortDecl { name, domain, description }
}

pub const fn signal(name: &'static str, unit: &'static str, description: &'static str) -> SignalDecl {
    SignalDecl { name, unit, description }
}

/// Every component type, by the name a description uses.
pub static TYPES: &[&ComponentType] = &[
    &valves::TANK,
    &valves::VOLUME,
    &valves::CHECK_VALVE,
    &valves::RELIEF_VALVE,
    &valves::ORIFICE,
    &valves::ON_OFF_VALVE,
    &valves::LAMINAR_LEAK,
    &hose::HOSE,
    &accumulator::ACCUMULATOR,
    &accumulator::GAS_RESERVOIR,
    &machine::PUMP,
    &machine::MOTOR,
    &machine::VARIABLE_PUMP,
    &cylinder::CYLINDER,
    &cylinder::END_STOPS,
    &cylinder::LUGRE_FRICTION,
    &boom::BOOM,
    &drives::SPEED_DRIVE,
    &drives::TORQUE_DRIVE,
    &drives::INERTIA,
    &drives::GEARBOX,
    &drives::ROTARY_FRICTION,
    &servo::SERVO_MOTOR,
    &electric::PMSM_DRIVE,
    &load_holding::PILOT_CHECK_VALVE,
    &load_holding::LOAD_HOLDING_VALVE,
];

pub fn find(name: &str) -> Option<usize> {
    TYPES.iter().position(|t| t.name == name)
}

impl ComponentType {
    /// What a type has unless it says otherwise: no parameters, options, signals, states or
    /// sites; a plain role; its losses heat the oil; every input present; no cross-parameter
    /// check; states starting at zero; no law.
    pub const DEFAULT: ComponentType = ComponentType {
        name: "",
        description: "",
        ports: &[],
        params: &[],
        options: &[],
        inputs: &[],
        outputs: &[],
        states: &[],
        sites: &[],
        role: Role::Plain,
        heats_oil: true,
        has_input: all_inputs,
        check: no_check,
        initial: zero_initial,
        settle: no_settle,
        check_start: no_start_check,
        eval: |_, _| {},
        indicators: 0,
        indicator: |_, _| {},
    };

    pub fn port(&self, name: &str) -> Option<usize> {
        self.ports.iter().position(|p| p.name == name)
    }

    pub fn param(&self, name: &str) -> Option<usize> {
        self.params.iter().position(|p| p.spec.name == name)
    }

    pub fn option(&self, name: &str) -> Option<usize> {
        self.options.iter().position(|o| o.name == name)
    }

    /// The library's effects that may act on this type, by index into `LIBRARY`.
    pub fn effects(&self) -> impl Iterator<Item = usize> + '_ {
        (0..LIBRARY.len()).filter(|&i| LIBRARY[i].applies_at(self.sites))
    }

    /// The effect `name` of the library, if it may act on this type.
    pub fn effect(&self, name: &str) -> Option<usize> {
        effects::find(name).filter(|&i| LIBRARY[i].applies_at(self.sites))
    }
}

/// A flow `q` from port 0 to port 1 of a two-port element.
pub fn through(o: &mut Out, q: f64) {
    o.ports[0].flow = -q;
    o.ports[1].flow = q;
}

/// What the effects of a two-port hydraulic component see: dp = p_a - p_b, nothing moving.
pub fn across_ports(c: &Ctx) -> Point {
    let (p_a, p_b) = (c.ports[0].p, c.ports[1].p);
    Point {
        dp: p_a - p_b,
        p_a,
        p_b,
        mu: c.fluid.viscosity,
        temperature: c.fluid.temperature,
        ..Point::default()
    }
}

/// The component's effects that are on, at point `at`, summed per site (index `Site as usize`);
/// each one's output and viscosity share go into `o.term_y`, and the rates of its own states into
/// `o.ds` (those of the effects that are off are not written: `Simulation::value` reads
/// their outputs as 0, and their states hold).
#[inline]
pub fn sum_terms(ctx: &Ctx, o: &mut Out, at: &Point) -> [f64; effects::SITES] {
    let mut sums = [0.0; effects::SITES];
    let (term_y, rates) = (&mut *o.term_y, &mut *o.ds);
    for &k in ctx.active {
        let t = &ctx.terms[k];
        let e = LIBRARY[t.term];
        let y = match e.law {
            effects::Law::Static(law) => law(&t.values, at),
            effects::Law::Dynamic { states, law } => {
                let first = ctx.s.len().checked_sub(t.states_from_end);
                let span = first.map(|f| f..f + states.len());
                match (span.clone().and_then(|r| ctx.s.get(r)), span.and_then(|r| rates.get_mut(r))) {
                    (Some(s), Some(ds)) => law(&t.values, at, s, ds),
                    _ => {
                        let (zero, mut ds) = ([0.0; MAX_EFFECT_STATES], [0.0; MAX_EFFECT_STATES]);
                        let n = states.len();
                        law(&t.values, at, &zero[..n], &mut ds[..n])
                    }
                }
            }
        };
        let (v, visc) = effects::scaled(e, y, ctx.fluid.fluidity);
        term_y[2 * k] = v;
        term_y[2 * k + 1] = visc;
        sums[t.site as usize] += v;
    }
    sums
}

/// The most states an effect of the library has.
const MAX_EFFECT_STATES: usize = 4;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn components_md_documents_every_type_its_parameters_and_effects() {
        let doc = include_str!("../../../docs/components.md");
        for t in TYPES {
            let row = doc
                .lines()
                .find(|l| {
                    l.starts_with("| `")
                        && l.split('|').nth(1).is_some_and(|c| c.contains(&format!("`{}`", t.name)))
                })
                .unwrap_or_else(|| panic!("docs/components.md has no row for component type {}", t.name));
            for p in t.params {
                assert!(
                    row.contains(&format!("`{}`", p.spec.name)),
                    "docs/components.md: the row of {} lacks {}",
                    t.name,
                    p.spec.name
                );
            }
            for s in t.inputs.iter().chain(t.outputs) {
                assert!(
                    row.contains(&format!("`{}`", s.name)),
                    "docs/components.md: the row of {} lacks {}",
                    t.name,
                    s.name
                );
            }
            for e in t.effects() {
                let name = LIBRARY[e].name;
                assert!(doc.contains(&format!("`{name}`")), "docs/components.md lacks effect {name}");
            }
        }
    }

    #[test]
    fn the_effects_states_fit_sum_terms_stand_in() {
        // `sum_terms` gives an effect zeros for its states where the caller has none.
        for e in LIBRARY {
            assert!(e.states().len() <= MAX_EFFECT_STATES, "{} has {} states", e.name, e.states().len());
        }
    }

    #[test]
    fn declarations_are_consistent() {
        for t in TYPES {
            for (i, p) in t.params.iter().enumerate() {
                assert!(
                    t.params[i + 1..].iter().all(|q| q.spec.name != p.spec.name),
                    "{}.{}",
                    t.name,
                    p.spec.name
                );
                assert!(p.required || p.spec.admits(p.spec.default), "{}.{} default", t.name, p.spec.name);
            }
            for o in t.options {
                assert!(o.default.is_none_or(|d| d < o.choices.len()), "{}.{} default", t.name, o.name);
            }
        }
    }
}
