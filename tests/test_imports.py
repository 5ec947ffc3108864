"""The import graph of `hlslc`: one direction, stage by stage, and no cycles.

Every module under hlslc/ is read with `ast` (nothing is imported); each `import` is resolved
to the module it names, whether it sits at module level or inside a function.  Imports under
`if TYPE_CHECKING:` never run and are left out.  The rules are stated per package, so a module
added to an existing package is held to them without being named here:

* LAYERS ranks the packages (lowest first).  A module may import its own package and packages
  of strictly lower layers, never a peer of its own layer nor anything above.  The order is the
  pipeline's -- source -> preprocess -> front -> passes -> back -> run -> commands -> cli --
  with the IR and the layout table over its types underneath the stages that produce and
  consume them (the front end builds IR, so it must be able to import it), and the packages
  that use the whole pipeline (scene, bench, conform) between the runtimes and the commands.
* The shading library (`hlslc.reference`, the checkout's reference/ folder) imports nothing of
  hlslc but itself, and nothing imports it by its folder's name (`reference`), which an
  installed hlslc does not have.
* Module-level imports (those that run when a module is imported) form no cycle, inside a
  package as well as between packages.
* Nothing imports `hlslc.cli` but the `python -m` entry points (`__main__` modules).
* Only the front end imports Lark; backends and runtimes import neither the front end, the
  preprocessor nor the compiler driver: they take an IR module.

A new top-level package or module fails `test_every_module_has_a_layer` until it is placed in
LAYERS.  The checks are run on small synthetic packages first, to show they can fail.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
ROOT = REPO / "hlslc"
# The shading library ships as `hlslc.reference` from the checkout's reference/ folder
# (setup.py, and hlslc/__init__.py for a checkout): its oracles must stay independent of the
# code they judge, so it imports nothing of hlslc but itself.
PACKAGES = {"hlslc": ROOT, "hlslc.reference": REPO / "reference"}
INDEPENDENT = ("hlslc.reference",)
# Top-level folders of the checkout that an installed hlslc does not have under these names.
WRONG_NAMES = ("reference", "conformance")

ENTRY = "__main__"

# Lowest layer first; packages in one tuple are peers that must not import each other.
LAYERS: tuple[tuple[str, ...], ...] = (
    ("hlslc.reference",),  # see INDEPENDENT
    ("hlslc", "hlslc.record"),  # the package root (__version__) and the record base class
    ("hlslc.source",),
    ("hlslc.diagnostics",),
    ("hlslc.preprocess", "hlslc.ir"),  # the text stage, and the IR every later stage speaks
    ("hlslc.values",),
    # The TOML key locator and reading helpers of scene files, shared with the sampler files of
    # hlslc.texture (it imports only hlslc.source and hlslc.diagnostics).
    ("hlslc.scene.locate",),
    ("hlslc.layout",),
    # Textures and samplers: the sampling reference and its GL objects (which pack structured
    # buffers with the layout table), used by the runtimes; never the front end.
    ("hlslc.texture",),
    ("hlslc.front",),
    ("hlslc.passes",),
    ("hlslc.back",),
    ("hlslc.compiler",),
    # What every command module shares (UsageError, options_from_args, write_output): low, so
    # that the packages keeping their own command module (scene, conform) may use it.
    ("hlslc.commands.common",),
    ("hlslc.run",),
    ("hlslc.scene",),
    ("hlslc.bench",),  # measures scenes too
    ("hlslc.conform",),  # draws its reports with the figures' helpers
    ("hlslc.commands",),
    ("hlslc.cli",),
    (ENTRY,),  # every `__main__` module, in whatever package: `python -m ...`
)

# package -> packages (or external top-level modules) it must not import, whatever the layers
# would allow.
FORBIDDEN = {
    "hlslc.back": ("lark", "hlslc.front", "hlslc.preprocess", "hlslc.compiler"),
    "hlslc.run": ("lark", "hlslc.front", "hlslc.preprocess", "hlslc.compiler"),
}
LARK_USERS = ("hlslc.front",)  # the only package that may import lark


# --- reading the imports ----------------------------------------------------------------------


def module_name(path: Path, folder: Path, package: str) -> str:
    parts = [package, *path.relative_to(folder).with_suffix("").parts]
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _is_type_checking(test: ast.expr) -> bool:
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _imports(body: list[ast.stmt], at_import_time: bool, out: list[tuple[ast.stmt, bool]]):
    """Every import statement under `body`, with whether it runs when the module is imported
    (not inside a function).  Class bodies run at import time; TYPE_CHECKING blocks never."""
    for node in body:
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            out.append((node, at_import_time))
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            _imports(node.body, False, out)
        elif isinstance(node, ast.If) and _is_type_checking(node.test):
            _imports(node.orelse, at_import_time, out)
        else:
            for field in ("body", "orelse", "finalbody", "handlers", "cases"):
                children = getattr(node, field, None)
                if isinstance(children, list):
                    _imports([c for c in children if isinstance(c, ast.AST)],
                             at_import_time, out)
    return out


def _target(node: ast.stmt, importer: str, is_package: bool, known: set[str]) -> list[str]:
    """The modules an import statement loads (a `from X import name` loads X.name when that
    is a module, else X)."""
    if isinstance(node, ast.Import):
        return [alias.name for alias in node.names]
    assert isinstance(node, ast.ImportFrom)
    if node.level:
        base = importer.split(".")
        base = base if is_package else base[:-1]
        base = base[: len(base) - (node.level - 1)]
        mod = ".".join(base + ([node.module] if node.module else []))
    else:
        mod = node.module or ""
    out = []
    for alias in node.names:
        sub = f"{mod}.{alias.name}"
        out.append(sub if sub in known else mod)
    return out


def read_graph(packages: dict[str, Path]) -> dict[str, list[tuple[str, bool, int]]]:
    """module -> [(imported module, runs at import time, line)] for every module of
    `packages` (package name -> its folder).  Kept: imports of those packages, of lark, and of
    the checkout's top-level folders by their own names (WRONG_NAMES)."""
    files = sorted((p, folder, pkg) for pkg, folder in packages.items()
                   for p in folder.rglob("*.py"))
    known = {module_name(*f) for f in files}
    tops = {pkg.split(".")[0] for pkg in packages} | {"lark", *WRONG_NAMES}
    graph: dict[str, list[tuple[str, bool, int]]] = {}
    for path, folder, pkg in files:
        name = module_name(path, folder, pkg)
        tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
        edges = []
        for node, eager in _imports(tree.body, True, []):
            for target in _target(node, name, path.name == "__init__.py", known):
                if target.split(".")[0] in tops:
                    edges.append((target, eager, node.lineno))
        graph[name] = edges
    return graph


# --- the rules --------------------------------------------------------------------------------


def package_of(module: str, layers=LAYERS) -> str | None:
    """The longest entry of `layers` that `module` is or is inside of (ENTRY for a
    `__main__` module)."""
    if module.rsplit(".", 1)[-1] == ENTRY:
        return ENTRY
    best = None
    for layer in layers:
        for pkg in layer:
            inside = module.startswith(pkg + ".") and "." in pkg  # the root holds only itself
            if (module == pkg or inside) and (
                    best is None or len(pkg) > len(best)):
                best = pkg
    return best


def rank(pkg: str, layers=LAYERS) -> int:
    return next(i for i, layer in enumerate(layers) if pkg in layer)


def layer_violations(graph, layers=LAYERS) -> list[str]:
    out = []
    for mod, edges in graph.items():
        src = package_of(mod, layers)
        for target, _, line in edges:
            dst = package_of(target, layers)
            if src is None or dst is None or dst == src:
                continue
            if rank(dst, layers) >= rank(src, layers):
                how = "a peer" if rank(dst, layers) == rank(src, layers) else "a later stage"
                out.append(f"{mod}:{line} imports {target} ({how}: {dst} is not below {src})")
    return sorted(out)


def eager_cycles(graph) -> list[list[str]]:
    """The strongly connected components (Tarjan, iteratively) of the import-time graph that
    are cycles: more than one module, or a module importing itself."""
    succ = {m: sorted({t for t, eager, _ in edges if eager and t in graph})
            for m, edges in graph.items()}
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    cycles = []
    for start in sorted(succ):
        if start in index:
            continue
        work = [(start, iter(succ[start]))]
        index[start] = low[start] = len(index)
        stack.append(start)
        on_stack.add(start)
        while work:
            v, it = work[-1]
            w = next(it, None)
            if w is not None:
                if w not in index:
                    index[w] = low[w] = len(index)
                    stack.append(w)
                    on_stack.add(w)
                    work.append((w, iter(succ[w])))
                elif w in on_stack:
                    low[v] = min(low[v], index[w])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    comp.append(w)
                    if w == v:
                        break
                if len(comp) > 1 or v in succ[v]:
                    cycles.append(sorted(comp))
    return cycles


def importers_of(graph, module: str, allowed=()) -> list[str]:
    return sorted(f"{mod}:{line}" for mod, edges in graph.items() if mod not in allowed
                  for target, _, line in edges
                  if target == module or target.startswith(module + "."))


def forbidden_imports(graph, layers=LAYERS) -> list[str]:
    out = []
    for mod, edges in graph.items():
        src = package_of(mod, layers)
        banned = FORBIDDEN.get(src, ())
        for target, _, line in edges:
            top = target.split(".")[0]
            if top in WRONG_NAMES:
                out.append(f"{mod}:{line} imports {target} (installed, it is hlslc.{target})")
            elif src in INDEPENDENT and package_of(target, layers) != src:
                out.append(f"{mod}:{line} imports {target} ({src} imports only itself)")
            elif top == "lark" and src not in LARK_USERS:
                out.append(f"{mod}:{line} imports {target} (only {LARK_USERS} may use lark)")
            elif any(target == b or target.startswith(b + ".") for b in banned):
                out.append(f"{mod}:{line} imports {target} ({src} must not)")
    return sorted(out)


# --- the checks on synthetic packages (they can fail) -----------------------------------------


def _package(tmp_path: Path, files: dict[str, str]) -> Path:
    root = tmp_path / "hlslc"
    for rel, text in files.items():
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
    return root


def test_checks_find_a_cycle_a_late_import_and_a_peer(tmp_path):
    root = _package(tmp_path, {
        "__init__.py": "",
        "ir/__init__.py": "",
        "ir/a.py": "from hlslc.ir import b\n",
        "ir/b.py": "import hlslc.ir.c\n",
        "ir/c.py": "from hlslc.ir.a import x\nfrom hlslc.back import w\n",
        "ir/d.py": "def f():\n    from hlslc.ir import a\n",  # function-level: no cycle
        "back/__init__.py": "",
        "back/w.py": "from . import v\nfrom hlslc.ir import d\nimport lark\n",
        "back/v.py": ("TYPE_CHECKING = False\nif TYPE_CHECKING:\n    from hlslc.front import p\n"
                      "def g():\n    from hlslc.front.p import q\n"),
        "front/__init__.py": "",
        "front/p.py": "",
        "preprocess/__init__.py": "from hlslc.ir import a\n",
        "namer.py": "",  # a new top-level module: it has no layer until LAYERS gives it one
        "../reference/oracles.py": "import numpy\nfrom hlslc.ir import a\nfrom . import o\n",
        "../reference/o.py": "from reference import oracles\n",
    })
    graph = read_graph({"hlslc": root, "hlslc.reference": tmp_path / "reference"})
    assert [m for m in graph if package_of(m) is None] == ["hlslc.namer"]
    assert graph["hlslc.back.w"][0][0] == "hlslc.back.v"  # relative import resolved
    assert eager_cycles(graph) == [["hlslc.ir.a", "hlslc.ir.b", "hlslc.ir.c"]]
    assert layer_violations(graph) == [
        "hlslc.ir.c:2 imports hlslc.back.w (a later stage: hlslc.back is not below hlslc.ir)",
        "hlslc.preprocess:1 imports hlslc.ir.a (a peer: hlslc.ir is not below hlslc.preprocess)",
        "hlslc.reference.oracles:2 imports hlslc.ir.a (a later stage: hlslc.ir is not below "
        "hlslc.reference)",
    ]
    assert forbidden_imports(graph) == [
        "hlslc.back.v:5 imports hlslc.front.p (hlslc.back must not)",
        "hlslc.back.w:3 imports lark (only ('hlslc.front',) may use lark)",
        "hlslc.reference.o:1 imports reference (installed, it is hlslc.reference)",
        "hlslc.reference.oracles:2 imports hlslc.ir.a (hlslc.reference imports only itself)",
    ]
    assert importers_of(graph, "hlslc.ir.a", allowed=("hlslc.reference.oracles",)) == [
        "hlslc.ir.c:1", "hlslc.ir.d:2", "hlslc.preprocess:1"]


# --- the checks on hlslc ----------------------------------------------------------------------


@pytest.fixture(scope="module")
def graph():
    return read_graph(PACKAGES)


def test_every_module_has_a_layer(graph):
    assert len(graph) > 50
    assert [m for m in graph if package_of(m) is None] == []


def test_no_import_time_cycles(graph):
    assert eager_cycles(graph) == []


def test_imports_follow_the_stage_order(graph):
    assert layer_violations(graph) == []


def test_nothing_imports_the_cli(graph):
    entries = [m for m in graph if package_of(m) == ENTRY]
    assert "hlslc.__main__" in entries
    assert importers_of(graph, "hlslc.cli", allowed=entries) == []


def test_backends_and_runtimes_take_ir_not_source(graph):
    assert forbidden_imports(graph) == []


def test_every_command_is_a_cmd_function(graph):
    """The core commands live in hlslc.commands; a package with a command of its own (conform,
    scene) may keep that module beside its code, using hlslc.commands.common."""
    from hlslc import cli

    assert list(cli.COMMANDS) == list(cli._SUBCOMMANDS)
    for name in ("compile", "layout", "eval", "bench"):
        assert cli.COMMANDS[name].startswith("hlslc.commands."), name
    for spec in cli.COMMANDS.values():
        mod, _, fn = spec.partition(":")
        assert mod in graph and fn.startswith("cmd_"), spec
        assert rank(package_of(mod)) > rank("hlslc.run"), spec  # a command, not a stage
