//! Benchmark of the component-network engine: the reference plant's 20 s base cycle assembled
//! from the component library (`presets/eha_crane.toml`) at 1 ms steps, rtol 1e-6, interleaved
//! with the hand-written plant simulation on the same cycle as the baseline; then two other
//! presets, loader_lift (a 0.3 m lift at 0.1 m/s) and hst (spin-up at full displacement), as
//! real-time factors. Prints the median wall time over repeated runs, the real-time factor, the
//! rhs evaluations per communication step, and a checksum of the final state's bits (to see
//! whether a change to the engine left its arithmetic bit-identical).
//!
//! Run: `cargo bench --bench network`

use std::path::Path;
use std::time::Instant;

use eha::engine::{self, simulation::Simulation as NetSim};
use eha::tools::data::Table;

mod common;
use common::median;

const REPEATS: usize = 9;
const H: f64 = 1e-3;

/// Order-sensitive checksum of the bits of a state vector.
fn checksum(state: &[f64]) -> u64 {
    state.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, x| (h ^ x.to_bits()).wrapping_mul(0x0100_0000_01b3))
}

fn preset(name: &str) -> NetSim {
    let path = format!("{}/presets/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    NetSim::new(engine::parse(&path, &text).unwrap_or_else(|e| panic!("{e}")))
}

/// What one run reports: wall time, simulated time, rhs evaluations per communication step and
/// the final state's checksum.
struct Run {
    wall: f64,
    horizon: f64,
    rhs_per_step: f64,
    checksum: u64,
}

/// The network's outputs once per step, as an FMU's fmi2GetReal after fmi2DoStep would read them.
fn read_outputs(sim: &NetSim) -> f64 {
    let e = sim.evaluation();
    e.p.iter().sum::<f64>() + e.y.iter().sum::<f64>()
}

fn finish(sim: &NetSim, start: Instant, steps: usize, sink: f64) -> Run {
    let wall = start.elapsed().as_secs_f64();
    std::hint::black_box(sink);
    Run {
        wall,
        horizon: steps as f64 * H,
        rhs_per_step: sim.solver_stats().rhs_evals as f64 / steps as f64,
        checksum: checksum(&sim.state),
    }
}

/// (a) The base cycle on the network engine (eha_crane.toml), the inputs held over each step.
fn run_network_crane(t: &Table) -> Run {
    let (cs, cl) = (t.column("motor_speed").unwrap(), t.column("load_force").unwrap());
    let mut sim = preset("eha_crane");
    let start = Instant::now();
    sim.set_input("drive", "speed", t.rows[0][cs]).unwrap();
    sim.set_input("cylinder", "load_force", t.rows[0][cl]).unwrap();
    sim.initialize(0.0).unwrap();
    let mut sink = read_outputs(&sim);
    for k in 1..t.rows.len() {
        sim.set_input("drive", "speed", t.rows[k - 1][cs]).unwrap();
        sim.set_input("cylinder", "load_force", t.rows[k - 1][cl]).unwrap();
        sim.step(t.rows[k][0] - t.rows[k - 1][0]).unwrap();
        sink += read_outputs(&sim);
    }
    finish(&sim, start, t.rows.len() - 1, sink)
}

/// (b) The baseline: the same loop on the hand-written plant simulation.
fn run_plant(t: &Table) -> Run {
    let (wall, sim) = common::plant_base_cycle(t);
    let steps = t.rows.len() - 1;
    Run {
        wall,
        horizon: t.rows[steps][0] - t.rows[0][0],
        rhs_per_step: sim.solver_stats().rhs_evals as f64 / steps as f64,
        checksum: checksum(&sim.state),
    }
}

/// (c) loader_lift: load-holding valves opened, 0.5 s at rest, a 0.3 m lift at 0.1 m/s, 1 s at
/// rest (4.5 s), the position loop following the ramp.
fn run_loader_lift() -> Run {
    let mut sim = preset("loader_lift");
    let start = Instant::now();
    sim.initialize(0.0).unwrap();
    for c in ["lhv_A", "lhv_B"] {
        sim.set_input(c, "command", 1.0).unwrap();
    }
    let (mut x_ref, mut steps, mut sink) = (0.2, 0, 0.0);
    for (v, t) in [(0.0, 0.5), (0.1, 3.0), (0.0, 1.0)] {
        sim.set_input("drive", "v_ref", v).unwrap();
        for _ in 0..(t / H).round() as usize {
            x_ref += v * H;
            sim.set_input("drive", "x_ref", x_ref).unwrap();
            sim.step(H).unwrap();
            sink += read_outputs(&sim);
            steps += 1;
        }
    }
    finish(&sim, start, steps, sink)
}

/// (c) hst: the pump shaft at 1500 rpm from rest, full displacement, for 3 s.
fn run_hst() -> Run {
    let mut sim = preset("hst");
    let start = Instant::now();
    sim.set_input("drive", "speed", 1500.0 * std::f64::consts::PI / 30.0).unwrap();
    sim.set_input("pump", "fraction", 1.0).unwrap();
    sim.initialize(0.0).unwrap();
    let (mut steps, mut sink) = (0, 0.0);
    for _ in 0..(3.0 / H).round() as usize {
        sim.step(H).unwrap();
        sink += read_outputs(&sim);
        steps += 1;
    }
    finish(&sim, start, steps, sink)
}

struct Series {
    name: &'static str,
    runs: Vec<Run>,
}

impl Series {
    fn median_wall(&self) -> f64 {
        median(self.runs.iter().map(|r| r.wall).collect())
    }

    fn print(&self) {
        let r = &self.runs[0];
        let walls: Vec<f64> = self.runs.iter().map(|r| r.wall).collect();
        let (lo, hi) =
            (walls.iter().cloned().fold(f64::MAX, f64::min), walls.iter().cloned().fold(0.0, f64::max));
        let m = self.median_wall();
        println!(
            "  {:<34} {:>4.1} s: median {:>7.1} ms (min {:.1}, max {:.1})  -> {:>5.0}x real time; {:.2} rhs/step; final state {:016x}",
            self.name,
            r.horizon,
            m * 1e3,
            lo * 1e3,
            hi * 1e3,
            r.horizon / m,
            r.rhs_per_step,
            r.checksum
        );
        assert!(self.runs.iter().all(|x| x.checksum == r.checksum), "{}: runs differ", self.name);
    }
}

fn main() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/traces/base_cycle.csv.gz");
    let t = Table::read(&path).expect("reference trace");
    let mut series = [
        Series { name: "(a) eha_crane.toml (network)", runs: Vec::new() },
        Series { name: "(b) plant::simulation (baseline)", runs: Vec::new() },
        Series { name: "(c) loader_lift.toml (lift)", runs: Vec::new() },
        Series { name: "(c) hst.toml (spin-up)", runs: Vec::new() },
    ];
    for _ in 0..REPEATS {
        series[0].runs.push(run_network_crane(&t));
        series[1].runs.push(run_plant(&t));
        series[2].runs.push(run_loader_lift());
        series[3].runs.push(run_hst());
    }
    println!("network engine at 1 ms communication steps, median of {REPEATS} interleaved runs (wall time includes initialisation)");
    for s in &series {
        s.print();
    }
    println!("  base cycle: network/baseline = {:.2}", series[0].median_wall() / series[1].median_wall());
}
