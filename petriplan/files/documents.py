"""One safe reader for YAML and JSON documents (scenarios, plans, clause files).

Every reader of a YAML or JSON file goes through :func:`load_document` (text) or
:func:`read_document` (a file), which refuse hostile input with an :class:`InputError`
(or the subclass the caller names) that gives the file, the line when known, and what is wrong:

* a document larger than :data:`MAX_DOCUMENT_BYTES` (checked before the file is read);
* nesting deeper than :data:`MAX_DEPTH` levels of lists and mappings (YAML aliases count with
  the depth of what they stand for);
* YAML: more than :data:`MAX_ALIASES` aliases (``*name``), or aliases that stand for more than
  :data:`MAX_ALIAS_NODES` nodes in all (a "billion laughs" bomb of 600 bytes would otherwise
  expand to a billion nodes), or an alias inside its own anchor (a recursive document);
* duplicate keys in a mapping (YAML and JSON): the message names both lines (for JSON the lines
  are found when the text is small enough to be located, :data:`LOCATE_JSON_BYTES`);
* JSON: the non-standard literals ``NaN``, ``Infinity`` and ``-Infinity``;
* integers too long for Python to convert (more than 4,300 digits).

YAML documents also come with a :class:`Lines` map from dotted field paths
(``regions.Y1[2]``) to line numbers, so that later checks can name the line of a bad field.
"""

from __future__ import annotations

import json
import os
import re
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, Literal, Protocol

from petriplan.errors import InputError
from petriplan.files.text import read_text

if TYPE_CHECKING:  # yaml is imported only when a YAML document is read
    from yaml.events import AliasEvent, Event
    from yaml.nodes import MappingNode, Node

__all__ = [
    "Lines",
    "load_document",
    "read_document",
    "MAX_DOCUMENT_BYTES",
    "MAX_DEPTH",
    "MAX_ALIASES",
    "MAX_ALIAS_NODES",
    "LOCATE_JSON_BYTES",
]

#: the largest document read (50 MiB): far above any scenario or plan petriplan writes (a
#: 400-robot timed plan is a few MB), far below what would exhaust memory once parsed
MAX_DOCUMENT_BYTES = 50 * 1024 * 1024
#: lists and mappings nested deeper than this are refused (scenarios need 4 levels, plans 5)
MAX_DEPTH = 100
#: YAML aliases (``*name``) in one document
MAX_ALIASES = 1000
#: nodes that all of a YAML document's aliases stand for, together (each alias counts the whole
#: subtree of its anchor); bounds the work of every later pass over the data
MAX_ALIAS_NODES = 100_000
#: JSON documents up to this size are re-read to find the lines of a duplicate key
LOCATE_JSON_BYTES = 2 * 1024 * 1024

Kind = Literal["yaml", "json"]


class Lines:
    """Maps dotted field paths of a YAML document to line numbers (empty for JSON).

    ``get(path)`` falls back to the nearest enclosing field that has a line."""

    def __init__(self, node: Node | None = None) -> None:
        self.lines: dict[str, int] = {}
        #: id of each mapping node -> its dotted path (for messages about duplicate keys)
        self.paths: dict[int, str] = {}
        if node is not None:
            self._walk(node, "")

    def _walk(self, node: Node, path: str) -> None:
        import yaml

        self.lines.setdefault(path, node.start_mark.line + 1)
        if isinstance(node, yaml.MappingNode):
            self.paths.setdefault(id(node), path)
            for k, v in node.value:
                key = str(k.value)
                sub = f"{path}.{key}" if path else key
                self.lines.setdefault(sub, k.start_mark.line + 1)
                self._walk(v, sub)
        elif isinstance(node, yaml.SequenceNode):
            for i, v in enumerate(node.value):
                self._walk(v, f"{path}[{i}]")

    def get(self, path: str) -> int | None:
        while path:
            if path in self.lines:
                return self.lines[path]
            cut = max(path.rfind("."), path.rfind("["))
            if cut <= 0:
                path = ""
                break
            path = path[:cut]
        return self.lines.get(path)


def read_document(
    path: str | os.PathLike[str],
    *,
    kind: Kind | None = None,
    error: type[InputError] = InputError,
) -> tuple[Any, Lines]:
    """Read and parse a YAML or JSON file; the size is checked before the file is read.

    Parameters
    ----------
    path : str or path-like
        The file.
    kind : {"yaml", "json"}, optional
        Default: JSON for a ``.json`` suffix, else YAML.
    error : type of InputError
        The class raised for a bad file (say, :class:`~petriplan.errors.ScenarioError`).

    Returns
    -------
    (data, Lines)
        The parsed document and the line of each field (empty for JSON).

    Raises
    ------
    InputError
        (``error``) for a file that cannot be read or breaks a bound of :func:`load_document`.
    """
    source = str(path)
    try:
        size = os.stat(path).st_size
    except OSError:
        size = 0  # read_text names the problem
    if size > MAX_DOCUMENT_BYTES:
        raise error(_too_big(size), source=source)
    text = read_text(path, error)
    if kind is None:
        kind = "json" if source.lower().endswith(".json") else "yaml"
    return load_document(text, source, kind=kind, error=error)


def load_document(
    text: str, source: str, *, kind: Kind, error: type[InputError] = InputError
) -> tuple[Any, Lines]:
    """Parse ``text`` (YAML or JSON) within the bounds of the module docstring.

    Parameters
    ----------
    text : str
        The document.
    source : str
        What to call it in messages (a file name, ``"<string>"``).
    kind : {"yaml", "json"}
        Its format.
    error : type of InputError
        The class raised for a bad document.

    Returns
    -------
    (data, Lines)
        The parsed document and the line of each field (empty for JSON).

    Raises
    ------
    InputError
        (``error``) naming ``source``, the line when known, and the problem; an unknown
        ``kind`` is an :class:`InputError` too.
    """
    if len(text) > MAX_DOCUMENT_BYTES:
        raise error(_too_big(len(text)), source=source)
    if kind == "json":
        return _load_json(text, source, error), Lines()
    if kind == "yaml":
        return _load_yaml(text, source, error)
    raise InputError(f"unknown document kind {kind!r} (choose yaml or json)", field="kind")


_LONG_INT = "a number has more than 4,300 digits (Python's limit for whole numbers)"


def _too_big(size: int) -> str:
    return (
        f"the document is {size / 2**20:.1f} MiB; petriplan reads documents of at most "
        f"{MAX_DOCUMENT_BYTES // 2**20} MiB"
    )


def _too_deep() -> str:
    return f"lists and mappings nest deeper than {MAX_DEPTH} levels (the limit)"


# --------------------------------------------------------------------------------------------
# YAML


class _Bounds:
    """The limits a YAML loader enforces while it composes and constructs one document: depth,
    aliases (count, recursion, nodes they stand for) and duplicate keys."""

    def __init__(self, source: str, error: type[InputError]) -> None:
        self.source = source
        self.error = error
        self.depth = 0
        self.n_aliases = 0
        self.alias_nodes = 0
        self.open_anchors: set[str] = set()
        self.measured: dict[int, tuple[int, int]] = {}
        #: id of each mapping node -> its dotted path (set once the document is composed)
        self.mapping_paths: dict[int, str] = {}

    def fail(self, message: str, mark: Any) -> InputError:  # mark: a yaml Mark or None
        return self.error(message, source=self.source, line=mark.line + 1 if mark else None)

    def check_alias(self, event: AliasEvent, target: Node | None) -> None:
        """Count the alias ``event`` (standing for ``target``) against the limits."""
        self.n_aliases += 1
        if self.n_aliases > MAX_ALIASES:
            raise self.fail(f"more than {MAX_ALIASES} aliases (*name): the limit", event.start_mark)
        if event.anchor in self.open_anchors:
            raise self.fail(
                f"the alias *{event.anchor} is inside its own anchor &{event.anchor} "
                "(a recursive document)",
                event.start_mark,
            )
        if target is None:
            return
        size, height = self.measure(target)
        self.alias_nodes += size
        if self.alias_nodes > MAX_ALIAS_NODES:
            raise self.fail(
                f"the aliases stand for more than {MAX_ALIAS_NODES:,} nodes in all "
                "(the limit; an alias repeats its anchor's whole content)",
                event.start_mark,
            )
        if self.depth + height > MAX_DEPTH:
            raise self.fail(_too_deep(), event.start_mark)

    def enter(self, event: Event) -> str | None:
        """One level deeper, for the node that ``event`` starts; returns its anchor, if any."""
        self.depth += 1
        if self.depth > MAX_DEPTH:
            raise self.fail(_too_deep(), event.start_mark)
        anchor: str | None = getattr(event, "anchor", None)
        if anchor is not None:
            self.open_anchors.add(anchor)
        return anchor

    def leave(self, anchor: str | None) -> None:
        """Back from the node :meth:`enter` entered."""
        self.depth -= 1
        if anchor is not None:
            self.open_anchors.discard(anchor)

    def measure(self, node: Node) -> tuple[int, int]:
        """(number of nodes, height) of the tree below ``node``, aliases expanded."""
        import yaml

        got = self.measured.get(id(node))
        if got is not None:
            return got
        if isinstance(node, yaml.MappingNode):
            parts = [self.measure(x) for kv in node.value for x in kv]
        elif isinstance(node, yaml.SequenceNode):
            parts = [self.measure(x) for x in node.value]
        else:
            parts = []
        got = (1 + sum(p[0] for p in parts), 1 + max((p[1] for p in parts), default=0))
        self.measured[id(node)] = got
        return got

    def check_duplicate_keys(self, node: MappingNode, construct: Callable[[Node], Any]) -> None:
        """Refuse a key that appears twice in the mapping ``node`` (``construct`` builds a key)."""
        seen: dict[Any, Any] = {}
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue
            key = construct(key_node)
            try:
                first = seen.get(key)
            except TypeError:  # unhashable: PyYAML reports it
                continue
            if first is not None:
                path = self.mapping_paths.get(id(node), "")
                where = f"{path}.{key}" if path else str(key)
                a, b = first.start_mark.line + 1, key_node.start_mark.line + 1
                raise self.error(
                    f"duplicate key '{key}' (lines {a} and {b}): a key may appear only "
                    "once in a mapping",
                    source=self.source,
                    field=where,
                    line=b,
                )
            seen[key] = key_node


class _Loader(Protocol):
    """What :func:`_load_yaml` uses of the loader :func:`_loader_class` makes."""

    bounds: _Bounds

    def get_single_node(self) -> Node | None: ...

    def construct_document(self, node: Node) -> Any: ...

    def dispose(self) -> None: ...


def _loader_class() -> Callable[[str, str, type[InputError]], _Loader]:
    """PyYAML's safe loader with the :class:`_Bounds` (a function: yaml is imported late)."""
    import yaml
    from yaml.events import AliasEvent

    class BoundedLoader(yaml.SafeLoader):
        """PyYAML's safe loader with bounded depth and aliases and no duplicate keys."""

        def __init__(self, text: str, source: str, error: type[InputError]):
            super().__init__(text)
            self.bounds = _Bounds(source, error)

        def compose_node(self, parent: Node | None, index: int) -> Node | None:
            peek: Callable[[], Any] = self.peek_event  # untyped in the yaml stubs
            event = peek()
            if isinstance(event, AliasEvent):
                self.bounds.check_alias(event, self.anchors.get(event.anchor))
                return super().compose_node(parent, index)
            anchor = self.bounds.enter(event)
            try:
                return super().compose_node(parent, index)
            finally:
                self.bounds.leave(anchor)

        def construct_mapping(self, node: MappingNode, deep: bool = False) -> dict[Any, Any]:
            if isinstance(node, yaml.MappingNode):
                self.bounds.check_duplicate_keys(
                    node, lambda key: self.construct_object(key, deep=True)
                )
            return super().construct_mapping(node, deep=deep)

    return BoundedLoader


_LOADER: Callable[[str, str, type[InputError]], _Loader] | None = None


def _load_yaml(text: str, source: str, error: type[InputError]) -> tuple[Any, Lines]:
    import yaml

    global _LOADER
    if _LOADER is None:
        _LOADER = _loader_class()
    loader = None
    try:
        loader = _LOADER(text, source, error)  # the reader refuses control characters here
        node = loader.get_single_node()
        if node is None:
            raise error("the file is empty", source=source)
        lines = Lines(node)
        loader.bounds.mapping_paths = lines.paths
        data = loader.construct_document(node)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark else None
        col = f" (column {mark.column + 1})" if mark else ""
        what = exc.problem or exc.context or "syntax error"
        raise error(f"malformed YAML: {what}{col}", source=source, line=line) from None
    except yaml.reader.ReaderError as exc:  # a control character, before any parsing
        char = exc.character if isinstance(exc.character, int) else ord(exc.character)
        line = text.count("\n", 0, exc.position) + 1
        col = exc.position - (text.rfind("\n", 0, exc.position) + 1) + 1
        raise error(
            f"malformed YAML: the control character U+{char:04X} is not allowed (column {col})",
            source=source,
            line=line,
        ) from None
    except yaml.YAMLError as exc:
        raise error(f"malformed YAML: {exc}", source=source) from None
    except InputError:
        raise
    except ValueError:  # Python refuses integers of more than 4,300 digits
        raise error(_LONG_INT, source=source) from None
    finally:
        if loader is not None:
            loader.dispose()
    return data, lines


# --------------------------------------------------------------------------------------------
# JSON

_JSON_STRING = re.compile(r'"(?:[^"\\\n]|\\.)*"')
_JSON_LITERAL = re.compile(r'"(?:[^"\\\n]|\\.)*"|(-?Infinity|NaN)')


class _Duplicate(Exception):
    def __init__(self, key: str):
        self.key = key


class _Constant(Exception):
    def __init__(self, name: str):
        self.name = name


def _json_depth_check(text: str, source: str, error: type[InputError]) -> None:
    """Refuse nesting deeper than :data:`MAX_DEPTH` before the (recursive) JSON parser runs.
    Strings are blanked first; JSON strings hold no raw newline, so line numbers survive."""
    if text.count("[") + text.count("{") <= MAX_DEPTH:
        return
    import numpy as np  # only for deep JSON: reading a small file stays free of numpy

    bare = _JSON_STRING.sub('""', text).encode("utf-8")
    base = 0
    chunk = 1 << 22
    for start in range(0, len(bare), chunk):
        codes = np.frombuffer(
            bare, dtype=np.uint8, count=min(chunk, len(bare) - start), offset=start
        )
        step = np.zeros(len(codes), dtype=np.int32)
        step[(codes == 0x5B) | (codes == 0x7B)] = 1  # [ {
        step[(codes == 0x5D) | (codes == 0x7D)] = -1  # ] }
        depth = base + np.cumsum(step)
        over = np.flatnonzero(depth > MAX_DEPTH)
        if len(over):
            line = bare.count(b"\n", 0, start + int(over[0])) + 1
            raise error(_too_deep(), source=source, line=line)
        base = int(depth[-1]) if len(depth) else base


def _load_json(text: str, source: str, error: type[InputError]) -> Any:
    _json_depth_check(text, source, error)

    def pairs(items: list[tuple[str, Any]]) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for k, v in items:
            if k in out:
                raise _Duplicate(k)
            out[k] = v
        return out

    def constant(name: str) -> Any:
        raise _Constant(name)

    try:
        return json.loads(text, object_pairs_hook=pairs, parse_constant=constant)
    except json.JSONDecodeError as exc:
        raise error(
            f"malformed JSON: {exc.msg} (column {exc.colno})", source=source, line=exc.lineno
        ) from None
    except _Duplicate as exc:
        _locate_duplicate(text, source, error)
        raise error(
            f"duplicate key '{exc.key}': a key may appear only once in an object",
            source=source,
        ) from None
    except _Constant as exc:
        line = None
        for m in _JSON_LITERAL.finditer(text):
            if m.group(1):
                line = text.count("\n", 0, m.start()) + 1
                break
        raise error(
            f"'{exc.name}' is not a JSON number (JSON has no NaN or infinity)",
            source=source,
            line=line,
        ) from None
    except RecursionError:  # pragma: no cover - the depth check comes first
        raise error(_too_deep(), source=source) from None
    except ValueError:  # Python refuses integers of more than 4,300 digits
        raise error(_LONG_INT, source=source) from None


def _locate_duplicate(text: str, source: str, error: type[InputError]) -> None:
    """Raise the duplicate-key error with both lines and the field, found by reading the JSON
    text as YAML (a JSON text is a YAML flow document); return quietly when it cannot be."""
    if len(text) > LOCATE_JSON_BYTES:
        return
    try:
        _load_yaml(text.replace("\t", " "), source, _Located)
    except _Located as exc:
        if exc.message.startswith("duplicate key"):
            raise error(
                exc.message.replace("in a mapping", "in an object"),
                source=source,
                field=exc.field,
                line=exc.line,
            ) from None
    except Exception:  # noqa: BLE001 - best effort only: the caller reports without lines
        return


class _Located(InputError):
    pass
