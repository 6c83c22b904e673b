"""Every specification class side by side with its baseline, in one run.

For LTL, regular expressions, omega-regular expressions and HOA automata: petriplan's Petri-net
planner against the transition-system x Büchi product (``--planner product``); for existential
CTL / CTL* missions: the Petri-net planner of their path formula against the labelling model
checker's witness on the team's Kripke structure (and for universal CTL formulas the model
checker alone, by team size); for MITL: the time-expanded MILP against the time-expanded
product search on the same grid (``--planner product``).  Missions on the shipped seed example
and on random maps with 1 to 10 robots.

Every measurement runs in its own process.  *s* is the planner's own time (the decomposition,
the automaton's translation and the verification are outside it, and the same for both sides);
*cost* the travelled distance of the verified plan (prefix + one period of a cycle).  *agree*:
both feasible or both infeasible; *speed-up*: baseline time / petriplan time (at a cap: the
time the baseline ran before it stopped, a lower bound).

    python bench/temporal_classes.py [--quick] [--no-write] [--baseline-time S]
"""

from __future__ import annotations

from pathlib import Path

from _results import bench_parser, machine, run_worker, served_worker, table, update_section
from ltl import _scenario as scenario_of

ROOT = Path(__file__).resolve().parent.parent

SEED = {"kind": "file", "file": "seed.yaml"}
TEAMS = [1, 2, 3, 5, 10]
#: random maps (width x height in cells of 1 m) for the family rows
FAMILY = [(10, 10), (20, 10)]

#: (class, label, option, text on the seed, text on the random maps)
MISSIONS = [
    ("LTL", "visit A then B, never C", "ltl", "F (Y1 & F Y3) & G !Y2", "F (R1 & F R2) & G !R3"),
    (
        "regex",
        "visit A then B, never C",
        "regex",
        "[!Y2]* ; Y1 ; [!Y2]* ; Y3",
        "[!R3]* ; R1 ; [!R3]* ; R2",
    ),
    (
        "omega-regex",
        "the issue's example",
        "omega_regex",
        "(!Y2)* Y1 ((Y3 | Y4) (!Y2)*)^w",
        "(!R3)* R1 ((R2 | R1) (!R3)*)^w",
    ),
    (
        "omega-regex",
        "A and B again and again",
        "omega_regex",
        "(.* ; Y1 ; .* ; Y3)^w",
        "(.* ; R1 ; .* ; R2)^w",
    ),
    ("HOA", "examples/mission.hoa", "buchi", "examples/mission.hoa", None),
]
CTL_MISSIONS = [
    ("CTL", "E[!Y2 U Y1]", False, "E[!R3 U R1]"),
    ("CTL*", "E (F Y3 & G !Y2)", True, "E (F R2 & G !R3)"),
]
CTL_CHECKS = [("CTL", "AG EF Y1", False), ("CTL*", "AG E (F G Y3)", True)]
MITL_MISSIONS = [
    (
        "MITL",
        "reach A by a deadline, avoid C meanwhile",
        "F[0,40] Y1 & G[0,60] !Y2",
        "F[0,30] R1 & G[0,40] !R3",
    ),
    ("MITL", "stay 5 s in B by a deadline", "F[0,60] (Y3 & G[0,5] Y3)", "F[0,40] (R2 & G[0,5] R2)"),
]


# --------------------------------------------------------------------------------------------
# worker: one measurement in a fresh process


def _metrics(plan) -> tuple[float | None, float | None]:
    st = plan.stats
    m = getattr(st, "metrics", None)
    cyc = getattr(st, "cycle", None)
    dist = None if m is None else m.distance
    return dist, (None if cyc is None else cyc.distance)


def _length(paths) -> float:
    import numpy as np

    return float(sum(np.linalg.norm(np.diff(np.asarray(p), axis=0), axis=1).sum() for p in paths))


def _temporal(spec: dict, sc) -> dict:
    from petriplan.pipeline.temporal import plan_temporal

    mission = {spec["option"]: spec["text"]}
    if spec["option"] == "buchi":
        mission = {"buchi": str(ROOT / spec["text"])}
    options = {"planner": spec["planner"], "time_limit_s": spec["time_limit"]}
    if spec["planner"] == "product":
        options["max_states"] = spec["max_states"]
    r = plan_temporal(sc, **mission, **options)
    dist, cyc = _metrics(r.plan)
    return {
        "status": r.plan.status.value,
        "seconds": r.timings["plan_seconds"],
        "distance": dist,
        "cycle_distance": cyc,
        "cells": r.decomposition.n_cells,
        "message": r.plan.message,
    }


def _ctl(spec: dict, sc) -> dict:
    from petriplan.pipeline.branching import check_ctl, plan_ctl

    if spec["planner"] == "petri":
        r = plan_ctl(sc, spec["text"], star=spec["star"], time_limit_s=spec["time_limit"])
        seconds = r.ltl.timings["plan_seconds"] if r.ltl is not None else None
    else:
        r = check_ctl(
            sc,
            spec["text"],
            star=spec["star"],
            max_states=spec["max_states"],
            time_limit_s=spec["time_limit"],
        )
        seconds = sum(r.timings.get(k, 0.0) for k in ("kripke_seconds", "check_seconds"))
    dist, cyc = _metrics(r.plan)
    if dist is None and r.paths is not None:  # the model checker's witness: its polylines
        dist, cyc = _length(r.paths), _length(r.cycle_paths or ())
    kripke = None if r.team is None else r.team.kripke.n_states
    return {
        "status": r.plan.status.value,
        "holds": r.holds,
        "seconds": seconds,
        "distance": dist,
        "cycle_distance": cyc,
        "cells": r.decomposition.n_cells,
        "kripke_states": kripke,
        "message": r.plan.message,
    }


def _mitl(spec: dict, sc) -> dict:
    from petriplan.pipeline.mitl import plan_mitl

    r = plan_mitl(
        sc,
        spec["text"],
        planner=spec["planner"],
        time_limit_s=spec["time_limit"],
        **({"max_states": spec["max_states"]} if spec["planner"] == "product" else {}),
    )
    st = r.plan.stats
    return {
        "status": r.plan.status.value,
        "seconds": st.seconds,
        "distance": st.metrics.distance if st.metrics is not None else None,
        "cycle_distance": None,
        "cells": r.decomposition.n_cells,
        "steps": getattr(st, "steps", None),
        "message": r.plan.message,
    }


def worker(spec: dict) -> dict:
    sc = scenario_of(spec["scenario"])
    if spec["mode"] == "temporal":
        return _temporal(spec, sc)
    if spec["mode"] == "ctl":
        return _ctl(spec, sc)
    return _mitl(spec, sc)


def measure(spec: dict, timeout: float) -> dict:
    return run_worker(__file__, spec, timeout)


# --------------------------------------------------------------------------------------------
# driver

DONE = ("optimal", "feasible", "infeasible")


def _s(x) -> str:
    if x is None:
        return "-"
    return f"{x:.4f}" if x < 1 else f"{x:.2f}"


def _cost(r: dict) -> str:
    if r.get("status") not in ("optimal", "feasible"):
        return r.get("status", "-").split(":")[0]
    d = r.get("distance")
    if d is None:
        return "-"
    c = r.get("cycle_distance")
    return f"{d:.2f}" if not c else f"{d:.2f} + {c:.2f}"


def _ratio(r: float) -> str:
    """A speed-up: two digits below 10 (0.25x: the baseline was 4 times faster)."""
    return f"{r:.2g}x" if r < 10 else f"{r:,.0f}x"


def _row(cls, label, inst, robots, base, mine) -> list:
    agree, speed = "-", "-"
    ok_b, ok_m = base.get("status") in DONE, mine.get("status") in DONE
    if ok_b and ok_m:
        same = (base["status"] == "infeasible") == (mine["status"] == "infeasible")
        agree = "yes" if same else "NO"
    if ok_m and mine.get("seconds"):
        if ok_b and base.get("seconds") is not None:
            speed = _ratio(base["seconds"] / mine["seconds"])
        elif base.get("status", "").startswith(("limit", "timeout")) and base.get("seconds"):
            speed = f"> {_ratio(base['seconds'] / mine['seconds'])} (cap)"
    return [
        cls,
        label,
        inst,
        mine.get("cells", base.get("cells", "-")),
        robots,
        base.get("status", "-").split(":")[0],
        _s(base.get("seconds")),
        mine.get("status", "-").split(":")[0],
        _s(mine.get("seconds")),
        _cost(base),
        _cost(mine),
        agree,
        speed,
    ]


def _instances(quick: bool) -> list[tuple[str, dict, int]]:
    teams = [1, 2, 3] if quick else TEAMS
    out = [("seed", {**SEED, "robots": n}, n) for n in teams]
    for w, h in FAMILY[:1] if quick else FAMILY:
        for n in teams:
            out.append(
                (f"random {w}x{h}", {"kind": "random", "size": [w, h], "seed": 1, "robots": n}, n)
            )
    return out


class _Runner:
    """Runs petriplan and the baseline on every instance; stops the baseline on an instance
    family after its first cap (a larger team only costs more)."""

    def __init__(self, args) -> None:
        self.args = args
        self.rows: list[list] = []
        self.capped: set[tuple[str, str, str]] = set()

    def pair(self, cls, label, inst, n, mine_spec, base_spec) -> None:
        key = (cls, label, inst)
        timeout = self.args.baseline_time + 60
        mine = measure(mine_spec, timeout)
        if key in self.capped:
            base = {"status": "not run (capped at fewer robots)"}
        else:
            base = measure(base_spec, timeout)
            if base.get("status", "").startswith(("limit", "timeout")):
                self.capped.add(key)
        self.rows.append(_row(cls, label, inst, n, base, mine))
        print(" | ".join(str(x) for x in self.rows[-1]), flush=True)


def _common(args) -> dict:
    return {"time_limit": args.baseline_time, "max_states": args.max_states}


def run_all(args) -> list[list]:
    run = _Runner(args)
    common = _common(args)
    for inst, scen, n in _instances(args.quick):
        seed = inst == "seed"
        for cls, label, option, text, family_text in MISSIONS:
            t = text if seed else family_text
            if t is None:
                continue
            spec = {"mode": "temporal", "scenario": scen, "option": option, "text": t, **common}
            run.pair(
                cls, label, inst, n, {**spec, "planner": "petri"}, {**spec, "planner": "product"}
            )
        for cls, text, star, family_text in CTL_MISSIONS:
            t = text if seed else family_text
            spec = {"mode": "ctl", "scenario": scen, "text": t, "star": star, **common}
            run.pair(cls, t, inst, n, {**spec, "planner": "petri"}, {**spec, "planner": "product"})
        for cls, label, text, family_text in MITL_MISSIONS:
            t = text if seed else family_text
            spec = {"mode": "mitl", "scenario": scen, "text": t, **common}
            run.pair(
                cls, label, inst, n, {**spec, "planner": "petri"}, {**spec, "planner": "product"}
            )
    return run.rows


def check_rows(args) -> list[list]:
    """Universal CTL / CTL* formulas: the model checker alone, by team size."""
    rows = []
    for cls, text, star in CTL_CHECKS:
        for n in [1, 2, 3] if args.quick else [1, 2, 3, 4]:
            spec = {
                "mode": "ctl",
                "scenario": {**SEED, "robots": n},
                "text": text,
                "star": star,
                "planner": "product",
                **_common(args),
            }
            r = measure(spec, args.baseline_time + 60)
            holds = {True: "holds", False: "does not hold", None: "-"}[r.get("holds")]
            rows.append(
                [
                    cls,
                    text,
                    n,
                    r.get("kripke_states") or "-",
                    r.get("status", "-").split(":")[0],
                    holds,
                    _s(r.get("seconds")),
                ]
            )
            print(" | ".join(str(x) for x in rows[-1]), flush=True)
    return rows


HEADERS = [
    "class",
    "mission",
    "instance",
    "cells",
    "robots",
    "baseline",
    "baseline s",
    "petriplan",
    "petriplan s",
    "baseline cost",
    "petriplan cost",
    "agree",
    "speed-up",
]


def _code(text: str | None) -> str:
    return "-" if text is None else "`" + text.replace("|", "\\|") + "`"


def _legend() -> list[list[str]]:
    rows = [[c, label, _code(t), _code(ft)] for c, label, _, t, ft in MISSIONS]
    rows += [[c, _code(t), _code(t), _code(ft)] for c, t, _, ft in CTL_MISSIONS]
    rows += [[c, label, _code(t), _code(ft)] for c, label, t, ft in MITL_MISSIONS]
    return rows


def main() -> None:
    p = bench_parser(60.0)
    p.add_argument("--max-states", type=int, default=5_000_000)
    args = p.parse_args()
    if served_worker(args, worker):
        return
    rows = run_all(args)
    checks = check_rows(args)
    body = (
        f"{machine()}  Baselines stop at {args.baseline_time:g} s or {args.max_states:,} "
        "states (then 'limit' and the speed-up is a lower bound); after a cap the larger teams "
        "of that family are not run.  *s*: the planner's own time; *cost*: travelled distance "
        "(prefix + one period).  MITL: both on the same grid (`dt` and horizon of the "
        "planner's defaults), the baseline exact on it for its fragment.\n\n"
        + table(HEADERS, rows)
        + "\n\nUniversal formulas (`petriplan check`: the labelling algorithm on the team's "
        "Kripke structure):\n\n"
        + table(["class", "formula", "robots", "Kripke states", "status", "answer", "s"], checks)
        + "\n"
    )
    body += (
        "\nThe missions (A, B, C are Y1, Y3, Y2 on the seed and R1, R2, R3 on the random "
        "maps):\n\n" + table(["class", "mission", "on the seed", "on the random maps"], _legend())
    )
    print(body)
    if not args.no_write:
        update_section(
            "temporal_classes",
            "## Specification classes side by side (`bench/temporal_classes.py`)\n\n" + body,
        )


if __name__ == "__main__":
    main()
