//! `[interface]`: the variables a plant publishes, when they are not its quantities under their own
//! names (the contract FMUs keep SPEC's names this way). Each entry names the variable and what it
//! stands for: one quantity, several set together (`of = ["a", "b"]`), or a signed sum of outputs
//! (`of = "a + b - c"`); it may give its own description, and publish a tunable parameter as
//! fixed.

use toml::de::DeTable;

use super::syntax::{boolean, in_order, string, table, DescriptionError, Source};
use crate::engine::interface::{self, parse_sum, Declared, Interface};
use crate::engine::network::Network;

pub fn read(src: &Source, t: &DeTable, net: &Network) -> Result<Interface, DescriptionError> {
    let mut model_name = net.name.clone();
    let mut description = net.description.clone();
    let mut declared = Vec::new();
    let mut spans = Vec::new();
    for (k, v) in in_order(t) {
        let key = format!("interface.{}", k.get_ref());
        match k.get_ref().as_ref() {
            "model_name" => model_name = string(src, v, &key)?.to_string(),
            "description" => description = string(src, v, &key)?.to_string(),
            "variables" => {
                let items = v.get_ref().as_array().ok_or_else(|| {
                    src.error(v.span(), &key, "expected a list of { name = ..., of = ... }")
                })?;
                for (i, item) in items.iter().enumerate() {
                    let ikey = format!("{key}[{}]", i + 1);
                    declared.push(entry(src, table(src, item, &ikey)?, &ikey, item.span())?);
                    spans.push(item.span());
                }
            }
            _ => {
                return Err(src.error(
                    k.span(),
                    &key,
                    "unknown key (known: model_name, description, variables)",
                ));
            }
        }
    }
    interface::declared(net, model_name, description, &declared)
        .map_err(|(i, m)| src.error(spans[i].clone(), &declared[i].name, m))
}

fn entry(
    src: &Source,
    t: &DeTable,
    key: &str,
    span: std::ops::Range<usize>,
) -> Result<Declared, DescriptionError> {
    let (mut name, mut of, mut description, mut fixed) = (None, None, None, false);
    for (k, v) in in_order(t) {
        let kkey = format!("{key}.{}", k.get_ref());
        match k.get_ref().as_ref() {
            "name" => name = Some(string(src, v, &kkey)?.to_string()),
            "description" => description = Some(string(src, v, &kkey)?.to_string()),
            "fixed" => fixed = boolean(src, v, &kkey)?,
            "of" => {
                of = Some(match v.get_ref().as_array() {
                    Some(list) => list
                        .iter()
                        .map(|x| string(src, x, &kkey).map(|s| (1.0, s.to_string())))
                        .collect::<Result<Vec<_>, _>>()?,
                    None => parse_sum(string(src, v, &kkey)?).map_err(|m| src.error(v.span(), &kkey, m))?,
                })
            }
            _ => return Err(src.error(k.span(), &kkey, "unknown key (known: name, of, description, fixed)")),
        }
    }
    let name =
        name.ok_or_else(|| src.error(span.clone(), &format!("{key}.name"), "missing the variable's name"))?;
    let of =
        of.ok_or_else(|| src.error(span, &format!("{key}.of"), "missing what the variable stands for"))?;
    Ok(Declared { name, of, description, fixed })
}
