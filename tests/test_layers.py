"""The layer rule of docs/architecture.md: imports only go downward, and there is no cycle;
no module imports another module's private (underscored) name; and an alarm for outliers of
size: no module over 600 lines, no function body over 120 lines.
Modules are cut by concern, not by these numbers: they only catch what has clearly grown past
one concern (or one screen's worth of logic, for a function).

Every ``import`` / ``from ... import`` of the package (module level and inside functions) is
read with ``ast``; the top-level ``nes_repro/__init__.py`` is the facade (its re-exports are
lazy, by name) and is not checked.  A function body is counted from its first statement
after the docstring to its last line (nested functions count in their parent as well as on
their own); numba-compiled kernels (decorated ``njit``, ``jit``, ``vectorize``, ...) are
exempt.
"""

import ast
from collections import defaultdict
from pathlib import Path

import pytest

from nes_repro._sources import imported_modules

PKG = Path(__file__).resolve().parents[1] / "src" / "nes_repro"
MAX_LINES = 600
MAX_BODY = 120

#: Numba decorators: their kernels are exempt from the body limit (a kernel is one loop nest).
NUMBA_DECORATORS = {"njit", "jit", "vectorize", "guvectorize", "cfunc", "stencil"}


#: rank of each subpackage: a module may import its own subpackage or a lower rank only
#: (products share a rank: they may use each other, without cycles)
RANK = {
    "_root": 0,
    "_atomic": 0,
    "_interrupt": -1,  # below the writers, which ask it before they commit
    "_json": 0,
    "_sources": 0,
    "model": 1,
    "theory": 2,
    "simulate": 3,
    "pipeline": 4,
    "figures": 4,
    "claims": 4,
    "design": 4,
    "cli": 5,
}


def _modules():
    for path in sorted(PKG.rglob("*.py")):
        rel = path.relative_to(PKG.parent).with_suffix("")
        name = ".".join(rel.parts)
        if name.endswith(".__init__"):
            name = name[: -len(".__init__")]
        yield name, path


def _imports(name: str, path: Path) -> set[str]:
    # the same reading of imports as the workflow's rule inputs (nes_repro._sources)
    return imported_modules(path, PKG.parent)


def _layer(module: str) -> str | None:
    parts = module.split(".")
    # the package root holds only __version__ and the lazy facade: any layer may read it
    return parts[1] if len(parts) > 1 else "_root"


GRAPH = {name: _imports(name, path) for name, path in _modules() if name != "nes_repro"}


def test_every_subpackage_has_a_rank():
    layers = {_layer(m) for m in GRAPH}
    assert layers <= set(RANK), layers - set(RANK)


@pytest.mark.parametrize("module", sorted(GRAPH))
def test_imports_only_go_downward(module):
    me = _layer(module)
    upward = [
        m
        for m in GRAPH[module]
        if _layer(m) is None
        or (_layer(m) != me and RANK[_layer(m)] >= RANK[me] and not (RANK[_layer(m)] == RANK[me] == 4))
    ]
    assert not upward, f"{module} imports {upward} (layer {me!r}, rank {RANK[me]})"


def _find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    colour: dict[str, int] = defaultdict(int)
    stack: list[str] = []

    def visit(u):
        colour[u] = 1
        stack.append(u)
        for v in sorted(graph.get(u, ())):
            if colour[v] == 1:
                return stack[stack.index(v) :] + [v]
            if colour[v] == 0:
                found = visit(v)
                if found:
                    return found
        stack.pop()
        colour[u] = 2
        return None

    for u in sorted(graph):
        if colour[u] == 0:
            found = visit(u)
            if found:
                return found
    return None


def test_no_module_import_cycle():
    graph = {m: {d for d in deps if d in GRAPH} for m, deps in GRAPH.items()}
    assert _find_cycle(graph) is None, _find_cycle(graph)


def test_no_subpackage_cycle():
    graph: dict[str, set[str]] = defaultdict(set)
    for m, deps in GRAPH.items():
        for d in deps:
            if _layer(d) and _layer(d) != _layer(m):
                graph[_layer(m)].add(_layer(d))
    assert _find_cycle(graph) is None, _find_cycle(graph)


def test_cycle_finder_finds_a_cycle():
    assert _find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert _find_cycle({"a": {"b"}, "b": set()}) is None


def _rel(path: Path) -> str:
    return path.relative_to(PKG).as_posix()


@pytest.mark.parametrize("module", sorted(GRAPH))
def test_module_size(module):
    path = dict(_modules())[module]
    n = len(path.read_text().splitlines())
    assert n <= MAX_LINES, f"{_rel(path)}: {n} lines, over {MAX_LINES}: does it hold one concern?"


def _decorator_name(node: ast.expr) -> str:
    if isinstance(node, ast.Call):
        node = node.func
    if isinstance(node, ast.Attribute):
        return node.attr
    return node.id if isinstance(node, ast.Name) else ""


def _body_lengths(source: str) -> dict[str, int]:
    """``{qualified name: body lines}`` of every function not compiled by numba."""
    out: dict[str, int] = {}

    def visit(node: ast.AST, prefix: str) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef)):
                name = prefix + child.name
                body = child.body
                if ast.get_docstring(child, clean=False) is not None:
                    body = body[1:]
                exempt = any(_decorator_name(d) in NUMBA_DECORATORS for d in child.decorator_list)
                if body and not exempt:
                    out[name] = child.end_lineno - body[0].lineno + 1
                visit(child, name + ".")
            elif isinstance(child, ast.ClassDef):
                visit(child, prefix + child.name + ".")
            else:
                visit(child, prefix)

    visit(ast.parse(source), "")
    return out


@pytest.mark.parametrize("module", sorted(GRAPH))
def test_function_size(module):
    path = dict(_modules())[module]
    long = {name: n for name, n in _body_lengths(path.read_text()).items() if n > MAX_BODY}
    assert not long, f"{_rel(path)}: function bodies over {MAX_BODY} lines (docstring excluded): {long}"


def test_body_length_counts_statements_not_docstring_and_skips_kernels():
    src = (
        "import numba\n"
        "def f(x):\n"
        '    """Doc\n\n    more doc.\n    """\n'
        "    y = x\n"
        "    return y\n"
        "class C:\n"
        "    def m(self):\n"
        "        def inner():\n"
        "            return 1\n"
        "        return inner\n"
        "@numba.njit(cache=True)\n"
        "def kernel(x):\n"
        "    return x\n"
    )
    assert _body_lengths(src) == {"f": 2, "C.m": 3, "C.m.inner": 1}
    long_body = "def g():\n" + "    x = 1\n" * (MAX_BODY + 1)
    assert _body_lengths(long_body) == {"g": MAX_BODY + 1}


def test_library_never_imports_snakemake():
    for name, path in _modules():
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                mods = [a.name for a in node.names] if isinstance(node, ast.Import) else [node.module or ""]
                assert not any(m.split(".")[0] == "snakemake" for m in mods), name


# --------------------------------------------------------------------------------------
# No private name crosses a module boundary
# --------------------------------------------------------------------------------------


def _is_private(name: str) -> bool:
    # a dunder (``__version__``) is Python's special name, not a private one
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def _is_module(dotted: str) -> bool:
    base = PKG.parent.joinpath(*dotted.split("."))
    return base.with_suffix(".py").is_file() or (base / "__init__.py").is_file()


def _private_imports(source: str, module: str, is_package: bool = False) -> list[tuple[int, str]]:
    """``(line, "from_module.name")`` of every private name of another module that ``source``
    (the text of ``module``) imports, or reaches as ``alias._name`` through an imported module."""
    package = module if is_package else module.rpartition(".")[0]
    found: list[tuple[int, str]] = []
    aliases: dict[str, str] = {}  # local name -> the package's module it is bound to
    tree = ast.parse(source)
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                if a.name.split(".")[0] == "nes_repro":
                    local = a.asname or a.name.split(".")[0]
                    aliases[local] = a.name if a.asname else local
        elif isinstance(node, ast.ImportFrom):
            if node.level:  # relative: resolved against the importing module's package
                base = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                source_module = f"{base}.{node.module}" if node.module else base
            else:
                source_module = node.module or ""
            if source_module.split(".")[0] != "nes_repro":
                continue
            for a in node.names:
                dotted = f"{source_module}.{a.name}"
                if _is_module(dotted):  # a module imported by name: its names are read below
                    aliases[a.asname or a.name] = dotted
                elif _is_private(a.name) and source_module != module:
                    found.append((node.lineno, dotted))
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.Attribute)
            and isinstance(node.value, ast.Name)
            and node.value.id in aliases
            and _is_private(node.attr)
            and aliases[node.value.id] != module
        ):
            found.append((node.lineno, f"{aliases[node.value.id]}.{node.attr}"))
    return sorted(found)


@pytest.mark.parametrize("module", sorted(dict(_modules())))
def test_no_private_name_is_imported_from_another_module(module):
    """A name another module needs is public (docs/architecture.md, "Import rule"), or the
    two modules are one; this test checks the underscore: no module imports a private name of
    another module, nor reaches one as ``module._name``.

    Allowed: a private *module* (``nes_repro._atomic``, ``nes_repro._sources``,
    ``nes_repro.figures._style``, ``nes_repro.theory._collector``) whose imported names are
    public: its underscore says that the module is not the user's API (the package facade
    does not re-export it), not that its names are the module's own; a public name bound to
    a private alias (``from ._sketch_parts import arc as _arc``), which stays private to the
    importer; a dunder (``__version__``); a module's import of its own names.  tests/ is not
    checked: a test may use the private names of the module it tests.
    """
    path = dict(_modules())[module]
    found = _private_imports(path.read_text(), module, path.name == "__init__.py")
    assert not found, f"{_rel(path)} imports private names of other modules: " + ", ".join(
        f"line {line}: {name}" for line, name in found
    )


def _declared_all(path: Path) -> set[str] | None:
    """The literal names of a module's ``__all__`` (``None`` if it has none)."""
    for node in ast.parse(path.read_text()).body:
        if isinstance(node, ast.Assign) and any(getattr(t, "id", None) == "__all__" for t in node.targets):
            return {e.value for e in node.value.elts if isinstance(e, ast.Constant)}
    return None


@pytest.mark.parametrize("module", sorted(dict(_modules())))
def test_every_name_imported_from_another_module_is_in_its_all(module):
    """The other half of "public": a name another module imports is in that module's
    ``__all__`` (the package root's facade, whose ``__all__`` is built, aside)."""
    modules = dict(_modules())
    path = modules[module]
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    missing = []
    for node in ast.walk(ast.parse(path.read_text())):
        if not isinstance(node, ast.ImportFrom):
            continue
        if node.level:
            base = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
            source = f"{base}.{node.module}" if node.module else base
        else:
            source = node.module or ""
        if source not in modules or source in (module, "nes_repro"):
            continue
        declared = _declared_all(modules[source]) or set()
        for a in node.names:
            if _is_private(a.name) or _is_module(f"{source}.{a.name}") or a.name in declared:
                continue
            missing.append(f"line {node.lineno}: {source}.{a.name}")
    assert not missing, f"{_rel(path)} imports names missing from their module's __all__: " + ", ".join(
        missing
    )


def test_private_import_finder_finds_every_form():
    src = (
        "from nes_repro.model.errors import (\n"
        "    ParameterError,\n"
        "    _hidden,\n"
        ")\n"
        "from nes_repro import __version__\n"
        "from nes_repro._atomic import atomic_write\n"
        "from nes_repro.design import validate\n"
        "import nes_repro.simulate.rhs as rhs\n"
        "from ._style import eq as _eq\n"
        "from ._style import _private\n"
        "from nes_repro.figures.fig01_critical_manifold import _mine\n"
        "def f():\n"
        "    from nes_repro.theory.roots import _inner\n"
        "    return validate._f(rhs._kernel, validate.verdict, rhs.__doc__)\n"
    )
    assert _private_imports(src, "nes_repro.figures.fig01_critical_manifold") == [
        (1, "nes_repro.model.errors._hidden"),
        (10, "nes_repro.figures._style._private"),
        (13, "nes_repro.theory.roots._inner"),
        (14, "nes_repro.design.validate._f"),
        (14, "nes_repro.simulate.rhs._kernel"),
    ]
