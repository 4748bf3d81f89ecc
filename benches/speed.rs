//! The speed of the one engine (issue 16): five cycles through the FMI 2.0 API at 1 ms
//! communication steps, rtol 1e-6, as an importer runs them (inputs set before each step, the
//! outputs read after it). Each is run `REPEATS` times, interleaved with the same cycle on the
//! engine's simulation without the FMI layer (the baseline, side by side); the bench prints the
//! medians, the real-time factors against their targets, the rhs evaluations per step, and for
//! the two contract cycles the worst error against SPEC's reference trace.
//!
//! Run: `cargo bench --bench speed` (`-- NAME` runs the cases whose name contains NAME).

use std::ffi::CString;
use std::path::Path;
use std::time::Instant;

use eha::engine::simulation::Simulation;
use eha::fmi::model_description::guid;
use eha::fmi::FmuModel;
use eha::fmi2_exports::*;
use eha::fmu::{Config, Model};
use eha::tools::data::Table;
use fmi_sys::fmi2 as sys;

const REPEATS: usize = 7;
const H: f64 = 1e-3;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// A cycle: the inputs (FMU variable names; engine component and input) at every step, and the
/// outputs to read.
struct Cycle {
    name: &'static str,
    target: f64,
    config: Config,
    /// Description text for the FMU's resources (None: a built-in plant).
    resource: Option<String>,
    inputs: Vec<(&'static str, (&'static str, &'static str))>,
    /// Input values per step (row k is set before the step from t_k).
    rows: Vec<Vec<f64>>,
    outputs: Vec<&'static str>,
    /// The reference trace's outputs per row, to compare with (contract cycles).
    reference: Option<Vec<Vec<f64>>>,
}

impl Cycle {
    fn horizon(&self) -> f64 {
        (self.rows.len() - 1) as f64 * H
    }
}

fn preset(name: &str) -> (Config, String) {
    let path = format!("{}/presets/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    let mut text = std::fs::read_to_string(&path).unwrap();
    // `EHA_BENCH_EFFECTS=declared`: built with only the effects it declares, for the effects-off
    // ratios of scripts/bench_instructions.sh.
    if std::env::var("EHA_BENCH_EFFECTS").is_ok_and(|v| v == "declared") {
        text = text.replacen("[plant]\n", "[plant]\neffects = \"declared\"\n", 1);
    }
    (Config::parse(&path, &text).unwrap_or_else(|e| panic!("{e}")), text)
}

fn builtin(id: &str) -> Config {
    Model::builtin().into_iter().find(|c| Model::variant(c).model_identifier == id).unwrap()
}

fn trace(file: &str) -> Table {
    Table::read(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/traces").join(file)).unwrap()
}

/// SPEC's base cycle (or its first `seconds`) on `config`, with the reference trace's outputs.
fn base_cycle(
    name: &'static str,
    target: f64,
    config: Config,
    resource: Option<String>,
    seconds: f64,
) -> Cycle {
    let t = trace("base_cycle.csv.gz");
    let n = ((seconds / H).round() as usize + 1).min(t.rows.len());
    let cols: Vec<usize> = ["motor_speed", "load_force"].iter().map(|c| t.column(c).unwrap()).collect();
    let outs = ["x_rod", "v_rod", "p_A", "p_B", "p_R", "motor_torque"];
    let ocols: Vec<usize> = outs.iter().map(|c| t.column(c).unwrap()).collect();
    let contract = resource.is_none();
    Cycle {
        name,
        target,
        config,
        resource,
        inputs: if contract {
            vec![("motor_speed", ("drive", "speed")), ("load_force", ("cylinder", "load_force"))]
        } else {
            vec![("drive.speed", ("drive", "speed")), ("cylinder.load_force", ("cylinder", "load_force"))]
        },
        rows: t.rows[..n].iter().map(|r| cols.iter().map(|&c| r[c]).collect()).collect(),
        outputs: if contract {
            outs.to_vec()
        } else {
            vec!["cylinder.x", "cylinder.v", "A.p", "B.p", "R.p", "drive.torque"]
        },
        reference: contract
            .then(|| t.rows[..n].iter().map(|r| ocols.iter().map(|&c| r[c]).collect()).collect()),
    }
}

fn torque_cycle() -> Cycle {
    let t = trace("torque_cycle.csv.gz");
    let cols: Vec<usize> = ["motor_torque", "load_force"].iter().map(|c| t.column(c).unwrap()).collect();
    let outs = ["x_rod", "v_rod", "p_A", "p_B", "p_R", "motor_speed"];
    let ocols: Vec<usize> = outs.iter().map(|c| t.column(c).unwrap()).collect();
    Cycle {
        name: "eha_crane_torque, torque cycle",
        target: 2000.0,
        config: builtin("eha_crane_torque"),
        resource: None,
        inputs: vec![("motor_torque", ("drive", "torque")), ("load_force", ("cylinder", "load_force"))],
        rows: t.rows.iter().map(|r| cols.iter().map(|&c| r[c]).collect()).collect(),
        outputs: outs.to_vec(),
        reference: Some(t.rows.iter().map(|r| ocols.iter().map(|&c| r[c]).collect()).collect()),
    }
}

/// hst: the pump shaft at 1500 rpm, the displacement stepped every 2 s (0.25, 0.5, 1, 0.5,
/// -0.5 of full), the flywheel under a 10 N m load torque, 10 s.
fn hst() -> Cycle {
    let (config, text) = preset("hst");
    let w = 1500.0 * std::f64::consts::PI / 30.0;
    let steps = [0.25, 0.5, 1.0, 0.5, -0.5];
    let rows = (0..=10_000).map(|k| vec![w, steps[(k / 2000).min(4)], 10.0]).collect();
    Cycle {
        name: "hst, displacement steps, 10 s",
        target: 1000.0,
        config,
        resource: Some(text),
        inputs: vec![
            ("drive.speed", ("drive", "speed")),
            ("pump.fraction", ("pump", "fraction")),
            ("flywheel.load_torque", ("flywheel", "load_torque")),
        ],
        rows,
        outputs: vec!["motor.speed", "P1.p", "P2.p", "charge.p"],
        reference: None,
    }
}

/// loader_lift: the load-holding valves opened, 0.5 s at rest, a 0.3 m lift at 0.1 m/s under
/// 50 kN, 1 s at rest (4.5 s), the position loop following the ramp.
fn loader_lift() -> Cycle {
    let (config, text) = preset("loader_lift");
    let mut rows = Vec::new();
    let mut x_ref = 0.2;
    for (v, t) in [(0.0, 0.5), (0.1, 3.0), (0.0, 1.0)] {
        for _ in 0..(t / H).round() as usize {
            rows.push(vec![x_ref, v, 50e3, 1.0, 1.0]);
            x_ref += v * H;
        }
    }
    rows.push(rows.last().unwrap().clone());
    Cycle {
        name: "loader_lift, 0.3 m lift under 50 kN",
        target: 150.0,
        config,
        resource: Some(text),
        inputs: vec![
            ("drive.x_ref", ("drive", "x_ref")),
            ("drive.v_ref", ("drive", "v_ref")),
            ("cylinder.load_force", ("cylinder", "load_force")),
            ("lhv_A.command", ("lhv_A", "command")),
            ("lhv_B.command", ("lhv_B", "command")),
        ],
        rows,
        outputs: vec!["cylinder.x", "A.p", "B.p", "drive.P_dc"],
        reference: None,
    }
}

/// The contract plant with `n` hoses (0.25 m, 12 mm) in series between pump A and chamber A.
fn hoses(n: usize) -> (Config, String) {
    let text = include_str!("../presets/eha_crane.toml");
    let text = &text[..text.find("\n[interface]\n").unwrap()];
    let mut s = text.replacen("name = \"eha_crane\"", &format!("name = \"eha_crane_hoses{n}\""), 1);
    s = s.replace("ports = [\"pump_A.b\", \"cylinder.a\", ", "ports = [\"pump_A.b\", \"hose_1.a\", ");
    for i in 1..=n {
        s += &format!("\n[components.hose_{i}]\ntype = \"hose\"\nlength = 0.25\ndiameter = 0.012\n");
        let next = if i == n { "cylinder.a".to_string() } else { format!("hose_{}.a", i + 1) };
        s += &format!(
            "\n[[connect]]\nname = \"H{i}\"\nports = [\"hose_{i}.b\", \"{next}\"]\np0 = 1182355.3\n"
        );
    }
    (Config::parse("hoses.toml", &s).unwrap_or_else(|e| panic!("{e}")), s)
}

struct Run {
    wall: f64,
    rhs_per_step: f64,
    /// The solver's counters over the run and the state count.
    stats: eha::solver::Stats,
    states: usize,
    outputs: Vec<Vec<f64>>,
}

/// One run through the exported FMI functions.
fn run_fmi(c: &Cycle, dir: &Path) -> Run {
    let vars = Model::variables(&c.config);
    let vr = |n: &str| vars.iter().position(|v| v.name == n).unwrap_or_else(|| panic!("no {n}")) as u32;
    let inputs: Vec<u32> = c.inputs.iter().map(|(n, _)| vr(n)).collect();
    let outputs: Vec<u32> = c.outputs.iter().map(|n| vr(n)).collect();
    let name = CString::new("bench").unwrap();
    let g = CString::new(guid::<Model>(&c.config)).unwrap();
    let uri = CString::new(format!("file://{}", dir.join("resources").display())).unwrap();
    let callbacks = sys::fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let mut rows = Vec::with_capacity(c.rows.len());
    let ok = sys::fmi2Status_fmi2OK;
    let start = Instant::now();
    let (stats, states);
    unsafe {
        let location = if c.resource.is_some() { uri.as_ptr() } else { std::ptr::null() };
        let inst = fmi2Instantiate(
            name.as_ptr(),
            sys::fmi2Type_fmi2CoSimulation,
            g.as_ptr(),
            location,
            &callbacks,
            0,
            0,
        );
        assert!(!inst.is_null(), "{}: instantiation failed", c.name);
        assert_eq!(fmi2SetupExperiment(inst, 1, 1e-6, 0.0, 0, 0.0), ok);
        assert_eq!(fmi2EnterInitializationMode(inst), ok);
        assert_eq!(fmi2SetReal(inst, inputs.as_ptr(), inputs.len(), c.rows[0].as_ptr()), ok);
        assert_eq!(fmi2ExitInitializationMode(inst), ok);
        let mut y = vec![0.0; outputs.len()];
        assert_eq!(fmi2GetReal(inst, outputs.as_ptr(), outputs.len(), y.as_mut_ptr()), ok);
        rows.push(y.clone());
        for k in 1..c.rows.len() {
            assert_eq!(fmi2SetReal(inst, inputs.as_ptr(), inputs.len(), c.rows[k - 1].as_ptr()), ok);
            let status = fmi2DoStep(inst, (k - 1) as f64 * H, H, 1);
            assert!(status == ok || status == sys::fmi2Status_fmi2Warning, "{}: step {k}", c.name);
            assert_eq!(fmi2GetReal(inst, outputs.as_ptr(), outputs.len(), y.as_mut_ptr()), ok);
            rows.push(y.clone());
        }
        let model = &*(inst as *const eha::fmi::instance::Instance<Model>);
        stats = model.model().simulation().solver_stats().clone();
        states = model.model().simulation().layout().n_states;
        fmi2Terminate(inst);
        fmi2FreeInstance(inst);
    }
    Run {
        wall: start.elapsed().as_secs_f64(),
        rhs_per_step: stats.rhs_evals as f64 / (c.rows.len() - 1) as f64,
        stats,
        states,
        outputs: rows,
    }
}

/// The baseline: the same cycle on the engine's simulation, without the FMI layer.
fn run_engine(c: &Cycle) -> f64 {
    let start = Instant::now();
    let mut sim = Simulation::new(c.config.0.network.clone());
    let set = |sim: &mut Simulation, row: &[f64]| {
        for ((_, (comp, input)), v) in c.inputs.iter().zip(row) {
            sim.set_input(comp, input, *v).unwrap();
        }
    };
    set(&mut sim, &c.rows[0]);
    sim.initialize(0.0).unwrap();
    let mut scratch = sim.network.scratch(sim.layout());
    let mut sink = 0.0;
    for k in 1..c.rows.len() {
        set(&mut sim, &c.rows[k - 1]);
        sim.step(H).unwrap();
        sink += sim.evaluate(&mut scratch).p[0];
    }
    std::hint::black_box(sink);
    start.elapsed().as_secs_f64()
}

fn main() {
    let filter: Option<String> = std::env::args().skip(1).find(|a| !a.starts_with('-'));
    let (h32, h32_text) = hoses(32);
    let cases = [
        base_cycle("eha_crane, base cycle", 2000.0, builtin("eha_crane"), None, 20.0),
        torque_cycle(),
        hst(),
        loader_lift(),
        base_cycle("eha_crane + 32 hoses, 10 s of the base cycle", 200.0, h32, Some(h32_text), 10.0),
    ];
    let dir = std::env::temp_dir().join(format!("eha-bench-{}", std::process::id()));
    if let Ok(variant) = std::env::var("EHA_BENCH_EFFECTS_OFF_ONCE") {
        return effects_off_once(&variant, &dir);
    }
    if let Ok(name) = std::env::var("EHA_BENCH_ONCE") {
        return once(&cases, &name, &dir);
    }
    println!("engine speed through the FMI API at 1 ms steps, rtol 1e-6, median of {REPEATS} runs; baseline: the engine without the FMI layer, run alternately");
    for c in cases.iter().filter(|c| filter.as_ref().is_none_or(|f| c.name.contains(f.as_str()))) {
        std::fs::create_dir_all(dir.join("resources")).unwrap();
        if let Some(text) = &c.resource {
            std::fs::write(dir.join("resources").join(eha::fmu::PLANT_FILE), text).unwrap();
        }
        let (mut fmi, mut base, mut last) = (Vec::new(), Vec::new(), None);
        for _ in 0..REPEATS {
            let r = run_fmi(c, &dir);
            fmi.push(r.wall);
            base.push(run_engine(c));
            last = Some(r);
        }
        let r = last.unwrap();
        let (m, b) = (median(fmi), median(base));
        let rt = c.horizon() / m;
        println!(
            "  {:<46} {:>5.1} s: {:>8.2} ms -> {:>6.0}x real time (target {:>4.0}x{}); baseline {:.2} ms ({:.0}x), FMI/baseline {:.3}; {:.2} rhs/step",
            c.name,
            c.horizon(),
            m * 1e3,
            rt,
            c.target,
            if rt >= c.target { ", met" } else { ", NOT met" },
            b * 1e3,
            c.horizon() / b,
            m / b,
            r.rhs_per_step
        );
        let per = |n: u64| n as f64 / (c.rows.len() - 1) as f64;
        println!(
            "      {} states; per 1 ms step: {:.2} solver steps, {:.3} rejected, {:.3} Jacobians, {:.3} LU factorizations",
            r.states,
            per(r.stats.steps),
            per(r.stats.rejected),
            per(r.stats.jacobians),
            per(r.stats.factorizations)
        );
        if let Some(reference) = &c.reference {
            let mut worst = Vec::new();
            for (j, name) in c.outputs.iter().enumerate() {
                let col: Vec<f64> = reference.iter().map(|row| row[j]).collect();
                let range = col.iter().cloned().fold(f64::MIN, f64::max)
                    - col.iter().cloned().fold(f64::MAX, f64::min);
                let e = col.iter().zip(&r.outputs).map(|(a, y)| (a - y[j]).abs() / range).fold(0.0, f64::max);
                worst.push(format!("{name} {e:.2e}"));
            }
            println!("      max error vs SPEC's trace (fraction of range): {}", worst.join(", "));
        }
    }
    if filter.as_ref().is_none_or(|f| "effects".contains(f.as_str())) {
        effects_off(&dir);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `EHA_BENCH_ONCE=NAME`: one run through the FMI API of the first case whose name contains NAME,
/// for an instruction count (`scripts/bench_instructions.sh` runs it under callgrind, counting
/// inside the FMI calls only).
fn once(cases: &[Cycle], name: &str, dir: &Path) {
    let c = cases
        .iter()
        .find(|c| c.name.contains(name))
        .unwrap_or_else(|| panic!("EHA_BENCH_ONCE={name}: no case of that name"));
    std::fs::create_dir_all(dir.join("resources")).unwrap();
    if let Some(text) = &c.resource {
        std::fs::write(dir.join("resources").join(eha::fmu::PLANT_FILE), text).unwrap();
    }
    let r = run_fmi(c, dir);
    // Tab-separated for scripts/bench_instructions.sh: name, simulated s, states, counters.
    println!("{}\t{}\t{}\t{:?}", c.name, c.horizon(), r.states, r.stats);
    let _ = std::fs::remove_dir_all(dir);
}

/// The hst cycle on the preset as shipped (every applicable effect present) and on the same plant
/// built with `effects = "declared"`.
fn effects_off_cycles() -> (Cycle, Cycle) {
    let (_, text) = preset("hst");
    let declared_text = text.replacen("[plant]\n", "[plant]\neffects = \"declared\"\n", 1);
    assert_ne!(declared_text, text, "hst.toml has no [plant] line");
    let declared = Cycle {
        config: Config::parse("hst_declared.toml", &declared_text).unwrap_or_else(|e| panic!("{e}")),
        resource: Some(declared_text),
        ..hst()
    };
    (hst(), declared)
}

/// `EHA_BENCH_EFFECTS_OFF_ONCE=all|declared`: one run of that variant of the effects-off case
/// through the FMI API, for an instruction count (`scripts/bench_instructions.sh` runs it under
/// callgrind, counting inside the FMI calls only); wall-clock ratios on a shared machine scatter
/// by a few per cent, instruction counts do not.
fn effects_off_once(variant: &str, dir: &Path) {
    let (all, declared) = effects_off_cycles();
    let c = match variant {
        "all" => all,
        "declared" => declared,
        other => panic!("EHA_BENCH_EFFECTS_OFF_ONCE={other}: expected `all` or `declared`"),
    };
    std::fs::create_dir_all(dir.join("resources")).unwrap();
    std::fs::write(dir.join("resources").join(eha::fmu::PLANT_FILE), c.resource.as_ref().unwrap()).unwrap();
    let r = run_fmi(&c, dir);
    let terms: usize = c.config.0.network.components.iter().map(|k| k.terms.len()).sum();
    // The last outputs and the solver's counters: the two variants must compute the same thing.
    println!("{variant}: {terms} effects, {:?}, last outputs {:?}", r.stats, r.outputs.last().unwrap());
    let _ = std::fs::remove_dir_all(dir);
}

/// Issue 11: an effect costs nothing while it is off. The hst cycle on the preset as shipped
/// (every applicable effect present, those it does not declare off) against the same plant built
/// with `effects = "declared"` (only its own), through the FMI API, run alternately.
fn effects_off(dir: &Path) {
    let (all, declared) = effects_off_cycles();
    let count = |c: &Cycle| c.config.0.network.components.iter().map(|k| k.terms.len()).sum::<usize>();
    let (mut a, mut d) = (Vec::new(), Vec::new());
    std::fs::create_dir_all(dir.join("resources")).unwrap();
    // A 3 % difference needs a tighter median than the speed figures.
    for _ in 0..3 * REPEATS {
        for (c, v) in [(&all, &mut a), (&declared, &mut d)] {
            std::fs::write(dir.join("resources").join(eha::fmu::PLANT_FILE), c.resource.as_ref().unwrap())
                .unwrap();
            v.push(run_fmi(c, dir).wall);
        }
    }
    let (ma, md) = (median(a), median(d));
    let ratio = ma / md;
    println!(
        "  {:<46} {} effects (all) {:.2} ms against {} (declared) {:.2} ms: ratio {:.3} (target <= 1.030{})",
        "hst, every effect present and off",
        count(&all),
        ma * 1e3,
        count(&declared),
        md * 1e3,
        ratio,
        if ratio <= 1.03 { ", met" } else { ", NOT met" }
    );
}
