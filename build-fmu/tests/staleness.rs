//! The files committed under `modelDescription/` (and the vehicle's terminals under
//! `vehicle-fmu/modelDescription/`) are exactly what the generator produces from the current
//! variable tables. The vehicle's model descriptions: `tests/vehicle.rs`.

use std::fs;

use build_fmu::{
    committed_model_description_path, committed_terminals_and_icons_path,
    committed_vehicle_terminals_and_icons_path, fmi3_terminals_and_icons,
    vehicle_terminals_and_icons, workspace_root, FmiVersion,
};
use std::path::Path;

const REGENERATE: &str = "run `cargo run -p build-fmu -- --write-model-descriptions`";

/// Panics with the first differing line if the committed `relative` file is not `generated`.
fn assert_current(relative: &Path, generated: &str) {
    let committed = fs::read_to_string(workspace_root().join(relative)).unwrap_or_else(|error| {
        panic!(
            "{} cannot be read ({error}): {REGENERATE}",
            relative.display()
        )
    });
    if committed != generated {
        let first_difference = committed
            .lines()
            .zip(generated.lines())
            .position(|(old, new)| old != new)
            .map_or_else(
                || "the files differ in length".to_owned(),
                |line| format!("first difference at line {}", line + 1),
            );
        panic!(
            "{} is stale ({first_difference}): {REGENERATE}",
            relative.display()
        );
    }
}

#[test]
fn committed_model_descriptions_are_current() {
    for version in FmiVersion::ALL {
        assert_current(
            &committed_model_description_path(version),
            &version.model_description(),
        );
    }
}

#[test]
fn committed_terminals_and_icons_are_current() {
    assert_current(
        &committed_terminals_and_icons_path(),
        &fmi3_terminals_and_icons(),
    );
}

#[test]
fn committed_vehicle_terminals_and_icons_are_current() {
    assert_current(
        &committed_vehicle_terminals_and_icons_path(),
        &vehicle_terminals_and_icons(),
    );
}
