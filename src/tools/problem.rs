//! The least-squares problem every tool works on: the model as it stands, the data it is
//! compared with, the noise floor, and the weighted residual whose squared norm is the cost.

use std::path::Path;

use serde::Serialize;

use super::experiment::{Experiment, Kind};
use super::fmu_info::{value_of, FmuInfo, VarInfo};
use super::metrics::{channel_stats, correlation_time};
use super::pool::Pool;
use super::settings::Settings;

/// The model as it stands and the data it is compared with.
pub struct Problem<'a> {
    pub fmu_path: &'a Path,
    pub info: &'a FmuInfo,
    pub experiment: &'a Experiment,
    /// Start values the model as it stands has (`--set`, and effects added so far).
    pub base: Settings,
    /// Noise sigma per channel: the sensor's (estimated from the data, given or assumed) and,
    /// after `include_numerical_error`, the model's numerical error.
    pub sigma: Vec<f64>,
    pub workers: usize,
    /// Loaded FMUs, one per worker, started at the first run.
    pool: std::sync::OnceLock<Pool<Job>>,
}

/// A pool job: start values, the tolerance (None: the FMU's own), and the operating point (steady
/// experiments run one job per point).
type Job = (Settings, Option<f64>, usize);

/// Outputs of one run at the measurement times, per channel.
pub type Prediction = Vec<Vec<f64>>;

#[derive(Clone, Debug, Serialize)]
pub struct ChannelFit {
    pub rmse: f64,
    pub nrmse: f64,
    pub max_error: f64,
    pub bias: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    pub cost: f64,
    pub channels: std::collections::BTreeMap<String, ChannelFit>,
}

/// A parameter to estimate, with its bounds and the scale of its steps.
#[derive(Clone, Debug)]
pub struct Free {
    pub name: String,
    pub lo: f64,
    pub hi: f64,
    pub scale: f64,
}

impl Problem<'_> {
    pub fn new<'a>(
        fmu_path: &'a Path,
        info: &'a FmuInfo,
        experiment: &'a Experiment,
        base: Settings,
        workers: usize,
    ) -> Problem<'a> {
        // The floor: noise-free data must not make the model's own numerical error (rtol 1e-6)
        // look like a misfit, so sigma is at least 1e-6 of the channel's range.
        let sigma = experiment
            .channels
            .iter()
            .map(|c| {
                let lo = c.measured.iter().cloned().fold(f64::INFINITY, f64::min);
                let hi = c.measured.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
                c.sigma.max(1e-6 * (hi - lo)).max(1e-300)
            })
            .collect();
        Problem { fmu_path, info, experiment, base, sigma, workers, pool: std::sync::OnceLock::new() }
    }

    /// Adds the model's own numerical error to the noise floor: the RMS difference, per channel,
    /// between a run at the FMU's tolerance and one at 1e-9. Without it, data with little noise
    /// (or none) would make integration error look like a missing effect.
    pub fn include_numerical_error(&mut self) -> Result<(), String> {
        let jobs = [(self.base.clone(), None), (self.base.clone(), Some(1e-9))];
        let mut runs = self.predict_with(&jobs).into_iter();
        let (a, b) = (runs.next().expect("two jobs")?, runs.next().expect("two jobs")?);
        for ((s, ya), yb) in self.sigma.iter_mut().zip(&a).zip(&b) {
            let num = (ya.iter().zip(yb).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / ya.len() as f64).sqrt();
            *s = (*s * *s + num * num).sqrt();
        }
        Ok(())
    }

    fn pool(&self) -> &Pool<Job> {
        self.pool.get_or_init(|| {
            let outputs = self.experiment.output_vrs();
            match &self.experiment.kind {
                Kind::Series(series) => {
                    let grid = series.grid.clone();
                    Pool::new(self.fmu_path, self.workers, move |fmu, (s, tol, _): Job| {
                        fmu.run_with_tolerance(&s, &grid, &outputs, tol)
                    })
                }
                Kind::Steady(steady) => {
                    let (steady, file) = (steady.clone(), self.experiment.file.clone());
                    Pool::new(self.fmu_path, self.workers, move |fmu, (s, tol, k): Job| {
                        steady.run_point(fmu, &file, k, &s, &outputs, tol).map(|y| vec![y])
                    })
                }
            }
        })
    }

    /// Runs many settings in parallel; a failed run yields an Err in its place.
    pub fn predict_many(&self, jobs: &[Settings]) -> Result<Vec<Result<Prediction, String>>, String> {
        let jobs: Vec<(Settings, Option<f64>)> = jobs.iter().map(|s| (s.clone(), None)).collect();
        Ok(self.predict_with(&jobs))
    }

    /// Runs (start values, tolerance) jobs in parallel: a time series as one run each, steady
    /// points as one run per point (a job fails with its first failed point).
    fn predict_with(&self, jobs: &[(Settings, Option<f64>)]) -> Vec<Result<Prediction, String>> {
        match &self.experiment.kind {
            Kind::Series(series) => {
                let runs = self.pool().run(jobs.iter().map(|(s, t)| (s.clone(), *t, 0)).collect());
                runs.into_iter().map(|r| r.map(|grid| series.at_measurement_times(&grid))).collect()
            }
            Kind::Steady(steady) => {
                let n = steady.points.len();
                let runs = self
                    .pool()
                    .run(jobs.iter().flat_map(|(s, t)| (0..n).map(move |k| (s.clone(), *t, k))).collect());
                let mut runs = runs.into_iter();
                (0..jobs.len())
                    .map(|_| {
                        // Every point's result is taken before the first error is returned.
                        let rows: Vec<Result<Vec<f64>, String>> =
                            runs.by_ref().take(n).map(|r| r.map(|mut y| y.remove(0))).collect();
                        let rows: Vec<Vec<f64>> = rows.into_iter().collect::<Result<_, _>>()?;
                        Ok((0..self.experiment.channels.len())
                            .map(|c| rows.iter().map(|y| y[c]).collect())
                            .collect())
                    })
                    .collect()
            }
        }
    }

    /// Samples per independent piece of information in the residual of `p`: its correlation time
    /// averaged over the channels for a time series; 1 for steady points, which are independent.
    pub fn correlation_time(&self, p: &Prediction) -> f64 {
        match self.experiment.kind {
            Kind::Series(_) => {
                self.normalized_residual(p).iter().map(|c| correlation_time(c)).sum::<f64>()
                    / self.experiment.channels.len() as f64
            }
            Kind::Steady(_) => 1.0,
        }
    }

    /// The noise sigma per channel, by name.
    pub fn noise(&self) -> std::collections::BTreeMap<String, f64> {
        self.experiment.channels.iter().zip(&self.sigma).map(|(c, s)| (c.name.clone(), *s)).collect()
    }

    /// Where each channel's sensor noise comes from.
    pub fn noise_basis(&self) -> std::collections::BTreeMap<String, String> {
        self.experiment.channels.iter().map(|c| (c.name.clone(), c.sigma_basis.clone())).collect()
    }

    /// Residuals over the noise, per channel.
    pub fn normalized_residual(&self, p: &Prediction) -> Vec<Vec<f64>> {
        self.experiment
            .channels
            .iter()
            .zip(p)
            .zip(&self.sigma)
            .map(|((c, y), s)| c.measured.iter().zip(y).map(|(m, y)| (m - y) / s).collect())
            .collect()
    }

    /// Mean squared normalized residual, averaged over channels: about 1 when only noise is left.
    pub fn cost(&self, p: &Prediction) -> f64 {
        let r = self.normalized_residual(p);
        r.iter().map(|c| c.iter().map(|v| v * v).sum::<f64>() / c.len() as f64).sum::<f64>() / r.len() as f64
    }

    /// The weighted residual as one vector whose squared norm is the cost.
    pub fn flat_residual(&self, p: &Prediction) -> Vec<f64> {
        let r = self.normalized_residual(p);
        let nch = r.len() as f64;
        r.iter()
            .flat_map(|c| {
                let w = 1.0 / (c.len() as f64 * nch).sqrt();
                c.iter().map(move |v| v * w).collect::<Vec<_>>()
            })
            .collect()
    }

    pub fn summary(&self, p: &Prediction) -> Summary {
        let channels = self
            .experiment
            .channels
            .iter()
            .zip(p)
            .map(|(c, y)| {
                let s = channel_stats(&c.measured, y);
                (
                    c.name.clone(),
                    ChannelFit { rmse: s.rmse, nrmse: s.nrmse, max_error: s.max_error, bias: s.bias },
                )
            })
            .collect();
        Summary { cost: self.cost(p), channels }
    }

    /// The free parameter `name` with bounds from the FMU and a step scale.
    pub fn free(&self, name: &str) -> Result<Free, String> {
        let v: &VarInfo =
            self.info.var(name).ok_or_else(|| format!("--free {name}: no such parameter in the FMU"))?;
        if v.causality != "parameter" {
            return Err(format!("--free {name}: is an {}, not a parameter", v.causality));
        }
        let current = value_of(self.info, &self.base, name).unwrap_or(0.0);
        let scale = if current != 0.0 {
            current.abs()
        } else {
            v.start.map(f64::abs).filter(|s| *s > 0.0).unwrap_or(1.0)
        };
        Ok(Free {
            name: name.into(),
            lo: v.min.unwrap_or(f64::NEG_INFINITY),
            hi: v.max.unwrap_or(f64::INFINITY),
            scale,
        })
    }
}
