//! Benchmark (issue 2): the 20 s base cycle through the FMI 2.0 API at 1 ms communication steps,
//! rtol 1e-6. Prints the median wall time over repeated runs, the real-time factor, the maximum
//! error against the reference trace (as a fraction of each channel's range), and, run side by
//! side as the baseline, the same cycle on the plant simulation without the FMI layer.
//!
//! A third run per repetition switches on the energy counters (`energy.enabled`) to price them.
//!
//! Run: `cargo bench --bench base_cycle`

use std::ffi::CString;
use std::path::Path;
use std::time::Instant;

use eha::fmi::model_description::guid;
use eha::fmi::FmuModel;
use eha::fmi2_exports::*;
use eha::fmu::builtin::EhaFmu;
use eha::tools::data::Table;
use fmi_sys::fmi2 as sys;

mod common;
use common::median;

const OUTPUTS: [&str; 6] = ["x_rod", "v_rod", "p_A", "p_B", "p_R", "motor_torque"];
const REPEATS: usize = 7;

/// One run through the exported FMI functions, with or without the energy counters; returns the
/// wall time and the outputs per row.
fn run_fmi(t: &Table, energy: bool) -> (f64, Vec<[f64; 6]>) {
    let vars = EhaFmu::variables(&0);
    let vr = |n: &str| vars.iter().position(|v| v.name == n).unwrap() as u32;
    let inputs = [vr("motor_speed"), vr("load_force")];
    let outputs: Vec<u32> = OUTPUTS.iter().map(|n| vr(n)).collect();
    let (cs, cl) = (t.column("motor_speed").unwrap(), t.column("load_force").unwrap());
    let name = CString::new("bench").unwrap();
    let g = CString::new(guid::<EhaFmu>(&0)).unwrap();
    let callbacks = sys::fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let mut rows = Vec::with_capacity(t.rows.len());
    let start = Instant::now();
    unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            sys::fmi2Type_fmi2CoSimulation,
            g.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        );
        assert!(!c.is_null());
        let ok = sys::fmi2Status_fmi2OK;
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), ok);
        let on = [vr("energy.enabled")];
        assert_eq!(fmi2SetBoolean(c, on.as_ptr(), 1, [energy as i32].as_ptr()), ok);
        assert_eq!(fmi2EnterInitializationMode(c), ok);
        let u0 = [t.rows[0][cs], t.rows[0][cl]];
        assert_eq!(fmi2SetReal(c, inputs.as_ptr(), 2, u0.as_ptr()), ok);
        assert_eq!(fmi2ExitInitializationMode(c), ok);
        let mut y = [0.0; 6];
        assert_eq!(fmi2GetReal(c, outputs.as_ptr(), 6, y.as_mut_ptr()), ok);
        rows.push(y);
        for k in 1..t.rows.len() {
            let u = [t.rows[k - 1][cs], t.rows[k - 1][cl]];
            assert_eq!(fmi2SetReal(c, inputs.as_ptr(), 2, u.as_ptr()), ok);
            let (t0, t1) = (t.rows[k - 1][0], t.rows[k][0]);
            assert_eq!(fmi2DoStep(c, t0, t1 - t0, 1), ok, "step at {t0}");
            assert_eq!(fmi2GetReal(c, outputs.as_ptr(), 6, y.as_mut_ptr()), ok);
            rows.push(y);
        }
        fmi2Terminate(c);
        fmi2FreeInstance(c);
    }
    (start.elapsed().as_secs_f64(), rows)
}

fn main() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/traces/base_cycle.csv.gz");
    let t = Table::read(&path).expect("reference trace");
    let horizon = t.rows.last().unwrap()[0] - t.rows[0][0];

    let mut fmi_times = Vec::new();
    let mut direct_times = Vec::new();
    let mut energy_times = Vec::new();
    let mut last = Vec::new();
    for _ in 0..REPEATS {
        let (dt, rows) = run_fmi(&t, false);
        fmi_times.push(dt);
        last = rows;
        direct_times.push(common::plant_base_cycle(&t).0);
        let (dt, rows) = run_fmi(&t, true);
        energy_times.push(dt);
        assert!(rows == last, "the energy counters changed the outputs");
    }
    let mut errors = Vec::new();
    for (j, name) in OUTPUTS.iter().enumerate() {
        let c = t.column(name).unwrap();
        let r: Vec<f64> = t.rows.iter().map(|row| row[c]).collect();
        let range = r.iter().cloned().fold(f64::MIN, f64::max) - r.iter().cloned().fold(f64::MAX, f64::min);
        let worst = r.iter().zip(&last).map(|(a, y)| (a - y[j]).abs() / range).fold(0.0, f64::max);
        errors.push(format!("{name} {worst:.2e}"));
    }
    let (fmi, direct, energy) = (median(fmi_times), median(direct_times), median(energy_times));
    println!("base cycle: {horizon} s simulated at 1 ms steps, rtol 1e-6, median of {REPEATS} runs");
    println!("  through the FMI API: {:.1} ms  -> real-time factor {:.0}x", fmi * 1e3, horizon / fmi);
    println!(
        "  baseline (plant simulation without the FMI layer): {:.1} ms  -> {:.0}x; FMI/baseline = {:.3}",
        direct * 1e3,
        horizon / direct,
        fmi / direct
    );
    println!(
        "  through the FMI API with energy.enabled: {:.1} ms  -> {:.0}x; energy on/off = {:.3}",
        energy * 1e3,
        horizon / energy,
        energy / fmi
    );
    println!("  max error vs reference (fraction of range): {}", errors.join(", "));
}
