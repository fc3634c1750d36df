"""Write (or check) the OpenAPI schema that the frontend's API types are generated from.

``python -m spinlab.api.openapi_export PATH`` writes it; with ``--check`` it exits non-zero
when PATH differs from the schema the code produces (stale frontend types).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from spinlab.api.app import create_app
from spinlab.settings import Settings


def schema_text() -> str:
    app = create_app(Settings(database_url="sqlite://"))
    return json.dumps(app.openapi(), indent=2, sort_keys=True, ensure_ascii=False) + "\n"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("path", type=Path)
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args()
    text = schema_text()
    if args.check:
        current = args.path.read_text(encoding="utf-8") if args.path.exists() else ""
        if current != text:
            print(
                f"{args.path} is stale: run `make api-types` and commit the result", file=sys.stderr
            )
            return 1
        return 0
    args.path.write_text(text, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
