"""Cell decompositions of the free space: 2D cells (:class:`Decomposition`) and 3D prisms
(:class:`~petriplan.geometry.prisms.Decomposition3D`), both :class:`CellComplex`.  Knows nothing
of Petri nets or solvers."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, overload

from petriplan.errors import InputError
from petriplan.geometry.cells import (
    DEFAULT_MAX_CELLS,
    CellComplex,
    Decomposition,
    build_decomposition,
    check_cell_count,
    is_convex,
)
from petriplan.scenario.common import DECOMPOSITION_METHODS

if TYPE_CHECKING:
    from petriplan.geometry.prisms import Decomposition3D
    from petriplan.scenario import Scenario, Scenario3D

    def _both_are_cell_complexes(
        d2: Decomposition, d3: Decomposition3D
    ) -> tuple[CellComplex, CellComplex]:
        return d2, d3  # mypy checks that both decompositions satisfy the protocol


__all__ = [
    "DEFAULT_MAX_CELLS",
    "SIZED_METHODS",
    "CellComplex",
    "Decomposition",
    "build_decomposition",
    "decompose",
    "is_convex",
    "METHODS",
    "METHODS_3D",
]
# the 3D decomposition lives in petriplan.geometry.prisms (Decomposition3D)

#: the cell decompositions (of the free space in 2D, of every layer's footprint in 3D)
METHODS = DECOMPOSITION_METHODS
#: the footprint decompositions that 3D (prism) decompositions support
METHODS_3D = ("triangular", "rectangular")


#: the methods that take a cell size (the others follow the environment's vertices only)
SIZED_METHODS = ("rectangular", "grid")


@overload
def decompose(
    scenario: Scenario,
    method: str | None = None,
    *,
    cell_size: float | None = None,
    max_cells: int | None = None,
) -> Decomposition: ...


@overload
def decompose(
    scenario: Scenario3D,
    method: str | None = None,
    *,
    cell_size: float | None = None,
    max_cells: int | None = None,
) -> Decomposition3D: ...


@overload
def decompose(
    scenario: Scenario | Scenario3D,
    method: str | None = None,
    *,
    cell_size: float | None = None,
    max_cells: int | None = None,
) -> Decomposition | Decomposition3D: ...


def decompose(
    scenario: Scenario | Scenario3D,
    method: str | None = None,
    *,
    cell_size: float | None = None,
    max_cells: int | None = None,
) -> Decomposition | Decomposition3D:
    """Split ``scenario``'s free space into labelled convex cells (prisms for 3D scenarios).

    Every decomposition's cell graph is checked to have as many connected components as the
    free space.

    Parameters
    ----------
    scenario
        The scenario to decompose, as planning sees it (``for_planning()`` in 2D; a 3D one is
        inflated by its clearance here).
    method
        One of :data:`METHODS` (3D: :data:`METHODS_3D`); default: the scenario's
        ``decomposition`` entry, then ``"triangular"``.
    cell_size
        Rectangular and grid only (:data:`SIZED_METHODS`): the largest cell side; default: the
        scenario's entry when it names the same method.
    max_cells
        The most cells made (default :data:`DEFAULT_MAX_CELLS`), checked before the work where
        the cell size sets the count.

    Returns
    -------
    Decomposition or Decomposition3D
        A :class:`Decomposition` of a 2D scenario, a
        :class:`~petriplan.geometry.prisms.Decomposition3D` of a 3D one.

    Raises
    ------
    InputError
        For an unknown method, a cell size the method does not take, or too many cells.
    """
    opts = scenario.decomposition
    if method is None:
        method = opts.method if opts is not None else "triangular"
    if cell_size is None and opts is not None and method == opts.method:
        cell_size = opts.cell_size
    _check_options(method, cell_size, max_cells)
    if scenario.dim == 3:
        from petriplan.geometry.prisms import prism_decomposition

        if method not in METHODS_3D:
            raise InputError(
                f"3D scenarios support the decompositions {', '.join(METHODS_3D)}, not '{method}'",
                field="decomposition",
            )
        return prism_decomposition(scenario, method, cell_size, max_cells=max_cells)
    return _planar_decomposition(scenario, method, cell_size, max_cells)


def _check_options(method: str, cell_size: float | None, max_cells: int | None) -> None:
    if method not in METHODS:
        raise InputError(
            f"unknown decomposition '{method}' (choose one of {', '.join(METHODS)})",
            field="decomposition",
        )
    if cell_size is not None and not cell_size > 0:
        raise InputError(f"cell size must be positive, not {cell_size}", field="cell_size")
    if cell_size is not None and method not in SIZED_METHODS:
        raise InputError(
            f"the {method} decomposition takes no cell size (its cells follow the "
            f"environment's vertices); a cell size applies to {' and '.join(SIZED_METHODS)}",
            field="cell_size",
        )
    if max_cells is not None and not max_cells >= 1:
        raise InputError(f"max_cells must be at least 1, not {max_cells}", field="max_cells")


def _planar_decomposition(
    scenario: Scenario, method: str, cell_size: float | None, max_cells: int | None
) -> Decomposition:
    from petriplan.geometry.connectivity import check_connected, free_components_2d
    from petriplan.geometry.rectangular import rectangular_cells
    from petriplan.geometry.triangular import triangular_cells

    args = (scenario.workspace, scenario.obstacles, scenario.region_polygons, scenario.free_space)
    params: dict[str, Any] = {}
    if method == "triangular":
        cells = triangular_cells(*args)
    elif method == "rectangular":
        cells = rectangular_cells(*args, cell_size=cell_size, max_cells=max_cells)
        params = {"cell_size": cell_size}
    elif method == "trapezoidal":
        from petriplan.geometry.trapezoidal import trapezoidal_cells

        cells = trapezoidal_cells(*args)
    elif method == "polytopal":
        from petriplan.geometry.polytopal import polytopal_cells

        cells = polytopal_cells(*args)
    else:
        from petriplan.geometry.grid import default_cell_size, grid_cells

        if cell_size is None:
            cell_size = default_cell_size(scenario.workspace)
        cells = grid_cells(*args, cell_size=cell_size, max_cells=max_cells)
        params = {"cell_size": cell_size}
    check_cell_count(method, len(cells), max_cells, cell_size)
    dec = build_decomposition(
        cells, scenario.region_names, scenario.region_polygons, method=method, parameters=params
    )
    area_tol = 1e-14 * scenario.workspace.area
    check_connected(
        method, dec.n_cells, dec.edges, free_components_2d(scenario.free_space, area_tol)
    )
    return dec
