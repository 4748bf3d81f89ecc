//! A network in time: its state and the stiff integrator that advances it with the inputs held;
//! reading and setting its quantities by `Quantity`.

use std::cell::RefCell;

use serde::{Deserialize, Serialize};

use super::energy::{self, EnergyOutput, ENERGIES};
use super::fluid::{FLUID, FLUID_EFFECTS, HEATING, T0};
use super::interface::{Quantity, RTOL};
use super::library::{Ctx, PortIn, Role, TYPES};
use super::network::{Evaluation, Holder, Layout, Link, Network, Scratch, THERMAL};
use crate::meta::params::ParamSpec;
use crate::solver::{Integrator, OdeSystem, SolverError, Stats, Tolerance};

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(try_from = "Saved")]
pub struct Simulation {
    pub network: Network,
    pub time: f64,
    pub state: Vec<f64>,
    /// The energy integrals of `energy::ENERGIES` since the start, J: quadratures of the
    /// integrator, outside its Newton iteration and error test (zero unless `network.energy`).
    pub energy: [f64; 5],
    pub rtol: f64,
    /// Integrates the live states only: those not in `held` (see `Live`).
    integrator: Integrator,
    /// For every state (the integrator's are gathered from it).
    tolerance: Tolerance,
    /// The states the integrator was built without, ascending: the own states of the effects
    /// that were off (`Network::held_states`). Their rates are 0, so they keep their values.
    held: Vec<usize>,
    /// The work of the integrators replaced since `initialize` (a change of the held set takes a
    /// new one), so that `solver_stats` counts the whole run.
    stats_before: Stats,
    /// Follows from the network's structure; rebuilt when a saved simulation is read.
    #[serde(skip)]
    layout: Layout,
    /// The integrator's rhs calls evaluate into this, so they allocate nothing.
    #[serde(skip)]
    scratch: Scratch,
    /// Follows from `held`, the layout and the tolerance; rebuilt when stale.
    #[serde(skip)]
    live: Live,
}

/// The system the integrator sees in Co-Simulation: the states without the held ones (an
/// effect's own state while it is off), in their order. Leaving them out, rather than giving the
/// solver rows it must skip, makes the linear algebra that of the plant built without them: the
/// same operations on the same numbers, so the same results to the last bit, at the cost of a
/// few block copies per evaluation. (Model Exchange publishes every state: there the state
/// vector is fixed.)
#[derive(Clone, Debug)]
struct Live {
    /// Built for the current `held`, layout and tolerance.
    valid: bool,
    /// The live states as runs of consecutive ones: (first full index, first live index,
    /// length). Copied run by run, they cost a few block copies per rhs call, not a lookup each.
    runs: Vec<(usize, usize, usize)>,
    /// The Jacobian's pattern among the live states, by columns, in live indices.
    pattern: Vec<Vec<usize>>,
    tolerance: Tolerance,
    /// The live states, as the integrator advances them.
    y: Vec<f64>,
    /// The whole state vector for an evaluation: the held states at their values, the live
    /// ones written at every rhs call.
    full: Vec<f64>,
    /// The held set found at a step, compared with the one the integrator was built for.
    held_now: Vec<usize>,
}

impl Default for Live {
    fn default() -> Self {
        Live {
            valid: false,
            runs: Vec::new(),
            pattern: Vec::new(),
            tolerance: Tolerance { rtol: 0.0, atol: Vec::new() },
            y: Vec::new(),
            full: Vec::new(),
            held_now: Vec::new(),
        }
    }
}

impl Live {
    fn new(layout: &Layout, held: &[usize], tolerance: &Tolerance) -> Self {
        let n = layout.n_states;
        let mut at = vec![None; n];
        let mut index = Vec::with_capacity(n - held.len());
        for k in (0..n).filter(|k| held.binary_search(k).is_err()) {
            at[k] = Some(index.len());
            index.push(k);
        }
        let pattern =
            index.iter().map(|&j| layout.pattern[j].iter().filter_map(|&i| at[i]).collect()).collect();
        let atol = index.iter().map(|&k| tolerance.atol[k]).collect();
        let mut runs: Vec<(usize, usize, usize)> = Vec::new();
        for (l, &k) in index.iter().enumerate() {
            match runs.last_mut() {
                Some((k0, _, len)) if *k0 + *len == k => *len += 1,
                _ => runs.push((k, l, 1)),
            }
        }
        Live {
            valid: true,
            y: vec![0.0; index.len()],
            full: vec![0.0; n],
            runs,
            pattern,
            tolerance: Tolerance { rtol: tolerance.rtol, atol },
            held_now: Vec::new(),
        }
    }
}

/// A simulation as it is stored, checked before it becomes one again.
#[derive(Deserialize)]
struct Saved {
    network: Network,
    time: f64,
    state: Vec<f64>,
    energy: [f64; 5],
    rtol: f64,
    integrator: Integrator,
    tolerance: Tolerance,
    held: Vec<usize>,
    stats_before: Stats,
}

impl TryFrom<Saved> for Simulation {
    type Error = String;

    fn try_from(s: Saved) -> Result<Self, String> {
        let layout = s.network.layout();
        let n = layout.n_states;
        if s.state.len() != n || s.tolerance.atol.len() != n {
            return Err(format!(
                "the state has {} values and {} tolerances; the plant has {n} states",
                s.state.len(),
                s.tolerance.atol.len()
            ));
        }
        if !s.held.windows(2).all(|w| w[0] < w[1]) || s.held.last().is_some_and(|&k| k >= n) {
            return Err(format!("the held states {:?} are not ascending indices below {n}", s.held));
        }
        if s.integrator.dim() != n - s.held.len() {
            return Err(format!(
                "the integrator has {} states; the plant has {n}, {} of them held",
                s.integrator.dim(),
                s.held.len()
            ));
        }
        // Non-finite numbers are left to the caller's walk over every number, which names the
        // one it finds (a message from here would be lost in the decoder's generic error).
        if s.rtol.is_finite() && !(s.rtol > 0.0 && s.rtol < 1.0) {
            return Err(format!("the relative tolerance {} is outside (0, 1)", s.rtol));
        }
        let scratch = s.network.scratch(&layout);
        Ok(Simulation {
            network: s.network,
            time: s.time,
            state: s.state,
            energy: s.energy,
            rtol: s.rtol,
            integrator: s.integrator,
            tolerance: s.tolerance,
            held: s.held,
            stats_before: s.stats_before,
            layout,
            scratch,
            live: Live::default(),
        })
    }
}

/// The network's ODE with the inputs held, on the live states (`Live`), as the solver sees it.
struct HeldInputs<'a> {
    network: &'a Network,
    layout: &'a Layout,
    /// The runs of live states (`Live::runs`); None when every state is live (then the
    /// solver's vectors are the network's, and nothing is copied).
    runs: Option<&'a [(usize, usize, usize)]>,
    pattern: &'a [Vec<usize>],
    /// The simulation's scratch and full state vector, reused by every rhs call.
    /// `OdeSystem::rhs` takes `&self`, hence the cell; the solver makes its calls one after
    /// another, so the borrow never overlaps.
    work: RefCell<(&'a mut Scratch, &'a mut Vec<f64>)>,
}

impl HeldInputs<'_> {
    /// The network's evaluation at the live states `y` (the held ones at their values), its
    /// derivatives of the live states into `dydt`; the evaluation's totals into `dq` if wanted.
    fn eval(&self, y: &[f64], dydt: &mut [f64], dq: &mut [f64]) {
        let mut work = self.work.borrow_mut();
        let (scratch, full) = &mut *work;
        let e = match self.runs {
            None => {
                let e = self.network.evaluate(self.layout, y, scratch, !dq.is_empty());
                dydt.copy_from_slice(&e.derivative);
                e
            }
            Some(runs) => {
                for &(k, l, len) in runs {
                    full[k..k + len].copy_from_slice(&y[l..l + len]);
                }
                let e = self.network.evaluate(self.layout, full, scratch, !dq.is_empty());
                for &(k, l, len) in runs {
                    dydt[l..l + len].copy_from_slice(&e.derivative[k..k + len]);
                }
                e
            }
        };
        if !dq.is_empty() {
            dq.copy_from_slice(&energy::rates(e.totals()));
        }
    }
}

impl OdeSystem for HeldInputs<'_> {
    fn dim(&self) -> usize {
        self.pattern.len()
    }

    fn rhs(&self, _t: f64, y: &[f64], dydt: &mut [f64]) {
        self.eval(y, dydt, &mut [])
    }

    fn autonomous(&self) -> bool {
        true
    }

    fn jacobian_pattern(&self) -> Option<&[Vec<usize>]> {
        Some(self.pattern)
    }

    fn quadratures(&self) -> usize {
        if self.network.energy {
            ENERGIES.len()
        } else {
            0
        }
    }

    fn rhs_with_quadratures(&self, _t: f64, y: &[f64], dydt: &mut [f64], dq: &mut [f64]) {
        self.eval(y, dydt, dq)
    }
}

/// The specification a Real quantity is checked against, if it can be set.
fn spec_of(net: &Network, q: Quantity) -> Option<ParamSpec> {
    use Quantity::*;
    Some(match q {
        Param(c, i) => TYPES[net.components[c].ty].params[i].spec,
        TermParam(c, t, k) => net.components[c].terms[t].effect().params[k],
        Fluid(i) => FLUID[i],
        FluidParam(e, k) => FLUID_EFFECTS[e].params[k],
        Thermal(i) => THERMAL[i],
        Rtol => RTOL,
        InitialPressure(_) => super::interface::INITIAL_PRESSURE,
        StartPressure(_) => super::interface::START_PRESSURE,
        StartSpeed(b) => super::interface::start_speed(net.bodies[b].domain),
        _ => return None,
    })
}

impl Simulation {
    pub fn new(network: Network) -> Self {
        let layout = network.layout();
        // A network from `parse` has a defined initial state; a zero one is the fallback for
        // parameters that `initialize` will refuse.
        let state = network.initial_state(&layout).unwrap_or_else(|_| vec![0.0; layout.n_states]);
        let n = layout.n_states;
        let rtol = network.experiment.tolerance;
        let scratch = network.scratch(&layout);
        let mut held = Vec::new();
        network.held_states(&layout, &mut held);
        Self {
            network,
            time: 0.0,
            state,
            energy: [0.0; 5],
            rtol,
            integrator: Integrator::new(n - held.len()),
            tolerance: Tolerance::uniform(rtol, rtol, n),
            held,
            stats_before: Stats::default(),
            layout,
            scratch,
            live: Live::default(),
        }
    }

    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// Starts at `t0` from the description's initial state for the current parameters and inputs.
    pub fn initialize(&mut self, t0: f64) -> Result<(), String> {
        if !(self.rtol > 0.0 && self.rtol < 1.0) {
            return Err(format!("relative tolerance {} must lie in (0, 1)", self.rtol));
        }
        self.network.check_parameters()?;
        self.layout = self.network.layout();
        self.scratch = self.network.scratch(&self.layout);
        self.time = t0;
        self.state = self.network.initial_state(&self.layout)?;
        self.energy = [0.0; 5];
        let mut scratch = self.network.scratch(&self.layout);
        let e = self.network.evaluate(&self.layout, &self.state, &mut scratch, true);
        self.network.check_evaluation(&self.layout, e)?;
        if let Some(bad) = e.derivative.iter().position(|d| !d.is_finite()) {
            return Err(format!("the plant's equations are not finite at the initial state (state {bad})"));
        }
        self.tolerance = self.tolerance_for();
        self.new_integrator();
        self.stats_before = Stats::default();
        Ok(())
    }

    /// A fresh integrator for the live states of the held set as it is now (the work of the one
    /// it replaces kept in `stats_before`).
    fn new_integrator(&mut self) {
        self.stats_before += self.integrator.stats();
        self.network.held_states(&self.layout, &mut self.held);
        self.integrator = Integrator::new(self.layout.n_states - self.held.len());
        self.live.valid = false;
    }

    fn tolerance_for(&self) -> Tolerance {
        let nominal = self.network.nominal(&self.layout);
        Tolerance { rtol: self.rtol, atol: nominal.iter().map(|n| n * self.rtol).collect() }
    }

    pub fn step(&mut self, h: f64) -> Result<(), SolverError> {
        // An effect switched on or off since the last step changes the live states: the
        // integrator starts afresh on them (a new step size and Jacobian).
        self.network.held_states(&self.layout, &mut self.live.held_now);
        if self.live.held_now != self.held {
            self.new_integrator();
        }
        if !self.live.valid {
            self.live = Live::new(&self.layout, &self.held, &self.tolerance);
        }
        let t1 = self.time + h;
        let energy = if self.network.energy { &mut self.energy[..] } else { &mut [] };
        let live = &mut self.live;
        let all_live = self.held.is_empty();
        if !all_live {
            live.full.copy_from_slice(&self.state);
            for &(k, l, len) in &live.runs {
                live.y[l..l + len].copy_from_slice(&self.state[k..k + len]);
            }
        }
        let ode = HeldInputs {
            network: &self.network,
            layout: &self.layout,
            runs: (!all_live).then_some(&live.runs[..]),
            pattern: if all_live { &self.layout.pattern } else { &live.pattern },
            work: RefCell::new((&mut self.scratch, &mut live.full)),
        };
        let (y, tolerance) =
            if all_live { (&mut self.state, &self.tolerance) } else { (&mut live.y, &live.tolerance) };
        let mut result = self.integrator.advance_with_quadratures(&ode, self.time, t1, y, energy, tolerance);
        if !all_live {
            // Also after a failure: the live states are then those of the last accepted step.
            for &(k, l, len) in &live.runs {
                self.state[k..k + len].copy_from_slice(&live.y[l..l + len]);
            }
        }
        match &mut result {
            Ok(()) => self.time = t1,
            Err(e) => {
                self.time = e.t;
                e.y.clone_from(&self.state);
            }
        }
        result
    }

    /// Evaluates the network at the current state into `scratch` (with the powers).
    pub fn evaluate<'s>(&self, scratch: &'s mut Scratch) -> &'s Evaluation {
        self.network.evaluate(&self.layout, &self.state, scratch, true)
    }

    /// The network at the current state, with the powers (for tools and tests).
    pub fn evaluation(&self) -> Evaluation {
        let mut s = self.network.scratch(&self.layout);
        self.evaluate(&mut s).clone()
    }

    /// The integrators' work since `initialize`.
    pub fn solver_stats(&self) -> Stats {
        let mut s = self.stats_before.clone();
        s += self.integrator.stats();
        s
    }

    /// The value of `q` at the current state, `e` being the evaluation there. Switches give 0/1.
    pub fn value(&self, q: Quantity, e: &Evaluation) -> f64 {
        use Quantity::*;
        let l = &self.layout;
        match q {
            Output(c, k) => e.y[l.component_output[c] + k],
            // An effect that is off reads 0: the evaluation writes only those that are on, and
            // leaves what one switched off since wrote (zeroing them all costs every evaluation).
            TermOutput(c, t) | TermViscous(c, t) if !self.network.components[c].terms[t].enabled => 0.0,
            TermOutput(c, t) => e.term_y[l.component_term[c] + 2 * t],
            TermViscous(c, t) => e.term_y[l.component_term[c] + 2 * t + 1],
            Pressure(n) => e.p[n],
            BulkModulus(n) => e.beta[n],
            Loss(c) => e.loss[c],
            Energy(o) => o.value(&self.energy, e.totals()),
            HeatRejected => e.heat_rejected,
            _ => self.value_without_evaluation(q),
        }
    }

    /// The value of a quantity that the network holds (parameters, switches, inputs, the
    /// temperature), without evaluating it; NaN for what only an evaluation gives.
    pub fn value_without_evaluation(&self, q: Quantity) -> f64 {
        use Quantity::*;
        let net = &self.network;
        match q {
            Input(c, i) => net.components[c].inputs[i],
            Param(c, i) => net.components[c].params[i],
            TermEnabled(c, t) => f64::from(u8::from(net.components[c].terms[t].enabled)),
            TermParam(c, t, k) => net.components[c].terms[t].values[k],
            InitialPressure(n) => net.nodes[n].p0,
            StartPressure(n) => net.nodes[n].p_start,
            StartSpeed(b) => net.bodies[b].v_start,
            EnergyEnabled => f64::from(u8::from(net.energy)),
            Fluid(i) => net.fluid.params[i],
            FluidEnabled(x) => f64::from(u8::from(net.fluid.effects[x].enabled)),
            FluidParam(x, k) => net.fluid.effects[x].values[k],
            Thermal(i) => net.thermal.as_ref().map_or(f64::NAN, |t| t[i]),
            Temperature => match self.layout.temperature {
                Some(k) => self.state[k],
                None => net.fluid.effects[HEATING].values[T0],
            },
            Rtol => self.rtol,
            BodyPosition(b) => self.layout.body_position[b].map_or(f64::NAN, |k| self.state[k]),
            BodySpeed(b) => self.layout.body_speed[b].map_or(f64::NAN, |k| self.state[k]),
            ComponentState(c, j) => self.state[self.layout.component_state[c] + j],
            _ => f64::NAN,
        }
    }

    /// The quantity each state is, in the order of the state vector (Model Exchange publishes
    /// them): a node's pressure, or the oil volume of the reservoir that holds it; a body's
    /// speed and position; a component's states; the temperature.
    pub fn state_quantities(&self) -> Vec<Quantity> {
        use Quantity::*;
        let (net, l) = (&self.network, &self.layout);
        let mut q = vec![Rtol; l.n_states];
        for (i, k) in l.node_state.iter().enumerate() {
            if let Some(k) = k {
                q[*k] = Pressure(i);
            }
        }
        for b in 0..net.bodies.len() {
            if let Some(k) = l.body_speed[b] {
                q[k] = BodySpeed(b);
            }
            if let Some(k) = l.body_position[b] {
                q[k] = BodyPosition(b);
            }
        }
        for (c, comp) in net.components.iter().enumerate() {
            for j in 0..comp.state_count() {
                q[l.component_state[c] + j] = ComponentState(c, j);
            }
        }
        if let Some(k) = l.temperature {
            q[k] = Temperature;
        }
        q
    }

    /// The number of states besides the oil's temperature (the temperature, when it is one, is
    /// the last).
    pub fn states_without_temperature(&self) -> usize {
        self.layout.n_states - usize::from(self.layout.temperature.is_some())
    }

    /// The nominal magnitude of each state (for error tolerances).
    pub fn nominals(&self) -> Vec<f64> {
        self.network.nominal(&self.layout)
    }

    /// The number of event indicators of the network's components (fixed by its structure).
    pub fn event_indicator_count(network: &Network) -> usize {
        network.components.iter().map(|c| TYPES[c.ty].indicators).sum()
    }

    /// The components' event indicators at the current state, `e` being the evaluation there, in
    /// the order of the components.
    pub fn event_indicators(&self, e: &Evaluation, out: &mut [f64]) {
        let (net, l) = (&self.network, &self.layout);
        let fluid = e.fluid.unwrap_or_else(|| {
            net.fluid_state(net.temperature(l, &self.state)).expect("the fluid was checked at initialization")
        });
        let mut at = 0;
        let mut ports = Vec::new();
        for (i, c) in net.components.iter().enumerate() {
            let ty = TYPES[c.ty];
            if ty.indicators == 0 {
                continue;
            }
            ports.clear();
            ports.extend(c.links.iter().map(|link| match *link {
                Link::Node(n) => PortIn { p: e.p[n], ..PortIn::default() },
                Link::Body(b, f) => PortIn { p: 0.0, w: f * e.w[b], x: f * e.x[b] },
            }));
            let k = l.component_state[i];
            let ctx = Ctx {
                p: &c.params,
                options: &c.options,
                u: &c.inputs,
                s: &self.state[k..k + c.state_count()],
                ports: &ports,
                fluid: &fluid,
                terms: &c.terms,
                active: &c.active,
            };
            (ty.indicator)(&ctx, &mut out[at..at + ty.indicators]);
            at += ty.indicators;
        }
    }

    /// Whether `value` may be given to `q`; the message names the rule.
    pub fn check(&self, q: Quantity, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err(format!("{value} is not a finite number"));
        }
        match q {
            Quantity::Input(c, i) => {
                let s = &TYPES[self.network.components[c].ty].inputs[i];
                let limit = self.layout.input_limits[c][i];
                let (lo, hi) = (-limit, limit);
                if (lo..=hi).contains(&value) {
                    Ok(())
                } else {
                    Err(format!(
                        "{value} is not admissible: must be within [{lo}, {hi}] {} ({})",
                        s.unit, s.description
                    ))
                }
            }
            _ => match spec_of(&self.network, q) {
                Some(s) => s.check(value),
                None => Err("cannot be set".into()),
            },
        }
    }

    /// Sets a Real quantity (checked with `check` first).
    pub fn set(&mut self, q: Quantity, value: f64) -> Result<(), String> {
        use Quantity::*;
        self.check(q, value)?;
        let net = &mut self.network;
        match q {
            Input(c, i) => net.components[c].inputs[i] = value,
            Param(c, i) => net.components[c].params[i] = value,
            TermParam(c, t, k) => net.components[c].terms[t].values[k] = value,
            Fluid(i) => net.fluid.params[i] = value,
            FluidParam(x, k) => net.fluid.effects[x].values[k] = value,
            Thermal(i) => {
                if let Some(t) = net.thermal.as_mut() {
                    t[i] = value;
                }
            }
            InitialPressure(n) => net.nodes[n].p0 = value,
            StartPressure(n) => net.nodes[n].p_start = value,
            StartSpeed(b) => net.bodies[b].v_start = value,
            Rtol => self.rtol = value,
            _ => return Err("cannot be set".into()),
        }
        Ok(())
    }

    /// Sets a switch. Switching the oil's heating adds its temperature to the state (at its
    /// initial value) or removes it, and the integrator starts afresh on the new state vector.
    pub fn set_switch(&mut self, q: Quantity, on: bool) -> Result<(), String> {
        use Quantity::*;
        match q {
            TermEnabled(c, t) => {
                let comp = &mut self.network.components[c];
                comp.terms[t].enabled = on;
                comp.switched();
            }
            EnergyEnabled => self.network.energy = on,
            FluidEnabled(x) => {
                let was = self.network.has_temperature();
                self.network.fluid.effects[x].enabled = on;
                if x == HEATING && self.network.thermal.is_some() && on {
                    self.network.fluid.effects[x].enabled = false;
                    return Err(
                        "the plant has a [thermal] model: its heating effect cannot be on as well".into()
                    );
                }
                if self.network.has_temperature() != was {
                    if on {
                        let k = self.layout.n_states;
                        self.state.insert(k, self.network.fluid.effects[HEATING].values[T0]);
                    } else if let Some(k) = self.layout.temperature {
                        self.state.remove(k);
                    }
                    self.layout = self.network.layout();
                    self.scratch = self.network.scratch(&self.layout);
                    self.tolerance = self.tolerance_for();
                    self.new_integrator();
                }
            }
            _ => return Err("is not a switch".into()),
        }
        Ok(())
    }

    /// The name of each state: `<node>.p`, `<body>.w` (a shaft's speed), `<body>.x` and
    /// `<body>.v` (a rod's position and velocity), `<component>.<state>`, and the oil's
    /// temperature by the name of its output.
    pub fn state_names(&self) -> Vec<String> {
        let (net, l) = (&self.network, &self.layout);
        let mut names = vec![String::new(); l.n_states];
        for (i, k) in l.node_state.iter().enumerate() {
            if let Some(k) = k {
                names[*k] = format!("{}.p", net.nodes[i].name);
            }
        }
        for (i, b) in net.bodies.iter().enumerate() {
            let rod = b.domain == super::library::Domain::Translational;
            if let Some(k) = l.body_speed[i] {
                names[k] = format!("{}.{}", b.name, if rod { "v" } else { "w" });
            }
            if let Some(k) = l.body_position[i] {
                names[k] = format!("{}.x", b.name);
            }
        }
        for (i, c) in net.components.iter().enumerate() {
            for (j, (s, _)) in TYPES[c.ty].states.iter().enumerate() {
                names[l.component_state[i] + j] = format!("{}.{}", c.name, s.name);
            }
            // The effects' own states by their variable's name, `<component>.<effect>.<state>`.
            for j in TYPES[c.ty].states.len()..c.state_count() {
                if let Some((name, ..)) = c.state_decl(j) {
                    names[l.component_state[i] + j] = format!("{}.{name}", c.name);
                }
            }
        }
        if let Some(k) = l.temperature {
            names[k] = super::interface::describe(net, Quantity::Temperature).name;
        }
        names
    }

    /// The index of component `name`.
    pub fn component(&self, name: &str) -> Result<usize, String> {
        self.network.components.iter().position(|c| c.name == name).ok_or(format!("no component {name}"))
    }

    /// Sets the input `input` of component `name` (for tests and tools that skip FMI).
    pub fn set_input(&mut self, name: &str, input: &str, value: f64) -> Result<(), String> {
        let ci = self.component(name)?;
        let c = &mut self.network.components[ci];
        let ty = TYPES[c.ty];
        let i =
            ty.inputs.iter().position(|s| s.name == input).ok_or(format!("{name} has no input {input}"))?;
        c.inputs[i] = value;
        Ok(())
    }

    /// The oil temperature, K (None without a temperature model).
    pub fn temperature(&self) -> Option<f64> {
        self.layout.temperature.map(|k| self.state[k])
    }

    /// An output of the energy accounting.
    pub fn energy(&self, o: EnergyOutput) -> f64 {
        o.value(&self.energy, self.evaluation().totals())
    }

    /// Output `output` of component `name`, the pressure `<node>.p` or a component's `P_loss`.
    pub fn output(&self, name: &str, output: &str) -> Result<f64, String> {
        let e = self.evaluation();
        if output == "p" {
            if let Some(n) = self.network.nodes.iter().position(|n| n.name == name) {
                return Ok(e.p[n]);
            }
        }
        let i = self.component(name)?;
        if output == "P_loss" {
            return Ok(e.loss[i]);
        }
        let ty = TYPES[self.network.components[i].ty];
        let k = ty
            .outputs
            .iter()
            .position(|s| s.name == output)
            .ok_or(format!("{name} has no output {output}"))?;
        Ok(e.y[self.layout.component_output[i] + k])
    }

    /// The pressures that are states or held by a reservoir, with their nodes' indices (for the
    /// cavitation watch).
    pub fn pressures(&self) -> impl Iterator<Item = (usize, f64)> + '_ {
        self.network.nodes.iter().enumerate().filter_map(move |(i, node)| {
            let p = match node.holder {
                Holder::State => self.state[self.layout.node_state[i]?],
                Holder::Reservoir(c) => match TYPES[self.network.components[c].ty].role {
                    Role::Reservoir { pressure } => pressure(
                        &self.network.components[c].params,
                        self.state[self.layout.component_state[c]],
                    ),
                    _ => return None,
                },
                Holder::Tank(_) => return None,
            };
            Some((i, p))
        })
    }
}
