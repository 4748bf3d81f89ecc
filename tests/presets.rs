//! The presets against the numbers their sources publish, simulated without FMI.

use eha::engine::{self, simulation::Simulation};

fn load(name: &str) -> Simulation {
    let path = format!("{}/presets/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    let net = engine::parse(&path, &text).unwrap_or_else(|e| panic!("{e}")).network;
    let mut sim = Simulation::new(net);
    sim.initialize(0.0).unwrap();
    sim
}

fn run(sim: &mut Simulation, t: f64, h: f64) {
    let n = (t / h).round() as usize;
    for _ in 0..n {
        sim.step(h).unwrap_or_else(|e| panic!("{e}"));
    }
}

/// The thesis's model against its measured steady points: pump displacement 100 / 50 / 25 % at
/// 1500 rpm give P1 19.72 / 19.4 / 18.98 bar, P2 8.67 / 8.6 / 8.5 bar, motor speed 1454 / 665.1 /
/// 314 rpm. The preset carries the thesis's constant-loss motor (T_loss 1.691 N m only), so its
/// pressure drop is T_loss 2 pi / D = 10.07 bar at every speed, and its leakage K_P + K_M
/// (0.0889 + 0.0555 l/(min bar)) takes (K_P + K_M) dp from the pump's flow: the motor turns at
/// (eps D n_p - (K_P + K_M) dp) / D, 137.9 rpm short of the ideal at every displacement. Measured,
/// the shortfall is 46 / 84.9 / 61 rpm and the drop rises with speed: the model as the thesis
/// publishes it misses both (printed; see docs/validation.md).
#[test]
fn hst_steady_points() {
    let points = [(1.0, 19.72, 8.67, 1454.0), (0.5, 19.4, 8.6, 665.1), (0.25, 18.98, 8.5, 314.0)];
    let (d, t_loss) = (10.55e-6, 1.691);
    let k = (0.0889 + 0.0555) * 1e-3 / 60.0 / 1e5;
    let dp_constant_loss = t_loss * 2.0 * std::f64::consts::PI / d;
    for (eps, p1, p2, n) in points {
        let mut sim = load("hst");
        sim.set_input("drive", "speed", 1500.0 * std::f64::consts::PI / 30.0).unwrap();
        sim.set_input("pump", "fraction", eps).unwrap();
        // The flywheel settles with K J (2 pi / D)^2 = 1.39 s: 20 s are 14 time constants.
        run(&mut sim, 20.0, 0.01);
        let w = sim.output("motor", "speed").unwrap() * 30.0 / std::f64::consts::PI;
        let sp1 = sim.output("P1", "p").unwrap() / 1e5 - 1.0;
        let sp2 = sim.output("P2", "p").unwrap() / 1e5 - 1.0;
        let model = (eps * d * 1500.0 - k * dp_constant_loss * 60.0) / d;
        println!(
            "eps {eps}: motor {w:.1} rpm (measured {n}, {:+.1} %; flow balance {model:.1}), P1 {sp1:.2} bar ({p1}, {:+.2}), P2 {sp2:.2} bar ({p2}, {:+.2}), dp {:.2} bar (measured {:.2})",
            (w / n - 1.0) * 100.0,
            sp1 - p1,
            sp2 - p2,
            sp1 - sp2,
            p1 - p2
        );
        // The motor's steady torque balance D dp / (2 pi) = T_loss (the flywheel carries no load).
        assert!(
            ((sp1 - sp2) * 1e5 / dp_constant_loss - 1.0).abs() < 0.01,
            "dp {} vs {dp_constant_loss}",
            sp1 - sp2
        );
        // The loop's flow balance: no oil leaves it, so the motor takes the pump's flow less
        // the two units' leakage.
        assert!((w / model - 1.0).abs() < 0.005, "motor speed {w} rpm vs {model}");
    }
}

/// A preset's description with some text replaced (to build the test rigs of a check).
fn load_edited(name: &str, edits: &[(&str, &str)]) -> Simulation {
    let path = format!("{}/presets/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    let mut text = std::fs::read_to_string(&path).unwrap();
    for (from, to) in edits {
        assert!(text.contains(from), "{from}");
        text = text.replacen(from, to, 1);
    }
    let mut sim = Simulation::new(engine::parse(&path, &text).unwrap_or_else(|e| panic!("{e}")).network);
    sim.initialize(0.0).unwrap();
    sim
}

/// Natural frequency and damping ratio of a decaying oscillation around `final_value`: the
/// damped period from the zero crossings, the decay from the peaks' logarithmic decrement.
fn modal(t: &[f64], y: &[f64], final_value: f64) -> (f64, f64) {
    let e: Vec<f64> = y.iter().map(|v| v - final_value).collect();
    let mut crossings = Vec::new();
    let mut peaks = Vec::new();
    for k in 1..e.len() - 1 {
        if e[k - 1] < 0.0 && e[k] >= 0.0 {
            crossings.push(t[k - 1] + (t[k] - t[k - 1]) * (-e[k - 1]) / (e[k] - e[k - 1]));
        }
        if e[k].abs() >= e[k - 1].abs() && e[k].abs() > e[k + 1].abs() && e[k] > 0.0 {
            // Parabola through three samples for the peak's height.
            let (a, b, c) = (e[k - 1], e[k], e[k + 1]);
            peaks.push((t[k], b - (a - c).powi(2) / (8.0 * (a - 2.0 * b + c))));
        }
    }
    let n = crossings.len() - 1;
    let w_d = 2.0 * std::f64::consts::PI * n as f64 / (crossings[n] - crossings[0]);
    let (p0, pn) = (peaks[1], peaks[peaks.len() - 2]);
    let sigma = (p0.1 / pn.1).ln() / (pn.0 - p0.0);
    let w_n = (w_d * w_d + sigma * sigma).sqrt();
    (w_n, sigma / w_n)
}

fn record(sim: &mut Simulation, comp: &str, out: &str, t_end: f64, h: f64) -> (Vec<f64>, Vec<f64>) {
    let (mut t, mut y) = (vec![0.0], vec![sim.output(comp, out).unwrap()]);
    for k in 1..=(t_end / h).round() as usize {
        sim.step(h).unwrap();
        t.push(k as f64 * h);
        y.push(sim.output(comp, out).unwrap());
    }
    (t, y)
}

// The vane-pump EHA's parameters, as in presets/eha_vane.toml.
const BETA: f64 = 1.5e9;
const MASS: f64 = 500.0;
const B_VISC: f64 = 2000.0;
const K_LEAK: f64 = 5e-13;
/// The speed-dependent leakage C_w |w| dp (eq. 33), m3/(s Pa) per rad/s.
const C_SPEED: f64 = 5e-15;
const J_ROTOR: f64 = 2e-3;

/// The vane pump with only its laminar leakage: the rig for the paper's lossless formulas.
const VANE_LAMINAR_ONLY: [(&str, &str); 5] = [
    ("C = 5e-15", "C = 5e-15\nenabled = false"),
    ("T_c = 0.05", "T_c = 0.05\nenabled = false"),
    ("B = 1e-4", "B = 1e-4\nenabled = false"),
    ("K_m = 1.9e-8", "K_m = 1.9e-8\nenabled = false"),
    ("K_m = 1e-10", "K_m = 1e-10\nenabled = false"),
];

fn vane_geometry() -> (f64, f64, f64) {
    let s = std::f64::consts::PI / 4.0 * (0.05f64.powi(2) - 0.025f64.powi(2));
    let (v_a, v_b) = (1e-4 + s * 0.1, 1e-4 + s * 0.1);
    // The equivalent volume of the load-pressure equation: 1/V = 1/V_a + 1/V_b.
    let v = 1.0 / (1.0 / v_a + 1.0 / v_b);
    (s, v, 6e-6 / (2.0 * std::f64::consts::PI))
}

/// The paper's hydraulic natural frequency w_h = sqrt(beta S^2 / (V M)) with the shaft held: a
/// load step excites the mass on the oil spring. Linearised, (V/beta) dp_L/dt = -S v - K p_L and
/// M dv/dt = S p_L - b v - F give s^2 + (b/M + K beta/V) s + beta (S^2 + K b)/(V M) = 0, so
/// zeta_h = (b/M + K beta/V) / (2 w_h).
#[test]
fn eha_vane_hydraulic_natural_frequency_and_damping() {
    let (s, v, _) = vane_geometry();
    let mut sim = load_edited(
        "eha_vane",
        &[("type = \"servo_motor\"\ncontrol = \"position\"", "type = \"servo_motor\"\ncontrol = \"speed\"")],
    );
    // Hold the shaft: a stiff speed loop at 0 rad/s would add its own dynamics, so lock the
    // rotor with a huge inertia instead.
    let j = sim.network.components.iter().position(|c| c.name == "servo").unwrap();
    sim.network.components[j].params[0] = 1e9;
    sim.initialize(0.0).unwrap();
    let f = 1000.0;
    sim.set_input("jack", "load_force", f).unwrap();
    let x0 = sim.output("jack", "x").unwrap();
    let w_h = (BETA * s * s / (v * MASS)).sqrt();
    let zeta_h = (B_VISC / MASS + K_LEAK * BETA / v) / (2.0 * w_h);
    // Quasi-steady: the oil spring beta S^2/V carries F; the leakage creep is slow next to w_h.
    let (t, x) = record(&mut sim, "jack", "x", 0.4, 2e-5);
    let k_h = BETA * s * s / v;
    // Remove the creep v_creep = -K F / S^2 (steady leakage flow through the pump).
    let creep = -K_LEAK * f / (s * s);
    let x: Vec<f64> = x.iter().zip(&t).map(|(x, t)| x - creep * t).collect();
    let (w_n, zeta) = modal(&t, &x, x0 - f / k_h);
    println!("w_h: measured {w_n:.2} rad/s, formula {w_h:.2}; zeta: measured {zeta:.4}, formula {zeta_h:.4}");
    assert!((w_n / w_h - 1.0).abs() < 0.02, "w_h {w_n} vs {w_h}");
    assert!((zeta / zeta_h - 1.0).abs() < 0.02, "zeta {zeta} vs {zeta_h}");
}

/// The shaft mode w_hm = sqrt(beta V0^2 / (V J)), V0 the displacement per radian, with the rod
/// locked: (V/beta) dp_L/dt = V0 w - K p_L and J dw/dt = T - V0 p_L give
/// zeta_hm = (K beta / V) / (2 w_hm) (no rotor loss: the pump's friction, speed-dependent
/// leakage and motoring bypass switched off, as the formula has none of them).
#[test]
fn eha_vane_shaft_mode_and_damping() {
    let (_, v, d) = vane_geometry();
    let mut edits = vec![("control = \"position\"", "control = \"torque\""), ("mass = 500.0", "mass = 1e12")];
    edits.extend(VANE_LAMINAR_ONLY);
    let mut sim = load_edited("eha_vane", &edits);
    let t_step = 1.0;
    sim.set_input("servo", "torque_ref", t_step).unwrap();
    let w_hm = (BETA * d * d / (v * J_ROTOR)).sqrt();
    let zeta_hm = (K_LEAK * BETA / v) / (2.0 * w_hm);
    let (t, w) = record(&mut sim, "servo", "speed", 0.6, 2e-5);
    // Steady state: p_L = T / V0 and the leakage K p_L is what the shaft delivers: w = K T / V0^2.
    let (w_n, zeta) = modal(&t, &w, K_LEAK * t_step / (d * d));
    println!(
        "w_hm: measured {w_n:.2} rad/s, formula {w_hm:.2}; zeta: measured {zeta:.4}, formula {zeta_hm:.4}"
    );
    assert!((w_n / w_hm - 1.0).abs() < 0.02, "w_hm {w_n} vs {w_hm}");
    assert!((zeta / zeta_hm - 1.0).abs() < 0.02, "zeta {zeta} vs {zeta_hm}");
}

/// The architectural model's steady gains: rod velocity per pump speed d / (S + K b / S) (the
/// friction's load pressure b v / S leaks K b v / S, with K = C_l + C_w |w| at that speed),
/// motor torque per load force d / S, and the leakage creep -K F / S^2 under a load with the
/// shaft at rest (K = C_l there; the pump's friction vanishes at rest).
#[test]
fn eha_vane_steady_state_gains() {
    let (s, _, d) = vane_geometry();
    let speed =
        [("type = \"servo_motor\"\ncontrol = \"position\"", "type = \"servo_motor\"\ncontrol = \"speed\"")];
    let mut sim = load_edited("eha_vane", &speed);
    sim.set_input("servo", "speed_ref", 50.0).unwrap();
    for _ in 0..100 {
        sim.step(0.01).unwrap();
    }
    let w = sim.output("servo", "speed").unwrap();
    let v = sim.output("jack", "v").unwrap();
    let gain = d / (s + (K_LEAK + C_SPEED * w.abs()) * B_VISC / s);
    println!("v/w: {} vs {gain}", v / w);
    assert!((v / w / gain - 1.0).abs() < 1e-3, "v/w {} vs {gain}", v / w);

    let mut sim = load_edited("eha_vane", &speed);
    let f = 5000.0;
    sim.set_input("jack", "load_force", f).unwrap();
    for _ in 0..100 {
        sim.step(0.01).unwrap();
    }
    let torque = sim.output("servo", "torque").unwrap();
    let creep = sim.output("jack", "v").unwrap();
    // With the speed loop holding w = 0 the pump still leaks: v = -K p_L / S, p_L = F / S (+ b v / S).
    let creep_model = -K_LEAK * f / (s * s + K_LEAK * B_VISC);
    println!("torque/F: {} vs {}; creep {creep} vs {creep_model}", torque / f, d / s);
    assert!((torque / f / (d / s) - 1.0).abs() < 1e-3);
    assert!((creep / creep_model - 1.0).abs() < 1e-2, "{creep} vs {creep_model}");
}

/// With control = position the cascade settles the rod on its set point (no load, so no
/// steady position error). A 4-quadrant pump overshoots by no more than the designed zeta 0.7
/// allows; the paper's two-quadrant pump cannot brake the jack as a motor (it bypasses), so it
/// overshoots more, though within 10 % of the step.
#[test]
fn eha_vane_position_control_settles() {
    let step = |edits: &[(&str, &str)]| {
        let mut sim = load_edited("eha_vane", edits);
        sim.set_input("servo", "x_ref", 0.11).unwrap();
        let (_, x) = record(&mut sim, "jack", "x", 2.0, 1e-3);
        let peak = x.iter().cloned().fold(f64::MIN, f64::max);
        (peak - 0.11, *x.last().unwrap())
    };
    let (two, last) = step(&[]);
    let (four, last_four) = step(&[(
        "[components.pump.terms.leak_motoring]\n",
        "[components.pump.terms.leak_motoring]\nenabled = false\n",
    )]);
    println!(
        "position step 10 mm: final {last}, peak overshoot {:.2} % (two-quadrant), {:.2} % (4-quadrant)",
        two / 0.01 * 100.0,
        four / 0.01 * 100.0
    );
    assert!((last - 0.11).abs() < 1e-5 && (last_four - 0.11).abs() < 1e-5, "final {last}, {last_four}");
    // zeta 0.7: overshoot exp(-pi zeta / sqrt(1 - zeta^2)) = 4.6 %.
    assert!(four < 0.046 * 0.01, "overshoot {four}");
    assert!(two > four && two < 0.1 * 0.01, "overshoot {two}");
}

/// The thesis on direct driven hydraulics: Nykanen's bulk modulus with X0 = 0.045 is about
/// 3.1 MPa at 1 bar, 135 MPa at 10 bar and 566 MPa at 30 bar (absolute).
#[test]
fn ddh_nykanen_bulk_modulus() {
    let sim = load("ddh");
    for (p, b) in [(1e5, 3.1e6), (10e5, 135e6), (30e5, 566e6)] {
        let got = sim.network.fluid.bulk_modulus(p);
        println!("beta({} bar) = {:.1} MPa (thesis {} MPa)", p / 1e5, got / 1e6, b / 1e6);
        assert!((got / b - 1.0).abs() < 0.05, "{got} vs {b}");
    }
}

/// The thesis's LuGre parameters (Table 3.2): their steady curve F_c + (F_s - F_c)
/// exp(-(v/v_s)^2) + sigma2 v gives its 2150 N at 0.05 m/s (2147.4 N: 2150 to the thesis's three
/// figures), the breakaway F_s = 300 N at rest, 499.6 N at 0.01 m/s, 1447.0 N at 0.033 m/s and
/// 4207.1 N at 0.1 m/s (issue 13's table); and the simulated bristle state reaches that curve
/// while the rod slides.
#[test]
fn ddh_lugre_steady_friction() {
    use eha::physics::lugre::LuGre;
    let sim = load("ddh");
    let c = sim.network.components.iter().find(|c| c.name == "friction").unwrap();
    let p = &c.params;
    let l = LuGre { sigma0: p[0], sigma1: p[1], sigma2: p[2], f_c: p[3], f_s: p[4], v_s: p[5] };
    let f = l.steady_state_force(0.05);
    println!("steady LuGre at 0.05 m/s: {f:.1} N (thesis 2150 N)");
    assert!((f - 2150.0).abs() < 5.0, "{f}");
    // The breakaway force is the Stribeck curve at rest.
    assert_eq!(l.g(0.0), 300.0);
    for (v, expected) in [(0.01, 499.56), (0.033, 1447.0), (0.1, 4207.11)] {
        let f = l.steady_state_force(v);
        assert!((f - expected).abs() < 0.05, "{v} m/s: {f}");
    }
    // Lift at constant motor speed (58 rad/s: 38.7 rad/s at the pumps): once steady the friction
    // output sits on the steady curve.
    let mut sim = load("ddh");
    sim.set_input("drive", "speed", 58.0).unwrap();
    for _ in 0..150 {
        sim.step(0.01).unwrap();
    }
    let v = sim.output("cylinder", "v").unwrap();
    let fr = sim.output("friction", "F").unwrap();
    println!("lifting at v = {v:.4} m/s: LuGre {fr:.1} N, steady curve {:.1} N", l.steady_state_force(v));
    assert!(v > 0.03 && (fr / l.steady_state_force(v) - 1.0).abs() < 1e-3);
}

/// The leakage regression of Table 3.4 at the thesis's point, 20 C and 100 bar: pump A 0.47 l/min
/// (its own coefficients: 0.4724), pump B 0.62 l/min (A's shape scaled to B's published value).
#[test]
fn ddh_leakage_regression_point() {
    let mut sim = load("ddh");
    sim.network.fluid.params[eha::engine::fluid::TEMPERATURE] = 293.15;
    for (pump, published, tolerance) in [("pump_A", 0.47, 0.005), ("pump_B", 0.62, 1e-4)] {
        let c = sim.network.components.iter().find(|c| c.name == pump).unwrap();
        let effect = c.terms[0].effect();
        let at =
            eha::physics::effects::Point { dp: 100e5, w: 100.0, temperature: 293.15, ..Default::default() };
        let q = effect.value(&c.terms[0].values, &at, &[], &mut []) * 60e3;
        println!("{pump}: {q:.4} l/min at 100 bar, 20 C (thesis {published})");
        assert!((q - published).abs() < tolerance, "{pump}: {q} l/min");
    }
}

/// The thesis: "250 rpm corresponds to 0.033 m/s". With the pumps at 250 rpm (the motor at 375
/// rpm through the 1.5:1 reduction) the rod lifts at D_A n / A_A less pump A's leakage at the
/// lifting pressure: 22.8 cm3 * 250 / 60 s = 9.5e-5 m3/s over 28.27 cm2 is 0.0336 m/s without
/// leakage; the regression takes it to 0.033 (two figures, as the thesis).
#[test]
fn ddh_250_rpm_lift_at_0_033_m_s() {
    let mut sim = load("ddh");
    sim.set_input("drive", "speed", 375.0 * std::f64::consts::PI / 30.0).unwrap();
    run(&mut sim, 1.5, 0.01);
    let v = sim.output("cylinder", "v").unwrap();
    let q_leak = sim.output("pump_A", "q_leak").unwrap();
    let a_a = std::f64::consts::PI / 4.0 * 0.06f64.powi(2);
    println!(
        "pumps at 250 rpm: rod {v:.5} m/s, p_A {:.1} bar, pump A leaks {:.3} l/min",
        sim.output("A", "p").unwrap() / 1e5 - 1.0,
        q_leak * 60e3
    );
    assert!((v - (22.8e-6 * 250.0 / 60.0 - q_leak) / a_a).abs() < 2e-5, "{v}");
    assert!((v - 0.033).abs() < 5e-4, "{v}");
}

/// The boom of Table C.1 as the rod sees it, computed here from the table alone: the cylinder's
/// moment arm from the pivots (law of cosines), the gravity moment of the links 17.06 kg at
/// 0.394 m and 29.65 kg at 1.110 m and of chain, holder and the 50 kg payload (58.32 kg) at
/// 1.72 m, and the inertia J 66.72 kg m2 plus the payload's 50 * 1.72^2.
#[test]
fn ddh_boom_is_table_c1() {
    let sim = load("ddh");
    let (r_l, r_u, beta0) = (0.983f64, 0.637f64, 80f64.to_radians());
    let theta = sim.output("boom", "theta").unwrap();
    let phi = beta0 + theta;
    let length = (r_l * r_l + r_u * r_u - 2.0 * r_l * r_u * phi.cos()).sqrt();
    let length0 = (r_l * r_l + r_u * r_u - 2.0 * r_l * r_u * beta0.cos()).sqrt();
    // x = 0 with the boom horizontal.
    assert!((length - length0 - 0.10).abs() < 1e-6, "{length} {length0}");
    let arm = r_l * r_u * phi.sin() / length;
    let g = 9.80665;
    let moment = g * (17.06 * 0.394 + 29.65 * 1.110 + 58.32 * 1.72) * theta.cos();
    let f = sim.output("boom", "F_gravity").unwrap();
    assert!((f / (moment / arm) - 1.0).abs() < 1e-6, "{f} vs {}", moment / arm);
    let rod = sim.network.bodies.iter().position(|b| b.name == "rod").unwrap();
    let mass = sim.evaluation().inertia[rod];
    let expected = 10.0 + (66.72 + 50.0 * 1.72f64.powi(2)) / (arm * arm);
    println!("ddh boom at {:.2} deg: {f:.1} N on the rod, {mass:.1} kg reflected", theta.to_degrees());
    assert!((mass / expected - 1.0).abs() < 1e-6, "{mass} vs {expected}");
}

/// Pump B is too small for the rod side (14.4/22.8 = 0.63 < 0.75): lifting with the accumulator
/// switched off makes the B pressure climb; with it on, it stays near the 10 bar precharge.
#[test]
fn ddh_accumulator_absorbs_the_sizing_error() {
    let lift = |open: f64| {
        let mut sim = load("ddh");
        sim.set_input("acc_valve", "command", open).unwrap();
        // 56.25 rad/s at the motor, 37.5 rad/s at the pumps: about 0.048 m/s.
        sim.set_input("drive", "speed", 56.25).unwrap();
        let mut p_max = 0.0f64;
        for _ in 0..200 {
            sim.step(0.01).unwrap();
            p_max = p_max.max(sim.output("B", "p").unwrap());
        }
        (p_max, sim.output("cylinder", "x").unwrap())
    };
    let (on, x_on) = lift(1.0);
    let (off, x_off) = lift(0.0);
    println!(
        "lift 2 s: B peak {:.1} bar with the accumulator (x {x_on:.3} m), {:.1} bar without (x {x_off:.3} m)",
        on / 1e5,
        off / 1e5
    );
    // Precharge 11e5 Pa absolute; the gas takes the excess A_B v - D_B w_p / (2 pi).
    assert!(on < 1.3 * 11e5, "{on}");
    assert!(off > 3.0 * 11e5, "{off}");
}

/// The crane boom variant starts at the paper's initial angle (the payload's line at 0.1775 rad),
/// holds its boom at rest in the description's initial state and lifts it when the pumps turn.
#[test]
fn eha_crane_boom_holds_and_lifts() {
    let mut sim = load("eha_crane_boom");
    let theta0 = sim.output("boom", "theta").unwrap();
    assert!((theta0 - 0.1775).abs() < 1e-6, "{theta0}");
    for _ in 0..100 {
        sim.step(0.01).unwrap();
    }
    let x_rest = sim.output("cylinder", "x").unwrap();
    assert!((x_rest - 0.0995).abs() < 1e-3, "the boom sags to {x_rest}");
    sim.set_input("drive", "speed", 100.0).unwrap();
    for _ in 0..200 {
        sim.step(0.01).unwrap();
    }
    let theta = sim.output("boom", "theta").unwrap();
    println!(
        "after 2 s at 100 rad/s: x {:.3} m, boom angle {:.1} deg",
        sim.output("cylinder", "x").unwrap(),
        theta.to_degrees()
    );
    assert!(theta > -0.1 && sim.output("cylinder", "v").unwrap() > 0.0);
}

/// Energy balance over a lift-and-lower cycle of the crane boom: what the drive supplied equals
/// what the components lost plus what is stored, the latter computed independently from the
/// state: the boom's height (m g r sin theta), kinetic energy, the accumulator's gas
/// (polytropic work minus the atmosphere's) and the oil's compression (V p_g^2 / 2 beta, beta
/// constant), each against the start. Closes to 0.5 % of the energy supplied (issue 5).
#[test]
fn energy_balance_closes_over_a_lift_and_lower_cycle() {
    use eha::engine::energy::EnergyOutput;
    let mut sim = load("eha_crane_boom");
    let g = 9.80665;
    let beta = 1.0 / (1.0 / 7e8 + 1.0 / 1.4e9);
    let (v_gas, p_pre, n) = (0.7e-3, 4e5, 1.4);
    // The paper's masses: (kg, m, rad from the boom axis).
    let masses = [(25.11, 0.693, -0.0606), (21.40, 0.977, -0.0203), (40.0, 1.674, 0.0)];
    let stored = |sim: &Simulation| {
        let theta = sim.output("boom", "theta").unwrap();
        let height: f64 = masses.iter().map(|(m, r, d)| m * g * r * (theta + d).sin()).sum();
        let v = sim.output("cylinder", "v").unwrap();
        let e = sim.evaluation();
        let kinetic = 0.5 * e.inertia[1] * v * v;
        let p_r = sim.output("R", "p").unwrap();
        let v_oil = sim.output("accumulator", "V_oil").unwrap();
        let gas = (p_r * (v_gas - v_oil) - p_pre * v_gas) / (n - 1.0) - 1e5 * v_oil;
        let x = sim.output("cylinder", "x").unwrap();
        let a_a = std::f64::consts::PI / 4.0 * 0.06f64.powi(2);
        let a_b = a_a - std::f64::consts::PI / 4.0 * 0.03f64.powi(2);
        let oil: f64 = [("A", 2e-4 + a_a * x), ("B", 2e-4 + a_b * (0.4 - x)), ("R", 1e-6)]
            .iter()
            .map(|(node, vol)| {
                let pg = sim.output(node, "p").unwrap() - 1e5;
                vol * pg * pg / (2.0 * beta)
            })
            .sum();
        height + kinetic + gas + oil
    };
    let s0 = stored(&sim);
    for (speed, t) in [(100.0, 2.0), (0.0, 1.0), (-100.0, 2.0), (0.0, 1.0)] {
        sim.set_input("drive", "speed", speed).unwrap();
        run(&mut sim, t, 0.01);
    }
    let supplied = sim.energy(EnergyOutput::Integral(0));
    let regenerated = sim.energy(EnergyOutput::Integral(1));
    let lost = sim.energy(EnergyOutput::Integral(4));
    let accounted = sim.energy(EnergyOutput::Stored);
    let independent = stored(&sim) - s0;
    println!(
        "cycle: supplied {supplied:.1} J, regenerated {regenerated:.1} J, lost {lost:.1} J, stored {accounted:.2} J (independently {independent:.2} J), eta {:.3}",
        sim.energy(EnergyOutput::CycleEfficiency)
    );
    assert!(supplied > 100.0);
    assert!((accounted - independent).abs() < 0.005 * supplied, "{accounted} vs {independent}");
}

/// The wheel-loader lift (issue 5): the load grows from 50 to 80 kN while the load-holding
/// valves are closed (the drive holds the pump side at the 50 kN pressure): the chamber behind
/// the valve takes the load alone (30 kN / 100.5 cm^2 = 3 MPa more), the rod settles by the
/// compression of chamber A (V_A dp / (beta A_a) = 3e-3 * 3e6 / (1.5e9 * 100.5e-4) = 0.6 mm, below
/// the 1 mm opening rule). The drive holds its shaft still (speed control at 0, so that no outer
/// loop pushes against the closed valve). Opening the valve then lets the rod sink by what the
/// pump side's oil gives when it takes the new pressure, V_PA dp / (beta A_a) = 0.1 mm, while the
/// speed loop raises the torque to hold 80 kN: about a millimetre and no more.
#[test]
fn loader_lift_load_holding() {
    let mut sim = load_edited("loader_lift", &[("control = \"position\"", "control = \"speed\"")]);
    run(&mut sim, 0.2, 0.005);
    let x0 = sim.output("cylinder", "x").unwrap();
    sim.set_input("cylinder", "load_force", 80e3).unwrap();
    let mut dp_max = 0.0f64;
    for _ in 0..200 {
        sim.step(0.005).unwrap();
        dp_max = dp_max.max(sim.output("lhv_A", "dp").unwrap().abs());
    }
    println!(
        "held: lhv_A traps up to {:.2} MPa, x moved {:.3} mm",
        dp_max / 1e6,
        (sim.output("cylinder", "x").unwrap() - x0) * 1e3
    );
    // At least 30 kN / A_a; more as the sealed rod side loses pressure while the rod settles.
    assert!(dp_max > 0.95 * 30e3 / 100.5e-4, "dp {dp_max}");
    sim.set_input("lhv_A", "command", 1.0).unwrap();
    sim.set_input("lhv_B", "command", 1.0).unwrap();
    let mut dx_max = 0.0f64;
    for _ in 0..600 {
        sim.step(0.005).unwrap();
        dx_max = dx_max.max((sim.output("cylinder", "x").unwrap() - x0).abs());
    }
    let x_end = sim.output("cylinder", "x").unwrap();
    println!(
        "opened: the rod moved at most {:.3} mm from where it was held, ends {:.3} mm",
        dx_max * 1e3,
        (x_end - x0) * 1e3
    );
    assert!(dx_max < 2e-3, "moved {dx_max}");
    let rest: f64 = sim.output("cylinder", "v").unwrap();
    assert!(rest.abs() < 1e-4, "still moving at {rest} m/s");
}

/// The wheel-loader drive's speed command in position control. Eq. 3.18: while the load-holding
/// valves are closed (no command, position error within their 1 mm) the speed set point is 0;
/// once the error opens them it is the position loop's rod velocity K_p e (the pressure filter
/// starts at rest, no feedforward) times the speed gain of eq. 3.19: 2 pi A_a / D while the load
/// pushes the rod in (dp_L > 0), 2 pi A_b / D when it pulls (dp_L <= 0).
#[test]
fn loader_lift_speed_command_follows_the_valves_and_the_load_side() {
    use std::f64::consts::PI;
    let (a_a, a_b, d, k_p) = (100.5e-4, 68.7e-4, 50.7e-6, 2.0);
    let set = |sim: &mut Simulation, error: f64| {
        sim.set_input("drive", "x_ref", 0.2 + error).unwrap();
        sim.output("drive", "speed_set").unwrap()
    };
    let mut sim = load("loader_lift");
    assert_eq!(set(&mut sim, 0.5e-3), 0.0);
    let pushing = set(&mut sim, 5e-3);
    // To 1e-6 rad/s: the filter's preset p_load0 is rounded to 0.1 Pa, and K_pf 2 pi A_a / D *
    // 0.1 Pa is 1.9e-7 rad/s.
    assert!((pushing - 2.0 * PI * a_a * k_p * 5e-3 / d).abs() < 1e-6, "{pushing}");
    // Commanded open, the valves are open within the 1 mm too.
    sim.set_input("drive", "lhv_command", 1.0).unwrap();
    let commanded = set(&mut sim, 0.5e-3);
    assert!((commanded - 2.0 * PI * a_a * k_p * 0.5e-3 / d).abs() < 1e-6, "{commanded}");
    // A pulling load: the rod side carries it, 80 bar in B against 15 in A, so
    // dp_L = 14 bar - 79 bar * A_b / A_a < 0 (the filter preset to it).
    let p_load = 14e5 - 79e5 * a_b / a_a;
    let pulling = [
        ("p_load0 = 4975124.4", format!("p_load0 = {p_load}")),
        ("load_force = 50e3", "load_force = -50e3".to_string()),
        ("p0 = 6032139.3", "p0 = 15e5".to_string()),
        (
            "name = \"B\"\nports = [\"cylinder.b\", \"lhv_B.a\", \"drive.b\"]\np0 = 15e5",
            "name = \"B\"\nports = [\"cylinder.b\", \"lhv_B.a\", \"drive.b\"]\np0 = 80e5".to_string(),
        ),
    ];
    let edits: Vec<(&str, &str)> = pulling.iter().map(|(a, b)| (*a, b.as_str())).collect();
    let mut sim = load_edited("loader_lift", &edits);
    assert_eq!(set(&mut sim, -0.5e-3), 0.0);
    let lowered = set(&mut sim, -5e-3);
    println!("speed set points: pushing {pushing:.3} rad/s, pulling {lowered:.3} rad/s for 5 mm");
    assert!((lowered + 2.0 * PI * a_b * k_p * 5e-3 / d).abs() < 1e-6, "{lowered}");
}

/// The lift through a lift-and-lower cycle (a 0.1 m/s ramp with velocity feedforward, 0.3 m up
/// and down): the position loop follows, and the energy balance closes: what the DC link
/// supplied equals what the load took plus the losses plus what is stored, the latter computed
/// independently from the state (kinetic energy, accumulator gas, oil compression), to 0.5 %.
#[test]
fn loader_lift_cycle_and_energy() {
    use eha::engine::energy::EnergyOutput;
    let mut sim = load("loader_lift");
    let beta = 1.5e9;
    let stored = |sim: &Simulation| {
        let v = sim.output("cylinder", "v").unwrap();
        let p_acc = sim.output("ACC", "p").unwrap();
        let v_oil = sim.output("accumulator", "V_oil").unwrap();
        let gas = (p_acc * (6e-3 - v_oil) - 5.5e5 * 6e-3) / (1.4 - 1.0) - 1e5 * v_oil;
        let x = sim.output("cylinder", "x").unwrap();
        let oil: f64 = [
            ("A", 1e-3 + 100.5e-4 * x),
            ("B", 1e-3 + 68.7e-4 * (0.64 - x)),
            ("PA", 0.5e-3),
            ("PB", 0.5e-3),
            ("ACC", 0.1e-3),
        ]
        .iter()
        .map(|(n, vol)| {
            let pg = sim.output(n, "p").unwrap() - 1e5;
            vol * pg * pg / (2.0 * beta)
        })
        .sum();
        0.5 * 1000.0 * v * v + gas + oil
    };
    let s0 = stored(&sim);
    for c in ["lhv_A", "lhv_B"] {
        sim.set_input(c, "command", 1.0).unwrap();
    }
    // The drive knows the valves are open (eq. 3.18 zeroes its speed command while they are not).
    sim.set_input("drive", "lhv_command", 1.0).unwrap();
    let h = 0.005;
    let mut x_ref = 0.2;
    let mut worst = 0.0f64;
    let (mut chain, mut pg_acc) = (Vec::new(), 0.0);
    for (v, t) in [(0.0, 0.5), (0.1, 3.0), (0.0, 1.0), (-0.1, 3.0), (0.0, 1.5)] {
        sim.set_input("drive", "v_ref", v).unwrap();
        for i in 0..(t / h) as usize {
            x_ref += v * h;
            sim.set_input("drive", "x_ref", x_ref).unwrap();
            sim.step(h).unwrap();
            worst = worst.max((sim.output("cylinder", "x").unwrap() - x_ref).abs());
            if v > 0.0 && i == (1.5 / h) as usize {
                // Mid-lift, at steady speed: the power at each stage, DC link to load.
                let o = |c: &str, n: &str| sim.output(c, n).unwrap();
                chain = vec![
                    ("DC link", o("drive", "P_dc")),
                    ("terminals", o("drive", "P_el")),
                    ("pump shaft", o("pump", "P_shaft")),
                    ("pump hydraulic", o("pump", "P_hyd")),
                    ("cylinder", o("cylinder", "P_cylinder")),
                    ("load", sim.energy(EnergyOutput::PowerDelivered)),
                ];
                pg_acc = o("ACC", "p") - 1e5;
                // Each stage's drop is that stage's loss: the inverter's, the pump's.
                let inverter = o("drive", "P_inverter");
                assert!(
                    (chain[0].1 - chain[1].1 - inverter).abs() < 1e-6 * chain[0].1,
                    "{chain:?} {inverter}"
                );
                let pump = o("pump", "P_loss");
                assert!((chain[2].1 - chain[3].1 - pump).abs() < 1e-6 * chain[2].1, "{chain:?} {pump}");
            }
        }
    }
    println!("mid-lift power chain: {chain:?}; accumulator at {pg_acc:.0} Pa gauge");
    // Every stage of the drive loses (the pump's leakage is off in this preset: shaft = hydraulic).
    // (shaft and hydraulic power are the same sum to rounding.)
    assert!(
        chain[0].1 > chain[1].1 && chain[1].1 > chain[2].1 && chain[2].1 >= chain[3].1 - 1e-12 * chain[2].1,
        "{chain:?}"
    );
    // The accumulator gives the area difference's oil, (A_a - A_b) v, at its pressure: the cylinder
    // gets more than the pump gives, by that less the losses in the valves on the way.
    let from_acc = pg_acc * (100.5e-4 - 68.7e-4) * 0.1;
    let gain = chain[4].1 - chain[3].1;
    assert!(
        gain > 0.0 && gain < from_acc,
        "{chain:?}: {gain} W more than the pump, {from_acc} W from the accumulator"
    );
    assert!(chain[4].1 > chain[5].1 && chain[5].1 > 0.95 * 50e3 * 0.1, "{chain:?}");
    let e = |k| sim.energy(EnergyOutput::Integral(k));
    let (sup, regen, del, assist, lost) = (e(0), e(1), e(2), e(3), e(4));
    let accounted = sim.energy(EnergyOutput::Stored);
    let independent = stored(&sim) - s0;
    println!(
        "cycle: DC link supplied {sup:.0} J, regenerated {regen:.0} J; load took {del:.0} J, gave {assist:.0} J; lost {lost:.0} J; stored {accounted:.1} J (independently {independent:.1} J); eta {:.3}; worst tracking error {:.2} mm",
        sim.energy(EnergyOutput::CycleEfficiency),
        worst * 1e3
    );
    assert!((accounted - independent).abs() < 0.005 * sup, "stored {accounted} vs {independent}");
    // The net work on the 50 kN load is F times the net displacement; lifting took at least
    // F times the 0.3 m ramp.
    let dx = sim.output("cylinder", "x").unwrap() - 0.2;
    assert!(((del - assist) - 50e3 * dx).abs() < 0.005 * del, "{del} - {assist} vs {}", 50e3 * dx);
    assert!(del > 0.99 * 50e3 * 0.3, "{del}");
    // The loop's following error on the 0.1 m/s ramp (K_p 2 1/s with velocity feedforward).
    assert!(worst < 1e-2, "tracking {worst}");
}

/// The thermal model in a network (issue 5): every loss heats the oil, which sheds heat through
/// R_th; at steady state T = T_sur + R_th P_loss, with P_loss what the components dissipate at
/// that temperature. The oil thins as it heats (ASTM D341, ISO VG 46), so the viscosity-scaled
/// leakage K_mu dp / mu grows by mu(T0) / mu(T).
#[test]
fn thermal_model_heats_the_oil_and_the_leakage_grows() {
    use eha::physics::viscosity::Walther;
    let path = format!("{}/tests/data/plants/heated_pump.toml", env!("CARGO_MANIFEST_DIR"));
    let net = engine::parse(&path, &std::fs::read_to_string(&path).unwrap())
        .unwrap_or_else(|e| panic!("{e}"))
        .network;
    let mut sim = Simulation::new(net);
    sim.initialize(0.0).unwrap();
    sim.step(1e-3).unwrap();
    let leak0 = sim.output("pump", "q_leak").unwrap();
    // Ten time constants C R = 0.02 kg * 2230 J/(kg K) * 0.1 K/W = 4.5 s (at 100 C).
    run(&mut sim, 45.0, 0.05);
    let t = sim.temperature().unwrap();
    let p_loss: f64 = sim.evaluation().loss.iter().sum();
    let leak = sim.output("pump", "q_leak").unwrap();
    // mu = nu rho: ISO VG 46's kinematic viscosity, the density falling with the oil's volumetric
    // expansion of 7e-4 / K (engine::fluid).
    let vg46 = Walther::iso_vg46();
    let rho = |temp: f64| 1.0 / (1.0 + 7e-4 * (temp - 313.15));
    let ratio = vg46.kinematic(293.15) * rho(293.15) / (vg46.kinematic(t) * rho(t));
    println!(
        "oil {:.2} C with {p_loss:.1} W (T_sur + R P = {:.2} C); leakage x{:.3} (mu ratio {ratio:.3})",
        t - 273.15,
        20.0 + 0.1 * p_loss,
        leak / leak0
    );
    assert!((t - (293.15 + 0.1 * p_loss)).abs() < 0.05, "{t}");
    assert!(t > 293.15 + 30.0);
    // The leakage at nearly the same pressure scales with 1/mu.
    assert!((leak / leak0 / ratio - 1.0).abs() < 0.02, "{} vs {ratio}", leak / leak0);
}

/// The engine keeps the fluid's fitted viscosity law between evaluations: a fluid parameter
/// changed between steps still takes effect at once, bit for bit as in a simulation restored
/// without that cache (the scratch is not serialised), and unlike one that kept the old value.
#[test]
fn fluid_parameters_changed_between_steps_take_effect() {
    let path = format!("{}/tests/data/plants/heated_pump.toml", env!("CARGO_MANIFEST_DIR"));
    let net = engine::parse(&path, &std::fs::read_to_string(&path).unwrap())
        .unwrap_or_else(|e| panic!("{e}"))
        .network;
    let mut sim = Simulation::new(net);
    sim.initialize(0.0).unwrap();
    run(&mut sim, 0.5, 0.05);
    let mut unchanged = sim.clone();
    use eha::engine::fluid::{NU_1, T_2};
    sim.network.fluid.params[NU_1] = 100e-6;
    sim.network.fluid.params[T_2] = 363.15;
    let mut restored: Simulation = postcard::from_bytes(&postcard::to_allocvec(&sim).unwrap()).unwrap();
    for s in [&mut sim, &mut restored, &mut unchanged] {
        run(s, 0.5, 0.05);
    }
    let bits = |s: &Simulation| s.state.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&sim), bits(&restored));
    let (leak, leak_before) =
        (sim.output("pump", "q_leak").unwrap(), unchanged.output("pump", "q_leak").unwrap());
    println!("q_leak {leak:.4e} m3/s with the thicker oil, {leak_before:.4e} without");
    assert!(leak < 0.8 * leak_before, "{leak} vs {leak_before}");
}
