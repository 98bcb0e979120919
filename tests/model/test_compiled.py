"""The compiled model (model/compiled.py): the same simulation as the interpreted one, and a
disk cache that survives concurrent and killed compiles, corruption and version changes."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

from model import compiled
from model.build import _build, case_parameters, resolution_of
from model.compile_options import CompileOptions, CompileSettingError, options_from_environ
from model.examples import example_case
from model.layout import build_layout
from model.simulate import initial_state, integrate

ROOT = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.skipif(compiled.compiler() is None, reason="no C compiler")


def _small_source() -> str:
    """C of a small residual of the integrator's signature: the cache's mechanics, fast."""
    x, p = ca.MX.sym("x", 2), ca.MX.sym("p", 1)
    dae = {"t": ca.MX.sym("t"), "x": x, "p": p, "ode": ca.vertcat(x[1], -p * x[0])}
    return compiled.generate_source(compiled.residual_function(dae))


def _fresh_model(case, options: CompileOptions):
    """A built model of the case's structure compiled per ``options``, not the process's
    cached one."""
    layout = build_layout(case)
    return _build(layout, resolution_of(case, layout), compile_options=options)


def _entries(directory: Path) -> list[str]:
    return sorted(f.name for f in directory.iterdir() if f.suffix in (".so", ".json"))


def test_compiled_and_interpreted_give_the_same_simulation(tmp_path):
    """10 s of the shared case with contact: every sample of every coordinate to 1e-10."""
    case = example_case()
    model = _fresh_model(case, CompileOptions("wait", tmp_path))  # compiles
    p = case_parameters(case, model)
    sim = case.simulation
    args = (sim.duration_s, sim.output_sample_rate_hz, sim.relative_tolerance)
    fast, _, _ = integrate(model, p, *args, sim.absolute_tolerance)
    assert fast.compiled and fast.success
    integrator, is_compiled = model.integrator(
        sim.duration_s,
        len(fast.time_s),
        sim.relative_tolerance,
        sim.absolute_tolerance,
        sensitivities=True,
    )
    assert not is_compiled
    data, reduced = model.data(p)
    x = integrator(x0=initial_state(model, p, reduced), p=data)["xf"].full().T
    n = model.equations.coordinate_count
    scale = np.abs(x[:, :n]).max(axis=0)
    np.testing.assert_allclose(fast.q, x[:, :n], rtol=0, atol=1e-10 * scale.max())
    np.testing.assert_allclose(fast.qd, x[:, n:], rtol=0, atol=1e-10 * np.abs(x[:, n:]).max())
    assert len(list(tmp_path.glob("*.json"))) == 1


def test_simulation_without_a_compiler_runs_interpreted(monkeypatch, tmp_path):
    monkeypatch.setenv("CC", "/nonexistent/cc")
    case = example_case()
    model = _fresh_model(case, CompileOptions("background", tmp_path))
    trajectory, _, _ = integrate(model, case_parameters(case, model), 0.5, 100.0, 1e-6, 1e-6)
    assert trajectory.success and not trajectory.compiled


def test_the_options_of_a_process_no_one_configured_come_from_its_environment(tmp_path):
    environ = {"BHA_COMPILE": " wait ", "BHA_CACHE_DIR": str(tmp_path)}
    assert options_from_environ(environ) == CompileOptions("wait", tmp_path)
    assert options_from_environ({"BHA_COMPILE": ""}) == CompileOptions("background")
    with pytest.raises(CompileSettingError, match="BHA_COMPILE: 'always' is not one of"):
        options_from_environ({"BHA_COMPILE": "always"})


def test_two_processes_compiling_one_structure_at_once(tmp_path):
    """Both return a loadable entry; one compiles while the other waits on its lock."""
    source = _small_source()
    cc = compiled.compiler()
    key = compiled.cache_key(source, cc)
    (tmp_path / "source.c").write_text(source)
    script = textwrap.dedent(
        f"""
        from pathlib import Path
        from model import compiled
        d = Path({str(tmp_path)!r})
        source = (d / "source.c").read_text()
        assert compiled.compile_entry(d, {key!r}, source, {cc!r}, wait=True)
        f = compiled.load(d, {key!r})
        print(float(f(0, [1, 2], [], [3], [])[0][1]))
        """
    )
    runs = [
        subprocess.Popen([sys.executable, "-c", script], cwd=ROOT, stdout=subprocess.PIPE)
        for _ in range(2)
    ]
    outputs = [run.communicate(timeout=120)[0].decode().strip() for run in runs]
    assert [run.returncode for run in runs] == [0, 0]
    assert outputs == ["-3.0", "-3.0"]
    assert _entries(tmp_path) == [f"{key}.json", f"{key}.so"]


def test_a_compile_killed_halfway_leaves_no_entry_and_is_redone(tmp_path):
    """SIGKILL while the compiler runs: no entry is loadable; the next compile makes one."""
    source = _small_source()
    slow = tmp_path / "slow-cc"
    slow.write_text(f'#!/bin/sh\nsleep 30\nexec {compiled.compiler()} "$@"\n')
    slow.chmod(0o755)
    cache = tmp_path / "cache"
    key = compiled.cache_key(source, compiled.compiler())
    script = (
        "import sys; from pathlib import Path; from model import compiled; "
        f"compiled.compile_entry(Path({str(cache)!r}), {key!r}, sys.stdin.read(), "
        f"{str(slow)!r}, wait=True)"
    )
    run = subprocess.Popen([sys.executable, "-c", script], cwd=ROOT, stdin=subprocess.PIPE)
    run.stdin.write(source.encode())
    run.stdin.close()
    deadline = time.monotonic() + 30
    while not list(cache.glob(".build-*/*.c")) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert list(cache.glob(".build-*/*.c")), "the compile did not start"
    os.kill(run.pid, signal.SIGKILL)
    run.wait(timeout=10)
    assert compiled.load(cache, key) is None
    assert not (cache / f"{key}.json").exists()
    assert compiled.compile_entry(cache, key, source, compiled.compiler(), wait=False)
    assert compiled.load(cache, key) is not None


def test_a_corrupt_entry_is_detected_and_rebuilt(tmp_path):
    source, cc = _small_source(), compiled.compiler()
    key = compiled.cache_key(source, cc)
    assert compiled.compile_entry(tmp_path, key, source, cc, wait=True)
    library = tmp_path / f"{key}.so"
    library.write_bytes(library.read_bytes()[: library.stat().st_size // 2])  # truncated
    assert compiled.load(tmp_path, key) is None
    assert _entries(tmp_path) == []  # removed, so the next start compiles it again
    assert compiled.compile_entry(tmp_path, key, source, cc, wait=True)
    assert compiled.load(tmp_path, key) is not None


def test_a_version_change_is_a_new_entry(monkeypatch):
    source, cc = _small_source(), compiled.compiler()
    key = compiled.cache_key(source, cc)
    monkeypatch.setattr(compiled, "project_version", lambda: "999.0")
    assert compiled.cache_key(source, cc) != key
    monkeypatch.setattr(compiled.ca, "__version__", "0.0.0")
    assert compiled.cache_key(source, cc) != key
