//! Why does the model disagree with the measurement? The candidates are every effect that is off,
//! every fitted parameter of every effect that is on, every plant parameter (the components' and
//! the oil's) and the instruments' parameters. Each is fitted to the residual, first through the
//! linear sensitivity of the outputs (one FMU run with the candidate slightly on or changed), then,
//! for the leading ones, by real runs and a bounded Levenberg-Marquardt refit. Significance is
//! judged against the noise floor of the data. Candidates the measured channels cannot tell apart
//! are a confounded group, and a verdict among them names the group.

use serde::Serialize;

use super::curve::{fit_table, Curve, TableFit};
use super::experiment::Kind;
pub use super::fit::is_table;
use super::fit::{fit_on_segments, fixed_params_of, FitResult, Stop, STALLED};
use super::fmu_info::{settings_json, value_of};
use super::plausible::Implausible;
use super::pool::on_threads;
use super::problem::{Free, Prediction, Problem, Summary};
use super::sensors::{Instrument, Param, SensorName, Target};
use super::settings::{set, Settings};
use super::stats::{chi2_quantile, f_quantile};

#[derive(Clone, Debug, Serialize)]
pub struct Candidate {
    pub name: String,
    /// "effect" or "parameter" (the plant's), or "sensor" (the instrument's).
    pub kind: &'static str,
    pub estimate: std::collections::BTreeMap<String, f64>,
    pub cost: f64,
    pub explained: f64,
    pub significant: bool,
    pub confounded_with: Vec<String>,
    /// Whether the cost comes from a nonlinear refit (else from the linear sensitivity).
    pub refitted: bool,
    /// The estimates outside their plausible range (empty when all are plausible): such a change
    /// most likely compensates for something else.
    pub implausible: Vec<Implausible>,
    /// A table's identified curve (the shape of a law the library lacks).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub curve: Option<Curve>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Diagnosis {
    pub baseline: Summary,
    pub noise: std::collections::BTreeMap<String, f64>,
    pub noise_basis: std::collections::BTreeMap<String, String>,
    pub candidates: Vec<Candidate>,
    /// The verdict: a candidate's name, `none`, or a confounded group's members joined by " | ".
    pub verdict: String,
    /// The verdict's members, best first: one candidate, or a group the data cannot tell apart
    /// (empty for `none`).
    pub verdict_group: Vec<String>,
    /// The member whose fit stands for the verdict (its estimates are in `start_values`).
    pub verdict_fitted: String,
    /// Whose finding the verdict is: "plant", "instrument", or "none".
    pub verdict_belongs_to: &'static str,
    /// The verdict's estimates outside their plausible range: when not empty, the verdict is
    /// implausible (most likely compensating for something else) and `improve` does not apply it.
    pub verdict_implausible: Vec<Implausible>,
    pub start_values: serde_json::Map<String, serde_json::Value>,
    /// The instruments with the verdict: every sensor parameter that is not ideal.
    pub sensors: serde_json::Map<String, serde_json::Value>,
    #[serde(skip)]
    pub baseline_prediction: Prediction,
    #[serde(skip)]
    pub verdict_prediction: Option<Prediction>,
    /// The settings of the verdict, on top of the model as it stands.
    #[serde(skip)]
    pub verdict_settings: Settings,
    /// The instruments of the verdict (one per file).
    #[serde(skip)]
    pub verdict_instruments: Vec<Instrument>,
    #[serde(skip)]
    pub runs: usize,
}

struct Cand {
    name: String,
    kind: &'static str,
    /// Settings that switch it on (its switch) on top of the base.
    on: Settings,
    free: Vec<Free>,
    start: Vec<f64>,
    /// Index of the parameter the linear sensitivity is taken along, and the probe step.
    probe: usize,
    delta: f64,
    /// Factors of the current value a parameter's check scans (the magnitudes of an effect that is
    /// on: as far from linear as an effect's, so scanned like one); empty for none.
    scan: &'static [f64],
    /// An effect whose magnitude is 0 in the FMU (started from its scale instead): its scan is
    /// around its linear estimate, the library having no value of its own to scan around.
    zero_start: bool,
}

pub struct Options {
    /// How many of the leading plant candidates get a nonlinear refit (fewer when one already
    /// leaves only noise).
    pub refit: usize,
    pub max_iter: usize,
    /// How many plant parameters, best first by their linear estimate, have it checked by a run.
    pub check_parameters: usize,
    /// How many effects, best first by their linear estimate, have it checked by runs (and their
    /// magnitudes scanned).
    pub check_effects: usize,
    /// How many effects, best first by multiple shooting's linear estimate, are fitted over
    /// segments when no refit came near the noise (0: no multiple shooting).
    pub shooting: usize,
}

impl Options {
    /// Candidates are ranked, not reported to many digits: a refit stops when a step gains less
    /// than 1e-4 of the cost.
    fn stop(&self) -> Stop {
        Stop { max_iter: self.max_iter, rel: 1e-4 }
    }
}

impl Default for Options {
    fn default() -> Self {
        Options { refit: 5, max_iter: 15, check_parameters: 8, check_effects: 12, shooting: 2 }
    }
}

/// Whose finding a candidate of this kind is.
pub fn belongs_to(kind: &str) -> &'static str {
    match kind {
        "sensor" => "instrument",
        "none" => "none",
        "group" => "plant or instrument",
        _ => "plant",
    }
}

/// The squared correlation of two sensitivities (None when one is missing or zero).
fn rho2(a: &Option<Vec<f64>>, b: &Option<Vec<f64>>) -> Option<f64> {
    let (a, b) = (a.as_ref()?, b.as_ref()?);
    let aa: f64 = a.iter().map(|x| x * x).sum();
    let bb: f64 = b.iter().map(|x| x * x).sum();
    let ab: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    (aa > 0.0 && bb > 0.0).then(|| ab * ab / (aa * bb))
}

/// The confounded group of the best candidate `best`: itself and every candidate it cannot be
/// told apart from (`confounded_with`, or a linear sensitivity along nearly the same direction,
/// rho^2 > 0.9, refitted) that, fitted alone, leaves about as little: its cost within what 25
/// noise variances over the `n` residuals make (the same margin as the confound test), or within
/// 10 % of the best's own cost. Best first.
fn group_of(candidates: &[Candidate], sens: &[Option<Vec<f64>>], best: usize, n: usize) -> Vec<String> {
    let b = &candidates[best];
    // Relative to what is left, not to what was explained: with a large misfit explained, 5 % of
    // it would take in candidates that leave many times the noise.
    let margin = (25.0 / n as f64).max(0.1 * b.cost);
    let mut members: Vec<&Candidate> = candidates
        .iter()
        .enumerate()
        .filter(|(j, c)| {
            *j != best
                && c.cost <= b.cost + margin
                && (b.confounded_with.contains(&c.name)
                    || (c.refitted && rho2(&sens[best], &sens[*j]).is_some_and(|r| r > 0.9)))
        })
        .map(|(_, c)| c)
        .collect();
    members.sort_by(|x, y| x.cost.total_cmp(&y.cost));
    std::iter::once(b.name.clone()).chain(members.into_iter().map(|c| c.name.clone())).collect()
}

/// A cost at the noise floor: nothing can be told beyond it.
const AT_FLOOR: f64 = 1.05;

/// The degrees of freedom a fit leaves: the `n` residuals over their correlation time, less its
/// `k` parameters.
fn dof_of(problem: &Problem, f: &FitResult, n: usize, k: usize) -> f64 {
    n as f64 / problem.correlation_time(&f.prediction) - k as f64
}

/// Of the fitted candidates `fitted` (index, cost, free parameters), the one to believe: the
/// lowest cost, unless a candidate with fewer free parameters leaves a cost that the best one's
/// extra parameters do not beat significantly (F test at 0.999 with the best's degrees of freedom
/// `dof`). A flexible law fits a simple one's data too: pump A's four-coefficient leak regression
/// fits a check valve's laminar seat leak as well as the laminar leak itself does.
fn parsimonious(fitted: &[(usize, f64, usize)], dof: impl Fn(usize) -> f64) -> Option<usize> {
    let &(b, cb, kb) = fitted.iter().min_by(|x, y| x.1.total_cmp(&y.1))?;
    let d = dof(b);
    let simpler = fitted
        .iter()
        .filter(|&&(_, c, k)| {
            k < kb
                && c.is_finite()
                && (c <= cb
                    || (d >= 1.0
                        && ((c - cb) / (kb - k) as f64) / (cb / d) <= f_quantile(0.999, (kb - k) as f64, d)))
        })
        .min_by(|x, y| x.2.cmp(&y.2).then(x.1.total_cmp(&y.1)));
    Some(simpler.map_or(b, |s| s.0))
}

/// The sensor candidates: per measured channel an offset, a gain and (for time series) a lag,
/// and (for time series) the delay; each with one parameter per file unless the sensors are
/// shared. A sensor given (`--sensor`, `# sensor:`) or already found is not a candidate.
fn sensor_candidates(problem: &Problem) -> Result<Vec<Cand>, String> {
    let exps = problem.experiments;
    let series = |f: usize| matches!(exps[f].kind, Kind::Series(_));
    let mut targets: Vec<Target> = Vec::new();
    for e in exps {
        for c in &e.channels {
            for p in Param::ALL {
                let t = Target::Channel(c.name.clone(), p);
                if !targets.contains(&t) {
                    targets.push(t);
                }
            }
        }
    }
    targets.push(Target::Delay);
    let mut cands = Vec::new();
    for t in targets {
        let files: Vec<usize> = (0..exps.len())
            .filter(|&f| match &t {
                Target::Delay => series(f),
                Target::Channel(ch, p) => {
                    exps[f].channels.iter().any(|c| &c.name == ch) && (*p != Param::Tau || series(f))
                }
            })
            .collect();
        if files.is_empty() {
            continue;
        }
        let base = SensorName { target: t.clone(), file: None };
        let known = problem.fixed_sensors.iter().any(|s| s.target == t)
            || files.iter().any(|&f| problem.instruments[f].get(&t) != base.ideal());
        if known {
            continue;
        }
        let names: Vec<SensorName> = if problem.shared_sensors || exps.len() == 1 {
            vec![base.clone()]
        } else {
            files.iter().map(|&f| SensorName { target: t.clone(), file: Some(f) }).collect()
        };
        let free: Vec<Free> = names.into_iter().map(|n| problem.free_sensor(n)).collect::<Result<_, _>>()?;
        let start = free.iter().map(|f| f.sensor.as_ref().map_or(0.0, |s| s.ideal())).collect();
        cands.push(Cand {
            name: base.base(),
            kind: "sensor",
            on: problem.base.clone(),
            free,
            start,
            probe: 0,
            delta: 0.0,
            scan: &[],
            zero_start: false,
        });
    }
    Ok(cands)
}

/// A sensor candidate's fit and what it changes, in residual units.
type SensorFit = Result<(FitResult, Vec<f64>), String>;

/// The probe of candidate `c`: its effect on at `delta`, or its parameter moved by `delta`.
fn probe_settings(c: &Cand) -> Settings {
    let mut s = c.on.clone();
    for (k, f) in c.free.iter().enumerate() {
        let v = match (k == c.probe, c.kind) {
            (true, "effect") => c.delta,
            (true, _) => c.start[k] + c.delta,
            _ => c.start[k],
        };
        s = set(&s, &f.name, v);
    }
    s
}

/// Multiple shooting's screening of the effect candidates (`shooting.rs`): a probe each over
/// the comparable segments, a linear estimate from it, and for the `opts.shooting` best a fit
/// over the segments, then over the whole record from there; a refit that beats the candidate's
/// own replaces it in `results`. The FMU runs it took.
fn screen_by_shooting(
    problem: &Problem,
    cands: &[Cand],
    results: &mut [Option<FitResult>],
    opts: &Options,
    progress: &dyn Fn(&str),
) -> Result<usize, String> {
    let map = crate::tools::shooting::restart_map(problem)?;
    let mut runs = 0;
    for segment in crate::tools::shooting::SEGMENTS {
        let Some(sh) =
            crate::tools::shooting::prepare(problem, &map, &problem.instruments, &problem.base, segment)?
        else {
            continue;
        };
        let (r, at_noise) = screen_segments(problem, &sh, cands, results, opts, progress)?;
        runs += r;
        if at_noise {
            break;
        }
    }
    Ok(runs)
}

/// `screen_by_shooting` over the segments `sh`: the runs it took, and whether a fit over them
/// came to `STALLED`.
fn screen_segments(
    problem: &Problem,
    sh: &crate::tools::shooting::Shooting,
    cands: &[Cand],
    results: &mut [Option<FitResult>],
    opts: &Options,
    progress: &dyn Fn(&str),
) -> Result<(usize, bool), String> {
    let sp = sh.problem(problem);
    let mut at_noise = false;
    let effects: Vec<usize> = (0..cands.len()).filter(|&i| cands[i].kind == "effect").collect();
    progress(&format!(
        "diagnose: nothing reached the noise; multiple shooting over {} of {} segments of {} s, {} effects",
        sh.experiments.len(),
        sh.cut,
        sh.segment,
        effects.len()
    ));
    let mut jobs = vec![problem.base.clone()];
    jobs.extend(effects.iter().map(|&i| probe_settings(&cands[i])));
    let mut preds = sp.predict_raw_many(&jobs).into_iter();
    let mut runs = jobs.len();
    let r0 = sp.flat_residual(&sp.recorded(&preds.next().expect("the baseline")?));
    let c0: f64 = r0.iter().map(|v| v * v).sum();
    // (candidate, linear estimate of its magnitude, the cost it predicts)
    let mut linear: Vec<(usize, f64, f64)> = Vec::new();
    for (&i, p) in effects.iter().zip(preds) {
        let Ok(p) = p else { continue };
        let c = &cands[i];
        let rp = sp.flat_residual(&sp.recorded(&p));
        let sens: Vec<f64> = r0.iter().zip(&rp).map(|(a, b)| (a - b) / c.delta).collect();
        let ss: f64 = sens.iter().map(|v| v * v).sum();
        let sr: f64 = sens.iter().zip(&r0).map(|(a, b)| a * b).sum();
        let f = &c.free[c.probe];
        if ss > 0.0 && sr > 0.0 {
            let est = (sr / ss).clamp(f.lo, f.hi);
            linear.push((i, est, c0 - 2.0 * est * sr + est * est * ss));
        }
    }
    linear.sort_by(|a, b| a.2.total_cmp(&b.2));
    for &(i, est, _) in linear.iter().take(opts.shooting) {
        let c = &cands[i];
        progress(&format!("diagnose: fitting {} over the segments", c.name));
        let mut start = c.start.clone();
        start[c.probe] = est;
        let Some(ms) = fit_on_segments(problem, sh, &c.on, &c.free, &start, opts.stop())? else { continue };
        runs += ms.fit.runs;
        at_noise |= ms.fit.cost <= STALLED;
        progress(&format!(
            "diagnose: {} leaves {:.3} over the segments; refitting the whole record from there",
            c.name, ms.fit.cost
        ));
        match problem.fit(&c.on, &problem.instruments, &c.free, &ms.values, opts.stop(), None) {
            Ok(f) => {
                runs += f.runs;
                if results[i].as_ref().is_none_or(|g| f.cost < g.cost) {
                    results[i] = Some(f);
                }
            }
            Err(e) => progress(&format!("diagnose: {} could not be refitted: {e}", c.name)),
        }
    }
    Ok((runs, at_noise))
}

/// The plant's candidates: every effect that is off (but the tables), every fitted parameter of
/// an effect that is on, every plant parameter that is not 0.
fn plant_candidates(problem: &Problem) -> Result<Vec<Cand>, String> {
    let info = problem.info;
    let base = &problem.base;
    let mut cands: Vec<Cand> = Vec::new();
    for e in &info.effects {
        if value_of(info, base, &e.switch).unwrap_or(0.0) != 0.0 || is_table(&e.name) {
            continue;
        }
        let on = set(base, &e.switch, 1.0);
        let free: Vec<Free> = e.fit.iter().map(|n| problem.free(n)).collect::<Result<_, _>>()?;
        let mut start: Vec<f64> = e.fit.iter().map(|n| value_of(info, &on, n).unwrap_or(0.0)).collect();
        let probe = e.fit.iter().position(|n| *n == e.magnitude).unwrap_or(0);
        // A magnitude of 0 (the library's default while off) starts from its scale.
        let zero_start = start[probe] == 0.0;
        if zero_start {
            start[probe] = free[probe].scale;
        }
        // The probe is a fraction of the library's magnitude: small enough to be linear.
        let delta = 0.1 * start[probe].abs().max(free[probe].scale * 1e-3);
        cands.push(Cand {
            name: e.name.clone(),
            kind: "effect",
            on,
            free,
            start,
            probe,
            delta,
            scan: &[],
            zero_start,
        });
    }
    // The fitted parameters of the effects that are on may be wrong like any plant parameter.
    let on_params: Vec<&String> = info
        .effects
        .iter()
        .filter(|e| value_of(info, base, &e.switch).unwrap_or(0.0) != 0.0)
        .flat_map(|e| e.fit.iter())
        .collect();
    let on_count = on_params.len();
    for (k, p) in on_params.into_iter().chain(&info.plant_parameters).enumerate() {
        let current = value_of(info, base, p).unwrap_or(0.0);
        if current == 0.0 || cands.iter().any(|c| c.name == *p) {
            continue;
        }
        let free = vec![problem.free(p)?];
        cands.push(Cand {
            name: p.clone(),
            kind: "parameter",
            on: base.clone(),
            free,
            start: vec![current],
            probe: 0,
            // The magnitudes of the effects that are on are linear in their effect, and often
            // small beside the plant's own flows and forces: a 1 % probe would drown in the
            // integration error, 10 % does not.
            delta: if k < on_count { 0.1 } else { 0.01 } * current.abs(),
            scan: if k < on_count { &[0.3, 3.0] } else { &[] },
            zero_start: false,
        });
    }
    Ok(cands)
}

/// The diagnosis of the model as it stands (`problem`): when its numerical error is still to be
/// included in the noise floor (`Problem::numerical_error_pending`), that is done first, with the
/// reference run in the batch of the probes.
pub fn diagnose(problem: &mut Problem, opts: &Options, progress: &dyn Fn(&str)) -> Result<Diagnosis, String> {
    let mut cands = plant_candidates(problem)?;
    let plant_count = cands.len();
    // Baseline (shared with the numerical-error run) and one probe run per plant candidate; the
    // sensor candidates act on the baseline's outputs and need no run.
    progress(&format!(
        "diagnose: baseline and {plant_count} sensitivity runs ({} sensor candidates need none)",
        sensor_candidates(problem)?.len()
    ));
    let probes: Vec<Settings> = cands.iter().map(probe_settings).collect();
    let (baseline_raw, preds, mut runs) = if problem.numerical_error_pending {
        let (baseline_raw, preds) = problem.include_numerical_error_with(&probes)?;
        (baseline_raw, preds, probes.len() + 2)
    } else {
        let mut jobs = Vec::new();
        if problem.base_raw.is_none() {
            jobs.push(problem.base.clone());
        }
        jobs.extend(probes);
        let mut preds = problem.predict_raw_many(&jobs);
        let baseline_raw = match &problem.base_raw {
            Some(b) => b.clone(),
            None => preds.remove(0).map_err(|e| format!("the model as it stands does not run: {e}"))?,
        };
        (baseline_raw, preds, jobs.len())
    };
    let problem: &Problem = problem;
    let info = problem.info;
    let base = &problem.base;
    // The sensors' candidates after the numerical error: their bounds and steps scale with the
    // noise floor.
    cands.extend(sensor_candidates(problem)?);
    let baseline = problem.recorded(&baseline_raw);
    let r0 = problem.flat_residual(&baseline);
    let c0: f64 = r0.iter().map(|v| v * v).sum();

    // Linear estimate along each probe: r0 ~ S theta, theta = S.r0 / S.S.
    let mut sens: Vec<Option<Vec<f64>>> = Vec::new();
    let mut linear: Vec<(f64, f64)> = Vec::new(); // (estimated probe value, predicted cost)
    let mut linear_step: Vec<f64> = Vec::new(); // the estimated change along the probe
    for (c, p) in cands.iter().zip(preds) {
        match p {
            Ok(p) => {
                let rp = problem.flat_residual(&problem.recorded(&p));
                // dy = -(dr): the change of the model output, in residual units, per unit of the parameter.
                let s: Vec<f64> = r0.iter().zip(&rp).map(|(a, b)| (a - b) / c.delta).collect();
                let ss: f64 = s.iter().map(|v| v * v).sum();
                let sr: f64 = s.iter().zip(&r0).map(|(a, b)| a * b).sum();
                if ss > 0.0 {
                    let step = sr / ss;
                    let origin = if c.kind == "effect" { 0.0 } else { c.start[c.probe] };
                    let f = &c.free[c.probe];
                    let est = (origin + step).clamp(f.lo, f.hi);
                    let d = est - origin;
                    linear.push((est, c0 - 2.0 * d * sr + d * d * ss));
                    linear_step.push(d);
                } else {
                    linear.push((c.start[c.probe], c0));
                    linear_step.push(0.0);
                }
                sens.push(Some(s));
            }
            Err(_) => {
                linear.push((c.start[c.probe], f64::INFINITY));
                linear_step.push(0.0);
                sens.push(None);
            }
        }
    }

    for _ in plant_count..cands.len() {
        linear.push((0.0, f64::INFINITY));
        linear_step.push(0.0);
        sens.push(None);
    }

    // The outputs are far from linear in an effect's magnitude (friction decides when relief
    // valves open, which moves the rod for good), so the linear estimate is checked by real runs,
    // together with a coarse scan of magnitudes around the library's value. Of the plant
    // parameters, the best by their linear estimate are checked.
    // Of the effects too, only the best by their linear estimate are checked: a plant carries
    // dozens, and a run each (and a scan) for all would cost more than the rest of the diagnosis.
    let leading = |kind: &str, take: usize| -> Vec<usize> {
        let mut by_linear: Vec<usize> = (0..plant_count).filter(|&i| cands[i].kind == kind).collect();
        by_linear.sort_by(|&a, &b| linear[a].1.total_cmp(&linear[b].1));
        by_linear.truncate(take);
        by_linear
    };
    let mut checked = leading("effect", opts.check_effects);
    checked.extend(leading("parameter", opts.check_parameters));
    // The magnitudes of the effects that are on are few, and as far from linear as an effect's.
    checked.extend((0..plant_count).filter(|&i| !cands[i].scan.is_empty()));
    checked.sort_unstable();
    checked.dedup();
    let mut best_point: Vec<(f64, f64)> =
        cands.iter().map(|c| (c.start.get(c.probe).copied().unwrap_or(0.0), f64::INFINITY)).collect();
    let mut best_raw: Vec<Option<Prediction>> = (0..cands.len()).map(|_| None).collect();
    let mut results: Vec<Option<FitResult>> = (0..cands.len()).map(|_| None).collect();
    // The sensor candidates act on the baseline's outputs: each is fitted outright, with no run,
    // and independently of the others: on as many threads as the pool has workers (idle now).
    let sensors: Vec<usize> = (plant_count..cands.len()).collect();
    let fit_sensor = |i: usize| -> SensorFit {
        let c = &cands[i];
        let f = problem.fit(
            base,
            &problem.instruments,
            &c.free,
            &c.start,
            opts.stop(),
            Some(baseline_raw.clone()),
        )?;
        // What it changes, in residual units: the change of the outputs, along its fitted step.
        let rf = problem.flat_residual(&f.prediction);
        let s = r0.iter().zip(&rf).map(|(a, b)| a - b).collect();
        Ok((f, s))
    };
    let fitted: Vec<SensorFit> = on_threads(sensors.clone(), problem.workers, fit_sensor);
    // In the candidates' order, so that the first error is the one fitting them in turn gives.
    for (i, r) in sensors.into_iter().zip(fitted) {
        let (f, s) = r?;
        sens[i] = Some(s);
        linear_step[i] = 1.0;
        best_point[i] = (f.values[0], f.cost);
        linear[i] = best_point[i];
        results[i] = Some(f);
    }

    progress(&format!("diagnose: {} sensor candidates fitted (no run)", cands.len() - plant_count));
    // Stage 1: the linear estimates; stage 2, for the effects, the scan of magnitudes, unless a
    // candidate already explains nearly all (95 %) of the residual above the noise: a scan
    // could then not find one that does better by more than the noise.
    let nearly_all = |best: f64| best <= 1.0 + 0.05 * (c0 - 1.0) || best <= AT_FLOOR;
    for stage in [1, 2] {
        let best_so_far = best_point.iter().map(|b| b.1).fold(f64::INFINITY, f64::min);
        if stage == 2 && nearly_all(best_so_far) {
            progress(&format!(
                "diagnose: no scan of magnitudes: a candidate explains {:.1} % already",
                100.0 * (c0 - best_so_far) / (c0 - 1.0)
            ));
            break;
        }
        let mut scan_jobs: Vec<Settings> = Vec::new();
        let mut scan_of: Vec<(usize, f64)> = Vec::new();
        for &i in &checked {
            let c = &cands[i];
            let f = &c.free[c.probe];
            let points = match (stage, c.kind) {
                (1, _) => vec![linear[i].0],
                (_, "effect") => {
                    let d = c.start[c.probe];
                    let e = linear[i].0;
                    let around =
                        if c.zero_start && e > 0.0 { [0.3 * e, 3.0 * e, d] } else { [0.2 * d, d, 5.0 * d] };
                    around.into_iter().filter(|v| *v > f.lo && *v < f.hi).collect()
                }
                _ => c.scan.iter().map(|k| k * c.start[c.probe]).filter(|v| *v > f.lo && *v < f.hi).collect(),
            };
            for v in points {
                if !v.is_finite() || (c.kind == "effect" && v <= 0.0) {
                    continue;
                }
                let mut s = c.on.clone();
                for (k, fk) in c.free.iter().enumerate() {
                    s = set(&s, &fk.name, if k == c.probe { v } else { c.start[k] });
                }
                scan_jobs.push(s);
                scan_of.push((i, v));
            }
        }
        progress(&format!(
            "diagnose: {} runs to {}",
            scan_jobs.len(),
            if stage == 1 { "check the linear estimates" } else { "scan the effects' magnitudes" }
        ));
        let scanned = problem.predict_raw_many(&scan_jobs);
        runs += scan_jobs.len();
        for ((i, v), p) in scan_of.iter().zip(scanned) {
            if let Ok(p) = p {
                let cost = problem.cost(&problem.recorded(&p));
                if cost < best_point[*i].1 {
                    best_point[*i] = (*v, cost);
                    best_raw[*i] = Some(p);
                }
            }
        }
    }
    // Unchecked parameters keep their linear prediction; a checked one whose runs all failed
    // (the FMU refused its estimate) explains nothing: its linear prediction is not to be trusted.
    for i in 0..plant_count {
        if !best_point[i].1.is_finite() {
            if checked.contains(&i) {
                linear[i] = (cands[i].start[cands[i].probe], c0);
            } else {
                best_point[i] = linear[i];
            }
        }
    }

    // Nonlinear refit of the leading plant candidates, best first, from their best point; none
    // is needed once a candidate leaves only noise (nothing could then do better).
    let mut order: Vec<usize> = (0..plant_count).collect();
    order.sort_by(|&a, &b| best_point[a].1.total_cmp(&best_point[b].1));
    let mut extended: Vec<(usize, Vec<Free>, Vec<f64>)> = Vec::new();
    let mut best_fitted = results.iter().flatten().map(|f| f.cost).fold(f64::INFINITY, f64::min);
    // The fewest free parameters of a fit at the floor: once one is there, only candidates with
    // fewer can still be the better explanation (see `parsimonious`).
    let mut floor_k = results
        .iter()
        .flatten()
        .filter(|f| f.cost <= AT_FLOOR)
        .map(|f| f.values.len())
        .min()
        .unwrap_or(usize::MAX);
    for &i in order.iter().take(opts.refit) {
        let c = &cands[i];
        if best_point[i].1 >= c0 || (best_fitted <= AT_FLOOR && c.free.len() >= floor_k) {
            continue;
        }
        progress(&format!("diagnose: refitting {}", c.name));
        let mut start = c.start.clone();
        start[c.probe] = best_point[i].0;
        let raw = best_raw[i].take();
        match problem.fit(&c.on, &problem.instruments, &c.free, &start, opts.stop(), raw) {
            Ok(mut f) => {
                runs += f.runs;
                // The true law may differ from the library's: when much is left over, the
                // effect's regularising parameters (e.g. the smoothing velocity) are freed too,
                // and kept only when that removes a real part of what is left.
                let fixed = fixed_params_of(info, &c.name, &c.free);
                if c.kind == "effect" && f.cost > 2.0 && !fixed.is_empty() {
                    let mut free = c.free.clone();
                    free.extend(
                        fixed.iter().map(|n| problem.free_regularising(n)).collect::<Result<Vec<_>, _>>()?,
                    );
                    let mut start = f.values.clone();
                    start.extend(fixed.iter().map(|n| value_of(info, &c.on, n).unwrap_or(0.0)));
                    progress(&format!("diagnose: refitting {} with its regularising parameters", c.name));
                    if let Ok(g) = problem.fit(
                        &c.on,
                        &problem.instruments,
                        &free,
                        &start,
                        opts.stop(),
                        Some(f.raw.clone()),
                    ) {
                        runs += g.runs;
                        if g.cost < 0.9 * f.cost {
                            f = g;
                            extended.push((i, free, start));
                        }
                    }
                }
                best_fitted = best_fitted.min(f.cost);
                if f.cost <= AT_FLOOR {
                    floor_k = floor_k.min(f.values.len());
                }
                results[i] = Some(f);
            }
            Err(e) => progress(&format!("diagnose: {} could not be refitted: {e}", c.name)),
        }
    }
    // Look-alikes of the leading plant candidate: those whose linear sensitivity points nearly
    // the same way (rho^2 > 0.9) may do as well once refitted, even when their linear or checked
    // estimate was poor (a leak far from linear in its coefficient through the valves it opens).
    // Up to eight are refitted, so that the verdict can name their group instead of the first
    // member that reached the noise floor (one leak path can have several: a pump's leak and the
    // seat leaks of the valves across the same two nodes).
    // The lead is the candidate to believe (`parsimonious`), so that a simple law's look-alikes
    // are refitted rather than those of a flexible law that fits as well.
    let fitted: Vec<(usize, f64, usize)> =
        (0..plant_count).filter_map(|i| results[i].as_ref().map(|f| (i, f.cost, f.values.len()))).collect();
    let lead = parsimonious(&fitted, |i| {
        results[i].as_ref().map_or(0.0, |f| dof_of(problem, f, r0.len(), f.values.len()))
    });
    if let Some(l) = lead {
        let mut alike: Vec<(usize, f64)> = (0..plant_count)
            .filter(|&j| j != l && results[j].is_none() && best_point[j].1 < c0)
            .filter_map(|j| rho2(&sens[l], &sens[j]).filter(|r| *r > 0.9).map(|r| (j, r)))
            .collect();
        alike.sort_by(|a, b| b.1.total_cmp(&a.1));
        alike.truncate(8);
        // The look-alikes' refits do not depend on each other: each runs in a thread of its own,
        // so that every Levenberg-Marquardt chain (a batch of a trial, then one of its columns)
        // keeps a worker busy while the others wait for theirs. Each has its share of the
        // workers for speculation (`Problem::fit_on`); the results are those of refits one after
        // the other.
        let idle = problem.workers / alike.len().max(1);
        let refits: Vec<(usize, Vec<f64>, Option<Prediction>)> = alike
            .iter()
            .map(|&(j, _)| {
                let c = &cands[j];
                progress(&format!("diagnose: refitting {}, which looks like {}", c.name, cands[l].name));
                let mut start = c.start.clone();
                start[c.probe] = best_point[j].0;
                (j, start, best_raw[j].take())
            })
            .collect();
        let threads = refits.len();
        let fitted: Vec<(usize, Result<FitResult, String>)> =
            on_threads(refits, threads, |(j, start, raw)| {
                let c = &cands[j];
                (j, problem.fit_on(&c.on, &problem.instruments, &c.free, &start, opts.stop(), raw, idle))
            });
        for (j, f) in fitted {
            match f {
                Ok(f) => {
                    runs += f.runs;
                    results[j] = Some(f);
                }
                Err(e) => progress(&format!("diagnose: {} could not be refitted: {e}", cands[j].name)),
            }
        }
    }
    // Needle-shaped costs: when no refit came near the noise, the effects are screened again by
    // multiple shooting, whose cost is smooth where a stick-slip or a valve's timing makes the
    // whole record's a needle; the best by that screening are fitted over the segments, and
    // refitted over the whole record from there.
    let best_refit = results.iter().flatten().map(|f| f.cost).fold(f64::INFINITY, f64::min);
    if best_refit > STALLED && opts.shooting > 0 {
        runs += screen_by_shooting(problem, &cands[..plant_count], &mut results, opts, progress)?;
    }
    for (i, free, start) in extended {
        cands[i].free = free;
        cands[i].start = start;
    }
    // Where no refit was made, the checked point stands in for the estimate.
    for i in 0..plant_count {
        if best_point[i].1.is_finite() {
            linear[i] = best_point[i];
        }
    }

    let n = r0.len();
    let steady = problem.experiments.iter().all(|e| matches!(e.kind, Kind::Steady(_)));
    // Nothing is a cause while the model already sits at the noise floor: its cost more than 5 %
    // above it, and for steady points, whose noise is given or assumed rather than estimated and
    // few, also beyond what noise gives in 999 of 1000 cases (chi-square over the n values).
    let above_floor = c0 > AT_FLOOR && (!steady || c0 * n as f64 > chi2_quantile(0.999, n as f64));
    let mut candidates: Vec<Candidate> = Vec::new();
    for (i, c) in cands.iter().enumerate() {
        let (values, cost, refitted) = match &results[i] {
            Some(f) => (f.values.clone(), f.cost, true),
            None => {
                let mut v = c.start.clone();
                v[c.probe] = linear[i].0;
                (v, linear[i].1, false)
            }
        };
        let k = c.free.len();
        let significant = match &results[i] {
            Some(f) if f.cost < c0 => {
                // The F test with the degrees of freedom there are: n / tau independent values
                // less the k estimated; with none left, the candidate cannot be told on this data.
                // (The cheap conditions first: the correlation time costs a pass over the lags.)
                above_floor && (c0 - f.cost) / c0 > 0.01 && {
                    let dof = dof_of(problem, f, n, k);
                    let f_stat = ((c0 - f.cost) / k as f64) / (f.cost / dof);
                    dof >= 1.0 && f_stat > f_quantile(0.999, k as f64, dof)
                }
            }
            _ => false,
        };
        // The share of the residual above the noise floor (cost 1) that the candidate removes.
        let explained = if c0 > 1.0 { ((c0 - cost) / (c0 - 1.0)).clamp(0.0, 1.0) } else { 0.0 };
        let estimate: std::collections::BTreeMap<String, f64> =
            c.free.iter().zip(&values).map(|(f, v)| (f.name.clone(), *v)).collect();
        let implausible = problem.plausible.check(&estimate);
        candidates.push(Candidate {
            name: c.name.clone(),
            kind: c.kind,
            estimate,
            cost,
            explained,
            significant,
            confounded_with: Vec::new(),
            refitted,
            implausible,
            curve: None,
        });
    }
    // Candidate j cannot be told apart from i when j, fitted in i's place, reproduces what i
    // changes to within the noise: |d_i S_i|^2 (1 - rho_ij^2) below 25 noise variances over the
    // N samples (the flat residual is scaled so that one sample of noise weighs 1/N). Asked of
    // the candidates that were fitted (the others are not in the running).
    let norms: Vec<f64> =
        sens.iter().map(|s| s.as_ref().map_or(0.0, |a| a.iter().map(|x| x * x).sum())).collect();
    for i in 0..cands.len() {
        if results[i].is_none() || linear_step[i] == 0.0 {
            continue;
        }
        for j in 0..cands.len() {
            if i == j {
                continue;
            }
            if let (Some(a), Some(b)) = (&sens[i], &sens[j]) {
                let (aa, bb) = (norms[i], norms[j]);
                if aa > 0.0 && bb > 0.0 {
                    let ab: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
                    let rho2 = ab * ab / (aa * bb);
                    let unexplained = linear_step[i].powi(2) * aa * (1.0 - rho2);
                    if unexplained * (n as f64) < 25.0 {
                        candidates[i].confounded_with.push(cands[j].name.clone());
                    }
                }
            }
        }
    }
    let mut idx: Vec<usize> = (0..candidates.len()).collect();
    idx.sort_by(|&a, &b| candidates[a].cost.total_cmp(&candidates[b].cost));
    let best = idx.iter().copied().find(|&i| candidates[i].significant).map(|b| {
        // Of the significant candidates, the one to believe (a simpler one that the best's extra
        // parameters do not beat significantly).
        let significant: Vec<(usize, f64, usize)> = (0..candidates.len())
            .filter(|&i| candidates[i].significant && results[i].is_some())
            .map(|i| (i, candidates[i].cost, cands[i].free.len()))
            .collect();
        parsimonious(&significant, |i| {
            results[i].as_ref().map_or(0.0, |f| dof_of(problem, f, n, f.values.len()))
        })
        .unwrap_or(b)
    });
    let (
        mut verdict,
        mut verdict_group,
        mut kind,
        mut verdict_settings,
        mut verdict_instruments,
        mut verdict_prediction,
    ) = match best {
        Some(i) => {
            let f = results[i].as_ref().expect("a significant candidate was fitted");
            let group = group_of(&candidates, &sens, i, n);
            let kinds: Vec<&str> = group
                .iter()
                .filter_map(|m| candidates.iter().find(|c| &c.name == m).map(|c| belongs_to(c.kind)))
                .collect();
            // A group of the plant and the instrument belongs to neither alone.
            let kind = if kinds.iter().all(|k| *k == kinds[0]) { cands[i].kind } else { "group" };
            (
                group.join(" | "),
                group,
                kind,
                f.settings.clone(),
                f.instruments.clone(),
                Some(f.prediction.clone()),
            )
        }
        None => ("none".to_string(), Vec::new(), "none", base.clone(), problem.instruments.clone(), None),
    };
    let mut verdict_fitted = best.map_or_else(|| "none".to_string(), |i| cands[i].name.clone());
    let mut verdict_implausible = best.map_or_else(Vec::new, |i| candidates[i].implausible.clone());
    let mut sorted: Vec<Candidate> = idx.into_iter().map(|i| candidates[i].clone()).collect();
    // An effect that leaves more than noise may follow a law the library lacks: its family's
    // curve is fitted in its place, and names the verdict when it explains significantly more.
    // A verdict confounded with others (the speed laws of two pumps on one shaft) has a curve per
    // member: a curve of two quantities may tell them apart (by their loads); the best one counts.
    let mut table = None;
    if let Some(i) = best.filter(|&i| cands[i].kind == "effect" && candidates[i].cost > AT_FLOOR) {
        let members = std::iter::once(i).chain(
            verdict_group
                .iter()
                .filter_map(|m| cands.iter().position(|c| &c.name == m))
                .filter(|&j| j != i && cands[j].kind == "effect" && results[j].is_some()),
        );
        for j in members {
            let f = results[j].as_ref().expect("a significant candidate was fitted");
            match fit_table(problem, &cands[j].name, &f.settings, f.cost, cands[j].free.len(), progress) {
                Ok(Some(t)) => {
                    runs += t.fit.runs + 1;
                    if table.as_ref().is_none_or(|(_, b): &(usize, TableFit)| t.fit.cost < b.fit.cost) {
                        table = Some((j, t));
                    }
                }
                Ok(None) => {}
                Err(e) => progress(&format!("diagnose: no curve for {}: {e}", cands[j].name)),
            }
        }
    }
    if let Some((i, t)) = table {
        let estimate: std::collections::BTreeMap<String, f64> =
            t.free.iter().zip(&t.fit.values).map(|(f, v)| (f.name.clone(), *v)).collect();
        let significant = above_floor && t.significant;
        let c = Candidate {
            name: t.name.clone(),
            kind: "effect",
            implausible: problem.plausible.check(&estimate),
            estimate,
            cost: t.fit.cost,
            explained: if c0 > 1.0 { ((c0 - t.fit.cost) / (c0 - 1.0)).clamp(0.0, 1.0) } else { 0.0 },
            significant,
            confounded_with: Vec::new(),
            refitted: true,
            curve: Some(t.curve),
        };
        if significant {
            progress(&format!(
                "diagnose: the curve {} explains significantly more than {}",
                t.name, cands[i].name
            ));
            verdict = t.name.clone();
            verdict_group = vec![t.name.clone()];
            verdict_fitted = t.name.clone();
            kind = "effect";
            verdict_settings = t.fit.settings.clone();
            verdict_instruments = t.fit.instruments.clone();
            verdict_prediction = Some(t.fit.prediction.clone());
            verdict_implausible = c.implausible.clone();
        }
        let at = sorted.iter().position(|o| o.cost > c.cost).unwrap_or(sorted.len());
        sorted.insert(at, c);
    }
    progress(&format!("diagnose: {runs} FMU runs"));
    let noise = problem.noise();
    Ok(Diagnosis {
        baseline: problem.summary(&baseline),
        noise,
        noise_basis: problem.noise_basis(),
        candidates: sorted,
        verdict,
        verdict_group,
        verdict_fitted,
        verdict_belongs_to: belongs_to(kind),
        verdict_implausible,
        start_values: settings_json(info, &verdict_settings),
        sensors: problem.sensors_json(&verdict_instruments),
        baseline_prediction: baseline,
        verdict_prediction,
        verdict_settings,
        verdict_instruments,
        runs,
    })
}
