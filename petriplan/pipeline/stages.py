"""The stages of a run, told to whoever listens.

A run says when it enters each stage (``decompose``, ``net``, ``solve``, ``paths``,
``verify``) on the standard logger ``petriplan.stage`` at level INFO, the stage's name in the
record's ``petriplan_stage`` attribute.  Nobody listens by default (the library prints
nothing); the studio's worker attaches a handler to show a progress strip.
"""

from __future__ import annotations

import logging

__all__ = ["LOGGER", "STAGES", "stage"]

#: the logger a run reports its stages on
LOGGER = logging.getLogger("petriplan.stage")

#: the stages of a plan, in order (``automaton`` for a temporal mission, ``fly`` for a flight)
STAGES = ("automaton", "decompose", "net", "solve", "paths", "verify", "fly")


def stage(name: str) -> None:
    """Tell the listeners that the run enters stage ``name`` (one of :data:`STAGES`)."""
    if LOGGER.isEnabledFor(logging.INFO):
        LOGGER.info("stage %s", name, extra={"petriplan_stage": name})
