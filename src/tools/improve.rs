//! `improve`: diagnose, fit the verdict together with what was found before, and repeat until the
//! verdict is `none` (or the rounds run out).

use std::path::Path;

use serde::Serialize;

use super::diagnosis::{diagnose, Diagnosis, Options};
use super::experiment::Experiment;
use super::fit::{fit_named, Fitted};
use super::fmu_info::FmuInfo;
use super::problem::{Prediction, Problem, Summary};
use super::settings::{set_all, Settings};

/// One round: its verdict, the model before it and, when something was fitted, after.
#[derive(Clone, Debug, Serialize)]
pub struct Step {
    pub round: usize,
    pub verdict: String,
    pub before: Summary,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub after: Option<Summary>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub parameters: Option<Vec<Fitted>>,
}

pub struct Improvement {
    pub steps: Vec<Step>,
    /// The effects found, in the order found.
    pub effects: Vec<String>,
    /// The plant parameters found.
    pub parameters: Vec<String>,
    /// The start values at the end: the model as it stood and everything fitted.
    pub settings: Settings,
    /// (label, cost) after each step, the model as it stood first.
    pub costs: Vec<(String, f64)>,
    pub first_summary: Summary,
    pub first_prediction: Prediction,
    pub last_summary: Option<Summary>,
    pub last_prediction: Option<Prediction>,
    pub diagnoses: Vec<Diagnosis>,
}

impl Improvement {
    /// Everything found, effects first.
    pub fn verdicts(&self) -> Vec<String> {
        self.effects.iter().chain(&self.parameters).cloned().collect()
    }
}

/// The problem of the model under `base`, its noise floor including the model's numerical error.
pub fn problem_for<'a>(
    fmu_path: &'a Path,
    info: &'a FmuInfo,
    experiment: &'a Experiment,
    base: &Settings,
    workers: usize,
) -> Result<Problem<'a>, String> {
    let mut p = Problem::new(fmu_path, info, experiment, base.clone(), workers);
    p.include_numerical_error()?;
    Ok(p)
}

pub fn improve(
    fmu_path: &Path,
    info: &FmuInfo,
    experiment: &Experiment,
    base: &Settings,
    workers: usize,
    max_rounds: usize,
    prog: &dyn Fn(&str),
) -> Result<Improvement, String> {
    let mut settings = base.clone();
    let mut effects: Vec<String> = Vec::new();
    let mut parameters: Vec<String> = Vec::new();
    let mut steps: Vec<Step> = Vec::new();
    let mut costs: Vec<(String, f64)> = Vec::new();
    let mut first: Option<(Summary, Prediction)> = None;
    let mut last_prediction = None;
    let mut last_summary = None;
    let mut diagnoses = Vec::new();
    for round in 1..=max_rounds.max(1) {
        let p = problem_for(fmu_path, info, experiment, &settings, workers)?;
        prog(&format!("improve: round {round}"));
        let d = diagnose(&p, &Options::default(), prog)?;
        if first.is_none() {
            first = Some((d.baseline.clone(), d.baseline_prediction.clone()));
            costs.push(("model as it stands".into(), d.baseline.cost));
        }
        let verdict = d.verdict.clone();
        let mut step = Step {
            round,
            verdict: verdict.clone(),
            before: d.baseline.clone(),
            after: None,
            parameters: None,
        };
        if verdict == "none" {
            steps.push(step);
            diagnoses.push(d);
            break;
        }
        let kind = d.candidates.iter().find(|c| c.name == verdict).map(|c| c.kind).unwrap_or("effect");
        if kind == "effect" {
            effects.push(verdict.clone());
        } else {
            parameters.push(verdict.clone());
        }
        // Refit everything found so far together, from the diagnosis' estimates.
        let start = set_all(&settings, &d.verdict_settings);
        let f = fit_named(&p, &start, &effects, &parameters, prog)?;
        settings = f.settings.clone();
        step.after = Some(f.after.clone());
        step.parameters = Some(f.parameters.clone());
        costs.push((format!("+ {verdict}"), f.after.cost));
        last_summary = Some(f.after.clone());
        last_prediction = Some(f.after_prediction.clone());
        steps.push(step);
        diagnoses.push(d);
    }
    let (first_summary, first_prediction) = first.expect("at least one round");
    Ok(Improvement {
        steps,
        effects,
        parameters,
        settings,
        costs,
        first_summary,
        first_prediction,
        last_summary,
        last_prediction,
        diagnoses,
    })
}
