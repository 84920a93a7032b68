//! The FMI 2.0 `modelDescription.xml`.

use std::io;

use coupled_isolator::logging::MODEL_IDENTIFIER;
use coupled_isolator::variables::{
    derivative_dependencies, derivative_initial_dependencies, initial_dependencies, is_state,
    output_dependencies, state_dependencies, Causality, ValueType, Var, Variable,
    ENUMERATION_TYPES, STATE_DERIVATIVES, VARIABLES,
};

use crate::format::{
    causality_name, fmi2_index, initial_name, is_initial_known, space_separated, start_text,
    variability_name, xml_double, xml_integer,
};
use crate::xml::{
    default_experiment, document, element_with_children, empty_element, log_categories,
    root_attributes, unit_definitions, Attributes, XmlWriter,
};
use crate::FmiVersion;

/// The FMI 2.0 `modelDescription.xml` (Model Exchange and Co-Simulation in
/// one archive, one binary), generated from the variable table. Deterministic.
pub fn fmi2_model_description() -> String {
    document(|writer| {
        element_with_children(
            writer,
            "fmiModelDescription",
            &root_attributes(FmiVersion::Fmi2),
            |writer| {
                model_exchange(writer)?;
                co_simulation(writer)?;
                unit_definitions(writer)?;
                type_definitions(writer)?;
                log_categories(writer, FmiVersion::Fmi2)?;
                default_experiment(writer)?;
                model_variables(writer)?;
                model_structure(writer)
            },
        )
    })
}

fn model_exchange(writer: &mut XmlWriter) -> io::Result<()> {
    let attributes: Attributes = vec![
        ("modelIdentifier", MODEL_IDENTIFIER.to_owned()),
        // fmi2CompletedIntegratorStep does nothing: there are no step events.
        ("completedIntegratorStepNotNeeded", "true".to_owned()),
        ("canNotUseMemoryManagementFunctions", "true".to_owned()),
        ("canGetAndSetFMUstate", "true".to_owned()),
        ("canSerializeFMUstate", "true".to_owned()),
        // Exact derivatives of the model (Model Exchange only).
        ("providesDirectionalDerivative", "true".to_owned()),
    ];
    empty_element(writer, "ModelExchange", &attributes)
}

fn co_simulation(writer: &mut XmlWriter) -> io::Result<()> {
    let attributes: Attributes = vec![
        ("modelIdentifier", MODEL_IDENTIFIER.to_owned()),
        ("canHandleVariableCommunicationStepSize", "true".to_owned()),
        // fmi2SetRealInputDerivatives feeds the base reconstruction.
        ("canInterpolateInputs", "true".to_owned()),
        // Platform pose derivatives of orders 1 and 2.
        ("maxOutputDerivativeOrder", "2".to_owned()),
        // The Rust allocator is used; the importer's callbacks may be NULL.
        ("canNotUseMemoryManagementFunctions", "true".to_owned()),
        ("canGetAndSetFMUstate", "true".to_owned()),
        ("canSerializeFMUstate", "true".to_owned()),
    ];
    empty_element(writer, "CoSimulation", &attributes)
}

fn type_definitions(writer: &mut XmlWriter) -> io::Result<()> {
    element_with_children(writer, "TypeDefinitions", &vec![], |writer| {
        for enumeration in &ENUMERATION_TYPES {
            let attributes = vec![
                ("name", enumeration.name.to_owned()),
                ("description", enumeration.description.to_owned()),
            ];
            element_with_children(writer, "SimpleType", &attributes, |writer| {
                element_with_children(writer, "Enumeration", &vec![], |writer| {
                    for (name, value, description) in enumeration.items {
                        let attributes = vec![
                            ("name", (*name).to_owned()),
                            ("value", value.to_string()),
                            ("description", (*description).to_owned()),
                        ];
                        empty_element(writer, "Item", &attributes)?;
                    }
                    Ok(())
                })
            })?;
        }
        Ok(())
    })
}

fn model_variables(writer: &mut XmlWriter) -> io::Result<()> {
    element_with_children(writer, "ModelVariables", &vec![], |writer| {
        for variable in &VARIABLES {
            scalar_variable(writer, variable)?;
        }
        Ok(())
    })
}

fn scalar_variable(writer: &mut XmlWriter, variable: &Variable) -> io::Result<()> {
    let mut attributes: Attributes = vec![
        ("name", variable.name.to_owned()),
        // VRs are globally unique, so unique within each base type too.
        ("valueReference", variable.id.vr().to_string()),
        ("description", variable.description.to_owned()),
        ("causality", causality_name(variable.causality).to_owned()),
        ("variability", variability_name(variable).to_owned()),
    ];
    if let Some(initial) = initial_name(variable, FmiVersion::Fmi2) {
        attributes.push(("initial", initial.to_owned()));
    }
    element_with_children(writer, "ScalarVariable", &attributes, |writer| {
        let (element, type_attributes) = type_element(variable);
        empty_element(writer, element, &type_attributes)
    })
}

/// The type child of a ScalarVariable and its attributes, in schema order.
fn type_element(variable: &Variable) -> (&'static str, Attributes) {
    let mut attributes: Attributes = Vec::new();
    let element = match variable.value_type {
        ValueType::Real => {
            if let Some(unit) = variable.unit {
                attributes.push(("unit", unit.to_owned()));
            }
            if let Some(min) = variable.min {
                attributes.push(("min", xml_double(min)));
            }
            if let Some(max) = variable.max {
                attributes.push(("max", xml_double(max)));
            }
            if let Some(nominal) = variable.nominal {
                attributes.push(("nominal", xml_double(nominal)));
            }
            "Real"
        }
        ValueType::Integer => {
            if let Some(min) = variable.min {
                attributes.push(("min", xml_integer(min)));
            }
            if let Some(max) = variable.max {
                attributes.push(("max", xml_integer(max)));
            }
            "Integer"
        }
        ValueType::Boolean => "Boolean",
        ValueType::Enumeration(enumeration) => {
            attributes.push(("declaredType", enumeration.name.to_owned()));
            "Enumeration"
        }
    };
    if let Some(start) = start_text(variable) {
        attributes.push(("start", start));
    }
    if let Some(state) = variable.derivative_of {
        attributes.push(("derivative", fmi2_index(state).to_string()));
    }
    (element, attributes)
}

/// FMI 2.0 indices of `knowns` together with the continuous states that
/// `unknown` depends on, ascending.
fn with_states(unknown: Var, knowns: Vec<Var>) -> String {
    let mut all: Vec<u32> = knowns
        .into_iter()
        .chain(state_dependencies(unknown))
        .map(fmi2_index)
        .collect();
    all.sort_unstable();
    all.dedup();
    space_separated(all)
}

/// `<Outputs>`, `<Derivatives>` and `<InitialUnknowns>`. The knowns of an
/// output or derivative are the inputs, the continuous states and time;
/// parameters are not.
fn model_structure(writer: &mut XmlWriter) -> io::Result<()> {
    let outputs: Vec<&Variable> = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    let is_known = |known: &Var| {
        matches!(
            known.info().causality,
            Causality::Input | Causality::Independent
        ) || is_state(*known)
    };
    element_with_children(writer, "ModelStructure", &vec![], |writer| {
        element_with_children(writer, "Outputs", &vec![], |writer| {
            for output in &outputs {
                let knowns = output_dependencies(output.id)
                    .into_iter()
                    .filter(is_known)
                    .collect();
                unknown(
                    writer,
                    fmi2_index(output.id),
                    with_states(output.id, knowns),
                )?;
            }
            Ok(())
        })?;
        element_with_children(writer, "Derivatives", &vec![], |writer| {
            for derivative in STATE_DERIVATIVES {
                let knowns = derivative_dependencies(derivative)
                    .into_iter()
                    .filter(is_known)
                    .collect();
                unknown(
                    writer,
                    fmi2_index(derivative),
                    with_states(derivative, knowns),
                )?;
            }
            Ok(())
        })?;
        element_with_children(writer, "InitialUnknowns", &vec![], |writer| {
            // Every output (the states among them) and every state derivative
            // has initial="calculated", so each is an initial unknown, listed
            // in index order as the standard asks.
            for output in &outputs {
                let knowns = initial_dependencies(output.id)
                    .into_iter()
                    .filter(|known| is_initial_known(*known))
                    .map(fmi2_index);
                unknown(writer, fmi2_index(output.id), space_separated(knowns))?;
            }
            for derivative in STATE_DERIVATIVES {
                let knowns = derivative_initial_dependencies(derivative)
                    .into_iter()
                    .filter(|known| is_initial_known(*known))
                    .map(fmi2_index);
                unknown(writer, fmi2_index(derivative), space_separated(knowns))?;
            }
            Ok(())
        })
    })
}

fn unknown(writer: &mut XmlWriter, index: u32, dependencies: String) -> io::Result<()> {
    empty_element(
        writer,
        "Unknown",
        &vec![("index", index.to_string()), ("dependencies", dependencies)],
    )
}
