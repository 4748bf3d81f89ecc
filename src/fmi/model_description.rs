//! modelDescription.xml, generated from the model's variable list. The GUID is a hash of the
//! description itself, so it changes whenever the interface changes, and the binary can check it.

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;
use sha2::{Digest, Sha256};

use super::model::{
    Annotation, Causality, DefaultExperiment, FmuModel, State, VarType, Variability, Variable, Variant,
};
use crate::meta::units;

/// Log categories the FMU declares and honors.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusWarning", "warnings: values out of range, unusual conditions"),
    ("logStatusError", "errors: rejected values, wrong call order, solver failures"),
    ("logStatusFatal", "fatal errors: internal failures that end the instance"),
    ("logCalls", "every FMI function call with its arguments"),
    ("logSolver", "integrator statistics after every communication step"),
];

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Continuous => "continuous",
    }
}

fn format_real(x: f64) -> String {
    // Rust prints the shortest string that parses back to the same f64.
    format!("{x:?}")
}

/// Everything the description is written from.
struct Interface {
    vars: Vec<Variable>,
    variant: Variant,
    annotations: (&'static str, Vec<Annotation>),
    experiment: DefaultExperiment,
    states: Vec<State>,
    event_indicators: usize,
    directional: bool,
    /// Per variable: the states and inputs it depends on, where the model says.
    dependencies: Vec<Option<Vec<usize>>>,
}

impl Interface {
    fn of<M: FmuModel>(config: &M::Config) -> Self {
        Interface {
            vars: M::variables(config),
            variant: M::variant(config),
            annotations: M::annotations(config),
            experiment: M::default_experiment(config),
            states: M::states(config),
            event_indicators: M::event_indicators(config),
            directional: M::provides_directional_derivative(),
            dependencies: (0..M::variables(config).len()).map(|i| M::dependencies(config, i)).collect(),
        }
    }

    /// A hash of the interface (the description without GUID and start values).
    fn guid(&self) -> String {
        guid_of(&render("", self, false))
    }
}

/// Writes the description with the given GUID. Without `starts`, start values are left out: that
/// form defines the interface, whose hash is the GUID (start values may be changed by tools
/// without changing the interface).
fn render(guid: &str, interface: &Interface, starts: bool) -> String {
    let Interface {
        vars,
        variant: v,
        annotations,
        experiment,
        states,
        event_indicators,
        directional,
        dependencies,
    } = interface;
    let directional = if *directional { "true" } else { "false" };
    let n_indicators = event_indicators.to_string();
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    let out = (|| -> std::io::Result<()> {
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        let mut root = BytesStart::new("fmiModelDescription");
        let version = concat!(env!("CARGO_PKG_NAME"), " ", env!("CARGO_PKG_VERSION"));
        root.extend_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", v.model_name.as_str()),
            ("guid", guid),
            ("description", v.description.as_str()),
            ("generationTool", version),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", n_indicators.as_str()),
        ]);
        w.write_event(Event::Start(root))?;

        // One binary, both interfaces, the same identifier.
        let mut me = BytesStart::new("ModelExchange");
        me.extend_attributes([
            ("modelIdentifier", v.model_identifier.as_str()),
            ("needsExecutionTool", "false"),
            ("completedIntegratorStepNotNeeded", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", directional),
        ]);
        w.write_event(Event::Empty(me))?;

        let mut cs = BytesStart::new("CoSimulation");
        cs.extend_attributes([
            ("modelIdentifier", v.model_identifier.as_str()),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", "false"),
            ("maxOutputDerivativeOrder", "0"),
            ("canRunAsynchronuously", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", directional),
        ]);
        w.write_event(Event::Empty(cs))?;

        w.write_event(Event::Start(BytesStart::new("UnitDefinitions")))?;
        let mut used: Vec<&str> = vars.iter().filter_map(|x| x.unit).collect();
        used.sort_unstable();
        used.dedup();
        for name in used {
            let def =
                units::lookup(name).unwrap_or_else(|| panic!("unit {name} is not declared in fmi::units"));
            let mut unit = BytesStart::new("Unit");
            unit.push_attribute(("name", name));
            w.write_event(Event::Start(unit))?;
            if let Some((exps, factor)) = def.base {
                let mut base = BytesStart::new("BaseUnit");
                for (sym, e) in ["kg", "m", "s", "A", "K", "mol", "cd", "rad"].iter().zip(exps) {
                    if e != 0 {
                        base.push_attribute((*sym, e.to_string().as_str()));
                    }
                }
                if factor != 1.0 {
                    base.push_attribute(("factor", format_real(factor).as_str()));
                }
                w.write_event(Event::Empty(base))?;
            }
            w.write_event(Event::End(BytesEnd::new("Unit")))?;
        }
        w.write_event(Event::End(BytesEnd::new("UnitDefinitions")))?;

        w.write_event(Event::Start(BytesStart::new("LogCategories")))?;
        for (name, description) in LOG_CATEGORIES {
            let mut c = BytesStart::new("Category");
            c.extend_attributes([("name", *name), ("description", *description)]);
            w.write_event(Event::Empty(c))?;
        }
        w.write_event(Event::End(BytesEnd::new("LogCategories")))?;

        let mut de = BytesStart::new("DefaultExperiment");
        de.push_attribute(("startTime", "0.0"));
        de.push_attribute(("stopTime", format_real(experiment.stop_time).as_str()));
        de.push_attribute(("tolerance", format_real(experiment.tolerance).as_str()));
        de.push_attribute(("stepSize", format_real(experiment.step_size).as_str()));
        w.write_event(Event::Empty(de))?;

        let (tool, elements) = annotations;
        if !elements.is_empty() {
            w.write_event(Event::Start(BytesStart::new("VendorAnnotations")))?;
            let mut t = BytesStart::new("Tool");
            t.push_attribute(("name", *tool));
            w.write_event(Event::Start(t))?;
            // The schema allows one element inside Tool: the list goes into a wrapper.
            w.write_event(Event::Start(BytesStart::new("Annotations")))?;
            for a in elements {
                let mut e = BytesStart::new(a.tag.as_str());
                for (k, v) in &a.attributes {
                    e.push_attribute((k.as_str(), v.as_str()));
                }
                w.write_event(Event::Empty(e))?;
            }
            w.write_event(Event::End(BytesEnd::new("Annotations")))?;
            w.write_event(Event::End(BytesEnd::new("Tool")))?;
            w.write_event(Event::End(BytesEnd::new("VendorAnnotations")))?;
        }

        w.write_event(Event::Start(BytesStart::new("ModelVariables")))?;
        for (vr, var) in vars.iter().enumerate() {
            let mut sv = BytesStart::new("ScalarVariable");
            sv.push_attribute(("name", var.name.as_str()));
            sv.push_attribute(("valueReference", vr.to_string().as_str()));
            sv.push_attribute(("description", var.description.as_str()));
            sv.push_attribute(("causality", causality(var.causality)));
            sv.push_attribute(("variability", variability(var.variability)));
            w.write_event(Event::Start(sv))?;
            let (tag, start) = match var.var_type {
                VarType::Real => ("Real", var.start.map(format_real)),
                VarType::Boolean => ("Boolean", var.start.map(|s| (s != 0.0).to_string())),
            };
            let mut t = BytesStart::new(tag);
            if let Some(unit) = var.unit {
                t.push_attribute(("unit", unit));
            }
            if let Some(state) = var.derivative {
                t.push_attribute(("derivative", (state + 1).to_string().as_str()));
            }
            if let Some(start) = start.as_ref().filter(|_| starts) {
                t.push_attribute(("start", start.as_str()));
            }
            for (attr, bound) in [("min", var.min), ("max", var.max)] {
                if let Some(b) = bound {
                    t.push_attribute((attr, format_real(b).as_str()));
                }
            }
            w.write_event(Event::Empty(t))?;
            w.write_event(Event::End(BytesEnd::new("ScalarVariable")))?;
        }
        w.write_event(Event::End(BytesEnd::new("ModelVariables")))?;

        // Outputs in value-reference order; Derivatives in the order of the state vector (which
        // they define); InitialUnknowns: the outputs, the states and the derivatives (all
        // calculated), in ascending order as FMI 2.0 requires.
        let outputs: Vec<usize> =
            (0..vars.len()).filter(|&i| vars[i].causality == Causality::Output).collect();
        let derivatives: Vec<usize> = states.iter().map(|s| s.derivative).collect();
        let mut initial: Vec<usize> =
            outputs.iter().copied().chain(states.iter().flat_map(|s| [s.variable, s.derivative])).collect();
        initial.sort_unstable();
        initial.dedup();
        w.write_event(Event::Start(BytesStart::new("ModelStructure")))?;
        for (section, list, deps) in [
            ("Outputs", &outputs, true),
            ("Derivatives", &derivatives, true),
            ("InitialUnknowns", &initial, false),
        ] {
            if list.is_empty() {
                continue;
            }
            w.write_event(Event::Start(BytesStart::new(section)))?;
            for &vr in list {
                let mut u = BytesStart::new("Unknown");
                u.push_attribute(("index", (vr + 1).to_string().as_str()));
                if let Some(d) = dependencies[vr].as_ref().filter(|_| deps) {
                    let list: Vec<String> = d.iter().map(|k| (k + 1).to_string()).collect();
                    u.push_attribute(("dependencies", list.join(" ").as_str()));
                }
                w.write_event(Event::Empty(u))?;
            }
            w.write_event(Event::End(BytesEnd::new(section)))?;
        }
        w.write_event(Event::End(BytesEnd::new("ModelStructure")))?;
        w.write_event(Event::End(BytesEnd::new("fmiModelDescription")))?;
        Ok(())
    })();
    out.expect("writing XML into memory cannot fail");
    let mut s = String::from_utf8(w.into_inner()).expect("the writer only emits UTF-8");
    s.push('\n');
    s
}

fn guid_of(text: &str) -> String {
    let h = Sha256::digest(text.as_bytes());
    let hex: String = h.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!("{{{}-{}-{}-{}-{}}}", &hex[0..8], &hex[8..12], &hex[12..16], &hex[16..20], &hex[20..32])
}

/// The GUID of a model: a hash of its interface (the description without GUID and start values).
pub fn guid<M: FmuModel>(config: &M::Config) -> String {
    Interface::of::<M>(config).guid()
}

/// The complete modelDescription.xml of a model.
pub fn model_description<M: FmuModel>(config: &M::Config) -> String {
    let i = Interface::of::<M>(config);
    render(&i.guid(), &i, true)
}

/// The variables as a Markdown table (docs/variables.md's), one row per variable in value-reference order.
pub fn markdown_table(vars: &[Variable]) -> String {
    let mut s = String::from(
        "| name | causality | variability | unit | start | description |\n|---|---|---|---|---|---|\n",
    );
    for v in vars {
        let start = match (v.start, v.var_type) {
            (Some(x), VarType::Boolean) => (x != 0.0).to_string(),
            (Some(x), VarType::Real) => format!("{x:?}"),
            (None, _) => String::new(),
        };
        s += &format!(
            "| `{}` | {} | {} | {} | {start} | {} |\n",
            v.name,
            causality(v.causality),
            variability(v.variability),
            v.unit.unwrap_or("-"),
            v.description
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::model::tests::Toy;

    #[test]
    fn guid_follows_the_interface_not_the_start_values() {
        let vars = Toy::variables(&0);
        let g = |vars: &[Variable]| Interface { vars: vars.to_vec(), ..Interface::of::<Toy>(&0) }.guid();
        let base = g(&vars);
        assert_eq!(base, guid::<Toy>(&0));
        assert_ne!(base, guid::<Toy>(&1), "the two variants differ");
        let mut started = vars.clone();
        started[1].start = Some(123.0);
        assert_eq!(g(&started), base, "a new start value keeps the interface");
        let mut renamed = vars.clone();
        renamed[0].name = "other".into();
        assert_ne!(g(&renamed), base);
        let mut reunit = vars.clone();
        reunit[1].unit = Some("m/s");
        assert_ne!(g(&reunit), base);
        assert_ne!(g(&vars[1..]), base);
    }

    #[test]
    fn the_description_declares_what_the_model_says() {
        let xml = model_description::<Toy>(&0);
        for needle in [
            "modelIdentifier=\"toy0\"",
            "<Unit name=\"m\">",
            "name=\"x\" valueReference=\"0\"",
            "causality=\"output\"",
            "name=\"gain\" valueReference=\"1\"",
            "start=\"2.0\" min=\"0.0\" max=\"10.0\"",
            "stopTime=\"20.0\"",
        ] {
            assert!(xml.contains(needle), "{needle} missing in\n{xml}");
        }
    }
}
