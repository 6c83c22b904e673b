"""Pictures and summaries of heterogeneous teams: robots coloured by type and labelled with
their names, one legend entry a type, low obstacles hatched and named in the legend, nested
regions' labels apart; the CLI's summary names robots and the coloured net (old teams as before).
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
import shapely
import yaml
from matplotlib.colors import to_rgba
from matplotlib.patches import PathPatch

from petriplan.cli import main
from petriplan.scenario import load_scenario, scenario_from_dict
from petriplan.viz.plot2d import LOW_FACE, figure_plan, plot_plan, team_style
from petriplan.viz.plot3d import figure_plan_3d

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
HETERO = str(EXAMPLES / "hetero.yaml")
SEED = str(EXAMPLES / "seed.yaml")


@pytest.fixture(scope="module")
def hetero():
    return load_scenario(HETERO)


def _paths(s):
    ends = [np.array([18.0, 8.5]), np.array([18.5, 8.0]), np.array([1.0, 2.5]), np.array([18, 1.5])]
    return [np.array([a, (a + b) / 2, b]) for a, b in zip(s.robots, ends, strict=True)]


def _legend_texts(fig) -> list[str]:
    legends = [ax.get_legend() for ax in fig.axes if ax.get_legend()] + list(fig.legends)
    return [t.get_text() for leg in legends for t in leg.texts]


def _name_texts(ax, names) -> dict[str, np.ndarray]:
    return {t.get_text(): np.array(t.get_position()) for t in ax.texts if t.get_text() in names}


def test_team_style_colours_by_type(hetero, seed_scenario):
    st = team_style(hetero, hetero.n_robots)
    assert st.named and list(st.type_colours) == ["ground", "drone"]
    assert len(set(st.colours)) == hetero.n_robots  # every robot its own shade
    assert st.colours[3] == st.type_colours["drone"]  # a lone robot: its type's colour
    ground = np.array([c[:3] for c in st.colours[:3]])
    base = np.array(st.type_colours["ground"][:3])
    # shades of one hue: each a scaled base or a mix with white, nearer it than the drone's
    drone = np.array(st.type_colours["drone"][:3])
    assert (np.linalg.norm(ground - base, axis=1) < np.linalg.norm(ground - drone, axis=1)).all()
    assert not team_style(seed_scenario, seed_scenario.n_robots).named
    # a team of other paths than the scenario's robots: the old colours
    assert not team_style(hetero, 2).named


def test_hetero_plot_legend_names_and_low_obstacle(hetero, tmp_path):
    paths = _paths(hetero)
    fig = figure_plan(hetero, None, paths, "hetero")
    ax = fig.axes[0]
    texts = _legend_texts(fig)
    typed = [t for t in texts if t.split(":")[0] in hetero.types]
    assert [t.split(":")[0] for t in typed] == ["ground", "drone"]  # one entry a type
    assert typed[0] == "ground: g1, g2, g3" and typed[1] == "drone: d1"
    assert "low obstacle (blocks ground)" in texts
    assert not any(t.startswith("robot ") for t in texts)
    # every start labelled with its robot's name, beside it, in its colour's family
    names = _name_texts(ax, hetero.robot_names)
    assert set(names) == set(hetero.robot_names)
    st = team_style(hetero, 4)
    for i, name in enumerate(hetero.robot_names):
        assert np.linalg.norm(names[name] - hetero.robots[i]) < 0.1 * hetero.scale, name
        label = next(t for t in ax.texts if t.get_text() == name)
        assert np.allclose(to_rgba(label.get_color())[:3], 0.8 * np.array(st.colours[i][:3]))
    # paths coloured by the style
    drawn = [a for a in ax.get_lines() if len(a.get_xdata()) == 3]
    assert [to_rgba(a.get_color()) for a in drawn] == st.colours
    # the low wall: hatched, lighter than the obstacles
    low = [
        p
        for p in ax.patches
        if isinstance(p, PathPatch) and to_rgba(p.get_facecolor())[:3] == to_rgba(LOW_FACE)[:3]
    ]
    assert len(low) == 1 and low[0].get_hatch()
    wall = hetero.low_obstacles[0].polygon
    assert np.allclose(
        sorted(map(tuple, low[0].get_path().vertices[:-1])),
        sorted(map(tuple, np.asarray(wall.exterior.coords)[:-1])),
    )
    plot_plan(tmp_path / "h.png", hetero, None, paths, "hetero")
    assert (tmp_path / "h.png").stat().st_size > 0


def test_hetero_starts_only_and_labels_apart(hetero):
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    fig = figure_plan(hetero, None, None, "hetero: starts")
    FigureCanvasAgg(fig).draw()
    r = fig.canvas.get_renderer()
    ax = fig.axes[0]
    texts = _legend_texts(fig)
    assert {"ground: g1, g2, g3", "drone: d1", "low obstacle (blocks ground)"} <= set(texts)
    assert any("no plan" in t for t in texts)
    labels = [t for t in ax.texts if t.get_text()]
    assert {t.get_text() for t in labels} >= set(hetero.robot_names) | set(hetero.region_names)
    boxes = [t.get_window_extent(r) for t in labels]
    for i, a in enumerate(boxes):  # names and region names never cover each other
        for j in range(i + 1, len(boxes)):
            assert not a.overlaps(boxes[j]), (labels[i].get_text(), labels[j].get_text())
    # the lake's name stays off the island nested in it
    water = next(t for t in labels if t.get_text() == "Water")
    assert not hetero.regions["Survey"].contains(shapely.Point(water.get_position()))
    assert hetero.regions["Water"].contains(shapely.Point(water.get_position()))


def _team_variant(**robot_fields):
    data = yaml.safe_load(Path(SEED).read_text())
    data["robots"] = [{"at": at, **robot_fields} for at in data["robots"]]
    if "type" in robot_fields:
        data["types"] = {robot_fields["type"]: {}}
    return scenario_from_dict(data, source="<variant>")


def test_names_or_a_type_of_their_own_make_a_named_team(seed_scenario):
    typed = _team_variant(type="ground")  # default names, one type of its own
    st = team_style(typed, typed.n_robots)
    assert st.named and list(st.type_colours) == ["ground"]
    fig = figure_plan(typed, None, None)
    assert set(_name_texts(fig.axes[0], typed.robot_names)) == {"r0", "r1", "r2"}
    assert "ground: r0, r1, r2" in _legend_texts(fig)
    # the seed itself: no names written, no low obstacle entry
    fig = figure_plan(seed_scenario, None, None)
    assert not _name_texts(fig.axes[0], seed_scenario.robot_names)
    assert not any("low obstacle" in t for t in _legend_texts(fig))


def test_3d_named_team(tmp_path):
    data = yaml.safe_load((EXAMPLES / "small3d.yaml").read_text())
    data["types"] = {"big": {"radius": 0.1}, "small": {}}
    names = ["alpha", "beta", "gamma"]
    kinds = ["big", "small", "small"]
    data["robots"] = [
        {"name": n, "at": at, "type": k}
        for n, at, k in zip(names, data["robots"], kinds, strict=True)
    ]
    s = scenario_from_dict(data, source="<3d>")
    goals = [np.array(reg.centroid) for reg in s.region_prisms]
    paths = [np.array([a, (a + b) / 2, b]) for a, b in zip(s.robots, goals, strict=True)]
    for fig in (figure_plan_3d(s, paths, "named"), figure_plan_3d(s, None, "named: starts")):
        texts = _legend_texts(fig)
        assert "big: alpha" in texts and "small: beta, gamma" in texts
        assert not any(t.startswith("drone ") for t in texts)
        view3d = next(ax for ax in fig.axes if ax.name == "3d")
        assert set(_name_texts(view3d, names)) == set(names)
        top = next(ax for ax in fig.axes if ax.get_title().startswith("top"))
        assert set(_name_texts(top, names)) == set(names)
    # the old 3D legend: drones by number
    plain = load_scenario(EXAMPLES / "small3d.yaml")
    assert "drone 0" in _legend_texts(figure_plan_3d(plain, paths))


def test_cli_summary_names_robots_and_the_coloured_net(tmp_path, capsys):
    png = tmp_path / "h.png"
    assert main(["plan", HETERO, "--plot", str(png)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert "scenario  hetero (4 robots: 3 ground, 1 drone; 4 regions)" in out
    cells = [line for line in out if line.startswith("cells ")]
    assert len(cells) == 1
    assert re.fullmatch(
        r"cells     \d+ triangular cells; coloured net of 2 token classes \(ground, drone\): "
        r"\d+ places, \d+ transitions",
        cells[0],
    ), cells[0]
    robots = [line for line in out if line.startswith("  robot ")]
    assert [line.split(":")[0] for line in robots] == [
        "  robot g1 (ground)",
        "  robot g2 (ground)",
        "  robot g3 (ground)",
        "  robot d1 (drone)",
    ]
    assert png.stat().st_size > 0


def test_cli_summary_of_an_old_scenario_is_unchanged(capsys):
    assert main(["plan", SEED]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0] == "scenario  seed (3 robots, 5 regions)"
    assert re.fullmatch(r"cells     \d+ triangular cells, \d+ transitions", out[1]), out[1]
    robots = [line for line in out if line.startswith("  robot ")]
    assert [line.split(":")[0] for line in robots] == ["  robot 0", "  robot 1", "  robot 2"]
    assert not any("coloured" in line for line in out)
