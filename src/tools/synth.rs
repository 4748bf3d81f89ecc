//! Synthetic measurements: the FMU with a chosen truth (effects on, parameters changed), driven by
//! an excitation of its own (not SPEC's base cycle), plus white sensor noise with fixed seeds.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::fmu::{Fmu, InputSeries};
use super::settings::Settings;

/// Sensor noise of SPEC's measurement (one sigma): x_rod 2e-5 m, pressures 5e3 Pa, torque 0.01 N m.
pub const SENSOR_NOISE: &[(&str, f64)] =
    &[("x_rod", 2e-5), ("p_A", 5e3), ("p_B", 5e3), ("p_R", 5e3), ("motor_torque", 0.01)];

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

/// Runs the FMU with `truth` and adds white noise to `channels`; returns rows of
/// (time, inputs..., channels...).
pub fn measure(
    fmu: &Fmu,
    truth: &Settings,
    inputs: &InputSeries,
    channels: &[(&str, f64)],
    seed: u64,
) -> Result<Vec<Vec<f64>>, String> {
    let vrs: Vec<u32> = channels
        .iter()
        .map(|(n, _)| fmu.info.var(n).map(|v| v.vr).ok_or_else(|| format!("the FMU has no output {n}")))
        .collect::<Result<_, _>>()?;
    let out = fmu.run(truth, inputs, &vrs)?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x9e37_79b9_7f4a_7c15);
    Ok(inputs
        .times
        .iter()
        .zip(&inputs.values)
        .zip(out)
        .map(|((t, u), y)| {
            let mut row = vec![*t];
            row.extend(u);
            for ((_, sigma), v) in channels.iter().zip(y) {
                let z: f64 = rng.sample(rand_distr::StandardNormal);
                row.push(v + sigma * z);
            }
            row
        })
        .collect())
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
