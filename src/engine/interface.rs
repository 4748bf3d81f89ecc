//! What of a network can be read or set from outside, by name: its quantities (`Quantity`), and
//! the interface a plant publishes, either every quantity under its own name (generated), or the
//! list its description declares in `[interface]`, where each published variable stands for one
//! quantity, for several set together, or for a signed sum of outputs. The FMU's variables and
//! their value references come from this list; the diagnosis annotations are derived from it.

use serde::{Deserialize, Serialize};

use super::energy::EnergyOutput;
use super::fluid::{FLUID, FLUID_EFFECTS, HEATING};
use super::library::TYPES;
use super::network::{Holder, Network, THERMAL};
use crate::meta::params::{range, Bound, Fit, ParamSpec};
use crate::physics::effects::Viscous;

/// Something of a network with a value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Quantity {
    Input(usize, usize),
    Output(usize, usize),
    Param(usize, usize),
    TermEnabled(usize, usize),
    TermParam(usize, usize, usize),
    TermOutput(usize, usize),
    /// The part of a term's output that the oil's viscosity change makes.
    TermViscous(usize, usize),
    Pressure(usize),
    BulkModulus(usize),
    InitialPressure(usize),
    /// A component's dissipated power.
    Loss(usize),
    Energy(EnergyOutput),
    EnergyEnabled,
    Fluid(usize),
    FluidEnabled(usize),
    FluidParam(usize, usize),
    Thermal(usize),
    /// The oil temperature and the heat shed to the surroundings.
    Temperature,
    HeatRejected,
    Rtol,
    /// The states of the bodies and components (a node's pressure state is its `Pressure`, the
    /// oil's temperature `Temperature`): what Model Exchange publishes as continuous states. They
    /// are not in a generated interface (a described one may name them: `<body>.x`, `<body>.v` or
    /// `<body>.w`, `<component>.state.<state>`).
    BodyPosition(usize),
    BodySpeed(usize),
    ComponentState(usize, usize),
    /// A restart's initial pressure of a node with a pressure state and initial speed of a body
    /// with a speed state (`<node>.p_start`, `<body>.v_start`): the states a run may restart from
    /// when they are measured (multiple shooting). The FMU publishes them after every other
    /// variable (src/fmu/mod.rs), so that no other value reference moves.
    StartPressure(usize),
    StartSpeed(usize),
}

/// How a quantity can be used.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Access {
    Input,
    Output,
    /// A Real parameter; tunable ones may change between steps.
    Parameter {
        tunable: bool,
    },
    /// A Boolean parameter.
    Switch {
        tunable: bool,
    },
}

/// A quantity as it is published.
#[derive(Clone, Debug, PartialEq)]
pub struct Info {
    pub name: String,
    /// SI unit; None for switches.
    pub unit: Option<&'static str>,
    pub description: String,
    pub access: Access,
    /// Start value of parameters, switches (0/1) and inputs.
    pub start: Option<f64>,
    /// The admissible range [min, max] of parameters and inputs.
    pub range: Option<(f64, f64)>,
}

/// One published variable: the quantities it stands for, each with a factor (outputs are summed
/// with their factors; a parameter, switch or input sets all of them alike).
#[derive(Clone, Debug, PartialEq)]
pub struct Published {
    pub info: Info,
    pub targets: Vec<(f64, Quantity)>,
}

/// An effect as the diagnosis tools see it: its switch, its magnitude and the parameters they
/// estimate with it (published names).
#[derive(Clone, Debug, PartialEq)]
pub struct EffectNames {
    pub name: String,
    pub switch: String,
    pub magnitude: String,
    pub fit: Vec<String>,
}

/// A plant's interface: its names and its variables, in value-reference order.
#[derive(Clone, Debug, PartialEq)]
pub struct Interface {
    pub model_name: String,
    pub description: String,
    pub variables: Vec<Published>,
    pub effects: Vec<EffectNames>,
    /// Plant parameters the diagnosis may find wrong.
    pub plant_parameters: Vec<String>,
}

fn term_output_name(c: usize, t: usize, net: &Network) -> String {
    let comp = &net.components[c];
    let e = comp.terms[t].effect();
    format!("{}.{}.{}", comp.name, e.name, e.output)
}

/// Every quantity of `net`, in the order of a generated interface.
pub fn quantities(net: &Network) -> Vec<Quantity> {
    use Quantity::*;
    let mut q = Vec::new();
    for (ci, c) in net.components.iter().enumerate() {
        let ty = TYPES[c.ty];
        q.extend((0..ty.inputs.len()).filter(|&i| (ty.has_input)(&c.options, i)).map(|i| Input(ci, i)));
    }
    q.extend((0..net.nodes.len()).map(Pressure));
    q.extend((0..net.nodes.len()).map(BulkModulus));
    for (ci, c) in net.components.iter().enumerate() {
        q.extend((0..TYPES[c.ty].outputs.len()).map(|k| Output(ci, k)));
        q.push(Loss(ci));
    }
    q.push(EnergyEnabled);
    q.extend(EnergyOutput::all().map(Energy));
    for (ci, c) in net.components.iter().enumerate() {
        q.extend((0..TYPES[c.ty].params.len()).map(|i| Param(ci, i)));
        for (t, setting) in c.terms.iter().enumerate() {
            q.push(TermEnabled(ci, t));
            q.extend((0..setting.effect().params.len()).map(|k| TermParam(ci, t, k)));
            q.push(TermOutput(ci, t));
            if setting.effect().viscous != Viscous::No {
                q.push(TermViscous(ci, t));
            }
        }
    }
    q.extend(
        (0..net.nodes.len())
            .filter(|&n| !matches!(net.nodes[n].holder, Holder::Tank(_)))
            .map(InitialPressure),
    );
    q.extend((0..FLUID.len()).map(Fluid));
    for (e, fx) in FLUID_EFFECTS.iter().enumerate() {
        q.push(FluidEnabled(e));
        q.extend((0..fx.params.len()).map(|k| FluidParam(e, k)));
    }
    if net.thermal.is_some() {
        q.extend((0..THERMAL.len()).map(Thermal));
    }
    q.extend([Temperature, HeatRejected]);
    q.push(Rtol);
    q
}

/// The restart parameters of `net`: a start pressure per node with a pressure state, a start
/// speed per body with a speed state.
pub fn start_quantities(net: &Network) -> Vec<Quantity> {
    let l = net.layout();
    let mut q: Vec<Quantity> =
        (0..net.nodes.len()).filter(|&n| l.node_state[n].is_some()).map(Quantity::StartPressure).collect();
    q.extend((0..net.bodies.len()).filter(|&b| l.body_speed[b].is_some()).map(Quantity::StartSpeed));
    q
}

/// The state quantities of `net` (bodies' positions and speeds, components' states), in no
/// particular order: the names a described interface may use beside `quantities`.
pub fn state_quantities(net: &Network) -> Vec<Quantity> {
    use Quantity::*;
    let l = net.layout();
    let mut q = Vec::new();
    for b in 0..net.bodies.len() {
        q.extend(l.body_position[b].map(|_| BodyPosition(b)));
        q.extend(l.body_speed[b].map(|_| BodySpeed(b)));
    }
    for (ci, c) in net.components.iter().enumerate() {
        q.extend((0..c.state_count()).map(|j| ComponentState(ci, j)));
    }
    q
}

fn param_info(name: String, tunable: bool, s: &ParamSpec, value: f64) -> Info {
    Info {
        name,
        unit: Some(s.unit),
        description: s.description.into(),
        access: Access::Parameter { tunable },
        start: Some(value),
        range: Some(s.range()),
    }
}

fn output(name: String, unit: &'static str, description: String) -> Info {
    Info { name, unit: Some(unit), description, access: Access::Output, start: None, range: None }
}

fn switch(name: String, tunable: bool, description: String, on: bool) -> Info {
    Info {
        name,
        unit: None,
        description,
        access: Access::Switch { tunable },
        start: Some(if on { 1.0 } else { 0.0 }),
        range: None,
    }
}

/// A node's initial pressure.
pub const INITIAL_PRESSURE: ParamSpec = ParamSpec {
    name: "p0",
    unit: "Pa",
    default: 1e5,
    bound: Bound::Within(1e3, 1e8),
    description: "initial absolute pressure",
    fit: Fit::Shape,
};

/// A restart's initial pressure (0: none, the description's initial state holds).
pub const START_PRESSURE: ParamSpec = ParamSpec {
    name: "p_start",
    unit: "Pa",
    default: 0.0,
    bound: Bound::Within(0.0, 1e8),
    description: "initial absolute pressure of a restart from a measured state (0: none)",
    fit: Fit::Fixed,
};

/// A restart's initial speed of a body (0: at rest), translational or rotational.
pub fn start_speed(domain: super::library::Domain) -> ParamSpec {
    let (name, unit) = match domain {
        super::library::Domain::Translational => ("v_start", "m/s"),
        _ => ("w_start", "rad/s"),
    };
    ParamSpec {
        name,
        unit,
        default: 0.0,
        bound: Bound::Any,
        description: "initial speed of a restart from a measured state (0: at rest)",
        fit: Fit::Fixed,
    }
}

/// The RTOL parameter's declaration.
pub const RTOL: ParamSpec = ParamSpec {
    name: "rtol",
    unit: "1",
    default: 1e-6,
    bound: Bound::Within(1e-12, 0.1),
    description: "relative tolerance of the embedded integrator, used unless fmi2SetupExperiment defines one",
    fit: Fit::Fixed,
};

/// How a quantity is published under its own name.
pub fn describe(net: &Network, q: Quantity) -> Info {
    use Quantity::*;
    let comp = |ci: usize| (&net.components[ci], TYPES[net.components[ci].ty]);
    let heating = net.thermal.is_none();
    match q {
        Input(ci, i) => {
            let (c, ty) = comp(ci);
            let s = &ty.inputs[i];
            Info {
                name: format!("{}.{}", c.name, s.name),
                unit: Some(s.unit),
                description: s.description.into(),
                access: Access::Input,
                start: Some(c.inputs[i]),
                range: Some(range(Bound::Any, s.unit)),
            }
        }
        Output(ci, k) => {
            let (c, ty) = comp(ci);
            let s = &ty.outputs[k];
            output(format!("{}.{}", c.name, s.name), s.unit, format!("{} ({})", s.description, c.name))
        }
        Pressure(n) => output(
            format!("{}.p", net.nodes[n].name),
            "Pa",
            format!("absolute pressure of node {}", net.nodes[n].name),
        ),
        BulkModulus(n) => output(
            format!("{}.beta", net.nodes[n].name),
            "Pa",
            format!("effective bulk modulus of the oil at node {} (with entrained air, if on)", net.nodes[n].name),
        ),
        InitialPressure(n) => {
            let node = &net.nodes[n];
            Info {
                description: format!("initial absolute pressure of node {}", node.name),
                ..param_info(format!("{}.p0", node.name), false, &INITIAL_PRESSURE, node.p0)
            }
        }
        Param(ci, i) => {
            let (c, ty) = comp(ci);
            let s = &ty.params[i].spec;
            param_info(format!("{}.{}", c.name, s.name), false, s, c.params[i])
        }
        TermEnabled(ci, t) => {
            let c = &net.components[ci];
            let e = c.terms[t].effect();
            switch(
                format!("{}.{}.enabled", c.name, e.name),
                true,
                format!("switches on the effect of {}: {}", c.name, e.description),
                c.terms[t].enabled,
            )
        }
        TermParam(ci, t, k) => {
            let c = &net.components[ci];
            let e = c.terms[t].effect();
            param_info(format!("{}.{}.{}", c.name, e.name, e.params[k].name), true, &e.params[k], c.terms[t].values[k])
        }
        TermOutput(ci, t) => {
            let e = net.components[ci].terms[t].effect();
            output(
                term_output_name(ci, t, net),
                e.unit,
                format!("{} (the effect's own contribution; 0 when it is off)", e.description),
            )
        }
        TermViscous(ci, t) => {
            let e = net.components[ci].terms[t].effect();
            output(
                format!("{}_visc", term_output_name(ci, t, net)),
                e.unit,
                "the part of the effect's output that the oil's viscosity change makes (0 at the reference temperature)"
                    .into(),
            )
        }
        Loss(ci) => output(
            format!("{}.P_loss", net.components[ci].name),
            "W",
            format!("power dissipated in {}", net.components[ci].name),
        ),
        Energy(o) => {
            let (name, unit, description) = o.describe();
            let description =
                if o.integrated() { format!("{description} (0 unless energy.enabled)") } else { description.into() };
            output(name, unit, description)
        }
        EnergyEnabled => switch(
            "energy.enabled".into(),
            false,
            "integrates the energy counters energy.E_* (and so E_stored and eta_cycle); the powers and losses are outputs either way".into(),
            net.energy,
        ),
        // The evaluation reads the oil's parameters afresh each time: they may change between steps.
        Fluid(i) => param_info(format!("fluid.{}", FLUID[i].name), true, &FLUID[i], net.fluid.params[i]),
        FluidEnabled(e) => switch(
            format!("fluid.{}.enabled", FLUID_EFFECTS[e].name),
            true,
            format!("switches on the effect of the oil: {}", FLUID_EFFECTS[e].description),
            net.fluid.effects[e].enabled,
        ),
        FluidParam(e, k) => {
            let fx = &FLUID_EFFECTS[e];
            param_info(format!("fluid.{}.{}", fx.name, fx.params[k].name), true, &fx.params[k], net.fluid.effects[e].values[k])
        }
        Thermal(i) => {
            let t = net.thermal.as_ref().expect("published only with a thermal model");
            param_info(format!("thermal.{}", THERMAL[i].name), false, &THERMAL[i], t[i])
        }
        Temperature if heating => output(
            format!("fluid.{}.T", FLUID_EFFECTS[HEATING].name),
            "K",
            "oil temperature (its initial value while the heating effect is off)".into(),
        ),
        Temperature => output(
            "thermal.T".into(),
            "K",
            "oil temperature (the viscosity follows it; fluid.temperature is then unused)".into(),
        ),
        HeatRejected if heating => output(
            format!("fluid.{}.P_shed", FLUID_EFFECTS[HEATING].name),
            "W",
            "heat the oil sheds to the surroundings (0 while the heating effect is off)".into(),
        ),
        HeatRejected => output(
            "thermal.P_rejected".into(),
            "W",
            "heat shed to the ambient by convection and radiation".into(),
        ),
        Rtol => param_info("solver.rtol".into(), false, &RTOL, net.experiment.tolerance),
        BodyPosition(b) => {
            let body = &net.bodies[b];
            output(format!("{}.x", body.name), "m", format!("position of {} (a state)", body.name))
        }
        BodySpeed(b) => {
            let body = &net.bodies[b];
            let (name, unit) = match body.domain {
                super::library::Domain::Translational => ("v", "m/s"),
                _ => ("w", "rad/s"),
            };
            output(format!("{}.{name}", body.name), unit, format!("speed of {} (a state)", body.name))
        }
        ComponentState(ci, j) => {
            let c = &net.components[ci];
            let (name, unit, description, _) = c.state_decl(j).expect("a state of the component");
            output(format!("{}.{name}", c.name), unit, format!("{description} of {} (a state)", c.name))
        }
        StartPressure(n) => {
            let node = &net.nodes[n];
            Info {
                description: format!(
                    "initial absolute pressure of node {} when a run restarts from a measured state; \
                     0: none (p0 and the plant at rest decide)",
                    node.name
                ),
                ..param_info(format!("{}.p_start", node.name), false, &START_PRESSURE, node.p_start)
            }
        }
        StartSpeed(b) => {
            let body = &net.bodies[b];
            let s = start_speed(body.domain);
            Info {
                description: format!(
                    "initial speed of {} when a run restarts from a measured state (0: at rest)",
                    body.name
                ),
                ..param_info(format!("{}.{}", body.name, s.name), false, &s, body.v_start)
            }
        }
    }
}

/// The effects and plant parameters of a generated interface: every configured term and fluid
/// effect is an effect; every physical parameter of a component or of the oil (not a numerical
/// one) may be wrong.
fn generated_annotations(net: &Network) -> (Vec<EffectNames>, Vec<String>) {
    let mut effects = Vec::new();
    for c in &net.components {
        for s in &c.terms {
            let e = s.effect();
            let full = |p: &ParamSpec| format!("{}.{}.{}", c.name, e.name, p.name);
            effects.push(EffectNames {
                name: format!("{}.{}", c.name, e.name),
                switch: format!("{}.{}.enabled", c.name, e.name),
                magnitude: full(e.magnitude()),
                fit: e.params.iter().filter(|p| p.fit != Fit::Fixed).map(full).collect(),
            });
        }
    }
    for fx in FLUID_EFFECTS {
        let full = |p: &ParamSpec| format!("fluid.{}.{}", fx.name, p.name);
        let magnitude = fx.params.iter().find(|p| p.fit == Fit::Magnitude).unwrap_or(&fx.params[0]);
        effects.push(EffectNames {
            name: format!("fluid.{}", fx.name),
            switch: format!("fluid.{}.enabled", fx.name),
            magnitude: full(magnitude),
            fit: fx.params.iter().filter(|p| p.fit != Fit::Fixed).map(full).collect(),
        });
    }
    let mut plant = Vec::new();
    for c in &net.components {
        for p in TYPES[c.ty].params.iter().filter(|p| p.spec.fit == Fit::Shape) {
            plant.push(format!("{}.{}", c.name, p.spec.name));
        }
    }
    plant.extend(FLUID.iter().filter(|p| p.fit == Fit::Shape).map(|p| format!("fluid.{}", p.name)));
    (effects, plant)
}

impl Interface {
    /// Every quantity under its own name.
    pub fn generated(net: &Network) -> Interface {
        let variables = quantities(net)
            .into_iter()
            .map(|q| Published { info: describe(net, q), targets: vec![(1.0, q)] })
            .collect();
        let (effects, plant_parameters) = generated_annotations(net);
        let description = if net.description.is_empty() {
            format!("plant {} generated from its description", net.name)
        } else {
            net.description.clone()
        };
        Interface { model_name: net.name.clone(), description, variables, effects, plant_parameters }
    }

    /// The published variable of that name.
    pub fn find(&self, name: &str) -> Option<usize> {
        self.variables.iter().position(|v| v.info.name == name)
    }
}

/// One variable of an `[interface]`, as the description declares it.
#[derive(Clone, Debug, PartialEq)]
pub struct Declared {
    pub name: String,
    /// Quantity names, each with its sign.
    pub of: Vec<(f64, String)>,
    pub description: Option<String>,
    /// Publish a tunable parameter or switch as fixed.
    pub fixed: bool,
}

/// Parses a target: a name, or a signed sum `a + b - c` (outputs only).
pub fn parse_sum(text: &str) -> Result<Vec<(f64, String)>, String> {
    let mut out = Vec::new();
    let mut sign = 1.0;
    let mut expect_term = true;
    for token in text.split_whitespace().flat_map(split_signs) {
        match (token, expect_term) {
            ("+", true) => {}
            ("-", true) => sign = -sign,
            ("+", false) => expect_term = true,
            ("-", false) => {
                sign = -1.0;
                expect_term = true;
            }
            (name, true) => {
                out.push((sign, name.to_string()));
                sign = 1.0;
                expect_term = false;
            }
            (name, false) => return Err(format!("`{name}`: expected + or - between names")),
        }
    }
    if out.is_empty() || expect_term {
        return Err(format!("`{text}` is not a name or a sum of names"));
    }
    Ok(out)
}

/// Splits leading and trailing signs off a whitespace-separated token ("-a" -> "-", "a").
fn split_signs(token: &str) -> Vec<&str> {
    let mut parts = Vec::new();
    let mut rest = token;
    while let Some(r) = rest.strip_prefix(['+', '-']) {
        parts.push(&rest[..1]);
        rest = r;
    }
    let mut tail = Vec::new();
    while let Some(r) = rest.strip_suffix(['+', '-']) {
        tail.push(&rest[rest.len() - 1..]);
        rest = r;
    }
    if !rest.is_empty() {
        parts.push(rest);
    }
    parts.extend(tail.into_iter().rev());
    parts
}

/// The interface a description declares: `declared` in order, each resolved against the
/// network's quantities. Errors name the variable (the parser adds where it stands).
pub fn declared(
    net: &Network,
    model_name: String,
    description: String,
    declared: &[Declared],
) -> Result<Interface, (usize, String)> {
    let mut all = quantities(net);
    all.extend(state_quantities(net));
    all.extend(start_quantities(net));
    let infos: Vec<Info> = all.iter().map(|q| describe(net, *q)).collect();
    let lookup = |name: &str| infos.iter().position(|i| i.name == name);
    let mut variables: Vec<Published> = Vec::new();
    for (k, d) in declared.iter().enumerate() {
        let err = |m: String| (k, format!("{}: {m}", d.name));
        if variables.iter().any(|v| v.info.name == d.name) {
            return Err(err("published twice".into()));
        }
        let mut targets = Vec::new();
        let mut first: Option<&Info> = None;
        for (sign, name) in &d.of {
            let i = lookup(name).ok_or_else(|| err(format!("`{name}` is not a quantity of the plant")))?;
            let info = &infos[i];
            if let Some(f) = first {
                if kind(f.access) != kind(info.access) || f.unit != info.unit {
                    return Err(err(format!(
                        "`{name}` ({:?}, {}) does not go with `{}` ({:?}, {})",
                        info.access,
                        info.unit.unwrap_or("-"),
                        f.name,
                        f.access,
                        f.unit.unwrap_or("-")
                    )));
                }
            } else {
                first = Some(info);
            }
            targets.push((*sign, all[i]));
        }
        let first = first.ok_or_else(|| err("stands for nothing".into()))?;
        if first.access != Access::Output && (targets.len() > 1 && d.of.iter().any(|(s, _)| *s < 0.0)) {
            return Err(err("only outputs may stand for a difference".into()));
        }
        let mut info = Info {
            name: d.name.clone(),
            description: d.description.clone().unwrap_or_else(|| first.description.clone()),
            ..first.clone()
        };
        // Several parameters set together are tunable only if each one is.
        let tunable = targets.iter().all(|(_, q)| {
            matches!(
                describe(net, *q).access,
                Access::Parameter { tunable: true } | Access::Switch { tunable: true }
            )
        });
        info.access = match info.access {
            Access::Parameter { .. } => Access::Parameter { tunable },
            Access::Switch { .. } => Access::Switch { tunable },
            a => a,
        };
        if d.fixed {
            info.access = match info.access {
                Access::Parameter { .. } => Access::Parameter { tunable: false },
                Access::Switch { .. } => Access::Switch { tunable: false },
                _ => return Err(err("only parameters and switches can be published as fixed".into())),
            };
        }
        variables.push(Published { info, targets });
    }
    let effects = declared_effects(net, &variables);
    let restart = |q: &Quantity| matches!(q, Quantity::StartPressure(_) | Quantity::StartSpeed(_));
    let plant_parameters = variables
        .iter()
        .filter(|v| {
            v.info.access == Access::Parameter { tunable: false }
                && !v.targets.iter().any(|(_, q)| *q == Quantity::Rtol || restart(q))
        })
        .map(|v| v.info.name.clone())
        .collect();
    Ok(Interface { model_name, description, variables, effects, plant_parameters })
}

/// Input, output, parameter or switch, whatever the tunability.
fn kind(a: Access) -> u8 {
    match a {
        Access::Input => 0,
        Access::Output => 1,
        Access::Parameter { .. } => 2,
        Access::Switch { .. } => 3,
    }
}

/// The effects of a declared interface: every published switch `X.enabled` of effects is the
/// effect X; its magnitude and fitted parameters are the published variables that stand for the
/// magnitude and fitted parameters of the first effect it switches.
fn declared_effects(net: &Network, variables: &[Published]) -> Vec<EffectNames> {
    let published = |q: Quantity| {
        variables.iter().find(|v| v.targets.iter().any(|(_, t)| *t == q)).map(|v| v.info.name.clone())
    };
    let mut out = Vec::new();
    for v in variables {
        let Some(name) = v.info.name.strip_suffix(".enabled") else { continue };
        let (magnitude, fitted): (Quantity, Vec<Quantity>) = match v.targets[0].1 {
            Quantity::TermEnabled(c, t) => {
                let e = net.components[c].terms[t].effect();
                let k = e.params.iter().position(|p| std::ptr::eq(p, e.magnitude())).unwrap_or(0);
                let fit = (0..e.params.len()).filter(|&i| e.params[i].fit != Fit::Fixed);
                (Quantity::TermParam(c, t, k), fit.map(|i| Quantity::TermParam(c, t, i)).collect())
            }
            Quantity::FluidEnabled(e) => {
                let ps = FLUID_EFFECTS[e].params;
                let k = ps.iter().position(|p| p.fit == Fit::Magnitude).unwrap_or(0);
                let fit = (0..ps.len()).filter(|&i| ps[i].fit != Fit::Fixed);
                (Quantity::FluidParam(e, k), fit.map(|i| Quantity::FluidParam(e, i)).collect())
            }
            _ => continue,
        };
        let Some(magnitude) = published(magnitude) else { continue };
        out.push(EffectNames {
            name: name.to_string(),
            switch: v.info.name.clone(),
            magnitude,
            fit: fitted.into_iter().filter_map(published).collect(),
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_of_names() {
        assert_eq!(parse_sum("a.b").unwrap(), vec![(1.0, "a.b".to_string())]);
        assert_eq!(parse_sum("-a").unwrap(), vec![(-1.0, "a".to_string())]);
        assert_eq!(
            parse_sum("a + b -c").unwrap(),
            vec![(1.0, "a".to_string()), (1.0, "b".to_string()), (-1.0, "c".to_string())]
        );
        assert!(parse_sum("a b").unwrap_err().contains("expected + or -"));
        assert!(parse_sum("a +").is_err());
        assert!(parse_sum("").is_err());
    }
}
