//! The vehicle FMU's generated model descriptions (from its own table, through the generic
//! generator): they parse with fmi-rs and pass its validation, declare Co-Simulation only, no
//! enumerations, the table's variables with their value references, feedthrough only for the
//! accelerations, the mount names the isolator's base uses, and the committed copies are current.

use build_fmu::FmiVersion;
use build_fmu::{committed_vehicle_model_description_path, vehicle_model_info, workspace_root};
use coupled_isolator::variables::{by_name, Causality};
use fmi_rs::model_description::{fmi2, fmi3};
use vehicle::fmu::{Var, VARIABLES};

#[test]
fn fmi2_parses_validates_and_is_co_simulation_only() {
    let text = vehicle_model_info().model_description(FmiVersion::Fmi2);
    let md = fmi2::ModelDescription::from_string(&text).expect("fmi-rs reads it");
    let problems: Vec<String> = md.validate().into_iter().map(|p| p.message).collect();
    assert!(problems.is_empty(), "{problems:#?}");
    assert!(md.modelExchange.is_none());
    let cs = md.coSimulation.as_ref().expect("CoSimulation");
    assert_eq!(cs.modelIdentifier, "VehicleRoadInput");
    assert!(cs.canGetAndSetFMUstate && cs.canSerializeFMUstate);
    assert_eq!(md.guid, vehicle_model_info().instantiation_token);
    assert_eq!(md.modelVariables.len(), VARIABLES.len());
    for (vr, (variable, row)) in md.modelVariables.iter().zip(&VARIABLES).enumerate() {
        assert_eq!(variable.name, row.name);
        assert_eq!(variable.valueReference as usize, vr);
    }
    assert!(
        !text.contains("<Enumeration"),
        "libcosim ignores enumerations"
    );
    // Outputs: the accelerations depend on the three load inputs (1-based indices), the rest
    // on no input.
    let inputs: Vec<String> = [Var::MountFx, Var::MountFy, Var::MountTorque]
        .iter()
        .map(|v| (v.vr() + 1).to_string())
        .collect();
    let ay = format!(
        "<Unknown index=\"{}\" dependencies=\"{}\"/>",
        Var::MountAy.vr() + 1,
        inputs.join(" ")
    );
    assert!(text.contains(&ay), "{text}");
    let y = format!(
        "<Unknown index=\"{}\" dependencies=\"\"/>",
        Var::MountY.vr() + 1
    );
    assert!(text.contains(&y), "{text}");
}

#[test]
fn fmi3_parses_validates_and_is_co_simulation_only() {
    let text = vehicle_model_info().model_description(FmiVersion::Fmi3);
    let md = fmi3::ModelDescription::from_string(&text).expect("fmi-rs reads it");
    let problems: Vec<String> = md.validate().into_iter().map(|p| p.message).collect();
    assert!(problems.is_empty(), "{problems:#?}");
    assert!(md.modelExchange.is_none());
    let cs = md.coSimulation.as_ref().expect("CoSimulation");
    assert_eq!(cs.modelIdentifier, "VehicleRoadInput");
    assert!(!cs.hasEventMode);
    assert!(text.contains("<Int32 name=\"road.class\""), "{text}");
    assert!(!text.contains("<Enumeration"));
}

#[test]
fn mount_variables_carry_the_isolators_base_names_with_opposite_causality() {
    for member in ["x", "y", "theta", "vx", "vy", "omega", "fx", "fy", "torque"] {
        let mount = VARIABLES
            .iter()
            .find(|v| v.name == format!("mount.{member}"))
            .unwrap_or_else(|| panic!("mount.{member}"));
        let base = by_name(&format!("base.{member}")).expect("the isolator's base variable");
        assert_eq!(mount.unit, base.unit, "{member}");
        let expected = match base.causality {
            Causality::Input => Causality::Output,
            _ => Causality::Input,
        };
        assert_eq!(mount.causality, expected, "{member}");
    }
}

#[test]
fn committed_vehicle_model_descriptions_are_current() {
    for version in FmiVersion::ALL {
        let path = workspace_root().join(committed_vehicle_model_description_path(version));
        let committed =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            committed == vehicle_model_info().model_description(version),
            "{} is stale: run `cargo run -p build-fmu -- --write-model-descriptions`",
            path.display()
        );
    }
}
