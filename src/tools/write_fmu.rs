//! Writes a copy of an FMU whose start values are new (fitted) ones: the binary reads them from
//! `resources/start_values.txt`, and modelDescription.xml declares them, so importers agree. The
//! interface (and so the GUID) is unchanged.

use std::io::{Read, Write};
use std::path::Path;

use quick_xml::events::{BytesStart, Event};

use super::settings::Settings;

const START_VALUES: &str = "resources/start_values.txt";

fn format_value(v: f64, boolean: bool) -> String {
    if boolean {
        (v != 0.0).to_string()
    } else {
        format!("{v:?}")
    }
}

/// modelDescription.xml with the start attributes of `settings` replaced.
pub fn rewrite_starts(xml: &str, settings: &Settings) -> Result<String, String> {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut writer = quick_xml::Writer::new(Vec::new());
    let mut current: Option<String> = None;
    let mut done: Vec<&str> = Vec::new();
    loop {
        let ev = reader.read_event().map_err(|e| format!("modelDescription.xml: {e}"))?;
        match ev {
            Event::Eof => break,
            Event::Start(ref e) | Event::Empty(ref e) if e.name().as_ref() == "ScalarVariable" => {
                current =
                    e.attributes().filter_map(Result::ok).find(|a| a.key.as_ref() == "name").and_then(|a| {
                        a.normalized_value(quick_xml::XmlVersion::Implicit1_0).ok().map(|v| v.into_owned())
                    });
                writer.write_event(ev.clone()).map_err(|e| e.to_string())?;
            }
            Event::Empty(ref e) if matches!(e.name().as_ref(), "Real" | "Boolean") => {
                let boolean = e.name().as_ref() == "Boolean";
                let hit = current.as_ref().and_then(|n| settings.iter().rev().find(|(s, _)| s == n));
                match hit {
                    Some((name, v)) => {
                        let mut out = BytesStart::new(e.name().as_ref().to_string());
                        for a in e.attributes().filter_map(Result::ok) {
                            if a.key.as_ref() != "start" {
                                out.push_attribute(a);
                            }
                        }
                        out.push_attribute(("start", format_value(*v, boolean).as_str()));
                        writer.write_event(Event::Empty(out)).map_err(|e| e.to_string())?;
                        done.push(name.as_str());
                    }
                    None => writer.write_event(ev.clone()).map_err(|e| e.to_string())?,
                }
            }
            other => writer.write_event(other).map_err(|e| e.to_string())?,
        }
    }
    if let Some((missing, _)) = settings.iter().find(|(n, _)| !done.contains(&n.as_str())) {
        return Err(format!("the FMU has no settable variable {missing}"));
    }
    String::from_utf8(writer.into_inner()).map_err(|e| e.to_string())
}

/// The bytes of a copy of the FMU `input` with new start values.
pub fn fmu_with_start_values(
    input: &Path,
    settings: &Settings,
    booleans: &[String],
) -> Result<Vec<u8>, String> {
    let file = std::fs::File::open(input).map_err(|e| format!("{}: {e}", input.display()))?;
    let mut zin = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", input.display()))?;
    let mut zout = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let options =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for i in 0..zin.len() {
        let mut entry = zin.by_index(i).map_err(|e| e.to_string())?;
        let name = entry.name().map_err(|e| e.to_string())?.to_string();
        if name == START_VALUES {
            continue;
        }
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).map_err(|e| e.to_string())?;
        if name == "modelDescription.xml" {
            let xml = String::from_utf8(bytes).map_err(|e| e.to_string())?;
            bytes = rewrite_starts(&xml, settings)?.into_bytes();
        }
        zout.start_file(name.as_str(), options).map_err(|e| e.to_string())?;
        zout.write_all(&bytes).map_err(|e| e.to_string())?;
    }
    let mut text = String::from("# start values written by `eha fit --write-fmu`\n");
    for (n, v) in settings {
        text += &format!("{n} = {}\n", format_value(*v, booleans.contains(n)));
    }
    zout.start_file(START_VALUES, options).map_err(|e| e.to_string())?;
    zout.write_all(text.as_bytes()).map_err(|e| e.to_string())?;
    Ok(zout.finish().map_err(|e| e.to_string())?.into_inner())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn replaces_only_the_named_starts() {
        let xml = r#"<m><ModelVariables><ScalarVariable name="a" valueReference="0"><Real unit="m" start="1.0"/></ScalarVariable><ScalarVariable name="b.enabled" valueReference="1"><Boolean start="false"/></ScalarVariable></ModelVariables></m>"#;
        let out = rewrite_starts(xml, &vec![("b.enabled".into(), 1.0)]).unwrap();
        assert!(out.contains(r#"<Boolean start="true"/>"#) && out.contains(r#"start="1.0""#), "{out}");
        assert!(rewrite_starts(xml, &vec![("c".into(), 1.0)]).unwrap_err().contains("c"));
    }
}
