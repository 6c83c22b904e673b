"""Mission templates: Boolean missions written once for every generated environment.

A template is the text of a Boolean mission (:mod:`petriplan.spec.boolean`) in which
placeholders in braces are replaced by the generated scenario's regions and team:

``{all T}``, ``{any T}``, ``{none T}``
    ``T`` (any text with ``$r``) once a region, ``$r`` replaced by the region's name, joined
    with ``&`` (all), ``|`` (any), or negated and joined with ``&`` (none).  With no region,
    ``{all T}`` and ``{none T}`` are ``true`` and ``{any T}`` is ``false``.
``{all:N T}`` (also ``any:N``, ``none:N``)
    The same over the first ``N`` regions only (``R1`` .. ``RN``; fewer when there are fewer).
``{robots}``, ``{regions}``
    The number of robots and of regions (for counts: ``count(final(R1)) >= {robots}``).
``{first}``, ``{last}``
    The first and the last region's name.

Named templates stand for common missions:

====================  ===========================  =====================================
name                  template                     meaning
====================  ===========================  =====================================
``visit-all``         ``{all $r}``                 every region visited by some robot
``end-each``          ``{all final($r)}``          some robot ends in every region
``visit-all-end-one``  ``{all $r} & {any final($r)}``  every region visited, a robot ends in one
====================  ===========================  =====================================

``end-each`` with fewer robots than regions is infeasible, as it should be (the row says so).
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from petriplan.errors import InputError

__all__ = ["NAMED", "check_template", "expand_mission"]

#: named templates
NAMED = {
    "visit-all": "{all $r}",
    "end-each": "{all final($r)}",
    "visit-all-end-one": "{all $r} & {any final($r)}",
}

_PLACEHOLDER = re.compile(r"\{([^{}]*)\}")
_JOIN = re.compile(r"^(all|any|none)(?::(\d+))?\s+(.*\S)\s*$")
_ATOM = re.compile(r"[\w$@]+|final\([\w$@]+\)")
_SIMPLE = ("robots", "regions", "first", "last")


def _template(text: str) -> str:
    return NAMED.get(text.strip(), text)


def _check_placeholder(body: str, field: str) -> None:
    if body.strip() in _SIMPLE:
        return
    m = _JOIN.match(body.strip())
    if m is None:
        raise InputError(
            f"unknown placeholder {{{body}}}: expected {{all T}}, {{any T}}, {{none T}} "
            "(T with $r), {all:N T}, {robots}, {regions}, {first} or {last}",
            field=field,
        )
    if "$r" not in m.group(3):
        raise InputError(f"placeholder {{{body}}}: its text has no $r", field=field)


def check_template(text: object, field: str = "mission") -> str:
    """Check a mission template's placeholders (not its Boolean syntax, which depends on the
    regions); return it as given.

    Raises
    ------
    InputError
        For a template that is not a text, an unknown placeholder, unbalanced braces, or a
        parse error on a sample environment (3 regions, 2 robots).
    """
    if not isinstance(text, str) or not text.strip():
        raise InputError(
            f"expected a mission template (text), e.g. 'visit-all', not {text!r}", field=field
        )
    body = _template(text)
    for m in _PLACEHOLDER.finditer(body):
        _check_placeholder(m.group(1), field)
    rest = _PLACEHOLDER.sub("", body)
    if "{" in rest or "}" in rest:
        raise InputError(f"unbalanced braces in the mission template {text!r}", field=field)
    from petriplan.spec.boolean import parse

    sample = ("R1", "R2", "R3")
    try:
        parse(expand_mission(text, sample, 2), regions=sample)
    except InputError as exc:
        raise InputError(
            f"the template {text!r} is no Boolean mission on regions R1..R3: {exc.message}",
            field=field,
        ) from None
    return text


def _expand_one(body: str, regions: Sequence[str], robots: int) -> str:
    body = body.strip()
    if body == "robots":
        return str(robots)
    if body == "regions":
        return str(len(regions))
    if body in ("first", "last"):
        if not regions:
            raise InputError(f"{{{body}}}: the environment has no region", field="mission")
        return regions[0] if body == "first" else regions[-1]
    m = _JOIN.match(body)
    if m is None:  # check_template refused it already; a caller that did not check it
        raise InputError(f"unknown placeholder {{{body}}}", field="mission")
    how, count, text = m.group(1), m.group(2), m.group(3)
    names = list(regions) if count is None else list(regions)[: int(count)]
    atom = _ATOM.fullmatch(text) is not None
    parts = [
        text.replace("$r", name) if atom else f"({text.replace('$r', name)})" for name in names
    ]
    if how == "none":
        parts = [f"!{p}" for p in parts]
    if not parts:
        return "false" if how == "any" else "true"
    joined = (" | " if how == "any" else " & ").join(parts)
    return joined if len(parts) == 1 else f"({joined})"


def expand_mission(template: str, regions: Sequence[str], robots: int) -> str:
    """The Boolean mission of ``template`` (a named template or one with placeholders) on an
    environment with these regions (in order) and this many robots.

    Raises
    ------
    InputError
        For an unknown placeholder, or ``{first}`` / ``{last}`` without regions.
    """
    body = _template(template)
    return _PLACEHOLDER.sub(lambda m: _expand_one(m.group(1), regions, robots), body)
