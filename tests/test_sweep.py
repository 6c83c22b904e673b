"""``petriplan sweep`` and ``sweep-plot`` (issue 15, part 2): sweep files and mission templates,
runs in their own processes with time and memory limits, the process pool and a real Dask
LocalCluster giving the same table, and an interrupted sweep resumed without rerunning a
finished run.  Every sweep is run through the command line in a subprocess; the bounds on
waits are hang guards, not timings."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any, NamedTuple

import pytest

from petriplan.errors import InputError
from petriplan.sweep.config import load_sweep, parse_sweep, run_key
from petriplan.sweep.driver import TIMING_COLUMNS
from petriplan.sweep.missions import check_template, expand_mission
from petriplan.sweep.results import parts_dir, read_parts, read_table

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data"
SMALL = DATA / "sweep_small.yaml"
PETRIPLAN = [sys.executable, "-m", "petriplan"]


def _sweep(*args: Any, timeout: float = 600, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    return subprocess.run(
        [*PETRIPLAN, *map(str, args)],
        capture_output=True,
        text=True,
        timeout=timeout,
        cwd=cwd,
    )


def _comparable(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    return [{k: v for k, v in r.items() if k not in TIMING_COLUMNS} for r in rows]


# --- sweep files and templates (in this process) ------------------------------------------


def test_templates_expand_over_the_regions():
    regions = ("R1", "R2", "R3")
    assert expand_mission("visit-all", regions, 2) == "(R1 & R2 & R3)"
    assert expand_mission("end-each", regions[:1], 2) == "final(R1)"
    assert (
        expand_mission("{any:2 final($r)} & !{last}", regions, 2) == "(final(R1) | final(R2)) & !R3"
    )
    assert expand_mission("count(final({first})) >= {robots}", regions, 4) == (
        "count(final(R1)) >= 4"
    )
    assert expand_mission("{none $r@r1}", regions, 2) == "(!R1@r1 & !R2@r1 & !R3@r1)"
    assert expand_mission("{all $r} | {any $r}", (), 1) == "true | false"
    for bad in ("{every $r}", "{all R1}", "visit {all $r", "{all $r} & Q", ""):
        with pytest.raises(InputError):
            check_template(bad)


def test_axes_seeds_and_keys():
    doc = {
        "generator": {"kind": "random", "n_robots": {"from": 1, "to": 5, "step": 2}, "width": 8},
        "mission": ["visit-all", "end-each"],
        "planner": {"decomposition": ["triangular", "rectangular"]},
        "repeat": 3,
        "seed": 7,
    }
    sweep = parse_sweep(doc, "doc")
    assert sweep.axes == ("n_robots", "mission", "decomposition")
    assert sweep.values["n_robots"] == (1, 3, 5)
    runs = sweep.runs()
    assert len(runs) == sweep.n_runs == 3 * 2 * 2 * 3
    assert [r.seed for r in runs[:4]] == [7, 8, 9, 7]
    assert len({r.key for r in runs}) == len(runs)
    # a key is the hash of the parameters and the seed: the same in a new load
    again = parse_sweep(json.loads(json.dumps(doc)), "other")
    assert [r.key for r in again.runs()] == [r.key for r in runs]
    assert run_key("random", runs[0].params, runs[0].seed) == runs[0].key
    # the environment depends on the generator and the seed only: the decomposition axis
    # compares planners on the same environments
    a, b = runs[0], runs[3]  # triangular / rectangular, same point otherwise, seed 7
    assert a.params["decomposition"] != b.params["decomposition"] and a.seed == b.seed


def test_the_random_example_loads():
    sweep = load_sweep(ROOT / "examples" / "sweep_random.yaml")
    assert sweep.n_runs == 140 and sweep.values["n_robots"][-1] == 50


BAD_FILES = {
    "width": ("generator:\n  kind: random\n  width: [8, -1]\n", "generator.width[1]", 3),
    "kind": ("generator:\n  kind: lattice\n", "generator.kind", 2),
    "typo": ("generator: {kind: random}\nplaner: {}\n", "planer", 2),
    "mission": ("generator: {kind: random}\nmission: '{all R}'\n", "mission", 2),
    "mixed": (
        "generator: {kind: random}\nplanner:\n  collisions: [soft, hard]\n  k: 4\n",
        "planner.k",
        4,
    ),
    "map": ("generator: {kind: movingai, map: nowhere.map, agents: 3}\n", "generator.map", 1),
    "repeat": ("generator: {kind: random}\nrepeat: 0\n", "repeat", 2),
}


@pytest.mark.parametrize("case", sorted(BAD_FILES))
def test_bad_sweep_file_names_file_and_field(tmp_path, case):
    text, field, line = BAD_FILES[case]
    path = tmp_path / f"bad_{case}.yaml"
    path.write_text(text)
    with pytest.raises(InputError) as err:
        load_sweep(path)
    assert err.value.field == field and err.value.line == line, err.value


def test_bad_sweep_file_is_exit_2(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("generator:\n  kind: random\n  n_robots: [1, two]\n")
    res = _sweep("sweep", path, "--out", tmp_path / "r.parquet")
    assert res.returncode == 2, res.stderr
    assert str(path) in res.stderr and "generator.n_robots[1]" in res.stderr
    assert "Traceback" not in res.stderr
    assert not (tmp_path / "r.parquet").exists()
    res = _sweep("sweep", path, "--out", tmp_path / "r.txt")
    assert res.returncode == 2 and "--out" in res.stderr


# --- limits --------------------------------------------------------------------------------


@pytest.mark.parametrize("limit", ["memory", "timeout"])
def test_a_run_over_its_limit_is_recorded_and_the_sweep_goes_on(tmp_path, limit):
    out = tmp_path / f"{limit}.csv"
    res = _sweep("sweep", DATA / f"sweep_{limit}.yaml", "--out", out, "--csv", "--workers", 2)
    assert res.returncode == 0, res.stderr
    rows = read_table(out)
    assert [r["cell_size"] for r in rows] == [4.0, 0.25]
    small, big = rows
    assert small["status"] == "optimal" and small["verified"] is True
    assert big["status"] == limit, big
    assert big["error"]
    if limit == "timeout":
        assert big["wall_seconds"] >= 5 + 1  # killed only past its time and grace
    # the plots of a table with a planner axis (cell_size), cost ratios among them
    plots = tmp_path / "plots"
    res = _sweep("sweep-plot", out, "--out", plots)
    assert res.returncode == 0, res.stderr
    names = sorted(p.name for p in plots.iterdir())
    assert names == sorted(
        ["time_vs_cells.png", "time_vs_robots.png", "success_by_point.png", "cost_ratios.png"]
    )
    for p in plots.iterdir():
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_movingai_sweep_with_and_without_a_scen_file(tmp_path):
    rows = ["........", "..@@....", "..@@..@.", "......@.", "........"]
    (tmp_path / "tiny.map").write_text(
        "type octile\nheight 5\nwidth 8\nmap\n" + "\n".join(rows) + "\n"
    )
    agents = [(0, 0, 7, 4), (1, 0, 7, 3), (0, 4, 5, 0)]
    scen = "version 1\n" + "".join(
        f"0\ttiny.map\t8\t5\t{sx}\t{sy}\t{gx}\t{gy}\t1\n" for sx, sy, gx, gy in agents
    )
    (tmp_path / "tiny.scen").write_text(scen)
    (tmp_path / "s.yaml").write_text(
        "generator:\n  kind: movingai\n  map: tiny.map\n  scen: [tiny.scen, null]\n"
        "  agents: 3\n  select: first\nplanner:\n  method: [stages, time-expanded, tswap]\n"
    )
    res = _sweep("sweep", "s.yaml", "--out", "r.parquet", "-q", cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    table = read_table(tmp_path / "r.parquet")
    assert len(table) == 6
    for r in table:
        # TSWAP proves no optimality: feasible; the flows are optimal for their model
        assert r["status"] == ("feasible" if r["method"] == "tswap" else "optimal"), r
        assert r["verified"] is True
        assert r["robots"] == r["agents"] and r["cells"] == 34  # 40 cells, 6 blocked
    # the time-expanded flow's makespan is the shortest, on the same agents
    by = {(r["scen"], r["method"]): r["makespan"] for r in table}
    scen_files: tuple[str | None, ...] = ("tiny.scen", None)
    for scen_file in scen_files:
        for other in ("stages", "tswap"):
            assert by[(scen_file, "time-expanded")] <= by[(scen_file, other)]


# --- the process pool, Ctrl-C and restart, and Dask ---------------------------------------


class PoolRun(NamedTuple):
    interrupted_code: int
    interrupted_at: float
    parts_then: dict[str, dict[str, Any]]
    table_then: list[dict[str, Any]]
    resumed: subprocess.CompletedProcess
    parts_now: dict[str, dict[str, Any]]
    table: list[dict[str, Any]]


@pytest.fixture(scope="module")
def pool_run(tmp_path_factory) -> PoolRun:
    """The small sweep on the process pool, interrupted (SIGINT) once 10 runs are finished,
    then run again to the end."""
    out = tmp_path_factory.mktemp("pool") / "results.parquet"
    cmd = [*PETRIPLAN, "sweep", str(SMALL), "--workers", "2", "--out", str(out), "-q"]
    proc = subprocess.Popen(
        cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True
    )
    parts = parts_dir(out)
    stop = time.monotonic() + 300
    while len(list(parts.glob("*.json"))) < 10 and proc.poll() is None:
        assert time.monotonic() < stop, "no parts after 300 s"
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    interrupted_at = time.time()
    _, err = proc.communicate(timeout=120)
    assert "interrupted" in err, err
    parts_then, table_then = read_parts(parts), read_table(out)
    resumed = _sweep("sweep", SMALL, "--workers", 2, "--out", out)
    return PoolRun(
        proc.returncode,
        interrupted_at,
        parts_then,
        table_then,
        resumed,
        read_parts(parts),
        read_table(out),
    )


@pytest.mark.slow
def test_interrupted_sweep_resumes_without_rerunning(pool_run):
    n = load_sweep(SMALL).n_runs
    assert n >= 100
    assert pool_run.interrupted_code == 130
    done = pool_run.parts_then
    assert 10 <= len(done) < n
    # Ctrl-C loses no finished run: the table written then holds every part
    assert sorted(r["key"] for r in pool_run.table_then) == sorted(done)
    assert pool_run.resumed.returncode == 0, pool_run.resumed.stderr
    assert f"{len(done)} finished before, {n - len(done)} to run" in pool_run.resumed.stdout
    now = pool_run.parts_now
    assert len(now) == n and len(pool_run.table) == n
    # the finished runs were not run again: same process, same start; the others ran after
    for key, row in done.items():
        assert now[key] == row
        assert row["started"] < pool_run.interrupted_at
    fresh = [r for k, r in now.items() if k not in done]
    assert len(fresh) == n - len(done)
    assert all(r["started"] > pool_run.interrupted_at for r in fresh)
    assert len({r["pid"] for r in now.values()}) == n  # every run in its own process
    statuses = {r["status"] for r in pool_run.table}
    assert statuses == {"optimal", "infeasible"}  # 1 robot cannot end in 2 regions
    assert all(r["verified"] for r in pool_run.table if r["status"] == "optimal")


@pytest.mark.slow
def test_dask_cluster_gives_the_pool_table(pool_run, tmp_path):
    distributed = pytest.importorskip("distributed")
    out = tmp_path / "dask.parquet"
    with distributed.LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address=None,
    ) as cluster:
        res = _sweep("sweep", SMALL, "--scheduler", cluster.scheduler_address, "--out", out)
    assert res.returncode == 0, res.stderr
    table = read_table(out)
    assert len(table) == len(pool_run.table) >= 100
    assert list(table[0]) == list(pool_run.table[0])
    assert _comparable(table) == _comparable(pool_run.table)
    # the timing columns are there, and differ (other processes)
    assert all(r["pid"] is not None and r["wall_seconds"] > 0 for r in table)
