//! Model descriptions, documentation and archives for any Co-Simulation model built on the
//! generic FMI layer (`coupled_isolator::fmi::model`): everything is generated from the
//! model's own [`ModelVariable`] table and a [`ModelInfo`]. The isolator's own files (Model
//! Exchange, enumerations, exact dependency lists) keep their generator (`fmi2.rs`, `fmi3.rs`);
//! both share the XML plumbing and the spelling of values (`xml.rs`, `format.rs`).

use std::io;
use std::path::Path;

use coupled_isolator::fmi::model::{FmuModel, ModelVariable};
use coupled_isolator::variables::{Causality, Unit, ValueType};

use crate::documentation::escape_html;
use crate::format::{
    base_unit_exponents, causality_name, initial_name, space_separated, start_text,
    variability_name, xml_double, xml_integer,
};
use crate::package::{
    read_shared_library, write_archive, Contents, ENTRY_DOCUMENTATION, ENTRY_MODEL_DESCRIPTION,
};
use crate::terminals::{ENTRY_FMI2_ICON, ENTRY_FMI3_ICON, ENTRY_TERMINALS_AND_ICONS};
use crate::xml::{
    document, element_with_children, empty_element, log_categories, Attributes, XmlWriter,
};
use crate::{generation_tool, FmiVersion};

/// What a model description says beyond the variable table.
#[derive(Debug, Clone, Copy)]
pub struct ModelInfo {
    /// `modelName` (and the documentation's title).
    pub model_name: &'static str,
    /// `modelIdentifier`: the shared library's name.
    pub model_identifier: &'static str,
    /// GUID / instantiationToken of the binary.
    pub instantiation_token: &'static str,
    /// The `description` attribute: one line on what the model is.
    pub description: &'static str,
    /// The model's version.
    pub version: &'static str,
    /// The variable table (value reference = index).
    pub variables: &'static [ModelVariable],
    /// Every unit the table uses.
    pub units: &'static [Unit],
    /// `<DefaultExperiment>` start, stop and step, s.
    pub default_experiment: [f64; 3],
    /// The documentation page's text after the title (HTML, trusted: written by the model's
    /// authors), before the generated variable table.
    pub documentation_html: &'static str,
    /// The FMI 3.0 `terminalsAndIcons/terminalsAndIcons.xml` generator, if the model has
    /// terminals.
    pub terminals_and_icons: Option<fn() -> String>,
    /// The icon (PNG), if any: `model.png` in FMI 2.0, `terminalsAndIcons/icon.png` in FMI 3.0.
    pub icon_png: Option<&'static [u8]>,
}

impl ModelInfo {
    /// The table, identifier and token of `M`; the rest as given.
    #[allow(clippy::too_many_arguments)]
    pub fn of<M: FmuModel>(
        model_name: &'static str,
        description: &'static str,
        version: &'static str,
        units: &'static [Unit],
        default_experiment: [f64; 3],
        documentation_html: &'static str,
    ) -> Self {
        ModelInfo {
            model_name,
            model_identifier: M::MODEL_IDENTIFIER,
            instantiation_token: M::instantiation_token(),
            description,
            version,
            variables: M::VARIABLES,
            units,
            default_experiment,
            documentation_html,
            terminals_and_icons: None,
            icon_png: None,
        }
    }

    /// The same with FMI 3.0 terminals (`terminals_and_icons` writes the file) and an icon.
    pub fn with_terminals_and_icons(
        self,
        terminals_and_icons: fn() -> String,
        icon_png: &'static [u8],
    ) -> Self {
        ModelInfo {
            terminals_and_icons: Some(terminals_and_icons),
            icon_png: Some(icon_png),
            ..self
        }
    }

    /// The generated `modelDescription.xml` of `version`.
    pub fn model_description(&self, version: FmiVersion) -> String {
        match version {
            FmiVersion::Fmi2 => fmi2_co_simulation_description(self),
            FmiVersion::Fmi3 => fmi3_co_simulation_description(self),
        }
    }

    /// Zip entry of the shared library for `version`.
    pub fn shared_library_entry(&self, version: FmiVersion) -> String {
        format!(
            "binaries/{}/{}.so",
            version.linux_binaries_folder(),
            self.model_identifier
        )
    }
}

fn root_attributes(info: &ModelInfo, version: FmiVersion) -> Attributes {
    let (fmi_version, token_attribute) = match version {
        FmiVersion::Fmi2 => ("2.0", "guid"),
        FmiVersion::Fmi3 => ("3.0", "instantiationToken"),
    };
    vec![
        ("fmiVersion", fmi_version.to_owned()),
        ("modelName", info.model_name.to_owned()),
        (token_attribute, info.instantiation_token.to_owned()),
        ("description", info.description.to_owned()),
        ("version", info.version.to_owned()),
        ("generationTool", generation_tool()),
        ("variableNamingConvention", "structured".to_owned()),
    ]
}

fn unit_definitions(writer: &mut XmlWriter, units: &[Unit]) -> io::Result<()> {
    element_with_children(writer, "UnitDefinitions", &vec![], |writer| {
        for unit in units {
            element_with_children(
                writer,
                "Unit",
                &vec![("name", unit.name.to_owned())],
                |writer| empty_element(writer, "BaseUnit", &base_unit_exponents(unit)),
            )?;
        }
        Ok(())
    })
}

fn default_experiment(writer: &mut XmlWriter, [start, stop, step]: [f64; 3]) -> io::Result<()> {
    let attributes = vec![
        ("startTime", xml_double(start)),
        ("stopTime", xml_double(stop)),
        ("stepSize", xml_double(step)),
    ];
    empty_element(writer, "DefaultExperiment", &attributes)
}

/// `(vr, variable)` of the outputs, in table order.
fn outputs(info: &ModelInfo) -> impl Iterator<Item = (u32, &'static ModelVariable)> {
    numbered(info).filter(|(_, v)| v.causality == Causality::Output)
}

fn numbered(info: &ModelInfo) -> impl Iterator<Item = (u32, &'static ModelVariable)> {
    let variables: &'static [ModelVariable] = info.variables;
    (0u32..).zip(variables.iter())
}

/// The knowns an output depends on directly: the inputs if it has feedthrough, else none.
fn output_knowns(info: &ModelInfo, output: &ModelVariable) -> Vec<u32> {
    if !output.feedthrough {
        return Vec::new();
    }
    numbered(info)
        .filter(|(_, v)| v.causality == Causality::Input)
        .map(|(vr, _)| vr)
        .collect()
}

/// The type-specific attributes (unit, range, start) in schema order.
fn typed_attributes(variable: &ModelVariable, attributes: &mut Attributes) {
    match variable.value_type {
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
        }
        ValueType::Integer => {
            if let Some(min) = variable.min {
                attributes.push(("min", xml_integer(min)));
            }
            if let Some(max) = variable.max {
                attributes.push(("max", xml_integer(max)));
            }
        }
        ValueType::Boolean | ValueType::Enumeration(_) => {}
    }
    if let Some(start) = start_text(variable) {
        attributes.push(("start", start));
    }
}

fn common_attributes(vr: u32, variable: &ModelVariable, version: FmiVersion) -> Attributes {
    let mut attributes: Attributes = vec![
        ("name", variable.name.to_owned()),
        ("valueReference", vr.to_string()),
        ("description", variable.description.to_owned()),
        ("causality", causality_name(variable.causality).to_owned()),
        ("variability", variability_name(variable).to_owned()),
    ];
    if let Some(initial) = initial_name(variable, version) {
        attributes.push(("initial", initial.to_owned()));
    }
    attributes
}

fn element_name(value_type: ValueType, version: FmiVersion) -> &'static str {
    match (value_type, version) {
        (ValueType::Real, FmiVersion::Fmi2) => "Real",
        (ValueType::Real, FmiVersion::Fmi3) => "Float64",
        (ValueType::Integer, FmiVersion::Fmi2) => "Integer",
        (ValueType::Integer, FmiVersion::Fmi3) => "Int32",
        (ValueType::Boolean, _) => "Boolean",
        (ValueType::Enumeration(_), _) => {
            panic!("the generic generator writes no enumerations (libcosim ignores them)")
        }
    }
}

/// FMI 2.0 `modelDescription.xml` of a Co-Simulation-only model.
pub fn fmi2_co_simulation_description(info: &ModelInfo) -> String {
    let version = FmiVersion::Fmi2;
    document(|writer| {
        element_with_children(
            writer,
            "fmiModelDescription",
            &root_attributes(info, version),
            |writer| {
                let co_simulation: Attributes = vec![
                    ("modelIdentifier", info.model_identifier.to_owned()),
                    ("canHandleVariableCommunicationStepSize", "true".to_owned()),
                    ("canNotUseMemoryManagementFunctions", "true".to_owned()),
                    ("canGetAndSetFMUstate", "true".to_owned()),
                    ("canSerializeFMUstate", "true".to_owned()),
                ];
                empty_element(writer, "CoSimulation", &co_simulation)?;
                unit_definitions(writer, info.units)?;
                log_categories(writer, version)?;
                default_experiment(writer, info.default_experiment)?;
                element_with_children(writer, "ModelVariables", &vec![], |writer| {
                    for (vr, variable) in numbered(info) {
                        let attributes = common_attributes(vr, variable, version);
                        element_with_children(writer, "ScalarVariable", &attributes, |writer| {
                            let mut type_attributes = Attributes::new();
                            typed_attributes(variable, &mut type_attributes);
                            empty_element(
                                writer,
                                element_name(variable.value_type, version),
                                &type_attributes,
                            )
                        })?;
                    }
                    Ok(())
                })?;
                // FMI 2.0 refers to variables by their 1-based index in ModelVariables.
                let index = |vr: u32| vr + 1;
                element_with_children(writer, "ModelStructure", &vec![], |writer| {
                    element_with_children(writer, "Outputs", &vec![], |writer| {
                        for (vr, output) in outputs(info) {
                            let dependencies = output_knowns(info, output).into_iter().map(index);
                            let attributes = vec![
                                ("index", index(vr).to_string()),
                                ("dependencies", space_separated(dependencies)),
                            ];
                            empty_element(writer, "Unknown", &attributes)?;
                        }
                        Ok(())
                    })?;
                    // Every output is calculated, so each is an initial unknown; without a
                    // dependencies attribute it depends on all knowns (parameters, inputs).
                    element_with_children(writer, "InitialUnknowns", &vec![], |writer| {
                        for (vr, _) in outputs(info) {
                            empty_element(
                                writer,
                                "Unknown",
                                &vec![("index", index(vr).to_string())],
                            )?;
                        }
                        Ok(())
                    })
                })
            },
        )
    })
}

/// FMI 3.0 `modelDescription.xml` of a Co-Simulation-only model.
pub fn fmi3_co_simulation_description(info: &ModelInfo) -> String {
    let version = FmiVersion::Fmi3;
    document(|writer| {
        element_with_children(
            writer,
            "fmiModelDescription",
            &root_attributes(info, version),
            |writer| {
                let co_simulation: Attributes = vec![
                    ("modelIdentifier", info.model_identifier.to_owned()),
                    ("canGetAndSetFMUState", "true".to_owned()),
                    ("canSerializeFMUState", "true".to_owned()),
                    ("canHandleVariableCommunicationStepSize", "true".to_owned()),
                    ("providesIntermediateUpdate", "false".to_owned()),
                    ("hasEventMode", "false".to_owned()),
                ];
                empty_element(writer, "CoSimulation", &co_simulation)?;
                unit_definitions(writer, info.units)?;
                log_categories(writer, version)?;
                default_experiment(writer, info.default_experiment)?;
                element_with_children(writer, "ModelVariables", &vec![], |writer| {
                    for (vr, variable) in numbered(info) {
                        let mut attributes = common_attributes(vr, variable, version);
                        typed_attributes(variable, &mut attributes);
                        empty_element(
                            writer,
                            element_name(variable.value_type, version),
                            &attributes,
                        )?;
                    }
                    Ok(())
                })?;
                element_with_children(writer, "ModelStructure", &vec![], |writer| {
                    for (vr, output) in outputs(info) {
                        let attributes = vec![
                            ("valueReference", vr.to_string()),
                            ("dependencies", space_separated(output_knowns(info, output))),
                        ];
                        empty_element(writer, "Output", &attributes)?;
                    }
                    for (vr, _) in outputs(info) {
                        empty_element(
                            writer,
                            "InitialUnknown",
                            &vec![("valueReference", vr.to_string())],
                        )?;
                    }
                    Ok(())
                })
            },
        )
    })
}

fn type_name(variable: &ModelVariable) -> &'static str {
    match variable.value_type {
        ValueType::Real => "Real",
        ValueType::Integer => "Integer",
        ValueType::Boolean => "Boolean",
        ValueType::Enumeration(_) => "Enumeration",
    }
}

/// The documentation page (`documentation/index.html`): the model's own text, then every
/// variable with its value reference, type, unit, start value, range and description.
/// Self-contained (no external resources).
pub fn documentation_page(info: &ModelInfo) -> String {
    let mut page = String::new();
    page.push_str(&format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{name}</title>\n\
         <style>body{{font-family:sans-serif;max-width:60em;margin:auto;padding:1em}}\
         table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:0.2em 0.5em;text-align:left}}\
         code{{background:#f4f4f4}}</style>\n</head>\n<body>\n<h1>{name}</h1>\n\
         <p class=\"meta\">Version {version} &#183; FMI 2.0 and FMI 3.0 Co-Simulation &#183; \
         instantiation token <code>{token}</code></p>\n<p>{description}</p>\n",
        name = escape_html(info.model_name),
        version = escape_html(info.version),
        token = escape_html(info.instantiation_token),
        description = escape_html(info.description),
    ));
    page.push_str(info.documentation_html);
    page.push_str(
        "\n<h2 id=\"variables\">Variables</h2>\n<table>\n<tr><th>name</th><th>vr</th>\
         <th>causality</th><th>type</th><th>unit</th><th>start</th><th>range</th>\
         <th>description</th></tr>\n",
    );
    for (vr, variable) in numbered(info) {
        let range = match (variable.min, variable.max) {
            (None, None) => String::new(),
            (min, max) => format!(
                "[{}, {}]",
                min.map_or("-inf".to_owned(), xml_double),
                max.map_or("inf".to_owned(), xml_double)
            ),
        };
        page.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{vr}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>\
             <td>{}</td><td>{}</td></tr>\n",
            escape_html(variable.name),
            causality_name(variable.causality),
            type_name(variable),
            escape_html(variable.unit.unwrap_or("")),
            start_text(variable).map_or(String::new(), |s| escape_html(&s)),
            escape_html(&range),
            escape_html(variable.description),
        ));
    }
    page.push_str("</table>\n</body>\n</html>\n");
    page
}

/// Writes the FMU of `info` for `version` to `out`, with `shared_library` as
/// `binaries/<platform>/<modelIdentifier>.so`, the model description, the documentation and,
/// where the model has them, the icon and the terminals at the places the isolator's archives use
/// (FMI 2.0: `model.png` at the root; FMI 3.0: `terminalsAndIcons/terminalsAndIcons.xml` and
/// `terminalsAndIcons/icon.png`; same archive conventions: deterministic bytes).
pub fn package_model(
    info: &ModelInfo,
    version: FmiVersion,
    shared_library: &Path,
    out: &Path,
) -> io::Result<()> {
    let library = read_shared_library(shared_library)?;
    let model_description = info.model_description(version);
    let documentation = documentation_page(info);
    let library_entry = info.shared_library_entry(version);
    let terminals_and_icons = info.terminals_and_icons.map(|generate| generate());
    let mut entries: Vec<(&str, Contents)> = vec![
        (ENTRY_MODEL_DESCRIPTION, Contents::Text(&model_description)),
        (&library_entry, Contents::SharedLibrary),
        (ENTRY_DOCUMENTATION, Contents::Text(&documentation)),
    ];
    match version {
        FmiVersion::Fmi2 => {
            if let Some(icon) = info.icon_png {
                entries.push((ENTRY_FMI2_ICON, Contents::Bytes(icon)));
            }
        }
        FmiVersion::Fmi3 => {
            if let Some(text) = &terminals_and_icons {
                entries.push((ENTRY_TERMINALS_AND_ICONS, Contents::Text(text)));
            }
            if let Some(icon) = info.icon_png {
                entries.push((ENTRY_FMI3_ICON, Contents::Bytes(icon)));
            }
        }
    }
    write_archive(&library, out, &entries)
}
