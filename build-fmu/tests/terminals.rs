//! The FMI 3.0 `terminalsAndIcons.xml`: parsed back with roxmltree, every member is a real
//! variable of the generated FMI 3.0 model description with the causality its role needs, member
//! names follow the standard's suggested scheme, and the icon is a real PNG. Schema validation
//! against fmpy's `fmi3TerminalsAndIcons.xsd` is in `tests/python/test_terminals_and_icons.py`
//! (lxml; no XSD validator is available to the Rust tests).

use std::collections::{HashMap, HashSet};

use build_fmu::{fmi3_model_description, fmi3_terminals_and_icons, ICON_PNG, TERMINALS};

/// Variable name -> causality, from the generated FMI 3.0 model description.
fn model_variables(model_description: &str) -> HashMap<String, String> {
    let document = roxmltree::Document::parse(model_description).expect("valid XML");
    let variables = document
        .descendants()
        .find(|node| node.has_tag_name("ModelVariables"))
        .expect("ModelVariables");
    variables
        .children()
        .filter(|node| node.is_element())
        .map(|node| {
            (
                node.attribute("name").expect("name").to_owned(),
                node.attribute("causality").unwrap_or("local").to_owned(),
            )
        })
        .collect()
}

/// Everything wrong with a terminals document, checked against `variables`.
fn problems(terminals: &str, variables: &HashMap<String, String>) -> Vec<String> {
    let mut problems = Vec::new();
    let document = match roxmltree::Document::parse(terminals) {
        Ok(document) => document,
        Err(error) => return vec![format!("not XML: {error}")],
    };
    let root = document.root_element();
    if root.tag_name().name() != "fmiTerminalsAndIcons"
        || root.attribute("fmiVersion") != Some("3.0")
    {
        problems.push("root must be fmiTerminalsAndIcons fmiVersion=\"3.0\"".to_owned());
    }
    let terminals: Vec<_> = root
        .descendants()
        .filter(|node| node.has_tag_name("Terminal"))
        .collect();
    if terminals.is_empty() {
        problems.push("no terminals".to_owned());
    }
    for terminal in terminals {
        let name = terminal.attribute("name").unwrap_or_default();
        let rule = terminal.attribute("matchingRule").unwrap_or_default();
        if !["plug", "bus", "sequence", "none"].contains(&rule) {
            problems.push(format!("{name}: matchingRule {rule:?} is not predefined"));
        }
        let mut member_names = HashSet::new();
        for member in terminal
            .children()
            .filter(|node| node.has_tag_name("TerminalMemberVariable"))
        {
            let variable = member.attribute("variableName").unwrap_or_default();
            let member_name = member.attribute("memberName").unwrap_or_default();
            if !member_names.insert(member_name) {
                problems.push(format!("{name}: memberName {member_name} twice"));
            }
            if variable != format!("{name}.{member_name}") {
                problems.push(format!("{name}.{member_name}: variable {variable}"));
            }
            if member.attribute("variableKind") != Some("signal") {
                problems.push(format!("{variable}: variableKind is not signal"));
            }
            // The base flange: motion in, load out; the platform: motion out.
            let expected = match (name, member_name) {
                ("base", "fx" | "fy" | "torque") | ("platform", _) => "output",
                ("base", _) => "input",
                _ => "unknown terminal",
            };
            match variables.get(variable) {
                None => problems.push(format!("{variable} is not a model variable")),
                Some(causality) if causality != expected => {
                    problems.push(format!("{variable} is {causality}, not {expected}"));
                }
                Some(_) => {}
            }
        }
    }
    problems
}

#[test]
fn every_member_is_a_real_variable_with_the_right_causality() {
    let variables = model_variables(&fmi3_model_description());
    let text = fmi3_terminals_and_icons();
    assert_eq!(problems(&text, &variables), Vec::<String>::new());
    // Two flanges with nine members each, as the table says.
    assert_eq!(text.matches("<Terminal ").count(), TERMINALS.len());
    assert_eq!(text.matches("<TerminalMemberVariable ").count(), 18);
    assert!(text.contains(r#"name="base" matchingRule="plug""#));
    assert!(text.contains(r#"name="platform" matchingRule="bus""#));
}

#[test]
fn the_checks_catch_a_wrong_document() {
    let variables = model_variables(&fmi3_model_description());
    let good = fmi3_terminals_and_icons();
    let renamed = good.replace(r#"variableName="base.fy""#, r#"variableName="base.fz""#);
    let wrong_rule = good.replace(r#"matchingRule="plug""#, r#"matchingRule="glue""#);
    let swapped = good.replace(r#"variableName="base.x""#, r#"variableName="platform.x""#);
    for (what, text) in [
        ("renamed", renamed),
        ("rule", wrong_rule),
        ("swapped", swapped),
    ] {
        assert!(!problems(&text, &variables).is_empty(), "{what} passed");
    }
}

#[test]
fn the_icon_is_a_128_pixel_png() {
    assert_eq!(&ICON_PNG[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(&ICON_PNG[12..16], b"IHDR");
    let width = u32::from_be_bytes(ICON_PNG[16..20].try_into().unwrap());
    let height = u32::from_be_bytes(ICON_PNG[20..24].try_into().unwrap());
    assert_eq!((width, height), (128, 128));
}
