//! The states of the models the FMU binary serves hold finite numbers only, so the check that
//! refuses a deserialized FMU state with a NaN or an infinity (src/fmi/instance.rs) refuses no
//! state a model can be in: the built-in variants and every preset, after initialization and
//! after 0.2 s of steps.

use eha::fmi::serialize::first_non_finite;
use eha::fmi::FmuModel;
use eha::fmu::{Config, Model};

#[test]
fn the_states_of_the_models_hold_no_non_finite_number() {
    let mut configs = Model::builtin();
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("presets");
    let mut presets: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).collect();
    presets.retain(|p| p.extension().is_some_and(|x| x == "toml"));
    presets.sort();
    assert!(presets.len() >= 5, "{presets:?}");
    for p in presets {
        configs.push(Config::from_description(&p).unwrap());
    }
    for config in configs {
        let id = Model::variant(&config).model_identifier;
        let mut m = Model::new(&config);
        m.initialize(0.0, None).unwrap();
        assert_eq!(first_non_finite(&m), None, "{id} after initialization");
        for _ in 0..200 {
            m.do_step(1e-3).unwrap();
        }
        assert_eq!(first_non_finite(&m), None, "{id} after 0.2 s");
    }
}
