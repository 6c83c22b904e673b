"""An AST-based check of a package's structure, used by ``tests/test_layers.py``.

Every ``import`` and ``from ... import`` in every module is read from the source (also the ones
inside functions and under ``if TYPE_CHECKING:``), resolved to the module it names, and checked
against one ordered list of layers:

* every module belongs to a layer (the list covers every subpackage);
* no module imports from a later layer than its own;
* no import cycle between modules (so none between packages either);
* no private name (``_x``; dunders excepted) and no private module imported across modules;
* at most ``max_loose`` modules loose at the top of the package besides ``top_allowed``
  (subpackages are not loose);
* no function longer than ``max_lines`` lines (``def`` to its last line).
"""

from __future__ import annotations

import ast
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path


@dataclass
class Module:
    name: str
    path: Path
    is_package: bool
    #: (imported module, imported names, line)
    imports: list[tuple[str, tuple[str, ...], int]] = field(default_factory=list)
    #: (function name, first line, number of lines)
    functions: list[tuple[str, int, int]] = field(default_factory=list)


def module_name(root: Path, path: Path) -> tuple[str, bool]:
    parts = list(path.relative_to(root.parent).with_suffix("").parts)
    is_package = parts[-1] == "__init__"
    if is_package:
        parts = parts[:-1]
    return ".".join(parts), is_package


def scan(root: Path) -> dict[str, Module]:
    """Every module under the package directory ``root``, with its imports and functions."""
    modules: dict[str, Module] = {}
    for path in sorted(root.rglob("*.py")):
        name, is_package = module_name(root, path)
        mod = Module(name, path, is_package)
        tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
        package = name if is_package else name.rpartition(".")[0]
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                for alias in node.names:
                    mod.imports.append((alias.name, (), node.lineno))
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    base = package.split(".")
                    if node.level > 1:
                        base = base[: len(base) - (node.level - 1)]
                    target = ".".join([*base, *([node.module] if node.module else [])])
                else:
                    target = node.module or ""
                mod.imports.append((target, tuple(a.name for a in node.names), node.lineno))
            elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                end = node.end_lineno or node.lineno
                mod.functions.append((node.name, node.lineno, end - node.lineno + 1))
        modules[name] = mod
    return modules


def layer_of(name: str, layers: Sequence[str]) -> int | None:
    """The index of the most specific layer prefix that ``name`` falls under."""
    best, best_len = None, -1
    for i, layer in enumerate(layers):
        if (name == layer or name.startswith(layer + ".")) and len(layer) > best_len:
            best, best_len = i, len(layer)
    return best


def _private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def _edges(modules: dict[str, Module], top: str) -> Iterable[tuple[Module, str, str, int]]:
    """``(module, target module, imported name or '', line)`` for every import of the package's
    own modules; ``from pkg import sub`` counts as an import of the submodule ``pkg.sub``."""
    for mod in modules.values():
        for target, names, line in mod.imports:
            if target != top and not target.startswith(top + "."):
                continue
            if not names:
                yield mod, target, "", line
            for n in names:
                sub = f"{target}.{n}"
                yield mod, (sub if sub in modules else target), ("" if sub in modules else n), line


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan, iterative)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    on_stack: set[str] = set()
    stack: list[str] = []
    out: list[list[str]] = []
    counter = 0
    for start in sorted(graph):
        if start in index:
            continue
        work = [(start, iter(sorted(graph[start])))]
        index[start] = low[start] = counter
        counter += 1
        stack.append(start)
        on_stack.add(start)
        while work:
            v, it = work[-1]
            advanced = False
            for w in it:
                if w not in index:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    on_stack.add(w)
                    work.append((w, iter(sorted(graph.get(w, ())))))
                    advanced = True
                    break
                if w in on_stack:
                    low[v] = min(low[v], index[w])
            if advanced:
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
                if len(comp) > 1:
                    out.append(sorted(comp))
    return out


def violations(
    root: Path,
    layers: Sequence[str],
    *,
    top_allowed: Sequence[str] = ("__init__", "__main__", "errors"),
    max_loose: int = 3,
    max_lines: int = 100,
    root_names: Sequence[str] = ("__version__",),
) -> list[str]:
    """Everything in the package at ``root`` that breaks the rules of the module docstring.

    ``layers`` are module prefixes, bottom first; the package itself (its ``__init__`` and
    ``__main__``) sits above them all, and importing ``root_names`` from it is allowed anywhere.
    """
    top = root.name
    modules = scan(root)
    out: list[str] = []
    where = {name: f"{m.path.relative_to(root.parent)}" for name, m in modules.items()}
    top_layer = len(layers)

    def level(name: str) -> int | None:
        if name in (top, f"{top}.__main__"):
            return top_layer
        return layer_of(name, layers)

    for name in sorted(modules):
        if level(name) is None:
            out.append(f"{where[name]}: module {name} belongs to no layer")
    loose = [
        m.path.stem
        for m in modules.values()
        if m.path.parent == root and m.path.stem not in top_allowed
    ]
    if len(loose) > max_loose:
        out.append(f"{len(loose)} modules loose at the top of {top}/: {sorted(loose)}")
    graph: dict[str, set[str]] = {name: set() for name in modules}
    for mod, target, imported, line in _edges(modules, top):
        here = f"{where[mod.name]}:{line}"
        src, dst = level(mod.name), level(target)
        if target == top and imported in root_names:
            continue
        if target not in modules:
            out.append(f"{here}: imports {target}, which does not exist")
            continue
        graph[mod.name].add(target)
        # a package's __init__ is its public face: it may re-export its whole subtree
        own_subtree = mod.is_package and target.startswith(mod.name + ".")
        if src is not None and dst is not None and dst > src and not own_subtree:
            out.append(
                f"{here}: {mod.name} ({layers[src] if src < top_layer else top}) "
                f"imports upwards from {target}"
            )
        if target != mod.name and imported and _private(imported):
            out.append(f"{here}: imports the private name {imported} from {target}")
        # a private module is for the modules of its own package only
        private = [i for i, p in enumerate(target.split(".")) if _private(p)]
        if private:
            owner = ".".join(target.split(".")[: private[0]])
            if mod.name.rpartition(".")[0] != owner:
                out.append(f"{here}: imports the private module {target}")
    for comp in _cycles(graph):
        out.append("import cycle: " + " -> ".join(comp))
    for mod in modules.values():
        for fname, line, n in mod.functions:
            if n > max_lines:
                out.append(f"{where[mod.name]}:{line}: {fname} has {n} lines (> {max_lines})")
    return out
