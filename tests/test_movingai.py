"""MovingAI import (.map, .scen), agent selection and the ``petriplan movingai`` command."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from petriplan.cli import main
from petriplan.errors import InputError, ScenarioError
from petriplan.io.movingai import parse_map, parse_scen, read_map, read_scen, select_agents
from petriplan.io.plan_json import read_plan
from petriplan.petri.conflicts import check_grid_paths
from petriplan.petri.grid import Grid

DATA = Path(__file__).resolve().parent / "data" / "movingai"

# 6 columns x 4 rows; (x=2, y=0..2) is a wall with a gap at y=3; G and S are free
TINY = """type octile
height 4
width 6
map
..T...
.G@.S.
..T...
......
"""


def scen_text(agents, w=6, h=4, version=True):
    lines = ["version 1"] if version else []
    for sx, sy, gx, gy in agents:
        lines.append(f"0\ttiny.map\t{w}\t{h}\t{sx}\t{sy}\t{gx}\t{gy}\t1.0")
    return "\n".join(lines) + "\n"


def write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return str(p)


# --------------------------------------------------------------------------------------------
# .map


def test_map_cells_numbering_centres_and_neighbours():
    gmap = parse_map(TINY, "tiny.map")
    assert (gmap.width, gmap.height, gmap.n_cells, gmap.name) == (6, 4, 21, "tiny.map")
    g = Grid(gmap.free)
    assert (g.width, g.height, g.n_cells) == (6, 4, 21)
    assert not g.free[0, 2] and not g.free[1, 2] and g.free[1, 1] and g.free[1, 4]
    # row-major numbering from the first line
    assert g.cell_of[0, 0] == 0 and g.cell_of[0, 3] == 2 and g.cell_of[1, 0] == 5
    assert list(g.rows_cols[5]) == [1, 0]
    assert list(g.centres[2]) == [3.5, 0.5]  # column 3, row 0
    pairs = {tuple(sorted(map(int, p))) for p in g.pairs}
    assert (0, 1) in pairs and (1, 2) not in pairs  # the wall at column 2
    assert len(pairs) == len(g.pairs)
    # every pair is side-adjacent
    rc = g.rows_cols
    d = np.abs(rc[g.pairs[:, 0]] - rc[g.pairs[:, 1]]).sum(axis=1)
    assert (d == 1).all()
    m = g.team_model([0, 5])
    assert m.n_places == 21 and m.n_transitions == 2 * len(g.pairs) and (m.w == 1).all()
    assert list(g.cells_at([[0, 0], [2, 0], [9, 9]])) == [0, -1, -1]


@pytest.mark.parametrize(
    ("text", "line", "needle"),
    [
        ("type octile\nheight 2\nwidth 2\n", None, "no 'map' line"),
        ("type octile\nheight 2\nwidth 2\n..\n..\n", 4, "expected a header line"),
        ("type octile\nwidth 2\nmap\n..\n", None, "no 'height'"),
        ("type octile\nheight x\nwidth 2\nmap\n..\n", 2, "whole number"),
        ("type octile\nheight 2\nwidth 2\nmap\n..\n", 6, "but 1 grid lines follow"),
        ("type octile\nheight 2\nwidth 3\nmap\n...\n..\n", 6, "row 1 has 2 characters"),
        ("type octile\nheight 1\nwidth 3\nmap\n.x.\n", 5, "unknown map character 'x' at column 1"),
        ("type octile\nheight 1\nwidth 2\nmap\n@T\n", None, "no free cell"),
        ("type octile\nsize 3\nmap\n", 2, "expected a header line"),
    ],
)
def test_map_errors_name_the_line(text, line, needle):
    with pytest.raises(ScenarioError) as err:
        parse_map(text, "bad.map")
    assert needle in str(err.value)
    assert err.value.line == line and err.value.source == "bad.map"


def test_read_map_file_errors(tmp_path):
    with pytest.raises(ScenarioError, match="file not found"):
        read_map(tmp_path / "missing.map")
    p = tmp_path / "bin.map"
    p.write_bytes(b"type octile\nheight 1\nwidth 1\nmap\n\xff\n")
    with pytest.raises(ScenarioError, match="not ASCII"):
        read_map(p)


# --------------------------------------------------------------------------------------------
# .scen


def test_scen_fields_and_checks():
    g = parse_map(TINY, "tiny.map")
    s = parse_scen(scen_text([(0, 0, 5, 3), (1, 1, 4, 1)]), "t.scen", g)
    assert s.n_agents == 2 and list(s.lines) == [2, 3]
    assert s.start_xy.tolist() == [[0, 0], [1, 1]] and s.goal_xy.tolist() == [[5, 3], [4, 1]]
    # spaces instead of tabs, no version line
    s2 = parse_scen("0 tiny.map 6 4 0 0 5 3 1.5\n", "t.scen", g)
    assert s2.optimal_length[0] == 1.5 and s2.lines[0] == 1


@pytest.mark.parametrize(
    ("text", "line", "needle"),
    [
        ("version 1\n0\ttiny.map\t6\t4\t0\t0\t5\n", 2, "expected 9 fields"),
        ("version 1\n0\ttiny.map\t6\t4\ta\t0\t5\t3\t1\n", 2, "start_x must be a whole number"),
        ("version 1\n0\ttiny.map\t6\t4\t0\t0\t5\t3\tz\n", 2, "optimal_length"),
        ("version 1\n0\ttiny.map\t7\t4\t0\t0\t5\t3\t1\n", 2, "7 x 4"),
        ("version 1\n0\ttiny.map\t6\t4\t2\t0\t5\t3\t1\n", 2, "start (x=2, y=0) is a blocked cell"),
        ("version 1\n0\ttiny.map\t6\t4\t0\t0\t6\t3\t1\n", 2, "goal (x=6, y=3) is outside"),
        ("version 1\n", None, "no agents"),
        ("0\ttiny.map\t6\t4\t0\t0\t5\t3\t1\nversion 1\n", 2, "'version' line after"),
    ],
)
def test_scen_errors_name_the_line(text, line, needle):
    g = parse_map(TINY, "tiny.map")
    with pytest.raises(ScenarioError) as err:
        parse_scen(text, "bad.scen", g)
    assert needle in str(err.value) and err.value.line == line


def test_select_first_agents_and_duplicates():
    g = parse_map(TINY, "tiny.map")
    s = parse_scen(scen_text([(0, 0, 5, 3), (1, 1, 4, 1), (0, 0, 5, 0)]), "t.scen", g)
    st, gl = select_agents(s, g, 2)
    c = Grid(g.free).cell_of
    assert st.tolist() == [int(c[0, 0]), int(c[1, 1])]
    assert gl.tolist() == [int(c[3, 5]), int(c[1, 4])]
    with pytest.raises(ScenarioError, match="lines 2 and 4 have the same start") as err:
        select_agents(s, g, 3)
    assert err.value.line == 4
    with pytest.raises(ScenarioError, match="4 agents requested, but the file has 3"):
        select_agents(s, g, 4)
    with pytest.raises(InputError, match=">= 1"):
        select_agents(s, g, 0)


def test_seeded_draws_are_distinct_reproducible_and_extend_to_free_cells():
    g = parse_map(TINY, "tiny.map")
    s = parse_scen(scen_text([(0, 0, 5, 3), (1, 1, 4, 1), (0, 3, 5, 0)]), "t.scen", g)
    a = select_agents(s, g, 3, seed=7)
    b = select_agents(s, g, 3, seed=7)
    assert all(np.array_equal(x, y) for x, y in zip(a, b, strict=True))
    cells_at = Grid(g.free).cells_at
    assert sorted(a[0].tolist()) == sorted(cells_at(s.start_xy).tolist())
    st, gl = select_agents(s, g, 10, seed=1)  # more than the file has
    assert len(set(st.tolist())) == 10 and len(set(gl.tolist())) == 10
    assert set(cells_at(s.start_xy).tolist()) <= set(st.tolist())
    with pytest.raises(InputError, match="do not fit"):
        select_agents(s, g, 22, seed=1)


# --------------------------------------------------------------------------------------------
# petriplan movingai


def test_cli_writes_a_checked_plan(tmp_path, capsys):
    m = write(tmp_path, "tiny.map", TINY)
    # three robots left of the wall must all pass the gap at (2, 3)
    sc = write(tmp_path, "t.scen", scen_text([(0, 0, 5, 0), (1, 1, 4, 1), (0, 2, 3, 0)]))
    out = tmp_path / "plan.json"
    code = main(["movingai", m, sc, "--agents", "3", "--out", str(out)])
    text = capsys.readouterr().out
    assert code == 0, text
    assert "no conflict" in text
    assert "stages    3 (3 synchronisations when executed stage by stage)" in text
    doc = json.loads(out.read_text())
    st = doc["stats"]
    assert f"plan      {st['makespan']} steps, {st['moves']} moves; " in text
    assert doc["status"] == "optimal" and doc["verified"] is True
    assert doc["collisions"] == "hard" and doc["method"] == "tapf-stages/min-cost-flow"
    paths = [r["path"] for r in doc["robots"]]
    assert len({len(p) for p in paths}) == 1  # one point per synchronised step, all robots
    assert [p[0] for p in paths] == [[0.5, 0.5], [1.5, 1.5], [0.5, 2.5]]
    assert sorted(tuple(p[-1]) for p in paths) == [(3.5, 0.5), (4.5, 1.5), (5.5, 0.5)]
    g = parse_map(TINY)
    assert check_grid_paths(g.free, paths).ok
    # every robot passes the one-cell gap at (x=2, y=3): one stage each
    assert doc["stats"]["stages"] == 3
    assert read_plan(str(out)).status == "optimal"
    # timed rows: sampled at every integer step they give the path back (unit steps)
    assert doc["timing"] == {"law": "unit steps", "speed": 1.0}
    for r in doc["robots"]:
        timed = np.asarray(r["timed"])
        path = np.asarray(r["path"])
        assert timed[0, 0] == 0 and timed[-1, 0] == len(path) - 1
        steps = np.arange(len(path))
        back = np.stack([np.interp(steps, timed[:, 0], timed[:, c]) for c in (1, 2)], axis=1)
        assert np.allclose(back, path)
        assert len(timed) <= len(path)


def test_cli_first_and_seed_options(tmp_path, capsys):
    m = write(tmp_path, "tiny.map", TINY)
    sc = write(tmp_path, "t.scen", scen_text([(0, 0, 5, 0), (1, 1, 4, 1), (0, 2, 3, 0)]))
    assert main(["movingai", m, sc, "--first", "2", "-q"]) == 0
    assert main(["movingai", m, sc, "--agents", "5", "--seed", "3", "-q"]) == 0
    assert main(["movingai", m, sc, "--agents", "2", "--first", "3"]) == 2
    assert "disagree" in capsys.readouterr().err
    assert main(["movingai", m, sc]) == 2
    assert "--agents" in capsys.readouterr().err


def test_cli_time_expanded_and_soft(tmp_path, capsys):
    m = write(tmp_path, "tiny.map", TINY)
    sc = write(tmp_path, "t.scen", scen_text([(0, 0, 5, 0), (1, 1, 4, 1)]))
    out = tmp_path / "te.json"
    assert (
        main(
            [
                "movingai",
                m,
                sc,
                "--agents",
                "2",
                "--method",
                "time-expanded",
                "--out",
                str(out),
                "-q",
            ]
        )
        == 0
    )
    doc = json.loads(out.read_text())
    assert doc["method"].startswith("tapf-time-expanded") and doc["verified"]
    out = tmp_path / "soft.json"
    capsys.readouterr()
    code = main(["movingai", m, sc, "--agents", "2", "--collisions", "soft", "--out", str(out)])
    assert code == 0
    doc = json.loads(out.read_text())
    assert doc["collisions"] == "soft" and doc["method"] == "boolean-milp"
    assert "conflict_check" in doc["stats"]
    # the command adds the makespan, its time and the peak memory to the soft plan's stats
    st = doc["stats"]
    assert st["seconds"] > 0 and st["peak_memory_mb"] > 0
    assert st["makespan"] == len(doc["robots"][0]["cells"]) - 1
    text = capsys.readouterr().out
    assert f"plan      {st['makespan']} steps, {st['moves']} moves; " in text
    assert "stages    " not in text


def test_cli_bad_input_and_infeasible(tmp_path, capsys):
    m = write(tmp_path, "tiny.map", TINY)
    bad = write(tmp_path, "bad.map", TINY.replace("..T...", "..T.x.", 1))
    sc = write(tmp_path, "t.scen", scen_text([(0, 0, 5, 0)]))
    assert main(["movingai", bad, sc, "--agents", "1"]) == 2
    err = capsys.readouterr().err
    assert "bad.map:5" in err and "unknown map character 'x'" in err
    assert main(["movingai", m, str(tmp_path / "none.scen"), "--agents", "1"]) == 2
    assert "file not found" in capsys.readouterr().err
    assert main(["movingai", m, sc, "--agents", "1", "--out", str(tmp_path / "x" / "p.json")]) == 2
    # a goal in a pocket that no robot can reach: (x=0, y=0) walled in
    walled = write(tmp_path, "walled.map", "type octile\nheight 2\nwidth 3\nmap\n.@.\n@..\n")
    sc2 = write(tmp_path, "w.scen", scen_text([(2, 1, 0, 0)], w=3, h=2))
    out = tmp_path / "inf.json"
    assert main(["movingai", walled, sc2, "--agents", "1", "--out", str(out)]) == 3
    doc = json.loads(out.read_text())
    assert doc["status"] == "infeasible" and doc["robots"] == []


def test_end_to_end_on_ht_chantry(tmp_path, capsys):
    """The one test on a real benchmark map: 60 agents of the shipped scenario (a copy)."""
    out = tmp_path / "chantry.json"
    code = main(
        [
            "movingai",
            str(DATA / "ht_chantry.map"),
            str(DATA / "ht_chantry-random-1-first60.scen"),
            "--agents",
            "60",
            "--out",
            str(out),
            "--time-limit",
            "60",
        ]
    )
    assert code == 0, capsys.readouterr()
    doc = json.loads(out.read_text())
    g = read_map(DATA / "ht_chantry.map")
    s = read_scen(DATA / "ht_chantry-random-1-first60.scen", g)
    paths = [r["path"] for r in doc["robots"]]
    v = check_grid_paths(g.free, paths, starts_xy=s.start_xy, goals_xy=s.goal_xy)
    assert v.ok, v.summary()
    assert doc["stats"]["moves"] >= 0 and doc["stats"]["peak_memory_mb"] > 0


def test_cli_goal_clauses(tmp_path, capsys):
    m = write(tmp_path, "tiny.map", TINY)
    sc = write(tmp_path, "t.scen", scen_text([(0, 0, 5, 0), (1, 1, 4, 1)]))
    cl = write(tmp_path, "c.json", json.dumps([[[5, 3], [4, 3]], [[3, 0]]]))
    out = tmp_path / "plan.json"
    assert main(["movingai", m, sc, "--agents", "2", "--clauses", cl, "--out", str(out), "-q"]) == 0
    doc = json.loads(out.read_text())
    assert doc["goals"] == "clauses" and doc["verified"]
    ends = {tuple(r["path"][-1]) for r in doc["robots"]}
    assert (3.5, 0.5) in ends and ends & {(5.5, 3.5), (4.5, 3.5)}
    for bad, needle in [
        ("[]", "non-empty list of clauses"),
        ("[[[2, 0]]]", "not a free cell"),
        ("[[[1.5, 0]]]", "whole numbers"),
        ("[[", "malformed JSON"),
    ]:
        b = write(tmp_path, "b.json", bad)
        assert main(["movingai", m, sc, "--agents", "2", "--clauses", b]) == 2
        assert needle in capsys.readouterr().err
    assert main(["movingai", m, sc, "--agents", "2", "--clauses", cl, "--collisions", "soft"]) == 2
