"""The ``spinlab`` command line: serve the dashboard, migrate the database."""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence


def _serve(args: argparse.Namespace) -> int:
    import uvicorn

    from spinlab.api.app import create_app
    from spinlab.settings import get_settings

    settings = get_settings()
    print(f"Spinlab dashboard: http://{args.host}:{args.port}/  (API docs: /docs)", flush=True)
    print(f"Database: {settings.database_url}", flush=True)
    uvicorn.run(create_app(settings), host=args.host, port=args.port, log_level="info")
    return 0


def _db_upgrade(_args: argparse.Namespace) -> int:
    from spinlab.settings import get_settings
    from spinlab.storage.database import make_engine, migrate

    engine = make_engine(get_settings().database_url)
    migrate(engine)
    engine.dispose()
    print("database is at the latest revision")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="spinlab", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    serve = sub.add_parser("serve", help="serve the dashboard and the API")
    serve.add_argument("--host", default=os.environ.get("HOST", "127.0.0.1"))
    serve.add_argument("--port", type=int, default=int(os.environ.get("PORT", "8000")))
    serve.set_defaults(func=_serve)

    db = sub.add_parser("db", help="database maintenance")
    db_sub = db.add_subparsers(dest="db_command", required=True)
    upgrade = db_sub.add_parser("upgrade", help="create or migrate the schema")
    upgrade.set_defaults(func=_db_upgrade)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    # Requests already run in parallel threads; a multithreaded BLAS inside each one only
    # oversubscribes the cores (a 100,000-element dot product took 5-10 ms instead of 15 µs).
    # Set before numpy is first imported, which the subcommands do lazily.
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    args = build_parser().parse_args(argv)
    result: int = args.func(args)
    return result


if __name__ == "__main__":
    sys.exit(main())
