//! What an FMU declares in its modelDescription.xml: its variables, its effects (the vendor
//! annotation) and its plant parameters.

use std::path::{Path, PathBuf};

use quick_xml::events::Event;

use super::settings::Settings;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarKind {
    Real,
    Boolean,
}

#[derive(Clone, Debug, PartialEq)]
pub struct VarInfo {
    pub name: String,
    pub vr: u32,
    pub kind: VarKind,
    pub causality: String,
    pub variability: String,
    pub unit: String,
    pub description: String,
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
}

impl VarInfo {
    /// The range the FMU declares (min, max; unbounded where it declares none).
    pub fn range(&self) -> (f64, f64) {
        (self.min.unwrap_or(f64::NEG_INFINITY), self.max.unwrap_or(f64::INFINITY))
    }
}

/// An effect as the FMU's vendor annotation describes it.
#[derive(Clone, Debug, PartialEq)]
pub struct EffectInfo {
    pub name: String,
    pub switch: String,
    pub magnitude: String,
    pub fit: Vec<String>,
}

/// The energy counters as the vendor annotation names them: their switch and the outputs that
/// integrate (0 while it is off).
#[derive(Clone, Debug, PartialEq)]
pub struct EnergyCounters {
    pub switch: String,
    pub outputs: Vec<String>,
}

#[derive(Clone, Debug)]
pub struct FmuInfo {
    pub path: PathBuf,
    pub model_identifier: String,
    pub guid: String,
    pub variables: Vec<VarInfo>,
    pub effects: Vec<EffectInfo>,
    pub plant_parameters: Vec<String>,
    pub energy_counters: Option<EnergyCounters>,
    /// The DefaultExperiment's stepSize, when declared.
    pub default_step: Option<f64>,
}

impl FmuInfo {
    pub fn var(&self, name: &str) -> Option<&VarInfo> {
        self.variables.iter().find(|v| v.name == name)
    }

    pub fn inputs(&self) -> Vec<&VarInfo> {
        self.variables.iter().filter(|v| v.causality == "input").collect()
    }

    pub fn outputs(&self) -> Vec<&VarInfo> {
        self.variables.iter().filter(|v| v.causality == "output").collect()
    }

    /// Reads the variables and the vendor annotation from modelDescription.xml.
    pub fn parse(path: &Path, xml: &str) -> Result<FmuInfo, String> {
        let mut reader = quick_xml::Reader::from_str(xml);
        let mut info = FmuInfo {
            path: path.to_owned(),
            model_identifier: String::new(),
            guid: String::new(),
            variables: Vec::new(),
            effects: Vec::new(),
            plant_parameters: Vec::new(),
            energy_counters: None,
            default_step: None,
        };
        let mut current: Option<VarInfo> = None;
        loop {
            let ev =
                reader.read_event().map_err(|e| format!("{}: modelDescription.xml: {e}", path.display()))?;
            let (e, empty) = match &ev {
                Event::Start(e) => (e, false),
                Event::Empty(e) => (e, true),
                Event::End(e) if e.name().as_ref() == "ScalarVariable" => {
                    if let Some(v) = current.take() {
                        info.variables.push(v);
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let attrs: Vec<(String, String)> = e
                .attributes()
                .filter_map(Result::ok)
                .map(|a| {
                    let k = a.key.as_ref().to_string();
                    let v = a
                        .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                        .map(|c| c.into_owned())
                        .unwrap_or_default();
                    (k, v)
                })
                .collect();
            let get = |k: &str| attrs.iter().find(|(a, _)| a == k).map(|(_, v)| v.clone());
            let num = |k: &str| get(k).and_then(|v| v.parse::<f64>().ok());
            match e.name().as_ref() {
                "fmiModelDescription" => info.guid = get("guid").unwrap_or_default(),
                "CoSimulation" => info.model_identifier = get("modelIdentifier").unwrap_or_default(),
                "DefaultExperiment" => info.default_step = num("stepSize").filter(|h| *h > 0.0),
                "ScalarVariable" => {
                    current = Some(VarInfo {
                        name: get("name").unwrap_or_default(),
                        vr: get("valueReference").and_then(|v| v.parse().ok()).unwrap_or(0),
                        kind: VarKind::Real,
                        causality: get("causality").unwrap_or_else(|| "local".into()),
                        variability: get("variability").unwrap_or_else(|| "continuous".into()),
                        unit: String::new(),
                        description: get("description").unwrap_or_default(),
                        start: None,
                        min: None,
                        max: None,
                    });
                    if empty {
                        info.variables.extend(current.take());
                    }
                }
                "Real" | "Boolean" => {
                    if let Some(v) = current.as_mut() {
                        v.kind = if e.name().as_ref() == "Real" { VarKind::Real } else { VarKind::Boolean };
                        v.unit = get("unit").unwrap_or_default();
                        v.start = match v.kind {
                            VarKind::Real => num("start"),
                            VarKind::Boolean => {
                                get("start").map(|s| if s == "true" || s == "1" { 1.0 } else { 0.0 })
                            }
                        };
                        v.min = num("min");
                        v.max = num("max");
                    }
                }
                "Effect" => info.effects.push(EffectInfo {
                    name: get("name").unwrap_or_default(),
                    switch: get("switch").unwrap_or_default(),
                    magnitude: get("magnitude").unwrap_or_default(),
                    fit: get("fit").unwrap_or_default().split_whitespace().map(str::to_owned).collect(),
                }),
                "PlantParameter" => info.plant_parameters.extend(get("name")),
                "EnergyCounters" => {
                    info.energy_counters = get("switch").map(|switch| EnergyCounters {
                        switch,
                        outputs: get("outputs")
                            .unwrap_or_default()
                            .split_whitespace()
                            .map(str::to_owned)
                            .collect(),
                    })
                }
                _ => {}
            }
        }
        if info.model_identifier.is_empty() {
            return Err(format!(
                "{}: not an FMI 2.0 Co-Simulation FMU (no CoSimulation element)",
                path.display()
            ));
        }
        Ok(info)
    }
}

/// The value a variable has under `settings` (else its start value).
pub fn value_of(info: &FmuInfo, settings: &Settings, name: &str) -> Option<f64> {
    settings
        .iter()
        .rev()
        .find(|(n, _)| n == name)
        .map(|(_, v)| *v)
        .or_else(|| info.var(name).and_then(|v| v.start))
}

/// Settings as JSON: FMI names and values, Booleans as true/false.
pub fn settings_json(info: &FmuInfo, s: &Settings) -> serde_json::Map<String, serde_json::Value> {
    let mut m = serde_json::Map::new();
    for (n, v) in s {
        let value = match info.var(n).map(|v| v.kind) {
            Some(VarKind::Boolean) => serde_json::Value::Bool(*v != 0.0),
            _ => serde_json::json!(v),
        };
        m.insert(n.clone(), value);
    }
    m
}
