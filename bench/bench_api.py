"""Single requests through a real, idle server: upload + fit, the 64 × 64 map, the overhead.

Starts ``uvicorn`` on a free loopback port with a throw-away SQLite database, then measures
(1) upload of a 100,000-point CSV log plus the fit of its single interval (target < 0.3 s),
(2) ``POST /api/v1/coaxial/design-map?figures=true`` for the paper's 64 × 64 map (target
< 1 s on a quiet machine), (3) a dataset list of one dataset, sequentially: the round trip and
the server's own time from its ``Server-Timing`` header (target < 3 ms), (4) stateless
``POST /api/v1/fits/spin-decay`` requests of one 6-point interval per second, and (5) the same
fit in-process (``spinlab.services.spin_decay.fits.compute_fit``) per second, which shows the HTTP
overhead. Medians of 3 to 300 repetitions. ``--baseline-commit REV`` measures REV's code the
same way in the same run (see ``servers.py``).
"""

from __future__ import annotations

import argparse
import math
import os
import secrets
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import httpx
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import servers
from spinlab.schemas.fits import FitOptions
from spinlab.services.spin_decay.fit_series import SeriesInput
from spinlab.services.spin_decay.fits import compute_fit

SIX_POINTS = {
    "t_days": [0, 2, 4, 6, 8, 10],
    "omega1_deg_s": [0.468, 0.346, 0.295, 0.245, 0.2, 0.142],
}


def _big_csv(n: int) -> bytes:
    rng = np.random.default_rng(1)
    t = np.linspace(0.0, 9.0, n)
    w = 0.45 * np.exp(-t / 8.5) + rng.normal(0.0, 0.005, n)
    rows = "\n".join(f"1,{a:.9f},{b:.6f}" for a, b in zip(t, w, strict=True))
    return ("interval,t_days,omega1_deg_s\n" + rows + "\n").encode()


def _median_s(fn: Callable[[], object], n: int) -> float:
    times = []
    for _ in range(n):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times))


def measure(tree: Path, workdir: Path, *, ingest_only: bool = False) -> dict[str, float]:
    """The figures of one server (this checkout, or a baseline tree)."""
    token = secrets.token_urlsafe(32)
    n = len(list(workdir.glob("*.sqlite3")))
    url = f"sqlite:///{workdir / f'bench-{n}.sqlite3'}"
    out: dict[str, float] = {}
    with servers.server(tree, url, token, workdir) as base:
        headers = {"Authorization": f"Bearer {token}"}
        with httpx.Client(base_url=base, timeout=120, headers=headers) as client:
            data = _big_csv(100_000)
            # Warm-up: the first fit and map load (or compile) the kernels.
            head = data[:5000].rsplit(b"\n", 1)[0]
            warm = client.post("/api/v1/datasets", files={"file": ("w.csv", head, "text/csv")})
            client.post(f"/api/v1/datasets/{warm.json()['id']}/fits", json={}).raise_for_status()

            def ingest_and_fit() -> None:
                files = {"file": ("big.csv", data, "text/csv")}
                r = client.post("/api/v1/datasets", files=files)
                r.raise_for_status()
                client.post(f"/api/v1/datasets/{r.json()['id']}/fits", json={}).raise_for_status()

            out["ingest_fit_s"] = _median_s(ingest_and_fit, 3)
            if ingest_only:
                return out

            def design_map() -> None:
                r = client.post("/api/v1/coaxial/design-map?figures=true", json={})
                r.raise_for_status()
                out["map_bytes"] = len(r.content)

            design_map()
            out["map_s"] = _median_s(design_map, 5)

            client.post("/api/v1/datasets/examples/salyut7").raise_for_status()
            for d in client.get("/api/v1/datasets").json()["items"][1:]:
                client.delete(f"/api/v1/datasets/{d['id']}")
            listing, server_ms = [], []
            for _ in range(300):
                t0 = time.perf_counter()
                r = client.get("/api/v1/datasets")
                listing.append(time.perf_counter() - t0)
                timing = r.headers.get("server-timing", "")
                if "dur=" in timing:
                    server_ms.append(float(timing.split("dur=", 1)[1]))
            out["list_ms"] = float(np.median(listing)) * 1000.0
            out["list_server_ms"] = float(np.median(server_ms)) if server_ms else math.nan

            body = {"name": "b", "intervals": [{"label": "1", "t0": None, **SIX_POINTS}]}
            n = 300
            t0 = time.perf_counter()
            for _ in range(n):
                client.post("/api/v1/fits/spin-decay", json=body).raise_for_status()
            out["fits_per_s"] = n / (time.perf_counter() - t0)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--baseline-commit", help="also measure this commit in the same run")
    parser.add_argument(
        "--ingest-only", action="store_true", help="measure the upload + fit only (1)"
    )
    args = parser.parse_args()
    results = []
    with (
        tempfile.TemporaryDirectory() as tmp,
        servers.source_tree(None) as current,
        servers.source_tree(args.baseline_commit) as baseline,
    ):
        trees = [(current, f"this checkout ({servers.describe(current)})")]
        if args.baseline_commit:
            trees.append((baseline, f"baseline {args.baseline_commit}"))
        for tree, label in trees:
            load = os.getloadavg()[0]
            results.append((label, measure(tree, Path(tmp), ingest_only=args.ingest_only), load))
    rows = [
        ("upload + fit, 100,000 points (s)", "ingest_fit_s", "{:.3f}"),
        ("64 x 64 design map with figures (s)", "map_s", "{:.3f}"),
        ("  its answer (MB)", "map_bytes", "{:.2f}"),
        ("idle dataset list, round trip (ms)", "list_ms", "{:.2f}"),
        ("idle dataset list, server time (ms)", "list_server_ms", "{:.2f}"),
        ("6-point stateless fits per second", "fits_per_s", "{:.0f}"),
    ]
    print(f"{'':40}" + "".join(f"{label[:28]:>30}" for label, _, _ in results))
    for name, key, fmt in rows:
        if key not in results[0][1]:
            continue
        cells = []
        for _, r, _ in results:
            value = r[key] / 1e6 if key == "map_bytes" else r[key]
            cells.append(fmt.format(value))
        print(f"{name:40}" + "".join(f"{c:>30}" for c in cells))
    print(f"{'load average at the start':40}" + "".join(f"{x:>30.1f}" for _, _, x in results))
    if args.ingest_only:
        return

    series = [
        SeriesInput(
            "1",
            None,
            np.array(SIX_POINTS["t_days"], float) * 86400.0,
            np.radians(np.array(SIX_POINTS["omega1_deg_s"])),
        )
    ]
    options = FitOptions()
    compute_fit(series, options)
    n = 2000
    t0 = time.perf_counter()
    for _ in range(n):
        compute_fit(series, options)
    local_rate = n / (time.perf_counter() - t0)
    http_rate = results[0][1]["fits_per_s"]
    print(f"6-point fits per second in-process: {local_rate:.0f} /s")
    print(f"ratio in-process / HTTP: {local_rate / http_rate:.1f}")


if __name__ == "__main__":
    main()
