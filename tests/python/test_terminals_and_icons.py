"""Terminals and icons in the built archives: the FMI 3.0 terminalsAndIcons.xml validates against
the FMI 3.0 schema fmpy ships (fmi3TerminalsAndIcons.xsd, with lxml: fmpy 0.3.32 itself neither
reads nor validates this file), every member is a variable fmpy reads from the model description,
and the icon is where each standard puts it (FMI 2.0.x section 2.3: model.png at the root;
FMI 3.0.2 sections 2.4.9 and 2.5.1: terminalsAndIcons/icon.png)."""

import os
import zipfile

import fmpy
import pytest
from lxml import etree

from conftest import ROOT, description, fmu_path

SCHEMA = os.path.join(os.path.dirname(fmpy.__file__), "schema", "fmi3", "fmi3TerminalsAndIcons.xsd")
TERMINALS = "terminalsAndIcons/terminalsAndIcons.xml"
ICONS = {"2.0": "model.png", "3.0": "terminalsAndIcons/icon.png"}
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def archived(version, entry):
    with zipfile.ZipFile(fmu_path(version)) as archive:
        return archive.read(entry)


def test_terminals_validate_against_the_fmi3_schema():
    schema = etree.XMLSchema(file=SCHEMA)
    document = etree.fromstring(archived("3.0", TERMINALS))
    assert schema.validate(document), schema.error_log
    # The schema can fail: a member without its required variableKind does.
    broken = etree.fromstring(archived("3.0", TERMINALS).replace(b' variableKind="signal"', b"", 1))
    assert not schema.validate(broken)


def test_the_committed_copy_is_what_the_archive_holds():
    committed = (ROOT / "modelDescription" / "fmi3" / "terminalsAndIcons.xml").read_bytes()
    assert archived("3.0", TERMINALS) == committed


def test_every_member_is_a_model_variable_of_the_fmu():
    variables = {v.name: v for v in description("3.0").modelVariables}
    document = etree.fromstring(archived("3.0", TERMINALS))
    terminals = {t.get("name"): t for t in document.iter("Terminal")}
    assert set(terminals) == {"base", "platform"}
    for name, terminal in terminals.items():
        members = terminal.findall("TerminalMemberVariable")
        assert len(members) == 9
        for member in members:
            variable = variables[member.get("variableName")]
            assert variable.name == f"{name}.{member.get('memberName')}"
            loads = name == "base" and member.get("memberName") in ("fx", "fy", "torque")
            expected = "output" if name == "platform" or loads else "input"
            assert variable.causality == expected, variable.name


@pytest.mark.parametrize("version", ["2.0", "3.0"])
def test_each_archive_carries_the_icon_where_its_standard_says(version):
    icon = archived(version, ICONS[version])
    assert icon[:8] == PNG_SIGNATURE
    assert icon == (ROOT / "build-fmu" / "assets" / "model.png").read_bytes()
    with zipfile.ZipFile(fmu_path(version)) as archive:
        names = archive.namelist()
    other = ICONS["3.0" if version == "2.0" else "2.0"]
    assert other not in names
    assert (TERMINALS in names) == (version == "3.0")
