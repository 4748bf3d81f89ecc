//! The effect `thermal_viscosity` of the reference plant over a long run: the oil heats with the
//! dissipated power towards T_sur + R_th P_loss, and the pump leakage grows as the oil thins.

use eha::effects::{self, LIBRARY};
use eha::physics::viscosity::Walther;
use eha::plant::signals::Signal;
use eha::plant::simulation::Simulation;
use eha::plant::Drive;

fn effect() -> usize {
    effects::index_of("thermal_viscosity").unwrap()
}

fn set(sim: &mut Simulation, name: &str, value: f64) {
    let e = effect();
    let k = LIBRARY[e].params().iter().position(|p| p.name == name).unwrap();
    sim.plant.effects[e].values[k] = value;
}

/// The rod held at the end of its stroke while the pump turns on: all of pump A's flow goes over
/// the relief valve, B is fed through its check valve. A steady loss of about 140 W.
fn pressing_against_the_stop() -> Simulation {
    let mut sim = Simulation::new(Drive::Speed);
    sim.plant.params.x0 = sim.plant.params.stroke;
    sim.set_effect_enabled(effect(), true);
    // An accelerated test: C = 50 J/K, R_th = 0.2 K/W, so R_th C = 10 s.
    set(&mut sim, "inv_C", 0.02);
    set(&mut sim, "R_th", 0.2);
    sim.inputs.motor_speed = 20.0;
    sim.initialize(0.0).unwrap();
    sim
}

/// mu(T0) / mu(T) of ISO VG 46 with a volumetric expansion of 7e-4 / K, from the oil's law
/// directly.
fn fluidity(t0: f64, t: f64) -> f64 {
    let oil = Walther::iso_vg46();
    oil.kinematic(t0) / oil.kinematic(t) * (1.0 + 7e-4 * (t - t0))
}

#[test]
fn a_long_run_heats_the_oil_and_the_leakage_grows() {
    let mut sim = pressing_against_the_stop();
    let t0 = 313.15;
    let k_leak = sim.plant.params.K_leak_A;
    let temperature = |sim: &Simulation| sim.effect_state(effect(), 0);
    let leak_a = |sim: &Simulation| sim.signal(Signal::QLeakA);
    let dp_a = |sim: &Simulation| sim.signal(Signal::PA) - sim.signal(Signal::PR);
    // After the pressure has built up (0.2 s) the oil is still nearly at T0.
    for _ in 0..200 {
        sim.step(1e-3).unwrap();
    }
    let (leak_start, temp_start) = (leak_a(&sim), temperature(&sim));
    assert!(temp_start - t0 < 1.0, "{temp_start}");
    assert!(sim.signal(Signal::PLoss) > 100.0, "{}", sim.signal(Signal::PLoss));
    let mut last = temp_start;
    for _ in 0..1000 {
        sim.step(0.1).unwrap();
        let t = temperature(&sim);
        assert!(t >= last - 1e-9, "the oil cools from {last} to {t} K at {} s", sim.time);
        last = t;
    }
    // 100 s = 10 R_th C: at the steady state of C dT/dt = P_loss - (T - T_sur)/R_th (here
    // 313.15 + 0.2 * 133.1 W = 339.8 K, the leakage of pump A 3.05e-6 -> 8.56e-6 m^3/s).
    let (t_end, p_loss) = (temperature(&sim), sim.signal(Signal::PLoss));
    let steady = t0 + 0.2 * p_loss;
    assert!((t_end - steady).abs() < 0.01, "T = {t_end} K, T_sur + R_th P_loss = {steady} K");
    assert!(t_end - t0 > 20.0, "the oil warmed by only {} K", t_end - t0);
    // The laminar leakage of pump A at the oil's new viscosity.
    let expected = k_leak * dp_a(&sim) * fluidity(t0, t_end);
    assert!((leak_a(&sim) / expected - 1.0).abs() < 1e-6, "{} vs {expected}", leak_a(&sim));
    assert!(leak_a(&sim) > 2.0 * leak_start, "leakage {leak_start} -> {}", leak_a(&sim));
    // The effect's own output is the growth alone.
    let q_a = sim.effect_output(effect(), 0);
    assert!((q_a - (expected - k_leak * dp_a(&sim))).abs() < 1e-6 * expected, "{q_a}");
}

#[test]
fn switching_the_effect_between_steps_adds_and_removes_its_state() {
    let mut sim = Simulation::new(Drive::Speed);
    sim.inputs.motor_speed = 50.0;
    sim.initialize(0.0).unwrap();
    sim.step(0.1).unwrap();
    assert_eq!(sim.state.len(), 5);
    // Off, the temperature output is its initial value.
    assert_eq!(sim.effect_state(effect(), 0), 313.15);
    sim.set_effect_enabled(effect(), true);
    assert_eq!(sim.state.len(), 6);
    assert_eq!(sim.state[5], 313.15);
    sim.step(0.5).unwrap();
    assert!(sim.effect_state(effect(), 0) > 313.15);
    let x = sim.signal(Signal::XRod);
    sim.set_effect_enabled(effect(), false);
    assert_eq!(sim.state.len(), 5);
    assert_eq!(sim.signal(Signal::XRod), x);
    sim.step(0.1).unwrap();
}

#[test]
fn without_heating_the_effect_changes_nothing() {
    // inv_C = 0: the oil keeps T0 and the plant runs as without the effect (to solver accuracy:
    // the extra state only changes the integrator's error norm).
    let run = |on: bool| {
        let mut sim = Simulation::new(Drive::Speed);
        sim.set_effect_enabled(effect(), on);
        set(&mut sim, "inv_C", 0.0);
        sim.inputs.load_force = 3000.0;
        sim.initialize(0.0).unwrap();
        (0..2000)
            .map(|k| {
                sim.inputs.motor_speed = 150.0 * (k as f64 * 1e-3 * 2.0).sin();
                sim.step(1e-3).unwrap();
                (sim.signal(Signal::XRod), sim.signal(Signal::PA))
            })
            .collect::<Vec<_>>()
    };
    let (off, on) = (run(false), run(true));
    for ((x0, p0), (x1, p1)) in off.iter().zip(&on) {
        assert!((x0 - x1).abs() < 1e-6 * 0.4 && (p0 - p1).abs() < 1e-5 * 40e5, "{x0} {x1} {p0} {p1}");
    }
}
