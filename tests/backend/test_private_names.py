"""No module of spinlab uses another module's ``_private`` names (house rule).

A leading underscore says "only this module relies on it": a name another module needs is made
public where it lives, or moved to where both can import it. ruff has no rule for this, so the
source is read here: ``from x import _name`` and ``x._name`` (x an imported module) fail.
Dunder names (``__version__``) are public.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

import spinlab

ROOT = Path(spinlab.__file__).parent
MODULES = sorted(ROOT.rglob("*.py"))


def _private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def _is_spinlab_module(dotted: str) -> bool:
    parts = dotted.split(".")
    if parts[0] != "spinlab":
        return False
    base = ROOT.joinpath(*parts[1:])
    return base.with_suffix(".py").is_file() or (base / "__init__.py").is_file()


def _violations(source: str) -> list[str]:
    tree = ast.parse(source)
    modules: set[str] = set()  # local names bound to imported modules
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                modules.add(alias.asname or alias.name.split(".")[0])
        elif isinstance(node, ast.ImportFrom) and node.module is not None and node.level == 0:
            for alias in node.names:
                if _private(alias.name):
                    found.append(f"line {node.lineno}: from {node.module} import {alias.name}")
                elif _is_spinlab_module(f"{node.module}.{alias.name}"):
                    modules.add(alias.asname or alias.name)
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.Attribute)
            and isinstance(node.value, ast.Name)
            and node.value.id in modules
            and _private(node.attr)
        ):
            found.append(f"line {node.lineno}: {node.value.id}.{node.attr}")
    return found


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(ROOT)))
def test_module_uses_no_private_name_of_another(path: Path) -> None:
    found = _violations(path.read_text(encoding="utf-8"))
    assert not found, f"{path.relative_to(ROOT)} uses private names of other modules: {found}"


@pytest.mark.parametrize(
    ("source", "expected"),
    [
        ("from spinlab.services.coaxial_reports import _input_rows\n", 1),
        ("from spinlab.services import coaxial\ncoaxial._finite(1.0)\n", 1),
        ("import numpy as np\nnp._core\n", 1),
        ("from spinlab.services.coaxial_reports import input_rows\n", 0),
        ("import numpy as np\nnp.__version__\n", 0),
        ("class A:\n    def f(self):\n        return self._x\n", 0),
        ("from scipy.integrate._ivp import dop853_coefficients as _coef\n_coef.A\n", 0),
    ],
)
def test_the_rule_tells_private_uses_from_public_ones(source: str, expected: int) -> None:
    assert len(_violations(source)) == expected
