//! The component types a plant description may use. Each type is one file: its ports, its
//! parameters, its optional loss terms (the "effects" of that component, each with a switch),
//! its inputs, outputs and internal states, and the law that turns port values into flows,
//! torques and forces. Adding a component type means adding a file and one line to `TYPES`.

use crate::meta::params::{Bound, Fit, ParamSpec};

mod accumulator;
mod boom;
mod cylinder;
mod drives;
mod electric;
mod hose;
mod load_holding;
mod machine;
mod servo;
mod terms;
mod valves;

pub use terms::{TermDecl, TermKind, TermPoint};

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
/// variables, so it is not an FMU parameter).
#[derive(Clone, Copy, Debug)]
pub struct OptionDecl {
    pub name: &'static str,
    pub choices: &'static [&'static str],
    pub description: &'static str,
}

/// What a component sees at one instant.
pub struct Ctx<'a> {
    /// Parameter values in the order of the type's `params`.
    pub p: &'a [f64],
    /// The chosen alternative of each option, as an index into its `choices`.
    pub options: &'a [usize],
    pub u: &'a [f64],
    /// Internal states.
    pub s: &'a [f64],
    /// Per port: pressure (hydraulic), speed (rotational: rad/s, translational: m/s) and, for
    /// translational ports, position.
    pub port_p: &'a [f64],
    pub port_w: &'a [f64],
    pub port_x: &'a [f64],
    pub fluid: &'a FluidState,
    /// The loss terms this component has (in the description's order), with their switches.
    pub terms: &'a [TermSetting],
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
}

/// A loss term as configured: its declaration, its switch, its parameter values.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TermSetting {
    /// Index into the component type's `terms`.
    pub term: usize,
    pub enabled: bool,
    pub values: Vec<f64>,
}

/// What a component contributes. Every slice starts at zero.
pub struct Out<'a> {
    /// Flow into the connected node through each port, m^3/s.
    pub flow: &'a mut [f64],
    /// Volume the component adds to the node at each port, m^3.
    pub volume: &'a mut [f64],
    /// Extra compliance dV/dp at each port (an accumulator's gas), m^3/Pa.
    pub compliance: &'a mut [f64],
    /// Torque or force on what the port is connected to, in the port's positive direction.
    pub effort: &'a mut [f64],
    /// Inertia (kg m^2) or mass (kg) the port adds.
    pub inertia: &'a mut [f64],
    pub ds: &'a mut [f64],
    pub y: &'a mut [f64],
    /// The output of each configured term (its flow, torque or force; 0 when off).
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
    /// Rate of energy the component keeps (a boom's height).
    pub storing: f64,
}

pub struct ComponentType {
    pub name: &'static str,
    pub description: &'static str,
    pub ports: &'static [PortDecl],
    pub params: &'static [ParamDecl],
    pub options: &'static [OptionDecl],
    /// Inputs; `inputs_for` may drop some depending on the options.
    pub inputs: &'static [SignalDecl],
    pub outputs: &'static [SignalDecl],
    /// Internal states with their nominal magnitudes (for the error tolerance).
    pub states: &'static [(SignalDecl, f64)],
    pub terms: &'static [TermDecl],
    /// Whether input `i` exists for the chosen options.
    pub has_input: fn(&[usize], usize) -> bool,
    /// Checks relations between parameters; the message names them.
    pub check: fn(&[f64], &[usize]) -> Result<(), String>,
    /// Initial internal states from the parameters.
    pub initial: fn(&[f64], &mut [f64]),
    pub eval: fn(&Ctx, &mut Out),
}

pub fn all_inputs(_: &[usize], _: usize) -> bool {
    true
}

pub fn no_check(_: &[f64], _: &[usize]) -> Result<(), String> {
    Ok(())
}

pub fn zero_initial(_: &[f64], s: &mut [f64]) {
    s.iter_mut().for_each(|x| *x = 0.0);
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
    &machine::PUMP,
    &machine::MOTOR,
    &machine::VARIABLE_PUMP,
    &cylinder::CYLINDER,
    &cylinder::LUGRE_FRICTION,
    &boom::BOOM,
    &drives::SPEED_DRIVE,
    &drives::TORQUE_DRIVE,
    &drives::INERTIA,
    &drives::GEARBOX,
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
    /// terms; every input present; no cross-parameter check; states starting at zero; no law.
    pub const DEFAULT: ComponentType = ComponentType {
        name: "",
        description: "",
        ports: &[],
        params: &[],
        options: &[],
        inputs: &[],
        outputs: &[],
        states: &[],
        terms: &[],
        has_input: all_inputs,
        check: no_check,
        initial: zero_initial,
        eval: |_, _| {},
    };

    pub fn port(&self, name: &str) -> Option<usize> {
        self.ports.iter().position(|p| p.name == name)
    }

    pub fn param(&self, name: &str) -> Option<usize> {
        self.params.iter().position(|p| p.spec.name == name)
    }

    pub fn term(&self, name: &str) -> Option<usize> {
        self.terms.iter().position(|t| t.name == name)
    }

    pub fn option(&self, name: &str) -> Option<usize> {
        self.options.iter().position(|o| o.name == name)
    }
}

/// A flow `q` from port 0 to port 1 of a two-port element.
pub fn through(o: &mut Out, q: f64) {
    o.flow[0] = -q;
    o.flow[1] = q;
}

/// Sums the enabled terms of one kind at an operating point, writing each term's own output.
pub fn sum_terms(
    ctx: &Ctx,
    out_term_y: &mut [f64],
    terms: &[TermDecl],
    kind: TermKind,
    at: &TermPoint,
) -> f64 {
    let mut total = 0.0;
    for (k, t) in ctx.terms.iter().enumerate() {
        let decl = &terms[t.term];
        if decl.kind != kind {
            continue;
        }
        let y = if t.enabled { (decl.law)(&t.values, at) } else { 0.0 };
        out_term_y[k] = y;
        total += y;
    }
    total
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn readme_documents_every_type_its_parameters_and_terms() {
        let readme = include_str!("../../../README.md");
        for t in TYPES {
            let row = readme
                .lines()
                .find(|l| {
                    l.starts_with("| `")
                        && l.split('|').nth(1).is_some_and(|c| c.contains(&format!("`{}`", t.name)))
                })
                .unwrap_or_else(|| panic!("README.md has no row for component type {}", t.name));
            for p in t.params {
                assert!(
                    row.contains(&format!("`{}`", p.spec.name)),
                    "README row of {} lacks {}",
                    t.name,
                    p.spec.name
                );
            }
            for s in t.inputs.iter().chain(t.outputs) {
                assert!(row.contains(&format!("`{}`", s.name)), "README row of {} lacks {}", t.name, s.name);
            }
            for term in t.terms {
                assert!(readme.contains(&format!("`{}`", term.name)), "README lacks term {}", term.name);
            }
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
                assert!(
                    p.required || p.spec.bound.admits(p.spec.default),
                    "{}.{} default",
                    t.name,
                    p.spec.name
                );
            }
            for term in t.terms {
                for p in term.params {
                    assert!(p.bound.admits(p.default), "{}.{} default", term.name, p.name);
                }
            }
        }
    }
}
