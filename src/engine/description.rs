//! The plant description file (TOML): components with their parameters, options and loss terms,
//! the connections between their ports, the oil and the default experiment. `parse` checks it
//! completely and builds the network; every error names the file, line, column and key.
// `!(x > 0.0)` on purpose: it refuses NaN too.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::collections::BTreeMap;
use std::fmt;
use std::ops::Range;

use toml::de::{DeTable, DeValue};
use toml::Spanned;

use super::library::{self, Domain, TermSetting, TYPES};
use super::system::{Body, Component, Experiment, Link, Network, Node, FLUID, THERMAL};

#[derive(Clone, Debug, PartialEq)]
pub struct DescriptionError {
    pub file: String,
    pub line: usize,
    pub column: usize,
    pub key: String,
    pub message: String,
}

impl fmt::Display for DescriptionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}: ", self.file, self.line, self.column)?;
        if !self.key.is_empty() {
            write!(f, "`{}`: ", self.key)?;
        }
        write!(f, "{}", self.message)
    }
}

impl std::error::Error for DescriptionError {}

struct Source<'a> {
    file: &'a str,
    text: &'a str,
}

impl Source<'_> {
    fn error(&self, span: Range<usize>, key: &str, message: impl Into<String>) -> DescriptionError {
        let before = &self.text[..span.start.min(self.text.len())];
        let line = before.matches('\n').count() + 1;
        let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        DescriptionError { file: self.file.into(), line, column, key: key.into(), message: message.into() }
    }
}

type Entry<'i> = (&'i Spanned<std::borrow::Cow<'i, str>>, &'i Spanned<DeValue<'i>>);

/// A table's entries in the order they were written. `toml` is built without `preserve_order`:
/// its IndexMap seeds a std RandomState, which pulls the OS's random source (ProcessPrng of
/// bcryptprimitives.dll, absent before Windows 10 and in Wine 8) into the FMU binary. Its tables
/// are then sorted by key, and the keys' spans give back the order of the document.
fn in_order<'i>(t: &'i DeTable<'i>) -> Vec<Entry<'i>> {
    let mut entries: Vec<Entry> = t.iter().collect();
    entries.sort_by_key(|(k, _)| k.span().start);
    entries
}

fn number(src: &Source, value: &Spanned<DeValue>, key: &str) -> Result<f64, DescriptionError> {
    let x = match value.get_ref() {
        DeValue::Float(f) => f.as_str().replace('_', "").parse::<f64>().ok(),
        DeValue::Integer(i) => {
            i64::from_str_radix(&i.as_str().replace('_', ""), i.radix()).ok().map(|i| i as f64)
        }
        other => {
            return Err(src.error(
                value.span(),
                key,
                format!("expected a number, found a {}", other.type_str()),
            ))
        }
    };
    match x {
        Some(x) if x.is_finite() => Ok(x),
        _ => Err(src.error(value.span(), key, "expected a finite number")),
    }
}

fn string<'i>(src: &Source, value: &'i Spanned<DeValue<'i>>, key: &str) -> Result<&'i str, DescriptionError> {
    value.get_ref().as_str().ok_or_else(|| {
        src.error(value.span(), key, format!("expected a string, found a {}", value.get_ref().type_str()))
    })
}

fn table<'i>(
    src: &Source,
    value: &'i Spanned<DeValue<'i>>,
    key: &str,
) -> Result<&'i DeTable<'i>, DescriptionError> {
    value.get_ref().as_table().ok_or_else(|| {
        src.error(value.span(), key, format!("expected a table, found a {}", value.get_ref().type_str()))
    })
}

fn is_identifier(s: &str) -> bool {
    s.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
        && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// Reads a table of numbers against parameter specs: unknown keys and inadmissible values are
/// errors; `prefix` qualifies the keys in messages.
fn params(
    src: &Source,
    entries: &[Entry],
    specs: &[(crate::meta::params::ParamSpec, bool)],
    prefix: &str,
    whole: Range<usize>,
) -> Result<Vec<f64>, DescriptionError> {
    let mut values: Vec<Option<f64>> = specs.iter().map(|(s, req)| (!req).then_some(s.default)).collect();
    for (k, v) in entries {
        let key = format!("{prefix}{}", k.get_ref());
        let i = specs.iter().position(|(s, _)| s.name == k.get_ref().as_ref()).ok_or_else(|| {
            let known: Vec<&str> = specs.iter().map(|(s, _)| s.name).collect();
            src.error(k.span(), &key, format!("unknown parameter (known: {})", known.join(", ")))
        })?;
        let x = number(src, v, &key)?;
        specs[i].0.check(x).map_err(|m| src.error(v.span(), &key, format!("non-physical value: {m}")))?;
        values[i] = Some(x);
    }
    values
        .iter()
        .zip(specs)
        .map(|(v, (s, _))| {
            v.ok_or_else(|| {
                src.error(
                    whole.clone(),
                    &format!("{prefix}{}", s.name),
                    format!("missing parameter {} ({}, {})", s.name, s.description, s.unit),
                )
            })
        })
        .collect()
}

/// One [[connect]] (or a mechanical port left alone): a node or a rigid body in the making.
struct Group {
    name: Option<String>,
    domain: Domain,
    uses: Vec<PortUse>,
    volume: f64,
    p0: Option<f64>,
}

struct PortUse {
    component: usize,
    port: usize,
    span: Range<usize>,
}

/// Parses and checks a plant description; `file` is the name used in messages.
pub fn parse(file: &str, text: &str) -> Result<Network, DescriptionError> {
    let src = Source { file, text };
    let doc = DeTable::parse(text).map_err(|e| {
        let span = e.span().unwrap_or(0..0);
        src.error(span, "", format!("not valid TOML: {}", e.message()))
    })?;
    let doc = doc.get_ref();
    let mut plant = None;
    let mut fluid = None;
    let mut components = None;
    let mut connects = None;
    let mut thermal: Option<(&DeTable, Range<usize>)> = None;
    for (k, v) in in_order(doc) {
        match k.get_ref().as_ref() {
            "plant" => plant = Some(table(&src, v, "plant")?),
            "fluid" => fluid = Some((table(&src, v, "fluid")?, v.span())),
            "components" => components = Some((table(&src, v, "components")?, v.span())),
            "connect" => connects = Some(v),
            "thermal" => thermal = Some((table(&src, v, "thermal")?, v.span())),
            other => {
                return Err(src.error(
                    k.span(),
                    other,
                    "unknown section (known: plant, fluid, thermal, components, connect)",
                ));
            }
        }
    }
    let whole = 0..0;
    let plant =
        plant.ok_or_else(|| src.error(whole.clone(), "plant", "missing section [plant] (its name)"))?;

    // [plant]
    let mut name = None;
    let mut description = String::new();
    let mut experiment = Experiment { stop_time: 10.0, step_size: 1e-3, tolerance: 1e-6 };
    for (k, v) in in_order(plant) {
        let key = format!("plant.{}", k.get_ref());
        match k.get_ref().as_ref() {
            "name" => {
                let s = string(&src, v, &key)?;
                if !is_identifier(s) {
                    return Err(src.error(v.span(), &key, "the name must be an identifier (letters, digits, _; a letter first): it becomes the modelIdentifier"));
                }
                name = Some(s.to_string());
            }
            "description" => description = string(&src, v, &key)?.to_string(),
            "stop_time" | "step_size" | "tolerance" => {
                let x = number(&src, v, &key)?;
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
                    "unknown key (known: name, description, stop_time, step_size, tolerance)",
                ));
            }
        }
    }
    let name = name.ok_or_else(|| src.error(whole.clone(), "plant.name", "missing the plant's name"))?;

    // [fluid]
    let specs: Vec<_> = FLUID.iter().map(|s| (*s, false)).collect();
    let fluid = match fluid {
        Some((t, span)) => params(&src, &in_order(t), &specs, "fluid.", span)?,
        None => FLUID.iter().map(|s| s.default).collect(),
    };

    // [thermal]
    let specs: Vec<_> = THERMAL.iter().map(|s| (*s, false)).collect();
    let thermal = match thermal {
        Some((t, span)) => Some(params(&src, &in_order(t), &specs, "thermal.", span)?),
        None => None,
    };

    // [components.<name>]
    let (ctable, cspan) =
        components.ok_or_else(|| src.error(whole.clone(), "components", "missing section [components]"))?;
    let mut comps: Vec<Component> = Vec::new();
    let mut comp_spans: Vec<Range<usize>> = Vec::new();
    for (k, v) in in_order(ctable) {
        let cname = k.get_ref().to_string();
        if !is_identifier(&cname) {
            return Err(src.error(
                k.span(),
                &cname,
                "a component name must be an identifier (letters, digits, _)",
            ));
        }
        let t = table(&src, v, &cname)?;
        let type_entry = t.iter().find(|(k, _)| k.get_ref() == "type");
        let (_, tv) = type_entry
            .ok_or_else(|| src.error(k.span(), &format!("{cname}.type"), "missing the component's type"))?;
        let tname = string(&src, tv, &format!("{cname}.type"))?;
        let ty = library::find(tname).ok_or_else(|| {
            let known: Vec<&str> = TYPES.iter().map(|t| t.name).collect();
            src.error(
                tv.span(),
                &format!("{cname}.type"),
                format!("unknown component type `{tname}` (known: {})", known.join(", ")),
            )
        })?;
        let decl = TYPES[ty];
        let mut numbers = Vec::new();
        let mut options: Vec<Option<usize>> = vec![None; decl.options.len()];
        let mut terms = Vec::new();
        let mut inputs = vec![0.0; decl.inputs.len()];
        for (pk, pv) in in_order(t) {
            let key = format!("{cname}.{}", pk.get_ref());
            match pk.get_ref().as_ref() {
                "type" => {}
                "terms" => {
                    for (tk, tv) in in_order(table(&src, pv, &key)?) {
                        let tkey = format!("{key}.{}", tk.get_ref());
                        let term = decl.term(tk.get_ref()).ok_or_else(|| {
                            let known: Vec<&str> = decl.terms.iter().map(|t| t.name).collect();
                            src.error(
                                tk.span(),
                                &tkey,
                                format!(
                                    "unknown term for a {tname} (known: {})",
                                    if known.is_empty() { "none".to_string() } else { known.join(", ") }
                                ),
                            )
                        })?;
                        let mut enabled = true;
                        let mut entries = Vec::new();
                        for e in in_order(table(&src, tv, &tkey)?) {
                            if e.0.get_ref() == "enabled" {
                                enabled = e.1.get_ref().as_bool().ok_or_else(|| {
                                    src.error(
                                        e.1.span(),
                                        &format!("{tkey}.enabled"),
                                        "expected true or false",
                                    )
                                })?;
                            } else {
                                entries.push(e);
                            }
                        }
                        let specs: Vec<_> = decl.terms[term].params.iter().map(|s| (*s, false)).collect();
                        let values = params(&src, &entries, &specs, &format!("{tkey}."), tk.span())?;
                        terms.push(TermSetting { term, enabled, values });
                    }
                }
                o if decl.option(o).is_some() => {
                    let i = decl.option(o).unwrap();
                    let s = string(&src, pv, &key)?;
                    let choice = decl.options[i].choices.iter().position(|c| *c == s).ok_or_else(|| {
                        src.error(
                            pv.span(),
                            &key,
                            format!("unknown choice `{s}` (known: {})", decl.options[i].choices.join(", ")),
                        )
                    })?;
                    options[i] = Some(choice);
                }
                i if decl.inputs.iter().any(|s| s.name == i) => {
                    // An input's start value.
                    inputs[decl.inputs.iter().position(|s| s.name == i).unwrap()] = number(&src, pv, &key)?;
                }
                _ => numbers.push((pk, pv)),
            }
        }
        let specs: Vec<_> = decl.params.iter().map(|p| (p.spec, p.required)).collect();
        let values = params(&src, &numbers, &specs, &format!("{cname}."), k.span())?;
        let options: Vec<usize> = options
            .iter()
            .enumerate()
            .map(|(i, o)| {
                o.ok_or_else(|| {
                    src.error(
                        k.span(),
                        &format!("{cname}.{}", decl.options[i].name),
                        format!(
                            "missing option {} ({}; one of {})",
                            decl.options[i].name,
                            decl.options[i].description,
                            decl.options[i].choices.join(", ")
                        ),
                    )
                })
            })
            .collect::<Result<_, _>>()?;
        (decl.check)(&values, &options)
            .map_err(|m| src.error(k.span(), &cname, format!("non-physical parameters: {m}")))?;
        comps.push(Component { name: cname, ty, params: values, options, terms, inputs, links: Vec::new() });
        comp_spans.push(k.span());
    }
    if comps.is_empty() {
        return Err(src.error(cspan, "components", "a plant needs components"));
    }

    // [[connect]]
    let mut port_of: BTreeMap<(usize, usize), (usize, Range<usize>)> = BTreeMap::new();
    let mut groups: Vec<Group> = Vec::new();
    let list = match connects {
        Some(v) => v
            .get_ref()
            .as_array()
            .ok_or_else(|| src.error(v.span(), "connect", "expected [[connect]] tables"))?
            .iter()
            .collect::<Vec<_>>(),
        None => Vec::new(),
    };
    for (g, c) in list.iter().enumerate() {
        let key = format!("connect[{}]", g + 1);
        let t = table(&src, c, &key)?;
        let (mut gname, mut volume, mut p0, mut ports) = (None, 0.0, None, None);
        for (k, v) in in_order(t) {
            let kkey = format!("{key}.{}", k.get_ref());
            match k.get_ref().as_ref() {
                "name" => {
                    let s = string(&src, v, &kkey)?;
                    if !is_identifier(s) {
                        return Err(src.error(v.span(), &kkey, "a node name must be an identifier"));
                    }
                    if comps.iter().any(|c| c.name == s)
                        || groups.iter().any(|g| g.name.as_deref() == Some(s))
                    {
                        return Err(src.error(v.span(), &kkey, format!("the name `{s}` is already taken")));
                    }
                    gname = Some(s.to_string());
                }
                "volume" => {
                    volume = number(&src, v, &kkey)?;
                    if volume < 0.0 {
                        return Err(src.error(v.span(), &kkey, "non-physical value: a volume must be >= 0"));
                    }
                }
                "p0" => {
                    let x = number(&src, v, &kkey)?;
                    if !(x > 0.0) {
                        return Err(src.error(
                            v.span(),
                            &kkey,
                            "non-physical value: an absolute pressure must be > 0",
                        ));
                    }
                    p0 = Some(x);
                }
                "ports" => ports = Some(v),
                _ => return Err(src.error(k.span(), &kkey, "unknown key (known: name, ports, volume, p0)")),
            }
        }
        let pv =
            ports.ok_or_else(|| src.error(c.span(), &format!("{key}.ports"), "missing the list of ports"))?;
        let arr = pv.get_ref().as_array().ok_or_else(|| {
            src.error(pv.span(), &format!("{key}.ports"), "expected a list of \"component.port\" strings")
        })?;
        let mut uses = Vec::new();
        let mut domain = None;
        for item in arr.iter() {
            let s = string(&src, item, &format!("{key}.ports"))?;
            let (cn, pn) = s.split_once('.').ok_or_else(|| {
                src.error(
                    item.span(),
                    &format!("{key}.ports"),
                    format!("`{s}` is not of the form component.port"),
                )
            })?;
            let ci = comps.iter().position(|c| c.name == cn).ok_or_else(|| {
                src.error(item.span(), &format!("{key}.ports"), format!("unknown component `{cn}`"))
            })?;
            let decl = TYPES[comps[ci].ty];
            let pi = decl.port(pn).ok_or_else(|| {
                let known: Vec<&str> = decl.ports.iter().map(|p| p.name).collect();
                src.error(
                    item.span(),
                    &format!("{key}.ports"),
                    format!("a {} has no port `{pn}` (known: {})", decl.name, known.join(", ")),
                )
            })?;
            if let Some((other, _)) = port_of.get(&(ci, pi)) {
                return Err(src.error(
                    item.span(),
                    &format!("{key}.ports"),
                    format!("port `{s}` is connected twice (also in connect[{}])", other + 1),
                ));
            }
            let d = decl.ports[pi].domain;
            if let Some(d0) = domain {
                if d0 != d {
                    return Err(src.error(
                        item.span(),
                        &format!("{key}.ports"),
                        format!(
                            "port `{s}` is {}, the connection's first port is {}",
                            d.name(),
                            Domain::name(d0)
                        ),
                    ));
                }
            }
            domain = Some(d);
            port_of.insert((ci, pi), (g, item.span()));
            uses.push(PortUse { component: ci, port: pi, span: item.span() });
        }
        let domain = domain
            .ok_or_else(|| src.error(pv.span(), &format!("{key}.ports"), "a connection needs ports"))?;
        if domain == Domain::Hydraulic && gname.is_none() {
            return Err(src.error(
                c.span(),
                &format!("{key}.name"),
                "a hydraulic connection is a node and needs a name (its pressure becomes <name>.p)",
            ));
        }
        if domain != Domain::Hydraulic && (volume != 0.0 || p0.is_some()) {
            return Err(src.error(c.span(), &key, "volume and p0 belong to hydraulic connections"));
        }
        groups.push(Group { name: gname, domain, uses, volume, p0 });
    }
    // Hydraulic ports must be connected; a mechanical port left alone is a body of its own.
    for (ci, c) in comps.iter().enumerate() {
        for (pi, p) in TYPES[c.ty].ports.iter().enumerate() {
            if !port_of.contains_key(&(ci, pi)) {
                if p.domain == Domain::Hydraulic {
                    return Err(src.error(
                        comp_spans[ci].clone(),
                        &format!("{}.{}", c.name, p.name),
                        "hydraulic port is not connected: list it in a [[connect]]",
                    ));
                }
                let uses = vec![PortUse { component: ci, port: pi, span: comp_spans[ci].clone() }];
                groups.push(Group { name: None, domain: p.domain, uses, volume: 0.0, p0: None });
            }
        }
    }
    for c in comps.iter_mut() {
        c.links = vec![Link::Node(usize::MAX); TYPES[c.ty].ports.len()];
    }

    // Nodes.
    let mut nodes = Vec::new();
    for Group { name: gname, uses, volume, p0, .. } in groups.iter().filter(|g| g.domain == Domain::Hydraulic)
    {
        let n = nodes.len();
        let mut tank: Option<usize> = None;
        for u in uses {
            comps[u.component].links[u.port] = Link::Node(n);
            if TYPES[comps[u.component].ty].name == "tank" {
                if let Some(t) = tank {
                    return Err(src.error(
                        u.span.clone(),
                        "",
                        format!(
                            "node `{}` has two tanks ({} and {})",
                            gname.as_deref().unwrap_or(""),
                            comps[t].name,
                            comps[u.component].name
                        ),
                    ));
                }
                tank = Some(u.component);
            }
        }
        nodes.push(Node {
            name: gname.clone().unwrap_or_default(),
            volume: *volume,
            p0: p0.unwrap_or(1e5),
            tank,
        });
    }

    // Bodies: shafts joined by gearboxes become one rigid body with a speed factor per shaft.
    let mech: Vec<_> = groups.iter().filter(|g| g.domain != Domain::Hydraulic).collect();
    let shaft_of = |ci: usize, pi: usize| {
        mech.iter()
            .position(|g| g.uses.iter().any(|u| u.component == ci && u.port == pi))
            .expect("every mechanical port is in a group")
    };
    let mut body_of: Vec<Option<(usize, f64)>> = vec![None; mech.len()];
    let mut bodies: Vec<Body> = Vec::new();
    for start in 0..mech.len() {
        if body_of[start].is_some() {
            continue;
        }
        let b = bodies.len();
        let g = mech[start];
        let bname = g.name.clone().unwrap_or_else(|| {
            let u = &g.uses[0];
            format!("{}.{}", comps[u.component].name, TYPES[comps[u.component].ty].ports[u.port].name)
        });
        bodies.push(Body { name: bname, domain: g.domain, speed_source: None, x0: 0.0 });
        body_of[start] = Some((b, 1.0));
        let mut stack = vec![start];
        while let Some(s) = stack.pop() {
            let f = body_of[s].unwrap().1;
            for u in &mech[s].uses {
                let c = &comps[u.component];
                if TYPES[c.ty].name != "gearbox" {
                    continue;
                }
                // w_out = ratio w_in.
                let (other_port, factor) =
                    if u.port == 0 { (1, f * c.params[0]) } else { (0, f / c.params[0]) };
                let o = shaft_of(u.component, other_port);
                match body_of[o] {
                    None => {
                        body_of[o] = Some((b, factor));
                        stack.push(o);
                    }
                    Some((_, f0)) if (f0 - factor).abs() > 1e-12 * factor.abs() => {
                        return Err(src.error(
                            u.span.clone(),
                            &c.name,
                            "gearboxes form a loop with inconsistent ratios",
                        ));
                    }
                    Some(_) => {}
                }
            }
        }
    }
    for (gi, g) in mech.iter().enumerate() {
        let (b, f) = body_of[gi].unwrap();
        for u in &g.uses {
            comps[u.component].links[u.port] = Link::Body(b, f);
            let c = &comps[u.component];
            let decl = TYPES[c.ty];
            if decl.name == "speed_drive" {
                if let Some((other, _)) = bodies[b].speed_source {
                    return Err(src.error(
                        u.span.clone(),
                        &c.name,
                        format!("the shaft already has a speed drive ({})", comps[other].name),
                    ));
                }
                bodies[b].speed_source = Some((u.component, f));
            }
            if g.domain == Domain::Translational {
                if let Some(i) = decl.param("x0") {
                    bodies[b].x0 = c.params[i] / f;
                }
            }
        }
    }
    let network = Network { name, description, fluid, components: comps, nodes, bodies, experiment, thermal };
    let layout = network.layout();
    let e = network.evaluate(&layout, &network.initial_state(&layout));
    network.check_evaluation(&layout, &e).map_err(|m| src.error(0..0, "", m))?;
    Ok(network)
}

#[cfg(test)]
mod tests {
    use super::*;

    const HST: &str = include_str!("../../presets/hst.toml");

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
        let net = parse("hst.toml", HST).unwrap();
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
}
