"""Plots and animations: starts without a plan, lasso cycles, many robots, coincident ends,
region labels clear of markers, the 3D views and the GIF frames (text inside, robot ids)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from matplotlib.colors import to_rgba
from matplotlib.patches import FancyArrowPatch
from PIL import Image

from petriplan.cli import main
from petriplan.paths.robots import time_law
from petriplan.paths.trajectories import Trajectory
from petriplan.scenario import load_scenario, scenario_from_dict
from petriplan.viz.animate import GifFrames, animate_plan
from petriplan.viz.plot2d import RING_MAX, figure_plan, plot_plan, robot_colours
from petriplan.viz.plot3d import figure_plan_3d, plot_plan_3d

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
SEED = str(EXAMPLES / "seed.yaml")


def _lines(fig, marker=None):
    out = []
    for ax in fig.axes:
        for a in ax.get_lines():
            if marker is None or a.get_marker() == marker:
                out.append(a)
    return out


def _display_points(lines):
    """Where each single-point marker line is drawn, in pixels (offsets included)."""
    return np.array(
        [a.get_transform().transform(np.c_[a.get_xdata(), a.get_ydata()])[0] for a in lines]
    )


def _legend_texts(fig) -> list[str]:
    return [t.get_text() for ax in fig.axes if ax.get_legend() for t in ax.get_legend().texts]


def _straight_paths(scenario, ends):
    return [np.array([s, (s + e) / 2, e]) for s, e in zip(scenario.robots, ends, strict=True)]


def _many_robots(n: int):
    """The seed's scenario with ``n`` robots on a lattice of free points."""
    with open(SEED) as f:
        import yaml

        data = yaml.safe_load(f)
    seed = load_scenario(SEED)
    free = seed.free_space.buffer(-0.3)
    import shapely

    pts = [
        (x, y)
        for y in np.arange(0.5, 10, 0.9)
        for x in np.arange(0.5, 20, 0.9)
        if free.contains(shapely.Point(x, y))
        # clear of the regions: a start on a region's boundary is refused by the scenario
        and not any(r.buffer(0.05).contains(shapely.Point(x, y)) for r in seed.region_polygons)
    ]
    data["robots"] = [[float(x), float(y)] for x, y in pts[:n]]
    assert len(data["robots"]) == n
    data.pop("spec", None)
    return scenario_from_dict(data, source="<many>")


def test_no_plan_still_shows_the_starts(seed_scenario, tmp_path):
    fig = figure_plan(seed_scenario, None, None, "seed: infeasible")
    starts = _lines(fig, "o")
    drawn = sorted(map(tuple, np.round([[a.get_xdata()[0], a.get_ydata()[0]] for a in starts], 9)))
    assert drawn == sorted(map(tuple, np.round(seed_scenario.robots, 9)))
    assert not _lines(fig, "x")
    texts = _legend_texts(fig)
    assert "start" in texts and any("no plan" in t for t in texts)
    out = tmp_path / "none.png"
    plot_plan(out, seed_scenario, None, None, "seed: infeasible")
    with Image.open(out) as im:
        assert im.format == "PNG"


def test_lasso_cycle_drawn_dashed_with_arrows(seed_scenario):
    s = seed_scenario
    prefix = _straight_paths(s, [np.array([3.0, 8.0]), np.array([17.0, 8.0]), np.array([6, 1.0])])
    cycles = [np.array([p[-1], p[-1] + [1.0, 0.0], p[-1] + [1.0, 0.5], p[-1]]) for p in prefix]
    fig = figure_plan(s, None, prefix, "lasso", cycles=cycles)
    ax = fig.axes[0]
    dashed = [a for a in ax.get_lines() if a.get_linestyle() not in ("-", "None")]
    assert len(dashed) == 3
    for a, c in zip(dashed, cycles, strict=True):
        assert np.allclose(np.c_[a.get_xdata(), a.get_ydata()], c)
    arrows = [p for p in ax.patches if isinstance(p, FancyArrowPatch)]
    assert len(arrows) >= 3 * 2  # several along every cycle
    assert {to_rgba(p.get_facecolor()) for p in arrows} == set(robot_colours(3))
    assert not _lines(fig, "x")  # a lasso never stops
    assert len(_lines(fig, "D")) == 3
    assert "cycle (repeats)" in _legend_texts(fig)
    with pytest.raises(ValueError, match="2 cycles for 3 paths"):
        figure_plan(s, None, prefix, cycles=cycles[:2])


@pytest.mark.parametrize("n", [1, 3, 10, 11, 20, 21, 30, 60, 400])
def test_robot_colours_are_distinct(n):
    cols = robot_colours(n)
    assert len(cols) == n and len(set(cols)) == n


def test_thirty_robots_get_distinct_colours_and_a_colour_bar():
    s = _many_robots(30)
    ends = [r + [0.2, 0.1] for r in s.robots]
    fig = figure_plan(s, None, _straight_paths(s, ends), "30 robots")
    paths = [
        a for a in fig.axes[0].get_lines() if a.get_linestyle() == "-" and len(a.get_xdata()) == 3
    ]
    assert len(paths) == 30
    assert len({to_rgba(a.get_color()) for a in paths}) == 30
    axes = [*fig.axes, *fig.axes[0].child_axes]
    bars = [ax for ax in axes if ax.get_ylabel() == "robot id"]
    assert len(bars) == 1
    assert not any(t.startswith("robot ") for t in _legend_texts(fig))  # no 30-line legend


def test_robots_ending_together_are_told_apart(seed_scenario):
    s = seed_scenario
    meet = np.array([6.0, 8.5])
    fig = figure_plan(s, None, _straight_paths(s, [meet, meet, meet]))
    ends = _display_points(_lines(fig, "x"))
    assert len(ends) == 3
    gaps = np.linalg.norm(ends[:, None] - ends[None, :], axis=2)[np.triu_indices(3, 1)]
    assert gaps.min() > 4.0  # pixels: three markers, not one
    centre = fig.axes[0].transData.transform(meet)
    assert np.allclose(np.linalg.norm(ends - centre, axis=1), gaps.max() / np.sqrt(3), rtol=1e-6)


def test_many_robots_ending_together_are_counted():
    s = _many_robots(RING_MAX + 4)
    meet = np.array([6.0, 8.5])
    fig = figure_plan(s, None, _straight_paths(s, [meet] * s.n_robots))
    assert len(_lines(fig, "x")) == 1
    assert any(t.get_text() == f"{s.n_robots} robots" for t in fig.axes[0].texts)


def test_region_labels_stay_clear_of_end_markers(seed_scenario, grid_scenario):
    import shapely
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    for s, picks in ((seed_scenario, (0, 2, 4)), (grid_scenario, tuple(range(10, 20)))):
        # robots end on the points where the labels would go by default
        ends = [np.array(s.region_polygons[i].representative_point().coords[0]) for i in picks]
        starts = s.robots[: len(ends)]
        paths = [np.array([a, b]) for a, b in zip(starts, ends, strict=True)]
        sub = scenario_from_dict(
            {
                "workspace": np.asarray(s.workspace.exterior.coords)[:-1].tolist(),
                "obstacles": [np.asarray(o.exterior.coords)[:-1].tolist() for o in s.obstacles],
                "regions": {
                    n: np.asarray(p.exterior.coords)[:-1].tolist()
                    for n, p in zip(s.region_names, s.region_polygons, strict=True)
                },
                "robots": np.asarray(starts).tolist(),
            }
        )
        fig = figure_plan(sub, None, paths)
        FigureCanvasAgg(fig).draw()
        r = fig.canvas.get_renderer()
        ax = fig.axes[0]
        marks = _display_points([*_lines(fig, "x"), *_lines(fig, "o")])
        labels = {t.get_text(): t for t in ax.texts if t.get_text() in sub.region_names}
        assert set(labels) == set(sub.region_names)
        end_z = max(a.get_zorder() for a in _lines(fig, "x"))
        boxes = {}
        for name, poly in zip(sub.region_names, sub.region_polygons, strict=True):
            t = labels[name]
            assert poly.contains(shapely.Point(t.get_position())), name
            bb = t.get_window_extent(r)
            boxes[name] = bb
            inside = (
                (marks[:, 0] > bb.x0 - 2)
                & (marks[:, 0] < bb.x1 + 2)
                & (marks[:, 1] > bb.y0 - 2)
                & (marks[:, 1] < bb.y1 + 2)
            )
            assert not inside.any(), (s.name, name)  # no marker centre under the label
            assert t.get_zorder() > end_z and t.get_path_effects(), name  # above, with a halo
        names = list(boxes)
        for i, a in enumerate(names):  # and the labels do not cover each other
            for b in names[i + 1 :]:
                assert not boxes[a].overlaps(boxes[b]), (s.name, a, b)


def test_3d_plot_has_a_top_and_a_side_view(tmp_path):
    s = load_scenario(EXAMPLES / "small3d.yaml")
    goals = [np.array(reg.centroid) for reg in s.region_prisms]
    paths = [np.array([a, (a + b) / 2, b]) for a, b in zip(s.robots, goals, strict=True)]
    fig = figure_plan_3d(s, paths, "small3d")
    assert len(fig.axes) == 3
    assert [ax.name for ax in fig.axes].count("3d") == 1
    titles = {ax.get_title() for ax in fig.axes}
    assert {"top view (x-y)", "side view (x-z)"} <= titles
    top = next(ax for ax in fig.axes if ax.get_title().startswith("top"))
    side = next(ax for ax in fig.axes if ax.get_title().startswith("side"))
    top_paths = [a for a in top.get_lines() if len(a.get_xdata()) == 3]
    side_paths = [a for a in side.get_lines() if len(a.get_xdata()) == 3]
    for a, b, p in zip(top_paths, side_paths, paths, strict=True):
        assert np.allclose(a.get_ydata(), p[:, 1]) and np.allclose(b.get_ydata(), p[:, 2])
    # no plan: the starts in every view
    fig = figure_plan_3d(s, None, "small3d: infeasible")
    for ax in fig.axes[1:]:
        assert len([a for a in ax.get_lines() if a.get_marker() == "o"]) == s.n_robots
    out = tmp_path / "p3.png"
    plot_plan_3d(out, s, paths, "small3d", cycles=[p[::-1] for p in paths])
    with Image.open(out) as im:
        assert im.width > im.height  # three views side by side


def _law(points_per_robot, speed=1.0):
    trajs = [Trajectory(np.asarray(p, float), np.arange(len(p))) for p in points_per_robot]
    return time_law(trajs, speed, "synchronised")


def _inside(frames: GifFrames) -> None:
    fig = frames.figure
    r = frames.canvas.get_renderer()
    w, h = frames.canvas.get_width_height()
    texts = frames.texts
    assert len(texts) > 10 and frames.counter in texts and frames.ax.title in texts
    for t in texts:
        bb = t.get_window_extent(r)
        assert bb.x0 >= 0 and bb.y0 >= 0 and bb.x1 <= w and bb.y1 <= h, (t.get_text(), bb)
    assert fig.bbox.width == w


def test_gif_text_inside_the_frame_and_robot_ids(seed_scenario, tmp_path):
    s = seed_scenario
    pts = [[s.robots[0], [2.0, 8.0]], [s.robots[1], [19.6, 9.6]], [s.robots[2], [11.5, 0.5]]]
    law = _law(pts)
    long_title = "seed: " + " & ".join(f"final(Y{i}) | !Y{i + 1}" for i in range(1, 12))
    g = GifFrames(s, law, k=1, fps=5, max_frames=12, title=long_title)
    for f in (0, 6, len(g.times) - 1):
        g.render(f)
        _inside(g)
        ids = {
            t.get_text(): np.array(t.get_position())
            for t in g.ax.texts
            if t.get_text() in {"0", "1", "2"}
        }
        assert set(ids) == {"0", "1", "2"}
        for r in range(3):
            assert np.linalg.norm(ids[str(r)] - g.positions[r, f]) < 0.05 * s.scale
    assert g.counter.get_text().startswith("done (1 steps)")
    out = tmp_path / "a.gif"
    n = animate_plan(out, s, law, k=1, fps=5, max_frames=12, title=long_title)
    assert n == 12
    with Image.open(out) as im:
        assert im.n_frames == 12 and im.size == g.canvas.get_width_height()
        im.seek(0)
        a = np.asarray(im.convert("RGB"))
        im.seek(11)
        b = np.asarray(im.convert("RGB"))
    assert (a != b).any()


def test_gif_of_a_lasso_plays_the_prefix_then_the_cycle(seed_scenario):
    s = seed_scenario
    prefix = _law([[r, r + [0.5, 0.0]] for r in s.robots])
    cyc = _law([[r + [0.5, 0], r + [0.5, 1.0], r + [0.5, 0]] for r in s.robots])
    g = GifFrames(s, prefix, k=1, cycle=cyc, cycle_k=2, periods=2, fps=20, max_frames=400)
    d0, dc = prefix.duration, cyc.duration
    assert g.times[-1] == pytest.approx(d0 + 2 * dc)
    for f, t in enumerate(g.times):
        if t <= d0:
            want = prefix.positions(t)[:, 0]
        else:
            want = cyc.positions((t - d0) - dc * min(1, int((t - d0) // dc)))[:, 0]
        assert np.allclose(g.positions[:, f], want), t
        g._update(f)
        text = g.counter.get_text()
        if t > d0 + 1e-9 and f < len(g.times) - 1:
            period = 1 if t - d0 < dc else 2
            assert text.startswith(f"cycle {period}/2: step "), (t, text)
    assert g.counter.get_text().startswith("cycle 2/2 done")
    with pytest.raises(ValueError, match="periods"):
        GifFrames(s, prefix, cycle=cyc, periods=0)


def test_cycle_steps_match_the_temporal_pipeline(seed_model):
    from petriplan.cli.animate import _cycle_steps
    from petriplan.pipeline.temporal import centroid_trajectories

    d, _ = seed_model
    rng = np.random.default_rng(7)
    runs = []
    for _ in range(4):
        c = int(rng.integers(d.n_cells))
        run = [c]
        for _ in range(9):
            nbrs = d.adjacency[run[-1]].indices
            run.append(run[-1] if rng.random() < 0.3 else int(rng.choice(nbrs)))
        runs.append(run)
    trajs = centroid_trajectories(d, np.array(runs), None, from_centroids=True)
    for run, t in zip(runs, trajs, strict=True):
        assert _cycle_steps(run) == t.steps.tolist()


def test_animate_cli_plays_a_lasso_plan(tmp_path, capsys):
    pytest.importorskip("spot")
    plan = tmp_path / "lasso.json"
    gif = tmp_path / "lasso.gif"
    ltl = "G F Y3 & G F Y5 & G !(Y3 & Y5)"
    assert main(["plan", SEED, "--ltl", ltl, "--out", str(plan), "-q"]) == 0
    doc = json.loads(plan.read_text())
    assert doc["temporal"]["lasso"]
    capsys.readouterr()
    rc = main(["animate", SEED, str(plan), "--out", str(gif), "--frames", "20", "--periods", "3"])
    assert rc == 0
    assert "3 x " in capsys.readouterr().out
    with Image.open(gif) as im:
        assert im.n_frames == 20
    # a broken cycle is refused, naming the field
    doc["robots"][0]["cycle_path"] = doc["robots"][0]["cycle_path"] + [[0.0, 0.0]]
    plan.write_text(json.dumps(doc))
    assert main(["animate", SEED, str(plan), "--out", str(gif)]) == 2
    assert "robots[0].cycle_path" in capsys.readouterr().err
