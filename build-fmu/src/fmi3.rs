//! The FMI 3.0 `modelDescription.xml`.

use std::io;

use coupled_isolator::logging::MODEL_IDENTIFIER;
use coupled_isolator::variables::{
    derivative_dependencies, derivative_initial_dependencies, initial_dependencies,
    output_dependencies, state_dependencies, Causality, ValueType, Var, Variable,
    ENUMERATION_TYPES, STATE_DERIVATIVES, VARIABLES,
};

use crate::format::{
    causality_name, initial_name, is_initial_known, space_separated, start_text, variability_name,
    xml_double, xml_integer,
};
use crate::xml::{
    default_experiment, document, element_with_children, empty_element, log_categories,
    root_attributes, unit_definitions, Attributes, XmlWriter,
};
use crate::FmiVersion;

/// The FMI 3.0 `modelDescription.xml` (Model Exchange and Co-Simulation in
/// one archive, one binary), generated from the variable table. Deterministic.
pub fn fmi3_model_description() -> String {
    document(|writer| {
        element_with_children(
            writer,
            "fmiModelDescription",
            &root_attributes(FmiVersion::Fmi3),
            |writer| {
                model_exchange(writer)?;
                co_simulation(writer)?;
                unit_definitions(writer)?;
                type_definitions(writer)?;
                log_categories(writer, FmiVersion::Fmi3)?;
                default_experiment(writer)?;
                model_variables(writer)?;
                model_structure(writer)
            },
        )
    })
}

/// Model Exchange with exact directional and adjoint derivatives; no events.
fn model_exchange(writer: &mut XmlWriter) -> io::Result<()> {
    let attributes: Attributes = vec![
        ("modelIdentifier", MODEL_IDENTIFIER.to_owned()),
        ("canGetAndSetFMUState", "true".to_owned()),
        ("canSerializeFMUState", "true".to_owned()),
        ("providesDirectionalDerivatives", "true".to_owned()),
        ("providesAdjointDerivatives", "true".to_owned()),
        // fmi3CompletedIntegratorStep does nothing: there are no step events.
        ("needsCompletedIntegratorStep", "false".to_owned()),
    ];
    empty_element(writer, "ModelExchange", &attributes)
}

/// Attribute names follow fmi3InterfaceType.xsd: capital `S` in `FMUState`;
/// `canInterpolateInputs` and the memory-management flag no longer exist.
fn co_simulation(writer: &mut XmlWriter) -> io::Result<()> {
    let attributes: Attributes = vec![
        ("modelIdentifier", MODEL_IDENTIFIER.to_owned()),
        ("canGetAndSetFMUState", "true".to_owned()),
        ("canSerializeFMUState", "true".to_owned()),
        ("canHandleVariableCommunicationStepSize", "true".to_owned()),
        // Platform pose derivatives of orders 1 and 2.
        ("maxOutputDerivativeOrder", "2".to_owned()),
        ("providesIntermediateUpdate", "false".to_owned()),
        // Importers must then instantiate with eventModeUsed = false.
        ("hasEventMode", "false".to_owned()),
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
            element_with_children(writer, "EnumerationType", &attributes, |writer| {
                for (name, value, description) in enumeration.items {
                    let attributes = vec![
                        ("name", (*name).to_owned()),
                        ("value", value.to_string()),
                        ("description", (*description).to_owned()),
                    ];
                    empty_element(writer, "Item", &attributes)?;
                }
                Ok(())
            })?;
        }
        Ok(())
    })
}

fn model_variables(writer: &mut XmlWriter) -> io::Result<()> {
    element_with_children(writer, "ModelVariables", &vec![], |writer| {
        for variable in &VARIABLES {
            let (element, attributes) = variable_element(variable);
            empty_element(writer, element, &attributes)?;
        }
        Ok(())
    })
}

/// The typed variable element and its attributes in schema order: the
/// common ones, `declaredType`, `initial`, then the type's own, then `start`.
fn variable_element(variable: &Variable) -> (&'static str, Attributes) {
    let mut attributes: Attributes = vec![
        ("name", variable.name.to_owned()),
        ("valueReference", variable.id.vr().to_string()),
        ("description", variable.description.to_owned()),
        ("causality", causality_name(variable.causality).to_owned()),
        ("variability", variability_name(variable).to_owned()),
    ];
    if let ValueType::Enumeration(enumeration) = variable.value_type {
        attributes.push(("declaredType", enumeration.name.to_owned()));
    }
    if let Some(initial) = initial_name(variable, FmiVersion::Fmi3) {
        attributes.push(("initial", initial.to_owned()));
    }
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
            "Float64"
        }
        ValueType::Integer => {
            if let Some(min) = variable.min {
                attributes.push(("min", xml_integer(min)));
            }
            if let Some(max) = variable.max {
                attributes.push(("max", xml_integer(max)));
            }
            "Int32"
        }
        ValueType::Boolean => "Boolean",
        ValueType::Enumeration(_) => "Enumeration",
    };
    if let Some(start) = start_text(variable) {
        attributes.push(("start", start));
    }
    if let Some(state) = variable.derivative_of {
        attributes.push(("derivative", state.vr().to_string()));
    }
    (element, attributes)
}

/// Value references of `knowns` and of the continuous states `unknown`
/// depends on, ascending.
fn with_states(unknown: Var, knowns: Vec<Var>) -> String {
    let mut all: Vec<u32> = knowns
        .into_iter()
        .chain(state_dependencies(unknown))
        .map(Var::vr)
        .collect();
    all.sort_unstable();
    all.dedup();
    space_separated(all)
}

/// `<Output>` for every output, `<ContinuousStateDerivative>` for every
/// state derivative, then `<InitialUnknown>` for each of them (all have
/// initial="calculated"). Dependencies are value references.
fn model_structure(writer: &mut XmlWriter) -> io::Result<()> {
    let outputs: Vec<&Variable> = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    element_with_children(writer, "ModelStructure", &vec![], |writer| {
        for output in &outputs {
            // In FMI 3.0 parameters are knowns for outputs, as are inputs and states.
            let knowns = with_states(output.id, output_dependencies(output.id));
            unknown(writer, "Output", output.id, knowns)?;
        }
        for derivative in STATE_DERIVATIVES {
            let knowns = with_states(derivative, derivative_dependencies(derivative));
            unknown(writer, "ContinuousStateDerivative", derivative, knowns)?;
        }
        for output in &outputs {
            let knowns = initial_dependencies(output.id)
                .into_iter()
                .filter(|known| is_initial_known(*known))
                .map(Var::vr);
            unknown(writer, "InitialUnknown", output.id, space_separated(knowns))?;
        }
        for derivative in STATE_DERIVATIVES {
            let knowns = derivative_initial_dependencies(derivative)
                .into_iter()
                .filter(|known| is_initial_known(*known))
                .map(Var::vr);
            unknown(
                writer,
                "InitialUnknown",
                derivative,
                space_separated(knowns),
            )?;
        }
        Ok(())
    })
}

fn unknown(
    writer: &mut XmlWriter,
    element: &str,
    var: Var,
    dependencies: String,
) -> io::Result<()> {
    empty_element(
        writer,
        element,
        &vec![
            ("valueReference", var.vr().to_string()),
            ("dependencies", dependencies),
        ],
    )
}
