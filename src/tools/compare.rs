//! `eha compare`: how far the model is from the measurement, per channel; for a time series per
//! operating regime and where in time it fails most, for steady-state points point by point.

use std::collections::BTreeMap;

use serde::Serialize;

use super::experiment::{Experiment, Kind, Series, Steady};
use super::fmu::Fmu;
use super::metrics::{regimes, worst_windows, RegimeSignals, Window};
use super::problem::{Channels, Prediction, Problem, Summary};
use super::sensors::Instrument;
use super::settings::Settings;

#[derive(Clone, Debug, Serialize)]
pub struct RegimeError {
    /// Share of the samples in this regime.
    pub fraction: f64,
    /// RMSE per channel within the regime, in the channel's unit.
    pub channels: BTreeMap<String, f64>,
    /// Mean squared residual over the noise variance within the regime (1 = noise only).
    pub cost: f64,
}

/// One steady-state point: its line, the values the row sets, and per channel the measured and
/// simulated values and their difference (simulated - measured).
#[derive(Clone, Debug, Serialize)]
pub struct PointError {
    pub line: usize,
    pub inputs: BTreeMap<String, f64>,
    pub measured: BTreeMap<String, f64>,
    pub simulated: BTreeMap<String, f64>,
    pub error: BTreeMap<String, f64>,
}

/// What the comparison adds to the per-channel errors: regimes and windows are time-series notions.
#[derive(Clone, Debug, Serialize)]
#[serde(untagged)]
pub enum Detail {
    Series { regimes: BTreeMap<String, RegimeError>, worst_windows: Vec<Window> },
    Steady { points: Vec<PointError> },
}

/// One file's comparison, for several files.
#[derive(Clone, Debug, Serialize)]
pub struct FileComparison {
    pub file: String,
    pub cost: f64,
    pub channels: BTreeMap<String, super::problem::ChannelFit>,
    #[serde(flatten)]
    pub detail: Detail,
}

#[derive(Clone, Debug, Serialize)]
pub struct Comparison {
    #[serde(flatten)]
    pub summary: Summary,
    pub noise: BTreeMap<String, f64>,
    pub noise_basis: BTreeMap<String, String>,
    /// The regimes and windows (or the points) of the one file.
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub detail: Option<Detail>,
    /// With several files: each file's errors and detail.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub per_file: Vec<FileComparison>,
    /// The SI unit of every channel, noise and set value named above.
    pub units: BTreeMap<String, String>,
    /// Per file, what the report shows.
    #[serde(skip)]
    pub details: Vec<Detail>,
    #[serde(skip)]
    pub prediction: Prediction,
}

/// Extra model signals to tell the regimes apart, when the FMU has them.
const REGIME_SIGNALS: &[&str] =
    &["v_rod", "relief_valve_A.q", "relief_valve_B.q", "check_valve_A.q", "check_valve_B.q", "p_A", "p_B"];

/// The model under `settings`, seen through `instruments`, against every file.
pub fn compare(
    problem: &Problem,
    settings: &Settings,
    instruments: &[Instrument],
) -> Result<Comparison, String> {
    let mut prediction = Prediction::new();
    let mut details = Vec::new();
    for (f, exp) in problem.experiments.iter().enumerate() {
        let (channels, detail) = match &exp.kind {
            Kind::Series(series) => compare_series(problem, f, series, settings, instruments)?,
            Kind::Steady(steady) => {
                let raw = problem.predict_raw_many(std::slice::from_ref(settings)).remove(0)?;
                let channels = problem.recorded_by(&raw, instruments).swap_remove(f);
                let points = point_errors(exp, steady, &channels);
                (channels, Detail::Steady { points })
            }
        };
        prediction.push(channels);
        details.push(detail);
    }
    let summary = problem.summary(&prediction);
    let several = problem.experiments.len() > 1;
    let per_file = if several {
        summary
            .files
            .iter()
            .zip(&details)
            .map(|(s, d)| FileComparison {
                file: s.file.clone(),
                cost: s.cost,
                channels: s.channels.clone(),
                detail: d.clone(),
            })
            .collect()
    } else {
        Vec::new()
    };
    let mut units = BTreeMap::new();
    for name in summary.channels.keys().chain(details.iter().flat_map(|d| match d {
        Detail::Steady { points } => points.iter().flat_map(|p| p.inputs.keys()).collect::<Vec<_>>(),
        _ => Vec::new(),
    })) {
        units.entry(name.clone()).or_insert_with(|| problem.unit_of(name));
    }
    Ok(Comparison {
        summary,
        units,
        noise: problem.noise(),
        noise_basis: problem.noise_basis(),
        detail: if several { None } else { details.first().cloned() },
        per_file,
        details,
        prediction,
    })
}

fn point_errors(exp: &Experiment, steady: &Steady, prediction: &Channels) -> Vec<PointError> {
    let channels = &exp.channels;
    steady
        .points
        .iter()
        .enumerate()
        .map(|(k, p)| {
            let per = |f: &dyn Fn(usize) -> f64| {
                channels.iter().enumerate().map(|(c, ch)| (ch.name.clone(), f(c))).collect()
            };
            PointError {
                line: p.line,
                inputs: steady
                    .inputs
                    .iter()
                    .cloned()
                    .zip(p.inputs.iter().copied())
                    .chain(p.parameters.iter().cloned())
                    .collect(),
                measured: per(&|c| channels[c].measured[k]),
                simulated: per(&|c| prediction[c][k]),
                error: per(&|c| prediction[c][k] - channels[c].measured[k]),
            }
        })
        .collect()
}

fn compare_series(
    problem: &Problem,
    file: usize,
    series: &Series,
    settings: &Settings,
    instruments: &[Instrument],
) -> Result<(Channels, Detail), String> {
    let exp = &problem.experiments[file];
    let info = problem.info;
    let extra: Vec<(&str, u32)> = REGIME_SIGNALS
        .iter()
        .filter_map(|n| info.var(n).filter(|v| v.causality == "output").map(|v| (*n, v.vr)))
        .collect();
    let mut vrs = exp.output_vrs();
    vrs.extend(extra.iter().map(|(_, vr)| *vr));
    let fmu = Fmu::load(problem.fmu_path)?;
    let mut columns = series.at_measurement_times(&fmu.run(settings, &series.grid, &vrs)?);
    // The measured channels come first in each row; the regime signals follow.
    let extras = columns.split_off(exp.channels.len());
    let names: Vec<String> = exp.channels.iter().map(|c| c.name.clone()).collect();
    let prediction: Channels = instruments[file].apply(Some(&series.time), &names, &columns);
    let named = |n: &str| extra.iter().position(|(e, _)| *e == n).map(|k| extras[k].clone());
    let sum = |a: Option<Vec<f64>>, b: Option<Vec<f64>>| match (a, b) {
        (Some(a), Some(b)) => Some(a.iter().zip(&b).map(|(x, y)| x.abs() + y.abs()).collect()),
        (a, b) => a.or(b),
    };
    let v_rod = named("v_rod");
    let speed = series.input_at_measurement_times("motor_speed");
    let max_pressure = match (named("p_A"), named("p_B")) {
        (Some(a), Some(b)) => Some(a.iter().zip(&b).map(|(x, y)| x.max(*y)).collect()),
        _ => None,
    };
    let signals = RegimeSignals {
        time: &series.time,
        v_rod: v_rod.as_deref(),
        motor_speed: speed.as_deref(),
        relief_flow: sum(named("relief_valve_A.q"), named("relief_valve_B.q")),
        check_flow: sum(named("check_valve_A.q"), named("check_valve_B.q")),
        max_pressure,
    };
    let normalized: Vec<Vec<f64>> = exp
        .channels
        .iter()
        .zip(&prediction)
        .zip(&problem.sigma[file])
        .map(|((c, y), s)| c.measured.iter().zip(y).map(|(m, y)| (m - y) / s).collect())
        .collect();
    let mut regime_errors = BTreeMap::new();
    for r in regimes(&signals) {
        let count = r.mask.iter().filter(|m| **m).count();
        if count == 0 {
            continue;
        }
        let mut channels = BTreeMap::new();
        let mut cost = 0.0;
        for ((c, y), z) in exp.channels.iter().zip(&prediction).zip(&normalized) {
            let (mut ss, mut zz) = (0.0, 0.0);
            for k in 0..series.time.len() {
                if r.mask[k] {
                    ss += (c.measured[k] - y[k]).powi(2);
                    zz += z[k] * z[k];
                }
            }
            channels.insert(c.name.clone(), (ss / count as f64).sqrt());
            cost += zz / count as f64 / exp.channels.len() as f64;
        }
        regime_errors.insert(
            r.name.to_string(),
            RegimeError { fraction: count as f64 / series.time.len() as f64, channels, cost },
        );
    }
    let time = &series.time;
    let span = time[time.len() - 1] - time[0];
    let windows = worst_windows(time, &normalized, &names, (span / 40.0).clamp(0.05, 1.0), 5);
    Ok((prediction, Detail::Series { regimes: regime_errors, worst_windows: windows }))
}
