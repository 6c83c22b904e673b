"""Cell decompositions of the free space (2D).  Knows nothing of Petri nets or solvers."""

from __future__ import annotations

from petriplan.geometry.cells import (
    DEFAULT_MAX_CELLS,
    Decomposition,
    build_decomposition,
    check_cell_count,
    is_convex,
)

__all__ = [
    "DEFAULT_MAX_CELLS",
    "SIZED_METHODS",
    "Decomposition",
    "build_decomposition",
    "decompose",
    "is_convex",
    "METHODS",
    "METHODS_3D",
]
# the 3D decomposition lives in petriplan.geometry.prisms (Decomposition3D)

METHODS = ("triangular", "rectangular", "trapezoidal", "polytopal", "grid")
#: the footprint decompositions that 3D (prism) decompositions support
METHODS_3D = ("triangular", "rectangular")


#: the methods that take a cell size (the others follow the environment's vertices only)
SIZED_METHODS = ("rectangular", "grid")


def decompose(
    scenario,
    method: str | None = None,
    *,
    cell_size: float | None = None,
    max_cells: int | None = None,
) -> Decomposition:
    """Split ``scenario``'s free space into labelled convex cells (prisms for 3D scenarios).

    ``method`` and ``cell_size`` default to the scenario's ``decomposition`` entry, then to
    ``"triangular"``.  ``cell_size`` applies to the rectangular and grid methods only; given
    with another method it is refused.  ``max_cells`` (default :data:`DEFAULT_MAX_CELLS`)
    bounds the decomposition, checked before the work where the cell size sets the count.
    Every decomposition's cell graph is checked to have as many connected components as the
    free space.  Raises :class:`~petriplan.errors.InputError` for an unknown method, a cell
    size the method does not take, or too many cells.
    """
    from petriplan.errors import InputError
    from petriplan.geometry.connectivity import check_connected, free_components_2d
    from petriplan.geometry.rectangular import rectangular_cells
    from petriplan.geometry.triangular import triangular_cells

    opts = scenario.decomposition
    if method is None:
        method = opts.method if opts is not None else "triangular"
    if cell_size is None and opts is not None and method == opts.method:
        cell_size = opts.cell_size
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
    if getattr(scenario, "dim", 2) == 3:
        from petriplan.geometry.prisms import prism_decomposition

        if method not in METHODS_3D:
            raise InputError(
                f"3D scenarios support the decompositions {', '.join(METHODS_3D)}, not '{method}'",
                field="decomposition",
            )
        return prism_decomposition(scenario, method, cell_size, max_cells=max_cells)
    args = (scenario.workspace, scenario.obstacles, scenario.region_polygons, scenario.free_space)
    params: dict = {}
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
