//! quick-xml plumbing and the sections both FMI versions share.

use std::io;

use coupled_isolator::logging::{LOG_ALL, LOG_CATEGORIES, MODEL_NAME};
use coupled_isolator::variables::{instantiation_token, UNITS};
use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use crate::format::base_unit_exponents;
use crate::{generation_tool, model_version, FmiVersion, MODEL_DESCRIPTION_TEXT};

/// The writer every generator uses: in memory, two-space indentation.
pub(crate) type XmlWriter = Writer<Vec<u8>>;

/// Attribute list in the order it is written. Values are escaped by quick-xml.
pub(crate) type Attributes = Vec<(&'static str, String)>;

/// Runs `body` on a fresh writer after the XML declaration and returns the
/// document text, ending with a newline.
pub(crate) fn document(body: impl FnOnce(&mut XmlWriter) -> io::Result<()>) -> String {
    let mut writer = Writer::new_with_indent(Vec::new(), b' ', 2);
    writer
        .write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
        .and_then(|()| body(&mut writer))
        // The sink is a Vec<u8>: quick-xml's io::Result can only be Ok here.
        .expect("writing XML into memory cannot fail");
    let mut bytes = writer.into_inner();
    bytes.push(b'\n');
    String::from_utf8(bytes).expect("quick-xml writes the UTF-8 it is given")
}

/// `<name attributes.../>`.
pub(crate) fn empty_element(
    writer: &mut XmlWriter,
    name: &str,
    attributes: &Attributes,
) -> io::Result<()> {
    writer
        .create_element(name)
        .with_attributes(attributes.iter().map(|(key, value)| (*key, value.as_str())))
        .write_empty()?;
    Ok(())
}

/// `<name attributes...>children</name>`.
pub(crate) fn element_with_children(
    writer: &mut XmlWriter,
    name: &str,
    attributes: &Attributes,
    children: impl FnOnce(&mut XmlWriter) -> io::Result<()>,
) -> io::Result<()> {
    writer
        .create_element(name)
        .with_attributes(attributes.iter().map(|(key, value)| (*key, value.as_str())))
        .write_inner_content(children)?;
    Ok(())
}

/// Attributes of `<fmiModelDescription>`, in schema order. No generation
/// date, so the output is reproducible.
pub(crate) fn root_attributes(version: FmiVersion) -> Attributes {
    let (fmi_version, token_attribute) = match version {
        FmiVersion::Fmi2 => ("2.0", "guid"),
        FmiVersion::Fmi3 => ("3.0", "instantiationToken"),
    };
    vec![
        ("fmiVersion", fmi_version.to_owned()),
        ("modelName", MODEL_NAME.to_owned()),
        (token_attribute, instantiation_token().to_owned()),
        ("description", MODEL_DESCRIPTION_TEXT.to_owned()),
        ("version", model_version().to_owned()),
        ("generationTool", generation_tool()),
        ("variableNamingConvention", "structured".to_owned()),
    ]
}

/// `<UnitDefinitions>`: every unit of the table with its SI base-unit exponents.
pub(crate) fn unit_definitions(writer: &mut XmlWriter) -> io::Result<()> {
    element_with_children(writer, "UnitDefinitions", &vec![], |writer| {
        for unit in &UNITS {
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

/// `<LogCategories>`; FMI 2.0 also lists `logAll`, which
/// `fmi2SetDebugLogging` accepts (FMI 3.0 has no such name).
pub(crate) fn log_categories(writer: &mut XmlWriter, version: FmiVersion) -> io::Result<()> {
    element_with_children(writer, "LogCategories", &vec![], |writer| {
        for (_, name, description) in &LOG_CATEGORIES {
            let attributes = vec![
                ("name", (*name).to_owned()),
                ("description", (*description).to_owned()),
            ];
            empty_element(writer, "Category", &attributes)?;
        }
        if version == FmiVersion::Fmi2 {
            let attributes = vec![
                ("name", LOG_ALL.to_owned()),
                ("description", "All of the above".to_owned()),
            ];
            empty_element(writer, "Category", &attributes)?;
        }
        Ok(())
    })
}

/// `<DefaultExperiment>`: 10 s at a 1 ms communication step (fmpy uses the
/// step size as its output interval).
pub(crate) fn default_experiment(writer: &mut XmlWriter) -> io::Result<()> {
    let attributes = vec![
        ("startTime", "0".to_owned()),
        ("stopTime", "10".to_owned()),
        ("stepSize", "0.001".to_owned()),
    ];
    empty_element(writer, "DefaultExperiment", &attributes)
}
