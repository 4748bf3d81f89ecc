//! `eha build`: an FMU from a plant description, without compiling anything. The FMU binary is
//! the one this tool was built with (it reads `resources/plant.toml` when instantiated); the
//! description gives modelDescription.xml and goes into the resources.

use std::io::Write;
use std::path::Path;

use crate::fmi::{model_description, FmuModel};
use crate::fmu::{Config, Model, PLANT_FILE};

/// The FMU binaries packaged by build.rs, embedded (empty when built with EHA_SKIP_FMU).
const LINUX64: &[u8] = include_bytes!(env!("EHA_FMU_LINUX64"));
const WIN64: &[u8] = include_bytes!(env!("EHA_FMU_WIN64"));

/// What `build` wrote.
pub struct Built {
    pub model_identifier: String,
    pub guid: String,
    pub variables: usize,
    pub platforms: Vec<&'static str>,
}

/// The FMU's bytes for the description in `config` (errors name file, line, column and key).
pub fn fmu_bytes(config: &Path) -> Result<(Vec<u8>, Built), String> {
    let text = std::fs::read(config).map_err(|e| format!("{}: {e}", config.display()))?;
    let model = Config::from_description(config)?;
    if LINUX64.is_empty() {
        return Err(
            "this eha was built without the FMU binary (EHA_SKIP_FMU): rebuild it without that variable"
                .into(),
        );
    }
    let id = Model::variant(&model).model_identifier;
    let xml = model_description::model_description::<Model>(&model);
    let mut files: Vec<(String, &[u8])> = vec![
        ("modelDescription.xml".into(), xml.as_bytes()),
        (format!("binaries/linux64/{id}.so"), LINUX64),
        (format!("resources/{PLANT_FILE}"), &text),
    ];
    let mut platforms = vec!["linux64"];
    if !WIN64.is_empty() {
        files.push((format!("binaries/win64/{id}.dll"), WIN64));
        platforms.push("win64");
    }
    let mut w = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let options =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (name, bytes) in &files {
        w.start_file(name.as_str(), options).map_err(|e| e.to_string())?;
        w.write_all(bytes).map_err(|e| e.to_string())?;
    }
    let bytes = w.finish().map_err(|e| e.to_string())?.into_inner();
    let built = Built {
        model_identifier: id,
        guid: model_description::guid::<Model>(&model),
        variables: Model::variables(&model).len(),
        platforms,
    };
    Ok((bytes, built))
}
