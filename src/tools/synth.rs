//! Synthetic measurements: the FMU with a chosen truth (effects on, parameters changed), driven by
//! the user's cycle (`--input`) or an excitation of its own (not SPEC's base cycle), plus white
//! sensor noise with fixed seeds, on any FMU under its own channel names.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::fmu::{Fmu, InputSeries};
use super::fmu_info::{FmuInfo, VarInfo, VarKind};
use super::settings::Settings;

/// Sensor noise of SPEC's measurement (one sigma): x_rod 2e-5 m, pressures 5e3 Pa, torque 0.01 N m.
pub const SENSOR_NOISE: &[(&str, f64)] =
    &[("x_rod", 2e-5), ("p_A", 5e3), ("p_B", 5e3), ("p_R", 5e3), ("motor_torque", 0.01)];

/// The default sensor noise (one sigma) of a channel by its unit: SPEC's for positions, pressures
/// and torques (a transmitter's 0.05 bar, an encoder's 20 um, a torque shaft's 0.01 N m), and
/// instruments of the same class for the rest (a tachometer's 0.05 rad/s = 0.5 rpm, a velocity
/// of 0.1 mm/s, a load cell's 10 N, a thermocouple's 0.05 K).
pub const UNIT_NOISE: &[(&str, f64)] =
    &[("Pa", 5e3), ("m", 2e-5), ("m/s", 1e-4), ("N", 10.0), ("N.m", 0.01), ("rad/s", 0.05), ("K", 0.05)];

/// The default noise of a channel of unit `unit`, if the unit has one.
pub fn unit_noise(unit: &str) -> Option<f64> {
    UNIT_NOISE.iter().find(|(u, _)| *u == unit).map(|(_, s)| *s)
}

/// SPEC's contract inputs of the speed-driven plant: SPEC's own excitation drives them.
const SPEC_INPUTS: [&str; 2] = ["motor_speed", "load_force"];
/// SPEC's measured channels (the torque-driven variant measures the speed instead of the torque).
const SPEC_CHANNELS: [&str; 6] = ["x_rod", "p_A", "p_B", "p_R", "motor_torque", "motor_speed"];

/// The channels a test rig measures, by default: for an FMU with SPEC's names, SPEC's channels;
/// else every node pressure (`<node>.p` of a node that also publishes `<node>.beta`), every
/// position (`<component>.x`, m), the torque and speed of every component with an input (the
/// drives, and a load with an input torque: `<component>.torque`, `<component>.speed`), and every
/// oil temperature (`thermal.T`, `fluid.heating.T`). Outputs that are inputs elsewhere are not
/// measured. `measure` then leaves out those that stay constant over the run (a tank's pressure).
pub fn default_channels(info: &FmuInfo) -> Vec<String> {
    let outputs: Vec<&VarInfo> = info.outputs().into_iter().filter(|v| v.kind == VarKind::Real).collect();
    let is_output = |n: &str| outputs.iter().any(|v| v.name == n);
    let spec: Vec<String> = SPEC_CHANNELS.iter().filter(|n| is_output(n)).map(|n| n.to_string()).collect();
    if spec.len() >= 4 {
        return spec;
    }
    let inputs: Vec<String> = info.inputs().iter().map(|v| v.name.clone()).collect();
    let driven: Vec<&str> = inputs.iter().filter_map(|n| n.split_once('.').map(|(c, _)| c)).collect();
    let mut out = Vec::new();
    for v in &outputs {
        let Some((comp, q)) = v.name.split_once('.') else { continue };
        let take = match (q, v.unit.as_str()) {
            ("p", "Pa") => is_output(&format!("{comp}.beta")),
            ("x", "m") => true,
            ("torque", "N.m") | ("speed", "rad/s") => driven.contains(&comp),
            ("T", "K") => comp == "thermal",
            ("heating.T", "K") => comp == "fluid",
            _ => false,
        };
        if take && !inputs.contains(&v.name) {
            out.push(v.name.clone());
        }
    }
    out
}

/// `--range` items: an input's name and the (lo, hi) it moves in.
pub type Ranges = Vec<(String, (f64, f64))>;

/// How an input of the FMU is moved by `own_excitation`.
#[derive(Clone, Debug, PartialEq)]
pub enum Drive {
    /// Smooth random levels within [lo, hi]; a rate (rad/s, m/s) whose range holds zero moves
    /// there and back (each level followed by its mirror), so that what it drives returns.
    Levels { lo: f64, hi: f64, there_and_back: bool },
    /// Held at this value.
    Hold(f64),
}

/// The default span of an input around its start value, by unit, where the FMU declares no
/// narrower range than the unit's physical limit: speeds +/- 30 rad/s (290 rpm), velocities
/// +/- 0.02 m/s, positions (set points) +/- 0.02 m, forces +/- max(2 kN, 20 %), torques
/// +/- max(5 N m, 20 %), pressures +/- max(1 bar, 20 %). Other inputs (commands, fractions,
/// switches: unit 1) are held at their start value.
const UNIT_SPAN: &[(&str, f64, f64)] = &[
    ("rad/s", 30.0, 0.0),
    ("m/s", 0.02, 0.0),
    ("m", 0.02, 0.0),
    ("N", 2000.0, 0.2),
    ("N.m", 5.0, 0.2),
    ("Pa", 1e5, 0.2),
];

/// How `own_excitation` drives the input `v`: by `range` when given, else by the FMU's min/max
/// when narrower than the unit's physical limit, else by the unit's span around the start value.
pub fn drive_of(v: &VarInfo, range: Option<(f64, f64)>) -> Drive {
    let start = v.start.unwrap_or(0.0);
    let rate = v.unit == "rad/s" || v.unit == "m/s";
    let levels = |lo: f64, hi: f64| Drive::Levels { lo, hi, there_and_back: rate && lo < 0.0 && hi > 0.0 };
    if let Some((lo, hi)) = range {
        return levels(lo, hi);
    }
    let limit = crate::meta::units::limit(&v.unit);
    if let (Some(lo), Some(hi)) = (v.min, v.max) {
        if (lo > -limit || hi < limit) && v.unit != "1" && v.kind == VarKind::Real {
            return levels(lo, hi);
        }
    }
    match UNIT_SPAN.iter().find(|(u, _, _)| *u == v.unit) {
        Some((_, span, rel)) if v.kind == VarKind::Real => {
            let s = span.max(rel * start.abs());
            levels(start - s, start + s)
        }
        _ => Drive::Hold(start),
    }
}

/// An excitation of any FMU from its inputs: each input moves by its `Drive` (see `drive_of`)
/// through smooth steps (0.15 s) between levels held 0.3 to 1.2 s, with rests at the start
/// value, each input from its own stream of the seed. Inputs of an FMU with SPEC's contract
/// inputs (motor_speed, load_force) take SPEC's own excitation (`excitation`).
pub fn own_excitation(
    info: &FmuInfo,
    seed: u64,
    duration: f64,
    dt: f64,
    ranges: &[(String, (f64, f64))],
) -> Result<InputSeries, String> {
    for (n, (lo, hi)) in ranges {
        match info.var(n) {
            Some(v) if v.causality == "input" => {}
            _ => return Err(format!("--range {n}: the FMU has no input of that name")),
        }
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return Err(format!("--range {n}={lo}:{hi}: expected LO:HI with LO below HI"));
        }
    }
    let inputs = info.inputs();
    let names: Vec<String> = inputs.iter().map(|v| v.name.clone()).collect();
    if names.len() == 2 && names.iter().zip(SPEC_INPUTS).all(|(a, b)| a == b) && ranges.is_empty() {
        let (time, speed, load) = excitation(seed, duration, dt);
        let values = speed.iter().zip(&load).map(|(w, f)| vec![*w, *f]).collect();
        return Ok(InputSeries { times: time, names, values });
    }
    let n = (duration / dt).round() as usize + 1;
    let times: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
    let columns: Vec<Vec<f64>> = inputs
        .iter()
        .enumerate()
        .map(|(k, v)| {
            let range = ranges.iter().find(|(r, _)| *r == v.name).map(|(_, r)| *r);
            let start = v.start.unwrap_or(0.0);
            match drive_of(v, range) {
                Drive::Hold(x) => vec![x; n],
                Drive::Levels { lo, hi, there_and_back } => {
                    let mut rng =
                        ChaCha8Rng::seed_from_u64(seed.wrapping_mul(0x100).wrapping_add(k as u64 + 1));
                    levels(&mut rng, &times, start.clamp(lo, hi), lo, hi, there_and_back)
                }
            }
        })
        .collect();
    let values = (0..n).map(|i| columns.iter().map(|c| c[i]).collect()).collect();
    Ok(InputSeries { times, names, values })
}

/// Smooth random levels on `times` from `rest`: hold, step, hold, step back to rest, and so on.
fn levels(
    rng: &mut ChaCha8Rng,
    times: &[f64],
    rest: f64,
    lo: f64,
    hi: f64,
    there_and_back: bool,
) -> Vec<f64> {
    let duration = times.last().copied().unwrap_or(0.0);
    // (time, level) corners; between corners the level moves by a smoothstep over RAMP.
    const RAMP: f64 = 0.15;
    let mut corners = vec![(0.0, rest)];
    let mut t = rng.random_range(0.2..0.5);
    while t < duration {
        let level = if there_and_back {
            // Away from zero by at least a fifth of the span, either way.
            let s = if rng.random_bool(0.5) { hi } else { lo };
            s * rng.random_range(0.2..1.0)
        } else {
            rng.random_range(lo..hi)
        };
        let hold = rng.random_range(0.3..1.2);
        corners.push((t, level));
        t += hold;
        if there_and_back {
            corners.push((t, rest));
            t += rng.random_range(0.2..0.4);
            corners.push((t, (rest + (rest - level)).clamp(lo, hi)));
            t += hold;
        }
        corners.push((t, rest));
        t += rng.random_range(0.2..0.6);
    }
    let mut out = Vec::with_capacity(times.len());
    let mut j = 0;
    for &tv in times {
        while j + 1 < corners.len() && corners[j + 1].0 <= tv {
            j += 1;
        }
        let prev = if j == 0 { rest } else { corners[j - 1].1 };
        let (t0, target) = corners[j];
        out.push(prev + (target - prev) * smoothstep((tv - t0) / RAMP));
    }
    out
}

/// Smooth step from 0 to 1 over [0, 1] (zero slope at both ends).
fn smoothstep(s: f64) -> f64 {
    let s = s.clamp(0.0, 1.0);
    s * s * (3.0 - 2.0 * s)
}

/// An excitation of the speed-driven plant: moves between random positions of the stroke at
/// random speeds, rests, a sine through zero speed, slow creeping moves, and a load force that
/// steps between light, heavy (relief valve) and pulling (check valves) levels.
/// Returns (time, motor_speed, load_force) on a grid of `dt` over `duration`.
pub fn excitation(seed: u64, duration: f64, dt: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    // Rod speed per shaft speed of the reference plant, A_A / D_A (SPEC: pi/4 0.06^2, 13.03e-6/2pi).
    let k = (std::f64::consts::PI / 4.0 * 0.06f64.powi(2)) / (13.03e-6 / (2.0 * std::f64::consts::PI));
    let n = (duration / dt).round() as usize + 1;
    let time: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
    let mut v = vec![0.0; n];
    let mut x = 0.10;
    let mut t = 0.5;
    let mut phase = 0;
    while t < duration - 0.5 {
        match phase % 5 {
            // A stroke to a random position at a random speed.
            0 | 2 => {
                let target: f64 = rng.random_range(0.06..0.34);
                let speed: f64 = rng.random_range(0.02..0.12);
                let d = target - x;
                let len = (d.abs() / speed).max(0.3) + 0.2;
                for (i, tv) in time.iter().enumerate() {
                    if *tv >= t && *tv < t + len {
                        // Velocity profile: smooth up, cruise, smooth down; integral = d.
                        let s = (tv - t) / len;
                        let shape = smoothstep(s / 0.2) * smoothstep((1.0 - s) / 0.2);
                        v[i] = d / (0.8 * len) * shape;
                    }
                }
                x = target;
                t += len + rng.random_range(0.2..0.6);
            }
            // A sine through zero speed around the current position.
            1 => {
                let amp: f64 = rng.random_range(0.01..0.03);
                let f: f64 = rng.random_range(0.5..1.5);
                let len = 2.0 / f;
                for (i, tv) in time.iter().enumerate() {
                    if *tv >= t && *tv < t + len {
                        v[i] = amp
                            * 2.0
                            * std::f64::consts::PI
                            * f
                            * (2.0 * std::f64::consts::PI * f * (tv - t)).cos()
                            * smoothstep((tv - t) / 0.2)
                            * smoothstep((t + len - tv) / 0.2);
                    }
                }
                t += len + 0.3;
            }
            // Creeping: slow moves, where friction shows most.
            _ => {
                let speed: f64 = rng.random_range(0.002..0.01) * if x > 0.2 { -1.0 } else { 1.0 };
                let len = rng.random_range(0.8..1.5);
                for (i, tv) in time.iter().enumerate() {
                    if *tv >= t && *tv < t + len {
                        v[i] = speed * smoothstep((tv - t) / 0.1) * smoothstep((t + len - tv) / 0.1);
                    }
                }
                x += speed * (len - 0.1);
                t += len + rng.random_range(0.2..0.5);
            }
        }
        phase += 1;
    }
    let speed: Vec<f64> = v.iter().map(|vi| vi * k).collect();
    // Load: piecewise levels with smooth transitions.
    let mut load = vec![0.0; n];
    let mut level = 2000.0;
    let mut t_next = 0.0;
    let mut prev = level;
    let mut t_change = 0.0;
    for (i, tv) in time.iter().enumerate() {
        if *tv >= t_next {
            prev = level;
            t_change = *tv;
            level = match rng.random_range(0..6) {
                0 => rng.random_range(9000.0..10500.0), // heavy: the relief valve opens when extending
                1 => rng.random_range(-2500.0..-1000.0), // pulling
                _ => rng.random_range(500.0..5000.0),
            };
            t_next = tv + rng.random_range(0.8..2.5);
        }
        load[i] = prev + (level - prev) * smoothstep((tv - t_change) / 0.3);
    }
    // The plant starts at rest in equilibrium with the first load.
    (time, speed, load)
}

/// A synthetic measurement: the channels kept (with their noise) and the rows
/// (time, inputs..., channels...).
pub struct Measurement {
    pub channels: Vec<(String, f64)>,
    pub rows: Vec<Vec<f64>>,
}

/// Runs the FMU with `truth` and adds white noise to `channels` (name, sigma); with
/// `drop_constant`, a channel that does not move over the run (less than its sigma) is left out.
pub fn measure(
    fmu: &Fmu,
    truth: &Settings,
    inputs: &InputSeries,
    channels: &[(String, f64)],
    drop_constant: bool,
    seed: u64,
) -> Result<Measurement, String> {
    let vrs: Vec<u32> = channels
        .iter()
        .map(|(n, _)| match fmu.info.var(n) {
            Some(v) if v.causality == "output" && v.kind == VarKind::Real => Ok(v.vr),
            Some(v) => Err(format!("--measure {n}: is an {} (only Real outputs are measured)", v.causality)),
            None => Err(format!(
                "--measure {n}: the FMU has no output of that name (its default channels: {})",
                default_channels(&fmu.info).join(", ")
            )),
        })
        .collect::<Result<_, _>>()?;
    let out = fmu.run(truth, inputs, &vrs)?;
    let kept: Vec<usize> = (0..channels.len())
        .filter(|&c| {
            let (lo, hi) =
                out.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| (a.min(y[c]), b.max(y[c])));
            !drop_constant || hi - lo > channels[c].1
        })
        .collect();
    if kept.is_empty() {
        return Err(format!(
            "no channel moves over the run ({}): the excitation leaves the plant at rest",
            channels.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>().join(", ")
        ));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x9e37_79b9_7f4a_7c15);
    let rows = inputs
        .times
        .iter()
        .zip(&inputs.values)
        .zip(out)
        .map(|((t, u), y)| {
            let mut row = vec![*t];
            row.extend(u);
            for &c in &kept {
                let z: f64 = rng.sample(rand_distr::StandardNormal);
                row.push(y[c] + channels[c].1 * z);
            }
            row
        })
        .collect();
    Ok(Measurement { channels: kept.iter().map(|&c| channels[c].clone()).collect(), rows })
}

/// The user's own cycle from a table (`time` and the FMU's inputs by name, other columns
/// ignored): the inputs on its time grid; an input without a column is held at its start value
/// (returned, to be told). Errors name the file, line and column.
pub fn replay(
    file: &std::path::Path,
    table: &super::data::Table,
    info: &FmuInfo,
) -> Result<(InputSeries, Vec<String>), String> {
    let tcol = table
        .column("time")
        .ok_or_else(|| format!("{}:{}:0: no \"time\" column", file.display(), table.header_line))?;
    if table.rows.len() < 2 {
        return Err(format!("{}: fewer than two rows", file.display()));
    }
    let times: Vec<f64> = table.rows.iter().map(|r| r[tcol]).collect();
    for k in 1..times.len() {
        if times[k] <= times[k - 1] {
            return Err(format!(
                "{}:{}:{}: time does not increase",
                file.display(),
                table.row_lines[k],
                tcol + 1
            ));
        }
    }
    let mut held = Vec::new();
    let mut names = Vec::new();
    let mut cols: Vec<Result<usize, f64>> = Vec::new();
    for v in info.inputs() {
        names.push(v.name.clone());
        match table.column(&v.name) {
            Some(c) => cols.push(Ok(c)),
            None => {
                held.push(v.name.clone());
                cols.push(Err(v.start.unwrap_or(0.0)));
            }
        }
    }
    let values =
        table.rows.iter().map(|r| cols.iter().map(|c| c.map_or_else(|x| x, |c| r[c])).collect()).collect();
    Ok((InputSeries { times, names, values }, held))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn excitation_is_reproducible_and_stays_in_the_stroke() {
        let (t, w, f) = excitation(7, 12.0, 1e-3);
        let (_, w2, _) = excitation(7, 12.0, 1e-3);
        assert_eq!(w, w2);
        let k = (std::f64::consts::PI / 4.0 * 0.06f64.powi(2)) / (13.03e-6 / (2.0 * std::f64::consts::PI));
        let mut x = 0.10;
        for i in 1..t.len() {
            x += w[i - 1] / k * (t[i] - t[i - 1]);
            assert!((0.02..0.38).contains(&x), "x = {x} at {}", t[i]);
        }
        assert!(w.iter().any(|v| *v > 0.0) && w.iter().any(|v| *v < 0.0));
        assert!(f.iter().any(|v| *v > 9000.0) && f.iter().any(|v| *v < 0.0), "heavy and pulling loads");
    }
}
