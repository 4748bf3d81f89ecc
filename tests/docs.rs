//! The reference pages that restate the code: docs/variables.md holds the variable tables that
//! `eha-model-description --markdown` generates for the contract FMUs, so that the page cannot
//! drift from the FMUs' interface.

use eha::fmi::{model_description, FmuModel};
use eha::fmu::Model;

const VARIABLES_MD: &str = include_str!("../docs/variables.md");

fn table(id: &str) -> String {
    let config = Model::builtin()
        .into_iter()
        .find(|c| Model::variant(c).model_identifier == id)
        .unwrap_or_else(|| panic!("no built-in {id}"));
    model_description::markdown_table(&Model::variables(&config))
}

#[test]
fn variables_md_holds_the_generated_table_of_eha_crane() {
    let t = table("eha_crane");
    assert!(t.lines().count() > 100, "the table is the whole interface");
    assert!(
        VARIABLES_MD.contains(&t),
        "docs/variables.md must contain the output of `eha-model-description --markdown eha_crane` verbatim"
    );
}

#[test]
fn variables_md_lists_every_row_where_eha_crane_torque_differs() {
    let crane: Vec<String> = table("eha_crane").lines().map(String::from).collect();
    let torque = table("eha_crane_torque");
    let differing: Vec<&str> = torque.lines().filter(|l| !crane.iter().any(|c| c == l)).collect();
    // The shaft speed is a state of the torque variant only: Model Exchange adds its derivative,
    // multiple shooting its restart speed.
    assert_eq!(
        differing.len(),
        5,
        "motor_torque, motor_speed, J_motor, der(motor_speed), drive.shaft.w_start: {differing:?}"
    );
    for row in differing {
        assert!(VARIABLES_MD.contains(row), "docs/variables.md lacks the torque variant's row {row}");
    }
}
