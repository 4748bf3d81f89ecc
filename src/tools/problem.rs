//! The least-squares problem every tool works on: the model as it stands (the plant's start values
//! and the instruments of each file), the measurements it is compared with (one or several files),
//! the noise floor, and the weighted residual whose squared norm is the cost.

use std::collections::BTreeMap;
use std::path::Path;

use serde::Serialize;

use super::experiment::{Experiment, Kind, ESTIMATED};
use super::fmu_info::{value_of, FmuInfo, VarInfo};
use super::metrics::{channel_stats, correlation_time, noise_model, NoiseModel};
use super::plausible::Plausible;
use super::pool::{on_threads, Pool};
use super::sensors::{Instrument, Param, SensorName, Target, MAX_TIME};
use super::settings::{set_all, Settings};

/// The tolerance of the reference run that measures the model's numerical error: 100x below the
/// FMUs' default 1e-6, so the reference's own error adds ~2 % to the estimate (base cycle: 2.4 %
/// against a run at 1e-9), at half the cost of a run at 1e-9 (0.43 s against 0.81 s for 20 s).
pub const REFERENCE_RTOL: f64 = 1e-8;

/// How far a freed regularising parameter may move from its value, as a factor either way.
pub const REGULARISING_SPAN: f64 = 10.0;

/// The model as it stands and the data it is compared with.
pub struct Problem<'a> {
    pub fmu_path: &'a Path,
    pub info: &'a FmuInfo,
    pub experiments: &'a [Experiment],
    /// Start values the model as it stands has (`--set`, and effects added so far).
    pub base: Settings,
    /// The instruments as they stand, one per file: given in the data (`# sensor:`), by
    /// `--sensor`, or found so far.
    pub instruments: Vec<Instrument>,
    /// One instrument for every file (`--shared-sensors`): a sensor parameter is then one value.
    pub shared_sensors: bool,
    /// Noise sigma per file and channel: the sensor's (estimated from the data, given or assumed)
    /// and, after `include_numerical_error`, the model's numerical error.
    pub sigma: Vec<Vec<f64>>,
    /// Where each sigma comes from, per file and channel.
    pub basis: Vec<Vec<String>>,
    /// The noise model of each estimated channel, per file (None: given or assumed).
    pub noise_models: Vec<Vec<Option<NoiseModel>>>,
    /// Sensor parameters that were given (`--sensor`, `# sensor:`): known, so not candidates.
    pub fixed_sensors: Vec<SensorName>,
    /// The plant's outputs of the model as it stands, once run.
    pub base_raw: Option<Prediction>,
    /// Whether the model's numerical error is still to be added to `sigma` by the first to run
    /// the model as it stands (`Setup::problem_deferred`): diagnose runs it with its probes.
    pub numerical_error_pending: bool,
    /// The plausible range of every plant parameter, around the model as the user stated it
    /// (not as a round of `improve` left it).
    pub plausible: Plausible,
    pub workers: usize,
    /// Start values per file on top of every job's (the states a segment of multiple shooting
    /// restarts from, `shooting.rs`); empty for a problem over whole files.
    pub restarts: Vec<Settings>,
    /// Loaded FMUs, one per worker, started at the first run.
    pool: std::sync::OnceLock<Pool<Job>>,
}

/// A pool job: start values, the tolerance (None: the FMU's own), the file and the operating
/// point (steady experiments run one job per point).
type Job = (Settings, Option<f64>, usize, usize);

/// One file's values per channel at its measurement times (or operating points).
pub type Channels = Vec<Vec<f64>>;

/// Outputs of one run, per file.
pub type Prediction = Vec<Channels>;

#[derive(Clone, Debug, Serialize)]
pub struct ChannelFit {
    /// The channel's SI unit (of rmse, max_error and bias).
    pub unit: String,
    pub rmse: f64,
    pub nrmse: f64,
    pub max_error: f64,
    pub bias: f64,
}

/// One file's errors.
#[derive(Clone, Debug, Serialize)]
pub struct FileSummary {
    pub file: String,
    pub cost: f64,
    pub channels: BTreeMap<String, ChannelFit>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    pub cost: f64,
    /// Per channel; with several files the names carry the file, `CH@N`.
    pub channels: BTreeMap<String, ChannelFit>,
    /// Per file (one entry for one file).
    pub files: Vec<FileSummary>,
}

/// A parameter to estimate, with its bounds and the scale of its steps: an FMU parameter, or a
/// sensor parameter (which needs no FMU run).
#[derive(Clone, Debug)]
pub struct Free {
    pub name: String,
    pub lo: f64,
    pub hi: f64,
    pub scale: f64,
    pub sensor: Option<SensorName>,
}

impl Problem<'_> {
    pub fn new<'a>(
        fmu_path: &'a Path,
        info: &'a FmuInfo,
        experiments: &'a [Experiment],
        base: Settings,
        workers: usize,
    ) -> Problem<'a> {
        // The floor: noise-free data must not make the model's own numerical error (rtol 1e-6)
        // look like a misfit, so sigma is at least 1e-6 of the channel's range.
        let sigma = experiments
            .iter()
            .map(|e| {
                e.channels
                    .iter()
                    .map(|c| {
                        let (lo, hi) = span(&c.measured);
                        c.sigma.max(1e-6 * (hi - lo)).max(1e-300)
                    })
                    .collect()
            })
            .collect();
        let instruments = experiments.iter().map(|e| e.instrument.clone()).collect();
        let basis =
            experiments.iter().map(|e| e.channels.iter().map(|c| c.sigma_basis.clone()).collect()).collect();
        let noise_models = experiments.iter().map(|e| vec![None; e.channels.len()]).collect();
        let plausible = stated_ranges(info, &base, experiments);
        Problem {
            fmu_path,
            info,
            experiments,
            base,
            instruments,
            shared_sensors: false,
            sigma,
            basis,
            noise_models,
            fixed_sensors: experiments.iter().flat_map(|e| e.fixed_sensors.clone()).collect(),
            base_raw: None,
            numerical_error_pending: false,
            plausible,
            workers,
            restarts: vec![Settings::new(); experiments.len()],
            pool: std::sync::OnceLock::new(),
        }
    }

    /// Adds the model's own numerical error to the noise floor: the RMS difference, per channel,
    /// between a run at the FMU's tolerance and one at `REFERENCE_RTOL`. Without it, data with little noise
    /// (or none) would make integration error look like a missing effect. Returns the run at the
    /// FMU's tolerance (the plant's outputs, before the instruments).
    pub fn include_numerical_error(&mut self) -> Result<Prediction, String> {
        Ok(self.include_numerical_error_with(&[])?.0)
    }

    /// `include_numerical_error`, with the plant's outputs for the settings `extra` run in the
    /// same batch: the reference run takes about four times as long as one at the FMU's
    /// tolerance, and other runs fill the workers beside it. Returns the run at the FMU's
    /// tolerance and those of `extra` (a failed one an Err in its place).
    pub fn include_numerical_error_with(
        &mut self,
        extra: &[Settings],
    ) -> Result<(Prediction, Vec<Result<Prediction, String>>), String> {
        // The reference first: the longest run starts first, and the others share the workers.
        let mut jobs = vec![(self.base.clone(), Some(REFERENCE_RTOL)), (self.base.clone(), None)];
        jobs.extend(extra.iter().map(|s| (s.clone(), None)));
        let mut runs = self.predict_with(&jobs).into_iter();
        let (b, a) = (runs.next().expect("the reference run"), runs.next().expect("the run"));
        let (a, b) = (a?, b?);
        self.estimate_noise(&a);
        for ((sig, fa), fb) in self.sigma.iter_mut().zip(&a).zip(&b) {
            for ((s, ya), yb) in sig.iter_mut().zip(fa).zip(fb) {
                let num =
                    (ya.iter().zip(yb).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / ya.len() as f64).sqrt();
                *s = (*s * *s + num * num).sqrt();
            }
        }
        self.base_raw = Some(a.clone());
        self.numerical_error_pending = false;
        Ok((a, runs.collect()))
    }

    /// The noise of every channel whose sigma is estimated (a time series without a given one),
    /// as a noise model of the residual of the model as it stands (`raw`, the plant's outputs):
    /// the model removes the plant's own signal, which would otherwise pass for noise where it
    /// bends fast. White or coloured (AR(1)), see `noise_model`.
    fn estimate_noise(&mut self, raw: &Prediction) {
        let recorded = self.recorded(raw);
        // The channels' noise models are independent of each other (and each a pass of sorts
        // over lags 1 to 64): one thread per channel, as many at once as there are workers.
        let mut estimated: Vec<(usize, usize)> = Vec::new();
        for (f, e) in self.experiments.iter().enumerate() {
            if !matches!(e.kind, Kind::Series(_)) {
                continue;
            }
            for (c, ch) in e.channels.iter().enumerate() {
                if ch.sigma_basis == ESTIMATED {
                    estimated.push((f, c));
                }
            }
        }
        let (recorded, experiments) = (&recorded, self.experiments);
        let models: Vec<NoiseModel> = on_threads(estimated.clone(), self.workers, |(f, c)| {
            let ch = &experiments[f].channels[c];
            let r: Vec<f64> = ch.measured.iter().zip(&recorded[f][c]).map(|(m, y)| m - y).collect();
            noise_model(&r)
        });
        for (&(f, c), n) in estimated.iter().zip(models) {
            if !(n.sigma > 0.0 && n.sigma.is_finite()) {
                continue;
            }
            let (lo, hi) = span(&self.experiments[f].channels[c].measured);
            self.sigma[f][c] = n.sigma.max(1e-6 * (hi - lo)).max(1e-300);
            self.noise_models[f][c] = Some(n);
            self.basis[f][c] = if n.phi == 0.0 {
                "estimated from the residual: white (robust spread of second differences at lags 1 to 64)"
                    .to_string()
            } else {
                format!(
                    "estimated from the residual: coloured, AR(1) with {:.3} from one sample to the next \
                     (correlation time {:.3} samples; robust spread of second differences at lags 1 to 64)",
                    n.phi,
                    n.correlation_time()
                )
            };
        }
    }

    fn pool(&self) -> &Pool<Job> {
        self.pool.get_or_init(|| {
            let files: Vec<(Vec<u32>, Kind, std::path::PathBuf)> =
                self.experiments.iter().map(|e| (e.output_vrs(), e.kind.clone(), e.file.clone())).collect();
            let restarts = self.restarts.clone();
            Pool::new(self.fmu_path, self.workers, move |fmu, (s, tol, f, k): Job| {
                let (outputs, kind, file) = &files[f];
                let s = if restarts[f].is_empty() { s } else { set_all(&s, &restarts[f]) };
                match kind {
                    Kind::Series(series) => fmu.run_with_tolerance(&s, &series.grid, outputs, tol),
                    Kind::Steady(steady) => steady.run_point(fmu, file, k, &s, outputs, tol).map(|y| vec![y]),
                }
            })
        })
    }

    /// The plant's outputs (before the instruments) for many settings, in parallel; a failed run
    /// yields an Err in its place.
    pub fn predict_raw_many(&self, jobs: &[Settings]) -> Vec<Result<Prediction, String>> {
        let jobs: Vec<(Settings, Option<f64>)> = jobs.iter().map(|s| (s.clone(), None)).collect();
        self.predict_with(&jobs)
    }

    /// What the instruments as they stand record, for many settings, in parallel.
    pub fn predict_many(&self, jobs: &[Settings]) -> Result<Vec<Result<Prediction, String>>, String> {
        Ok(self.predict_raw_many(jobs).into_iter().map(|r| r.map(|raw| self.recorded(&raw))).collect())
    }

    /// What the instruments as they stand record of the plant's outputs `raw`.
    pub fn recorded(&self, raw: &Prediction) -> Prediction {
        self.recorded_by(raw, &self.instruments)
    }

    /// What the instruments `instruments` (one per file) record of the plant's outputs `raw`.
    pub fn recorded_by(&self, raw: &Prediction, instruments: &[Instrument]) -> Prediction {
        self.experiments
            .iter()
            .zip(raw)
            .zip(instruments)
            .map(|((e, r), ins)| {
                let names: Vec<String> = e.channels.iter().map(|c| c.name.clone()).collect();
                let time = match &e.kind {
                    Kind::Series(s) => Some(s.time.as_slice()),
                    Kind::Steady(_) => None,
                };
                ins.apply(time, &names, r)
            })
            .collect()
    }

    /// Runs (start values, tolerance) jobs in parallel, every file: a time series as one run
    /// each, steady points as one run per point (a job fails with its first failed point).
    fn predict_with(&self, jobs: &[(Settings, Option<f64>)]) -> Vec<Result<Prediction, String>> {
        let mut pool_jobs = Vec::new();
        for (s, t) in jobs {
            for (f, e) in self.experiments.iter().enumerate() {
                let points = match &e.kind {
                    Kind::Series(_) => 1,
                    Kind::Steady(st) => st.points.len(),
                };
                pool_jobs.extend((0..points).map(|k| (s.clone(), *t, f, k)));
            }
        }
        let mut runs = self.pool().run(pool_jobs).into_iter();
        (0..jobs.len())
            .map(|_| {
                // Every file's and point's result is taken before the first error is returned.
                let files: Vec<Result<Channels, String>> = self
                    .experiments
                    .iter()
                    .map(|e| match &e.kind {
                        Kind::Series(series) => runs
                            .next()
                            .expect("one run per file")
                            .map(|grid| series.at_measurement_times(&grid)),
                        Kind::Steady(steady) => {
                            let n = steady.points.len();
                            let rows: Vec<Result<Vec<f64>, String>> =
                                runs.by_ref().take(n).map(|r| r.map(|mut y| y.remove(0))).collect();
                            let rows: Vec<Vec<f64>> = rows.into_iter().collect::<Result<_, _>>()?;
                            Ok((0..e.channels.len()).map(|c| rows.iter().map(|y| y[c]).collect()).collect())
                        }
                    })
                    .collect();
                files.into_iter().collect()
            })
            .collect()
    }

    /// Samples per independent piece of information in the residual of `p`: its correlation time
    /// averaged over the channels for a time series; 1 for steady points, which are independent.
    pub fn correlation_time(&self, p: &Prediction) -> f64 {
        let r = self.normalized_residual(p);
        let mut taus = Vec::new();
        for (e, rf) in self.experiments.iter().zip(&r) {
            for c in rf {
                taus.push(match e.kind {
                    Kind::Series(_) => correlation_time(c),
                    Kind::Steady(_) => 1.0,
                });
            }
        }
        taus.iter().sum::<f64>() / taus.len() as f64
    }

    /// The SI unit of a named quantity: an FMU variable, a measured channel or series (`p_A@2`),
    /// or a sensor parameter (an offset in its channel's unit, a gain in 1, a lag or delay in s);
    /// "" when unknown.
    pub fn unit_of(&self, name: &str) -> String {
        if name.starts_with("sensor.") {
            return match SensorName::parse(name).map(|s| s.target) {
                Ok(Target::Channel(ch, Param::Offset)) => self.unit_of(&ch),
                Ok(Target::Channel(_, Param::Gain)) => "1".into(),
                Ok(_) => "s".into(),
                Err(_) => String::new(),
            };
        }
        let base = name.rsplit_once('@').map_or(name, |(b, _)| b);
        if let Some(v) = self.info.var(base) {
            return v.unit.clone();
        }
        self.experiments
            .iter()
            .flat_map(|e| &e.channels)
            .find(|c| c.name == base)
            .map_or(String::new(), |c| c.unit.clone())
    }

    /// Each measured series' name: the channel's, with `@N` for file N when there are several.
    pub fn series_names(&self) -> Vec<Vec<String>> {
        let several = self.experiments.len() > 1;
        self.experiments
            .iter()
            .enumerate()
            .map(|(f, e)| {
                e.channels
                    .iter()
                    .map(|c| if several { format!("{}@{}", c.name, f + 1) } else { c.name.clone() })
                    .collect()
            })
            .collect()
    }

    /// The noise sigma per series, by name.
    pub fn noise(&self) -> BTreeMap<String, f64> {
        self.series_names().into_iter().flatten().zip(self.sigma.iter().flatten().copied()).collect()
    }

    /// Where each series' sensor noise comes from.
    pub fn noise_basis(&self) -> BTreeMap<String, String> {
        self.series_names().into_iter().flatten().zip(self.basis.iter().flatten().cloned()).collect()
    }

    /// Residuals over the noise, per file and channel.
    pub fn normalized_residual(&self, p: &Prediction) -> Vec<Vec<Vec<f64>>> {
        self.experiments
            .iter()
            .zip(p)
            .zip(&self.sigma)
            .map(|((e, pf), sf)| {
                e.channels
                    .iter()
                    .zip(pf)
                    .zip(sf)
                    .map(|((c, y), s)| c.measured.iter().zip(y).map(|(m, y)| (m - y) / s).collect())
                    .collect()
            })
            .collect()
    }

    /// Mean squared normalized residual, averaged over the series (every channel of every file):
    /// about 1 when only noise is left.
    pub fn cost(&self, p: &Prediction) -> f64 {
        let r = self.normalized_residual(p);
        let per: Vec<f64> =
            r.iter().flatten().map(|c| c.iter().map(|v| v * v).sum::<f64>() / c.len() as f64).collect();
        per.iter().sum::<f64>() / per.len() as f64
    }

    /// The weighted residual as one vector whose squared norm is the cost.
    pub fn flat_residual(&self, p: &Prediction) -> Vec<f64> {
        let r = self.normalized_residual(p);
        let series = r.iter().map(Vec::len).sum::<usize>() as f64;
        r.iter()
            .flatten()
            .flat_map(|c| {
                let w = 1.0 / (c.len() as f64 * series).sqrt();
                c.iter().map(move |v| v * w).collect::<Vec<_>>()
            })
            .collect()
    }

    pub fn summary(&self, p: &Prediction) -> Summary {
        let names = self.series_names();
        let mut channels = BTreeMap::new();
        let mut files = Vec::new();
        for (((e, pf), sf), nf) in self.experiments.iter().zip(p).zip(&self.sigma).zip(&names) {
            let mut own = BTreeMap::new();
            let mut cost = 0.0;
            for (((c, y), s), n) in e.channels.iter().zip(pf).zip(sf).zip(nf) {
                let st = channel_stats(&c.measured, y);
                let fit = ChannelFit {
                    unit: c.unit.clone(),
                    rmse: st.rmse,
                    nrmse: st.nrmse,
                    max_error: st.max_error,
                    bias: st.bias,
                };
                cost += (st.rmse / s).powi(2) / e.channels.len() as f64;
                own.insert(c.name.clone(), fit.clone());
                channels.insert(n.clone(), fit);
            }
            files.push(FileSummary { file: e.file.display().to_string(), cost, channels: own });
        }
        Summary { cost: self.cost(p), channels, files }
    }

    /// The free parameter `name` with bounds and a step scale: an FMU parameter, or a sensor
    /// parameter of one file (`@N`) or of every file.
    pub fn free(&self, name: &str) -> Result<Free, String> {
        if name.starts_with("sensor.") {
            return self.free_sensor(SensorName::parse(name)?);
        }
        let v: &VarInfo =
            self.info.var(name).ok_or_else(|| format!("--free {name}: no such parameter in the FMU"))?;
        if v.causality != "parameter" {
            return Err(format!("--free {name}: is an {}, not a parameter", v.causality));
        }
        let current = value_of(self.info, &self.base, name).unwrap_or(0.0);
        let scale = if current != 0.0 {
            current.abs()
        } else {
            v.start.map(f64::abs).filter(|s| *s > 0.0).unwrap_or_else(|| zero_scale(&v.unit))
        };
        let (lo, hi) = v.range();
        Ok(Free { name: name.into(), lo, hi, scale, sensor: None })
    }

    /// An effect's regularising parameter (a smoothing velocity, say) freed to fit a law the
    /// library's form does not quite match: within a decade of its value as it stands (and its
    /// min/max). Below that the smoothing becomes a jump the solver crawls across: unbounded, one
    /// refit of cylinder_pressure_friction on a Coulomb measurement took 76 s of 89.
    pub fn free_regularising(&self, name: &str) -> Result<Free, String> {
        let mut f = self.free(name)?;
        let current = value_of(self.info, &self.base, name).unwrap_or(0.0).abs();
        if current > 0.0 {
            f.lo = f.lo.max(current / REGULARISING_SPAN);
            f.hi = f.hi.min(current * REGULARISING_SPAN);
        }
        Ok(f)
    }

    /// The parameters `name` frees: one, or for a sensor parameter named without a file, one per
    /// file (unless the sensors are shared).
    pub fn frees(&self, name: &str) -> Result<Vec<Free>, String> {
        if !name.starts_with("sensor.") {
            return Ok(vec![self.free(name)?]);
        }
        let s = SensorName::parse(name).map_err(|e| format!("--free {e}"))?;
        if s.file.is_some() || self.shared_sensors || self.experiments.len() == 1 {
            return Ok(vec![self.free_sensor(s)?]);
        }
        (0..self.experiments.len())
            .map(|f| self.free_sensor(SensorName { file: Some(f), ..s.clone() }))
            .collect()
    }

    /// A sensor parameter: its bounds, and the scale of its steps from the channel's noise.
    pub fn free_sensor(&self, s: SensorName) -> Result<Free, String> {
        let name = s.display();
        let files: Vec<usize> = match s.file {
            Some(f) if f >= self.experiments.len() => {
                return Err(format!("{name}: there are {} data files", self.experiments.len()))
            }
            Some(f) => vec![f],
            None => (0..self.experiments.len()).collect(),
        };
        let (lo, hi, scale) = match &s.target {
            Target::Delay => {
                if files.iter().any(|&f| matches!(self.experiments[f].kind, Kind::Steady(_))) {
                    return Err(format!("{name}: steady-state points have no delay"));
                }
                (0.0, MAX_TIME, 1e-3)
            }
            Target::Channel(ch, p) => {
                let mut range: f64 = 0.0;
                let mut sigma = f64::INFINITY;
                for &f in &files {
                    let e = &self.experiments[f];
                    let c = e.channels.iter().position(|c| &c.name == ch).ok_or_else(|| {
                        format!(
                            "{name}: \"{ch}\" is not a measured channel (measured: {})",
                            e.channels.iter().map(|c| c.name.as_str()).collect::<Vec<_>>().join(", ")
                        )
                    })?;
                    let (lo, hi) = span(&e.channels[c].measured);
                    range = range.max(hi - lo).max(lo.abs()).max(hi.abs());
                    sigma = sigma.min(self.sigma[f][c]);
                    if *p == Param::Tau && matches!(e.kind, Kind::Steady(_)) {
                        return Err(format!("{name}: steady-state points have no lag"));
                    }
                }
                match p {
                    Param::Offset => (-range.max(sigma), range.max(sigma), 10.0 * sigma),
                    Param::Gain => (0.5, 2.0, 0.01),
                    Param::Tau => (0.0, MAX_TIME, 1e-3),
                }
            }
        };
        Ok(Free { name, lo, hi, scale, sensor: Some(s) })
    }

    /// The sensor parameter's value in `instruments` (of its file; of the first for every file).
    pub fn sensor_value(&self, instruments: &[Instrument], s: &SensorName) -> f64 {
        instruments[s.file.unwrap_or(0)].get(&s.target)
    }

    /// `instruments` with the sensor parameter set (in its file, or in every file).
    pub fn set_sensor(&self, instruments: &mut [Instrument], s: &SensorName, v: f64) {
        match s.file {
            Some(f) => instruments[f].set(&s.target, v),
            None => instruments.iter_mut().for_each(|i| i.set(&s.target, v)),
        }
    }

    /// The instruments as JSON: every parameter that is not an ideal instrument's, by name (with
    /// `@N` when there are several files and their sensors are not shared).
    pub fn sensors_json(&self, instruments: &[Instrument]) -> serde_json::Map<String, serde_json::Value> {
        let mut m = serde_json::Map::new();
        let per_file = self.experiments.len() > 1 && !self.shared_sensors;
        for (f, ins) in instruments.iter().enumerate() {
            if f > 0 && !per_file {
                break;
            }
            for (t, v) in ins.non_ideal() {
                let name = SensorName { target: t, file: per_file.then_some(f) }.display();
                m.insert(name, serde_json::json!(v));
            }
        }
        m
    }
}

/// The plausible ranges by kind around `base`, with those the data files state (`# plausible:`).
pub fn stated_ranges(info: &FmuInfo, base: &Settings, experiments: &[Experiment]) -> Plausible {
    let mut p = Plausible::of(info, base);
    for (name, lo, hi, at) in experiments.iter().flat_map(|e| &e.plausible) {
        p.state(info, base, name, *lo, *hi, at);
    }
    p
}

/// The scale of a parameter whose value is 0 (an effect's magnitude while it is off): a
/// millionth of its unit's physical limit (`meta::units::LIMITS`): 100 N of friction, 1e-12
/// m3/(s Pa) of leakage, 1 N m of torque; a probe at a tenth of it is small, and linear.
pub fn zero_scale(unit: &str) -> f64 {
    1e-6 * crate::meta::units::limit(unit)
}

/// (min, max) of the values.
pub fn span(v: &[f64]) -> (f64, f64) {
    let lo = v.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = v.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    (lo, hi)
}
