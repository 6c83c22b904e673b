"""The MILP: sizes of the seed's formulation, back-ends, LP-first."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from petriplan.planners.boolean import build_boolean_milp
from petriplan.solve import MilpSize, MilpStatus, SolveOptions, solve
from petriplan.spec import parse, to_clauses

SEED_SPEC = "!Y2 & Y1 & !final(Y1) & final(Y3) & final(Y4) & final(Y5)"


@pytest.mark.parametrize("formulation", ["crossings", "entries", "seed"])
@pytest.mark.parametrize("k", [1, 4, 10])
def test_sizes_follow_the_formula(seed_model, formulation, k):
    _, m = seed_model
    cf = to_clauses(parse(SEED_SPEC))
    problem, _ = build_boolean_milp(m, cf, k, formulation=formulation)
    P, T, G = m.n_places, m.n_transitions, m.n_regions
    st = problem.size()
    assert st.variables == k * (P + T) + 2 * G + 1
    assert st.integer_variables == k * T
    assert st.binary_variables == 2 * G
    assert st.equalities == k * P
    assert st.inequalities == k * P + len(cf.clauses) + 4 * G + P
    assert len(cf.clauses) == 6


def test_seed_sized_numbers():
    """The seed's own example: 48 places, 140 transitions, 5 regions, k = 10 -> 1891 variables
    (1400 integer, 10 binary), 480 equalities, 554 inequalities."""
    from petriplan.petri import net_from_graph

    rng = np.random.default_rng(1)
    P, pairs = 48, set()
    while len(pairs) < 70:  # 70 undirected adjacencies = 140 transitions
        i, j = sorted(rng.choice(P, size=2, replace=False))
        pairs.add((int(i), int(j)))
    pairs = np.array(sorted(pairs))
    labels = np.zeros((P, 5), dtype=bool)
    labels[np.arange(5), np.arange(5)] = True
    m = net_from_graph(
        P, pairs, np.ones((70, 2)), labels, ("Y1", "Y2", "Y3", "Y4", "Y5"), np.array([10, 11, 12])
    )
    problem, _ = build_boolean_milp(m, to_clauses(parse(SEED_SPEC)), 10)
    size = problem.size()
    assert replace(size, nonzeros=0) == MilpSize(
        variables=1891,
        integer_variables=1400,
        binary_variables=10,
        equalities=480,
        inequalities=554,
        nonzeros=0,
    )
    assert size.nonzeros == problem.A.nnz


def test_non_cnf_adds_auxiliary_binaries(seed_model):
    _, m = seed_model
    cf = to_clauses(parse("(Y1 & final(Y3)) | (Y4 <-> !final(Y5))"))
    assert cf.n_aux > 0
    problem, layout = build_boolean_milp(m, cf, 5)
    st = problem.size()
    assert st.binary_variables == 2 * m.n_regions + cf.n_aux
    assert layout.n_vars == st.variables


@pytest.mark.parametrize("formulation", ["crossings", "entries", "seed"])
def test_backends_and_lp_first_agree(seed_model, formulation):
    _, m = seed_model
    cf = to_clauses(parse(SEED_SPEC))
    problem, _ = build_boolean_milp(m, cf, 10, formulation=formulation)
    results = [
        solve(problem, SolveOptions(backend="highs", lp_first=False)),
        solve(problem, SolveOptions(backend="highs", lp_first=True)),
        solve(problem, SolveOptions(backend="scipy", lp_first=False)),
    ]
    for r in results:
        assert r.status == MilpStatus.OPTIMAL
    objs = [r.objective for r in results]
    assert objs[0] == pytest.approx(objs[1], rel=1e-9)
    assert objs[0] == pytest.approx(objs[2], rel=1e-7)
    # the LP-first result is integral and feasible
    x = results[1].x
    sig = x[problem.integrality]
    assert np.allclose(sig, np.rint(sig))
    ax = problem.A @ x
    assert (ax >= problem.row_lower - 1e-6).all() and (ax <= problem.row_upper + 1e-6).all()


def test_infeasible_status(seed_model):
    _, m = seed_model
    cf = to_clauses(parse("final(Y1) & final(Y3) & final(Y4) & final(Y5) & final(Y2)"))
    problem, _ = build_boolean_milp(m, cf, 20)  # 3 robots cannot end in 5 disjoint regions
    for lp_first in (True, False):
        assert solve(problem, SolveOptions(lp_first=lp_first)).status == MilpStatus.INFEASIBLE


def test_bad_solver_options():
    from petriplan.errors import InputError

    for kw in ({"time_limit_s": 0}, {"mip_rel_gap": 1.5}, {"threads": -1}, {"backend": "cplex"}):
        with pytest.raises(InputError):
            SolveOptions(**kw)


def test_highs_prints_nothing_on_stdout(tmp_path):
    import subprocess
    import sys

    code = (
        "from petriplan.solve.highs import new_highs; h = new_highs(); "
        "import sys; sys.stdout.write('ok')"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout == "ok"


def _tiny_problem():
    import scipy.sparse as sp

    from petriplan.solve import MilpProblem

    return MilpProblem(
        c=np.array([1.0, 2.0]),
        A=sp.csr_matrix(np.array([[1.0, 1.0]])),
        row_lower=np.array([1.0]),
        row_upper=np.array([np.inf]),
        col_lower=np.zeros(2),
        col_upper=np.ones(2),
        integrality=np.array([True, False]),
    )


def test_scipy_refuses_threads_rather_than_ignoring_them():
    from petriplan.errors import InputError

    problem = _tiny_problem()
    with pytest.raises(InputError, match="`threads`") as err:
        solve(problem, SolveOptions(backend="scipy", threads=2))
    assert err.value.field == "threads"
    res = solve(problem, SolveOptions(backend="scipy"))  # threads unset: fine
    assert res.status == MilpStatus.OPTIMAL and res.objective == pytest.approx(1.0)


def test_malformed_problems_are_internal_errors():
    import scipy.sparse as sp

    from petriplan.errors import InternalError
    from petriplan.solve import MilpProblem
    from petriplan.solve.qp import solve_qp

    good = _tiny_problem()
    with pytest.raises(InternalError, match="columns"):
        MilpProblem(
            good.c[:1],
            good.A,
            good.row_lower,
            good.row_upper,
            good.col_lower[:1],
            good.col_upper[:1],
            good.integrality[:1],
        )
    with pytest.raises(InternalError, match="row_upper"):
        MilpProblem(
            good.c,
            good.A,
            good.row_lower,
            np.ones(2),
            good.col_lower,
            good.col_upper,
            good.integrality,
        )
    with pytest.raises(InternalError, match="continuous"):
        solve_qp(good, sp.identity(2))
    with pytest.raises(InternalError, match="Hessian"):
        solve_qp(good.relaxed(), sp.identity(3))


def test_backends_never_import_the_dispatcher():
    """problem.py holds the shared types: the back-ends import it, not solve/milp.py (no cycle)."""
    import ast
    import pathlib

    import petriplan.solve as pkg

    root = pathlib.Path(pkg.__file__).parent
    for name in ("highs.py", "scipy_backend.py", "qp.py", "problem.py"):
        tree = ast.parse((root / name).read_text())
        imported = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
        assert "petriplan.solve.milp" not in imported, name
