"""The numerical core of waypoint optimisation: the corridor as a chain of convex sets, the
LP/QP objectives on HiGHS, and the barrier method (with its weak-duality certificate) for the
true Euclidean length.  Used by :mod:`petriplan.paths.optimize`."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import scipy.linalg
import scipy.sparse as sp

from petriplan.errors import InternalError

if TYPE_CHECKING:
    from petriplan.paths.corridor import Corridor

GAP = 1e-10  # euclid: relative duality gap at which the barrier method stops


class Chain:
    """The corridor in normalised coordinates (origin at the start, unit = the scale), with every
    set padded to ``b`` variables (padding variables are pinned to 0)."""

    def __init__(self, corridor: Corridor):
        sets = corridor.sets
        self.n = n = len(sets)
        self.d = d = corridor.dim
        self.shift = sets[0].origin.copy()
        self.unit = corridor.scale if corridor.scale > 0 else 1.0
        self.k = np.array([s.k for s in sets])
        self.b = b = max(1, int(self.k.max()))
        mmax = max(1, max(len(s.h) for s in sets))
        self.O = np.array([(s.origin - self.shift) / self.unit for s in sets])
        self.U = np.zeros((n, d, b))
        self.G = np.zeros((n, mmax, b))
        self.H = np.ones((n, mmax))
        self.real_rows = np.zeros((n, mmax), dtype=bool)
        self.vertices = []
        for j, s in enumerate(sets):
            kj, mj = s.k, len(s.h)
            self.U[j, :, :kj] = s.basis
            self.G[j, :mj, :kj] = s.G
            self.H[j, :mj] = s.h / self.unit
            self.real_rows[j, :mj] = True
            v = np.zeros((max(len(s.vertices), 1), b))
            if kj:
                v[:, :kj] = s.vertices / self.unit
            self.vertices.append(v)
        self.pad = np.zeros((n, b), dtype=bool)
        for j in range(n):
            self.pad[j, self.k[j] :] = True
        self.m_linear = int(self.real_rows.sum())

    def points(self, Y: np.ndarray) -> np.ndarray:
        return self.O + np.einsum("jdb,jb->jd", self.U, Y)

    def denormalise(self, X: np.ndarray) -> np.ndarray:
        return X * self.unit + self.shift

    def clip(self, Y: np.ndarray) -> np.ndarray:
        """Pull every waypoint toward its midpoint until it satisfies its set's rows."""
        Y = np.where(self.pad, 0.0, Y)
        Gy = np.einsum("jmb,jb->jm", self.G, Y)
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(Gy > self.H, self.H / Gy, 1.0)
        lam = np.clip(ratio.min(axis=1), 0.0, 1.0)
        return Y * lam[:, None]

    # -- the sparse linear map y -> z (segment vectors) for the LP/QP objectives ----------
    def variables(self) -> tuple[np.ndarray, int]:
        """Column of every real variable (n, b), -1 for padding; and their number."""
        col = -np.ones((self.n, self.b), dtype=np.int64)
        real = ~self.pad
        col[real] = np.arange(int(real.sum()))
        return col, int(real.sum())

    def segment_map(self) -> tuple[sp.csr_matrix, np.ndarray]:
        """``z = w + Z y``: the segment vectors ((n - 1) d) as an affine map of the variables."""
        col, nv = self.variables()
        rows, cols, vals = [], [], []
        for j in range(self.n - 1):
            for side, sign in ((j + 1, 1.0), (j, -1.0)):
                for p in range(self.k[side]):
                    for c in range(self.d):
                        if self.U[side, c, p] != 0.0:
                            rows.append(j * self.d + c)
                            cols.append(col[side, p])
                            vals.append(sign * self.U[side, c, p])
        Z = sp.csr_matrix((vals, (rows, cols)), shape=((self.n - 1) * self.d, nv))
        w = (self.O[1:] - self.O[:-1]).ravel()
        return Z, w

    def set_rows(self) -> tuple[sp.csr_matrix, np.ndarray]:
        """``A y <= u``: every set's rows."""
        col, nv = self.variables()
        rows, cols, vals, rhs = [], [], [], []
        r = 0
        for j in range(self.n):
            for i in np.flatnonzero(self.real_rows[j]):
                for p in range(self.k[j]):
                    if self.G[j, i, p] != 0.0:
                        rows.append(r)
                        cols.append(col[j, p])
                        vals.append(self.G[j, i, p])
                rhs.append(self.H[j, i])
                r += 1
        return sp.csr_matrix((vals, (rows, cols)), shape=(r, nv)), np.asarray(rhs, dtype=float)

    def unpack(self, x: np.ndarray) -> np.ndarray:
        col, _ = self.variables()
        Y = np.zeros((self.n, self.b))
        real = col >= 0
        Y[real] = x[col[real]]
        return Y


def _dual_bound(chain: Chain, u: np.ndarray) -> float:
    """The certificate: for multipliers ``u`` (n - 1, d) with norms at most 1, every path
    through the sets is at least ``sum_j min_{x in S_j} x . (u_{j-1} - u_j)`` long (weak
    duality: ``|z| >= u . z``, summed by parts, each point minimised over its set's corners)."""
    norms = np.linalg.norm(u, axis=1)
    u = u / np.maximum(norms, 1.0)[:, None]
    g = np.zeros((chain.n, chain.d))
    g[:-1] -= u
    g[1:] += u
    bound = float(np.einsum("jd,jd->", chain.O, g))
    for j in range(chain.n):
        if chain.k[j]:
            bound += float((chain.vertices[j] @ (chain.U[j].T @ g[j])).min())
    return bound


def refine_dual(chain: Chain, X: np.ndarray, u0: np.ndarray) -> float:
    """A tighter certificate at the (polished) path ``X``: ``u = z/|z|`` on its segments, and
    on every run of zero-length segments (the path bending at a vertex several sets share)
    the multipliers that maximise the bound, found by SLSQP on the small concave problem
    (the barrier's multipliers elsewhere, or ``z/|z|``, whichever bound is higher)."""
    z = np.diff(X, axis=0)
    rho = np.linalg.norm(z, axis=1)
    short = rho <= 1e-7
    return max(
        _cluster_dual(chain, short, u0),
        _cluster_dual(
            chain, short, np.where(short[:, None], u0, z / np.maximum(rho, 1e-300)[:, None])
        ),
    )


def _cluster_dual(chain: Chain, short: np.ndarray, u: np.ndarray) -> float:
    """The bound with the multipliers of every run of ``short`` segments optimised."""
    u = u.copy()
    j = 0
    while j < len(u):
        if not short[j]:
            j += 1
            continue
        b = j
        while b + 1 < len(u) and short[b + 1]:
            b += 1
        u = _optimise_run(chain, u, j, b)
        j = b + 1
    return _dual_bound(chain, u)


def _optimise_run(chain: Chain, u: np.ndarray, first: int, last: int) -> np.ndarray:
    """Multipliers of segments ``first..last`` that maximise the bound (points ``first`` to
    ``last + 1`` see them): ``max sum_p w_p`` s.t. ``w_p <= x . g_p`` at every corner x of
    point p's set, ``|u_i| <= 1``; SLSQP on the variables ``(u_first..u_last, w)``."""
    from scipy.optimize import minimize

    d = chain.d
    free = np.arange(first, last + 1)
    points = np.arange(first, last + 2)
    nf = len(free)
    corners = [
        np.atleast_2d(chain.O[p] + (chain.vertices[p] @ chain.U[p].T if chain.k[p] else 0.0))
        for p in points
    ]

    def multipliers(v: np.ndarray) -> np.ndarray:
        uu = u.copy()
        uu[free] = v[: nf * d].reshape(nf, d)
        return uu

    def g(uu: np.ndarray, p: int) -> np.ndarray:
        return np.asarray((uu[p - 1] if p > 0 else 0.0) - (uu[p] if p < len(uu) else 0.0))

    def bounds_ok(v: np.ndarray) -> np.ndarray:
        uu = multipliers(v)
        rows = [
            cs @ g(uu, int(p)) - v[nf * d + i]
            for i, (p, cs) in enumerate(zip(points, corners, strict=True))
        ]
        return np.concatenate(rows)

    def in_ball(v: np.ndarray) -> np.ndarray:
        w = v[: nf * d].reshape(nf, d)
        return 1.0 - np.einsum("ij,ij->i", w, w)

    v0 = np.r_[u[free].ravel(), np.zeros(len(points))]
    uu = multipliers(v0)
    v0[nf * d :] = [
        float((cs @ g(uu, int(p))).min()) for p, cs in zip(points, corners, strict=True)
    ]
    res = minimize(
        lambda v: -float(v[nf * d :].sum()),
        v0,
        method="SLSQP",
        constraints=[{"type": "ineq", "fun": bounds_ok}, {"type": "ineq", "fun": in_ball}],
        options={"maxiter": 200, "ftol": 1e-15},
    )
    return multipliers(res.x) if np.all(np.isfinite(res.x)) else u


def solve_linear(chain: Chain, objective: str) -> np.ndarray:
    """``l1`` or ``linf`` (LP) and ``l2sq`` (QP) on HiGHS; returns Y."""
    from petriplan.solve import MilpProblem, MilpStatus, SolveOptions, solve

    Z, w = chain.segment_map()
    A_set, u_set = chain.set_rows()
    nv = Z.shape[1]
    nz = Z.shape[0]
    m = A_set.shape[0]
    if objective == "l2sq":
        from petriplan.solve.qp import solve_qp

        problem = MilpProblem(
            c=2.0 * (Z.T @ w),
            A=A_set,
            row_lower=np.full(m, -np.inf),
            row_upper=u_set,
            col_lower=np.full(nv, -np.inf),
            col_upper=np.full(nv, np.inf),
            integrality=np.zeros(nv, dtype=bool),
            offset=float(w @ w),
        )
        res = solve_qp(problem, 2.0 * (Z.T @ Z))
    else:
        if objective == "l1":
            na = nz
            W = sp.identity(nz, format="csr")
        else:  # linf: one bound per segment
            na = chain.n - 1
            W = sp.csr_matrix(
                (np.ones(nz), (np.arange(nz), np.repeat(np.arange(na), chain.d))), shape=(nz, na)
            )
        # z - W a <= 0 and -z - W a <= 0, i.e.  Z y - W a <= -w,  -Z y - W a <= w
        A = sp.vstack(
            [
                sp.hstack([Z, -W]),
                sp.hstack([-Z, -W]),
                sp.hstack([A_set, sp.csr_matrix((m, na))]),
            ],
            format="csr",
        )
        rows = A.shape[0]
        problem = MilpProblem(
            c=np.r_[np.zeros(nv), np.ones(na)],
            A=A,
            row_lower=np.full(rows, -np.inf),
            row_upper=np.r_[-w, w, u_set],
            col_lower=np.r_[np.full(nv, -np.inf), np.zeros(na)],
            col_upper=np.full(nv + na, np.inf),
            integrality=np.zeros(nv + na, dtype=bool),
        )
        res = solve(problem, SolveOptions(lp_first=False))
    if res.status != MilpStatus.OPTIMAL or res.x is None:
        raise InternalError(f"the {objective} waypoint problem was not solved: {res.message}")
    return chain.clip(chain.unpack(res.x[:nv]))


def _barrier_terms(z: np.ndarray, t: float):
    """The cone barrier with its epigraph variable minimised out: value (up to a constant),
    gradient ``t z / r`` and Hessian ``t/r I - t^2/(r^2 S) z z'`` of every segment."""
    rho2 = np.einsum("ij,ij->i", z, z)
    S = np.sqrt(1.0 + t * t * rho2)
    r = (1.0 + S) / t
    value = (1.0 + S) - np.log1p(S)
    grad = (t / r)[:, None] * z
    d = z.shape[1]
    M = (t / r)[:, None, None] * np.eye(d)[None] - (t * t / (r * r * S))[:, None, None] * (
        z[:, :, None] * z[:, None, :]
    )
    return value, grad, M, r


def _barrier_change(z, dz, s, ds, real, t: float) -> float:
    """F(Y + step) - F(Y) for segment vectors ``z`` changing by ``dz`` and slacks ``s`` by
    ``-ds``, computed from the changes (no cancellation between two large values)."""
    rho2 = np.einsum("ij,ij->i", z, z)
    S = np.sqrt(1.0 + t * t * rho2)
    d_rho2 = np.einsum("ij,ij->i", dz, 2.0 * z + dz)
    S_new = np.sqrt(np.maximum(1.0 + t * t * (rho2 + d_rho2), 1.0))
    dS = t * t * d_rho2 / (S_new + S)
    cone = dS - np.log1p(dS / (1.0 + S))
    with np.errstate(divide="ignore", invalid="ignore"):
        frac = np.where(real, -ds / np.where(real, s, 1.0), 0.0)
    if np.any(frac <= -1.0):
        return np.inf
    return float(cone.sum() - np.log1p(frac).sum())


class _Banded:
    """Assembles the block-tridiagonal Newton matrix into LAPACK's upper banded form."""

    def __init__(self, n: int, b: int):
        self.n, self.b = n, b
        self.N = n * b
        self.u = 2 * b - 1
        ii, jj = [], []
        for p in range(b):
            for q in range(p, b):
                ii.append(p)
                jj.append(q)
        self.dp, self.dq = np.array(ii), np.array(jj)
        ep, eq = np.meshgrid(np.arange(b), np.arange(b), indexing="ij")
        self.ep, self.eq = ep.ravel(), eq.ravel()
        blocks = np.arange(n)[:, None] * b
        self.d_rows = (blocks + self.dp).ravel()
        self.d_cols = (blocks + self.dq).ravel()
        blocks1 = np.arange(n - 1)[:, None] * b
        self.e_rows = (blocks1 + self.ep).ravel()
        self.e_cols = (blocks1 + b + self.eq).ravel()

    def solve(self, D: np.ndarray, E: np.ndarray, rhs: np.ndarray) -> np.ndarray:
        """Solve the system (D diagonal blocks, E the blocks above them) by a Cholesky
        factorisation of its Jacobi-scaled banded form, refined twice on the residual."""
        ab = np.zeros((self.u + 1, self.N))
        ab[self.u + self.d_rows - self.d_cols, self.d_cols] = D[:, self.dp, self.dq].ravel()
        if self.n > 1:
            ab[self.u + self.e_rows - self.e_cols, self.e_cols] = E[:, self.ep, self.eq].ravel()
        diag = ab[self.u].copy()
        sc = 1.0 / np.sqrt(np.maximum(diag, 1e-300))
        # symmetric Jacobi scaling: A -> S A S (keeps the barrier's huge entries in check)
        for off in range(self.u + 1):
            shift = self.u - off
            ab[off, shift:] *= sc[shift:] * sc[: self.N - shift]
        factor = scipy.linalg.cholesky_banded(ab, check_finite=False)
        b = rhs.ravel()
        x = np.zeros(self.N)
        for _ in range(3):
            resid = b - self._multiply(D, E, x)
            x = x + sc * scipy.linalg.cho_solve_banded(
                (factor, False), resid * sc, check_finite=False
            )
        return x.reshape(self.n, self.b)

    def _multiply(self, D: np.ndarray, E: np.ndarray, x: np.ndarray) -> np.ndarray:
        X = x.reshape(self.n, self.b)
        out = np.einsum("jpq,jq->jp", D, X)
        if self.n > 1:
            out[:-1] += np.einsum("jpq,jq->jp", E, X[1:])
            out[1:] += np.einsum("jqp,jq->jp", E, X[:-1])
        return out.ravel()


def solve_euclid(chain: Chain):
    """The barrier method for ``min sum ||z_j||``; returns Y, a lower bound (normalised
    units), the multipliers behind it and the number of Newton steps."""
    n, b = chain.n, chain.b
    U, G, H, pad = chain.U, chain.G, chain.H, chain.pad
    real = chain.real_rows
    m_total = 2 * (n - 1) + chain.m_linear
    band = _Banded(n, b)
    Y = np.zeros((n, b))
    X = chain.points(Y)
    length0 = float(np.linalg.norm(np.diff(X, axis=0), axis=1).sum())
    t = m_total / max(length0, 1e-12)
    newton = 0
    best_Y, best_bound, best_len = Y.copy(), -np.inf, np.inf
    best_u = np.zeros((n - 1, chain.d))

    stalled = False
    for _outer in range(40):
        for _inner in range(80):
            X = chain.points(Y)
            z = np.diff(X, axis=0)
            _, gz, M, _ = _barrier_terms(z, t)
            s = H - np.einsum("jmb,jb->jm", G, Y)
            if np.any(s[real] <= 0):  # round-off: the slacks are below what doubles resolve
                stalled = True
                break
            inv = np.where(real, 1.0 / np.where(real, s, 1.0), 0.0)
            grad = np.einsum("jmb,jm->jb", G, inv)
            grad[1:] += np.einsum("jdb,jd->jb", U[1:], gz)
            grad[:-1] -= np.einsum("jdb,jd->jb", U[:-1], gz)
            D = np.einsum("jmp,jm,jmq->jpq", G, inv * inv, G)
            D[1:] += np.einsum("jdp,jde,jeq->jpq", U[1:], M, U[1:])
            D[:-1] += np.einsum("jdp,jde,jeq->jpq", U[:-1], M, U[:-1])
            E = -np.einsum("jdp,jde,jeq->jpq", U[:-1], M, U[1:])
            grad[pad] = 0.0
            idx = np.nonzero(pad)
            D[idx[0], idx[1], idx[1]] = 1.0
            try:
                step = band.solve(D, E, -grad)
            except np.linalg.LinAlgError:
                break
            step[pad] = 0.0
            dec = -float((grad * step).sum())
            newton += 1
            if not np.isfinite(dec) or dec <= 1e-9:
                break
            # backtracking from the full step (kept strictly feasible), judged on the change of
            # the barrier computed without cancellation (its values are ~t * length, and
            # round-off would swamp their difference at large t)
            Gd = np.einsum("jmb,jb->jm", G, step)
            with np.errstate(divide="ignore", invalid="ignore"):
                lim = np.where(real & (Gd > 0), s / Gd, np.inf)
            alpha = min(1.0, 0.99 * float(lim.min()))
            dz = np.diff(np.einsum("jdb,jb->jd", U, step), axis=0)
            while alpha > 1e-14:
                if _barrier_change(z, alpha * dz, s, alpha * Gd, real, t) <= -0.25 * alpha * dec:
                    break
                alpha *= 0.5
            else:
                break
            Y = Y + alpha * step
        # certificate: u_j = z_j / r_j has norm < 1 (see _dual_bound)
        X = chain.points(Y)
        z = np.diff(X, axis=0)
        _, _, _, r = _barrier_terms(z, t)
        u = z / r[:, None]
        bound = _dual_bound(chain, u)
        length = float(np.linalg.norm(z, axis=1).sum())
        if length - bound < best_len - best_bound:
            best_Y, best_bound, best_len, best_u = Y.copy(), bound, length, u
        if length - bound <= GAP * max(length, 1e-12) or m_total / t < 1e-14 or stalled:
            break
        t *= 100.0
    return best_Y, best_bound, best_u, newton
