"""The `bha` command line: results on stdout or a file, one-line errors with exit code 2."""

from __future__ import annotations

import json

import pytest

from model.examples import CASES_DIR
from tests.cli import bha, bha_process

REFERENCE = CASES_DIR / "vertical-12in-vard.json"


def _bad_case(tmp_path, edit) -> str:
    doc = json.loads(REFERENCE.read_text())
    edit(doc)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(doc))
    return str(path)


def test_modes_prints_frequencies_and_shapes():
    run = bha_process("modes", str(REFERENCE))  # the entry point, once per command
    assert run.returncode == 0, run.stderr
    doc = json.loads(run.stdout)
    assert doc["success"] and doc["status"] == "ok"
    assert (
        len(doc["natural_frequencies_hz"]["lateral"]) == 2 * doc["stats"]["lateral_modes_per_plane"]
    )
    binding = doc["resonance"]["binding"]
    assert (binding["family"], binding["mode"]) == ("lateral", 2)  # 53 rpm near 0.877 Hz
    assert len(doc["mode_shapes"]["lateral"][0]) == len(doc["mode_shapes"]["lateral_heights_m"])


def test_simulate_writes_result_and_series(tmp_path):
    short = _bad_case(tmp_path, lambda d: d["simulation"].update(duration_s=1.0))
    out, series = tmp_path / "result.json", tmp_path / "series.json"
    run = bha_process("simulate", short, "-o", str(out), "--series", str(series))
    assert run.returncode == 0, run.stderr
    result, hist = json.loads(out.read_text()), json.loads(series.read_text())
    assert set(result) >= {
        "natural_frequencies_hz",
        "spectral_peaks_hz",
        "contact",
        "contact_severity_n",
        "bit_force",
        "resonance",
        "stats",
    }
    assert len(hist["time_s"]) == 1001 and len(hist["bit_force_n"]) == 1001
    assert len(hist["span_contact_force_n"]) == len(result["contact"])

    # the result alone is enough for its report, HTML or PDF
    html, pdf = tmp_path / "report.html", tmp_path / "report.pdf"
    assert bha_process("report", str(out), "-o", str(html)).returncode == 0
    assert html.read_text().startswith("<!DOCTYPE html>") and "<svg" in html.read_text()
    assert bha("report", str(out), "-o", str(pdf)).returncode == 0
    assert pdf.read_bytes().startswith(b"%PDF")


def test_simulate_in_field_units_and_its_report(tmp_path):
    short = _bad_case(tmp_path, lambda d: d["simulation"].update(duration_s=1.0))
    field, si = tmp_path / "field.json", tmp_path / "si.json"
    assert bha("simulate", short, "--units", "field", "-o", str(field)).returncode == 0
    assert bha("simulate", short, "-o", str(si)).returncode == 0
    doc, base = json.loads(field.read_text()), json.loads(si.read_text())
    assert doc["bit_force"]["weight_on_bit_n"] == {
        "value": pytest.approx(base["bit_force"]["weight_on_bit_n"] / 4.4482216152605),
        "unit": "lbf",
    }
    assert doc["contact"][2]["clearance_m"]["unit"] == "in"
    html = tmp_path / "report.html"
    assert bha("report", str(field), "-o", str(html)).returncode == 0  # read back as SI


def test_report_refuses_in_one_line(tmp_path):
    run = bha("report", str(REFERENCE), "-o", str(tmp_path / "r.html"))  # a case, not a result
    assert run.returncode == 2 and run.stderr.startswith("bha: ") and run.stderr.count("\n") == 1
    run = bha("report", str(REFERENCE), "-o", str(tmp_path / "r.txt"))
    assert run.returncode == 2 and "must end in .html or .pdf" in run.stderr
    run = bha("report", str(tmp_path / "missing.json"), "-o", str(tmp_path / "r.html"))
    assert run.returncode == 2 and "missing.json" in run.stderr and run.stderr.count("\n") == 1


@pytest.mark.parametrize(
    ("edit", "field"),
    [
        (lambda d: d["string"][4].update(inner_diameter_m=0.3), "string[4].inner_diameter_m"),
        (lambda d: d["string"][4].update(outer_diameter_m=0.4), "string[4].outer_diameter_m"),
        (lambda d: d["operation"].update(weight_on_bit_n=5e5), "operation.weight_on_bit_n"),
        (
            lambda d: d["wellbore"].update(viscous_damping_n_s_m2=-1),
            "wellbore.viscous_damping_n_s_m2",
        ),
        (lambda d: d["string"][4].update(length_m="30 lbf"), "string[4].length_m: 30 lbf is a"),
        (lambda d: d["operation"].update(rotary_speed_rpm="53 rmp"), "unknown unit 'rmp'"),
    ],
)
def test_bad_input_is_one_line_and_exit_code_2(tmp_path, edit, field):
    run = bha("simulate", _bad_case(tmp_path, edit))
    assert run.returncode == 2
    assert run.stdout == ""
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and field in lines[0], run.stderr
    assert "Traceback" not in run.stderr


def test_a_lognormal_stabilizer_placement_is_one_line_and_exit_code_2(tmp_path, capsys):
    from optimizer.examples import optimize_request
    from service.cli import main

    doc = optimize_request()
    doc["variables"] = {"stabilizer_positions_m": [{"stabilizer": 1, "min": 16.5, "max": 19.0}]}
    placement = {"kind": "lognormal", "mean": 0.1, "std": 0.05}
    doc["uncertainty"] = {"stabilizer_placement_m": placement}
    path = tmp_path / "request.json"
    path.write_text(json.dumps(doc))
    assert main(["optimize", str(path)]) == 2  # in-process: the entry point is tested above
    err = capsys.readouterr().err
    assert err.startswith("bha: ") and err.count("\n") == 1, err
    assert "uncertainty.stabilizer_placement_m.kind" in err and "lognormal" in err


def test_buckling_message_names_the_critical_load(tmp_path):
    run = bha("modes", _bad_case(tmp_path, lambda d: d["operation"].update(weight_on_bit_n=5e5)))
    assert "critical weight on bit 359." in run.stderr


@pytest.mark.parametrize("args", [("simulate", "missing.json"), ("frobnicate",), ()])
def test_usage_errors_are_one_line(args):
    run = bha(*args)
    assert run.returncode == 2
    assert len(run.stderr.strip().splitlines()) == 1


def test_integrator_failure_is_a_status_not_a_traceback(tmp_path):
    """IDAS stopped by its step limit: success false, the reason, exit code 1."""
    case = _bad_case(
        tmp_path,
        lambda d: d["simulation"].update(
            duration_s=1.0, output_sample_rate_hz=2.0, max_steps_per_sample=20
        ),
    )
    run = bha("simulate", case)
    assert run.returncode == 1
    doc = json.loads(run.stdout)
    assert doc["success"] is False and doc["status"] == "integration_failed"
    assert "IDAS" in doc["message"]
    assert doc["contact"] == [] and doc["contact_severity_n"] is None and doc["bit_force"] is None
    assert "Traceback" not in run.stderr
