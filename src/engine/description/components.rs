//! `[components.<name>]`: each component's type, parameters, options, effects and input start
//! values, checked against its type.

use std::ops::Range;

use toml::de::DeTable;

use super::syntax::{
    effect_table, in_order, is_identifier, number, params, string, table, DescriptionError, Source,
};
use crate::engine::library::{self, TermSetting, TYPES};
use crate::engine::network::Component;

/// The components in the order of the description, with the span of each one's key. With
/// `every_effect`, each carries, after the effects it declares, every other effect of the
/// library that applies to its type, switched off at its defaults.
pub fn read(
    src: &Source,
    ctable: &DeTable,
    cspan: Range<usize>,
    every_effect: bool,
) -> Result<(Vec<Component>, Vec<Range<usize>>), DescriptionError> {
    let mut comps: Vec<Component> = Vec::new();
    let mut spans: Vec<Range<usize>> = Vec::new();
    for (k, v) in in_order(ctable) {
        let cname = k.get_ref().to_string();
        if !is_identifier(&cname) {
            return Err(src.error(
                k.span(),
                &cname,
                "a component name must be an identifier (letters, digits, _)",
            ));
        }
        let t = table(src, v, &cname)?;
        let (_, tv) = t
            .iter()
            .find(|(k, _)| k.get_ref() == "type")
            .ok_or_else(|| src.error(k.span(), &format!("{cname}.type"), "missing the component's type"))?;
        let tname = string(src, tv, &format!("{cname}.type"))?;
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
        let mut options: Vec<Option<usize>> = decl.options.iter().map(|o| o.default).collect();
        let mut terms = Vec::new();
        let mut inputs = vec![0.0; decl.inputs.len()];
        for (pk, pv) in in_order(t) {
            let key = format!("{cname}.{}", pk.get_ref());
            match pk.get_ref().as_ref() {
                "type" => {}
                "terms" | "effects" => {
                    for (tk, tv) in in_order(table(src, pv, &key)?) {
                        let tkey = format!("{key}.{}", tk.get_ref());
                        let term = decl.effect(tk.get_ref()).ok_or_else(|| {
                            let known: Vec<&str> = decl.effects().map(library_name).collect();
                            src.error(
                                tk.span(),
                                &tkey,
                                format!(
                                    "unknown effect for a {tname} (known: {})",
                                    if known.is_empty() { "none".to_string() } else { known.join(", ") }
                                ),
                            )
                        })?;
                        if terms.iter().any(|s: &TermSetting| s.term == term) {
                            return Err(src.error(tk.span(), &tkey, "the effect is declared twice"));
                        }
                        let spec = crate::physics::effects::LIBRARY[term].params;
                        let (enabled, values) =
                            effect_table(src, table(src, tv, &tkey)?, spec, &format!("{tkey}."), tk.span())?;
                        terms.push(
                            TermSetting::new(decl, term, enabled, values).expect("the effect applies here"),
                        );
                    }
                }
                o if decl.option(o).is_some() => {
                    let i = decl.option(o).expect("checked by the guard");
                    let s = string(src, pv, &key)?;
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
                    let at = decl.inputs.iter().position(|s| s.name == i).expect("checked by the guard");
                    inputs[at] = number(src, pv, &key)?;
                }
                _ => numbers.push((pk, pv)),
            }
        }
        let specs: Vec<_> = decl.params.iter().map(|p| (p.spec, p.required)).collect();
        let values = params(src, &numbers, &specs, &format!("{cname}."), k.span())?;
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
        if every_effect {
            for e in decl.effects() {
                if !terms.iter().any(|s| s.term == e) {
                    let values =
                        crate::physics::effects::LIBRARY[e].params.iter().map(|p| p.default).collect();
                    terms.push(TermSetting::new(decl, e, false, values).expect("the effect applies here"));
                }
            }
        }
        comps.push(Component::new(cname, ty, values, options, terms, inputs));
        spans.push(k.span());
    }
    if comps.is_empty() {
        return Err(src.error(cspan, "components", "a plant needs components"));
    }
    Ok((comps, spans))
}

fn library_name(e: usize) -> &'static str {
    crate::physics::effects::LIBRARY[e].name
}
