"""Packages in one direction (STYLE.md): each package of ours imports only the packages
ranked below it, so each can be read, changed and imported without those above it.

Two checks: every package imported alone, every module of it, in a fresh interpreter,
loads no package of ours that it may not import; and every import statement of the tree
(at module level or inside a function, `importlib.import_module("...")` included) names
none, so a lazy import upward fails too.
"""

from __future__ import annotations

import ast
import json
import os
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

# Each package of ours and its layer: a module may import a package of a lower rank only,
# never one of its own rank or above (a package may always import itself).
RANK = {
    "documents": 0,  # plain documents: the case and its quantities, requests, results
    "model": 1,  # the CasADi model and its IDAS simulation, over the documents
    "reference": 1,  # the independent FE model: beside the model, never built on it
    "sweeps": 2,  # points, executors, a sweep run: the model's functions called many times
    "optimizer": 3,  # the model's functions and the sweeps' executors and points
    "reports": 4,  # HTML and PDF over the result documents only
    "service": 5,  # FastAPI, the CLI, the job store: calls every package below
    "bench": 6,  # programs on top: neither a bench nor a test imports the other
    "scripts": 6,
    "openapi": 6,  # the document's generator and the client's example (the client is its own)
    "tests": 6,
}
# Packages that may import only these, whatever their rank.
ONLY = {
    "reports": {"documents"},  # a report reads a result document, never reruns a model
    "reference": {"documents"},  # independent of model/: that is what it checks
}
# Third-party packages a package must not load: reading documents and reports needs no CasADi.
NOT_LOADED = {"documents": {"casadi"}, "reports": {"casadi"}}
SKIPPED = ("build", "openapi/client")  # openapi/client: generated, bha_client, none of ours


def may_import(package: str, other: str) -> bool:
    """Whether a module of ``package`` may import ``other`` (both ours)."""
    if other == package:
        return True
    if other not in RANK or package not in RANK:
        return False
    return RANK[other] < RANK[package] and other in ONLY.get(package, {other})


def sources() -> Iterator[Path]:
    """Every Python source of the tree, but the virtualenv, caches and generated client."""
    for folder, subfolders, files in os.walk(ROOT):
        here = Path(folder)
        subfolders[:] = sorted(
            name
            for name in subfolders
            if not name.startswith((".", "__pycache__"))
            and not name.endswith(".egg-info")
            and (here / name).relative_to(ROOT).as_posix() not in SKIPPED
        )
        yield from (here / name for name in sorted(files) if name.endswith(".py"))


def packages() -> set[str]:
    """The top-level packages (folders with Python sources) of the tree."""
    return {p.relative_to(ROOT).parts[0] for p in sources() if len(p.relative_to(ROOT).parts) > 1}


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imported(path: Path) -> Iterator[tuple[int, str]]:
    """(line, module) of every import in ``path``: statements anywhere in the file, relative
    ones resolved, and `importlib.import_module` or `__import__` of a literal name."""
    name = module_name(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield node.lineno, alias.name
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                yield node.lineno, ".".join([*base, *([node.module] if node.module else [])])
            else:
                yield node.lineno, node.module or ""
        elif (
            isinstance(node, ast.Call)
            and (
                (isinstance(node.func, ast.Attribute) and node.func.attr == "import_module")
                or (isinstance(node.func, ast.Name) and node.func.id == "__import__")
            )
            and node.args
            and isinstance(node.args[0], ast.Constant)
            and isinstance(node.args[0].value, str)
        ):
            yield node.lineno, node.args[0].value


def test_every_package_has_a_rank():
    unranked = sorted(packages() - set(RANK))
    assert not unranked, f"packages without a layer in RANK: {unranked}"


def test_every_import_goes_down():
    ours = packages() | set(RANK)
    wrong = []
    for path in sources():
        package = path.relative_to(ROOT).parts[0]
        for line, module in imported(path):
            other = module.partition(".")[0]
            if other not in ours or may_import(package, other):
                continue
            wrong.append(f"{path.relative_to(ROOT)}:{line}: {package} imports {module}")
    assert not wrong, "imports against the layers:\n" + "\n".join(wrong)


LOAD = """
import importlib, json, pkgutil, sys
from pathlib import Path
root = Path(sys.argv[1])
package = importlib.import_module(sys.argv[2])
for info in pkgutil.walk_packages(package.__path__, package.__name__ + "."):
    importlib.import_module(info.name)
ours = set()
for name, module in list(sys.modules.items()):
    file = getattr(module, "__file__", None)
    path = Path(file).resolve() if file else None
    if path and path.is_relative_to(root):
        if not any(part.startswith(".") for part in path.relative_to(root).parts):
            ours.add(name.partition(".")[0])  # not the virtualenv's
print(json.dumps({"ours": sorted(ours), "all": sorted({n.partition(".")[0] for n in sys.modules})}))
"""
LIBRARIES = sorted(p for p in packages() if RANK.get(p, 99) <= RANK["service"])


@pytest.mark.parametrize("package", LIBRARIES)
def test_a_package_imported_alone_loads_none_above_it(package):
    """Every module of ``package`` imported in a fresh interpreter (from this tree, not an
    installed copy): the packages of ours it loaded are those it may import."""
    done = subprocess.run(
        [sys.executable, "-c", LOAD, str(ROOT), package],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=ROOT,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
    )
    assert done.returncode == 0, done.stderr
    loaded = json.loads(done.stdout.splitlines()[-1])
    above = [p for p in loaded["ours"] if not may_import(package, p)]
    assert not above, f"importing {package} loads {above}"
    heavy = sorted(NOT_LOADED.get(package, set()) & set(loaded["all"]))
    assert not heavy, f"importing {package} loads {heavy}"
