//! A plant assembled from components: hydraulic nodes (a pressure state each, unless a tank fixes
//! it or a reservoir holds it), rigid bodies (a speed state per shaft unless a speed source
//! imposes it, position and velocity per rod), the components' own states and the oil's
//! temperature where the plant has one. It knows nothing of FMI or of the description file:
//! `description` builds it, `crate::fmu` presents it.
//!
//! Evaluation is allocation-free: `Layout` resolves every port to its node or body once, and a
//! `Scratch` sized for the network holds every array an evaluation fills.
// `!(x > 0.0)` on purpose: it refuses NaN too.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use serde::{Deserialize, Serialize};

use super::energy::Powers;
use super::fluid::{self, Fluid};
use super::library::{Ctx, Domain, FluidState, Out, PortIn, PortOut, Power, Role, TermSetting, TYPES};
use crate::meta::params::{Bound, ParamSpec};
use crate::physics::effects::P_ATM;
use crate::physics::viscosity::Walther;

/// The optional lumped thermal model of the wheel-loader EHA (`[thermal]`): the oil and the
/// steel share one temperature, heated by every component's loss, cooled through the four
/// elements of that EHA (free convection and radiation, `physics::thermal`) or one constant
/// resistance. `thermal.<name>`.
pub const THERMAL: &[ParamSpec] = &[
    ParamSpec::shape("oil_mass", "kg", 7.39, Bound::Within(0.01, 1e4), "oil mass of the circuit (heat capacity c_p(T) = 1807 + 4.21 (T - 273.15) J/(kg K))"),
    ParamSpec::shape("steel_mass", "kg", 160.0, Bound::Within(0.0, 1e5), "steel mass that shares the oil's temperature"),
    ParamSpec::shape("ambient", "K", 293.15, Bound::Within(200.0, 400.0), "surrounding air temperature"),
    ParamSpec::shape("T0", "K", 293.15, Bound::Within(200.0, 500.0), "initial oil temperature"),
    ParamSpec::shape("convection_factor", "1", 1.0, Bound::Within(1e-3, 1e3), "scales every convection coefficient"),
    ParamSpec::shape("R_th", "K/W", 0.0, Bound::Within(0.0, 1e4), "one constant thermal resistance to ambient; 0: the wheel-loader EHA's four elements (pump, hoses, cylinder, accumulator)"),
];

fn lumped(t: &[f64]) -> crate::physics::thermal::LumpedThermal {
    use crate::physics::thermal::{HeatCapacity, LumpedThermal};
    let mut l = LumpedThermal::wheel_loader_lift(HeatCapacity { oil_mass: t[0], steel_mass: t[1] });
    l.ambient = t[2];
    l.convection_factor = t[4];
    l
}

/// Heat the `[thermal]` model sheds to the ambient at oil temperature `temp`, W.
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
#[serde(from = "SavedComponent")]
pub struct Component {
    pub name: String,
    /// Index into `library::TYPES`.
    pub ty: usize,
    pub params: Vec<f64>,
    pub options: Vec<usize>,
    /// Every effect the component carries, on or off.
    pub terms: Vec<TermSetting>,
    /// Every input of the type (those the options drop stay at 0).
    pub inputs: Vec<f64>,
    pub links: Vec<Link>,
    /// The indices of the effects that are on (an effect that is off costs nothing then).
    #[serde(skip)]
    pub active: Vec<usize>,
    /// How many states its effects have (on or off: a state holds while its effect is off), kept
    /// by `switched` for the evaluation.
    #[serde(skip)]
    pub term_states: usize,
}

/// A component as stored (its active effects follow from the switches).
#[derive(Deserialize)]
struct SavedComponent {
    name: String,
    ty: usize,
    params: Vec<f64>,
    options: Vec<usize>,
    terms: Vec<TermSetting>,
    inputs: Vec<f64>,
    links: Vec<Link>,
}

impl From<SavedComponent> for Component {
    fn from(s: SavedComponent) -> Self {
        let mut c = Component::new(s.name, s.ty, s.params, s.options, s.terms, s.inputs);
        c.links = s.links;
        c
    }
}

impl Component {
    pub fn new(
        name: String,
        ty: usize,
        params: Vec<f64>,
        options: Vec<usize>,
        terms: Vec<TermSetting>,
        inputs: Vec<f64>,
    ) -> Self {
        let mut c = Component {
            name,
            ty,
            params,
            options,
            terms,
            inputs,
            links: Vec::new(),
            active: Vec::new(),
            term_states: 0,
        };
        c.switched();
        c
    }

    /// How many states the component has: its type's, then its effects' (term after term, on
    /// or off: a state holds while its effect is off).
    pub fn state_count(&self) -> usize {
        TYPES[self.ty].states.len() + self.term_states
    }

    /// State `j` of the component: its name below the component (`state.<name>` of the type's,
    /// `<effect>.<name>` of an effect's), unit, description and nominal magnitude.
    pub fn state_decl(&self, j: usize) -> Option<(String, &'static str, &'static str, f64)> {
        if let Some((s, nominal)) = TYPES[self.ty].states.get(j) {
            return Some((format!("state.{}", s.name), s.unit, s.description, *nominal));
        }
        self.terms.iter().enumerate().find_map(|(k, t)| {
            let s = t.effect().states().get(j.checked_sub(self.term_state_start(k))?)?;
            Some((format!("{}.{}", t.effect().name, s.name), s.unit, s.description, s.nominal))
        })
    }

    /// Where term `k`'s own states start among the component's states.
    pub fn term_state_start(&self, k: usize) -> usize {
        self.state_count() - self.terms[k].states_from_end
    }

    /// Call after switching an effect: the list of active ones follows.
    pub fn switched(&mut self) {
        self.active = (0..self.terms.len()).filter(|&t| self.terms[t].enabled).collect();
        self.term_states = self.terms.iter().map(|t| t.effect().states().len()).sum();
        let mut from_end = self.term_states;
        for t in &mut self.terms {
            t.states_from_end = from_end;
            from_end -= t.effect().states().len();
        }
    }
}

/// What sets a node's pressure.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Holder {
    /// Its own state, from the volumes and compliances on it.
    State,
    /// A tank component fixes it.
    Tank(usize),
    /// A reservoir component holds it through its oil volume.
    Reservoir(usize),
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Node {
    pub name: String,
    /// Volume declared on the connection itself, m^3.
    pub volume: f64,
    /// Initial absolute pressure, Pa.
    pub p0: f64,
    pub holder: Holder,
    /// A restart's initial pressure, Pa (`<node>.p_start`): when > 0 it wins over `p0` and over
    /// the components' settling at rest, so that a run can start from a measured state (multiple
    /// shooting); 0: none.
    #[serde(default)]
    pub p_start: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Body {
    pub name: String,
    pub domain: Domain,
    /// A speed source imposing the speed, with its port's factor.
    pub speed_source: Option<(usize, f64)>,
    /// The component parameter that sets the initial position (component, parameter, the port's
    /// factor): read at each initialization, so a tuned start value takes effect.
    pub x0_from: Option<(usize, usize, f64)>,
    /// Initial speed (`<body>.v_start` or `.w_start`; 0: at rest), a restart from a measured state.
    #[serde(default)]
    pub v_start: f64,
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
    pub fluid: Fluid,
    pub components: Vec<Component>,
    pub nodes: Vec<Node>,
    pub bodies: Vec<Body>,
    pub experiment: Experiment,
    /// The `THERMAL` parameters when the plant has the wheel-loader thermal model.
    pub thermal: Option<Vec<f64>>,
    /// Whether the energy counters are integrated (`energy.enabled`).
    pub energy: bool,
}

/// Offsets of everything in the state vector and in the evaluation's flat arrays.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Layout {
    /// State index of each node's pressure (None for held nodes).
    pub node_state: Vec<Option<usize>>,
    /// State index of each body's speed (None when imposed) and, for rods, of its position.
    pub body_speed: Vec<Option<usize>>,
    pub body_position: Vec<Option<usize>>,
    pub component_state: Vec<usize>,
    /// The effects with states of their own: (component, term, its first state, how many).
    pub stateful_terms: Vec<(usize, usize, usize, usize)>,
    pub component_output: Vec<usize>,
    /// Offset of a component's effect outputs: two per configured effect (value, viscous part).
    pub component_term: Vec<usize>,
    pub component_port: Vec<usize>,
    /// Where each port (numbered as `component_port`) is attached.
    pub port_link: Vec<Link>,
    /// The ports on each node, in port order: node `i`'s are
    /// `node_port_ids[node_port_start[i]..node_port_start[i + 1]]`; the same for bodies, with each
    /// port's factor. Each node and body sums what its ports give in one pass, in port order.
    pub node_port_start: Vec<usize>,
    pub node_port_ids: Vec<usize>,
    pub body_port_start: Vec<usize>,
    pub body_port_ids: Vec<(usize, f64)>,
    /// The admissible magnitude of each component's inputs (the physical limit of their units),
    /// so that checking an input set at every communication step looks nothing up by name.
    pub input_limits: Vec<Vec<f64>>,
    /// (node, state) of the nodes whose pressure is a state.
    pub state_nodes: Vec<(usize, usize)>,
    /// For each state, the states whose derivatives it may change (the Jacobian's pattern, by
    /// columns), from which components read it and what they write.
    pub pattern: Vec<Vec<usize>>,
    /// Index of the oil temperature (with a thermal model or the heating effect on).
    pub temperature: Option<usize>,
    pub n_states: usize,
    pub n_outputs: usize,
    /// Length of the effect outputs (twice the configured effects).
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
    /// The effects' outputs and viscous parts, at `Layout::component_term`; only those of the
    /// effects that are on are current (read them through `Simulation::value`).
    pub term_y: Vec<f64>,
    pub derivative: Vec<f64>,
    /// Net torque or force on each body, and its inertia or mass.
    pub effort: Vec<f64>,
    pub inertia: Vec<f64>,
    /// Compliance V/beta + C of each node, m^3/Pa, and the oil's bulk modulus there, Pa.
    pub compliance: Vec<f64>,
    pub beta: Vec<f64>,
    /// Per component: its loss and what it exchanges outside the network, W (only when the
    /// evaluation was asked for powers).
    pub loss: Vec<f64>,
    pub power: Vec<Power>,
    /// Heat the thermal model sheds to the surroundings, W (0 without one).
    pub heat_rejected: f64,
    /// The oil as the components saw it.
    pub fluid: Option<FluidState>,
}

impl Evaluation {
    /// Total power the drives supply, the loads take, the components dissipate, W.
    pub fn totals(&self) -> Powers {
        Powers {
            supplied: self.power.iter().map(|p| p.supplied).sum(),
            delivered: self.power.iter().map(|p| p.delivered).sum(),
            loss: self.loss.iter().sum(),
        }
    }
}

/// What an evaluation fills and reuses: the evaluation, what each port sees and gives, and the
/// fluid's viscosity law. Each simulation owns
/// its own, so instances never share it.
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    pub evaluation: Evaluation,
    ports_in: Vec<PortIn>,
    ports_out: Vec<PortOut>,
    fluid: FluidCache,
}

/// The viscosity law keyed by the bits of the fluid's parameters, and the last fluid state
/// keyed by those and the temperature.
#[derive(Clone, Copy, Debug, Default)]
struct FluidCache {
    walther: Option<([u64; 4], Walther)>,
    state: Option<([u64; 9], FluidState)>,
}

impl Scratch {
    /// Buffers sized for `layout` (evaluations then allocate nothing).
    fn fit(&mut self, net: &Network, l: &Layout) {
        let (nn, nb, nc) = (net.nodes.len(), net.bodies.len(), net.components.len());
        let e = &mut self.evaluation;
        for (v, n) in [
            (&mut e.p, nn),
            (&mut e.w, nb),
            (&mut e.x, nb),
            (&mut e.y, l.n_outputs),
            (&mut e.term_y, l.n_terms),
            (&mut e.derivative, l.n_states),
            (&mut e.effort, nb),
            (&mut e.inertia, nb),
            (&mut e.compliance, nn),
            (&mut e.beta, nn),
            (&mut e.loss, nc),
        ] {
            if v.len() != n {
                v.clear();
                v.resize(n, 0.0);
            }
        }
        if e.power.len() != nc {
            e.power.clear();
            e.power.resize(nc, Power::default());
        }
        self.ports_in.resize(l.n_ports, PortIn::default());
        self.ports_out.resize(l.n_ports, PortOut::default());
    }
}

/// An error of a network that only its parameters or an evaluation show.
pub type NetworkError = String;

impl Network {
    /// Where the oil's temperature comes from: the `[thermal]` model, or the heating effect.
    pub fn has_temperature(&self) -> bool {
        self.thermal.is_some() || self.fluid.heating().is_some()
    }

    pub fn layout(&self) -> Layout {
        let mut l = Layout::default();
        let mut n = 0;
        for node in &self.nodes {
            l.node_state.push((node.holder == Holder::State).then(|| {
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
            for (k, term) in c.terms.iter().enumerate() {
                let count = term.effect().states().len();
                if count > 0 {
                    l.stateful_terms.push((l.component_state.len() - 1, k, n + c.term_state_start(k), count));
                }
            }
            l.component_output.push(y);
            l.component_term.push(t);
            l.component_port.push(p);
            n += c.state_count();
            y += ty.outputs.len();
            t += 2 * c.terms.len();
            p += ty.ports.len();
            l.port_link.extend_from_slice(&c.links);
            l.input_limits.push(ty.inputs.iter().map(|i| crate::meta::units::limit(i.unit)).collect());
        }
        if self.has_temperature() {
            l.temperature = Some(n);
            n += 1;
        }
        (l.n_states, l.n_outputs, l.n_terms, l.n_ports) = (n, y, t, p);
        l.node_port_start.push(0);
        for i in 0..self.nodes.len() {
            let on_node = l.port_link.iter().enumerate().filter(|(_, k)| **k == Link::Node(i));
            l.node_port_ids.extend(on_node.map(|(port, _)| port));
            l.node_port_start.push(l.node_port_ids.len());
        }
        l.body_port_start.push(0);
        for i in 0..self.bodies.len() {
            for (port, link) in l.port_link.iter().enumerate() {
                if let Link::Body(b, f) = *link {
                    if b == i {
                        l.body_port_ids.push((port, f));
                    }
                }
            }
            l.body_port_start.push(l.body_port_ids.len());
        }
        l.state_nodes = l.node_state.iter().enumerate().filter_map(|(i, k)| k.map(|k| (i, k))).collect();
        l.pattern = self.pattern(&l);
        l
    }

    /// The Jacobian's structure: state j changes the derivatives that the components reading it
    /// write (their nodes' pressures or reservoirs, their bodies' speeds, their own states), and
    /// its own (a node's compliance follows its pressure, a position follows its speed, the
    /// temperature sheds heat). The temperature's row holds only its own entry: the losses heat
    /// the oil at joules per kelvin, so their slopes are left out (an approximate Jacobian only
    /// slows the simplified Newton iteration).
    fn pattern(&self, l: &Layout) -> Vec<Vec<usize>> {
        let mut readers: Vec<Vec<usize>> = vec![Vec::new(); l.n_states];
        let node_readers = |n: usize| -> Vec<usize> {
            (0..self.components.len())
                .filter(|&c| self.components[c].links.contains(&Link::Node(n)))
                .collect()
        };
        let body_readers = |b: usize| -> Vec<usize> {
            (0..self.components.len())
                .filter(|&c| {
                    self.components[c].links.iter().any(|k| matches!(k, Link::Body(x, _) if *x == b))
                })
                .collect()
        };
        for (n, node) in self.nodes.iter().enumerate() {
            match node.holder {
                Holder::State => readers[l.node_state[n].expect("a state node")] = node_readers(n),
                Holder::Reservoir(c) => {
                    let mut r = node_readers(n);
                    r.push(c);
                    readers[l.component_state[c]].extend(r);
                }
                Holder::Tank(_) => {}
            }
        }
        for b in 0..self.bodies.len() {
            for k in [l.body_speed[b], l.body_position[b]].into_iter().flatten() {
                readers[k].extend(body_readers(b));
            }
        }
        for (c, comp) in self.components.iter().enumerate() {
            for j in 0..comp.state_count() {
                readers[l.component_state[c] + j].push(c);
            }
        }
        if let Some(k) = l.temperature {
            readers[k] = (0..self.components.len()).collect();
        }
        let writes = |c: usize| -> Vec<usize> {
            let comp = &self.components[c];
            let mut w = Vec::new();
            for link in &comp.links {
                match *link {
                    Link::Node(n) => match self.nodes[n].holder {
                        Holder::State => w.extend(l.node_state[n]),
                        Holder::Reservoir(r) => w.push(l.component_state[r]),
                        Holder::Tank(_) => {}
                    },
                    Link::Body(b, _) => w.extend(l.body_speed[b]),
                }
            }
            w.extend(l.component_state[c]..l.component_state[c] + comp.state_count());
            w
        };
        let mut pattern: Vec<Vec<usize>> = vec![Vec::new(); l.n_states];
        for j in 0..l.n_states {
            let rows = &mut pattern[j];
            rows.push(j);
            for &c in &readers[j] {
                rows.extend(writes(c));
            }
        }
        for (b, _) in self.bodies.iter().enumerate() {
            if let (Some(v), Some(x)) = (l.body_speed[b], l.body_position[b]) {
                pattern[v].push(x);
            }
        }
        for rows in &mut pattern {
            rows.sort_unstable();
            rows.dedup();
            if let Some(k) = l.temperature {
                rows.retain(|&i| i != k);
            }
        }
        if let Some(k) = l.temperature {
            pattern[k].push(k);
            pattern[k].sort_unstable();
        }
        pattern
    }

    /// The oil at temperature `temp`, computed afresh (tools and tests; the evaluation caches).
    pub fn fluid_state(&self, temp: f64) -> Result<FluidState, NetworkError> {
        Ok(self.fluid.state_at(&self.fluid.walther()?, temp))
    }

    /// The oil's temperature at state `y`: the state, or the fluid's reference temperature.
    pub fn temperature(&self, layout: &Layout, y: &[f64]) -> f64 {
        layout.temperature.map_or(self.fluid.params[fluid::TEMPERATURE], |k| y[k])
    }

    /// `fluid_state` through `cache`: the viscosity law is refitted only when its four parameters
    /// change, the state only when they, the density, the expansion, the reference or the
    /// temperature do (compared bit for bit, so a parameter set by any path is seen).
    fn fluid_state_cached(&self, cache: &mut FluidCache, temp: f64) -> FluidState {
        let f = &self.fluid.params;
        let key = [
            f[fluid::NU_1],
            f[fluid::T_1],
            f[fluid::NU_2],
            f[fluid::T_2],
            f[fluid::DENSITY],
            f[fluid::EXPANSION],
            f[fluid::TEMPERATURE],
            f[fluid::BETA_OIL],
            temp,
        ]
        .map(f64::to_bits);
        // By reference: copying the cached entry out costs more than the comparison.
        if let Some((k, s)) = &cache.state {
            if *k == key {
                return *s;
            }
        }
        let fit_key = [key[0], key[1], key[2], key[3]];
        let walther = match cache.walther {
            Some((k, w)) if k == fit_key => w,
            _ => {
                // The parameters' ranges keep the fit defined; ISO VG 46 is the fallback of last
                // resort, so an evaluation never fails on it.
                let w = self.fluid.walther().unwrap_or_else(|_| Walther::iso_vg46());
                cache.walther = Some((fit_key, w));
                w
            }
        };
        let s = self.fluid.state_at(&walther, temp);
        cache.state = Some((key, s));
        s
    }

    /// The pressure of node `i` at state `y`.
    #[inline]
    fn node_pressure(&self, layout: &Layout, i: usize, y: &[f64]) -> f64 {
        match self.nodes[i].holder {
            Holder::State => y[layout.node_state[i].expect("a state node has a state")],
            Holder::Tank(c) => self.components[c].params[0],
            Holder::Reservoir(c) => match TYPES[self.components[c].ty].role {
                Role::Reservoir { pressure } => {
                    pressure(&self.components[c].params, y[layout.component_state[c]])
                }
                _ => unreachable!("a reservoir node is held by a reservoir"),
            },
        }
    }

    /// The initial state: node pressures from their p0 (chambers a component settles from the
    /// others), bodies at their x0 and at rest, component states from their types, the oil at
    /// its initial temperature.
    /// The initial position of body `b` (0 unless a component sets it).
    pub fn body_x0(&self, b: usize) -> f64 {
        self.bodies[b].x0_from.map_or(0.0, |(c, i, f)| self.components[c].params[i] / f)
    }

    pub fn initial_state(&self, layout: &Layout) -> Result<Vec<f64>, NetworkError> {
        let mut y = vec![0.0; layout.n_states];
        let mut p0: Vec<f64> = self.nodes.iter().map(|n| n.p0).collect();
        for (i, node) in self.nodes.iter().enumerate() {
            if let Holder::Tank(c) = node.holder {
                p0[i] = self.components[c].params[0];
            }
        }
        let temp = match (&self.thermal, self.fluid.heating()) {
            (Some(t), _) => t[3],
            (None, Some(h)) => h[fluid::T0],
            (None, None) => self.fluid.params[fluid::TEMPERATURE],
        };
        let fluid = self.fluid_state(temp)?;
        let gather = |c: &Component, p0: &[f64]| -> Vec<PortIn> {
            c.links
                .iter()
                .map(|link| match *link {
                    Link::Node(n) => PortIn { p: p0[n], ..PortIn::default() },
                    Link::Body(b, f) => PortIn { x: f * self.body_x0(b), ..PortIn::default() },
                })
                .collect()
        };
        // A component before its states exist, seeing its ports' initial values.
        // A component before its states exist, seeing its ports' initial values.
        fn at_rest<'a>(c: &'a Component, ports: &'a [PortIn], fluid: &'a FluidState) -> Ctx<'a> {
            Ctx {
                p: &c.params,
                options: &c.options,
                u: &c.inputs,
                s: &[],
                ports,
                fluid,
                terms: &c.terms,
                active: &c.active,
            }
        }
        // Components that settle a node's pressure from the others' (a cylinder at rest).
        for c in &self.components {
            let ty = TYPES[c.ty];
            let ports = gather(c, &p0);
            let ctx = at_rest(c, &ports, &fluid);
            if let Some((port, p)) = (ty.settle)(&ctx) {
                if let Link::Node(n) = c.links[port] {
                    if self.nodes[n].holder == Holder::State {
                        p0[n] = p;
                    }
                }
            }
        }
        // A restart's pressures win over the settling at rest.
        for (i, node) in self.nodes.iter().enumerate() {
            if node.p_start > 0.0 && node.holder == Holder::State {
                p0[i] = node.p_start;
            }
        }
        for (i, k) in layout.node_state.iter().enumerate() {
            if let Some(k) = k {
                y[*k] = p0[i];
            }
        }
        for i in 0..self.bodies.len() {
            if let Some(k) = layout.body_position[i] {
                y[k] = self.body_x0(i);
            }
            if let Some(k) = layout.body_speed[i] {
                y[k] = self.bodies[i].v_start;
            }
        }
        for (i, c) in self.components.iter().enumerate() {
            let ty = TYPES[c.ty];
            let ports = gather(c, &p0);
            let ctx = at_rest(c, &ports, &fluid);
            (ty.check_start)(&ctx).map_err(|m| format!("{}: {m}", c.name))?;
            let k = layout.component_state[i];
            (ty.initial)(&ctx, &mut y[k..k + ty.states.len()]);
        }
        if let Some(k) = layout.temperature {
            y[k] = temp;
        }
        Ok(y)
    }

    /// Into `held`: the states of the effects that are off (they hold: their rates are 0).
    pub fn held_states(&self, layout: &Layout, held: &mut Vec<usize>) {
        held.clear();
        for &(c, t, first, count) in &layout.stateful_terms {
            if !self.components[c].terms[t].enabled {
                held.extend(first..first + count);
            }
        }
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
            for j in 0..c.state_count() {
                n[layout.component_state[i] + j] = c.state_decl(j).map_or(1.0, |d| d.3);
            }
        }
        if let Some(k) = layout.temperature {
            n[k] = 100.0;
        }
        n
    }

    /// A scratch sized for this network's `layout`.
    pub fn scratch(&self, layout: &Layout) -> Scratch {
        let mut s = Scratch::default();
        s.fit(self, layout);
        s
    }

    /// Evaluates the network at state `y` into `scratch`; with `powers`, also each component's
    /// loss and power exchange (the energy counters and thermal models need them, the plain
    /// right-hand side does not). The same arithmetic in the same order every time.
    pub fn evaluate<'s>(
        &self,
        layout: &Layout,
        y: &[f64],
        scratch: &'s mut Scratch,
        powers: bool,
    ) -> &'s Evaluation {
        if scratch.ports_out.len() != layout.n_ports || scratch.evaluation.derivative.len() != layout.n_states
        {
            scratch.fit(self, layout);
        }
        let powers = powers || layout.temperature.is_some();
        let Scratch { evaluation: e, ports_in, ports_out, fluid: fluid_cache } = scratch;
        ports_out.fill(PortOut::default());
        // Only the effects that are on write their outputs; those that are off are read as 0
        // (`Simulation::value`), so their entries are not cleared here. The rates of the held
        // effect states stay 0.
        e.derivative.fill(0.0);
        if powers {
            e.power.fill(Power::default());
            e.loss.fill(0.0);
        }
        e.heat_rejected = 0.0;
        for (i, p) in e.p.iter_mut().enumerate() {
            *p = self.node_pressure(layout, i, y);
        }
        for (i, body) in self.bodies.iter().enumerate() {
            e.w[i] = match (body.speed_source, layout.body_speed[i]) {
                (Some((c, factor)), _) => self.components[c].inputs[0] / factor,
                (None, Some(k)) => y[k],
                (None, None) => 0.0,
            };
            e.x[i] = layout.body_position[i].map_or(0.0, |k| y[k]);
        }
        for (pi, link) in ports_in.iter_mut().zip(&layout.port_link) {
            match *link {
                Link::Node(n) => pi.p = e.p[n],
                Link::Body(b, f) => {
                    pi.w = f * e.w[b];
                    pi.x = f * e.x[b];
                }
            }
        }
        let fluid = self.fluid_state_cached(fluid_cache, self.temperature(layout, y));
        e.fluid = Some(fluid);
        let mut oil_loss = 0.0;
        // Each component's share of the flat arrays, carved off their fronts in order (the
        // layout numbers ports, states, outputs and effect outputs component by component).
        let first_state = layout.component_state.first().copied().unwrap_or(layout.n_states);
        let (mut pin, mut pout) = (&ports_in[..], &mut ports_out[..]);
        let (mut states, mut ds) = (&y[first_state..], &mut e.derivative[first_state..]);
        let (mut ys, mut terms) = (&mut e.y[..], &mut e.term_y[..]);
        let mut links = &layout.port_link[..];
        // Where a component's power goes when the powers are not asked for (read by no one).
        let mut sink = Power::default();
        for ((c, power), loss) in self.components.iter().zip(e.power.iter_mut()).zip(e.loss.iter_mut()) {
            let ty = TYPES[c.ty];
            // Its own states, then those of its effects (`sum_terms` finds theirs at the end).
            let (np, ns) = (c.links.len(), ty.states.len() + c.term_states);
            let (my_in, rest) = pin.split_at(np);
            pin = rest;
            let (my_out, rest) = std::mem::take(&mut pout).split_at_mut(np);
            pout = rest;
            let (my_links, rest) = links.split_at(np);
            links = rest;
            let (my_s, rest) = states.split_at(ns);
            states = rest;
            let (my_ds, rest) = std::mem::take(&mut ds).split_at_mut(ns);
            ds = rest;
            let (my_y, rest) = std::mem::take(&mut ys).split_at_mut(ty.outputs.len());
            ys = rest;
            let (my_terms, rest) = std::mem::take(&mut terms).split_at_mut(2 * c.terms.len());
            terms = rest;
            let ctx = Ctx {
                p: &c.params,
                options: &c.options,
                u: &c.inputs,
                s: my_s,
                ports: my_in,
                fluid: &fluid,
                terms: &c.terms,
                active: &c.active,
            };
            let mut out = Out {
                ports: my_out,
                ds: my_ds,
                y: my_y,
                term_y: my_terms,
                power: if powers { power } else { &mut sink },
            };
            (ty.eval)(&ctx, &mut out);
            if powers {
                // What the ports take in: p q from each node (gauge), -T w from each body.
                let mut taken = 0.0;
                for ((pi, po), link) in my_in.iter().zip(out.ports.iter()).zip(my_links) {
                    taken += match link {
                        Link::Node(_) => -(pi.p - P_ATM) * po.flow,
                        Link::Body(..) => -po.effort * pi.w,
                    };
                }
                let pw = *out.power;
                *loss = taken + pw.supplied - pw.delivered - pw.storing;
                if ty.heats_oil {
                    oil_loss += *loss;
                }
            }
        }
        // Each node sums its ports' flows, volumes and compliances, in port order.
        for (i, (node, ids)) in self.nodes.iter().zip(layout.node_port_start.windows(2)).enumerate() {
            let (mut flow, mut volume, mut compliance) = (0.0, node.volume, 0.0);
            for &port in &layout.node_port_ids[ids[0]..ids[1]] {
                let o = &ports_out[port];
                flow += o.flow;
                volume += o.volume;
                compliance += o.compliance;
            }
            let beta = self.fluid.bulk_modulus(e.p[i]);
            e.beta[i] = beta;
            compliance += volume / beta;
            e.compliance[i] = compliance;
            match node.holder {
                Holder::State => {
                    let k = layout.node_state[i].expect("a state node has a state");
                    e.derivative[k] = flow / compliance;
                }
                Holder::Reservoir(c) => {
                    // The reservoir takes what flows into its node; its gas stores the work that
                    // flow brings, so it loses nothing.
                    e.derivative[layout.component_state[c]] = flow;
                }
                Holder::Tank(_) => {}
            }
        }
        for (i, ids) in layout.body_port_start.windows(2).enumerate() {
            let (mut effort, mut inertia) = (0.0, 0.0);
            for &(port, f) in &layout.body_port_ids[ids[0]..ids[1]] {
                let o = &ports_out[port];
                effort += f * o.effort;
                inertia += f * f * o.inertia;
            }
            e.effort[i] = effort;
            e.inertia[i] = inertia;
        }
        for (i, body) in self.bodies.iter().enumerate() {
            if let Some(k) = layout.body_speed[i] {
                e.derivative[k] = e.effort[i] / e.inertia[i];
            }
            if let Some(k) = layout.body_position[i] {
                e.derivative[k] = e.w[i];
            }
            // A speed source delivers whatever torque holds its speed (held inputs: no acceleration).
            if let Some((c, factor)) = body.speed_source {
                let y0 = layout.component_output[c];
                let t = -e.effort[i] / factor;
                e.y[y0] = t;
                e.y[y0 + 1] = t * e.w[i] * factor;
                if powers {
                    e.power[c].supplied = t * e.w[i] * factor;
                }
            }
        }
        if let Some(k) = layout.temperature {
            let temp = y[k];
            if let Some(t) = &self.thermal {
                e.heat_rejected = heat_rejected(t, temp);
                let c = crate::physics::thermal::HeatCapacity { oil_mass: t[0], steel_mass: t[1] }.at(temp);
                e.derivative[k] = (oil_loss - e.heat_rejected) / c;
            } else if let Some(h) = self.fluid.heating() {
                e.heat_rejected = fluid::heat_shed(h, temp);
                e.derivative[k] = fluid::heating_rate(h, temp, oil_loss);
            }
        }
        e
    }

    /// Checks what only an evaluation shows: every pressure state has a compliance and every
    /// body that is not driven by a speed has an inertia. Messages name the node or body.
    pub fn check_evaluation(&self, layout: &Layout, e: &Evaluation) -> Result<(), NetworkError> {
        for (i, node) in self.nodes.iter().enumerate() {
            if let Holder::Reservoir(c) = node.holder {
                if e.compliance[i] > 0.0 {
                    return Err(format!(
                        "node `{}` is held by the reservoir `{}`: nothing else may add volume or compliance to it (its pressure is the reservoir's alone)",
                        node.name, self.components[c].name
                    ));
                }
            }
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

    /// Checks every component's parameters against each other (the single bounds are checked
    /// where values are set); messages name the component.
    pub fn check_parameters(&self) -> Result<(), NetworkError> {
        for c in &self.components {
            let ty = TYPES[c.ty];
            (ty.check)(&c.params, &c.options).map_err(|m| format!("{}: {m}", c.name))?;
        }
        self.fluid.walther().map(|_| ())?;
        if self.thermal.is_some() && self.fluid.heating().is_some() {
            return Err(
                "the plant has a [thermal] model: the fluid's heating effect cannot be on as well".into()
            );
        }
        Ok(())
    }
}
