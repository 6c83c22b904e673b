"""A 4-neighbour grid of unit cells, and its team net.

The free cells of a boolean mask (row 0 first) are the places, numbered row by row; two free
cells sharing a side are neighbours, and every ordered neighbour pair is a unit-cost transition
(diagonal moves are not used).  The centre of the cell in column ``x`` and row ``y`` is
``(x + 0.5, y + 0.5)``.  :func:`grid_team_model` is the Petri net of the seed on such a grid
(one place a cell, one transition a directed neighbour pair, unit costs); the MovingAI reader
(:mod:`petriplan.io.movingai`) gives the masks of ``.map`` files.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray

from petriplan.errors import InputError
from petriplan.petri.team import TeamModel, net_from_graph

__all__ = ["Grid", "grid_team_model"]

IntArray = NDArray[np.int64]


@dataclass(frozen=True, eq=False)
class Grid:
    """The free cells of ``free`` ((H, W) bool, row 0 first) as a 4-neighbour grid.

    Parameters
    ----------
    free
        ``free[row, column]`` is True where a robot may be.
    """

    free: NDArray[np.bool_]

    @property
    def height(self) -> int:
        return int(self.free.shape[0])

    @property
    def width(self) -> int:
        return int(self.free.shape[1])

    @property
    def n_cells(self) -> int:
        return int(self.free.sum())

    @cached_property
    def cell_of(self) -> IntArray:
        """(H, W) cell number of every free position, -1 where blocked."""
        idx = np.full(self.free.shape, -1, dtype=np.int64)
        idx[self.free] = np.arange(int(self.free.sum()))
        idx.setflags(write=False)
        return idx

    @cached_property
    def rows_cols(self) -> IntArray:
        """(P, 2) ``[row, column]`` of every cell."""
        rc = np.argwhere(self.free).astype(np.int64)
        rc.setflags(write=False)
        return rc

    @cached_property
    def centres(self) -> NDArray[np.float64]:
        """(P, 2) ``[x, y] = [column + 0.5, row + 0.5]`` of every cell."""
        rc = self.rows_cols
        c = np.stack([rc[:, 1] + 0.5, rc[:, 0] + 0.5], axis=1)
        c.setflags(write=False)
        return c

    @cached_property
    def pairs(self) -> IntArray:
        """(m, 2) the neighbouring cell pairs (horizontal ones first, then vertical)."""
        idx = self.cell_of
        out = []
        for a, b in ((idx[:, :-1], idx[:, 1:]), (idx[:-1, :], idx[1:, :])):
            keep = (a >= 0) & (b >= 0)
            out.append(np.stack([a[keep], b[keep]], axis=1))
        p = np.concatenate(out).astype(np.int64)
        p.setflags(write=False)
        return p

    def cells_at(self, xy: ArrayLike) -> IntArray:
        """Cell numbers of integer positions ``[x, y]`` (column, row); -1 where blocked/outside."""
        pos = np.asarray(xy, dtype=np.int64).reshape(-1, 2)
        x, y = pos[:, 0], pos[:, 1]
        inside = (x >= 0) & (x < self.width) & (y >= 0) & (y < self.height)
        out = np.full(len(pos), -1, dtype=np.int64)
        out[inside] = self.cell_of[y[inside], x[inside]]
        return out

    def team_model(
        self, robot_cells: ArrayLike, regions: Mapping[str, ArrayLike] | None = None
    ) -> TeamModel:
        """The team's Petri net on this grid (see :func:`grid_team_model`)."""
        return grid_team_model(self, robot_cells, regions)


def grid_team_model(
    grid: Grid, robot_cells: ArrayLike, regions: Mapping[str, ArrayLike] | None = None
) -> TeamModel:
    """The team's Petri net on ``grid``: unit-cost transitions between neighbours.

    Parameters
    ----------
    grid
        The grid of free cells.
    robot_cells
        The start cell of every robot, in robot order.
    regions
        Named cell sets (the observations of the net), in order.

    Raises
    ------
    InputError
        When a region names a cell outside the grid.
    """
    named = dict(regions or {})
    labels = np.zeros((grid.n_cells, len(named)), dtype=bool)
    for j, (name, region) in enumerate(named.items()):
        cells = np.asarray(region, dtype=np.int64)
        if len(cells) and (cells.min() < 0 or cells.max() >= grid.n_cells):
            raise InputError(f"region {name} names a cell outside the grid")
        labels[cells, j] = True
    pairs = grid.pairs
    return net_from_graph(
        grid.n_cells,
        pairs,
        np.ones((len(pairs), 2)),
        labels,
        tuple(named),
        np.asarray(robot_cells, dtype=np.int64),
    )
