//! Bounded Levenberg-Marquardt over effect and plant parameters, and fitting named effects.

use super::fmu_info::{value_of, FmuInfo, VarKind};
use super::problem::{Free, Prediction, Problem, Summary};
use super::sensors::Instrument;
use super::settings::{set, Settings};
use super::stats::f_quantile;

#[derive(Clone, Debug)]
pub struct FitResult {
    pub values: Vec<f64>,
    pub cost: f64,
    /// What the instruments record at the fitted values.
    pub prediction: Prediction,
    /// The plant's outputs at the fitted values (before the instruments).
    pub raw: Prediction,
    /// The start values and the instruments at the fitted values.
    pub settings: Settings,
    pub instruments: Vec<Instrument>,
    /// J^T J of the last Jacobian, for the confidence intervals (`Problem::intervals`).
    pub jtj: Option<nalgebra::DMatrix<f64>>,
    /// Runs of the FMU it took.
    pub runs: usize,
    /// Levenberg-Marquardt's iterations (Jacobians taken) and trial points (accepted or not).
    pub iterations: usize,
    pub trials: usize,
}

/// Whether an effect is a table (a curve): fitted after a verdict of its family, not a candidate
/// of its own (with its shapes flat it is its family's simplest law, a look-alike of it).
pub fn is_table(effect: &str) -> bool {
    let law = effect.rsplit_once('.').map_or(effect, |(_, l)| l);
    crate::physics::effects::TABLES.contains(&law)
}

/// The parameters of `effect` that are not estimated by default (its regularisations).
pub fn fixed_params_of(info: &FmuInfo, effect: &str, fitted: &[Free]) -> Vec<String> {
    let prefix = format!("{effect}.");
    info.variables
        .iter()
        .filter(|v| v.causality == "parameter" && v.kind == VarKind::Real && v.name.starts_with(&prefix))
        .filter(|v| !fitted.iter().any(|f| f.name == v.name))
        .map(|v| v.name.clone())
        .collect()
}

/// When Levenberg-Marquardt stops: after `max_iter` iterations, or when a step lowers the cost
/// by less than the share `rel` (or moves the parameters by less than 1e-6 of their scales).
#[derive(Clone, Copy, Debug)]
pub struct Stop {
    pub max_iter: usize,
    pub rel: f64,
}

/// The forward-difference step of the fit's Jacobian, relative to a parameter's value or scale.
pub const FD_STEP: f64 = 1e-2;

/// The fits that print their results: to 1e-6 of the cost.
pub const PRECISE: Stop = Stop { max_iter: 25, rel: 1e-6 };

/// How many trial points (of ever stronger damping) an iteration of Levenberg-Marquardt tries
/// before it gives up.
const TRIALS: usize = 6;

/// A trial point run ahead of its turn: the point, its run, and the Jacobian's plant columns
/// there when they were run with it.
type Ran = (Vec<f64>, Result<Prediction, String>, Option<Vec<Result<Prediction, String>>>);

/// What runs beside a trial point, on the workers the trial leaves idle.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Speculation {
    /// The Jacobian's plant columns at the trial point (used when it is accepted).
    columns: bool,
    /// The trial points after it (used when it is rejected), at most this many.
    ladder: usize,
}

/// The speculation of a trial batch with `idle` workers for this fit, `columns` plant columns
/// and `left` trial points after this one in the iteration: one run per idle worker, so that the
/// batch takes one round of the workers, as the trial alone would. After an accepted trial the
/// next is likely accepted too (the columns at it come first); after a rejected one, likely
/// rejected again (the trials after it come first): near the minimum an iteration may try all
/// six.
fn speculation(idle: usize, columns: usize, left: usize, rejected: bool) -> Speculation {
    let spare = idle.saturating_sub(1);
    let fits = columns > 0 && columns <= spare;
    if rejected {
        let ladder = left.min(spare);
        Speculation { ladder, columns: fits && columns <= spare - ladder }
    } else {
        Speculation { columns: fits, ladder: left.min(spare - if fits { columns } else { 0 }) }
    }
}

/// A single-shooting fit that leaves more than this (1 = noise only) has stalled, or the law
/// does not fit: multiple shooting (`shooting.rs`) then looks for a start in a wider basin.
pub const STALLED: f64 = 2.0;

/// What multiple shooting found: the values, the segmented fit and its errors over the
/// compared segments (as `Problem::summary` gives them), and how many segments it compared of how
/// many it cut, with their scored windows.
#[derive(Clone, Debug)]
pub struct ShootingOutcome {
    pub values: Vec<f64>,
    /// 95 % intervals of `values` from the segmented fit (NaN for what it did not fit).
    pub intervals: Vec<(f64, f64)>,
    pub restarts: Vec<super::shooting::Restart>,
    pub fit: FitResult,
    pub summary: Summary,
    pub compared: usize,
    pub cut: usize,
    pub windows: Vec<(f64, f64)>,
}

/// Multiple shooting's fit: the plant parameters of `free` (but those the restarts set) fitted
/// over the comparable segments of `p`'s time series (`shooting::prepare`, judged at `start`)
/// from `start`, on top of `settings` and `instruments` (the sensor parameters of `free` stay at
/// their start). None when nothing can be restarted, too few segments can be compared, or
/// nothing of `free` is left to fit.
pub fn fit_segments(
    p: &Problem,
    settings: &Settings,
    instruments: &[Instrument],
    free: &[Free],
    start: &[f64],
    stop: Stop,
) -> Result<Option<ShootingOutcome>, String> {
    let mut ins = instruments.to_vec();
    let mut s = settings.clone();
    for (f, v) in free.iter().zip(start) {
        match &f.sensor {
            Some(sn) => p.set_sensor(&mut ins, sn, *v),
            None => s = set(&s, &f.name, *v),
        }
    }
    let map = super::shooting::restart_map(p)?;
    let mut best: Option<ShootingOutcome> = None;
    for segment in super::shooting::SEGMENTS {
        let Some(sh) = super::shooting::prepare(p, &map, &ins, &s, segment)? else { continue };
        if let Some(ms) = fit_on_segments(p, &sh, &s, free, start, stop)? {
            let done = ms.fit.cost <= STALLED;
            if best.as_ref().is_none_or(|b| ms.fit.cost < b.fit.cost) {
                best = Some(ms);
            }
            if done {
                break;
            }
        }
    }
    Ok(best)
}

/// `fit_segments` over the segments `sh` (prepared for `p`), on top of `s` with `free` at
/// `start` (and `sh`'s instruments).
pub fn fit_on_segments(
    p: &Problem,
    sh: &super::shooting::Shooting,
    s: &Settings,
    free: &[Free],
    start: &[f64],
    stop: Stop,
) -> Result<Option<ShootingOutcome>, String> {
    let fitted: Vec<usize> = (0..free.len())
        .filter(|&i| free[i].sensor.is_none() && !sh.map.iter().any(|r| r.parameter == free[i].name))
        .collect();
    if fitted.is_empty() {
        return Ok(None);
    }
    let sub: Vec<Free> = fitted.iter().map(|&i| free[i].clone()).collect();
    let mut sub_start: Vec<f64> = fitted.iter().map(|&i| start[i]).collect();
    // Which segments can be compared is judged at the start, and once more at the fit, since the
    // effect fitted may be what makes a segment oscillate (a stick-slip); the fit is then redone
    // without such segments.
    let mut sh = sh.clone();
    let mut runs = 2;
    let at_start = sub.iter().zip(&sub_start).fold(s.clone(), |acc, (f, v)| set(&acc, &f.name, *v));
    let keep = sh.comparable(&sh.problem(p), &at_start)?;
    if keep.iter().filter(|k| **k).count() < 2 {
        return Ok(None);
    }
    sh.retain(&keep);
    let mut r;
    let mut judged = 0;
    loop {
        let sp = sh.problem(p);
        r = sp.fit(s, &sp.instruments, &sub, &sub_start, stop, None)?;
        runs += r.runs;
        judged += 1;
        if judged == 2 {
            break;
        }
        let keep = sh.comparable(&sp, &r.settings)?;
        runs += 2;
        if keep.iter().all(|k| *k) || keep.iter().filter(|k| **k).count() < 2 {
            break;
        }
        sh.retain(&keep);
        sub_start = r.values.clone();
    }
    r.runs = runs;
    let sp = sh.problem(p);
    let mut values = start.to_vec();
    let mut intervals = vec![(f64::NAN, f64::NAN); free.len()];
    for ((k, &i), ci) in fitted.iter().enumerate().zip(sp.intervals(&r)) {
        values[i] = r.values[k];
        intervals[i] = ci;
    }
    let summary = sh.summary(p, &sp, &r.prediction);
    Ok(Some(ShootingOutcome {
        values,
        intervals,
        restarts: sh.map.clone(),
        summary,
        compared: sh.experiments.len(),
        cut: sh.cut,
        windows: sh.windows(),
        fit: r,
    }))
}

/// When a single-shooting fit from `start` stalled (cost above `STALLED`): multiple shooting
/// from `start`, then single shooting again from where that led. The refit (when it beats
/// `stalled`) and what multiple shooting found (None when it could not run).
#[allow(clippy::too_many_arguments)]
pub fn refit_by_shooting(
    p: &Problem,
    settings: &Settings,
    instruments: &[Instrument],
    free: &[Free],
    start: &[f64],
    stalled: &FitResult,
    stop: Stop,
    prog: &dyn Fn(&str),
) -> Result<(Option<FitResult>, Option<ShootingOutcome>), String> {
    prog(&format!("fit: cost {:.3} left: multiple shooting over segments of the record", stalled.cost));
    let Some(ms) = fit_segments(p, settings, instruments, free, start, stop)? else {
        return Ok((None, None));
    };
    let at: Vec<String> = free.iter().zip(&ms.values).map(|(f, v)| format!("{} = {v:.4e}", f.name)).collect();
    prog(&format!(
        "fit: cost {:.3} over {} of {} segments ({} runs) at {}; refitting the whole record from there",
        ms.fit.cost,
        ms.compared,
        ms.cut,
        ms.fit.runs,
        at.join(", ")
    ));
    let mut g = p.fit(settings, instruments, free, &ms.values, stop, None)?;
    g.runs += ms.fit.runs;
    Ok(((g.cost < stalled.cost).then_some(g), Some(ms)))
}

impl Problem<'_> {
    /// Bounded Levenberg-Marquardt over `free` from `start`, on top of `settings` and
    /// `instruments`; the finite-difference Jacobian's columns of FMU parameters run in parallel
    /// on the FMU, those of sensor parameters need no run. `start_raw`, when given, is the plant's
    /// output at the start (saves its run). The fit has every worker of the pool to itself
    /// (`fit_on` for one that shares them).
    pub fn fit(
        &self,
        settings: &Settings,
        instruments: &[Instrument],
        free: &[Free],
        start: &[f64],
        stop: Stop,
        start_raw: Option<Prediction>,
    ) -> Result<FitResult, String> {
        self.fit_on(settings, instruments, free, start, stop, start_raw, self.workers)
    }

    /// `fit` with `idle` workers of the pool for this fit (fewer than the pool's when other fits
    /// run on it at the same time; 0 turns speculation off).
    ///
    /// Speculation: a trial point runs in one pool batch with runs that may be needed next, as
    /// many as the idle workers leave room for beside it (`speculation`), so that they cost no
    /// wall time: the Jacobian's plant columns at the trial point (needed when it is accepted:
    /// the next iteration then runs no batch of columns), or the trial points of stronger
    /// damping that follow it (needed when it is rejected: near the minimum most are). With
    /// more columns than idle workers beside the trial they run after it is accepted, as without
    /// speculation: a batch of them would take more rounds of the workers than the trial alone,
    /// which a rejected trial would pay for. The runs are deterministic, so the values, the cost,
    /// the iterations and the trial points are those of the fit without speculation, bit for
    /// bit; `runs` counts the speculative runs too, the wasted ones included. The start's run,
    /// when it is to be made, runs in one batch with the first Jacobian's columns, which need
    /// nothing from it.
    #[allow(clippy::too_many_arguments)]
    pub fn fit_on(
        &self,
        settings: &Settings,
        instruments: &[Instrument],
        free: &[Free],
        start: &[f64],
        stop: Stop,
        start_raw: Option<Prediction>,
        idle: usize,
    ) -> Result<FitResult, String> {
        let with = |x: &[f64]| {
            let mut s = settings.clone();
            for (f, v) in free.iter().zip(x) {
                if f.sensor.is_none() {
                    s = set(&s, &f.name, *v);
                }
            }
            s
        };
        let instruments_at = |x: &[f64]| {
            let mut ins = instruments.to_vec();
            for (f, v) in free.iter().zip(x) {
                if let Some(sn) = &f.sensor {
                    self.set_sensor(&mut ins, sn, *v);
                }
            }
            ins
        };
        let plant_free = free.iter().any(|f| f.sensor.is_none());
        // A hair inside the bounds: FMI's min/max are inclusive, but a parameter declared > 0 is not.
        let clamp = |x: &mut [f64]| {
            for (f, v) in free.iter().zip(x.iter_mut()) {
                let margin = 1e-9 * f.scale;
                *v = v.clamp(f.lo + margin, f.hi - margin);
            }
        };
        let mut x: Vec<f64> = start.to_vec();
        clamp(&mut x);
        // Forward differences of 1 % in scaled units, stepping inwards at an upper bound. Not
        // smaller: the outputs move with a parameter's last digits by the integration error (on
        // hst, 5 % of a 5 kPa sensor's sigma for any change of a parameter), and a 0.1 % step of
        // a small loss drowns in it: its Jacobian is noise, and the fit stalls where it started.
        let steps_at = |x: &[f64]| -> Vec<f64> {
            free.iter()
                .zip(x)
                .map(|(f, v)| {
                    let h = FD_STEP * f.scale.max(v.abs());
                    if v + h > f.hi {
                        -h
                    } else {
                        h
                    }
                })
                .collect()
        };
        let plant: Vec<usize> = (0..free.len()).filter(|&i| free[i].sensor.is_none()).collect();
        // The runs of the Jacobian's plant columns at `x`.
        let column_jobs = |x: &[f64]| -> Vec<Settings> {
            let steps = steps_at(x);
            plant
                .iter()
                .map(|&i| {
                    let mut xi = x.to_vec();
                    xi[i] += steps[i];
                    with(&xi)
                })
                .collect()
        };
        // Whether the last trial point was rejected (then the next batch runs ahead the trials
        // that would follow another rejection).
        let mut rejected = false;
        // The plant columns at `x`, run beside the trial that led to it.
        let mut ahead: Option<Vec<Result<Prediction, String>>> = None;
        let mut runs = 0;
        // Without the start's run given, it runs in one batch with the first Jacobian's columns,
        // which are needed whatever it gives (unless it fails: then the fit fails).
        let mut raw = match start_raw {
            Some(r) => r,
            None => {
                let mut jobs = vec![with(&x)];
                if plant_free && stop.max_iter > 0 {
                    jobs.extend(column_jobs(&x));
                }
                runs += jobs.len();
                let mut out = self.predict_raw_many(&jobs).into_iter();
                let start_raw = out.next().expect("the start's run")?;
                ahead = (jobs.len() > 1).then(|| out.collect());
                start_raw
            }
        };
        let mut pred = self.recorded_by(&raw, &instruments_at(&x));
        let mut r = self.flat_residual(&pred);
        let mut cost: f64 = r.iter().map(|v| v * v).sum();
        let mut lambda = 1e-3;
        let n = free.len();
        // J^T J of the last Jacobian, for the confidence intervals.
        let mut last_jtj: Option<nalgebra::DMatrix<f64>> = None;
        let (mut iterations, mut trials) = (0, 0);
        for _ in 0..stop.max_iter {
            iterations += 1;
            let steps = steps_at(&x);
            let columns = match ahead.take() {
                Some(c) => c,
                None => {
                    let jobs = column_jobs(&x);
                    runs += jobs.len();
                    self.predict_raw_many(&jobs)
                }
            };
            let mut plant_runs = columns.into_iter();
            let ins_x = instruments_at(&x);
            let jac: Vec<Vec<f64>> = (0..n)
                .map(|i| {
                    let mut xi = x.clone();
                    xi[i] += steps[i];
                    let p = if free[i].sensor.is_none() {
                        let raw_i = plant_runs.next().expect("one run per plant column")?;
                        self.recorded_by(&raw_i, &ins_x)
                    } else {
                        self.recorded_by(&raw, &instruments_at(&xi))
                    };
                    Ok(self.flat_residual(&p).iter().zip(&r).map(|(a, b)| (a - b) / steps[i]).collect())
                })
                .collect::<Result<_, String>>()?;
            // Normal equations J^T J d = -J^T r.
            let mut jtj = nalgebra::DMatrix::<f64>::zeros(n, n);
            let mut jtr = nalgebra::DVector::<f64>::zeros(n);
            for i in 0..n {
                jtr[i] = jac[i].iter().zip(&r).map(|(a, b)| a * b).sum();
                for k in 0..=i {
                    let v: f64 = jac[i].iter().zip(&jac[k]).map(|(a, b)| a * b).sum();
                    jtj[(i, k)] = v;
                    jtj[(k, i)] = v;
                }
            }
            last_jtj = Some(jtj.clone());
            // The trial point of damping `lambda` (None when its equations are singular).
            let trial_at = |lambda: f64| -> Option<Vec<f64>> {
                let mut a = jtj.clone();
                for i in 0..n {
                    a[(i, i)] += lambda * jtj[(i, i)].max(1e-30);
                }
                let d = a.lu().solve(&(-&jtr))?;
                let mut trial: Vec<f64> = x.iter().zip(d.iter()).map(|(v, d)| v + d).collect();
                clamp(&mut trial);
                Some(trial)
            };
            let mut improved = false;
            // Trial points run ahead of their turn, in order: (point, its run, the Jacobian's
            // columns there when they were run with it).
            let mut ready: std::collections::VecDeque<Ran> = std::collections::VecDeque::new();
            for attempt in 0..TRIALS {
                if ready.is_empty() {
                    let Some(trial) = trial_at(lambda) else { break };
                    if !plant_free {
                        ready.push_back((trial, Ok(raw.clone()), None));
                    } else {
                        let plan = speculation(idle, plant.len(), TRIALS - attempt - 1, rejected);
                        let mut points = vec![trial];
                        let mut l = lambda;
                        for _ in 0..plan.ladder {
                            // The damping the trials after a rejection take, to the last bit.
                            l *= 8.0;
                            let Some(t) = trial_at(l) else { break };
                            points.push(t);
                        }
                        let mut jobs: Vec<Settings> = points.iter().map(|t| with(t)).collect();
                        if plan.columns {
                            jobs.extend(column_jobs(&points[0]));
                        }
                        runs += jobs.len();
                        let mut out = self.predict_raw_many(&jobs).into_iter();
                        let ran: Vec<Result<Prediction, String>> = out.by_ref().take(points.len()).collect();
                        let mut columns = plan.columns.then(|| out.collect::<Vec<_>>());
                        for (t, run) in points.into_iter().zip(ran) {
                            ready.push_back((t, run, columns.take()));
                        }
                    }
                }
                let (trial, trial_raw, trial_columns) = ready.pop_front().expect("a trial point is ready");
                trials += 1;
                let p = trial_raw.map(|tr| {
                    let p = self.recorded_by(&tr, &instruments_at(&trial));
                    (tr, p)
                });
                rejected = true;
                if let Ok((tr, p)) = p {
                    let rt = self.flat_residual(&p);
                    let ct: f64 = rt.iter().map(|v| v * v).sum();
                    if ct < cost {
                        let rel = (cost - ct) / cost;
                        let moved = trial
                            .iter()
                            .zip(&x)
                            .zip(free)
                            .map(|((a, b), f)| (a - b).abs() / f.scale)
                            .fold(0.0, f64::max);
                        x = trial;
                        ahead = trial_columns;
                        pred = p;
                        raw = tr;
                        r = rt;
                        cost = ct;
                        lambda = (lambda / 5.0).max(1e-9);
                        improved = rel > stop.rel && moved > 1e-6;
                        rejected = false;
                        break;
                    }
                }
                lambda *= 8.0;
            }
            if !improved {
                break;
            }
        }
        let (settings, instruments) = (with(&x), instruments_at(&x));
        Ok(FitResult {
            values: x,
            cost,
            prediction: pred,
            raw,
            settings,
            instruments,
            jtj: last_jtj,
            runs,
            iterations,
            trials,
        })
    }

    /// 95 % intervals of a fit from the Gauss-Newton covariance, with the residual's own
    /// correlation time so that correlated residuals do not pretend to be independent samples,
    /// and Student's t for the degrees of freedom left (a few steady points leave few; none, no
    /// interval: NaN).
    pub fn intervals(&self, f: &FitResult) -> Vec<(f64, f64)> {
        let n = f.values.len();
        let nres = self.flat_residual(&f.prediction).len() as f64;
        let tau = self.correlation_time(&f.prediction);
        let dof = nres / tau - n as f64;
        let mut ci95 = vec![(f64::NAN, f64::NAN); n];
        if let Some(jtj) = f.jtj.as_ref().filter(|_| n > 0 && dof >= 1.0) {
            if let Some(inv) = jtj.clone().try_inverse() {
                // Residuals are scaled so that cost = sum r^2 = mean of squares: one sample weighs 1/nres.
                let s2 = f.cost / (nres - n as f64) * tau;
                let t = f_quantile(0.95, 1.0, dof).sqrt();
                for i in 0..n {
                    let half = t * (inv[(i, i)] * s2).max(0.0).sqrt();
                    ci95[i] = (f.values[i] - half, f.values[i] + half);
                }
            }
        }
        ci95
    }
}

/// One fitted parameter: its value and 95 % confidence interval (NaN when there is none).
#[derive(Clone, Debug, serde::Serialize)]
pub struct Fitted {
    pub name: String,
    pub value: f64,
    pub ci95: [f64; 2],
}

/// The named effects and free parameters fitted on top of the model as it stood.
pub struct FitOutcome {
    pub settings: Settings,
    pub instruments: Vec<Instrument>,
    pub before: Summary,
    /// The errors after the fit: over the whole record, or, when the fit is multiple shooting's
    /// (`shooting`), over the segments it compared.
    pub after: Summary,
    pub parameters: Vec<Fitted>,
    pub before_prediction: Prediction,
    /// The model at the fitted values over the whole record (single shooting).
    pub after_prediction: Prediction,
    pub shooting: Option<ShootingReport>,
}

/// A fit that is multiple shooting's: single shooting stalled above `STALLED`, multiple shooting
/// reached it.
#[derive(Clone, Debug, serde::Serialize)]
pub struct ShootingReport {
    /// The cost over the compared segments (1 = noise only).
    pub cost: f64,
    /// How many segments were compared of how many the record was cut into.
    pub compared: usize,
    pub segments: usize,
    /// The compared segments' scored windows, s.
    pub windows: Vec<(f64, f64)>,
    /// The restarts: (FMU parameter, measured channel, "value" or "slope").
    pub restarts: Vec<(String, String, &'static str)>,
    /// The errors of the same values over the whole record, run once from its start.
    pub single_shooting: Summary,
}

/// Switches the effects `enable` on and fits their parameters and the parameters `free` (plant
/// and sensor parameters) on top of `settings` and `instruments`; when much is left over, the
/// effects' regularising parameters are freed too.
pub fn fit_named(
    p: &Problem,
    settings: &Settings,
    instruments: &[Instrument],
    enable: &[String],
    free: &[String],
    prog: &dyn Fn(&str),
) -> Result<FitOutcome, String> {
    let info = p.info;
    let mut s = settings.clone();
    let mut names: Vec<String> = Vec::new();
    for e in enable {
        let eff = info.effects.iter().find(|x| &x.name == e).ok_or_else(|| {
            format!(
                "--enable {e}: no such effect (the FMU has: {})",
                info.effects.iter().map(|x| x.name.as_str()).collect::<Vec<_>>().join(", ")
            )
        })?;
        s = set(&s, &eff.switch, 1.0);
        // A table with its magnitude set (by the diagnosis) is fitted by its shapes: with the
        // magnitude free too, the scale would be had twice.
        let scaled = is_table(&eff.name) && value_of(info, &s, &eff.magnitude).unwrap_or(0.0) != 0.0;
        names.extend(eff.fit.iter().filter(|n| !(scaled && **n == eff.magnitude)).cloned());
    }
    names.extend(free.iter().cloned());
    names.dedup();
    if names.is_empty() {
        return Err("nothing to fit: name effects with --enable or parameters with --free".into());
    }
    let mut frees: Vec<Free> = Vec::new();
    for n in &names {
        for f in p.frees(n)? {
            if !frees.iter().any(|g| g.name == f.name) {
                frees.push(f);
            }
        }
    }
    let start_of = |f: &Free, s: &Settings| match &f.sensor {
        Some(sn) => p.sensor_value(instruments, sn),
        None => value_of(info, s, &f.name).unwrap_or(0.0),
    };
    // An enabled effect's magnitude at 0 (the library's default while off) starts from its
    // scale: at 0 a friction or a leak has no sensitivity to tell the first step.
    let magnitudes: Vec<&String> = enable
        .iter()
        .filter_map(|e| info.effects.iter().find(|x| &x.name == e).map(|x| &x.magnitude))
        .collect();
    let start: Vec<f64> = frees
        .iter()
        .map(|f| match start_of(f, &s) {
            v if v == 0.0 && magnitudes.contains(&&f.name) => f.scale,
            v => v,
        })
        .collect();
    let before_raw = p.predict_raw_many(std::slice::from_ref(settings)).remove(0)?;
    let before_prediction = p.recorded_by(&before_raw, instruments);
    prog(&format!("fit: {} parameters", frees.len()));
    let mut r = p.fit(&s, instruments, &frees, &start, PRECISE, None)?;
    prog(&format!(
        "fit: cost {} after {} iterations, {} trial points ({} FMU runs)",
        r.cost, r.iterations, r.trials, r.runs
    ));
    // A magnitude started from its scale may start on the far side of a rugged cost (LuGre
    // friction of 100 N on a position servo's jack makes it hunt: cost 1219, and 205 at 1 N)
    // and end worse than the model as it stands, which is that magnitude at 0: then it is
    // fitted again from its lower bound, from where every accepted step is an improvement.
    let before_cost = p.cost(&before_prediction);
    let scaled: Vec<usize> = (0..frees.len()).filter(|&i| start[i] != start_of(&frees[i], &s)).collect();
    if r.cost > before_cost && !scaled.is_empty() {
        let mut low = start.clone();
        for &i in &scaled {
            low[i] = frees[i].lo;
        }
        prog(&format!("fit: cost {:.3} above the model's {before_cost:.3}: again from the magnitudes at their lower bound", r.cost));
        let g = p.fit(&s, instruments, &frees, &low, PRECISE, None)?;
        if g.cost < r.cost {
            r = g;
        }
    }
    let mut shooting = None;
    if r.cost > STALLED {
        let (refit, ms) = refit_by_shooting(p, &s, instruments, &frees, &start, &r, PRECISE, prog)?;
        if let Some(g) = refit {
            r = g;
        }
        shooting = ms.filter(|ms| ms.fit.cost <= STALLED);
    }
    // Multiple shooting at the noise where single shooting is not (a stick-slip whose events
    // shift with the last digit of a parameter, so that even the FMU's own tolerance moves
    // them): the fit is multiple shooting's, and its errors are those over the segments.
    if let Some(ms) = shooting.filter(|_| r.cost > STALLED) {
        let mut settings = s.clone();
        let mut ins = instruments.to_vec();
        for (f, v) in frees.iter().zip(&ms.values) {
            match &f.sensor {
                Some(sn) => p.set_sensor(&mut ins, sn, *v),
                None => settings = set(&settings, &f.name, *v),
            }
        }
        let raw = p.predict_raw_many(std::slice::from_ref(&settings)).remove(0)?;
        let after_prediction = p.recorded_by(&raw, &ins);
        let parameters = frees
            .iter()
            .zip(&ms.values)
            .zip(&ms.intervals)
            .map(|((f, v), ci)| Fitted { name: f.name.clone(), value: *v, ci95: [ci.0, ci.1] })
            .collect();
        let restarts = ms
            .restarts
            .iter()
            .map(|r| (r.parameter.clone(), r.channel.clone(), if r.slope { "slope" } else { "value" }))
            .collect();
        return Ok(FitOutcome {
            settings,
            instruments: ins,
            before: p.summary(&before_prediction),
            after: ms.summary.clone(),
            parameters,
            before_prediction,
            shooting: Some(ShootingReport {
                cost: ms.fit.cost,
                compared: ms.compared,
                segments: ms.cut,
                windows: ms.windows.clone(),
                restarts,
                single_shooting: p.summary(&after_prediction),
            }),
            after_prediction,
        });
    }
    // As in diagnose: when much is left over, the effects' regularising parameters are freed too.
    let fixed: Vec<String> = enable.iter().flat_map(|e| fixed_params_of(info, e, &frees)).collect();
    if r.cost > 2.0 && !fixed.is_empty() {
        let mut wider = frees.clone();
        wider.extend(fixed.iter().map(|n| p.free_regularising(n)).collect::<Result<Vec<_>, _>>()?);
        let mut start = r.values.clone();
        start.extend(fixed.iter().map(|n| value_of(info, &s, n).unwrap_or(0.0)));
        prog(&format!("fit: freeing {} too", fixed.join(", ")));
        let g = p.fit(&s, instruments, &wider, &start, PRECISE, None)?;
        if g.cost < 0.9 * r.cost {
            r = g;
            frees = wider;
        }
    }
    let parameters = frees
        .iter()
        .zip(&r.values)
        .zip(&p.intervals(&r))
        .map(|((f, v), ci)| Fitted { name: f.name.clone(), value: *v, ci95: [ci.0, ci.1] })
        .collect();
    Ok(FitOutcome {
        settings: r.settings,
        instruments: r.instruments,
        before: p.summary(&before_prediction),
        after: p.summary(&r.prediction),
        parameters,
        before_prediction,
        after_prediction: r.prediction,
        shooting: None,
    })
}
