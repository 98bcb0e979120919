"""Regenerate openapi/client/ (the `bha_client` package) from openapi/openapi.json.

`.venv/bin/python openapi/generate_client.py` runs openapi-python-client with
openapi/client-config.yaml (setup.py metadata, so `pip install -e openapi/client` installs it),
formats the output with this interpreter's ruff, and replaces openapi/client/ with it. The
output holds no timestamps: the same document, generator and ruff give the same files.
tests/service/test_client.py fails when the committed client drifts from the document.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCUMENT = HERE / "openapi.json"
CONFIG = HERE / "client-config.yaml"
CLIENT = HERE / "client"
# Left alone in the output directory: what installing or using the client creates there.
UNTRACKED = ("*.egg-info", "build", "dist", "__pycache__", ".pytest_cache", ".ruff_cache")


def _run(*args: str, cwd: Path | None = None) -> None:
    done = subprocess.run(args, cwd=cwd, capture_output=True, text=True)
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(args)} failed:\n{done.stdout}{done.stderr}")


def generate(output: Path) -> None:
    """Write the formatted client project into ``output`` (created or replaced)."""
    with tempfile.TemporaryDirectory() as tmp:
        project = Path(tmp) / "bha-client"
        _run(
            sys.executable,
            "-m",
            "openapi_python_client",
            "generate",
            "--path",
            str(DOCUMENT),
            "--config",
            str(CONFIG),
            "--meta",
            "setup",
            "--output-path",
            str(project),
            "--fail-on-warning",
        )
        # The generator's own post hooks, run with this venv's ruff: the project's
        # pyproject.toml ([tool.ruff], line length 120) is the configuration.
        ruff = (sys.executable, "-m", "ruff")
        _run(*ruff, "check", "--no-cache", "--fix-only", "--quiet", ".", cwd=project)
        _run(*ruff, "format", "--no-cache", "--quiet", ".", cwd=project)
        output.mkdir(parents=True, exist_ok=True)
        for entry in output.iterdir():
            if any(entry.match(pattern) for pattern in UNTRACKED):
                continue
            if entry.is_dir():
                shutil.rmtree(entry)
            else:
                entry.unlink()
        shutil.copytree(project, output, dirs_exist_ok=True)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--output",
        type=Path,
        default=CLIENT,
        help="directory of the client project (default: openapi/client)",
    )
    args = parser.parse_args(argv)
    generate(args.output.resolve())
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
