"""`bha` command line: modes and simulate a case document, optimize a request (JSON), import
and export WITSML tubulars, serve."""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from documents.loading import CaseError, decode_json, load_case, load_document

EXIT_INPUT = 2
UNITS_FLAG = ("--units",)
UNITS_OPTION = {
    "choices": ("si", "field"),
    "help": "si (default; for optimize and sweep the request's units), or field: lengths in "
    "ft, diameters and displacements in in, "
    "forces in lbf, torque in ft*lbf, density in ppg, stiffness in lbf/in, each as a "
    "{value, unit} quantity (Hz, rpm, s and degrees stay numbers)",
}
ANALYSES = {  # command: its help, its document argument and that argument's help
    "modes": ("natural frequencies and mode shapes (fast)", "case", "case document (JSON)"),
    "simulate": ("simulate the case and report contact, bit force", "case", "case document (JSON)"),
    "optimize": (
        "choose shock sub, stabilizers, VARD frequency",
        "request",
        "optimize request document (JSON)",
    ),
    "sweep": (
        "vibration map / Monte Carlo sample of a case",
        "request",
        "sweep request document (JSON)",
    ),
}


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line and exit code 2, no usage dump
        raise SystemExit(_refused(message))


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="bha", description="Drillstring BHA vibration model")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for command, (words, document, document_help) in ANALYSES.items():
        analysis = sub.add_parser(command, help=words)
        analysis.add_argument(document, type=Path, help=document_help)
        analysis.add_argument("-o", "--output", type=Path, help="write the result here, not stdout")
        analysis.add_argument(*UNITS_FLAG, **UNITS_OPTION)
    sub.choices["simulate"].add_argument(
        "--series", type=Path, help="write the time histories here (JSON)"
    )
    report = sub.add_parser("report", help="design report of a simulate or optimize result")
    report.add_argument("result", type=Path, help="result document (JSON) of simulate/optimize")
    report.add_argument(
        "-o", "--output", type=Path, required=True, help="report file: .html or .pdf"
    )
    report.add_argument(
        "--units",
        choices=("si", "field"),
        help="the tables' units: si, or field (the field unit first, SI after it); default: "
        "the result's own",
    )
    imp = sub.add_parser("import", help="a case from a WITSML tubular (2.0 or 1.4.1.1)")
    imp.add_argument("tubular", type=Path, help="WITSML Tubular document (XML)")
    imp.add_argument("-o", "--output", type=Path, help="write the case here, not stdout")
    imp.add_argument(
        "--well",
        type=Path,
        help="JSON with the wellbore and operation (and simulation, resonance, name, and "
        "vard_tool / shock_sub settings) the tubular does not carry",
    )
    exp = sub.add_parser("export", help="a case's string as a WITSML 2.0 tubular")
    exp.add_argument("case", type=Path, help="case document (JSON)")
    exp.add_argument("-o", "--output", type=Path, required=True, help="tubular file (XML)")
    serve = sub.add_parser("serve", help="run the HTTP service (uvicorn)")
    serve.add_argument("--host", default="127.0.0.1", help="address to listen on")
    serve.add_argument(
        "--allow-anonymous",
        action="store_true",
        help="listen beyond loopback without tokens (env BHA_ALLOW_ANONYMOUS; anyone who "
        "reaches it may use it)",
    )
    serve.add_argument("--port", type=int, default=8000, help="TCP port to listen on")
    serve.add_argument(
        "--workers", type=_count, default=None, help="job worker processes (env BHA_WORKERS)"
    )
    return parser


def _refused(message: object) -> int:
    """The exit code of bad input, ``message`` saying why on one line of stderr."""
    sys.stderr.write(f"bha: {message}\n")
    return EXIT_INPUT


def _count(text: str) -> int:
    if not text.isdigit():
        raise argparse.ArgumentTypeError(f"must be a whole number of 0 or more (got {text!r})")
    return int(text)


def _write(document: dict, path: Path | None, units: str | None = "si") -> None:
    from documents.results.units import in_units

    document = in_units(document, units or "si")
    text = json.dumps(document, indent=2, allow_nan=False)
    if path is None:
        sys.stdout.write(text + "\n")
    else:
        path.write_text(text + "\n")


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    if args.command == "serve":
        return _serve(args)
    if args.command == "report":
        return _report(args)
    if args.command in ("import", "export"):
        return _interchange(args)
    from model.compile_options import CompileSettingError, options_from_environ

    try:
        compile_options = options_from_environ()  # the CLI's: BHA_COMPILE, BHA_CACHE_DIR
    except CompileSettingError as exc:
        return _refused(exc)
    from model.analysis import run_modes, run_simulation  # heavy imports after parsing
    from model.build import compile_models

    compile_models(compile_options)

    if args.command == "optimize":
        return _optimize(args)
    if args.command == "sweep":
        return _sweep(args)
    try:
        case = load_case(args.case)
        if args.command == "modes":
            _write(run_modes(case).to_dict(), args.output, args.units)
            return 0
        result, series = run_simulation(case, with_series=args.series is not None)
    except CaseError as exc:
        return _refused(exc)
    except OSError as exc:
        return _refused(f"cannot write output: {exc}")
    _write(result.to_dict(), args.output, args.units)
    if series is not None:
        _write(series, args.series)
    return 0 if result.success else 1


def _executor():
    """Where the CLI's optimize and sweep simulations run: the Dask scheduler of
    BHA_DASK_SCHEDULER in its environment, else a pool of all cores (sweeps/executors.py)."""
    from model.build import worker_initializer
    from sweeps.executors import executor_for

    return executor_for(os.environ.get("BHA_DASK_SCHEDULER", ""), worker_initializer())


def _optimize(args) -> int:
    from tqdm import tqdm

    from documents.requests.optimize import OptimizeRequest
    from optimizer.solve import optimize

    try:
        request = load_document(args.request, OptimizeRequest)
    except CaseError as exc:
        return _refused(exc)
    budget = request.options.max_evaluations
    with tqdm(desc="screening", total=budget, unit="sim", file=sys.stderr) as bar:

        def progress(p: dict) -> None:
            best = p["best_severity_n"]
            bar.set_description(f"{p['phase']}, round {p['round']}")
            bar.set_postfix_str("best -" if best is None else f"best {best:.0f} N")
            bar.update(p["evaluations"] - bar.n)

        try:
            result = optimize(request, progress, _executor())
        except CaseError as exc:
            return _refused(exc)
    _write(result.to_dict(), args.output, args.units or request.units)
    return 0 if result.status in ("optimal", "converged", "infeasible", "max_evaluations") else 1


def _sweep(args) -> int:
    from tqdm import tqdm

    from documents.requests.sweep import SweepRequest
    from sweeps.run import run_sweep

    try:
        request = load_document(args.request, SweepRequest)
    except CaseError as exc:
        return _refused(exc)
    with tqdm(desc="points", unit="pt", file=sys.stderr) as bar:

        def progress(done: int, total: int) -> None:
            bar.total = total
            bar.update(done - bar.n)

        result = run_sweep(request, _executor(), progress)
    _write(result.to_dict(), args.output, args.units or request.units)
    return 0


def _interchange(args) -> int:
    """`bha import` and `bha export`: WITSML tubulars (service/witsml.py)."""
    from service.witsml import WitsmlError, export_tubular, import_tubular

    try:
        if args.command == "export":
            args.output.write_bytes(export_tubular(load_case(args.case)))
            return 0
        well = None
        if args.well is not None:
            well = decode_json(args.well.read_bytes(), f"{args.well}: ")
            if not isinstance(well, dict):
                raise CaseError(f"{args.well}: a well document is a JSON object")
        case, notes = import_tubular(args.tubular.read_bytes(), well)
        _write(case.model_dump(mode="json"), args.output)
    except WitsmlError as exc:
        return _refused(f"{args.tubular}: {exc}")
    except CaseError as exc:
        return _refused(exc)
    except OSError as exc:
        return _refused(f"{exc.filename}: {exc.strerror}")
    for note in notes:
        sys.stderr.write(f"bha import: {note}\n")
    return 0


def _report(args) -> int:
    from documents.quantities import from_field_units
    from reports import ReportError, render_html, render_pdf

    suffix = args.output.suffix.lower()
    if suffix not in (".html", ".pdf"):
        return _refused(f"-o {args.output}: the report file must end in .html or .pdf")
    try:
        result = from_field_units(decode_json(args.result.read_bytes(), f"{args.result}: "))
        units = args.units or result.get("units")
        content = (
            render_pdf(result, None, units)
            if suffix == ".pdf"
            else render_html(result, None, units).encode()
        )
        args.output.write_bytes(content)
    except (CaseError, ReportError) as exc:
        return _refused(exc)
    except OSError as exc:
        return _refused(f"{exc.filename or args.result}: {exc.strerror}")
    return 0


def _serve(args) -> int:
    import uvicorn

    from service.auth import loopback_name
    from service.settings import SettingsError, load_settings

    options: dict[str, object] = {}  # the command line's, over the environment's
    if args.workers is not None:
        options["workers"] = args.workers
    if args.allow_anonymous:
        options["allow_anonymous"] = True
    try:
        settings = load_settings(**options)  # a bad BHA_* variable: one line, before uvicorn
    except SettingsError as exc:
        return _refused(exc)
    if not (settings.tokens() or settings.allow_anonymous or loopback_name(args.host)):
        return _refused(
            f"--host {args.host}: without BHA_API_TOKENS the service listens on loopback "
            "only; set tokens, or pass --allow-anonymous"
        )
    from service.app import create_app
    from service.protocol import JsonErrorsProtocol

    uvicorn.run(
        create_app(settings),
        host=args.host,
        port=args.port,
        http=JsonErrorsProtocol,  # uvicorn's own 400 and 503 in the service's error shape
        limit_concurrency=settings.max_connections,
        timeout_keep_alive=settings.keep_alive_timeout_s,
        h11_max_incomplete_event_size=settings.max_header_bytes,
        timeout_graceful_shutdown=settings.shutdown_timeout_s,
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
