//! The measurement model: what the instruments do to the plant's outputs before they are
//! recorded. Per measured channel an offset, a gain and a first-order lag (its time constant), and
//! per measurement file one acquisition delay for every channel:
//!
//!   recorded(t) = offset + gain * lag_tau(plant(t - delay))
//!
//! It acts on the model's outputs at the measurement times, never on the FMU, so fitting it needs
//! no FMU run. The names are `sensor.<CH>.offset`, `sensor.<CH>.gain`, `sensor.<CH>.tau` and
//! `sensor.delay`; with several files, `@N` (1-based, in the order of `--data`) names one file's.

use std::collections::BTreeMap;

use super::signal::interpolate;

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Param {
    Offset,
    Gain,
    Tau,
}

impl Param {
    pub const ALL: [Param; 3] = [Param::Offset, Param::Gain, Param::Tau];

    pub fn word(self) -> &'static str {
        match self {
            Param::Offset => "offset",
            Param::Gain => "gain",
            Param::Tau => "tau",
        }
    }

    /// The value of an ideal instrument.
    pub fn ideal(self) -> f64 {
        match self {
            Param::Gain => 1.0,
            Param::Offset | Param::Tau => 0.0,
        }
    }
}

/// What a sensor parameter acts on.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Target {
    Channel(String, Param),
    Delay,
}

/// A sensor parameter of one file (`file` Some, 0-based) or of every file (None).
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct SensorName {
    pub target: Target,
    pub file: Option<usize>,
}

/// Longest lag or delay a fit may give, s: beyond it the channel is not a measurement of the plant.
pub const MAX_TIME: f64 = 0.5;

impl SensorName {
    /// `sensor.<CH>.<offset|gain|tau>` or `sensor.delay`, optionally `@N` for file N (1-based).
    pub fn parse(name: &str) -> Result<SensorName, String> {
        let rest = name
            .strip_prefix("sensor.")
            .ok_or_else(|| format!("{name}: a sensor name starts with \"sensor.\""))?;
        let (rest, file) = match rest.rsplit_once('@') {
            Some((r, n)) => match n.parse::<usize>() {
                Ok(k) if k >= 1 => (r, Some(k - 1)),
                _ => return Err(format!("{name}: \"@{n}\" is not a file number (1, 2, ...)")),
            },
            None => (rest, None),
        };
        if rest == "delay" {
            return Ok(SensorName { target: Target::Delay, file });
        }
        let (channel, word) = rest.rsplit_once('.').ok_or_else(|| {
            format!("{name}: expected sensor.<CHANNEL>.offset, .gain or .tau, or sensor.delay")
        })?;
        let param = Param::ALL
            .into_iter()
            .find(|p| p.word() == word)
            .ok_or_else(|| format!("{name}: \"{word}\" is not offset, gain or tau"))?;
        if channel.is_empty() {
            return Err(format!("{name}: no channel"));
        }
        Ok(SensorName { target: Target::Channel(channel.to_string(), param), file })
    }

    /// The name without a file.
    pub fn base(&self) -> String {
        match &self.target {
            Target::Channel(c, p) => format!("sensor.{c}.{}", p.word()),
            Target::Delay => "sensor.delay".into(),
        }
    }

    pub fn display(&self) -> String {
        match self.file {
            Some(k) => format!("{}@{}", self.base(), k + 1),
            None => self.base(),
        }
    }

    pub fn ideal(&self) -> f64 {
        match &self.target {
            Target::Channel(_, p) => p.ideal(),
            Target::Delay => 0.0,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChannelSensor {
    pub offset: f64,
    pub gain: f64,
    /// Time constant of the first-order lag, s (0: none).
    pub tau: f64,
}

impl Default for ChannelSensor {
    fn default() -> Self {
        ChannelSensor { offset: 0.0, gain: 1.0, tau: 0.0 }
    }
}

/// The instrument of one measurement file.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Instrument {
    /// Acquisition delay of every channel, s.
    pub delay: f64,
    pub channels: BTreeMap<String, ChannelSensor>,
}

impl Instrument {
    pub fn get(&self, t: &Target) -> f64 {
        match t {
            Target::Delay => self.delay,
            Target::Channel(c, p) => {
                let s = self.channels.get(c).copied().unwrap_or_default();
                match p {
                    Param::Offset => s.offset,
                    Param::Gain => s.gain,
                    Param::Tau => s.tau,
                }
            }
        }
    }

    pub fn set(&mut self, t: &Target, v: f64) {
        match t {
            Target::Delay => self.delay = v,
            Target::Channel(c, p) => {
                let s = self.channels.entry(c.clone()).or_default();
                match p {
                    Param::Offset => s.offset = v,
                    Param::Gain => s.gain = v,
                    Param::Tau => s.tau = v,
                }
            }
        }
    }

    /// Every parameter that differs from an ideal instrument's, by target.
    pub fn non_ideal(&self) -> Vec<(Target, f64)> {
        let mut out = Vec::new();
        for c in self.channels.keys() {
            for p in Param::ALL {
                let t = Target::Channel(c.clone(), p);
                let v = self.get(&t);
                if v != p.ideal() {
                    out.push((t, v));
                }
            }
        }
        if self.delay != 0.0 {
            out.push((Target::Delay, self.delay));
        }
        out
    }

    /// What this instrument records of the plant's outputs `raw` (per channel `names`, at the
    /// measurement times `time`; None for steady points, where lag and delay have no say).
    pub fn apply(&self, time: Option<&[f64]>, names: &[String], raw: &[Vec<f64>]) -> Vec<Vec<f64>> {
        names
            .iter()
            .zip(raw)
            .map(|(name, y)| {
                let s = self.channels.get(name).copied().unwrap_or_default();
                let mut y = match time {
                    Some(t) if self.delay != 0.0 => delayed(t, y, self.delay),
                    _ => y.clone(),
                };
                if let (Some(t), true) = (time, s.tau > 0.0) {
                    y = lagged(t, &y, s.tau);
                }
                if s.gain != 1.0 || s.offset != 0.0 {
                    for v in y.iter_mut() {
                        *v = s.offset + s.gain * *v;
                    }
                }
                y
            })
            .collect()
    }
}

/// y(t - delay) at every t, linear between samples, held at the first sample before the record.
pub fn delayed(time: &[f64], y: &[f64], delay: f64) -> Vec<f64> {
    time.iter().map(|&t| interpolate(time, y, t - delay)).collect()
}

/// A first-order lag dz/dt = (y - z) / tau of y, linear between samples (its exact solution for
/// such an input), starting settled at the first sample.
pub fn lagged(time: &[f64], y: &[f64], tau: f64) -> Vec<f64> {
    let mut z = Vec::with_capacity(y.len());
    let Some(&first) = y.first() else { return z };
    z.push(first);
    for k in 1..y.len() {
        let dt = time[k] - time[k - 1];
        let a = (-dt / tau).exp();
        // For u linear from y0 to y1 over dt: z1 = a z0 + y1 - a y0 - (y1 - y0) (tau / dt) (1 - a).
        let (y0, y1) = (y[k - 1], y[k]);
        let prev = z[k - 1];
        z.push(a * prev + y1 - a * y0 - (y1 - y0) * (tau / dt) * (1.0 - a));
    }
    z
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse_and_print_back() {
        for n in ["sensor.p_A.offset", "sensor.A.p.tau@2", "sensor.delay", "sensor.delay@3"] {
            assert_eq!(SensorName::parse(n).unwrap().display(), n);
        }
        let s = SensorName::parse("sensor.A.p.gain@2").unwrap();
        assert_eq!((s.target, s.file), (Target::Channel("A.p".into(), Param::Gain), Some(1)));
        for bad in ["p_A.offset", "sensor.p_A.bias", "sensor.p_A", "sensor.p_A.gain@0", "sensor.delay@x"] {
            assert!(SensorName::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn a_lag_follows_a_ramp_tau_late_and_a_step_by_its_exponential() {
        // A ramp of slope 1 through a first-order lag settles to a lag of exactly tau behind it.
        let t: Vec<f64> = (0..3000).map(|k| k as f64 * 1e-3).collect();
        let ramp: Vec<f64> = t.to_vec();
        let z = lagged(&t, &ramp, 0.05);
        assert!((ramp[2999] - z[2999] - 0.05).abs() < 1e-9, "{}", ramp[2999] - z[2999]);
        // A step at t = 1 s (linear over one sample): 1 - e^(-t / tau) a tau later, to 1e-2.
        let step: Vec<f64> = t.iter().map(|&x| if x >= 1.0 { 1.0 } else { 0.0 }).collect();
        let z = lagged(&t, &step, 0.02);
        assert!((z[1020] - (1.0 - (-1.0f64).exp())).abs() < 2e-2, "{}", z[1020]);
    }

    #[test]
    fn an_instrument_delays_lags_scales_and_shifts() {
        let t: Vec<f64> = (0..100).map(|k| k as f64 * 1e-3).collect();
        let y: Vec<f64> = t.iter().map(|&x| 2.0 * x).collect();
        let mut ins = Instrument::default();
        ins.set(&Target::Delay, 3e-3);
        ins.set(&Target::Channel("a".into(), Param::Offset), 5.0);
        ins.set(&Target::Channel("a".into(), Param::Gain), 1.5);
        let out = ins.apply(Some(&t), &["a".into(), "b".into()], &[y.clone(), y.clone()]);
        // 3 samples late, then 5 + 1.5 y.
        assert!((out[0][50] - (5.0 + 1.5 * y[47])).abs() < 1e-12);
        assert!((out[1][50] - y[47]).abs() < 1e-12 && out[1][1] == y[0]);
        assert_eq!(ins.non_ideal().len(), 3);
        // Steady points: only the offset and gain act.
        let out = ins.apply(None, &["a".into()], &[vec![1.0]]);
        assert_eq!(out[0], [6.5]);
    }
}
