//! The effect `thermal_viscosity` of the contract FMU `eha_crane` over a long run (through its
//! model, by its contract names): the oil heats with the dissipated power towards
//! T_sur + R_th P_loss, and the pump leakage grows as the oil thins.

use eha::fmi::FmuModel;
use eha::fmu::Model;
use eha::physics::viscosity::Walther;

struct Crane {
    model: Model,
    names: Vec<String>,
}

impl Crane {
    fn new() -> Crane {
        let config = Model::builtin().into_iter().next().unwrap();
        let names = Model::variables(&config).into_iter().map(|v| v.name).collect();
        Crane { model: Model::new(&config), names }
    }
    fn vr(&self, n: &str) -> usize {
        self.names.iter().position(|m| m == n).unwrap_or_else(|| panic!("no {n}"))
    }
    fn set(&mut self, n: &str, v: f64) {
        let i = self.vr(n);
        self.model.set_real(i, v).unwrap();
    }
    fn get(&self, n: &str) -> f64 {
        self.model.get_real(self.vr(n))
    }
    fn switch(&mut self, on: bool) {
        let i = self.vr("thermal_viscosity.enabled");
        self.model.set_boolean(i, on).unwrap();
    }
    fn states(&self) -> usize {
        self.model.simulation().state.len()
    }
}

/// The rod held at the end of its stroke while the pump turns on: all of pump A's flow goes over
/// the relief valve, B is fed through its check valve. A steady loss of about 140 W.
fn pressing_against_the_stop() -> Crane {
    let mut c = Crane::new();
    c.set("x0", 0.4);
    c.switch(true);
    // An accelerated test: C = 50 J/K, R_th = 0.2 K/W, so R_th C = 10 s.
    c.set("thermal_viscosity.inv_C", 0.02);
    c.set("thermal_viscosity.R_th", 0.2);
    c.set("motor_speed", 20.0);
    c.model.initialize(0.0, None).unwrap();
    c
}

/// mu(T0) / mu(T) of ISO VG 46 with a volumetric expansion of 7e-4 / K, from the oil's law
/// directly.
fn fluidity(t0: f64, t: f64) -> f64 {
    let oil = Walther::iso_vg46();
    oil.kinematic(t0) / oil.kinematic(t) * (1.0 + 7e-4 * (t - t0))
}

#[test]
fn a_long_run_heats_the_oil_and_the_leakage_grows() {
    let mut c = pressing_against_the_stop();
    let t0 = 313.15;
    let k_leak = c.get("K_leak_A");
    let dp_a = |c: &Crane| c.get("p_A") - c.get("p_R");
    // After the pressure has built up (0.2 s) the oil is still nearly at T0.
    for _ in 0..200 {
        c.model.do_step(1e-3).unwrap();
    }
    let (leak_start, temp_start) = (c.get("pump_A.q_leak"), c.get("thermal_viscosity.T_oil"));
    assert!(temp_start - t0 < 1.0, "{temp_start}");
    assert!(c.get("P_loss") > 100.0, "{}", c.get("P_loss"));
    let mut last = temp_start;
    for _ in 0..1000 {
        c.model.do_step(0.1).unwrap();
        let t = c.get("thermal_viscosity.T_oil");
        assert!(t >= last - 1e-9, "the oil cools from {last} to {t} K at {} s", c.model.time());
        last = t;
    }
    // 100 s = 10 R_th C: at the steady state of C dT/dt = P_loss - (T - T_sur)/R_th (here about
    // 313.15 + 0.2 * 133 W = 340 K, the leakage of pump A about 3e-6 -> 8.6e-6 m^3/s).
    let (t_end, p_loss) = (c.get("thermal_viscosity.T_oil"), c.get("P_loss"));
    let steady = t0 + 0.2 * p_loss;
    assert!((t_end - steady).abs() < 0.01, "T = {t_end} K, T_sur + R_th P_loss = {steady} K");
    assert!(t_end - t0 > 20.0, "the oil warmed by only {} K", t_end - t0);
    // The laminar leakage of pump A at the oil's new viscosity.
    let expected = k_leak * dp_a(&c) * fluidity(t0, t_end);
    let leak = c.get("pump_A.q_leak");
    assert!((leak / expected - 1.0).abs() < 1e-6, "{leak} vs {expected}");
    assert!(leak > 2.0 * leak_start, "leakage {leak_start} -> {leak}");
    // The effect's own output is the growth alone.
    let q_a = c.get("thermal_viscosity.q_A");
    assert!((q_a - (expected - k_leak * dp_a(&c))).abs() < 1e-6 * expected, "{q_a}");
}

#[test]
fn switching_the_effect_between_steps_adds_and_removes_its_state() {
    let mut c = Crane::new();
    c.set("motor_speed", 50.0);
    c.model.initialize(0.0, None).unwrap();
    c.model.do_step(0.1).unwrap();
    assert_eq!(c.states(), 5);
    // Off, the temperature output is its initial value.
    assert_eq!(c.get("thermal_viscosity.T_oil"), 313.15);
    c.switch(true);
    assert_eq!(c.states(), 6);
    assert_eq!(c.get("thermal_viscosity.T_oil"), 313.15);
    c.model.do_step(0.5).unwrap();
    assert!(c.get("thermal_viscosity.T_oil") > 313.15);
    let x = c.get("x_rod");
    c.switch(false);
    assert_eq!(c.states(), 5);
    assert_eq!(c.get("x_rod"), x);
    assert_eq!(c.get("thermal_viscosity.T_oil"), 313.15);
    c.model.do_step(0.1).unwrap();
}

#[test]
fn without_heating_the_effect_changes_nothing() {
    // inv_C = 0: the oil keeps T0 and the plant runs as without the effect (to solver accuracy:
    // the extra state only changes the integrator's error norm).
    let run = |on: bool| {
        let mut c = Crane::new();
        c.switch(on);
        c.set("thermal_viscosity.inv_C", 0.0);
        c.set("load_force", 3000.0);
        c.model.initialize(0.0, None).unwrap();
        (0..2000)
            .map(|k| {
                c.set("motor_speed", 150.0 * (k as f64 * 1e-3 * 2.0).sin());
                c.model.do_step(1e-3).unwrap();
                (c.get("x_rod"), c.get("p_A"))
            })
            .collect::<Vec<_>>()
    };
    let (off, on) = (run(false), run(true));
    for ((x0, p0), (x1, p1)) in off.iter().zip(&on) {
        assert!((x0 - x1).abs() < 1e-6 * 0.4 && (p0 - p1).abs() < 1e-5 * 40e5, "{x0} {x1} {p0} {p1}");
    }
}
