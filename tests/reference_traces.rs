//! The contract FMUs' model (the engine with the contract presets' interfaces, without the C
//! layer) against SPEC.md's reference traces; the pytest suite checks the same through the FMUs.
//! Tolerance from issue 2: every output channel within 1e-3 of its range at every sample.

use std::path::Path;

use eha::fmi::{FmuModel, VarType};
use eha::fmu::{Config, Model};
use eha::tools::data::Table;

/// The contract model of `variant` by value references of its names.
struct Plant {
    model: Model,
    names: Vec<(String, VarType)>,
}

impl Plant {
    fn new(variant: &str) -> Plant {
        let config: Config =
            Model::builtin().into_iter().find(|c| Model::variant(c).model_identifier == variant).unwrap();
        let names = Model::variables(&config).into_iter().map(|v| (v.name, v.var_type)).collect();
        Plant { model: Model::new(&config), names }
    }

    fn vr(&self, name: &str) -> usize {
        self.names.iter().position(|(n, _)| n == name).unwrap_or_else(|| panic!("no variable {name}"))
    }

    fn set(&mut self, name: &str, value: f64) {
        let i = self.vr(name);
        self.model.set_real(i, value).unwrap_or_else(|e| panic!("{e}"));
    }

    fn get(&self, name: &str) -> f64 {
        self.model.get_real(self.vr(name))
    }
}

/// Parses the effect and its parameters from the trace's first comment, as SPEC's files state them:
/// `... only effect NAME on: {"P": value, ...}`.
fn configure(p: &mut Plant, comment: &str) {
    let Some((_, rest)) = comment.split_once("only effect ") else {
        return;
    };
    let (name, json) = rest.split_once(" on: ").expect("effect header");
    let i = p.vr(&format!("{name}.enabled"));
    assert_eq!(p.names[i].1, VarType::Boolean);
    p.model.set_boolean(i, true).unwrap();
    let params: serde_json::Map<String, serde_json::Value> = serde_json::from_str(json).unwrap();
    for (k, v) in params {
        p.set(&format!("{name}.{k}"), v.as_f64().unwrap());
    }
}

/// Solver tolerance per trace: the default, except where the plant amplifies integration errors
/// (see `stribeck_region_amplifies_perturbations`).
fn rtol_for(file: &str) -> f64 {
    if file.starts_with("effect_cylinder_stribeck") {
        1e-8
    } else {
        1e-6
    }
}

fn check(file: &str) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/traces").join(file);
    let t = Table::read(&path).unwrap();
    let torque = file.starts_with("torque");
    let mut p = Plant::new(if torque { "eha_crane_torque" } else { "eha_crane" });
    configure(&mut p, &t.comments[0].text);
    let inputs: Vec<(usize, &str)> = if torque {
        vec![
            (t.column("motor_torque").unwrap(), "motor_torque"),
            (t.column("load_force").unwrap(), "load_force"),
        ]
    } else {
        vec![
            (t.column("motor_speed").unwrap(), "motor_speed"),
            (t.column("load_force").unwrap(), "load_force"),
        ]
    };
    let shaft = if torque { "motor_speed" } else { "motor_torque" };
    let outputs: Vec<(usize, &str)> = ["x_rod", "v_rod", "p_A", "p_B", "p_R", shaft]
        .into_iter()
        .map(|n| (t.column(n).unwrap_or_else(|| panic!("{file}: no column {n}")), n))
        .collect();
    let apply = |p: &mut Plant, row: &[f64]| {
        for (c, name) in &inputs {
            p.set(name, row[*c]);
        }
    };
    apply(&mut p, &t.rows[0]);
    p.model.initialize(t.rows[0][0], Some(rtol_for(file))).unwrap();
    let mut worst = vec![(0.0f64, 0.0f64); outputs.len()];
    let ranges: Vec<f64> = outputs
        .iter()
        .map(|(c, _)| {
            let v = t.rows.iter().map(|r| r[*c]);
            v.clone().fold(f64::MIN, f64::max) - v.fold(f64::MAX, f64::min)
        })
        .collect();
    for k in 0..t.rows.len() {
        if k > 0 {
            apply(&mut p, &t.rows[k - 1]);
            let h = t.rows[k][0] - p.model.time();
            p.model.do_step(h).unwrap_or_else(|e| panic!("{file}: {e}"));
        }
        for (j, (c, name)) in outputs.iter().enumerate() {
            let err = (p.get(name) - t.rows[k][*c]).abs() / ranges[j];
            if err > worst[j].0 {
                worst[j] = (err, t.rows[k][0]);
            }
        }
    }
    let report: Vec<String> =
        outputs.iter().zip(&worst).map(|((_, n), (e, at))| format!("{n} {e:.2e} at {at} s")).collect();
    println!("{file}: {}", report.join(", "));
    for ((_, n), (e, at)) in outputs.iter().zip(&worst) {
        assert!(*e <= 1e-3, "{file}: {n} off by {e:.3e} of its range at t = {at}");
    }
}

macro_rules! traces {
    ($($name:ident),*) => { $( #[test] fn $name() { check(concat!(stringify!($name), ".csv.gz")); } )* };
}

traces!(
    base_cycle,
    torque_cycle,
    effect_cylinder_coulomb,
    effect_cylinder_stribeck,
    effect_cylinder_pressure_friction,
    effect_cross_piston_leakage,
    effect_rod_seal_leakage,
    effect_pump_coulomb_torque,
    effect_pump_pressure_torque,
    effect_entrained_air,
    effect_turbulent_pump_leakage,
    effect_speed_dependent_leakage
);

/// Why the Stribeck trace is checked at rtol 1e-8: around 13.95 s the rod slows through the
/// falling part of the Stribeck curve (negative damping), where a perturbation of the rod speed
/// grows more than a thousandfold within 60 ms. Integration errors of rtol 1e-6 grow alike.
#[test]
fn stribeck_region_amplifies_perturbations() {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/traces/effect_cylinder_stribeck.csv.gz");
    let t = Table::read(&path).unwrap();
    let run = |perturbation: f64| {
        let mut p = Plant::new("eha_crane");
        configure(&mut p, &t.comments[0].text);
        p.set("motor_speed", t.rows[0][1]);
        p.set("load_force", t.rows[0][2]);
        p.model.initialize(0.0, Some(1e-10)).unwrap();
        let mut v = Vec::new();
        for k in 1..=13_970 {
            p.set("motor_speed", t.rows[k - 1][1]);
            p.set("load_force", t.rows[k - 1][2]);
            p.model.do_step(t.rows[k][0] - p.model.time()).unwrap();
            if k == 13_900 {
                let sim = p.model.simulation_mut();
                let v =
                    sim.state_names().iter().position(|n| n == "cylinder.rod.v").expect("the rod's speed");
                sim.state[v] += perturbation;
            }
            if k > 13_900 {
                v.push(p.get("v_rod"));
            }
        }
        v
    };
    let (a, b) = (run(0.0), run(1e-8));
    let growth = a.iter().zip(&b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / 1e-8;
    println!("a 1e-8 m/s perturbation at 13.9 s grows {growth:.0}-fold by 13.97 s");
    assert!(growth > 1000.0, "growth {growth}");
}
