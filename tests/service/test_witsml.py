"""WITSML tubulars (service/witsml.py): the round trips, the shipped planner's files in
2.0 and 1.4.1.1, how tools the model does not have are read, hostile XML refused, and the
`bha import` / `bha export` commands and POST /v1/cases/import."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from documents.loading import CaseError
from model.analysis import run_simulation
from model.examples import example_case, example_names
from service.witsml import WitsmlError, export_tubular, import_tubular, read_tubular
from tests.cli import bha, bha_process

WITSML = Path(__file__).resolve().parents[2] / "examples" / "witsml"
SHIPPED = {  # tubular -> its well document
    "bha-8in-rotary.xml": "well-8in-rotary.json",
    "bha-8in-rotary-1411.xml": "well-8in-rotary.json",
    "bha-12in-shock-agitator.xml": "well-12in-shock-agitator.json",
}
INCH, FOOT = 0.0254, 0.3048


def _shipped(name: str):
    well = json.loads((WITSML / SHIPPED[name]).read_text())
    return import_tubular((WITSML / name).read_bytes(), well)


@pytest.mark.parametrize("name", example_names())
def test_export_then_import_is_the_case(name):
    case = example_case(name)
    assert import_tubular(export_tubular(case))[0] == case


@pytest.mark.parametrize("name", sorted(SHIPPED))
def test_import_export_import_is_the_identity(name):
    case, _ = _shipped(name)
    again, notes = import_tubular(export_tubular(case))
    assert again == case
    assert notes[1:] == ["order: by sequence (1 = the first component in the hole, the bit)"]


def test_the_2_0_and_1_4_1_1_files_read_to_one_case():
    (a, notes_a), (b, notes_b) = _shipped("bha-8in-rotary.xml"), _shipped("bha-8in-rotary-1411.xml")
    assert a == b
    assert notes_a[0].startswith("WITSML 2.0") and notes_b[0].startswith("WITSML 1.4.1.1")


def test_the_8in_rotary_bha_as_its_sheet_gives_it():
    """Written top first with sequence 1 the bit: read bit first, every length, diameter and
    blade in SI, the tools without a kind of their own as collars, weights as densities."""
    case, notes = _shipped("bha-8in-rotary.xml")
    kinds = [c.kind for c in case.string]
    assert kinds == ["bit", "stabilizer", "collar", "collar", "stabilizer", "collar"] + [
        "stabilizer",
        "collar",
        "collar",
        "collar",
        "hwdp",
        "drill_pipe",
    ]
    assert case.wellbore.hole_diameter_m == pytest.approx(8.5 * INCH)
    assert case.string[0].outer_diameter_m == pytest.approx(8.5 * INCH)
    assert case.string[1].blade_diameter_m == pytest.approx(8.375 * INCH)
    assert case.string[-1].length_m == pytest.approx(9000 * FOOT)
    assert sum(c.length_m for c in case.string) == pytest.approx(9561 * FOOT)
    # 91.8 lbm/ft on a 6.5 x 2.8125 in collar is steel; drill pipe's tool joints weigh more
    collar, pipe = case.string[5], case.string[-1]
    assert collar.density_kg_m3 == pytest.approx(7850, rel=0.005)
    assert 8000 < pipe.density_kg_m3 < 9000
    mapped = [n for n in notes if "by its geometry" in n]
    assert len(mapped) == 3 and all(k in " ".join(mapped) for k in ("MWD", "jar", "crossover"))


def test_the_agitator_is_the_vard_tool_and_the_shock_sub_keeps_its_stiffness():
    case, notes = _shipped("bha-12in-shock-agitator.xml")
    kinds = [c.kind for c in case.string]
    assert kinds[:4] == ["bit", "stabilizer", "shock_sub", "vard_tool"]
    assert case.string[2].axial_stiffness_n_m == pytest.approx(28500 * 4.4482216152605 / INCH)
    assert case.string[3].frequency_hz == 18.0
    assert case.wellbore.inclination_deg == 30.0
    assert any("Agitator" in n and "VARD tool" in n for n in notes)
    well = json.loads((WITSML / SHIPPED["bha-12in-shock-agitator.xml"]).read_text())
    del well["vard_tool"]
    bare, notes = import_tubular((WITSML / "bha-12in-shock-agitator.xml").read_bytes(), well)
    assert bare.string[3].kind == "collar"
    assert any("no force or frequency" in n for n in notes)


def test_an_imported_bha_simulates():
    case, _ = _shipped("bha-12in-shock-agitator.xml")
    short = case.model_copy(
        update={"simulation": case.simulation.model_copy(update={"duration_s": 2.0})}
    )
    result, _ = run_simulation(short)
    assert result.success and result.static.resting_wall_force_n > 0
    assert result.bit_force.dynamic_amplitude_n > 0  # the agitator drives the bit


def test_order_without_sequence_numbers_is_found_from_the_bit():
    text = (WITSML / "bha-8in-rotary.xml").read_text()
    unnumbered = re.sub(r"\s*<Sequence>\d+</Sequence>", "", text).encode()
    well = json.loads((WITSML / "well-8in-rotary.json").read_text())
    case, notes = import_tubular(unnumbered, well)
    assert case == _shipped("bha-8in-rotary.xml")[0]
    assert "top first; reversed to bit first" in notes[2]


def test_a_tubular_without_the_operation_asks_for_the_well_document():
    with pytest.raises(WitsmlError, match="no wellbore or operation: give a well document"):
        import_tubular((WITSML / "bha-8in-rotary.xml").read_bytes())


def test_a_bad_well_value_names_the_case_field():
    well = json.loads((WITSML / "well-8in-rotary.json").read_text())
    well["operation"]["weight_on_bit_n"] = "25 ft"
    with pytest.raises(CaseError, match=r"^operation.weight_on_bit_n: 25 ft is a length"):
        import_tubular((WITSML / "bha-8in-rotary.xml").read_bytes(), well)


BILLION_LAUGHS = b"""<?xml version="1.0"?>
<!DOCTYPE lolz [<!ENTITY lol "lol"><!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">
<!ENTITY lol3 "&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;">]>
<Tubular xmlns="http://www.energistics.org/energyml/data/witsmlv2">&lol3;</Tubular>"""
EXTERNAL_ENTITY = b"""<?xml version="1.0"?>
<!DOCTYPE t [<!ENTITY secret SYSTEM "file:///etc/passwd">]>
<Tubular xmlns="http://www.energistics.org/energyml/data/witsmlv2">&secret;</Tubular>"""
EXTERNAL_DTD = b"""<?xml version="1.0"?>
<!DOCTYPE Tubular SYSTEM "http://203.0.113.1/witsml.dtd">
<Tubular xmlns="http://www.energistics.org/energyml/data/witsmlv2"/>"""


@pytest.mark.parametrize(
    ("data", "words"),
    [
        (BILLION_LAUGHS, "refused: the document declares a DTD or an entity"),
        (EXTERNAL_ENTITY, "refused: the document declares a DTD or an entity"),
        (EXTERNAL_DTD, "refused: the document declares a DTD or an entity"),
        (b"<Tubular><TubularComponent></Tubular>", "not well-formed XML"),
        (b"", "not well-formed XML"),
        (b'<Tubular xmlns="urn:other"/>', "is not a WITSML 2.0 Tubular"),
        (b'<tubulars xmlns="http://www.witsml.org/schemas/1series"/>', "with no tubular"),
        (
            b'<Tubular xmlns="http://www.energistics.org/energyml/data/witsmlv2" '
            b'schemaVersion="2.0"/>',
            "no tubularComponent",
        ),
    ],
)
def test_a_hostile_or_broken_document_is_refused_in_one_line(data, words):
    with pytest.raises(WitsmlError) as error:
        import_tubular(data, json.loads((WITSML / "well-8in-rotary.json").read_text()))
    assert words in str(error.value) and "\n" not in str(error.value)
    assert "root:" not in str(error.value)  # nothing of /etc/passwd


def test_a_stabilizer_without_blades_and_a_component_without_length_are_named():
    text = (WITSML / "bha-12in-shock-agitator.xml").read_text()
    well = json.loads((WITSML / SHIPPED["bha-12in-shock-agitator.xml"]).read_text())
    no_blade = re.sub(r"<OdBladeMx[^>]*>[^<]*</OdBladeMx>", "", text, count=1)
    no_blade = re.sub(r"<OdMx[^>]*>[^<]*</OdMx>", "", no_blade)
    with pytest.raises(WitsmlError, match=r"string\[1\] .*no blade diameter"):
        import_tubular(no_blade.encode(), well)
    first_len = re.search(r"<Len uom=\"ft\">[^<]*</Len>", text).group(0)
    with pytest.raises(WitsmlError, match=r"string\[0\] .*: no length"):
        import_tubular(text.replace(first_len, "", 1).encode(), well)


def test_read_tubular_keeps_the_document_order_and_units():
    tubular = read_tubular((WITSML / "bha-8in-rotary.xml").read_bytes())
    assert tubular.version == "2.0" and [p.sequence for p in tubular.parts][:2] == [12, 11]
    assert tubular.parts[-1].outer_diameter_m == pytest.approx(8.5 * INCH)


def test_bha_import_and_export(tmp_path):
    case_path, xml_path = tmp_path / "case.json", tmp_path / "tubular.xml"
    tubular = WITSML / "bha-12in-shock-agitator.xml"
    well = WITSML / SHIPPED[tubular.name]
    run = bha_process("import", str(tubular), "--well", str(well), "-o", str(case_path))
    assert run.returncode == 0, run.stderr
    assert "bha import: string[3]" in run.stderr and "VARD tool" in run.stderr
    assert bha_process("export", str(case_path), "-o", str(xml_path)).returncode == 0
    again = bha("import", str(xml_path))
    assert again.returncode == 0, again.stderr
    assert json.loads(again.stdout) == json.loads(case_path.read_text())

    refused = bha("import", str(tubular))
    assert refused.returncode == 2 and refused.stderr.count("\n") == 1
    assert "or operation" in refused.stderr and "Traceback" not in refused.stderr
    (tmp_path / "bomb.xml").write_bytes(BILLION_LAUGHS)
    bomb = bha("import", str(tmp_path / "bomb.xml"), "--well", str(well))
    assert bomb.returncode == 2 and "refused" in bomb.stderr


def test_post_cases_import(make_client):
    client = make_client()
    shipped = (WITSML / "bha-12in-shock-agitator.xml").read_text()
    well = json.loads((WITSML / SHIPPED["bha-12in-shock-agitator.xml"]).read_text())
    response = client.post("/v1/cases/import", json={"tubular": shipped, "well": well})
    assert response.status_code == 200, response.text
    body = response.json()
    assert body["case"]["string"][3]["kind"] == "vard_tool" and len(body["import_notes"]) > 3
    exported = export_tubular(_shipped("bha-12in-shock-agitator.xml")[0])
    xml = client.post(
        "/v1/cases/import", content=exported, headers={"Content-Type": "application/xml"}
    )
    assert xml.status_code == 200 and xml.json()["case"] == body["case"]
    for data in (BILLION_LAUGHS, EXTERNAL_ENTITY, shipped.encode()):
        refused = client.post(
            "/v1/cases/import", content=data, headers={"Content-Type": "application/xml"}
        )
        assert refused.status_code == 422, refused.text
        assert refused.json()["detail"][0]["loc"] == ["body"]
    bad = client.post("/v1/cases/import", json={"tubular": shipped, "well": {"operation": 3}})
    assert bad.status_code == 422 and "well.operation: must be an object" in bad.text
