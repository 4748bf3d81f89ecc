//! The worked examples of docs/extending.md, built and run: a loss effect of the library
//! (`leak_rod_seal`, q = K (p_b - p_atm)) on a cylinder, and a component type (`laminar_leak`,
//! q = K (p_a - p_b)), each in a small description whose solution is known in closed form.

use eha::engine::{self, simulation::Simulation, Description};
use eha::physics::effects::P_ATM;

/// The description parsed and initialized, and its published variables' values by name.
fn build(text: &str) -> (Description, Simulation) {
    let d = engine::parse("extending.toml", text).unwrap_or_else(|e| panic!("{e}"));
    let mut sim = Simulation::new(d.network.clone());
    sim.initialize(0.0).unwrap();
    (d, sim)
}

fn value(d: &Description, sim: &Simulation, name: &str) -> f64 {
    let v = &d.interface.variables[d.interface.find(name).unwrap_or_else(|| panic!("no {name}"))];
    let e = sim.evaluation();
    v.targets.iter().map(|(sign, q)| sign * sim.value(*q, &e)).sum()
}

/// Chamber B of a cylinder, closed but for its rod seal, starts at 50 bar; chamber A is open to a
/// tank at the atmosphere, so the rod rests against its retracted stop. The seal leaks
/// q = K (p_B - p_atm) to the outside, and B's oil balance is
/// (V_B / beta + A_b^2 / k_stop) dp_B/dt = -q (the stop gives way by A_b (p_B - p_atm) / k_stop
/// as the pressure falls), so p_B - p_atm decays with tau = (V_B / beta + A_b^2 / k_stop) / K.
const ROD_SEAL_RIG: &str = r#"
[plant]
name = "rod_seal_rig"
effects = "declared"

[components.tank]
type = "tank"

[components.cylinder]
type = "cylinder"
d_piston = 0.06
d_rod = 0.03
stroke = 0.4
mass = 100.0
[components.cylinder.effects.leak_rod_seal]
K = 5e-13

[[connect]]
name = "A"
ports = ["tank.a", "cylinder.a"]

[[connect]]
name = "B"
ports = ["cylinder.b"]
p0 = 50e5
"#;

#[test]
fn the_rod_seal_effect_leaks_its_law_and_drains_the_chamber() {
    let (d, mut sim) = build(ROD_SEAL_RIG);
    let (k, beta, k_stop) = (5e-13, 1.5e9, 1e8); // the description; the fluid's and the cylinder's defaults
    let a_b = std::f64::consts::PI / 4.0 * (0.06f64.powi(2) - 0.03f64.powi(2));
    let v_b = 5e-5 + a_b * 0.4; // V_b0 (default) + the annulus over the stroke (x = 0)
    let tau = (v_b / beta + a_b * a_b / k_stop) / k;
    // The rod settles into its stop within milliseconds (1000 rad/s, damping ratio 0.5).
    for _ in 0..50 {
        sim.step(1e-3).unwrap();
    }
    let dp0 = value(&d, &sim, "B.p") - P_ATM;
    for i in 1..=400 {
        sim.step(1e-2).unwrap();
        let p_b = value(&d, &sim, "B.p");
        let q = value(&d, &sim, "cylinder.leak_rod_seal.q");
        // The law on the simulated values.
        assert!(
            (q - k * (p_b - P_ATM)).abs() <= 1e-12 * q.abs(),
            "q {q} vs K (p_B - p_atm) {}",
            k * (p_b - P_ATM)
        );
        // The chamber drains as the law says (tau = 1.29 s, of which the stop's give is 7 %: 4 s
        // are 3.1 time constants).
        let expected = dp0 * (-(i as f64) * 1e-2 / tau).exp();
        assert!(
            ((p_b - P_ATM) - expected).abs() < 2e-3 * expected,
            "t = {} s: p_B - p_atm = {} Pa, expected {expected} Pa",
            i as f64 * 1e-2,
            p_b - P_ATM
        );
    }
    assert!(value(&d, &sim, "B.p") - P_ATM < 0.1 * dp0, "B did not drain");
}

/// A 1-litre volume at 50 bar drains through a laminar leak into a tank at 1 bar:
/// (V / beta) dp/dt = -K (p - p_tank), so p - p_tank = (p0 - p_tank) exp(-t K beta / V); the leak's
/// loss is what its ports take in, q (p_a - p_b), without the type declaring it.
const LEAK_RIG: &str = r#"
[plant]
name = "leak_rig"

[components.tank]
type = "tank"

[components.vessel]
type = "volume"
V = 1e-3

[components.leak]
type = "laminar_leak"
K = 1e-12

[[connect]]
name = "P"
ports = ["vessel.a", "leak.a"]
p0 = 50e5

[[connect]]
name = "T"
ports = ["leak.b", "tank.a"]
"#;

#[test]
fn the_laminar_leak_type_drains_a_volume_by_its_law() {
    let (d, mut sim) = build(LEAK_RIG);
    let (k, beta, v) = (1e-12, 1.5e9, 1e-3);
    let tau = v / (beta * k); // 0.667 s
    let p_tank = 1e5;
    for i in 1..=200 {
        sim.step(1e-2).unwrap();
        let p = value(&d, &sim, "P.p");
        let q = value(&d, &sim, "leak.q");
        assert!((q - k * (p - p_tank)).abs() <= 1e-12 * q.abs(), "q {q} vs K dp {}", k * (p - p_tank));
        let loss = value(&d, &sim, "leak.P_loss");
        assert!((loss - q * (p - p_tank)).abs() <= 1e-9 * loss, "P_loss {loss} vs q dp {}", q * (p - p_tank));
        let expected = (50e5 - p_tank) * (-(i as f64) * 1e-2 / tau).exp();
        assert!(
            ((p - p_tank) - expected).abs() < 1e-4 * expected,
            "t = {} s: {} vs {expected}",
            i as f64 * 1e-2,
            p - p_tank
        );
    }
}
