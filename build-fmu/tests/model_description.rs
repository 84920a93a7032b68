//! The generated model descriptions parse with fmi-rs, pass its validation,
//! and pass structural checks fmi-rs does not make. The checks work on the
//! parsed XML (not on the generator's own data), and a few mutated documents
//! prove that they can fail.

use std::collections::{HashMap, HashSet};

use build_fmu::{fmi2_model_description, fmi3_model_description};
use coupled_isolator::variables::{
    derivative_dependencies, derivative_initial_dependencies, initial_dependencies,
    instantiation_token, output_dependencies, state_dependencies, Causality, ValueType, Var,
    ENUMERATION_TYPES, STATE_DERIVATIVES, VARIABLES,
};
use fmi_rs::model_description::{fmi2, fmi3};

fn parse_fmi2(text: &str) -> fmi2::ModelDescription {
    fmi2::ModelDescription::from_string(text)
        .unwrap_or_else(|error| panic!("fmi-rs cannot read the FMI 2.0 description: {error}"))
}

fn parse_fmi3(text: &str) -> fmi3::ModelDescription {
    fmi3::ModelDescription::from_string(text)
        .unwrap_or_else(|error| panic!("fmi-rs cannot read the FMI 3.0 description: {error}"))
}

fn outputs_in_table_order() -> Vec<Var> {
    VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.id)
        .collect()
}

fn is_strictly_ascending(list: &[u32]) -> bool {
    list.windows(2).all(|pair| pair[0] < pair[1])
}

/// Problems fmi-rs's validation does not look for, FMI 2.0.
fn fmi2_structure_problems(text: &str) -> Vec<String> {
    let md = &parse_fmi2(text);
    let declarations = Fmi2Declarations::read(text);
    use fmi2::{Causality as C, Initial, VariableType as T};
    let mut problems = Vec::new();

    if md.modelVariables.len() != VARIABLES.len() {
        problems.push(format!(
            "{} variables, the table has {}",
            md.modelVariables.len(),
            VARIABLES.len()
        ));
    }
    for variable in &VARIABLES {
        let found: Vec<(usize, &fmi2::ScalarVariable)> = md
            .modelVariables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.name == variable.name)
            .collect();
        match found.as_slice() {
            [(position, scalar)] => {
                if scalar.valueReference != variable.id.vr() {
                    problems.push(format!(
                        "{} has VR {}",
                        variable.name, scalar.valueReference
                    ));
                }
                if *position != variable.id.index() {
                    problems.push(format!("{} is at position {position}", variable.name));
                }
            }
            other => problems.push(format!("{} appears {} times", variable.name, other.len())),
        }
    }
    // VRs unique per base type (Enumeration shares the Integer space).
    let mut seen: HashSet<(&str, u32)> = HashSet::new();
    for v in &md.modelVariables {
        let space = match v.variableType {
            T::Enumeration { .. } => "Integer",
            ref other => other.name(),
        };
        if !seen.insert((space, v.valueReference)) {
            problems.push(format!("VR {} reused within {space}", v.valueReference));
        }
    }

    let by_index = |index: u32| md.variable_by_index(index).ok();
    let output_indices: Vec<u32> = md
        .modelVariables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == C::Output)
        .map(|(position, _)| position as u32 + 1)
        .collect();
    // Variables with a `derivative` attribute, and the states they name.
    let derivative_indices: Vec<u32> = md
        .modelVariables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.variableType.derivative().is_ok())
        .map(|(position, _)| position as u32 + 1)
        .collect();
    let state_indices: HashSet<u32> = md
        .modelVariables
        .iter()
        .filter_map(|v| v.variableType.derivative().ok())
        .collect();
    // Outputs (the states among them) and derivatives are all calculated.
    let initial_indices: Vec<u32> = [output_indices.clone(), derivative_indices.clone()].concat();
    for (list_name, list, expected) in [
        ("Outputs", &md.outputs, &output_indices),
        ("Derivatives", &md.derivatives, &derivative_indices),
        ("InitialUnknowns", &md.initialUnknowns, &initial_indices),
    ] {
        let listed: Vec<u32> = list.iter().map(|u| u.index).collect();
        if listed != *expected {
            problems.push(format!("{list_name} lists {listed:?}, expected every output once in index order {expected:?}"));
        }
        for unknown in list {
            let Some(dependencies) = &unknown.dependencies else {
                problems.push(format!(
                    "{list_name} {}: no dependencies attribute",
                    unknown.index
                ));
                continue;
            };
            if !is_strictly_ascending(dependencies) {
                problems.push(format!(
                    "{list_name} {}: dependencies not ascending: {dependencies:?}",
                    unknown.index
                ));
            }
            for &dependency in dependencies {
                let Some(known) = by_index(dependency) else {
                    problems.push(format!(
                        "{list_name} {}: no variable {dependency}",
                        unknown.index
                    ));
                    continue;
                };
                let allowed = match list_name {
                    // FMI 2.0: the knowns of outputs and derivatives are the
                    // inputs, the continuous states and the independent variable.
                    "Outputs" | "Derivatives" => {
                        matches!(known.causality, C::Input | C::Independent)
                            || state_indices.contains(&dependency)
                    }
                    // Initial unknowns: inputs and initial="exact" variables.
                    _ => known.causality == C::Input || known.initial == Some(Initial::Exact),
                };
                if !allowed {
                    problems.push(format!(
                        "{list_name} {}: depends on {} ({:?}), which is not a known",
                        unknown.index, known.name, known.causality
                    ));
                }
            }
        }
    }

    for v in &md.modelVariables {
        let calculated = v.initial == Some(Initial::Calculated) || v.causality == C::Independent;
        if calculated && v.variableType.has_start() {
            problems.push(format!("{} is calculated but has a start", v.name));
        }
        if let T::Real {
            unit: Some(unit), ..
        } = &v.variableType
        {
            if !declarations.units.contains(unit) {
                problems.push(format!("{}: unit {unit} is not defined", v.name));
            }
        }
        if let T::Enumeration {
            declaredType,
            start,
            ..
        } = &v.variableType
        {
            match declarations.enumerations.get(declaredType) {
                Some(values) => {
                    if let Some(start) = start {
                        if !values.iter().any(|value| value.to_string() == *start) {
                            problems.push(format!("{}: start {start} is no item", v.name));
                        }
                    }
                }
                None => problems.push(format!("{}: type {declaredType} is not defined", v.name)),
            }
        }
    }
    problems
}

/// Unit names and enumeration types of an FMI 2.0 file, read with roxmltree:
/// fmi-rs 0.3.4's FMI 2.0 reader never fills `unitDefintions` (it looks for
/// a misspelt `<UnitDefintions>`) and keeps only the first `<SimpleType>`.
struct Fmi2Declarations {
    units: HashSet<String>,
    /// Type name -> item values, in order.
    enumerations: HashMap<String, Vec<i64>>,
}

impl Fmi2Declarations {
    fn read(text: &str) -> Self {
        let document = roxmltree::Document::parse(text).expect("well-formed XML");
        let units = document
            .descendants()
            .filter(|n| {
                n.has_tag_name("Unit")
                    && n.parent()
                        .is_some_and(|p| p.has_tag_name("UnitDefinitions"))
            })
            .filter_map(|n| n.attribute("name").map(str::to_owned))
            .collect();
        let enumerations = document
            .descendants()
            .filter(|n| n.has_tag_name("SimpleType"))
            .filter_map(|simple_type| {
                let enumeration = simple_type
                    .children()
                    .find(|n| n.has_tag_name("Enumeration"))?;
                let values = enumeration
                    .children()
                    .filter(|n| n.has_tag_name("Item"))
                    .filter_map(|item| item.attribute("value")?.parse().ok())
                    .collect();
                Some((simple_type.attribute("name")?.to_owned(), values))
            })
            .collect();
        Self {
            units,
            enumerations,
        }
    }
}

/// Problems fmi-rs's validation does not look for, FMI 3.0.
fn fmi3_structure_problems(md: &fmi3::ModelDescription) -> Vec<String> {
    use fmi3::{Causality as C, Initial, VariableType as T};
    let mut problems = Vec::new();

    if md.modelVariables.len() != VARIABLES.len() {
        problems.push(format!(
            "{} variables, the table has {}",
            md.modelVariables.len(),
            VARIABLES.len()
        ));
    }
    for variable in &VARIABLES {
        let found: Vec<&fmi3::ModelVariable> = md
            .modelVariables
            .iter()
            .filter(|v| v.name == variable.name)
            .collect();
        match found.as_slice() {
            [one] if one.valueReference == variable.id.vr() => {}
            [one] => problems.push(format!("{} has VR {}", variable.name, one.valueReference)),
            other => problems.push(format!("{} appears {} times", variable.name, other.len())),
        }
    }

    let by_vr: HashMap<u32, &fmi3::ModelVariable> = md
        .modelVariables
        .iter()
        .map(|v| (v.valueReference, v))
        .collect();
    let output_vrs: Vec<u32> = md
        .modelVariables
        .iter()
        .filter(|v| v.causality == C::Output)
        .map(|v| v.valueReference)
        .collect();
    let derivative_vrs: Vec<u32> = md
        .modelVariables
        .iter()
        .filter(|v| v.variableType.derivative().is_some())
        .map(|v| v.valueReference)
        .collect();
    let state_vrs: HashSet<u32> = md
        .modelVariables
        .iter()
        .filter_map(|v| v.variableType.derivative())
        .collect();
    let initial_vrs: Vec<u32> = [output_vrs.clone(), derivative_vrs.clone()].concat();
    for (list_name, list, expected) in [
        ("Output", &md.outputs, &output_vrs),
        (
            "ContinuousStateDerivative",
            &md.derivatives,
            &derivative_vrs,
        ),
        ("InitialUnknown", &md.initialUnknowns, &initial_vrs),
    ] {
        let listed: Vec<u32> = list.iter().map(|u| u.valueReference).collect();
        if listed != *expected {
            problems.push(format!(
                "{list_name}s list {listed:?}, expected every output once in order {expected:?}"
            ));
        }
        for unknown in list {
            let Some(dependencies) = &unknown.dependencies else {
                problems.push(format!(
                    "{list_name} {}: no dependencies attribute",
                    unknown.valueReference
                ));
                continue;
            };
            if !is_strictly_ascending(dependencies) {
                problems.push(format!(
                    "{list_name} {}: dependencies not ascending: {dependencies:?}",
                    unknown.valueReference
                ));
            }
            for dependency in dependencies {
                let Some(known) = by_vr.get(dependency) else {
                    problems.push(format!(
                        "{list_name} {}: no variable with VR {dependency}",
                        unknown.valueReference
                    ));
                    continue;
                };
                let allowed = match list_name {
                    // FMI 3.0: inputs, parameters, continuous states and the
                    // independent variable are knowns of outputs and derivatives.
                    "Output" | "ContinuousStateDerivative" => {
                        matches!(known.causality, C::Input | C::Parameter | C::Independent)
                            || state_vrs.contains(dependency)
                    }
                    _ => known.causality == C::Input || known.initial == Some(Initial::Exact),
                };
                if !allowed {
                    problems.push(format!(
                        "{list_name} {}: depends on {} ({:?}), which is not a known",
                        unknown.valueReference, known.name, known.causality
                    ));
                }
            }
        }
    }

    let unit_names: HashSet<&str> = md.unitDefinitions.iter().map(|u| u.name.as_str()).collect();
    for v in &md.modelVariables {
        let calculated = v.initial == Some(Initial::Calculated) || v.causality == C::Independent;
        if calculated && v.variableType.has_start() {
            problems.push(format!("{} is calculated but has a start", v.name));
        }
        if let Some(unit) = md.get_unit(v) {
            if !unit_names.contains(unit) {
                problems.push(format!("{}: unit {unit} is not defined", v.name));
            }
        }
        if let T::Enumeration { declaredType, .. } = &v.variableType {
            if !matches!(
                md.get_type_definition(declaredType),
                Some(fmi3::TypeDefinition::Enumeration { .. })
            ) {
                problems.push(format!("{}: type {declaredType} is not defined", v.name));
            }
        }
    }
    problems
}

#[test]
fn fmi2_passes_fmi_rs_validation() {
    let md = parse_fmi2(&fmi2_model_description());
    let problems: Vec<String> = md.validate().into_iter().map(|p| p.message).collect();
    assert!(problems.is_empty(), "{problems:#?}");
    assert_eq!(md.guid, instantiation_token());
    let cs = md.coSimulation.as_ref().expect("CoSimulation element");
    assert_eq!(cs.modelIdentifier, "CoupledIsolator");
    assert!(cs.canHandleVariableCommunicationStepSize && cs.canInterpolateInputs);
    assert!(
        cs.canGetAndSetFMUstate && cs.canSerializeFMUstate && cs.canNotUseMemoryManagementFunctions
    );
    assert_eq!(cs.maxOutputDerivativeOrder, 2);
    // One binary serves both interfaces; only Model Exchange has derivatives.
    let me = md.modelExchange.as_ref().expect("ModelExchange element");
    assert_eq!(me.modelIdentifier, cs.modelIdentifier);
    assert!(me.providesDirectionalDerivative && me.completedIntegratorStepNotNeeded);
    assert!(me.canGetAndSetFMUstate && me.canSerializeFMUstate);
    assert_eq!(md.derivatives.len(), 6);
    assert!(md.logCategories.iter().any(|c| c.name == "logAll"));
}

#[test]
fn fmi3_passes_fmi_rs_validation() {
    let md = parse_fmi3(&fmi3_model_description());
    let problems: Vec<String> = md.validate().into_iter().map(|p| p.message).collect();
    assert!(problems.is_empty(), "{problems:#?}");
    assert_eq!(md.fmiVersion, "3.0");
    assert_eq!(md.instantiationToken, instantiation_token());
    let cs = md.coSimulation.as_ref().expect("CoSimulation element");
    assert_eq!(cs.modelIdentifier, "CoupledIsolator");
    assert!(cs.canHandleVariableCommunicationStepSize);
    assert!(cs.canGetAndSetFMUState && cs.canSerializeFMUState);
    assert!(!cs.hasEventMode && !cs.providesIntermediateUpdate);
    assert_eq!(cs.maxOutputDerivativeOrder, 2);
    let me = md.modelExchange.as_ref().expect("ModelExchange element");
    assert_eq!(me.modelIdentifier, cs.modelIdentifier);
    assert!(me.providesDirectionalDerivatives && me.providesAdjointDerivatives);
    assert!(!me.needsCompletedIntegratorStep);
    assert!(me.canGetAndSetFMUState && me.canSerializeFMUState);
    assert_eq!(md.derivatives.len(), 6);
    assert!(md.logCategories.iter().all(|c| c.name != "logAll"));
}

#[test]
fn fmi2_structure_is_sound() {
    let problems = fmi2_structure_problems(&fmi2_model_description());
    assert!(problems.is_empty(), "{problems:#?}");
}

#[test]
fn fmi3_structure_is_sound() {
    let problems = fmi3_structure_problems(&parse_fmi3(&fmi3_model_description()));
    assert!(problems.is_empty(), "{problems:#?}");
}

/// Replaces exactly one occurrence, so a mutation cannot silently miss.
fn mutate(text: &str, from: &str, to: &str) -> String {
    assert_eq!(
        text.matches(from).count(),
        1,
        "mutation target `{from}` not unique"
    );
    text.replacen(from, to, 1)
}

#[test]
fn fmi2_structure_checks_catch_mutations() {
    let good = fmi2_model_description();
    // energy.potential's Outputs entry, as generated: its knowns are time,
    // the base pose and the pose states.
    let index = |var: Var| (var.vr() + 1).to_string();
    let knowns: Vec<String> = output_dependencies(Var::EnergyPotential)
        .into_iter()
        .filter(|v| {
            matches!(
                v.info().causality,
                Causality::Input | Causality::Independent
            )
        })
        .chain(state_dependencies(Var::EnergyPotential))
        .map(index)
        .collect();
    let entry = |list: &[String]| {
        format!(
            "<Unknown index=\"{}\" dependencies=\"{}\"/>",
            index(Var::EnergyPotential),
            list.join(" ")
        )
    };
    let original = entry(&knowns);
    let with_parameter = entry(&[vec![index(Var::L1)], knowns.clone()].concat());
    let reversed = entry(&knowns.iter().rev().cloned().collect::<Vec<_>>());
    let cases = [
        // A parameter (l1) as a known of an output.
        (original.as_str(), with_parameter.as_str(), "not a known"),
        // Descending dependencies.
        (original.as_str(), reversed.as_str(), "not ascending"),
        // A start on a calculated output.
        (
            "initial=\"calculated\">\n      <Real unit=\"N.m\"/>",
            "initial=\"calculated\">\n      <Real unit=\"N.m\" start=\"0\"/>",
            "calculated but has a start",
        ),
        // An undefined unit.
        (
            " unit=\"Hz\" min=\"0\" start=\"0\"",
            " unit=\"mHz\" min=\"0\" start=\"0\"",
            "not defined",
        ),
    ];
    for (from, to, expected) in cases {
        let problems = fmi2_structure_problems(&mutate(&good, from, to));
        assert!(
            problems.iter().any(|p| p.contains(expected)),
            "mutation to `{to}` not caught: {problems:#?}"
        );
    }
}

#[test]
fn fmi3_structure_checks_catch_mutations() {
    let good = fmi3_model_description();
    // energy.kinetic's Output entry, as generated (its knowns ascending).
    let vr = |var: Var| var.vr().to_string();
    let entry = |list: &[String]| {
        format!(
            "<Output valueReference=\"{}\" dependencies=\"{}\"/>",
            vr(Var::EnergyKinetic),
            list.join(" ")
        )
    };
    let prefix = format!(
        "<Output valueReference=\"{}\" dependencies=\"",
        vr(Var::EnergyKinetic)
    );
    let listed = &good[good.find(&prefix).expect("energy.kinetic's entry") + prefix.len()..];
    let knowns: Vec<String> = listed[..listed.find('"').unwrap()]
        .split(' ')
        .map(str::to_string)
        .collect();
    assert!(
        knowns.contains(&vr(Var::Mass)) && knowns.len() > 2,
        "{knowns:?}"
    );
    let original = entry(&knowns);
    // platform.ax is an output but no state: not a known (put where it sorts).
    let mut with_output_list = knowns.clone();
    with_output_list.push(vr(Var::PlatformAx));
    with_output_list.sort_by_key(|v| v.parse::<u32>().unwrap());
    let with_output = entry(&with_output_list);
    let mut reversed_list = knowns.clone();
    reversed_list.swap(0, 1);
    let reversed = entry(&reversed_list);
    let cases = [
        // An output as a known of an output.
        (original.as_str(), with_output.as_str(), "not a known"),
        (original.as_str(), reversed.as_str(), "not ascending"),
        (original.as_str(), "", "expected every output once"),
    ];
    for (from, to, expected) in cases {
        let problems = fmi3_structure_problems(&parse_fmi3(&mutate(&good, from, to)));
        assert!(
            problems.iter().any(|p| p.contains(expected)),
            "mutation to `{to}` not caught: {problems:#?}"
        );
    }
}

#[test]
fn dependencies_are_the_tables() {
    let md2 = parse_fmi2(&fmi2_model_description());
    let md3 = parse_fmi3(&fmi3_model_description());
    let sorted = |mut list: Vec<u32>| {
        list.sort_unstable();
        list
    };
    // Outputs and state derivatives: the table's knowns plus the states.
    let expected = |unknown: Var, knowns: Vec<Var>| {
        let all: Vec<Var> = knowns
            .into_iter()
            .chain(state_dependencies(unknown))
            .collect();
        let fmi2: Vec<u32> = all
            .iter()
            .filter(|v| {
                matches!(
                    v.info().causality,
                    Causality::Input | Causality::Independent
                ) || state_dependencies(**v).contains(v)
            })
            .map(|v| v.vr() + 1)
            .collect();
        let fmi3: Vec<u32> = all.iter().map(|v| v.vr()).collect();
        (sorted(fmi2), sorted(fmi3))
    };
    let outputs = outputs_in_table_order();
    for (position, output) in outputs.iter().copied().enumerate() {
        let (fmi2, fmi3) = expected(output, output_dependencies(output));
        let initial: Vec<u32> = initial_dependencies(output)
            .into_iter()
            .map(Var::vr)
            .collect();
        let initial_indices: Vec<u32> = initial.iter().map(|vr| vr + 1).collect();
        assert_eq!(
            md2.outputs[position].dependencies.as_deref(),
            Some(&fmi2[..])
        );
        assert_eq!(
            md2.initialUnknowns[position].dependencies.as_deref(),
            Some(&initial_indices[..])
        );
        assert_eq!(
            md3.outputs[position].dependencies.as_deref(),
            Some(&fmi3[..])
        );
        assert_eq!(
            md3.initialUnknowns[position].dependencies.as_deref(),
            Some(&initial[..])
        );
    }
    for (position, derivative) in STATE_DERIVATIVES.into_iter().enumerate() {
        let (fmi2, fmi3) = expected(derivative, derivative_dependencies(derivative));
        let initial: Vec<u32> = derivative_initial_dependencies(derivative)
            .into_iter()
            .map(Var::vr)
            .collect();
        let initial_indices: Vec<u32> = initial.iter().map(|vr| vr + 1).collect();
        assert_eq!(
            md2.derivatives[position].dependencies.as_deref(),
            Some(&fmi2[..])
        );
        assert_eq!(
            md3.derivatives[position].dependencies.as_deref(),
            Some(&fmi3[..])
        );
        let initial_position = outputs.len() + position;
        assert_eq!(
            md2.initialUnknowns[initial_position]
                .dependencies
                .as_deref(),
            Some(&initial_indices[..])
        );
        assert_eq!(
            md3.initialUnknowns[initial_position]
                .dependencies
                .as_deref(),
            Some(&initial[..])
        );
    }
}

/// The generators drop anything that is not a known; this proves nothing was
/// dropped, i.e. the table's dependency sets only name knowns.
#[test]
fn table_dependency_sets_name_only_knowns() {
    for output in outputs_in_table_order() {
        for known in output_dependencies(output) {
            assert!(
                matches!(
                    known.info().causality,
                    Causality::Input | Causality::Parameter | Causality::Independent
                ),
                "{} depends on {}",
                output.info().name,
                known.info().name
            );
        }
        for known in initial_dependencies(output) {
            assert!(
                matches!(
                    known.info().causality,
                    Causality::Input | Causality::Parameter
                ),
                "{} depends initially on {}",
                output.info().name,
                known.info().name
            );
        }
    }
}

#[test]
fn start_values_round_trip() {
    let md2 = parse_fmi2(&fmi2_model_description());
    let md3 = parse_fmi3(&fmi3_model_description());
    for variable in &VARIABLES {
        let text2 = md2.modelVariables[variable.id.index()]
            .variableType
            .start()
            .clone();
        let text3 = md3
            .variable_by_value_reference(variable.id.vr())
            .expect("every VR present")
            .variableType
            .start()
            .and_then(|values| values.into_iter().next());
        assert_eq!(text2, text3, "{}", variable.name);
        let parsed = text2.map(|text| match variable.value_type {
            ValueType::Boolean => match text.as_str() {
                "true" => 1.0,
                "false" => 0.0,
                other => panic!("{}: boolean start {other}", variable.name),
            },
            _ => text
                .parse::<f64>()
                .unwrap_or_else(|error| panic!("{}: start {text}: {error}", variable.name)),
        });
        let expected = match variable.causality {
            Causality::Parameter | Causality::Input => variable.start,
            _ => None,
        };
        assert_eq!(parsed, expected, "{}", variable.name);
    }
}

#[test]
fn enumeration_types_are_declared_with_all_items() {
    let md2 = Fmi2Declarations::read(&fmi2_model_description());
    let md3 = parse_fmi3(&fmi3_model_description());
    for enumeration in &ENUMERATION_TYPES {
        let expected: Vec<(String, i64)> = enumeration
            .items
            .iter()
            .map(|(name, value, _)| ((*name).to_owned(), *value))
            .collect();
        let values: Vec<i64> = expected.iter().map(|(_, value)| *value).collect();
        assert_eq!(
            md2.enumerations.get(enumeration.name),
            Some(&values),
            "FMI 2.0 {}",
            enumeration.name
        );
        match md3.get_type_definition(enumeration.name) {
            Some(fmi3::TypeDefinition::Enumeration { items, .. }) => {
                let found: Vec<(String, i64)> =
                    items.iter().map(|i| (i.name.clone(), i.value)).collect();
                assert_eq!(found, expected);
            }
            other => panic!("FMI 3.0 {}: {other:?}", enumeration.name),
        }
    }
}

#[test]
fn generation_is_deterministic_and_dateless() {
    assert_eq!(fmi2_model_description(), fmi2_model_description());
    assert_eq!(fmi3_model_description(), fmi3_model_description());
    assert!(!fmi2_model_description().contains("generationDateAndTime"));
    assert!(!fmi3_model_description().contains("generationDateAndTime"));
}
