"""The team's Kripke structure: the product baseline's team transition system
(:func:`petriplan.planners.temporal.product.team_system`), made total and labelled.

* **States.**  A *team state* gives every robot a cell (a multiset of cells for identical
  robots, ``symmetric``; one robot's cells with ``robot``); its label is the set of the
  formula's regions occupied by some robot (``Y1@NAME``: by robot NAME or a robot of type
  NAME).  A *crossing state* stands for a robot on the shared edge of a move whose crossing
  letter (the regions containing both cells) differs from the letters of both ends; it is
  labelled with that letter and has one successor, the move's end.
* **Steps.**  From a team state: stay (a self-loop), or one team move of the baseline (every
  robot stays or moves to an adjacent cell, at most one robot changes its letter over the
  formula's regions), directly when its crossing letter is the letter of one of its ends, else
  through its crossing state.  ``X`` is one such step.
* **Runs and words.**  The labels of a run, each repetition removed, are the word the temporal
  verifier reads off the run's continuous trajectories (docs/ltl.md, "The team's word"): for a
  stutter-invariant path formula (no ``X``), a run satisfies it exactly when its trajectories
  do.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from petriplan.errors import InputError, InternalError
from petriplan.petri.team import TeamModel
from petriplan.planners.branching.kripke import Kripke, Lasso, kripke_from_edges
from petriplan.planners.temporal.common import TeamLetters, team_letters
from petriplan.planners.temporal.product import (
    ProductOptions,
    TeamSystem,
    team_move,
    team_system,
)
from petriplan.spec.automata import Automaton

__all__ = ["TeamKripke", "team_kripke", "one_robot"]

#: robot runs recovered from a lasso's cycle: at most this many periods until every robot is
#: back in its own cell (identical robots come back permuted)
MAX_PERIODS = 1000


@dataclass(frozen=True, eq=False)
class TeamKripke:
    """The team's Kripke structure (module docstring) and what it was built from.

    Attributes
    ----------
    kripke : Kripke
        States ``0 .. n_team-1`` are team states (0: the start), the others crossing states.
    system : TeamSystem
        The team transition system.
    model : TeamModel
        The net (one robot's, with ``robot``).
    letters : TeamLetters
        The cells' letters over the formula's propositions.
    options : ProductOptions
        The system's options.
    via : (C, 2) int64 array
        For crossing state ``n_team + j``: the team state it leads to and its letter.
    """

    kripke: Kripke
    system: TeamSystem
    model: TeamModel
    letters: TeamLetters
    options: ProductOptions
    via: np.ndarray

    @property
    def n_team(self) -> int:
        return len(self.system.states)

    def team_path(self, states: tuple[int, ...] | list[int]) -> list[tuple[int, int]]:
        """The team moves of a path of K states: ``(team state, crossing letter)`` per move
        (stays dropped); the path must start at a team state."""
        n = self.n_team
        if not states or states[0] >= n:
            raise InternalError("a team path must start at a team state")
        lab = self.kripke.labels
        out: list[tuple[int, int]] = []
        here = states[0]
        i = 1
        while i < len(states):
            s = states[i]
            if s >= n:
                v, x = (int(a) for a in self.via[s - n])
                if i + 1 < len(states) and states[i + 1] != v:
                    raise InternalError("a crossing state followed by another state than its end")
                out.append((v, x))
                here, i = v, i + 2
                continue
            if s != here:
                out.append((s, int(lab[here])))
                here = s
            i += 1
        return out

    def robot_runs(self, lasso: Lasso) -> tuple[np.ndarray, np.ndarray | None]:
        """Per robot, the places of a lasso of K: the prefix (N, k+1) and, when the cycle
        moves, one period of it (N, c+1) that starts and ends where the prefix ends (repeated
        until every robot is back in its own place); None when the robots stop."""
        states = list(lasso.states)
        loop = lasso.loop
        n = self.n_team
        j = next(i for i, s in enumerate(states[loop:]) if s < n)  # a cycle holds a team state
        states = states + states[loop : loop + j]
        loop += j
        here = np.asarray(self.model.robot_places, dtype=np.int64)
        prefix = [here]
        for v, x in self.team_path(states[: loop + 1]):
            prefix.append(self._move(prefix[-1], v, x))
        cyc_moves = self.team_path(states[loop:] + [states[loop]])
        runs = np.stack(prefix, axis=1)
        if not cyc_moves:
            return runs, None
        start = prefix[-1]
        period = [start]
        for _ in range(MAX_PERIODS):
            for v, x in cyc_moves:
                period.append(self._move(period[-1], v, x))
            if np.array_equal(period[-1], start):
                return runs, np.stack(period, axis=1)
        raise InternalError("the cycle does not bring the robots back")  # pragma: no cover

    def _move(self, here: np.ndarray, v: int, x: int) -> np.ndarray:
        target = self.system.states[v]
        lab = self.system.letters
        for crossing in dict.fromkeys((x, int(lab[v]))):
            try:
                return team_move(self.model, self.letters, self.options, here, target, crossing)
            except InternalError:
                continue
        raise InternalError("a step of the run is no team move")


def one_robot(model: TeamModel, robot: int) -> TeamModel:
    """``model`` with robot ``robot`` alone (its own transition system)."""
    if not 0 <= robot < model.n_robots:
        raise InputError(f"robot index {robot} is not in the team", field="robot")
    places = np.asarray(model.robot_places, dtype=np.int64)[[robot]]
    m0 = np.bincount(places, minlength=model.n_places).astype(np.asarray(model.m0).dtype)
    return dataclasses.replace(model, robot_places=places, m0=m0)


def team_kripke(
    model: TeamModel, propositions: tuple[str, ...], options: ProductOptions | None = None
) -> TeamKripke:
    """The team's Kripke structure over ``propositions`` (regions, ``Y1@NAME``).

    Raises
    ------
    TeamSystemCap
        When a cap of ``options`` stops the team system (``max_states``: team states).
    InputError
        For a proposition the model does not have.
    """
    options = options or ProductOptions()
    dummy = Automaton(propositions, 1, 0, frozenset({0}), (), kind="ctl", source="ctl")
    tl = team_letters(model, dummy)
    ts = team_system(model, tl, options)
    n = len(ts.states)
    lab = np.asarray(ts.letters, dtype=np.int64)
    direct = (ts.crossing == lab[ts.src]) | (ts.crossing == lab[ts.dst])
    keys = np.stack([ts.dst[~direct], ts.crossing[~direct]], axis=1).reshape(-1, 2)
    via, inv = np.unique(keys, axis=0, return_inverse=True)
    inv = np.asarray(inv).reshape(-1)
    mid = n + np.arange(len(via), dtype=np.int64)
    src = np.concatenate([np.arange(n), ts.src[direct], ts.src[~direct], mid])
    dst = np.concatenate([np.arange(n), ts.dst[direct], mid[inv], via[:, 0]])
    labels = np.concatenate([lab, via[:, 1]]).astype(np.int64)
    k = kripke_from_edges(propositions, labels, src, dst, 0)
    return TeamKripke(k, ts, model, tl, options, via.astype(np.int64))
