//! What both benchmarks share: the median, and the baseline run of the base cycle on the
//! hand-written plant simulation without the FMI layer.

use std::time::Instant;

use eha::plant::signals::{Input, Signal};
use eha::plant::simulation::Simulation;
use eha::plant::Drive;
use eha::tools::data::Table;

pub fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// The base cycle of `t` on the plant simulation at the trace's steps, the inputs held over each
/// step and the contract outputs read after it, as an importer would. Returns the wall time and
/// the simulation at the end.
pub fn plant_base_cycle(t: &Table) -> (f64, Simulation) {
    let (cs, cl) = (t.column("motor_speed").unwrap(), t.column("load_force").unwrap());
    let signals = [Signal::XRod, Signal::VRod, Signal::PA, Signal::PB, Signal::PR, Signal::MotorTorque];
    let start = Instant::now();
    let mut sim = Simulation::new(Drive::Speed);
    Input::MotorSpeed.set(&mut sim.inputs, t.rows[0][cs]);
    Input::LoadForce.set(&mut sim.inputs, t.rows[0][cl]);
    sim.initialize(0.0).unwrap();
    let mut sink = 0.0;
    for k in 1..t.rows.len() {
        Input::MotorSpeed.set(&mut sim.inputs, t.rows[k - 1][cs]);
        Input::LoadForce.set(&mut sim.inputs, t.rows[k - 1][cl]);
        sim.step(t.rows[k][0] - t.rows[k - 1][0]).unwrap();
        let e = sim.evaluation();
        // Contract signals only: the power flows are never asked for.
        let f = std::cell::OnceCell::new();
        sink += signals
            .iter()
            .map(|s| s.value(&sim.state, &e, || f.get_or_init(|| sim.power_flows(&e))))
            .sum::<f64>();
    }
    std::hint::black_box(sink);
    (start.elapsed().as_secs_f64(), sim)
}
