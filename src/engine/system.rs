//! A plant assembled from components: hydraulic nodes (a pressure state each, unless a tank fixes
//! it), rigid bodies (a speed state per shaft unless a speed drive imposes it, position and
//! velocity per rod) and the components' own states. It knows nothing of FMI or the description
//! file: `description` builds it, `crate::fmu::described` presents it.
// `!(x > 0.0)` on purpose: it refuses NaN too.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::cell::RefCell;

use serde::{Deserialize, Serialize};

use super::library::{Ctx, Domain, FluidState, Out, Power, TermSetting, TYPES};
use crate::meta::params::{Bound, Fit, ParamSpec};
use crate::physics::fluid::nykanen_bulk_modulus;
use crate::physics::viscosity::Walther;
use crate::solver::OdeSystem;

const fn fluid_param(
    name: &'static str,
    unit: &'static str,
    default: f64,
    bound: Bound,
    description: &'static str,
) -> ParamSpec {
    ParamSpec { name, unit, default, bound, description, fit: Fit::Shape }
}

/// The oil, uniform over the plant: `fluid.<name>` in the FMU.
pub const FLUID: &[ParamSpec] = &[
    fluid_param("beta_oil", "Pa", 1.5e9, Bound::Positive, "bulk modulus of the oil without air"),
    fluid_param(
        "X0",
        "1",
        0.0,
        Bound::Within(0.0, 0.5),
        "free-air volume fraction at p_ref (Nykanen model; 0: constant beta_oil)",
    ),
    fluid_param("n_air", "1", 1.4, Bound::Within(1.0, 1.67), "polytropic exponent of the entrained air"),
    fluid_param("p_ref", "Pa", 1e5, Bound::Positive, "absolute pressure at which X0 is given"),
    fluid_param("density", "kg/m3", 870.0, Bound::Positive, "oil density"),
    fluid_param("temperature", "K", 313.15, Bound::Positive, "oil temperature"),
    fluid_param(
        "nu_1",
        "m2/s",
        46e-6,
        Bound::Positive,
        "kinematic viscosity at T_1 (ASTM D341 through two points)",
    ),
    fluid_param("T_1", "K", 313.15, Bound::Positive, "temperature of nu_1"),
    fluid_param("nu_2", "m2/s", 6.8e-6, Bound::Positive, "kinematic viscosity at T_2"),
    fluid_param("T_2", "K", 373.15, Bound::Positive, "temperature of nu_2"),
];

/// Gauge reference of the power accounting: p q is counted against the atmosphere, so oil that
/// returns to a tank at atmospheric pressure carries no power away.
pub const P_ATM: f64 = 1e5;

pub use crate::engine::energy::{EnergyOutput, ENERGIES};

/// An energy output from the energy integrals `E` (in the order of `ENERGIES`) and the evaluation.
pub fn energy(o: EnergyOutput, e_int: &[f64], e: &Evaluation) -> f64 {
    o.value(e_int, e.totals())
}

/// The optional lumped thermal model (`[thermal]`): the oil and the steel share one temperature,
/// heated by every component's loss, cooled through the four elements of the wheel-loader EHA
/// (free convection and radiation, `components::thermal`) or one constant resistance; the
/// temperature is the fluid's, so viscosity (and the terms that use it) follow. `thermal.<name>`.
pub const THERMAL: &[ParamSpec] = &[
    fluid_param("oil_mass", "kg", 7.39, Bound::Positive, "oil mass of the circuit (heat capacity c_p(T) = 1807 + 4.21 (T - 273.15) J/(kg K))"),
    fluid_param("steel_mass", "kg", 160.0, Bound::NonNegative, "steel mass that shares the oil's temperature"),
    fluid_param("ambient", "K", 293.15, Bound::Positive, "surrounding air temperature"),
    fluid_param("T0", "K", 293.15, Bound::Positive, "initial oil temperature"),
    fluid_param("convection_factor", "1", 1.0, Bound::Positive, "scales every convection coefficient"),
    fluid_param("R_th", "K/W", 0.0, Bound::NonNegative, "one constant thermal resistance to ambient; 0: the wheel-loader EHA's four elements (pump, hoses, cylinder, accumulator)"),
];

fn lumped(t: &[f64]) -> crate::physics::thermal::LumpedThermal {
    use crate::physics::thermal::{HeatCapacity, LumpedThermal};
    let mut l = LumpedThermal::wheel_loader_lift(HeatCapacity { oil_mass: t[0], steel_mass: t[1] });
    l.ambient = t[2];
    l.convection_factor = t[4];
    l
}

/// Heat shed to the ambient at oil temperature `temp`, W.
pub fn heat_rejected(t: &[f64], temp: f64) -> f64 {
    if t[5] > 0.0 {
        (temp - t[2]) / t[5]
    } else {
        lumped(t).heat_rejected(temp)
    }
}

/// Where a component's port is attached.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Link {
    Node(usize),
    /// A rigid body and the port's speed per unit of the body's speed (gearboxes).
    Body(usize, f64),
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Component {
    pub name: String,
    /// Index into `library::TYPES`.
    pub ty: usize,
    pub params: Vec<f64>,
    pub options: Vec<usize>,
    pub terms: Vec<TermSetting>,
    /// Every input of the type (those the options drop stay at 0).
    pub inputs: Vec<f64>,
    pub links: Vec<Link>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Node {
    pub name: String,
    /// Volume declared on the connection itself, m^3.
    pub volume: f64,
    pub p0: f64,
    /// The tank component that fixes this node's pressure.
    pub tank: Option<usize>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Body {
    pub name: String,
    pub domain: Domain,
    /// A speed drive imposing the speed, with its port's factor.
    pub speed_source: Option<(usize, f64)>,
    pub x0: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Experiment {
    pub stop_time: f64,
    pub step_size: f64,
    pub tolerance: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Network {
    pub name: String,
    pub description: String,
    pub fluid: Vec<f64>,
    pub components: Vec<Component>,
    pub nodes: Vec<Node>,
    pub bodies: Vec<Body>,
    pub experiment: Experiment,
    /// The `THERMAL` parameters when the plant has a thermal model.
    pub thermal: Option<Vec<f64>>,
}

/// Offsets of everything in the state vector and in the evaluation's flat arrays.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Layout {
    /// State index of each node's pressure (None for tank nodes).
    pub node_state: Vec<Option<usize>>,
    /// State index of each body's speed (None when imposed) and, for rods, of its position.
    pub body_speed: Vec<Option<usize>>,
    pub body_position: Vec<Option<usize>>,
    pub component_state: Vec<usize>,
    pub component_output: Vec<usize>,
    pub component_term: Vec<usize>,
    pub component_port: Vec<usize>,
    /// Index of the oil temperature (with a thermal model).
    pub temperature: Option<usize>,
    pub n_states: usize,
    pub n_outputs: usize,
    pub n_terms: usize,
    pub n_ports: usize,
}

/// Everything the network computes at one instant.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Evaluation {
    pub p: Vec<f64>,
    pub w: Vec<f64>,
    pub x: Vec<f64>,
    /// Outputs of all components, at `Layout::component_output`.
    pub y: Vec<f64>,
    pub term_y: Vec<f64>,
    pub derivative: Vec<f64>,
    /// Net torque or force on each body, and its inertia or mass.
    pub effort: Vec<f64>,
    pub inertia: Vec<f64>,
    /// Compliance V/beta + C of each node, m^3/Pa.
    pub compliance: Vec<f64>,
    /// Per component: its loss and what it exchanges outside the network, W.
    pub loss: Vec<f64>,
    pub power: Vec<Power>,
    /// Heat the thermal model sheds to the ambient, W (0 without one).
    pub heat_rejected: f64,
}

impl Evaluation {
    /// Total power the drives supply, the loads take, the components dissipate, W.
    pub fn totals(&self) -> crate::engine::energy::Powers {
        crate::engine::energy::Powers {
            supplied: self.power.iter().map(|p| p.supplied).sum(),
            delivered: self.power.iter().map(|p| p.delivered).sum(),
            loss: self.loss.iter().sum(),
        }
    }
}

/// What `Network::evaluate_with` fills and reuses: the evaluation, the per-port and per-node
/// arrays it gathers the components' contributions in, and the fluid's fitted viscosity law.
/// Each simulation owns its own, so instances never share it.
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    pub evaluation: Evaluation,
    port_p: Vec<f64>,
    port_w: Vec<f64>,
    port_x: Vec<f64>,
    flow: Vec<f64>,
    volume: Vec<f64>,
    compliance: Vec<f64>,
    effort: Vec<f64>,
    inertia: Vec<f64>,
    node_flow: Vec<f64>,
    node_volume: Vec<f64>,
    fluid: FluidCache,
}

/// The Walther fit keyed by the bits of its four parameters (nu_1, T_1, nu_2, T_2), and the
/// last fluid state keyed by those, the density and the temperature.
#[derive(Clone, Copy, Debug, Default)]
struct FluidCache {
    walther: Option<([u64; 4], Walther)>,
    state: Option<([u64; 6], FluidState)>,
}

impl Network {
    pub fn layout(&self) -> Layout {
        let mut l = Layout::default();
        let mut n = 0;
        for node in &self.nodes {
            l.node_state.push(node.tank.is_none().then(|| {
                n += 1;
                n - 1
            }));
        }
        for body in &self.bodies {
            let (speed, position) = match (body.domain, body.speed_source) {
                (Domain::Translational, _) => {
                    n += 2;
                    (Some(n - 1), Some(n - 2))
                }
                (_, Some(_)) => (None, None),
                _ => {
                    n += 1;
                    (Some(n - 1), None)
                }
            };
            l.body_speed.push(speed);
            l.body_position.push(position);
        }
        let (mut y, mut t, mut p) = (0, 0, 0);
        for c in &self.components {
            let ty = TYPES[c.ty];
            l.component_state.push(n);
            l.component_output.push(y);
            l.component_term.push(t);
            l.component_port.push(p);
            n += ty.states.len();
            y += ty.outputs.len();
            t += c.terms.len();
            p += ty.ports.len();
        }
        if self.thermal.is_some() {
            l.temperature = Some(n);
            n += 1;
        }
        (l.n_states, l.n_outputs, l.n_terms, l.n_ports) = (n, y, t, p);
        l
    }

    /// The oil at temperature `temp` (the fluid's parameter, or the thermal model's state).
    pub fn fluid_state(&self, temp: f64) -> FluidState {
        self.fluid_at(self.walther(), temp)
    }

    /// The fluid's viscosity law, ASTM D341 through its two points (ISO VG 46 if they are unfit).
    fn walther(&self) -> Walther {
        let f = &self.fluid;
        Walther::from_two_points(f[7], f[6], f[9], f[8]).unwrap_or_else(|_| Walther::iso_vg46())
    }

    fn fluid_at(&self, walther: Walther, temp: f64) -> FluidState {
        let f = &self.fluid;
        let nu = walther.kinematic(temp);
        FluidState { density: f[4], viscosity: nu * f[4], kinematic_viscosity: nu, temperature: temp }
    }

    /// `fluid_state` through `cache`: the Walther fit is redone only when its four parameters
    /// change, the state only when they, the density or the temperature do (compared bit for bit,
    /// so a parameter set by any path is seen).
    fn fluid_state_cached(&self, cache: &mut FluidCache, temp: f64) -> FluidState {
        let f = &self.fluid;
        let key = [f[4], f[6], f[7], f[8], f[9], temp].map(f64::to_bits);
        if let Some((k, s)) = cache.state {
            if k == key {
                return s;
            }
        }
        let fit_key = [key[1], key[2], key[3], key[4]];
        let walther = match cache.walther {
            Some((k, w)) if k == fit_key => w,
            _ => {
                let w = self.walther();
                cache.walther = Some((fit_key, w));
                w
            }
        };
        let s = self.fluid_at(walther, temp);
        cache.state = Some((key, s));
        s
    }

    /// The oil's effective bulk modulus at absolute pressure `p` (Nykanen when X0 > 0).
    pub fn bulk_modulus(&self, p: f64) -> f64 {
        let f = &self.fluid;
        if f[1] > 0.0 {
            nykanen_bulk_modulus(p, f[1], f[0], f[2], f[3])
        } else {
            f[0]
        }
    }

    pub fn initial_state(&self, layout: &Layout) -> Vec<f64> {
        let mut y = vec![0.0; layout.n_states];
        for (i, node) in self.nodes.iter().enumerate() {
            if let Some(k) = layout.node_state[i] {
                y[k] = node.p0;
            }
        }
        for (i, body) in self.bodies.iter().enumerate() {
            if let Some(k) = layout.body_position[i] {
                y[k] = body.x0;
            }
        }
        for (i, c) in self.components.iter().enumerate() {
            let ty = TYPES[c.ty];
            let k = layout.component_state[i];
            (ty.initial)(&c.params, &mut y[k..k + ty.states.len()]);
        }
        if let (Some(k), Some(t)) = (layout.temperature, &self.thermal) {
            y[k] = t[3];
        }
        y
    }

    /// Nominal magnitude of each state, for the absolute error tolerance.
    pub fn nominal(&self, layout: &Layout) -> Vec<f64> {
        let mut n = vec![1.0; layout.n_states];
        for k in layout.node_state.iter().flatten() {
            n[*k] = 1e6;
        }
        for (i, body) in self.bodies.iter().enumerate() {
            if let Some(k) = layout.body_speed[i] {
                n[k] = if body.domain == Domain::Translational { 1e-2 } else { 100.0 };
            }
            if let Some(k) = layout.body_position[i] {
                n[k] = 0.1;
            }
        }
        for (i, c) in self.components.iter().enumerate() {
            for (j, (_, nominal)) in TYPES[c.ty].states.iter().enumerate() {
                n[layout.component_state[i] + j] = *nominal;
            }
        }
        if let Some(k) = layout.temperature {
            n[k] = 300.0;
        }
        n
    }

    pub fn evaluate(&self, layout: &Layout, state: &[f64]) -> Evaluation {
        let mut scratch = Scratch::default();
        self.evaluate_with(layout, state, &mut scratch);
        scratch.evaluation
    }

    /// `evaluate` into `scratch`, whose buffers are reused (no allocation once they have grown
    /// to this network's size): the same arithmetic in the same order, so the same bits.
    pub fn evaluate_with<'s>(
        &self,
        layout: &Layout,
        state: &[f64],
        scratch: &'s mut Scratch,
    ) -> &'s Evaluation {
        let Scratch {
            evaluation: e,
            port_p,
            port_w,
            port_x,
            flow,
            volume,
            compliance,
            effort,
            inertia,
            node_flow,
            node_volume,
            fluid: fluid_cache,
        } = scratch;
        let (n_nodes, n_bodies, n_ports) = (self.nodes.len(), self.bodies.len(), layout.n_ports);
        for (v, n) in [
            (&mut e.p, n_nodes),
            (&mut e.w, n_bodies),
            (&mut e.x, n_bodies),
            (&mut e.y, layout.n_outputs),
            (&mut e.term_y, layout.n_terms),
            (&mut e.derivative, layout.n_states),
            (&mut e.effort, n_bodies),
            (&mut e.inertia, n_bodies),
            (&mut e.compliance, n_nodes),
            (&mut e.loss, self.components.len()),
            (port_p, n_ports),
            (port_w, n_ports),
            (port_x, n_ports),
            (flow, n_ports),
            (volume, n_ports),
            (compliance, n_ports),
            (effort, n_ports),
            (inertia, n_ports),
            (node_flow, n_nodes),
        ] {
            v.clear();
            v.resize(n, 0.0);
        }
        e.power.clear();
        e.power.resize(self.components.len(), Power::default());
        e.heat_rejected = 0.0;
        node_volume.clear();
        node_volume.extend(self.nodes.iter().map(|n| n.volume));
        for (i, node) in self.nodes.iter().enumerate() {
            e.p[i] = match (node.tank, layout.node_state[i]) {
                (Some(t), _) => self.components[t].params[0],
                (None, Some(k)) => state[k],
                (None, None) => unreachable!("a node without a tank has a state"),
            };
        }
        for (i, body) in self.bodies.iter().enumerate() {
            e.w[i] = match (body.speed_source, layout.body_speed[i]) {
                (Some((c, factor)), _) => self.components[c].inputs[0] / factor,
                (None, Some(k)) => state[k],
                (None, None) => 0.0,
            };
            if let Some(k) = layout.body_position[i] {
                e.x[i] = state[k];
            }
        }
        let fluid =
            self.fluid_state_cached(fluid_cache, layout.temperature.map_or(self.fluid[5], |k| state[k]));
        for (i, c) in self.components.iter().enumerate() {
            let ty = TYPES[c.ty];
            let p0 = layout.component_port[i];
            let np = ty.ports.len();
            for (j, link) in c.links.iter().enumerate() {
                match *link {
                    Link::Node(n) => port_p[p0 + j] = e.p[n],
                    Link::Body(b, f) => {
                        port_w[p0 + j] = f * e.w[b];
                        port_x[p0 + j] = f * e.x[b];
                    }
                }
            }
            let s0 = layout.component_state[i];
            let ns = ty.states.len();
            let (y0, ny) = (layout.component_output[i], ty.outputs.len());
            let t0 = layout.component_term[i];
            let ctx = Ctx {
                p: &c.params,
                options: &c.options,
                u: &c.inputs,
                s: &state[s0..s0 + ns],
                port_p: &port_p[p0..p0 + np],
                port_w: &port_w[p0..p0 + np],
                port_x: &port_x[p0..p0 + np],
                fluid: &fluid,
                terms: &c.terms,
            };
            let mut out = Out {
                flow: &mut flow[p0..p0 + np],
                volume: &mut volume[p0..p0 + np],
                compliance: &mut compliance[p0..p0 + np],
                effort: &mut effort[p0..p0 + np],
                inertia: &mut inertia[p0..p0 + np],
                ds: &mut e.derivative[s0..s0 + ns],
                y: &mut e.y[y0..y0 + ny],
                term_y: &mut e.term_y[t0..t0 + c.terms.len()],
                power: &mut e.power[i],
            };
            (ty.eval)(&ctx, &mut out);
            // What the ports take in: p q from each node (gauge), -T w from each body.
            let mut taken = 0.0;
            for (j, link) in c.links.iter().enumerate() {
                taken += match link {
                    Link::Node(_) => -(port_p[p0 + j] - P_ATM) * flow[p0 + j],
                    Link::Body(..) => -effort[p0 + j] * port_w[p0 + j],
                };
            }
            let pw = e.power[i];
            e.loss[i] = taken + pw.supplied - pw.delivered - pw.storing;
            for (j, link) in c.links.iter().enumerate() {
                match *link {
                    Link::Node(n) => {
                        node_flow[n] += flow[p0 + j];
                        node_volume[n] += volume[p0 + j];
                        e.compliance[n] += compliance[p0 + j];
                    }
                    Link::Body(b, f) => {
                        e.effort[b] += f * effort[p0 + j];
                        e.inertia[b] += f * f * inertia[p0 + j];
                    }
                }
            }
        }
        for (i, _) in self.nodes.iter().enumerate() {
            e.compliance[i] += node_volume[i] / self.bulk_modulus(e.p[i]);
            if let Some(k) = layout.node_state[i] {
                e.derivative[k] = node_flow[i] / e.compliance[i];
            }
        }
        for (i, body) in self.bodies.iter().enumerate() {
            if let Some(k) = layout.body_speed[i] {
                e.derivative[k] = e.effort[i] / e.inertia[i];
            }
            if let Some(k) = layout.body_position[i] {
                e.derivative[k] = e.w[i];
            }
            // A speed drive delivers whatever torque holds its speed (held inputs: no acceleration).
            if let Some((c, factor)) = body.speed_source {
                let y0 = layout.component_output[c];
                let t = -e.effort[i] / factor;
                e.y[y0] = t;
                e.y[y0 + 1] = t * e.w[i] * factor;
                e.power[c].supplied = t * e.w[i] * factor;
            }
        }
        if let (Some(k), Some(t)) = (layout.temperature, &self.thermal) {
            let loss: f64 = e.loss.iter().sum();
            let temp = state[k];
            e.heat_rejected = heat_rejected(t, temp);
            let c = crate::physics::thermal::HeatCapacity { oil_mass: t[0], steel_mass: t[1] }.at(temp);
            e.derivative[k] = (loss - e.heat_rejected) / c;
        }
        e
    }

    /// Checks what only an evaluation shows: every pressure state has a compliance and every
    /// body that is not driven by a speed has an inertia. Messages name the node or body.
    pub fn check_evaluation(&self, layout: &Layout, e: &Evaluation) -> Result<(), String> {
        for (i, node) in self.nodes.iter().enumerate() {
            if layout.node_state[i].is_some() && !(e.compliance[i] > 0.0) {
                return Err(format!(
                    "node `{}` has no volume: give the connection a `volume`, or connect a volume, hose or cylinder chamber to it",
                    node.name
                ));
            }
        }
        for (i, body) in self.bodies.iter().enumerate() {
            if layout.body_speed[i].is_some() && !(e.inertia[i] > 0.0) {
                return Err(format!(
                    "`{}` has neither an inertia nor a speed drive: connect a speed_drive, torque_drive, inertia, servo_motor or a mass",
                    body.name
                ));
            }
        }
        Ok(())
    }
}

/// The network's ODE with the inputs held, as the solver sees it.
pub struct HeldInputs<'a> {
    pub network: &'a Network,
    pub layout: &'a Layout,
    /// The caller's scratch, reused by every rhs call. `OdeSystem::rhs` takes `&self`, hence the
    /// cell; the solver makes its calls one after another, so the borrow never overlaps.
    pub scratch: RefCell<&'a mut Scratch>,
}

impl OdeSystem for HeldInputs<'_> {
    fn dim(&self) -> usize {
        self.layout.n_states
    }

    fn rhs(&self, _t: f64, y: &[f64], dydt: &mut [f64]) {
        let mut scratch = self.scratch.borrow_mut();
        let e = self.network.evaluate_with(self.layout, y, &mut scratch);
        dydt.copy_from_slice(&e.derivative);
    }

    fn quadratures(&self) -> usize {
        ENERGIES.len()
    }

    fn rhs_with_quadratures(&self, _t: f64, y: &[f64], dydt: &mut [f64], dq: &mut [f64]) {
        let mut scratch = self.scratch.borrow_mut();
        let e = self.network.evaluate_with(self.layout, y, &mut scratch);
        dydt.copy_from_slice(&e.derivative);
        dq.copy_from_slice(&crate::engine::energy::rates(e.totals()));
    }
}
