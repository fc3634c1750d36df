"""``spinlab fit LOG``: fit a measurement log and print the fit table, locally or on a server.

Locally (the default) the log is read and fitted in this process with the same code the server
runs; with ``--server URL`` it is uploaded and fitted there (token from ``SPINLAB_TOKEN``), and
the fit is stored with the dataset. Errors in the log are reported as the API reports them,
with the line and column, and the exit status is 1.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from pathlib import Path
from typing import Any, TextIO

#: Exit status of a log or an option the fit rejects (argparse's own errors exit 2).
EXIT_REJECTED = 1


def add_parser(sub: Any) -> None:
    fit = sub.add_parser(
        "fit",
        help="fit a measurement log (CSV or JSON) and print τ per interval",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    fit.add_argument("log", type=Path, help="the ω₁ log, CSV or JSON (the upload formats)")
    fit.add_argument("--sigma", type=float, help="measurement sigma, deg/s: a weighted fit")
    fit.add_argument("--lambda", dest="lam", type=float, help="λ = A/C (default 0.056)")
    fit.add_argument("--omega0", type=float, help="orbital rate ω₀, deg/s (default 0.067)")
    fit.add_argument("--threshold", type=float, help="re-spin threshold, deg/s")
    fit.add_argument(
        "--exclude",
        action="append",
        default=[],
        metavar="LABEL:INDEX",
        help="leave out point INDEX (0-based) of interval LABEL; repeatable",
    )
    fit.add_argument(
        "--json",
        nargs="?",
        const="-",
        metavar="FILE",
        help="write the fit as JSON to FILE (alone: print it instead of the table)",
    )
    fit.add_argument("--report", type=Path, metavar="FILE.html", help="write the HTML report")
    fit.add_argument("--server", metavar="URL", help="fit on this server (SPINLAB_TOKEN)")
    fit.set_defaults(func=run)


def _options(args: argparse.Namespace) -> dict[str, Any]:
    options: dict[str, Any] = {}
    for key, value in (
        ("sigma_deg_s", args.sigma),
        ("lambda", args.lam),
        ("omega0_deg_s", args.omega0),
        ("threshold_deg_s", args.threshold),
    ):
        if value is not None:
            options[key] = value
    points = []
    for text in args.exclude:
        label, sep, index = text.rpartition(":")
        if not sep or not index.isdigit():
            raise ValueError(f"--exclude {text!r}: expected LABEL:INDEX, e.g. 'interval 4:5'")
        points.append({"interval": label, "index": int(index)})
    if points:
        options["excluded_points"] = points
    return options


def _where(problem: dict[str, Any]) -> str:
    """Where the problem is, as the API names it (unless its detail says so already)."""
    if str(problem.get("detail", "")).startswith("line "):
        return ""
    parts = []
    if problem.get("line") is not None:
        parts.append(f"line {problem['line']}")
    if problem.get("column") is not None:
        parts.append(f"column {problem['column']}")
    if problem.get("field") is not None and not parts:
        parts.append(str(problem["field"]))
    return ", ".join(parts)


def _fit_locally(args: argparse.Namespace, options: dict[str, Any]) -> tuple[dict[str, Any], str]:
    from spinlab.ingest import parse_log
    from spinlab.reports.html_report import render
    from spinlab.schemas.fits import FitOptions
    from spinlab.services.spin_decay import fit_reports, fits
    from spinlab.services.spin_decay.fit_series import SeriesInput
    from spinlab.services.spin_decay.report_sources import FitSource

    data = args.log.read_bytes()
    parsed = parse_log(data, filename=args.log.name)
    series = [
        SeriesInput(label=iv.label, t0=iv.t0, t_s=iv.t_s, omega_rad_s=iv.omega_rad_s)
        for iv in parsed.intervals
    ]
    result = fits.compute_fit_json(series, FitOptions.model_validate(options))
    html = ""
    if args.report is not None:
        source = FitSource(
            parsed.name, args.log.name, hashlib.sha256(data).hexdigest(), None, result
        )
        html = render(fit_reports.build_report(source))
    return result, html


def _fit_on_server(args: argparse.Namespace, options: dict[str, Any]) -> tuple[dict[str, Any], str]:
    from spinlab.client import Client

    with Client(args.server) as client:
        dataset = client.upload_dataset(args.log)
        fit = client.create_fit(dataset.id, options)
        html = client.get_fit_report(dataset.id, fit.id) if args.report is not None else ""
    return fit.model_dump(mode="json", by_alias=True), html


def _cell(value: float | None, digits: int = 4) -> str:
    return "—" if value is None else f"{value:.{digits}g}"


def print_table(result: dict[str, Any], out: TextIO) -> None:
    """The fit table: τ with its 95% interval, Ω₀, σ and the re-spin date per interval, then
    the summary across intervals."""
    header = ["interval", "t0", "N", "tau_days", "ci95_days", "omega0_deg_s", "sigma_deg_s",
              "respin"]  # fmt: skip
    rows = [header]
    for iv in result["intervals"]:
        lo, hi = iv["tau_ci95_days"]
        n = str(iv["n_points"])
        if iv.get("n_fitted") is not None and iv["n_fitted"] != iv["n_points"]:
            n = f"{iv['n_fitted']}/{iv['n_points']}"
        respin = iv.get("respin_date")
        rows.append(
            [
                iv["label"],
                (iv.get("t0") or "—")[:10],
                n,
                _cell(iv["tau_days"]),
                f"{'0' if lo is None else _cell(lo)}–{'∞' if hi is None else _cell(hi)}",
                _cell(iv["omega0_deg_s"]),
                _cell(iv["sigma_deg_s"], 3),
                respin[:10] if respin else _cell(iv.get("respin_after_days")) + " d",
            ]
        )
    widths = [max(len(row[k]) for row in rows) for k in range(len(header))]
    for row in rows:
        out.write("  ".join(cell.ljust(w) for cell, w in zip(row, widths, strict=True)).rstrip())
        out.write("\n")
    s = result["summary"]
    out.write(
        f"\n{s['n_intervals']} interval(s): mean tau {_cell(s['tau_mean_days'])} d, "
        f"sample std {_cell(s['tau_std_days'])} d, weighted mean "
        f"{_cell(s['tau_weighted_days'])} ± {_cell(s['tau_weighted_stderr_days'], 2)} d"
    )
    if s.get("chi2") is not None:
        out.write(f"; chi2 of one common tau {_cell(s['chi2'])} on {s['dof']} dof, "
                  f"p = {_cell(s['p_value'], 3)}")  # fmt: skip
    out.write("\n")
    for iv in result["intervals"]:
        for warning in iv["warnings"]:
            out.write(f"warning: interval {iv['label']}: {warning}\n")
    for warning in s["warnings"]:
        out.write(f"warning: {warning}\n")


def run(args: argparse.Namespace) -> int:
    from spinlab.client import ApiError
    from spinlab.errors import SpinlabError

    name = str(args.log)
    try:
        options = _options(args)
        if args.server:
            result, html = _fit_on_server(args, options)
        else:
            if not args.log.is_file():
                raise FileNotFoundError(f"no such file: {name}")
            result, html = _fit_locally(args, options)
    except ApiError as exc:
        where = _where(exc.problem)
        print(f"spinlab fit: {name}: {where + ': ' if where else ''}{exc.detail}", file=sys.stderr)
        return EXIT_REJECTED
    except SpinlabError as exc:
        where = _where({"detail": exc.detail, **exc.extra})
        print(f"spinlab fit: {name}: {where + ': ' if where else ''}{exc.detail}", file=sys.stderr)
        return EXIT_REJECTED
    except (ValueError, OSError) as exc:
        from pydantic import ValidationError

        if isinstance(exc, ValidationError):
            first = exc.errors()[0]
            where = ".".join(str(p) for p in first.get("loc", ()))
            print(f"spinlab fit: {where}: {first.get('msg')}", file=sys.stderr)
        else:
            print(f"spinlab fit: {exc}", file=sys.stderr)
        return EXIT_REJECTED
    if args.json == "-":
        json.dump(result, sys.stdout, ensure_ascii=False, indent=2)
        sys.stdout.write("\n")
    else:
        print_table(result, sys.stdout)
        if args.json:
            Path(args.json).write_text(
                json.dumps(result, ensure_ascii=False, indent=2) + "\n", encoding="utf-8"
            )
    if args.report is not None:
        args.report.write_text(html, encoding="utf-8")
    return 0
