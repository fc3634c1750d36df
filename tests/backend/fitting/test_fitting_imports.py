"""spinlab.fitting is pure numerics: no web, storage or job-layer imports (house rule)."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

import spinlab.fitting

FORBIDDEN = (
    "fastapi",
    "pydantic",
    "sqlalchemy",
    "starlette",
    "spinlab.api",
    "spinlab.storage",
    "spinlab.jobs",
    "spinlab.services",
)
MODULES = sorted(Path(spinlab.fitting.__file__).parent.glob("*.py"))


def _imported(path: Path) -> set[str]:
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module is not None:
            names.add(node.module)
    return names


@pytest.mark.parametrize("path", MODULES, ids=lambda p: p.name)
def test_fitting_module_imports_no_web_or_storage_layer(path: Path) -> None:
    bad = {
        name
        for name in _imported(path)
        if any(name == f or name.startswith(f + ".") for f in FORBIDDEN)
    }
    assert not bad, f"{path.name} imports {sorted(bad)}"


def test_fitting_package_has_its_modules() -> None:
    assert {p.name for p in MODULES} >= {"spin_decay.py", "decay_profile.py", "tau_summary.py"}
