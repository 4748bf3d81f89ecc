//! `improve`: diagnose, fit the verdict together with what was found before, and repeat until the
//! verdict is `none` (or the rounds run out).

use std::path::Path;

use serde::Serialize;

use super::diagnosis::{diagnose, Diagnosis, Options};
use super::experiment::Experiment;
use super::fit::{fit_named, Fitted};
use super::fmu_info::FmuInfo;
use super::plausible::{Implausible, Plausible};
use super::problem::{Prediction, Problem, Summary};
use super::sensors::{Instrument, SensorName};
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
    /// Why the round was not applied: the verdict (or the joint refit with it) moves these
    /// parameters outside their plausible range. Empty when it was applied.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub implausible: Vec<Implausible>,
}

pub struct Improvement {
    pub steps: Vec<Step>,
    /// The effects found, in the order found.
    pub effects: Vec<String>,
    /// The plant parameters found.
    pub parameters: Vec<String>,
    /// The sensor parameters found (the instrument's findings).
    pub sensors: Vec<String>,
    /// The start values at the end: the model as it stood and everything fitted.
    pub settings: Settings,
    /// The instruments at the end, as JSON (every parameter that is not ideal).
    pub sensors_json: serde_json::Map<String, serde_json::Value>,
    /// (label, cost) after each step, the model as it stood first.
    pub costs: Vec<(String, f64)>,
    pub first_summary: Summary,
    pub first_prediction: Prediction,
    pub last_summary: Option<Summary>,
    pub last_prediction: Option<Prediction>,
    pub diagnoses: Vec<Diagnosis>,
    /// What stopped `improve` short of a verdict `none`: the changes of the last round outside
    /// their plausible range (not applied). Empty otherwise.
    pub implausible: Vec<Implausible>,
}

impl Improvement {
    /// Everything found and applied, in the order found (an implausible verdict is not applied).
    pub fn verdicts(&self) -> Vec<String> {
        self.steps
            .iter()
            .filter(|s| s.verdict != "none" && s.implausible.is_empty())
            .map(|s| s.verdict.clone())
            .collect()
    }
}

/// What every round's problem shares: the FMU, the data, and how the instruments are treated.
pub struct Setup<'a> {
    pub fmu_path: &'a Path,
    pub info: &'a FmuInfo,
    pub experiments: &'a [Experiment],
    pub workers: usize,
    pub shared_sensors: bool,
    /// Sensor parameters given on the command line (over the files' own `# sensor:` lines).
    pub given_sensors: Vec<(SensorName, f64)>,
    /// The plausible ranges around the model as the user stated it (None: by kind and the data
    /// files' `# plausible:` lines, around the `base` of each problem).
    pub plausible: Option<Plausible>,
}

impl<'a> Setup<'a> {
    /// The problem of the model under `base` and the instruments `instruments` (None: as the
    /// data and the command line state them), its noise floor including the model's numerical
    /// error.
    pub fn problem(
        &self,
        base: &Settings,
        instruments: Option<&[Instrument]>,
    ) -> Result<Problem<'a>, String> {
        let mut p = self.problem_deferred(base, instruments)?;
        p.include_numerical_error()?;
        Ok(p)
    }

    /// `problem` without the model's numerical error in its noise floor yet
    /// (`numerical_error_pending`): `diagnose` includes it, running its reference in the batch of
    /// its probes; anything else is to call `include_numerical_error` first.
    pub fn problem_deferred(
        &self,
        base: &Settings,
        instruments: Option<&[Instrument]>,
    ) -> Result<Problem<'a>, String> {
        let mut p = Problem::new(self.fmu_path, self.info, self.experiments, base.clone(), self.workers);
        p.shared_sensors = self.shared_sensors;
        for (s, v) in &self.given_sensors {
            let free = p.free_sensor(s.clone()).map_err(|e| format!("--sensor {e}"))?;
            if *v < free.lo || *v > free.hi {
                return Err(format!("--sensor {}={v}: outside [{}, {}]", s.display(), free.lo, free.hi));
            }
            let mut ins = std::mem::take(&mut p.instruments);
            p.set_sensor(&mut ins, s, *v);
            p.instruments = ins;
            p.fixed_sensors.push(s.clone());
        }
        if let Some(ins) = instruments {
            p.instruments = ins.to_vec();
        }
        if let Some(r) = &self.plausible {
            p.plausible = r.clone();
        }
        p.numerical_error_pending = true;
        Ok(p)
    }
}

pub fn improve(
    setup: &Setup,
    base: &Settings,
    max_rounds: usize,
    prog: &dyn Fn(&str),
) -> Result<Improvement, String> {
    let mut settings = base.clone();
    let mut instruments: Option<Vec<Instrument>> = None;
    let mut effects: Vec<String> = Vec::new();
    let mut parameters: Vec<String> = Vec::new();
    let mut sensors: Vec<String> = Vec::new();
    let mut steps: Vec<Step> = Vec::new();
    let mut costs: Vec<(String, f64)> = Vec::new();
    let mut first: Option<(Summary, Prediction)> = None;
    let mut last_prediction = None;
    let mut last_summary = None;
    let mut diagnoses = Vec::new();
    let mut sensors_json = serde_json::Map::new();
    let mut implausible = Vec::new();
    // Every round judges plausibility against the model as the user stated it, not as the
    // rounds before left it: otherwise small steps could walk a diameter anywhere.
    let first_problem = setup.problem_deferred(base, None)?;
    let plausible = setup.plausible.clone().unwrap_or_else(|| first_problem.plausible.clone());
    let mut first_problem = Some(first_problem);
    for round in 1..=max_rounds.max(1) {
        let mut p = match first_problem.take() {
            Some(p) => p,
            None => setup.problem_deferred(&settings, instruments.as_deref())?,
        };
        p.plausible = plausible.clone();
        prog(&format!("improve: round {round}"));
        let d = diagnose(&mut p, &Options::default(), prog)?;
        if first.is_none() {
            first = Some((d.baseline.clone(), d.baseline_prediction.clone()));
            costs.push(("model as it stands".into(), d.baseline.cost));
            sensors_json = p.sensors_json(&p.instruments);
        }
        let verdict = d.verdict.clone();
        let mut step = Step {
            round,
            verdict: verdict.clone(),
            before: d.baseline.clone(),
            after: None,
            parameters: None,
            implausible: Vec::new(),
        };
        if verdict == "none" {
            steps.push(step);
            diagnoses.push(d);
            break;
        }
        if !d.verdict_implausible.is_empty() {
            prog(&format!("improve: {verdict} moves a parameter outside its plausible range: not applied"));
            step.implausible = d.verdict_implausible.clone();
            implausible = step.implausible.clone();
            steps.push(step);
            diagnoses.push(d);
            break;
        }
        // A confounded group is fitted through its best member: in the measured channels every
        // member does the same, so the fit stands for the group.
        let fitted = d.verdict_fitted.clone();
        let (mut effects_now, mut parameters_now, mut sensors_now) =
            (effects.clone(), parameters.clone(), sensors.clone());
        match d.candidates.iter().find(|c| c.name == fitted).map(|c| c.kind).unwrap_or("effect") {
            "effect" => effects_now.push(fitted),
            "sensor" => sensors_now.push(fitted),
            _ => parameters_now.push(fitted),
        }
        // Refit everything found so far together, from the diagnosis' estimates.
        let start = set_all(&settings, &d.verdict_settings);
        let free: Vec<String> = parameters_now.iter().chain(&sensors_now).cloned().collect();
        let f = fit_named(&p, &start, &d.verdict_instruments, &effects_now, &free, prog)?;
        // The joint refit may move what was found before: it is held to the same ranges.
        let moved = p.plausible.check(f.parameters.iter().map(|q| (&q.name, &q.value)));
        if !moved.is_empty() {
            prog(&format!("improve: the refit with {verdict} moves a parameter outside its plausible range: not applied"));
            step.parameters = Some(f.parameters.clone());
            step.implausible = moved;
            implausible = step.implausible.clone();
            steps.push(step);
            diagnoses.push(d);
            break;
        }
        (effects, parameters, sensors) = (effects_now, parameters_now, sensors_now);
        settings = f.settings.clone();
        sensors_json = p.sensors_json(&f.instruments);
        instruments = Some(f.instruments.clone());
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
        sensors,
        settings,
        sensors_json,
        costs,
        first_summary,
        first_prediction,
        last_summary,
        last_prediction,
        diagnoses,
        implausible,
    })
}
