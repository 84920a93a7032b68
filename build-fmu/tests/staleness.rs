//! The files committed under `modelDescription/` are exactly what the
//! generator produces from the current variable table.

use std::fs;

use build_fmu::{committed_model_description_path, workspace_root, FmiVersion};

const REGENERATE: &str = "run `cargo run -p build-fmu -- --write-model-descriptions`";

#[test]
fn committed_model_descriptions_are_current() {
    for version in FmiVersion::ALL {
        let relative = committed_model_description_path(version);
        let committed =
            fs::read_to_string(workspace_root().join(&relative)).unwrap_or_else(|error| {
                panic!(
                    "{} cannot be read ({error}): {REGENERATE}",
                    relative.display()
                )
            });
        let generated = version.model_description();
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
}
