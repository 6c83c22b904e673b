"""The only place that knows how the library's option names are spelled on the command line.

Library code names an option by its keyword or field, between backquotes, in messages
(``"raise `time_limit` or fix `k`"``) and as the ``field`` of an :class:`InputError`
(``field="collisions"``); the command line shows the flag instead (``--time-limit``,
``--collisions``).  :func:`flag_wording` does the translation for every line the CLI prints
(:class:`~petriplan.cli.common.Printer`) and for every error it reports (:func:`error_text`).
A backquoted name that is not an option here is printed without its backquotes.
"""

from __future__ import annotations

import re
from typing import Any

from petriplan.errors import InputError, SpecError

__all__ = ["FLAGS", "error_text", "flag_document", "flag_wording"]

#: library option name -> command-line flag
FLAGS: dict[str, str] = {
    "agents": "--agents",
    "buchi": "--buchi",
    "cell_size": "--cell-size",
    "clauses": "--clauses",
    "collisions": "--collisions",
    "ctl": "--ctl",
    "ctlstar": "--ctlstar",
    "decomposition": "--decomposition",
    "dt": "--dt",
    "formulation": "--formulation",
    "k": "--k",
    "k_max": "--k-max",
    "lam": "--lambda",
    "ltl": "--ltl",
    "max_cells": "--max-cells",
    "max_duration_s": "--max-duration",
    "max_states": "--max-states",
    "max_variables": "--max-variables",
    "method": "--method",
    "mip_gap": "--mip-gap",
    "mitl": "--mitl",
    "mu": "--mu",
    "omega_regex": "--omega-regex",
    "planner": "--planner",
    "radius": "--radius",
    "regex": "--regex",
    "seed": "--seed",
    "smooth": "--smooth",
    "solver": "--solver",
    "spec": "--spec",
    "speed": "--speed",
    "stages": "--stages",
    "task": "--task",
    "start": "--from",
    "goal": "--to",
    "threads": "--threads",
    "time_limit": "--time-limit",
    "uri": "--uri",
}

#: the options whose text is a formula: the error in a formula given there names the option as
#: its source (only a formula in a file named exactly ``spec``, ``ltl`` or ``regex`` reads alike)
FORMULA_OPTIONS = ("spec", "ltl", "regex", "omega_regex", "mitl", "ctl", "ctlstar")

#: the options whose value is a file's path: an error in reading that file names the option as
#: its field (no scenario file has a field of these names)
FILE_OPTIONS = ("buchi",)

_QUOTED = re.compile(r"`([A-Za-z_][A-Za-z0-9_.]*)`")


def flag_wording(text: str) -> str:
    """``text`` with every backquoted option name replaced by its flag."""
    return _QUOTED.sub(lambda m: FLAGS.get(m.group(1), m.group(1)), text)


def flag_document(doc: dict[str, Any]) -> dict[str, Any]:
    """A plan document as the command line writes it: its ``message`` in flag wording (the
    user who ran the command reads the file's message as they read the terminal's)."""
    message = doc.get("message")
    if not isinstance(message, str):
        return doc
    return {**doc, "message": flag_wording(message)}


def error_text(exc: InputError) -> str:
    """An input error as the command line reports it (its ``str``, which subclasses extend with
    a column or a line): its field shown as the flag when the field is an option and no file is
    named (or the file is an option's, :data:`FILE_OPTIONS`), a source that is an option (the
    text of ``spec``, ``ltl``...) shown as the flag, its message in flag wording."""
    text = str(exc)
    if exc.field in FLAGS and (not exc.source or exc.field in FILE_OPTIONS):
        text = text.replace(f"field '{exc.field}'", f"field '{FLAGS[exc.field]}'", 1)
    if isinstance(exc, SpecError) and exc.source in FORMULA_OPTIONS:
        text = FLAGS[exc.source] + text[len(exc.source) :]
    return flag_wording(text)
