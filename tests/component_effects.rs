//! Effects that act on a valve's seat and a hose's wall (issue 11: every component brings its
//! effects), checked against their closed-form consequences on small plants written here.

use eha::engine::description::parse;
use eha::engine::simulation::Simulation;

/// A closed relief valve (setting far above the pressure) between a charged volume and a tank.
fn leaking_valve(k: f64) -> String {
    format!(
        r#"
[plant]
name = "seat"
[fluid]
beta_oil = 1.5e9
[components.tank]
type = "tank"
p = 1e5
[components.volume]
type = "volume"
V = 1e-3
[components.valve]
type = "relief_valve"
p_set = 300e5
[components.valve.terms.leak_laminar]
K = {k:e}
[[connect]]
name = "A"
ports = ["volume.a", "valve.a"]
p0 = 50e5
[[connect]]
name = "T"
ports = ["valve.b", "tank.a"]
"#
    )
}

fn pressure_a(sim: &Simulation) -> f64 {
    let a = sim.network.nodes.iter().position(|n| n.name == "A").unwrap();
    sim.state[sim.layout().node_state[a].unwrap()]
}

/// The seat leaks K (p_A - p_T): the volume's pressure decays as
/// p_T + (p0 - p_T) exp(-K beta t / V), with beta the oil's (no air).
#[test]
fn a_closed_valve_with_a_seat_leak_bleeds_its_volume_exponentially() {
    let (k, beta, v, p0, p_t) = (1e-12, 1.5e9, 1e-3, 50e5, 1e5);
    let mut sim = Simulation::new(parse("seat.toml", &leaking_valve(k)).unwrap().network);
    sim.initialize(0.0).unwrap();
    for _ in 0..1000 {
        sim.step(1e-3).unwrap();
    }
    let expected = p_t + (p0 - p_t) * (-k * beta * 1.0 / v).exp();
    let got = pressure_a(&sim);
    assert!((got - expected).abs() < 1e-4 * (p0 - p_t), "p_A(1 s) = {got}, expected {expected}");

    // Switched off, the seat is tight: nothing flows.
    let text = leaking_valve(k).replace("K = 1e-12", "K = 1e-12\nenabled = false");
    let mut sim = Simulation::new(parse("seat.toml", &text).unwrap().network);
    sim.initialize(0.0).unwrap();
    sim.step(0.1).unwrap();
    assert_eq!(pressure_a(&sim), p0);
}

/// A hose (2 m, 10 mm) between two equal volumes at one pressure, a laminar leak draining the
/// first: at the start dp_A/dt = -q / C_A, where C_A = V/beta + (V_hose/2)(1/beta + c_wall).
#[test]
fn a_compliant_hose_wall_adds_its_compliance_to_its_nodes() {
    let text = |c_wall: f64| {
        format!(
            r#"
[plant]
name = "wall"
[fluid]
beta_oil = 1.5e9
[components.tank]
type = "tank"
[components.va]
type = "volume"
V = 1e-3
[components.vb]
type = "volume"
V = 1e-3
[components.hose]
type = "hose"
length = 2.0
diameter = 0.01
[components.hose.terms.wall_compliance]
c_wall = {c_wall}
[components.drain]
type = "laminar_leak"
K = 1e-11
[[connect]]
name = "A"
ports = ["va.a", "hose.a", "drain.a"]
p0 = 50e5
[[connect]]
name = "B"
ports = ["vb.a", "hose.b"]
p0 = 50e5
[[connect]]
name = "T"
ports = ["drain.b", "tank.a"]
"#
        )
    };
    let (beta, v, q) = (1.5e9, 1e-3, 1e-11 * (50e5 - 1e5));
    let v_hose = std::f64::consts::PI / 4.0 * 0.01f64.powi(2) * 2.0;
    for c_wall in [0.0, 2e-9] {
        let mut sim = Simulation::new(parse("wall.toml", &text(c_wall)).unwrap().network);
        sim.initialize(0.0).unwrap();
        let a = sim.network.nodes.iter().position(|n| n.name == "A").unwrap();
        let k = sim.layout().node_state[a].unwrap();
        let mut scratch = sim.network.scratch(sim.layout());
        let rate = sim.evaluate(&mut scratch).derivative[k];
        let compliance = v / beta + 0.5 * v_hose * (1.0 / beta + c_wall);
        let expected = -q / compliance;
        assert!(
            (rate - expected).abs() < 1e-9 * expected.abs(),
            "c_wall {c_wall}: {rate} against {expected}"
        );
    }
}

/// An effect's own output is its law's value while it is on, and 0 from the moment it is switched
/// off (the evaluation stops writing it; what it wrote last must not be read).
#[test]
fn a_switched_off_effect_reads_zero_not_its_last_value() {
    use eha::engine::interface::{describe, quantities, Quantity};
    let mut sim = Simulation::new(parse("seat.toml", &leaking_valve(1e-12)).unwrap().network);
    sim.initialize(0.0).unwrap();
    let c = sim.component("valve").unwrap();
    let (q, switch) = (Quantity::TermOutput(c, 0), Quantity::TermEnabled(c, 0));
    assert!(quantities(&sim.network).contains(&q), "{}", describe(&sim.network, q).name);
    sim.step(1e-3).unwrap();
    let on = sim.value(q, &sim.evaluation());
    // K (p_A - p_T) at the pressure reached, to round-off.
    let expected = 1e-12 * (pressure_a(&sim) - 1e5);
    assert!((on - expected).abs() < 1e-9 * expected, "{on} vs {expected}");
    sim.set_switch(switch, false).unwrap();
    sim.step(1e-3).unwrap();
    assert_eq!(sim.value(q, &sim.evaluation()), 0.0);
    sim.set_switch(switch, true).unwrap();
    sim.step(1e-3).unwrap();
    assert!(sim.value(q, &sim.evaluation()) > 0.0);
}

/// A cylinder between two tanks (a constant pressure force), viscous friction, and a load force
/// swinging +-9 kN at 2 Hz, so that the rod reverses: with LuGre friction as the cylinder's
/// effect (`lugre` = the effect's lines) or as a `lugre_friction` part on the rod.
fn brush(lugre: &str, with_part: bool) -> String {
    let part = if with_part {
        r#"
[components.friction]
type = "lugre_friction"
sigma0 = 3e7
sigma1 = 5.48e3
sigma2 = 0.0
F_c = 300.0
F_s = 450.0
v_s = 1e-3
"#
    } else {
        ""
    };
    let rod = if with_part { r#"["cylinder.rod", "friction.rod"]"# } else { r#"["cylinder.rod"]"# };
    format!(
        r#"
[plant]
name = "brush"
[components.tank_a]
type = "tank"
p = 30e5
[components.tank_b]
type = "tank"
p = 1e5
[components.cylinder]
type = "cylinder"
d_piston = 0.05
d_rod = 0.03
stroke = 1.0
mass = 20.0
x0 = 0.5
[components.cylinder.terms.friction_viscous]
b = 2e4
{lugre}
{part}
[[connect]]
name = "A"
ports = ["tank_a.a", "cylinder.a"]
[[connect]]
name = "B"
ports = ["cylinder.b", "tank_b.a"]
[[connect]]
name = "rod"
ports = {rod}
"#
    )
}

/// The rod's position every 1 ms over 1 s, the load force 4 kN + 9 kN sin(2 pi 2 t) (the
/// pressure force is 30e5 A_a - 1e5 A_b, about 5.8 kN).
fn brush_run(text: &str) -> Vec<f64> {
    let mut sim = Simulation::new(parse("brush.toml", text).unwrap().network);
    sim.initialize(0.0).unwrap();
    (0..1000)
        .map(|i| {
            let t = i as f64 * 1e-3;
            sim.set_input("cylinder", "load_force", 4e3 + 9e3 * (2.0 * std::f64::consts::PI * 2.0 * t).sin())
                .unwrap();
            sim.step(1e-3).unwrap();
            sim.output("cylinder", "x").unwrap()
        })
        .collect()
}

/// LuGre is one law (`physics::lugre`): as the cylinder's `friction_lugre` effect (F_c 300 N,
/// r_s 1.5, the library's brush) it moves the rod as the `lugre_friction` part with the same
/// numbers (F_s = r_s F_c, no viscous part of its own) does; switched off, its deflection state
/// holds at 0 and the rod moves as with no LuGre at all.
#[test]
fn lugre_friction_as_an_effect_is_the_lugre_part() {
    let effect = "[components.cylinder.terms.friction_lugre]\nF_c = 300.0";
    let with_effect = brush_run(&brush(effect, false));
    let with_part = brush_run(&brush("", true));
    let without = brush_run(&brush("", false));
    let span =
        without.iter().cloned().fold(f64::MIN, f64::max) - without.iter().cloned().fold(f64::MAX, f64::min);
    assert!(span > 0.05, "the rod must travel: {span} m");
    let worst = with_effect.iter().zip(&with_part).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-6 * span, "effect against part: {worst} m of {span} m");
    // The friction is felt: 300-450 N of 9 kN moves the rod by more than the tolerance.
    let felt = with_effect.iter().zip(&without).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(felt > 1e-3 * span, "LuGre changed the motion by only {felt} m");
    println!("rod travel {span:.4} m; effect against part {worst:.3e} m; LuGre against none {felt:.3e} m");

    let off = brush_run(&brush(&format!("{effect}\nenabled = false"), false));
    assert_eq!(off, without, "an effect that is off changes nothing");
    // Nor does its state: built with only the declared effects (no LuGre, so no bristle state),
    // the plant moves to the last bit as with every effect present and off (the solver leaves a
    // held state out of its norms, its Jacobian and its Newton matrix).
    let declared_text =
        brush("", false).replace("name = \"brush\"", "name = \"brush\"\neffects = \"declared\"");
    let states = |text: &str| Simulation::new(parse("brush.toml", text).unwrap().network).layout().n_states;
    assert_eq!(states(&declared_text) + 1, states(&brush("", false)), "the bristle state is the difference");
    assert_eq!(brush_run(&declared_text), without, "a held state changes nothing");
}

/// LuGre switched on during a run: its bristle state, held at 0 while the effect was off, takes
/// up the load (|z| up to F_s / sigma0 = 450 N / 3e7 N/m), and the solver takes a new Jacobian
/// for it at once (the held states changed).
#[test]
fn lugre_switched_on_during_a_run_starts_its_brush_from_rest() {
    use eha::engine::interface::Quantity;
    let text = brush("[components.cylinder.terms.friction_lugre]\nF_c = 300.0\nenabled = false", false);
    let mut sim = Simulation::new(parse("brush.toml", &text).unwrap().network);
    sim.initialize(0.0).unwrap();
    let c = sim.component("cylinder").unwrap();
    let t = sim.network.components[c].terms.iter().position(|t| t.effect().name == "friction_lugre").unwrap();
    let z =
        sim.state_names().iter().position(|n| n == "cylinder.friction_lugre.z").expect("the bristle state");
    let load = |t: f64| 4e3 + 9e3 * (2.0 * std::f64::consts::PI * 2.0 * t).sin();
    for i in 0..500 {
        sim.set_input("cylinder", "load_force", load(i as f64 * 1e-3)).unwrap();
        sim.step(1e-3).unwrap();
    }
    assert_eq!(sim.state[z], 0.0, "held while off");
    let jacobians = sim.solver_stats().jacobians;
    sim.set_switch(Quantity::TermEnabled(c, t), true).unwrap();
    sim.set_input("cylinder", "load_force", load(0.5)).unwrap();
    sim.step(1e-3).unwrap();
    assert!(sim.solver_stats().jacobians > jacobians, "no new Jacobian after the switch");
    let mut most: f64 = 0.0;
    for i in 501..1000 {
        sim.set_input("cylinder", "load_force", load(i as f64 * 1e-3)).unwrap();
        sim.step(1e-3).unwrap();
        most = most.max(sim.state[z].abs());
    }
    assert!(most > 1e-6 && most <= 450.0 / 3e7 * (1.0 + 1e-6), "|z| reached {most} m");
}

/// The brush of `brush` over 1 s at 1 ms steps, the load as in `brush_run`: the state names, the
/// state and the rod's position after every step, and the solver's counters. With `save_at`,
/// the simulation goes through its FMU-state bytes (src/fmi/serialize.rs) after that step and
/// the copy read back goes on.
fn brush_trace(text: &str, save_at: Option<usize>) -> (Vec<String>, Vec<Vec<f64>>, eha::solver::Stats) {
    use eha::fmi::serialize::{from_bytes, to_bytes};
    let mut sim = Simulation::new(parse("brush.toml", text).unwrap().network);
    // A valve, where there is one, is told to open fully (from its half-open start).
    if sim.component("valve").is_ok() {
        sim.set_input("valve", "command", 1.0).unwrap();
    }
    sim.initialize(0.0).unwrap();
    let mut rows = Vec::new();
    for i in 0..1000 {
        let t = i as f64 * 1e-3;
        sim.set_input("cylinder", "load_force", 4e3 + 9e3 * (2.0 * std::f64::consts::PI * 2.0 * t).sin())
            .unwrap();
        sim.step(1e-3).unwrap();
        let mut row = sim.state.clone();
        row.push(sim.output("cylinder", "x").unwrap());
        rows.push(row);
        if save_at == Some(i) {
            sim = from_bytes("brush", &to_bytes("brush", &sim).unwrap()).unwrap();
        }
    }
    (sim.state_names(), rows, sim.solver_stats())
}

/// Issue 11: an effect costs nothing while it is off, in Co-Simulation down to the solver. The
/// cylinder with every effect present (LuGre off: its bristle state held) moves, state by state
/// and step by step, to the last bit as the plant built with only its declared effects, with the
/// same solver work: the integrator is given only the live states, so its linear algebra is that
/// of the plant without the held one. Also through a saved and restored state. The A side is
/// fed through an on-off valve, so that a live state (its opening) follows the held one: the
/// live states are two runs, as on the loader lift.
#[test]
fn a_held_state_is_left_out_of_the_solver_to_the_last_bit() {
    let valve = "[components.valve]\ntype = \"on_off_valve\"\ngain = 1e-9\ntau = 0.3\nopen0 = 0.5\n";
    let all_text = brush("", false)
        .replace("[[connect]]\nname = \"A\"", &format!("{valve}\n[[connect]]\nname = \"A\""))
        .replace(
            "ports = [\"tank_a.a\", \"cylinder.a\"]",
            "ports = [\"valve.b\", \"cylinder.a\"]\np0 = 30e5\n[[connect]]\nname = \"S\"\nports = [\"tank_a.a\", \"valve.a\"]",
        );
    let declared_text = all_text.replace("name = \"brush\"", "name = \"brush\"\neffects = \"declared\"");
    let (names_all, all, stats_all) = brush_trace(&all_text, None);
    let (names_declared, declared, stats_declared) = brush_trace(&declared_text, None);
    assert_eq!(names_all.len(), names_declared.len() + 1, "{names_all:?} against {names_declared:?}");
    assert!(names_all.iter().any(|n| n == "cylinder.friction_lugre.z"), "{names_all:?}");
    // Each state of the declared plant in the plant with every effect, by name; the position last.
    let mut at: Vec<usize> =
        names_declared.iter().map(|n| names_all.iter().position(|m| m == n).unwrap()).collect();
    at.push(names_all.len());
    let z = names_all.iter().position(|n| n == "cylinder.friction_lugre.z").unwrap();
    assert!(names_all[z + 1..].iter().any(|n| n == "valve.opening_state"), "{names_all:?}");
    for (k, (a, d)) in all.iter().zip(&declared).enumerate() {
        assert_eq!(a[z], 0.0, "the bristle state moved at step {k}");
        for (j, &i) in at.iter().enumerate() {
            assert_eq!(a[i].to_bits(), d[j].to_bits(), "step {k}, state {i}: {} against {}", a[i], d[j]);
        }
    }
    let x: Vec<f64> = all.iter().map(|r| r[names_all.len()]).collect();
    let span = x.iter().cloned().fold(f64::MIN, f64::max) - x.iter().cloned().fold(f64::MAX, f64::min);
    println!("rod travel {span} m; states {names_all:?}");
    assert!(span > 0.01, "the rod must travel: {span} m");
    assert_eq!(stats_all, stats_declared, "the solver's work");
    assert!(stats_all.steps >= 1000, "{stats_all:?}");

    // Saved and restored mid-run (the integrator without the held state, and which one it is),
    // the run goes on to the same bits.
    let (_, restored, stats_restored) = brush_trace(&all_text, Some(400));
    assert!(restored.iter().zip(&all).all(|(r, a)| r.iter().zip(a).all(|(x, y)| x.to_bits() == y.to_bits())));
    assert_eq!(stats_restored, stats_all);
}

/// A saved simulation whose integrator does not fit its held states is refused with a message
/// (the integrator would otherwise be handed vectors of the wrong length).
#[test]
fn a_saved_simulation_with_an_integrator_of_the_wrong_size_is_refused() {
    let mut sim = Simulation::new(parse("brush.toml", &brush("", false)).unwrap().network);
    sim.initialize(0.0).unwrap();
    sim.step(1e-3).unwrap();
    let mut json: serde_json::Value = serde_json::to_value(&sim).unwrap();
    assert_eq!(json["held"].as_array().map(Vec::len), Some(1), "the bristle state is held");
    json["held"] = serde_json::json!([]);
    let err = serde_json::from_value::<Simulation>(json).unwrap_err().to_string();
    assert!(err.contains("the integrator has") && err.contains("0 of them held"), "{err}");
}
