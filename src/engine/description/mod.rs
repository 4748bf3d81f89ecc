//! The plant description file (TOML): the plant's name and default experiment, the oil and its
//! effects, an optional thermal model, the components with their parameters, options and
//! effects, the connections between their ports, and optionally the interface it publishes.
//! `parse` checks it completely, in phases (one module each), and builds the network; every
//! error names the file, line, column and key.
// `!(x > 0.0)` on purpose: it refuses NaN too.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod components;
mod interface;
mod syntax;
mod topology;

use std::ops::Range;

use toml::de::DeTable;

pub use syntax::DescriptionError;
use syntax::{boolean, effect_table, in_order, is_identifier, number, params, string, table, Source};

use super::fluid::{Fluid, FluidEffectSetting, FLUID, FLUID_EFFECTS};
use super::interface::Interface;
use super::network::{Experiment, Network, THERMAL};

/// A parsed description: the network, and the interface it publishes.
#[derive(Clone, Debug)]
pub struct Description {
    pub network: Network,
    pub interface: Interface,
}

/// Parses and checks a plant description; `file` is the name used in messages.
pub fn parse(file: &str, text: &str) -> Result<Description, DescriptionError> {
    let src = Source { file, text };
    let doc = DeTable::parse(text).map_err(|e| {
        let span = e.span().unwrap_or(0..0);
        src.error(span, "", format!("not valid TOML: {}", e.message()))
    })?;
    let doc = doc.get_ref();
    let (mut plant, mut fluid, mut components, mut connects, mut thermal, mut iface) =
        (None, None, None, None, None, None);
    for (k, v) in in_order(doc) {
        match k.get_ref().as_ref() {
            "plant" => plant = Some(table(&src, v, "plant")?),
            "fluid" => fluid = Some((table(&src, v, "fluid")?, v.span())),
            "components" => components = Some((table(&src, v, "components")?, v.span())),
            "connect" => connects = Some(v),
            "thermal" => thermal = Some((table(&src, v, "thermal")?, v.span())),
            "interface" => iface = Some(table(&src, v, "interface")?),
            other => {
                return Err(src.error(
                    k.span(),
                    other,
                    "unknown section (known: plant, fluid, thermal, components, connect, interface)",
                ));
            }
        }
    }
    let whole = 0..0;
    let plant =
        plant.ok_or_else(|| src.error(whole.clone(), "plant", "missing section [plant] (its name)"))?;
    let (name, description, experiment, energy, every_effect) = read_plant(&src, plant)?;
    let fluid = match fluid {
        Some((t, span)) => read_fluid(&src, t, span)?,
        None => Fluid::default(),
    };
    let thermal = match thermal {
        Some((t, span)) => {
            let specs: Vec<_> = THERMAL.iter().map(|s| (*s, false)).collect();
            Some(params(&src, &in_order(t), &specs, "thermal.", span)?)
        }
        None => None,
    };
    let (ctable, cspan) =
        components.ok_or_else(|| src.error(whole.clone(), "components", "missing section [components]"))?;
    let (mut comps, comp_spans) = components::read(&src, ctable, cspan, every_effect)?;
    let (nodes, bodies) = topology::read(&src, connects, &mut comps, &comp_spans)?;
    let network =
        Network { name, description, fluid, components: comps, nodes, bodies, experiment, thermal, energy };
    network.check_parameters().map_err(|m| src.error(whole.clone(), "", m))?;
    let layout = network.layout();
    let y = network.initial_state(&layout).map_err(|m| src.error(whole.clone(), "", m))?;
    let mut scratch = network.scratch(&layout);
    let e = network.evaluate(&layout, &y, &mut scratch, true);
    network.check_evaluation(&layout, e).map_err(|m| src.error(whole.clone(), "", m))?;
    let interface = match iface {
        Some(t) => interface::read(&src, t, &network)?,
        None => Interface::generated(&network),
    };
    Ok(Description { network, interface })
}

/// `[plant]`: name, description, default experiment, energy counters, and whether every
/// component carries every effect that applies to it (`effects = "all"`, the default) or only
/// those the description declares (`effects = "declared"`).
fn read_plant(
    src: &Source,
    plant: &DeTable,
) -> Result<(String, String, Experiment, bool, bool), DescriptionError> {
    let mut name = None;
    let mut description = String::new();
    let mut experiment = Experiment { stop_time: 10.0, step_size: 1e-3, tolerance: 1e-6 };
    let mut energy = true;
    let mut every_effect = true;
    for (k, v) in in_order(plant) {
        let key = format!("plant.{}", k.get_ref());
        match k.get_ref().as_ref() {
            "name" => {
                let s = string(src, v, &key)?;
                if !is_identifier(s) {
                    return Err(src.error(v.span(), &key, "the name must be an identifier (letters, digits, _; a letter first): it becomes the modelIdentifier"));
                }
                name = Some(s.to_string());
            }
            "description" => description = string(src, v, &key)?.to_string(),
            "energy" => energy = boolean(src, v, &key)?,
            "effects" => {
                every_effect = match string(src, v, &key)? {
                    "all" => true,
                    "declared" => false,
                    other => {
                        return Err(src.error(
                            v.span(),
                            &key,
                            format!("unknown choice `{other}` (known: all, declared)"),
                        ))
                    }
                }
            }
            "stop_time" | "step_size" | "tolerance" => {
                let x = number(src, v, &key)?;
                if !(x > 0.0) || (k.get_ref().as_ref() == "tolerance" && x >= 1.0) {
                    return Err(src.error(v.span(), &key, "must be positive (a tolerance below 1)"));
                }
                match k.get_ref().as_ref() {
                    "stop_time" => experiment.stop_time = x,
                    "step_size" => experiment.step_size = x,
                    _ => experiment.tolerance = x,
                }
            }
            _ => {
                return Err(src.error(
                    k.span(),
                    &key,
                    "unknown key (known: name, description, energy, effects, stop_time, step_size, tolerance)",
                ));
            }
        }
    }
    let name = name.ok_or_else(|| src.error(0..0, "plant.name", "missing the plant's name"))?;
    Ok((name, description, experiment, energy, every_effect))
}

/// `[fluid]`: the oil's parameters, and its effects as sub-tables (`[fluid.entrained_air]`).
fn read_fluid(src: &Source, t: &DeTable, span: Range<usize>) -> Result<Fluid, DescriptionError> {
    let mut numbers = Vec::new();
    let mut effects: Vec<FluidEffectSetting> =
        FLUID_EFFECTS.iter().map(FluidEffectSetting::defaults).collect();
    for entry in in_order(t) {
        let (k, v) = entry;
        let name = k.get_ref().as_ref();
        if let Some(e) = FLUID_EFFECTS.iter().position(|e| e.name == name) {
            let key = format!("fluid.{name}");
            let (enabled, values) = effect_table(
                src,
                table(src, v, &key)?,
                FLUID_EFFECTS[e].params,
                &format!("{key}."),
                k.span(),
            )?;
            effects[e] = FluidEffectSetting { enabled, values };
        } else if ["X0", "n_air", "p_ref"].contains(&name) {
            return Err(src.error(
                k.span(),
                &format!("fluid.{name}"),
                "the entrained air is an effect of the oil now: give it in [fluid.entrained_air]",
            ));
        } else {
            numbers.push(entry);
        }
    }
    let specs: Vec<_> = FLUID.iter().map(|s| (*s, false)).collect();
    let params = params(src, &numbers, &specs, "fluid.", span)?;
    Ok(Fluid { params, effects })
}

#[cfg(test)]
mod tests {
    use super::*;

    const HST: &str = include_str!("../../../presets/hst.toml");

    /// The error of the hst preset with `from` replaced by `to` (which must occur once).
    fn error_of(from: &str, to: &str) -> DescriptionError {
        assert_eq!(HST.matches(from).count(), 1, "{from}");
        let text = HST.replacen(from, to, 1);
        parse("hst.toml", &text).expect_err("the edited description must be refused")
    }

    fn line_of(text: &str, needle: &str) -> usize {
        text.lines().position(|l| l.contains(needle)).expect("needle occurs") + 1
    }

    #[test]
    fn the_preset_parses() {
        let net = parse("hst.toml", HST).unwrap().network;
        assert_eq!(net.name, "hst");
        assert_eq!(net.nodes.len(), 5);
        // Pump and boost share one shaft (speed-driven); motor and flywheel the other.
        assert_eq!(net.bodies.len(), 2);
        assert!(net.bodies[0].speed_source.is_some());
    }

    #[test]
    fn unknown_type_names_line_column_and_key() {
        let e = error_of("type = \"variable_pump\"", "type = \"variable_pmp\"");
        assert_eq!((e.line, e.column), (line_of(HST, "variable_pump"), 8));
        assert_eq!(e.key, "pump.type");
        assert!(e.message.contains("unknown component type `variable_pmp`"), "{e}");
        assert!(e.to_string().starts_with(&format!("hst.toml:{}:8: `pump.type`", e.line)), "{e}");
    }

    #[test]
    fn unknown_parameter_and_term() {
        let e = error_of("J = 0.1635", "Jx = 0.1635");
        assert_eq!((e.line, e.column, e.key.as_str()), (line_of(HST, "J = 0.1635"), 1, "flywheel.Jx"));
        assert!(e.message.contains("unknown parameter") && e.message.contains("J, B"), "{e}");
        let e = error_of("[components.pump.terms.leak_laminar]", "[components.pump.terms.leak_lamnar]");
        assert_eq!(e.key, "pump.terms.leak_lamnar");
        assert!(e.message.contains("leak_laminar"), "{e}");
    }

    #[test]
    fn missing_parameter_names_the_component() {
        let e = error_of("J = 0.1635\n", "");
        assert_eq!(e.key, "flywheel.J");
        assert_eq!(e.line, line_of(HST, "[components.flywheel]"));
        assert!(e.message.contains("missing parameter J"), "{e}");
    }

    #[test]
    fn non_physical_value_points_at_the_value() {
        let e = error_of("J = 0.1635", "J = -0.1635");
        assert_eq!((e.line, e.column, e.key.as_str()), (line_of(HST, "J = 0.1635"), 5, "flywheel.J"));
        assert!(e.message.contains("non-physical value") && e.message.contains("> 0"), "{e}");
        let e = error_of("p0 = 11e5\n\n[[connect]]\nname = \"P2\"", "p0 = -1\n\n[[connect]]\nname = \"P2\"");
        assert_eq!(e.key, "connect[1].p0");
    }

    #[test]
    fn unconnected_and_doubly_connected_ports() {
        let e = error_of(", \"pump_drain.a\"]", "]");
        assert_eq!(e.key, "pump_drain.a");
        assert!(e.message.contains("not connected"), "{e}");
        let e = error_of("\"motor.b\", ", "\"motor.a\", ");
        assert!(e.message.contains("port `motor.a` is connected twice (also in connect[1])"), "{e}");
        assert_eq!(e.line, line_of(HST, "\"pump.a\", \"motor.b\""));
        let e = error_of("\"pump.b\", \"motor.a\"", "\"pump.b\", \"motor.shaft\"");
        assert!(e.message.contains("rotational"), "{e}");
        let e = error_of("\"flywheel.shaft\"]", "\"flywheel.hub\"]");
        assert!(e.message.contains("no port `hub`"), "{e}");
        let e = error_of("\"flywheel.shaft\"]", "\"flywheels.shaft\"]");
        assert!(e.message.contains("unknown component `flywheels`"), "{e}");
    }

    #[test]
    fn structural_errors() {
        let e = error_of("[components.flywheel]\ntype = \"inertia\"\nJ = 0.1635\n", "");
        assert!(e.message.contains("unknown component `flywheel`"), "{e}");
        let e = parse("x.toml", "[plant]\nname = \"x\"\n[components.t]\ntype = \"tank\"\n[components.c]\ntype = \"check_valve\"\np_crack = 1e5\n[[connect]]\nname = \"n\"\nports = [\"c.a\", \"t.a\"]\n[[connect]]\nname = \"m\"\nports = [\"c.b\"]\n").unwrap_err();
        assert!(e.message.contains("node `m` has no volume"), "{e}");
        let e = parse("x.toml", "[plant]\nname = \"x\"\n[components.m]\ntype = \"motor\"\nD = 1e-6\n[components.t]\ntype = \"tank\"\n[[connect]]\nname = \"n\"\nports = [\"m.a\", \"m.b\", \"t.a\"]\n").unwrap_err();
        assert!(e.message.contains("neither an inertia nor a speed drive"), "{e}");
        let e = parse("x.toml", "[plant]\nname = \"x\"\nfoo = 1\n").unwrap_err();
        assert_eq!((e.line, e.key.as_str()), (3, "plant.foo"));
        let e = parse("x.toml", "[plant\nname = 1").unwrap_err();
        assert_eq!(e.line, 1);
        assert!(e.message.contains("not valid TOML"), "{e}");
    }

    /// Every component carries every effect of the library that applies to its type, off at the
    /// library's defaults, after those it declares; `effects = "declared"` keeps only its own.
    #[test]
    fn every_applicable_effect_is_carried_unless_declared_only() {
        use crate::engine::library::TYPES;
        use crate::physics::effects::LIBRARY;
        let all = parse("hst.toml", HST).unwrap().network;
        for c in &all.components {
            let ty = TYPES[c.ty];
            let carried: Vec<usize> = c.terms.iter().map(|t| t.term).collect();
            let mut expected: Vec<usize> = ty.effects().collect();
            expected.sort();
            let mut got = carried.clone();
            got.sort();
            assert_eq!(got, expected, "{}: every applicable effect, each once", c.name);
            for t in &c.terms {
                let declared =
                    HST.contains(&format!("[components.{}.terms.{}]", c.name, LIBRARY[t.term].name));
                if !declared {
                    assert!(!t.enabled, "{}.{} is off", c.name, LIBRARY[t.term].name);
                    let defaults: Vec<f64> = LIBRARY[t.term].params.iter().map(|p| p.default).collect();
                    assert_eq!(t.values, defaults, "{}.{} at its defaults", c.name, LIBRARY[t.term].name);
                }
            }
            assert_eq!(c.active, (0..c.terms.len()).filter(|&k| c.terms[k].enabled).collect::<Vec<_>>());
        }
        let pump = all.components.iter().find(|c| c.name == "pump").unwrap();
        assert!(pump.terms.iter().any(|t| LIBRARY[t.term].name == "torque_stribeck"));
        let valve = all.components.iter().find(|c| TYPES[c.ty].name == "relief_valve").unwrap();
        assert!(valve.terms.iter().any(|t| LIBRARY[t.term].name == "leak_laminar"), "a valve's seat leak");

        let text = HST.replacen("[plant]\n", "[plant]\neffects = \"declared\"\n", 1);
        let declared = parse("hst.toml", &text).unwrap().network;
        for c in &declared.components {
            for t in &c.terms {
                let name = LIBRARY[t.term].name;
                assert!(text.contains(&format!("[components.{}.terms.{name}]", c.name)), "{}.{name}", c.name);
            }
        }
        let e =
            parse("hst.toml", &HST.replacen("[plant]\n", "[plant]\neffects = \"some\"\n", 1)).unwrap_err();
        assert_eq!((e.key.as_str(), e.line), ("plant.effects", line_of(HST, "[plant]") + 1));
        assert!(e.message.contains("known: all, declared"), "{e}");
    }
}
