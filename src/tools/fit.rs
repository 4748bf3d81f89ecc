//! Bounded Levenberg-Marquardt over effect and plant parameters, and fitting named effects.

use super::fmu_info::{value_of, FmuInfo, VarKind};
use super::problem::{Free, Prediction, Problem, Summary};
use super::settings::{set, Settings};
use super::stats::f_quantile;

#[derive(Clone, Debug)]
pub struct FitResult {
    pub values: Vec<f64>,
    pub cost: f64,
    pub prediction: Prediction,
    /// 95 % confidence intervals.
    pub ci95: Vec<(f64, f64)>,
    /// Runs of the FMU it took.
    pub runs: usize,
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

impl Problem<'_> {
    /// Bounded Levenberg-Marquardt over `free` from `start`, on top of `settings`; finite-difference
    /// Jacobians run in parallel on the FMU.
    pub fn fit(
        &self,
        settings: &Settings,
        free: &[Free],
        start: &[f64],
        max_iter: usize,
    ) -> Result<FitResult, String> {
        let with = |x: &[f64]| {
            let mut s = settings.clone();
            for (f, v) in free.iter().zip(x) {
                s = set(&s, &f.name, *v);
            }
            s
        };
        // A hair inside the bounds: FMI's min/max are inclusive, but a parameter declared > 0 is not.
        let clamp = |x: &mut [f64]| {
            for (f, v) in free.iter().zip(x.iter_mut()) {
                let margin = 1e-9 * f.scale;
                *v = v.clamp(f.lo + margin, f.hi - margin);
            }
        };
        let mut x: Vec<f64> = start.to_vec();
        clamp(&mut x);
        let mut runs = 0;
        let first = self.predict_many(&[with(&x)])?.remove(0)?;
        runs += 1;
        let mut pred = first;
        let mut r = self.flat_residual(&pred);
        let mut cost: f64 = r.iter().map(|v| v * v).sum();
        let mut lambda = 1e-3;
        let n = free.len();
        // J^T J of the last Jacobian, for the confidence intervals.
        let mut last_jtj: Option<nalgebra::DMatrix<f64>> = None;
        for _ in 0..max_iter {
            // Forward differences in scaled units, stepping inwards at an upper bound.
            let steps: Vec<f64> = free
                .iter()
                .zip(&x)
                .map(|(f, v)| {
                    let h = 1e-3 * f.scale.max(v.abs());
                    if v + h > f.hi {
                        -h
                    } else {
                        h
                    }
                })
                .collect();
            let jobs: Vec<Settings> = (0..n)
                .map(|i| {
                    let mut xi = x.clone();
                    xi[i] += steps[i];
                    with(&xi)
                })
                .collect();
            let preds = self.predict_many(&jobs)?;
            runs += n;
            let jac: Vec<Vec<f64>> = preds
                .into_iter()
                .zip(&steps)
                .map(|(p, h)| {
                    let p = p?;
                    Ok(self.flat_residual(&p).iter().zip(&r).map(|(a, b)| (a - b) / h).collect())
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
            let mut improved = false;
            for _ in 0..6 {
                let mut a = jtj.clone();
                for i in 0..n {
                    a[(i, i)] += lambda * jtj[(i, i)].max(1e-30);
                }
                let Some(d) = a.lu().solve(&(-&jtr)) else { break };
                let mut trial: Vec<f64> = x.iter().zip(d.iter()).map(|(v, d)| v + d).collect();
                clamp(&mut trial);
                let p = self.predict_many(&[with(&trial)])?.remove(0);
                runs += 1;
                if let Ok(p) = p {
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
                        pred = p;
                        r = rt;
                        cost = ct;
                        lambda = (lambda / 5.0).max(1e-9);
                        improved = rel > 1e-6 && moved > 1e-6;
                        break;
                    }
                }
                lambda *= 8.0;
            }
            if !improved {
                break;
            }
        }
        // 95 % intervals from the Gauss-Newton covariance, with the residual's own correlation
        // time so that correlated residuals do not pretend to be independent samples, and
        // Student's t for the degrees of freedom left (a few steady points leave few; none, no interval).
        let nres = r.len() as f64;
        let tau = self.correlation_time(&pred);
        let dof = nres / tau - n as f64;
        let mut ci95 = vec![(f64::NAN, f64::NAN); n];
        if let Some(jtj) = last_jtj.filter(|_| n > 0 && dof >= 1.0) {
            if let Some(inv) = jtj.try_inverse() {
                // Residuals are scaled so that cost = sum r^2 = mean of squares: one sample weighs 1/nres.
                let s2 = cost / (nres - n as f64) * tau;
                let t = f_quantile(0.95, 1.0, dof).sqrt();
                for i in 0..n {
                    let half = t * (inv[(i, i)] * s2).max(0.0).sqrt();
                    ci95[i] = (x[i] - half, x[i] + half);
                }
            }
        }
        Ok(FitResult { values: x, cost, prediction: pred, ci95, runs })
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
    pub before: Summary,
    pub after: Summary,
    pub parameters: Vec<Fitted>,
    pub before_prediction: Prediction,
    pub after_prediction: Prediction,
}

/// Switches the effects `enable` on and fits their parameters and the parameters `free` on top of
/// `settings`; when much is left over, the effects' regularising parameters are freed too.
pub fn fit_named(
    p: &Problem,
    settings: &Settings,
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
        names.extend(eff.fit.iter().cloned());
    }
    names.extend(free.iter().cloned());
    names.dedup();
    if names.is_empty() {
        return Err("nothing to fit: name effects with --enable or parameters with --free".into());
    }
    let frees = names.iter().map(|n| p.free(n)).collect::<Result<Vec<_>, _>>()?;
    let start: Vec<f64> = names.iter().map(|n| value_of(info, &s, n).unwrap_or(0.0)).collect();
    let before_prediction = p.predict_many(std::slice::from_ref(settings))?.remove(0)?;
    prog(&format!("fit: {} parameters", names.len()));
    let mut r = p.fit(&s, &frees, &start, 25)?;
    let mut frees = frees;
    // As in diagnose: when much is left over, the effects' regularising parameters are freed too.
    let fixed: Vec<String> = enable.iter().flat_map(|e| fixed_params_of(info, e, &frees)).collect();
    if r.cost > 2.0 && !fixed.is_empty() {
        let mut wider = frees.clone();
        wider.extend(fixed.iter().map(|n| p.free(n)).collect::<Result<Vec<_>, _>>()?);
        let mut start = r.values.clone();
        start.extend(fixed.iter().map(|n| value_of(info, &s, n).unwrap_or(0.0)));
        prog(&format!("fit: freeing {} too", fixed.join(", ")));
        let g = p.fit(&s, &wider, &start, 25)?;
        if g.cost < 0.9 * r.cost {
            r = g;
            frees = wider;
        }
    }
    for (f, v) in frees.iter().zip(&r.values) {
        s = set(&s, &f.name, *v);
    }
    let parameters = frees
        .iter()
        .zip(&r.values)
        .zip(&r.ci95)
        .map(|((f, v), ci)| Fitted { name: f.name.clone(), value: *v, ci95: [ci.0, ci.1] })
        .collect();
    Ok(FitOutcome {
        settings: s,
        before: p.summary(&before_prediction),
        after: p.summary(&r.prediction),
        parameters,
        before_prediction,
        after_prediction: r.prediction,
    })
}
