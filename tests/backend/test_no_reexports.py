"""No use case re-exports another module's names: a caller imports a name from the module that
defines it.

A module of ``spinlab.services`` re-exports a name when it imports it and another module of
spinlab takes it from there (``from spinlab.services.x import name`` or ``x.name``), or when its
``__all__`` lists it. The packages' ``__init__.py`` hold a docstring only.
"""

from __future__ import annotations

import ast
from pathlib import Path

import spinlab

ROOT = Path(spinlab.__file__).parent
SERVICES = ROOT / "services"


def _dotted(path: Path) -> str:
    parts = list(path.relative_to(ROOT.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imported(tree: ast.Module) -> set[str]:
    """Names a module binds by importing them and does not define itself."""
    imported: set[str] = set()
    defined: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module != "__future__":
            imported.update(a.asname or a.name for a in node.names)
        elif isinstance(node, ast.Import):
            imported.update((a.asname or a.name).split(".")[0] for a in node.names)
        elif isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
            defined.add(node.name)
        elif isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
            defined.add(node.id)
    return imported - defined


IMPORTED = {_dotted(p): _imported(ast.parse(p.read_text("utf-8"))) for p in SERVICES.rglob("*.py")}


def _all_names(tree: ast.Module) -> list[str]:
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(
            isinstance(t, ast.Name) and t.id == "__all__" for t in node.targets
        ):
            return [e.value for e in getattr(node.value, "elts", []) if isinstance(e, ast.Constant)]
    return []


def _reexports(path: Path) -> list[str]:
    tree = ast.parse(path.read_text("utf-8"))
    found = []
    modules: dict[str, str] = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("spinlab.services"):
            for a in node.names:
                full = f"{node.module}.{a.name}"
                if full in IMPORTED:
                    modules[a.asname or a.name] = full
                elif a.name in IMPORTED.get(node.module or "", set()):
                    found.append(f"line {node.lineno}: {a.name} from {node.module}")
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.Attribute)
            and isinstance(node.value, ast.Name)
            and node.value.id in modules
            and node.attr in IMPORTED[modules[node.value.id]]
        ):
            found.append(f"line {node.lineno}: {node.value.id}.{node.attr}")
    return found


def test_no_module_takes_a_name_from_a_module_that_imported_it() -> None:
    found = {
        str(p.relative_to(ROOT)): v for p in sorted(ROOT.rglob("*.py")) if (v := _reexports(p))
    }
    assert not found, f"names taken from a module that only imports them: {found}"


def test_no_services_module_lists_an_imported_name_in_all() -> None:
    found = {
        str(p.relative_to(ROOT)): [n for n in _all_names(t) if n in IMPORTED[_dotted(p)]]
        for p in sorted(SERVICES.rglob("*.py"))
        if (t := ast.parse(p.read_text("utf-8")))
    }
    assert not any(found.values()), f"__all__ lists imported names: {found}"


def test_the_packages_init_modules_hold_a_docstring_only() -> None:
    for path in sorted(SERVICES.rglob("__init__.py")):
        body = ast.parse(path.read_text("utf-8")).body
        code = [
            n for n in body if not (isinstance(n, ast.Expr) and isinstance(n.value, ast.Constant))
        ]
        assert not code, f"{path.relative_to(ROOT)} holds code, not only a docstring"
