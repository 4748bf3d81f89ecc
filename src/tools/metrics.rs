//! Error measures between a model run and a measurement: per channel, per operating regime, and
//! the time windows where the model fails most; and the sensor noise floor estimated from the data.

use serde::Serialize;

#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct ChannelStats {
    pub rmse: f64,
    /// RMSE over the measured range of the channel.
    pub nrmse: f64,
    pub max_error: f64,
    /// Mean of model minus measurement.
    pub bias: f64,
}

pub fn channel_stats(measured: &[f64], model: &[f64]) -> ChannelStats {
    let n = measured.len() as f64;
    let (mut ss, mut max, mut sum) = (0.0, 0.0f64, 0.0);
    for (m, y) in measured.iter().zip(model) {
        let e = y - m;
        ss += e * e;
        max = max.max(e.abs());
        sum += e;
    }
    let lo = measured.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = measured.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let rmse = (ss / n).sqrt();
    ChannelStats {
        rmse,
        nrmse: if hi > lo { rmse / (hi - lo) } else { f64::NAN },
        max_error: max,
        bias: sum / n,
    }
}

/// White sensor noise (one sigma) from the data alone: the robust spread (MAD) of second
/// differences, which remove the smooth signal; for white noise var(x[k+1] - 2x[k] + x[k-1]) = 6 sigma^2.
pub fn noise_sigma(x: &[f64]) -> f64 {
    if x.len() < 3 {
        return f64::NAN;
    }
    let mut d: Vec<f64> = x.windows(3).map(|w| w[2] - 2.0 * w[1] + w[0]).collect();
    let med = median(&mut d.clone());
    for v in d.iter_mut() {
        *v = (*v - med).abs();
    }
    1.4826 * median(&mut d) / 6f64.sqrt()
}

/// The sensor noise of a channel as the data show it: its standard deviation and, for coloured
/// or filtered noise, its correlation from one sample to the next as an AR(1) process.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NoiseModel {
    pub sigma: f64,
    /// AR(1) coefficient (0: white noise).
    pub phi: f64,
}

impl NoiseModel {
    /// Samples per independent one: (1 + phi) / (1 - phi).
    pub fn correlation_time(&self) -> f64 {
        (1.0 + self.phi) / (1.0 - self.phi)
    }
}

/// The noise of a smooth signal plus stationary noise, from the data alone. Second differences
/// at lag h, x[k+h] - 2x[k] + x[k-h], remove the smooth signal; their robust variance (MAD) is
/// sigma^2 (6 - 8 rho(h) + 2 rho(2h)) for noise of autocorrelation rho, plus what is left of the
/// signal, which grows as h^4. With rho(h) = phi^h (AR(1); white noise is phi = 0) the curve over
/// h = 1 .. 64 tells sigma and phi apart from the signal: the best fit over a grid of phi, each
/// with (sigma^2, the signal's h^4 weight) by non-negative least squares in relative error.
pub fn noise_model(x: &[f64]) -> NoiseModel {
    const LAGS: [usize; 12] = [1, 2, 3, 4, 6, 8, 11, 16, 23, 32, 45, 64];
    let lags: Vec<usize> = LAGS.iter().copied().filter(|&h| 8 * h < x.len()).collect();
    if lags.len() < 4 {
        return NoiseModel { sigma: noise_sigma(x), phi: 0.0 };
    }
    let v: Vec<f64> = lags
        .iter()
        .map(|&h| {
            let mut d: Vec<f64> = (h..x.len() - h).map(|k| x[k + h] - 2.0 * x[k] + x[k - h]).collect();
            let med = median(&mut d.clone());
            for e in d.iter_mut() {
                *e = (*e - med).abs();
            }
            (1.4826 * median(&mut d)).powi(2)
        })
        .collect();
    if v.iter().any(|x| x.is_nan() || *x <= 0.0) {
        return NoiseModel { sigma: noise_sigma(x), phi: 0.0 };
    }
    let mut best = (f64::INFINITY, NoiseModel { sigma: (v[0] / 6.0).sqrt(), phi: 0.0 });
    // phi = 0 and phi = exp(-lambda) for lambda from 1e-3 (correlation over ~2000 samples) to 5.
    let grid =
        std::iter::once(0.0).chain((0..240).map(|i| (-(10f64.powf(-3.0 + 3.7 * i as f64 / 239.0))).exp()));
    for phi in grid {
        let g: Vec<f64> =
            lags.iter().map(|&h| 6.0 - 8.0 * phi.powi(h as i32) + 2.0 * phi.powi(2 * h as i32)).collect();
        let q: Vec<f64> = lags.iter().map(|&h| (h as f64).powi(4)).collect();
        // Weighted least squares of a g + c q on v, weights 1 / v^2 (relative error), a, c >= 0.
        let (mut gg, mut gq, mut qq, mut gv, mut qv) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for k in 0..lags.len() {
            let w = 1.0 / (v[k] * v[k]);
            gg += w * g[k] * g[k];
            gq += w * g[k] * q[k];
            qq += w * q[k] * q[k];
            gv += w * g[k] * v[k];
            qv += w * q[k] * v[k];
        }
        let det = gg * qq - gq * gq;
        let (mut a, mut c) =
            if det > 0.0 { ((gv * qq - qv * gq) / det, (qv * gg - gv * gq) / det) } else { (-1.0, -1.0) };
        if c < 0.0 || a < 0.0 {
            c = 0.0;
            a = gv / gg;
        }
        if a <= 0.0 {
            continue;
        }
        let score: f64 = (0..lags.len()).map(|k| ((a * g[k] + c * q[k]) / v[k]).ln().powi(2)).sum();
        if score < best.0 {
            best = (score, NoiseModel { sigma: a.sqrt(), phi });
        }
    }
    // What is left of the signal (or of a misfit, in a residual) weighs most at the long lags:
    // sigma is taken again from the lags over which the noise itself still decorrelates (to
    // three correlation lengths, at least the first three), with the signal's term.
    let phi = best.1.phi;
    let reach = if phi > 0.0 { 3.0 / -phi.ln() } else { 0.0 };
    let near: Vec<usize> = (0..lags.len()).filter(|&k| k < 3 || lags[k] as f64 <= reach).collect();
    let (mut gg, mut gq, mut qq, mut gv, mut qv) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for &k in &near {
        let h = lags[k];
        let g = 6.0 - 8.0 * phi.powi(h as i32) + 2.0 * phi.powi(2 * h as i32);
        let q = (h as f64).powi(4);
        let w = 1.0 / (v[k] * v[k]);
        gg += w * g * g;
        gq += w * g * q;
        qq += w * q * q;
        gv += w * g * v[k];
        qv += w * q * v[k];
    }
    let det = gg * qq - gq * gq;
    let a = match det > 0.0 {
        true if (qv * gg - gv * gq) / det >= 0.0 => (gv * qq - qv * gq) / det,
        _ => gv / gg,
    };
    if a > 0.0 {
        best.1.sigma = a.sqrt();
    }
    best.1
}

pub fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Integrated autocorrelation time of a residual (1 for white noise), summed to the first
/// non-positive lag: N / tau samples carry independent information. The autocorrelation is
/// taken at every lag up to 16 and then at lags 6 % apart, integrated by the trapezoid rule
/// between them: the sum of every lag, at a small share of its cost for a long correlation.
pub fn correlation_time(r: &[f64]) -> f64 {
    let n = r.len();
    if n < 10 {
        return 1.0;
    }
    let mean = r.iter().sum::<f64>() / n as f64;
    let d: Vec<f64> = r.iter().map(|v| v - mean).collect();
    let var = d.iter().map(|v| v * v).sum::<f64>();
    if var == 0.0 {
        return 1.0;
    }
    let acf = |lag: usize| d[..n - lag].iter().zip(&d[lag..]).map(|(a, b)| a * b).sum::<f64>() / var;
    let max_lag = (n / 4).min(2000);
    let mut tau = 1.0;
    let (mut lag, mut c_prev) = (0usize, 1.0);
    while lag + 1 < max_lag {
        let next = if lag < 16 { lag + 1 } else { ((lag as f64 * 1.06).ceil() as usize).min(max_lag - 1) };
        let c = acf(next);
        if c <= 0.0 {
            break;
        }
        // The lags lag+1 ..= next, each counted twice (both sides of zero), linear in between.
        let span = (next - lag) as f64;
        tau += 2.0 * (span * c_prev + (c - c_prev) * (span + 1.0) / 2.0);
        lag = next;
        c_prev = c;
    }
    tau
}

/// A time window where the model fails most.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Window {
    pub start: f64,
    pub end: f64,
    /// Mean squared residual over the noise variance, averaged over channels.
    pub score: f64,
    /// The channel with the largest share of it.
    pub channel: String,
}

/// The `count` non-overlapping windows of length `width` (s) with the largest normalized residual.
pub fn worst_windows(
    time: &[f64],
    normalized: &[Vec<f64>],
    names: &[String],
    width: f64,
    count: usize,
) -> Vec<Window> {
    let n = time.len();
    if n < 2 {
        return Vec::new();
    }
    let dt = (time[n - 1] - time[0]) / (n - 1) as f64;
    let w = ((width / dt).round() as usize).clamp(1, n);
    // Prefix sums of squared normalized residuals, per channel.
    let prefix: Vec<Vec<f64>> = normalized
        .iter()
        .map(|r| {
            let mut p = vec![0.0; n + 1];
            for k in 0..n {
                p[k + 1] = p[k] + r[k] * r[k];
            }
            p
        })
        .collect();
    let score = |a: usize, c: usize| (prefix[c][a + w] - prefix[c][a]) / w as f64;
    let mut starts: Vec<(f64, usize)> = (0..=n - w)
        .step_by((w / 4).max(1))
        .map(|a| ((0..normalized.len()).map(|c| score(a, c)).sum::<f64>() / normalized.len() as f64, a))
        .collect();
    starts.sort_by(|x, y| y.0.total_cmp(&x.0));
    let mut chosen: Vec<(f64, usize)> = Vec::new();
    for (s, a) in starts {
        if chosen.len() == count {
            break;
        }
        if chosen.iter().all(|&(_, b)| a + w <= b || b + w <= a) {
            chosen.push((s, a));
        }
    }
    chosen
        .into_iter()
        .map(|(s, a)| {
            let c = (0..normalized.len()).max_by(|&x, &y| score(a, x).total_cmp(&score(a, y))).unwrap_or(0);
            Window { start: time[a], end: time[(a + w - 1).min(n - 1)], score: s, channel: names[c].clone() }
        })
        .collect()
}

/// Operating regimes, as masks over the samples.
pub struct Regime {
    pub name: &'static str,
    pub mask: Vec<bool>,
}

/// Signals the regimes are told from (model outputs where the measurement lacks them).
pub struct RegimeSignals<'a> {
    pub time: &'a [f64],
    pub v_rod: Option<&'a [f64]>,
    pub motor_speed: Option<&'a [f64]>,
    pub relief_flow: Option<Vec<f64>>,
    pub check_flow: Option<Vec<f64>>,
    pub max_pressure: Option<Vec<f64>>,
}

pub fn regimes(s: &RegimeSignals) -> Vec<Regime> {
    let n = s.time.len();
    let mut out = Vec::new();
    if let Some(v) = s.v_rod {
        let vmax = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let th = (0.02 * vmax).max(1e-4);
        out.push(Regime { name: "extending", mask: v.iter().map(|&x| x > th).collect() });
        out.push(Regime { name: "retracting", mask: v.iter().map(|&x| x < -th).collect() });
        out.push(Regime { name: "holding still", mask: v.iter().map(|&x| x.abs() <= th).collect() });
    }
    let reversal_of = |sig: &[f64]| {
        // Within 50 ms of a sign change.
        let mut mask = vec![false; n];
        let dt = if n > 1 { (s.time[n - 1] - s.time[0]) / (n - 1) as f64 } else { 1.0 };
        let half = (0.05 / dt).ceil() as usize;
        for k in 1..n {
            if sig[k - 1] * sig[k] < 0.0 {
                for m in mask.iter_mut().take((k + half).min(n)).skip(k.saturating_sub(half)) {
                    *m = true;
                }
            }
        }
        mask
    };
    if let Some(w) = s.motor_speed.or(s.v_rod) {
        out.push(Regime { name: "speed reversal", mask: reversal_of(w) });
    }
    let open = |q: &Vec<f64>| {
        let qmax = q.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        q.iter().map(|&x| qmax > 0.0 && x.abs() > 1e-3 * qmax).collect::<Vec<bool>>()
    };
    if let Some(q) = &s.relief_flow {
        out.push(Regime { name: "relief valve open", mask: open(q) });
    }
    if let Some(q) = &s.check_flow {
        out.push(Regime { name: "check valve open", mask: open(q) });
    }
    if let Some(p) = &s.max_pressure {
        let med = median(&mut p.clone());
        out.push(Regime { name: "low pressure", mask: p.iter().map(|&x| x <= med).collect() });
        out.push(Regime { name: "high pressure", mask: p.iter().map(|&x| x > med).collect() });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Deterministic pseudo-normal noise (sum of 12 uniforms from a linear congruential generator).
    fn noise(n: usize, sigma: f64) -> Vec<f64> {
        let mut s: u64 = 12345;
        (0..n)
            .map(|_| {
                let mut acc = 0.0;
                for _ in 0..12 {
                    s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                    acc += (s >> 11) as f64 / (1u64 << 53) as f64;
                }
                sigma * (acc - 6.0)
            })
            .collect()
    }

    #[test]
    fn noise_floor_of_a_smooth_signal_with_white_noise() {
        let e = noise(20000, 5e3);
        let x: Vec<f64> = (0..20000).map(|k| 1e6 * (k as f64 * 1e-3).sin() + e[k]).collect();
        let s = noise_sigma(&x);
        assert!((s / 5e3 - 1.0).abs() < 0.05, "{s}");
    }

    /// AR(1) noise of marginal sigma from the generator's white noise.
    fn ar1(n: usize, sigma: f64, phi: f64) -> Vec<f64> {
        let w = noise(n, sigma * (1.0 - phi * phi).sqrt());
        let mut e = vec![0.0; n];
        for k in 1..n {
            e[k] = phi * e[k - 1] + w[k];
        }
        e
    }

    #[test]
    fn the_noise_model_tells_white_from_coloured_noise_under_a_signal() {
        // A signal of the kind a plant gives: slow moves and a step smoothed over 50 ms.
        let signal = |k: usize| {
            let t = k as f64 * 1e-3;
            1e6 * (0.7 * t).sin() + 4e5 * (1.0 / (1.0 + (-(t - 10.0) / 0.01).exp()))
        };
        let white = noise(20000, 5e3);
        let x: Vec<f64> = (0..20000).map(|k| signal(k) + white[k]).collect();
        let m = noise_model(&x);
        assert!((m.sigma / 5e3 - 1.0).abs() < 0.05 && m.phi < 0.1, "{m:?}");
        for phi in [0.5, 0.8, 0.9] {
            let e = ar1(20000, 5e3, phi);
            let x: Vec<f64> = (0..20000).map(|k| signal(k) + e[k]).collect();
            let m = noise_model(&x);
            // Second differences alone see a fraction of it: sqrt((6 - 8 phi + 2 phi^2) / 6).
            assert!((m.sigma / 5e3 - 1.0).abs() < 0.1, "phi {phi}: {m:?}, lag-1 {}", noise_sigma(&x));
            assert!((m.phi - phi).abs() < 0.1, "phi {phi}: {m:?}");
        }
    }

    #[test]
    fn the_correlation_time_of_ar1_noise_is_its_own() {
        // AR(1): rho(k) = phi^k, tau = 1 + 2 sum phi^k = (1 + phi) / (1 - phi): 19 for 0.9, 199 for 0.99.
        for phi in [0.9, 0.99] {
            let tau = correlation_time(&ar1(200_000, 1.0, phi));
            let exact = (1.0 + phi) / (1.0 - phi);
            assert!((tau / exact - 1.0).abs() < 0.15, "phi {phi}: {tau} vs {exact}");
        }
    }

    #[test]
    fn white_noise_has_unit_correlation_time_and_a_sine_does_not() {
        assert!((correlation_time(&noise(20000, 1.0)) - 1.0).abs() < 0.2);
        let slow: Vec<f64> = (0..20000).map(|k| (k as f64 * 1e-3).sin()).collect();
        assert!(correlation_time(&slow) > 100.0);
    }

    #[test]
    fn stats_and_windows() {
        let m = [0.0, 1.0, 2.0, 3.0];
        let y = [0.0, 1.0, 2.0, 5.0];
        let s = channel_stats(&m, &y);
        assert_eq!(s.max_error, 2.0);
        assert_eq!(s.bias, 0.5);
        assert!((s.rmse - 1.0).abs() < 1e-12 && (s.nrmse - 1.0 / 3.0).abs() < 1e-12);
        let time: Vec<f64> = (0..1000).map(|k| k as f64 * 1e-3).collect();
        let mut r = vec![0.0; 1000];
        r[700..750].iter_mut().for_each(|v| *v = 3.0);
        let w = worst_windows(&time, &[r], &["p_A".into()], 0.1, 2);
        assert!(w[0].start <= 0.7 && w[0].end >= 0.749, "{w:?}");
        assert_eq!(w[0].channel, "p_A");
    }
}
