//! Multiple shooting: the model compared with a time series in short segments, each restarted
//! from the states that are measured there.
//!
//! Over a whole record, an error that the model integrates (a rod that sticks a little longer,
//! a relief valve that opens a little later) is carried to the end: a wrong parameter shifts
//! every later event, and the cost as a function of the parameters becomes a needle with ridges
//! beside it, where Levenberg-Marquardt stalls. Restarted every segment from the measured
//! states, the model carries no error further than a segment: the cost is smooth over a wide
//! basin, and its minimum is the same (the truth restarted from the truth's states reproduces
//! the measurement). A state is restarted through the FMU's parameter that sets its initial
//! value (`x0`, `p_R0`, `<node>.p0` ...), found by probing (`restart_map`); a state without one
//! (a speed) starts from the FMU's own initial value, and each segment's first `RUN_IN` seconds
//! are run but not scored, so that it settles.

use std::collections::BTreeMap;

use super::experiment::{Experiment, Kind, Series};
use super::fmu::InputSeries;
use super::fmu_info::VarKind;
use super::metrics::channel_stats;
use super::plausible::{kind_of, INITIAL};
use super::problem::{ChannelFit, FileSummary, Prediction, Problem, Summary};
use super::sensors::{Instrument, Param, Target};
use super::settings::{set, Settings};

/// The scored lengths of a segment tried in turn, s (the next when the first leaves more than
/// the fit's `STALLED`): short enough that an error integrated over it stays small, long enough
/// to hold a stick-slip cycle or a valve's opening and closing. Which suits a record depends on
/// how long its stick-slip phases last: of the two stick-slip tests, one is fitted to the noise
/// with 1 s and not with 0.5 s, the other the other way round.
pub const SEGMENTS: [f64; 2] = [1.0, 0.5];
/// The run-in of a segment, s: run, not scored, so that the states the FMU cannot restart from
/// the measurement (speeds, unmeasured pressures) settle from their initial values.
pub const RUN_IN: f64 = 0.1;
/// Half the window, in samples, of the local straight line through a measured state at a
/// restart: the noise of one sample would shift a whole segment.
pub const LEVEL_HALF_WINDOW: usize = 10;

/// A segment of a series, by measurement sample: the run starts at `start`, the samples
/// `scored..end` count in the cost.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Segment {
    pub start: usize,
    pub scored: usize,
    pub end: usize,
}

/// Segments over `n` samples: scored windows of `len` samples back to back from sample
/// `run_in` to the end, each run from `run_in` samples before it. A last window shorter than
/// half of `len` joins the one before. None fit when `n` holds fewer than two windows.
pub fn segments(n: usize, len: usize, run_in: usize) -> Vec<Segment> {
    let len = len.max(1);
    if n < run_in + 2 * len {
        return Vec::new();
    }
    let mut out = Vec::new();
    let mut scored = run_in;
    while scored < n {
        let end = (scored + len).min(n);
        out.push(Segment { start: scored - run_in, scored, end });
        scored = end;
    }
    if let [.., a, b] = out.as_slice() {
        if b.end - b.scored < len.div_ceil(2) {
            let joined = Segment { start: a.start, scored: a.scored, end: b.end };
            out.truncate(out.len() - 2);
            out.push(joined);
        }
    }
    out
}

/// The value and the slope at sample `k` of the straight line fitted (least squares) through the
/// samples `k - half ..= k + half` of `y` over `time` (cut at the ends): a measured state, and
/// its rate, with the noise averaged out.
pub fn level_at(time: &[f64], y: &[f64], k: usize, half: usize) -> (f64, f64) {
    let (a, b) = (k.saturating_sub(half), (k + half + 1).min(y.len()));
    let n = (b - a) as f64;
    let tm = time[a..b].iter().sum::<f64>() / n;
    let ym = y[a..b].iter().sum::<f64>() / n;
    let (mut stt, mut sty) = (0.0, 0.0);
    for (t, v) in time[a..b].iter().zip(&y[a..b]) {
        stt += (t - tm) * (t - tm);
        sty += (t - tm) * (v - ym);
    }
    let slope = if stt > 0.0 { sty / stt } else { 0.0 };
    (ym + slope * (time[k] - tm), slope)
}

/// One sigma of the level (at the window's middle) and of the slope of a straight line fitted
/// through samples at `time` with white noise `sigma`.
pub fn line_uncertainty(time: &[f64], sigma: f64) -> (f64, f64) {
    let n = time.len() as f64;
    let tm = time.iter().sum::<f64>() / n;
    let stt: f64 = time.iter().map(|t| (t - tm) * (t - tm)).sum();
    let slope = if stt > 0.0 { sigma / stt.sqrt() } else { f64::INFINITY };
    (sigma / n.sqrt(), slope)
}

/// The sub-series of `s` that a segment runs over: its communication grid from the last grid
/// time at or before the segment's start to the first at or after its last sample, and its
/// measurement times from the first scored sample.
pub fn sub_series(s: &Series, seg: Segment) -> Series {
    let g = &s.grid.times;
    let first = g.partition_point(|&t| t <= s.time[seg.start]).saturating_sub(1);
    let last = g.partition_point(|&t| t < s.time[seg.end - 1]).min(g.len() - 1);
    Series {
        time: s.time[seg.scored..seg.end].to_vec(),
        grid: InputSeries {
            times: g[first..=last].to_vec(),
            names: s.grid.names.clone(),
            values: s.grid.values[first..=last].to_vec(),
        },
    }
}

/// A state a segment restarts from: the FMU's parameter that sets its initial value, and the
/// measured channel it is read from (its value, or for a speed its slope: the rate of a measured
/// position).
#[derive(Clone, Debug, PartialEq)]
pub struct Restart {
    pub parameter: String,
    pub channel: String,
    pub slope: bool,
}

/// Which measured channel each initial-value parameter of the FMU restarts: a real parameter
/// of kind "initial state" (its description, `plausible::kind_of`) in the unit of a measured
/// channel that moves that channel's first sample one to one, or in the unit of its rate that
/// moves its first slope one to one (probed on the first time series: the model's outputs at
/// its start, with the parameter at the model's own start of the channel plus a thousandth of
/// the channel's span, a speed plus the channel's mean rate over the record). A channel moved
/// alike by several keeps the closest, then the one whose name it shares most of. Empty when
/// there is no time series or nothing to restart.
/// `v` clamped to the range the FMU declares for the parameter `name` (its min and max).
fn admissible(p: &Problem, name: &str, v: f64) -> f64 {
    p.info.var(name).map_or(v, |var| {
        let (lo, hi) = var.range();
        // Not `clamp`: it panics on a declared min above max.
        v.max(lo).min(hi)
    })
}

pub fn restart_map(p: &Problem) -> Result<Vec<Restart>, String> {
    let Some(e) = p.experiments.iter().find(|e| matches!(e.kind, Kind::Series(_))) else {
        return Ok(Vec::new());
    };
    let Kind::Series(series) = &e.kind else { unreachable!("found a series") };
    let n = series.time.len();
    if n < 2 {
        return Ok(Vec::new());
    }
    let duration = series.time[n - 1] - series.time[0];
    let dt = series.time[1] - series.time[0];
    let rate_unit = |u: &str| crate::meta::units::per_second(u).map(str::to_string);
    // (channel, slope?) pairs a parameter of this unit could restart.
    let targets = |unit: &str| -> Vec<(usize, bool)> {
        let mut t = Vec::new();
        for (c, ch) in e.channels.iter().enumerate() {
            if ch.unit == unit {
                t.push((c, false));
            } else if rate_unit(&ch.unit).as_deref() == Some(unit) {
                t.push((c, true));
            }
        }
        t
    };
    let span_of = |c: usize| {
        let (lo, hi) = super::problem::span(&e.channels[c].measured);
        hi - lo
    };
    // The pairs to probe: (parameter, channel, slope?, delta).
    let mut pairs: Vec<(String, usize, bool, f64)> = Vec::new();
    for v in &p.info.variables {
        if v.causality != "parameter" || v.kind != VarKind::Real || kind_of(v).name != INITIAL.name {
            continue;
        }
        for (c, slope) in targets(&v.unit) {
            let delta = if slope { span_of(c) / duration } else { 1e-3 * span_of(c) };
            if delta > 0.0 && delta.is_finite() {
                pairs.push((v.name.clone(), c, slope, delta));
            }
        }
    }
    if pairs.is_empty() {
        return Ok(Vec::new());
    }
    let probe = Experiment {
        kind: Kind::Series(sub_series(series, Segment { start: 0, scored: 0, end: 2 })),
        channels: e
            .channels
            .iter()
            .map(|c| super::experiment::Channel { measured: c.measured[..2].to_vec(), ..c.clone() })
            .collect(),
        ..e.clone()
    };
    let experiments = [probe];
    let pp = Problem::new(p.fmu_path, p.info, &experiments, p.base.clone(), p.workers);
    let base = pp.predict_raw_many(std::slice::from_ref(&p.base)).remove(0)?;
    let at = |y: &[Vec<f64>], c: usize, slope: bool| if slope { (y[c][1] - y[c][0]) / dt } else { y[c][0] };
    // Each pair's parameter set to the model's own start of its channel, plus delta: a
    // parameter that restarts the channel moves it by delta (one whose 0 means "none", such as
    // a restart pressure, needs a value near the state's).
    let jobs: Vec<Settings> =
        pairs.iter().map(|(name, c, slope, d)| set(&p.base, name, at(&base[0], *c, *slope) + d)).collect();
    let runs = pp.predict_raw_many(&jobs);
    // (parameter, channel, slope, |response - 1|, how many other channels it moves too)
    let mut found: Vec<(String, usize, bool, f64, usize)> = Vec::new();
    for ((name, c, slope, d), run) in pairs.iter().zip(runs) {
        let Ok(run) = run else { continue };
        let r = ((at(&run[0], *c, *slope) - at(&base[0], *c, *slope)) / d - 1.0).abs();
        // A value moves at once; a position follows a speed only as far as the first step.
        if r < if *slope { 0.2 } else { 0.05 } {
            let others = (0..e.channels.len())
                .filter(|&k| k != *c && (run[0][k][0] - base[0][k][0]).abs() > 1e-3 * span_of(k))
                .count();
            found.push((name.clone(), *c, *slope, r, others));
        }
    }
    // One parameter per state and one state per parameter, the closest first; among the exact
    // (within 1e-3) the one that moves fewest other channels (a node's own start pressure before a
    // parameter that sets several nodes), then the one whose name the channel's shares most of.
    let exact = |r: f64| if r < 1e-3 { 0.0 } else { r };
    found.sort_by(|a, b| {
        exact(a.3)
            .total_cmp(&exact(b.3))
            .then(a.4.cmp(&b.4))
            .then(shared_prefix(&b.0, &e.channels[b.1].name).cmp(&shared_prefix(&a.0, &e.channels[a.1].name)))
    });
    let mut map: Vec<Restart> = Vec::new();
    for (parameter, c, slope, _, _) in found {
        let channel = &e.channels[c].name;
        if map.iter().any(|m| m.parameter == parameter || (&m.channel == channel && m.slope == slope)) {
            continue;
        }
        map.push(Restart { parameter, channel: channel.clone(), slope });
    }
    Ok(map)
}

/// How many leading characters two names share.
fn shared_prefix(a: &str, b: &str) -> usize {
    a.chars().zip(b.chars()).take_while(|(x, y)| x == y).count()
}

/// A problem's time series cut into segments, each with the start values that restart it.
#[derive(Clone)]
pub struct Shooting {
    pub experiments: Vec<Experiment>,
    pub restarts: Vec<Settings>,
    /// The restarts moved by their own uncertainty (one sigma of the local line's level or
    /// slope): how far a segment's prediction depends on where exactly it restarts.
    pub restarts_moved: Vec<Settings>,
    /// The noise of each segment's channels: its file's.
    pub sigma: Vec<Vec<f64>>,
    /// Each segment's instrument: its file's.
    pub instruments: Vec<Instrument>,
    /// Each segment's file in the problem it was cut from.
    pub file_of: Vec<usize>,
    /// The restarts.
    pub map: Vec<Restart>,
    /// How many segments were cut, before those that cannot be compared were left out.
    pub cut: usize,
    /// The scored length of a segment, s.
    pub segment: f64,
}

impl Shooting {
    /// Cuts every time series of `p` into segments of `segment` s (scored) after a run-in of
    /// `run_in` s, restarted through `map` from the measured states (what the plant did, through
    /// the offset and gain of `instruments`, one per file). Steady points are left out.
    pub fn new(
        p: &Problem,
        instruments: &[Instrument],
        map: &[Restart],
        segment: f64,
        run_in: f64,
    ) -> Shooting {
        let mut sh = Shooting {
            experiments: Vec::new(),
            restarts: Vec::new(),
            restarts_moved: Vec::new(),
            sigma: Vec::new(),
            instruments: Vec::new(),
            file_of: Vec::new(),
            map: map.to_vec(),
            cut: 0,
            segment,
        };
        for (f, e) in p.experiments.iter().enumerate() {
            let Kind::Series(s) = &e.kind else { continue };
            let n = s.time.len();
            let dt = (s.time[n - 1] - s.time[0]) / (n - 1) as f64;
            let samples = |secs: f64| (secs / dt).round() as usize;
            for seg in segments(n, samples(segment), samples(run_in)) {
                let mut restart = Settings::new();
                let mut moved = Settings::new();
                for r in map {
                    let Some(c) = e.channels.iter().position(|c| c.name == r.channel) else { continue };
                    let (level, slope) =
                        level_at(&s.time, &e.channels[c].measured, seg.start, LEVEL_HALF_WINDOW);
                    // What the plant did, through the instrument as it stands.
                    let ins = &instruments[f];
                    let offset = ins.get(&Target::Channel(r.channel.clone(), Param::Offset));
                    let gain = ins.get(&Target::Channel(r.channel.clone(), Param::Gain));
                    // Within the parameter's range: noise may put a measured rod at its end stop
                    // slightly past it (x0 < 0), which the FMU refuses.
                    let v = admissible(
                        p,
                        &r.parameter,
                        if r.slope { slope / gain } else { (level - offset) / gain },
                    );
                    restart.push((r.parameter.clone(), v));
                    let (a, b) = (
                        seg.start.saturating_sub(LEVEL_HALF_WINDOW),
                        (seg.start + LEVEL_HALF_WINDOW + 1).min(n),
                    );
                    let (sd_level, sd_slope) = line_uncertainty(&s.time[a..b], p.sigma[f][c]);
                    let sd = if r.slope { sd_slope } else { sd_level };
                    // Moved inwards where the restart sits at a bound.
                    let up = v + sd / gain.abs();
                    let m = if admissible(p, &r.parameter, up) == up { up } else { v - sd / gain.abs() };
                    moved.push((r.parameter.clone(), admissible(p, &r.parameter, m)));
                }
                let channels = e
                    .channels
                    .iter()
                    .map(|c| super::experiment::Channel {
                        measured: c.measured[seg.scored..seg.end].to_vec(),
                        ..c.clone()
                    })
                    .collect();
                sh.experiments.push(Experiment {
                    kind: Kind::Series(sub_series(s, seg)),
                    channels,
                    plausible: Vec::new(),
                    ..e.clone()
                });
                sh.restarts.push(restart);
                sh.restarts_moved.push(moved);
                sh.sigma.push(p.sigma[f].clone());
                sh.instruments.push(instruments[f].clone());
                sh.file_of.push(f);
            }
        }
        sh.cut = sh.experiments.len();
        sh
    }

    /// Which segments' predictions under `settings` move by less than the noise when their
    /// restarts move by their own uncertainty (the mean squared change over the noise variance
    /// below 1 in every channel): the segments that can be compared with the data.
    /// A segment that restarts into an oscillation (stick-slip) or onto the edge of a valve's
    /// opening is not: the noise of its restart decides its phase.
    pub fn comparable(&self, sp: &Problem, settings: &Settings) -> Result<Vec<bool>, String> {
        let mut moved = Problem::new(sp.fmu_path, sp.info, &self.experiments, sp.base.clone(), sp.workers);
        moved.restarts = self.restarts_moved.clone();
        let a = sp.predict_raw_many(std::slice::from_ref(settings)).remove(0)?;
        let b = moved.predict_raw_many(std::slice::from_ref(settings)).remove(0)?;
        Ok(a.iter()
            .zip(&b)
            .zip(&self.sigma)
            .map(|((fa, fb), sig)| {
                let per: Vec<f64> = fa
                    .iter()
                    .zip(fb)
                    .zip(sig)
                    .map(|((ya, yb), s)| {
                        ya.iter().zip(yb).map(|(x, y)| ((x - y) / s).powi(2)).sum::<f64>() / ya.len() as f64
                    })
                    .collect();
                per.iter().cloned().fold(0.0, f64::max) < 1.0
            })
            .collect())
    }

    /// Only the segments `keep` says.
    pub fn retain(&mut self, keep: &[bool]) {
        fn filter<T>(v: &mut Vec<T>, keep: &[bool]) {
            let mut flags = keep.iter();
            v.retain(|_| *flags.next().expect("one flag per segment"));
        }
        filter(&mut self.experiments, keep);
        filter(&mut self.restarts, keep);
        filter(&mut self.restarts_moved, keep);
        filter(&mut self.sigma, keep);
        filter(&mut self.instruments, keep);
        filter(&mut self.file_of, keep);
    }

    /// The scored time windows of the segments, s.
    pub fn windows(&self) -> Vec<(f64, f64)> {
        self.experiments
            .iter()
            .filter_map(|e| match &e.kind {
                Kind::Series(s) => Some((s.time[0], s.time[s.time.len() - 1])),
                Kind::Steady(_) => None,
            })
            .collect()
    }

    /// The errors of the segmented prediction `pred` (of `sp`, this problem) per channel of the
    /// files of `p`, as `Problem::summary` gives them for whole files: the compared segments'
    /// samples of a channel pooled.
    pub fn summary(&self, p: &Problem, sp: &Problem, pred: &Prediction) -> Summary {
        let names = p.series_names();
        let mut channels = BTreeMap::new();
        let mut files = Vec::new();
        let mut total = 0.0;
        let mut series = 0usize;
        for (f, e) in p.experiments.iter().enumerate() {
            let segs: Vec<usize> = (0..self.experiments.len()).filter(|&k| self.file_of[k] == f).collect();
            if segs.is_empty() {
                continue;
            }
            let mut own = BTreeMap::new();
            let mut cost = 0.0;
            for (c, ch) in e.channels.iter().enumerate() {
                let measured: Vec<f64> =
                    segs.iter().flat_map(|&k| self.experiments[k].channels[c].measured.clone()).collect();
                let predicted: Vec<f64> = segs.iter().flat_map(|&k| pred[k][c].clone()).collect();
                let st = channel_stats(&measured, &predicted);
                let fit = ChannelFit {
                    unit: ch.unit.clone(),
                    rmse: st.rmse,
                    nrmse: st.nrmse,
                    max_error: st.max_error,
                    bias: st.bias,
                };
                let share = (st.rmse / sp.sigma[segs[0]][c]).powi(2);
                cost += share / e.channels.len() as f64;
                total += share;
                series += 1;
                own.insert(ch.name.clone(), fit.clone());
                channels.insert(names[f][c].clone(), fit);
            }
            files.push(FileSummary { file: e.file.display().to_string(), cost, channels: own });
        }
        Summary { cost: total / series.max(1) as f64, channels, files }
    }

    /// The least-squares problem over the segments, with the model as `p` states it.
    pub fn problem<'b>(&'b self, p: &Problem<'b>) -> Problem<'b> {
        let mut sp = Problem::new(p.fmu_path, p.info, &self.experiments, p.base.clone(), p.workers);
        sp.sigma = self.sigma.clone();
        sp.instruments = self.instruments.clone();
        sp.restarts = self.restarts.clone();
        sp
    }
}

/// The segments of `segment` s of `p`'s time series that multiple shooting compares under
/// `settings`: every segment whose restart is good enough (`Shooting::comparable`), restarted
/// through `map` (`restart_map`) from the measured states as `instruments` (one per file)
/// record them. None when nothing can be restarted, or fewer than two segments are left.
pub fn prepare(
    p: &Problem,
    map: &[Restart],
    instruments: &[Instrument],
    settings: &Settings,
    segment: f64,
) -> Result<Option<Shooting>, String> {
    if map.is_empty() {
        return Ok(None);
    }
    let mut sh = Shooting::new(p, instruments, map, segment, RUN_IN);
    if sh.experiments.len() < 2 {
        return Ok(None);
    }
    let keep = sh.comparable(&sh.problem(p), settings)?;
    sh.retain(&keep);
    Ok((sh.experiments.len() >= 2).then_some(sh))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segments_cover_every_sample_after_the_first_run_in_once() {
        let s = segments(1000, 300, 50);
        assert_eq!(
            s,
            [
                Segment { start: 0, scored: 50, end: 350 },
                Segment { start: 300, scored: 350, end: 650 },
                Segment { start: 600, scored: 650, end: 1000 },
            ]
        );
        // A remainder of 100 samples (less than half a window) joins the window before.
        let s = segments(1050, 300, 50);
        assert_eq!(s.last(), Some(&Segment { start: 600, scored: 650, end: 1050 }));
        assert_eq!(s.len(), 3);
        // A remainder of 200 samples is a segment of its own.
        let s = segments(1150, 300, 50);
        assert_eq!(s.last(), Some(&Segment { start: 900, scored: 950, end: 1150 }));
        for w in s.windows(2) {
            assert_eq!(w[0].end, w[1].scored);
            assert_eq!(w[1].scored - w[1].start, 50);
        }
    }

    #[test]
    fn too_short_a_record_has_no_segments() {
        assert!(segments(640, 300, 50).is_empty());
        assert_eq!(segments(650, 300, 50).len(), 2);
        assert_eq!(segments(10, 0, 0).len(), 10);
    }

    #[test]
    fn the_level_at_a_sample_is_the_local_line_through_it() {
        let t: Vec<f64> = (0..100).map(|k| k as f64 * 1e-3).collect();
        // A line is reproduced exactly, at the ends too.
        let y: Vec<f64> = t.iter().map(|t| 2.0 + 3.0 * t).collect();
        for k in [0, 5, 50, 99] {
            let (level, slope) = level_at(&t, &y, k, 10);
            assert!((level - y[k]).abs() < 1e-12 && (slope - 3.0).abs() < 1e-9);
        }
        // An alternating +/- 1 (the worst noise) averages out to within 1 / (window) of the line.
        let z: Vec<f64> =
            y.iter().enumerate().map(|(k, v)| v + if k % 2 == 0 { 1.0 } else { -1.0 }).collect();
        assert!((level_at(&t, &z, 50, 10).0 - y[50]).abs() <= 1.0 / 21.0 + 1e-12);
    }

    #[test]
    fn a_sub_series_runs_from_the_start_and_is_scored_from_the_run_in() {
        let time: Vec<f64> = (0..20).map(|k| k as f64 * 0.01).collect();
        // A coarser grid (every 0.02 s) than the measurement: the segment's grid covers it.
        let times: Vec<f64> = (0..10).map(|k| k as f64 * 0.02).collect();
        let values = times.iter().map(|t| vec![*t]).collect();
        let s = Series { time, grid: InputSeries { times, names: vec!["u".into()], values } };
        let sub = sub_series(&s, Segment { start: 5, scored: 8, end: 15 });
        assert_eq!(sub.time.first(), Some(&0.08));
        assert_eq!(sub.time.len(), 7);
        assert_eq!(sub.grid.times.first(), Some(&0.04));
        assert!(*sub.grid.times.last().unwrap() >= 0.14);
        assert_eq!(sub.grid.values[0], vec![0.04]);
    }
}
