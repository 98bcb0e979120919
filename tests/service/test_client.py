"""The generated client (openapi/client) is the document's, and the example script that uses
it simulates, optimizes and waits against a live server on loopback.
"""

from __future__ import annotations

import importlib.util
import json
import subprocess
import sys
from fnmatch import fnmatch
from pathlib import Path

import pytest

from model.examples import short_case
from service.local import ROOT

SCRIPT = ROOT / "openapi" / "examples" / "simulate_and_optimize.py"
EXAMPLE_REQUEST = ROOT / "examples" / "requests" / "optimize-vertical-12in-vard.json"
TOKEN = "client-token"


def _generator():
    """openapi/generate_client.py as a module (openapi/ is no package)."""
    spec = importlib.util.spec_from_file_location(
        "generate_client", ROOT / "openapi" / "generate_client.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _files(root: Path, untracked: tuple[str, ...]) -> dict[str, bytes]:
    """The client project's files by relative path, without what installing it leaves."""
    files = {}
    for path in sorted(root.rglob("*")):
        rel = path.relative_to(root)
        if path.is_file() and not any(fnmatch(part, p) for part in rel.parts for p in untracked):
            files[rel.as_posix()] = path.read_bytes()
    return files


def test_generated_client_matches_the_document(tmp_path):
    generator = _generator()
    generator.generate(tmp_path / "client")
    fresh = _files(tmp_path / "client", generator.UNTRACKED)
    committed = _files(generator.CLIENT, generator.UNTRACKED)
    stale = sorted(
        name for name in fresh.keys() | committed.keys() if fresh.get(name) != committed.get(name)
    )
    assert not stale, (
        f"openapi/client is stale ({', '.join(stale)}): "
        "run .venv/bin/python openapi/generate_client.py"
    )


def _small_request() -> dict:
    """The example request cut down to seconds: its shock-sub variable only, a 1 s simulation
    with 6 + 6 modes, 1 screened design and at most 3 simulations, one mode held clear of
    the 5th harmonic.
    """
    doc = json.loads(EXAMPLE_REQUEST.read_text())
    doc["case"]["simulation"].update(duration_s=1.0, axial_modes=6, lateral_modes=6)
    doc["variables"] = {"shock_sub_stiffness_n_m": doc["variables"]["shock_sub_stiffness_n_m"]}
    doc["constraints"].update(resonance_modes=1, rotary_harmonics=[5])
    doc["options"].update(starts=1, max_iterations=2, max_evaluations=3)
    return doc


def _run_script(server, tmp_path: Path, *args: str) -> subprocess.CompletedProcess:
    (tmp_path / "case.json").write_text(json.dumps(short_case(1.0)))
    (tmp_path / "request.json").write_text(json.dumps(_small_request()))
    return subprocess.run(
        [
            sys.executable,
            str(SCRIPT),
            "--base-url",
            server.base,
            "--case",
            str(tmp_path / "case.json"),
            "--request",
            str(tmp_path / "request.json"),
            "--timeout-s",
            "120",
            *args,
        ],
        capture_output=True,
        text=True,
        timeout=180,
    )


def test_example_script_simulates_optimizes_and_waits(server_factory, tmp_path):
    server = server_factory(BHA_API_TOKENS=TOKEN)
    done = _run_script(server, tmp_path, "--token", TOKEN)
    assert done.returncode == 0, done.stdout + done.stderr
    lines = done.stdout.splitlines()
    assert lines[0].startswith("simulate vertical-12in-vard: contact severity ")
    assert lines[0].endswith(" N")
    assert lines[1].startswith("submitted job ")
    job_id = lines[1].split()[2]
    assert any(
        line.startswith(f"job {job_id}: succeeded, evaluations 3/3 (100%)") for line in lines
    )
    assert lines[-4].split(":")[0] in (
        "optimization optimal",
        "optimization max_evaluations",
        "optimization infeasible",
    )
    assert " simulations, " in lines[-4]
    assert lines[-3].startswith("design: shock sub ") and lines[-3].endswith(" MN/m")
    assert lines[-2].startswith("contact severity: baseline ")
    assert lines[-1].startswith("binding margin: ") and "(required 10%" in lines[-1]

    # Without the token: one line on stderr, exit status 1.
    refused = _run_script(server, tmp_path)
    assert refused.returncode == 1 and refused.stdout == ""
    assert len(refused.stderr.splitlines()) == 1
    assert refused.stderr.startswith("error: simulate: HTTP 401: header.Authorization: ")


@pytest.mark.parametrize(
    ("model", "path"),
    [("Case", p) for p in sorted((ROOT / "examples" / "cases").glob("*.json"))]
    + [("OptimizeRequest", p) for p in sorted((ROOT / "examples" / "requests").glob("opt*.json"))]
    + [("SweepRequest", p) for p in sorted((ROOT / "examples" / "requests").glob("sweep*.json"))],
    ids=lambda v: v if isinstance(v, str) else v.stem,
)
def test_generated_models_round_trip_the_examples(model, path):
    """What the script sends is the example document itself, key for key."""
    from bha_client import models  # pip install -e openapi/client

    doc = json.loads(path.read_text())
    assert getattr(models, model).from_dict(doc).to_dict() == doc


def test_example_script_names_a_wrong_document_in_one_line():
    done = subprocess.run(
        [sys.executable, str(SCRIPT), "--case", str(EXAMPLE_REQUEST)],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert done.returncode == 1 and done.stdout == ""
    assert done.stderr == f"error: {EXAMPLE_REQUEST} is not a Case document: KeyError('name')\n"
