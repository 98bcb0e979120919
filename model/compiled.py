"""The equations of motion compiled to C, once per model structure, kept in a disk cache.

IDAS spends its time in the residual q_tt = M^-1 f(q, q_t, t) and, now and then, its
Jacobian. CasADi generates C for both from the same MX graph the interpreter runs (the
same operations in the same order: the compiled and interpreted models give the same
trajectory); the machine's C compiler builds it into a shared library, loaded with
`casadi.external`.

The cache (`BHA_CACHE_DIR`, default `$XDG_CACHE_HOME/bha-design` or `~/.cache/bha-design`)
holds one entry per key: SHA-256 of the generated C, the CasADi and project versions, the
compiler and its flags, so any change of structure, equations or toolchain is a new
entry. An entry is `<key>.so` and then `<key>.json` (the library's own SHA-256), each
written to a temporary name and renamed into place: a killed compile leaves no `.json`,
a corrupt or truncated library fails its hash; either is rebuilt. A lock file lets one
process compile a key while the others go on with the interpreted model.

The options (model/compile_options.py): mode `background` (default: a new structure
compiles in a thread while its first simulations run interpreted; the process waits for
it at exit so the entry is kept), `wait` (compile before the first simulation), `off`;
the cache directory (`BHA_CACHE_DIR`). Without a C compiler everything runs interpreted.
The service passes its settings to every process it starts (model/build.py
`compile_models`); a process no one configured (the CLI, a Dask worker, a script) reads
`BHA_COMPILE` and `BHA_CACHE_DIR` from its environment, in `options_from_environ` only.
`CC` names the compiler, as for make.
"""

from __future__ import annotations

import fcntl
import hashlib
import importlib.metadata
import json
import logging
import os
import shutil
import subprocess
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import casadi as ca

from model.compile_options import CompileOptions, compiler

NAME = "bha_ode"
STALE_BUILD_S = 3600.0  # a build directory this old was left by a killed compile
# -O1 for the whole file (seconds to compile); the dense products, where the time goes,
# at -O3 by the attribute below. No -march, no -ffast-math: the same arithmetic as the
# interpreter, and a library any host of the same architecture can load.
FLAGS = ("-O1", "-shared", "-fPIC")
_DOT_ORDER = """    for (i=0; i<ncol_y; ++i) {
      for (j=0; j<nrow_x; ++j) {
        for (k=0; k<ncol_x; ++k) {
          z[j + i*nrow_x] += x[j + k*nrow_x] * y[k + i*ncol_x];
        }
      }
    }"""
# The same sums, each z[j] still accumulated over k in order (the same bits, but for the
# sign of a zero), with the rows innermost: contiguous and independent, so the compiler
# vectorizes them; and a zero factor skipped (the wall forces of stations out of contact).
_AXPY_ORDER = """    for (i=0; i<ncol_y; ++i) {
      for (k=0; k<ncol_x; ++k) {
        casadi_real yk = y[k + i*ncol_x];
        if (yk == 0) continue;
        for (j=0; j<nrow_x; ++j) {
          z[j + i*nrow_x] += x[j + k*nrow_x] * yk;
        }
      }
    }"""
_DENSE_PRODUCT = "void casadi_mtimes_dense("
_FAST = '__attribute__((optimize("O3"))) void casadi_mtimes_dense('


def residual_function(dae: dict) -> ca.Function:
    """An integrator's DAE as a function of casadi.integrator's signature (t, x, z, p, u) ->
    (ode, alg, quad, zero), z, u and all but ode empty; p is data, never differentiated."""
    empty_in, empty_out = ca.MX.sym("empty", 0), ca.MX(0, 1)
    return ca.Function(
        NAME,
        [dae["t"], dae["x"], empty_in, dae["p"], empty_in],
        [dae["ode"], empty_out, empty_out, empty_out],
        ca.dyn_in(),
        ca.dyn_out(),
        {"is_diff_in": [True, True, True, False, True]},
    )


def generate_source(function: ca.Function) -> str:
    """C of the residual and its Jacobian (`jac_bha_ode`, the name casadi.external finds)."""
    with tempfile.TemporaryDirectory() as tmp:
        generator = ca.CodeGenerator(f"{NAME}.c", {"with_header": False})
        generator.add(function)
        generator.add(function.jacobian())
        generator.generate(tmp + os.sep)
        source = Path(tmp, f"{NAME}.c").read_text()
    if _DOT_ORDER in source and _DENSE_PRODUCT in source:  # else: correct, only slower
        source = source.replace(_DOT_ORDER, _AXPY_ORDER).replace(_DENSE_PRODUCT, _FAST, 1)
    return source


def project_version() -> str:
    try:
        return importlib.metadata.version("bha-design")
    except importlib.metadata.PackageNotFoundError:
        return "unknown"


def cache_key(source: str, cc: str) -> str:
    version = subprocess.run([cc, "--version"], capture_output=True, text=True).stdout
    parts = [
        source,
        ca.__version__,
        project_version(),
        version.splitlines()[0] if version else cc,
        " ".join(FLAGS),
    ]
    return hashlib.sha256("\0".join(parts).encode()).hexdigest()[:32]


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def load(directory: Path, key: str) -> ca.Function | None:
    """The cached library of `key`, or None (absent, incomplete or corrupt: then removed)."""
    library, manifest = directory / f"{key}.so", directory / f"{key}.json"
    if not manifest.exists():
        return None
    try:
        expected = json.loads(manifest.read_text())["sha256"]
        if library.exists() and _sha256(library) == expected:
            return ca.external(NAME, str(library))
    except (OSError, ValueError, KeyError, RuntimeError):
        pass
    for path in (manifest, library):  # corrupt: rebuilt by the next compile
        path.unlink(missing_ok=True)
    return None


def _replace(data: bytes, target: Path) -> None:
    """Write `data` to `target` atomically (a temporary file in the same directory)."""
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.")
    try:
        with os.fdopen(fd, "wb") as file:
            file.write(data)
            file.flush()
            os.fsync(file.fileno())
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def compile_entry(directory: Path, key: str, source: str, cc: str, wait: bool) -> bool:
    """Compile `source` into the entry `key`; False if another process holds its lock.

    With `wait`, block on the lock instead (then the other process's entry is used).
    """
    directory.mkdir(parents=True, exist_ok=True)
    with open(directory / f"{key}.lock", "w") as lock:
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | (0 if wait else fcntl.LOCK_NB))
        except BlockingIOError:
            return False
        if load(directory, key) is not None:
            return True  # compiled by another process meanwhile
        _remove_stale_builds(directory)
        with tempfile.TemporaryDirectory(dir=directory, prefix=".build-") as tmp:
            c_file, so_file = Path(tmp, f"{NAME}.c"), Path(tmp, f"{NAME}.so")
            c_file.write_text(source)
            subprocess.run(
                [cc, *FLAGS, str(c_file), "-o", str(so_file), "-lm"],
                check=True,
                capture_output=True,
            )
            library = so_file.read_bytes()
        _replace(library, directory / f"{key}.so")
        manifest = {"sha256": hashlib.sha256(library).hexdigest(), "casadi": ca.__version__}
        _replace(json.dumps(manifest).encode(), directory / f"{key}.json")
        return True


def _remove_stale_builds(directory: Path) -> None:
    for build in directory.glob(".build-*"):
        try:
            if time.time() - build.stat().st_mtime > STALE_BUILD_S:
                shutil.rmtree(build, ignore_errors=True)
        except OSError:
            pass


@dataclass
class CompiledResidual:
    """The compiled residual of one structure: loaded from the cache, or being compiled."""

    source: str
    key: str
    cc: str
    directory: Path
    function: ca.Function | None = None
    error: str | None = None
    _thread: threading.Thread | None = field(default=None, repr=False)

    def start(self, wait: bool) -> None:
        """Load the cached entry, else compile it (now, or in a background thread)."""
        self.function = load(self.directory, self.key)
        if self.function is not None:
            return
        if wait:
            self._compile(wait=True)
        else:
            self._thread = threading.Thread(target=self._compile, args=(False,), name="bha-compile")
            self._thread.start()

    def _compile(self, wait: bool) -> None:
        try:
            if compile_entry(self.directory, self.key, self.source, self.cc, wait):
                self.function = load(self.directory, self.key)
        except (OSError, subprocess.SubprocessError, RuntimeError) as exc:
            stderr = getattr(exc, "stderr", b"") or b""
            self.error = f"{exc}: {stderr.decode(errors='replace')[-500:]}"
            logging.getLogger(__name__).warning("compiled model unavailable: %s", self.error)

    def ready(self) -> ca.Function | None:
        """The compiled function if it is loaded; a finished compile by another process
        is picked up here."""
        if self.function is None and (self._thread is None or not self._thread.is_alive()):
            self.function = load(self.directory, self.key)
        return self.function


def compiled_residual(dae: dict, options: CompileOptions) -> CompiledResidual | None:
    """Start the compiled residual of a DAE per ``options``; None when off or no compiler."""
    cc = compiler()
    if options.mode == "off" or cc is None:
        return None
    source = generate_source(residual_function(dae))
    compiled = CompiledResidual(source, cache_key(source, cc), cc, options.directory())
    compiled.start(wait=options.mode == "wait")
    return compiled
