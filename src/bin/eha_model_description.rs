//! Prints modelDescription.xml of a built-in variant (by modelIdentifier) or of a plant
//! description (`--plant FILE`), for build.rs to package, or (`--markdown`) a variable table for
//! docs/variables.md.

use eha::fmi::{model_description, FmuModel};
use eha::fmu::{Config, Model};

fn main() {
    let builtin = Model::builtin();
    let ids: Vec<String> = builtin.iter().map(|c| Model::variant(c).model_identifier).collect();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let find = |id: &str| ids.iter().position(|v| v == id).map(|i| builtin[i].clone());
    let plant = |file: &str| {
        Config::from_description(std::path::Path::new(file)).unwrap_or_else(|e| {
            eprintln!("{e}");
            std::process::exit(2)
        })
    };
    let config = match args.iter().map(String::as_str).collect::<Vec<_>>().as_slice() {
        ["--list"] => {
            println!("{}", ids.join("\n"));
            return;
        }
        ["--markdown", "--plant", file] => {
            print!("{}", model_description::markdown_table(&Model::variables(&plant(file))));
            return;
        }
        ["--markdown", id] if find(id).is_some() => {
            print!("{}", model_description::markdown_table(&Model::variables(&find(id).unwrap())));
            return;
        }
        ["--plant", file] => plant(file),
        [id] if find(id).is_some() => find(id).unwrap(),
        _ => {
            eprintln!(
                "usage: eha-model-description [--markdown] (<modelIdentifier> | --plant FILE.toml) | --list   (known: {})",
                ids.join(", ")
            );
            std::process::exit(2);
        }
    };
    print!("{}", model_description::model_description::<Model>(&config));
}
