"""The library sources a script really runs: the closure of its imports, read without importing.

The workflow's rules take these files as inputs, so that an edit reruns exactly the jobs
whose scripts import the edited module (directly, inside a function, or through another
module), and a figure preview's source hash covers exactly the code that draws it.  Imports
are read with :mod:`ast`, module level and inside functions alike; importing a module runs
the ``__init__.py`` of every package above it, and a package's ``data/`` files (read at run
time, e.g. the structure-file schema) belong to every module of that package.
"""

from __future__ import annotations

import ast
import functools
import hashlib
from collections.abc import Iterable
from pathlib import Path

__all__ = ["content_hash", "drawing_code", "imported_modules", "source_closure"]

PACKAGE = "nes_repro"


def _module_file(name: str, src: Path) -> Path | None:
    """``src/nes_repro/a/b.py`` or ``src/nes_repro/a/b/__init__.py`` for ``nes_repro.a.b``."""
    base = src.joinpath(*name.split("."))
    for path in (base.with_suffix(".py"), base / "__init__.py"):
        if path.is_file():
            return path
    return None


def _module_name(path: Path, src: Path) -> str | None:
    try:
        rel = path.resolve().relative_to(src.resolve()).with_suffix("")
    except ValueError:
        return None  # a script outside the package
    parts = rel.parts[:-1] if rel.name == "__init__" else rel.parts
    return ".".join(parts)


def imported_modules(path: str | Path, src: str | Path) -> set[str]:
    """The package's modules a file imports, anywhere in it (not transitively).

    Parameters
    ----------
    path : path-like
        A Python file (a library module or a workflow script).
    src : path-like
        The directory holding the ``nes_repro`` package (``src/``).

    Returns
    -------
    set of str
        Dotted module names; ``from nes_repro.a import b`` names ``nes_repro.a.b`` when ``b``
        is a module, else ``nes_repro.a``.
    """
    path, src = Path(path).resolve(), Path(src).resolve()
    st = path.stat()
    return set(_imported(path, src, st.st_mtime_ns, st.st_size))


@functools.lru_cache(maxsize=4096)
def _imported(path: Path, src: Path, mtime_ns: int, size: int) -> frozenset[str]:
    # keyed on the file's time stamp and size: the workflow asks for every rule's closure,
    # and a file is read once per edit
    me = _module_name(path, src)
    pkg = me if (me and path.name == "__init__.py") else (me.rsplit(".", 1)[0] if me else "")
    out: set[str] = set()
    for node in _statements(ast.parse(path.read_text(encoding="utf-8"), filename=str(path)).body):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names if a.name.split(".")[0] == PACKAGE}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = pkg.rsplit(".", node.level - 1)[0] if node.level > 1 else pkg
                mod = f"{base}.{node.module}" if node.module else base
            else:
                mod = node.module or ""
            if mod.split(".")[0] != PACKAGE:
                continue
            for alias in node.names:
                sub = f"{mod}.{alias.name}"
                out.add(sub if _module_file(sub, src) is not None else mod)
    return frozenset(out)


def _statements(body: list[ast.stmt]):
    """Every statement, nested ones included (an import is a statement: expressions are not
    walked, which keeps the reading of a file cheap)."""
    for node in body:
        yield node
        for field in ("body", "orelse", "finalbody", "handlers", "cases"):
            inner = getattr(node, field, None)
            if isinstance(inner, list):
                yield from _statements(inner)


def source_closure(paths: Iterable[str | Path], src: str | Path) -> list[str]:
    """Every library file the given files run when imported or executed, sorted.

    Parameters
    ----------
    paths : iterable of path-like
        Scripts or modules to start from (not included in the result unless they are
        library files reached by an import).
    src : path-like
        The directory holding the ``nes_repro`` package.

    Returns
    -------
    list of str
        Paths (as ``src`` joined with the package path) of the imported modules, the
        ``__init__.py`` of every package above them, and the files under those packages'
        ``data/`` directories.
    """
    src = Path(src)
    todo = [Path(p) for p in paths]
    seen_files: set[Path] = set()
    done: set[str] = set()
    while todo:
        for name in imported_modules(todo.pop(), src):
            parts = name.split(".")
            for k in range(1, len(parts) + 1):  # parent packages run their __init__ first
                mod = ".".join(parts[:k])
                if mod in done:
                    continue
                done.add(mod)
                f = _module_file(mod, src)
                if f is None:
                    raise ImportError(f"{mod} is imported but there is no {src.joinpath(*mod.split('.'))}.py")
                seen_files.add(f)
                todo.append(f)
    data = {d for f in seen_files for d in (f.parent / "data").glob("*") if d.is_file()}
    return sorted(str(p) for p in seen_files | data)


def drawing_code(module_file: str | Path) -> list[str]:
    """The code that draws a figure or map module's output: the module and, of the files it
    imports, those of the plotting package ``nes_repro.figures`` (the computations a table
    holds are not drawing code, nor is the package's ``__init__``: the registry of figures,
    which says what each is drawn from, not how, so that adding a figure leaves the others'
    previews as they are).

    Parameters
    ----------
    module_file : path-like
        ``<src>/nes_repro/<subpackage>/<module>.py``.

    Returns
    -------
    list of str
        Paths relative to the ``nes_repro`` package directory (``figures/_style.py``, ...),
        sorted, the module itself included.
    """
    module_file = Path(module_file)
    pkg = module_file.parent.parent  # <src>/nes_repro
    files = {module_file, *map(Path, source_closure([module_file], pkg.parent))}
    rel = {f.relative_to(pkg).as_posix() for f in files}
    own = module_file.relative_to(pkg).as_posix()
    return sorted(r for r in rel if r == own or (r.startswith("figures/") and r != "figures/__init__.py"))


def content_hash(table: str | Path, root: str | Path, files: Iterable[str]) -> str:
    """``"sha256:..."`` of a written table and of ``files`` (paths relative to ``root``).

    Each file enters with its name, so a rename changes the hash; contents only (no times),
    so that a committed tree and a fresh build of it hash alike.
    """
    h = hashlib.sha256(Path(table).read_bytes())
    for f in files:
        h.update(f.encode() + b"\0" + (Path(root) / f).read_bytes())
    return "sha256:" + h.hexdigest()
