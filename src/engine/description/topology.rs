//! `[[connect]]`: the connections between the components' ports, which become hydraulic nodes and
//! rigid bodies. A component type's role says what it does to its node or body (a tank fixes a
//! node's pressure, a reservoir holds it, a speed source imposes a body's speed, a rigid link
//! joins two shafts into one body).
// `!(x > 0.0)` on purpose: it refuses NaN too.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::collections::BTreeMap;
use std::ops::Range;

use toml::de::DeValue;
use toml::Spanned;

use super::syntax::{in_order, is_identifier, number, string, table, DescriptionError, Source};
use crate::engine::library::{Domain, Role, TYPES};
use crate::engine::network::{Body, Component, Holder, Link, Node};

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

/// Reads the connections, links every port of `comps` and returns the nodes and bodies.
pub fn read(
    src: &Source,
    connects: Option<&Spanned<DeValue>>,
    comps: &mut [Component],
    comp_spans: &[Range<usize>],
) -> Result<(Vec<Node>, Vec<Body>), DescriptionError> {
    let mut groups = connections(src, connects, comps)?;
    // Hydraulic ports must be connected; a mechanical port left alone is a body of its own.
    let connected: BTreeMap<(usize, usize), ()> =
        groups.iter().flat_map(|g| g.uses.iter().map(|u| ((u.component, u.port), ()))).collect();
    for (ci, c) in comps.iter().enumerate() {
        for (pi, p) in TYPES[c.ty].ports.iter().enumerate() {
            if !connected.contains_key(&(ci, pi)) {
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
    let nodes = nodes(src, &groups, comps)?;
    let bodies = bodies(src, &groups, comps)?;
    Ok((nodes, bodies))
}

fn connections(
    src: &Source,
    connects: Option<&Spanned<DeValue>>,
    comps: &[Component],
) -> Result<Vec<Group>, DescriptionError> {
    let mut port_of: BTreeMap<(usize, usize), usize> = BTreeMap::new();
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
        let t = table(src, c, &key)?;
        let (mut gname, mut volume, mut p0, mut ports) = (None, 0.0, None, None);
        for (k, v) in in_order(t) {
            let kkey = format!("{key}.{}", k.get_ref());
            match k.get_ref().as_ref() {
                "name" => {
                    let s = string(src, v, &kkey)?;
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
                    volume = number(src, v, &kkey)?;
                    if !(0.0..=1.0).contains(&volume) {
                        return Err(src.error(
                            v.span(),
                            &kkey,
                            "non-physical value: a volume must lie in [0, 1] m3",
                        ));
                    }
                }
                "p0" => {
                    let x = number(src, v, &kkey)?;
                    if !(x > 0.0 && x <= 1e8) {
                        return Err(src.error(
                            v.span(),
                            &kkey,
                            "non-physical value: an absolute pressure must lie in (0, 1e8] Pa",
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
            let s = string(src, item, &format!("{key}.ports"))?;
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
            if let Some(other) = port_of.get(&(ci, pi)) {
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
            port_of.insert((ci, pi), g);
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
    Ok(groups)
}

fn nodes(src: &Source, groups: &[Group], comps: &mut [Component]) -> Result<Vec<Node>, DescriptionError> {
    let mut nodes = Vec::new();
    for Group { name, uses, volume, p0, .. } in groups.iter().filter(|g| g.domain == Domain::Hydraulic) {
        let n = nodes.len();
        let mut holder = Holder::State;
        for u in uses {
            comps[u.component].links[u.port] = Link::Node(n);
            let held = match TYPES[comps[u.component].ty].role {
                Role::Tank if u.port == 0 => Holder::Tank(u.component),
                Role::Reservoir { .. } if u.port == 0 => Holder::Reservoir(u.component),
                _ => continue,
            };
            if let Holder::Tank(other) | Holder::Reservoir(other) = holder {
                return Err(src.error(
                    u.span.clone(),
                    "",
                    format!(
                        "node `{}` is held by two components ({} and {}): tanks and reservoirs each need a node of their own",
                        name.as_deref().unwrap_or(""),
                        comps[other].name,
                        comps[u.component].name
                    ),
                ));
            }
            holder = held;
        }
        nodes.push(Node {
            name: name.clone().unwrap_or_default(),
            volume: *volume,
            p0: p0.unwrap_or(1e5),
            holder,
            p_start: 0.0,
        });
    }
    Ok(nodes)
}

/// Bodies: shafts joined by rigid links become one body with a speed factor per shaft.
fn bodies(src: &Source, groups: &[Group], comps: &mut [Component]) -> Result<Vec<Body>, DescriptionError> {
    let mech: Vec<&Group> = groups.iter().filter(|g| g.domain != Domain::Hydraulic).collect();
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
        bodies.push(Body { name: bname, domain: g.domain, speed_source: None, x0_from: None, v_start: 0.0 });
        body_of[start] = Some((b, 1.0));
        let mut stack = vec![start];
        while let Some(s) = stack.pop() {
            let f = body_of[s].expect("set before it is stacked").1;
            for u in &mech[s].uses {
                let c = &comps[u.component];
                if !matches!(TYPES[c.ty].role, Role::RigidLink) {
                    continue;
                }
                // w_1 = ratio w_0.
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
        let (b, f) = body_of[gi].expect("every group belongs to a body");
        for u in &g.uses {
            comps[u.component].links[u.port] = Link::Body(b, f);
            let c = &comps[u.component];
            let decl = TYPES[c.ty];
            if matches!(decl.role, Role::SpeedSource) && u.port == 0 {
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
                    bodies[b].x0_from = Some((u.component, i, f));
                }
            }
        }
    }
    Ok(bodies)
}
