"""The reports package draws from stored data only: no model build, solver, sweep or service."""

from __future__ import annotations

import ast
from pathlib import Path

import reports

FORBIDDEN = ("casadi", "model", "optimizer", "service", "sweeps", "matplotlib.pyplot", "pylab")


def _imports(path: Path) -> set[str]:
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
    return names


def test_reports_imports_nothing_that_simulates():
    root = Path(reports.__file__).parent
    for path in root.rglob("*.py"):
        for name in _imports(path):
            assert not any(name == f or name.startswith(f + ".") for f in FORBIDDEN), (path, name)


def test_public_api():
    assert set(reports.__all__) == {"render_html", "render_pdf", "ReportError"}
    assert issubclass(reports.ReportError, ValueError)
