"""Robot names, robot types and low obstacles in scenario files (issue 12)."""

from __future__ import annotations

import dataclasses
import textwrap

import numpy as np
import pytest
import shapely
from shapely.geometry import box

from petriplan.errors import InputError, InternalError, ScenarioError
from petriplan.scenario import (
    DEFAULT_TYPE,
    LowObstacle,
    RobotType,
    Scenario,
    Scenario3D,
    load_scenario,
    scenario_from_dict,
)
from tests.conftest import EXAMPLES

#: obstacles last: an extra text starting "  - " adds obstacles
BASE = """\
workspace: [0, 0, 10, 10]
regions:
  Water: [[6, 6], [9, 6], [9, 9], [6, 9]]
  Dock: [[0.5, 8], [2, 8], [2, 9.5], [0.5, 9.5]]
obstacles:
  - {box: [4, 0, 5, 4]}
"""


def load(tmp_path, extra: str, base: str = BASE):
    path = tmp_path / "team.yaml"
    path.write_text(base + textwrap.dedent(extra), encoding="utf-8")
    return load_scenario(path)


def refused(tmp_path, extra: str, field: str, words: str, base: str = BASE) -> ScenarioError:
    with pytest.raises(ScenarioError) as info:
        load(tmp_path, extra, base)
    exc = info.value
    assert exc.field == field, (exc.field, str(exc))
    assert words in exc.message, exc.message
    assert exc.source is not None and exc.source.endswith("team.yaml")
    assert exc.line is not None
    return exc


# --------------------------------------------------------------------------------------------
# old scenarios and the defaults


def test_old_scenarios_get_default_names_and_type():
    s = load_scenario(EXAMPLES / "seed.yaml")
    assert s.robot_names == ("r0", "r1", "r2")
    assert s.robot_types == (DEFAULT_TYPE,) * 3
    assert s.type_names == ("robot",)
    assert s.types == {"robot": RobotType("robot")}
    assert s.low_obstacles == ()
    assert s.robot_type(1) == RobotType("robot")
    assert s.radius_of(0) == s.robot_radius == 0.0
    assert s.zones("robot") is None
    assert s.zone_regions() == {}


def test_constructor_without_team_fields_gets_defaults():
    s = Scenario(
        name="x",
        workspace=box(0, 0, 1, 1),
        obstacles=(),
        region_names=(),
        region_polygons=(),
        robots=np.array([[0.5, 0.5], [0.2, 0.2]]),
    )
    assert s.robot_names == ("r0", "r1")
    assert s.robot_types == ("robot", "robot")
    # a copy with other starts keeps a default team in step
    one = dataclasses.replace(s, robots=np.array([[0.5, 0.5]]))
    assert one.robot_names == ("r0",)
    assert one.robot_types == ("robot",)


def test_mismatched_team_is_an_internal_error():
    with pytest.raises(InternalError, match="2 robots with 1 names"):
        Scenario(
            name="x",
            workspace=box(0, 0, 1, 1),
            obstacles=(),
            region_names=(),
            region_polygons=(),
            robots=np.array([[0.5, 0.5], [0.2, 0.2]]),
            robot_names=("a",),
        )
    with pytest.raises(InternalError, match="not declared"):
        Scenario(
            name="x",
            workspace=box(0, 0, 1, 1),
            obstacles=(),
            region_names=(),
            region_polygons=(),
            robots=np.array([[0.5, 0.5]]),
            robot_types=("tank",),
        )


def test_default_name_equal_to_a_region_name_still_loads(tmp_path):
    base = BASE.replace("Dock:", "r0:")
    s = load(tmp_path, "robots:\n  - [1, 1]\n", base)
    assert s.robot_names == ("r0",)


# --------------------------------------------------------------------------------------------
# entries


def test_entries_and_points_mixed(tmp_path):
    s = load(
        tmp_path,
        """\
        types:
          ground: {radius: 0.2, speed: 1.0, avoid: [Water]}
          drone: {}
        robots:
          - [1, 1]
          - {name: g1, at: [2, 1], type: ground}
          - {at: [3, 1]}
          - {name: d, at: [1, 3], type: drone}
        """,
    )
    assert s.robot_names == ("r0", "g1", "r2", "d")
    assert s.robot_types == ("robot", "ground", "robot", "drone")
    assert s.type_names == ("robot", "ground", "drone")
    assert s.types["ground"] == RobotType("ground", 0.2, 1.0, ("Water",))
    assert s.types["drone"] == RobotType("drone")
    assert s.radius_of(1) == 0.2
    assert s.radius_of(3) == 0.0
    assert s.robots_of_type("robot") == (0, 2)
    np.testing.assert_array_equal(s.robots, [[1, 1], [2, 1], [3, 1], [1, 3]])
    assert not s.robots.flags.writeable


def test_type_radius_defaults_to_robot_radius(tmp_path):
    s = load(
        tmp_path,
        """\
        robot_radius: 0.1
        types: {ground: {speed: 2}}
        robots: [{at: [1, 1], type: ground}, [2, 2]]
        """,
    )
    assert s.types["ground"].radius is None
    assert s.radius_of(0) == s.radius_of(1) == 0.1
    assert s.for_planning().robot_names == s.robot_names


def test_the_default_type_may_be_configured(tmp_path):
    s = load(tmp_path, "types: {robot: {avoid: [Water]}}\nrobots: [[1, 1]]\n")
    assert s.types["robot"].avoid == ("Water",)
    assert s.zones("robot").area == pytest.approx(9.0)


def test_a_type_no_robot_has_is_fine(tmp_path):
    s = load(tmp_path, "types: {boat: {}}\nrobots: [[1, 1]]\n")
    assert s.type_names == ("robot", "boat")
    assert s.robots_of_type("boat") == ()


def test_parse_spec_knows_robots_and_types(tmp_path):
    s = load(
        tmp_path,
        """\
        types: {ground: {}}
        robots: [{name: g1, at: [1, 1], type: ground}, [2, 2]]
        spec: "final(Dock@g1) & Water@ground & count(final(Dock)) >= 1"
        """,
    )
    assert "Dock@g1" in str(s.parse_spec())
    assert "Water@r1" in str(s.parse_spec("Water@r1"))
    with pytest.raises(InputError):
        s.parse_spec("Water@nobody")


@pytest.mark.parametrize(
    ("extra", "field", "words"),
    [
        ("robots: [{name: 1a, at: [1, 1]}]", "robots[0].name", "invalid robot name '1a'"),
        ("robots: [{name: final, at: [1, 1]}]", "robots[0].name", "invalid robot name 'final'"),
        ("robots: [{name: count, at: [1, 1]}]", "robots[0].name", "invalid robot name 'count'"),
        ("robots: [{name: 7, at: [1, 1]}]", "robots[0].name", "invalid robot name 7"),
        ("robots: [{at: [1, 1], kind: x}]", "robots[0].kind", "unknown key 'kind'"),
        ("robots: [{name: a}]", "robots[0]", "missing key 'at'"),
        ("robots: [{at: [1]}]", "robots[0].at", "expected a point"),
        ("robots: [{at: [1, 1], type: 3}]", "robots[0].type", "invalid type name 3"),
        (
            "robots: [{name: a, at: [1, 1]}, {name: a, at: [2, 2]}]",
            "robots[1].name",
            "robot name a is used twice (robots[0] and robots[1])",
        ),
        (
            "robots: [{name: r1, at: [1, 1]}, [2, 2]]",
            "robots[1]",
            "robot name r1 is used twice",
        ),
        (
            "types: {ground: {}}\nrobots: [{name: ground, at: [1, 1]}]",
            "robots[0].name",
            "is also a type's name",
        ),
        ("robots: [{name: robot, at: [1, 1]}]", "robots[0].name", "is also a type's name"),
        ("robots: [{name: Water, at: [1, 1]}]", "robots[0].name", "is also a region's name"),
        (
            "robots: [{at: [1, 1], type: tank}]",
            "robots[0].type",
            "unknown type 'tank' (declared types: robot)",
        ),
    ],
)
def test_robot_entry_errors(tmp_path, extra, field, words):
    refused(tmp_path, extra + "\n", field, words)


@pytest.mark.parametrize(
    ("types", "field", "words"),
    [
        ("[ground]", "types", "expected a mapping of type names"),
        ("{1x: {}}", "types.1x", "invalid type name '1x'"),
        ("{true: {}}", "types.True", "invalid type name True"),
        ("{ground: 3}", "types.ground", "expected a mapping of radius, speed, avoid"),
        ("{ground: {radius: 1, sped: 2}}", "types.ground.sped", "did you mean 'speed'"),
        ("{ground: {radius: -0.1}}", "types.ground.radius", "must be >= 0, found -0.1"),
        ("{ground: {radius: abc}}", "types.ground.radius", "expected a number"),
        ("{ground: {speed: 0}}", "types.ground.speed", "must be positive, found 0"),
        ("{ground: {speed: -2}}", "types.ground.speed", "must be positive"),
        ("{ground: {speed: .nan}}", "types.ground.speed", "finite"),
        ("{ground: {avoid: Water}}", "types.ground.avoid", "expected a list of region names"),
        (
            "{ground: {avoid: [Lake]}}",
            "types.ground.avoid[0]",
            "unknown region 'Lake' (known regions: Water, Dock)",
        ),
        ("{ground: {avoid: [Water, 3]}}", "types.ground.avoid[1]", "unknown region 3"),
    ],
)
def test_type_errors(tmp_path, types, field, words):
    refused(tmp_path, f"types: {types}\nrobots: [[1, 1]]\n", field, words)


# --------------------------------------------------------------------------------------------
# low obstacles


LOW = """\
types:
  ground: {avoid: [Water]}
  drone: {}
robots:
  - {at: [1, 1], type: ground}
  - {at: [6.5, 1], type: drone}
"""


def test_low_obstacle_kept_out_of_obstacles_and_free_space(tmp_path):
    s = load(
        tmp_path,
        "  - {polygon: [[6, 0], [7, 0], [7, 3], [6, 3]], blocks: [ground]}\n"
        "  - {box: [0, 5, 1, 6], blocks: [ground, drone, robot]}\n" + LOW,
    )
    assert len(s.obstacles) == 2  # the one blocking every type is an obstacle
    assert s.obstacles[1].equals(box(0, 5, 1, 6))
    assert s.low_obstacles == (LowObstacle(s.low_obstacles[0].polygon, frozenset({"ground"})),)
    assert s.low_obstacles[0].polygon.equals(box(6, 0, 7, 3))
    assert s.free_space.area == pytest.approx(100 - 4 - 1)
    assert s.free_space.covers(shapely.Point(6.5, 1))  # the drone's start is on the low wall
    assert s.zones("ground").area == pytest.approx(9 + 3)
    assert s.zones("drone") is None
    assert set(s.zone_regions()) == {"~zone:ground"}


@pytest.mark.parametrize(
    ("obstacle", "field", "words"),
    [
        ("{box: [6, 0, 7, 3], blocks: []}", "obstacles[1].blocks", "blocks no robot"),
        ("{box: [6, 0, 7, 3], blocks: ground}", "obstacles[1].blocks", "expected a list"),
        (
            "{box: [6, 0, 7, 3], blocks: [tank]}",
            "obstacles[1].blocks[0]",
            "unknown type 'tank' (declared types: robot, ground, drone)",
        ),
        ("{blocks: [ground]}", "obstacles[1]", "needs a 'polygon' or a 'box'"),
        ("{box: [6, 0, 7, 3], blocks: [ground], x: 1}", "obstacles[1]", "found keys ['box', 'x']"),
        ("{box: [6, 0, 17, 3], blocks: [ground]}", "obstacles[1]", "not inside the workspace"),
    ],
)
def test_low_obstacle_errors(tmp_path, obstacle, field, words):
    refused(tmp_path, f"  - {obstacle}\n" + LOW, field, words)


def test_low_obstacles_do_not_count_for_free_space(tmp_path):
    with pytest.raises(ScenarioError, match="cover the whole workspace"):
        load(tmp_path, "  - {box: [0, 0, 10, 10]}\n" + LOW)
    s = load(
        tmp_path,
        "  - {box: [0, 0, 10, 10], blocks: [ground]}\n"
        + LOW.replace("[1, 1], type: ground", "[1, 1], type: drone"),
    )
    assert s.zones("ground").area == pytest.approx(100)  # clipped to the workspace


# --------------------------------------------------------------------------------------------
# zones


def test_zones_grow_by_the_type_radius(tmp_path):
    s = load(
        tmp_path,
        """\
          - {box: [6, 1, 7, 2], blocks: [ground]}
        robot_radius: 0.1
        types:
          ground: {radius: 0.1, avoid: [Water]}
        robots: [{at: [1, 1], type: ground}]
        """,
    )
    zone = s.zones("ground")
    assert zone.area == pytest.approx(3.2**2 + 1.2**2)  # mitred: boxes stay boxes
    assert zone.covers(box(5.9, 5.9, 9.1, 9.1))
    assert zone.covers(box(5.9, 0.9, 7.1, 2.1))


def test_zone_band_for_a_larger_radius(tmp_path):
    s = load(
        tmp_path,
        """\
        robot_radius: 0.1
        types:
          big: {radius: 0.5}
          small: {radius: 0.05}
        robots: [{at: [2, 2], type: big}, {at: [0.2, 0.2], type: small}]
        """,
    )
    assert s.zones("small") is None  # smaller than robot_radius: the decomposition's own
    band = s.zones("big")
    # within 0.5 of the walls (100 - 9 x 9) and of the obstacle box [4, 0, 5, 4]
    grown_obstacle = box(3.5, 0, 5.5, 4.5)
    walls = box(0, 0, 10, 10).difference(box(0.5, 0.5, 9.5, 9.5))
    expected = walls.union(grown_obstacle).area
    assert band.area == pytest.approx(expected)
    assert band.covers(box(3.5, 0.5, 5.5, 4.5))
    assert not band.intersects(shapely.Point(2, 2))
    assert set(s.zone_regions()) == {"~zone:big"}
    assert s.zone_regions()["~zone:big"].equals(band)


def test_zones_of_an_unknown_type():
    s = load_scenario(EXAMPLES / "seed.yaml")
    with pytest.raises(InputError, match="unknown robot type 'tank'"):
        s.zones("tank")


# --------------------------------------------------------------------------------------------
# starts in zones


@pytest.mark.parametrize(
    ("extra", "words"),
    [
        (
            "types: {ground: {avoid: [Water]}}\nrobots: [[1, 1], {at: [7, 7], type: ground}]",
            "the start (7, 7) is in region Water, which type ground avoids",
        ),
        (
            "types: {ground: {avoid: [Water], radius: 0.3}}\n"
            "robots: [[1, 1], {at: [5.8, 7], type: ground}]",
            "the start (5.8, 7) is within radius 0.3 of region Water, which type ground avoids",
        ),
        (
            "types: {ground: {radius: 0.3}}\nrobots: [[1, 1], {at: [3.8, 2], type: ground}]",
            "the start (3.8, 2) is within radius 0.3 (type ground's) of an obstacle or the "
            "workspace boundary",
        ),
        (
            "types: {ground: {radius: 0.3}}\nrobots: [[1, 1], {at: [0.2, 2], type: ground}]",
            "within radius 0.3 (type ground's) of an obstacle or the workspace boundary",
        ),
    ],
)
def test_starts_in_zones_refused(tmp_path, extra, words):
    refused(tmp_path, extra + "\n", "robots[1]", words)


def test_start_on_a_low_obstacle_refused(tmp_path):
    refused(
        tmp_path,
        "  - {box: [0, 5, 2, 6], blocks: [ground]}\n" + LOW.replace("[1, 1]", "[1, 5.5]"),
        "robots[0]",
        "the start (1, 5.5) is on an obstacle that blocks type ground (obstacles[1])",
    )
    refused(
        tmp_path,
        "  - {box: [0, 5, 2, 6], blocks: [ground]}\n"
        + LOW.replace("{avoid: [Water]}", "{avoid: [Water], radius: 0.3}").replace(
            "[1, 1]", "[1, 4.8]"
        ),
        "robots[0]",
        "the start (1, 4.8) is within radius 0.3 of an obstacle that blocks type ground",
    )


def test_start_on_a_zone_boundary_refused(tmp_path):
    refused(
        tmp_path,
        "  - {box: [0, 5, 2, 6], blocks: [ground]}\n" + LOW.replace("[1, 1]", "[1, 5]"),
        "robots[0]",
        "on an obstacle that blocks type ground",
    )


def test_a_drone_may_start_on_a_low_wall_and_in_avoided_water_of_others(tmp_path):
    s = load(
        tmp_path,
        "  - {box: [0, 5, 2, 6], blocks: [ground]}\n"
        + LOW.replace("[6.5, 1], type: drone", "[1, 5.5], type: drone")
        + "  - {at: [7, 7], type: drone}\n",
    )
    assert s.robot_types == ("ground", "drone", "drone")


# --------------------------------------------------------------------------------------------
# the example


def test_hetero_example_loads():
    s = load_scenario(EXAMPLES / "hetero.yaml")
    assert s.robot_names == ("g1", "g2", "g3", "d1")
    assert s.robot_types == ("ground", "ground", "ground", "drone")
    assert s.types["ground"].avoid == ("Water",)
    assert len(s.low_obstacles) == 1 and s.low_obstacles[0].blocks == {"ground"}
    assert len(s.obstacles) == 1
    assert set(s.zone_regions()) == {"~zone:ground"}
    formula = s.parse_spec()
    assert "count(" in str(formula)
    # the ground robots can still reach the Depot, only round the lake and the wall
    free = s.for_planning().free_space.difference(s.zones("ground"))
    parts = [p for p in shapely.get_parts(free) if p.covers(shapely.Point(1, 1))]
    assert len(parts) == 1 and parts[0].intersection(s.regions["Depot"]).area > 1
    assert not parts[0].intersects(s.regions["Survey"])
    straight = shapely.LineString([(1, 1), s.regions["Depot"].centroid.coords[0]])
    assert straight.intersects(s.zones("ground"))  # the short way is closed to them


# --------------------------------------------------------------------------------------------
# 3D


BASE3D = """\
workspace: [0, 0, 0, 4, 4, 3]
regions:
  A: {box: [0.2, 2.5, 0.5, 1.0, 3.5, 1.5]}
  B: {polygon: [[3, 2.5], [3.8, 2.5], [3.8, 3.5], [3, 3.5]], z: [0.5, 1.5]}
obstacles:
  - {box: [1.5, 0, 0, 2.0, 1.5, 3]}
"""


def test_3d_old_scenarios_get_defaults():
    s = load_scenario(EXAMPLES / "small3d.yaml")
    assert isinstance(s, Scenario3D)
    assert s.robot_names == tuple(f"r{i}" for i in range(s.n_robots))
    assert set(s.robot_types) == {"robot"}
    assert s.zone_regions() == {}


def test_3d_entries_and_types(tmp_path):
    s = load(
        tmp_path,
        """\
        robot_radius: 0.07
        margin: 0.05
        types:
          big: {radius: 0.2, speed: 0.5, avoid: [B]}
        robots:
          - [0.5, 0.5, 1]
          - {name: heavy, at: [1, 2, 1], type: big}
        spec: "A@heavy & final(B@robot)"
        """,
        BASE3D,
    )
    assert isinstance(s, Scenario3D)
    assert s.robot_names == ("r0", "heavy")
    assert s.robot_types == ("robot", "big")
    assert s.radius_of(1) == 0.2 and s.radius_of(0) == 0.07
    assert s.type_clearance("big") == pytest.approx(0.25)
    assert "A@heavy" in str(s.parse_spec())
    zones = s.zones("big")
    # B grown by 0.25, the obstacle grown by 0.25 (clipped), six wall slabs
    assert len(zones) == 1 + 1 + 6
    assert zones[0].bounds == pytest.approx((2.75, 2.25, 0.25, 4.0, 3.75, 1.75))
    assert s.zones("robot") == ()
    regions = s.zone_regions()
    assert sorted(regions)[:2] == ["~zone:big:0", "~zone:big:1"]
    assert len(regions) == 8


@pytest.mark.parametrize(
    ("extra", "field", "words"),
    [
        (
            "types: {big: {avoid: [B]}}\nrobots: [{at: [3.4, 3, 1], type: big}]",
            "robots[0]",
            "the start (3.4, 3, 1) is in region B, which type big avoids",
        ),
        (
            "types: {big: {avoid: [B]}}\nrobots: [{at: [2.9, 3, 1], type: big}]",
            "robots[0]",
            "is within radius + margin = 0.12 m of region B, which type big avoids",
        ),
        (
            "types: {big: {radius: 0.3}}\nrobots: [{at: [0.2, 2, 1], type: big}]",
            "robots[0]",
            "closer than radius + margin = 0.35 m (type big's) to a wall or an obstacle",
        ),
        (
            "types: {big: {avoid: [C]}}\nrobots: [[1, 2, 1]]",
            "types.big.avoid[0]",
            "unknown region 'C'",
        ),
        ("robots: [{name: A, at: [1, 2, 1]}]", "robots[0].name", "is also a region's name"),
        ("robots: [{at: [1, 2], name: x}]", "robots[0].at", "expected a point"),
        ("robots: []", "robots", "the team is empty: give at least one start [x, y, z]"),
    ],
)
def test_3d_errors(tmp_path, extra, field, words):
    refused(tmp_path, extra + "\n", field, words, BASE3D)


def test_3d_refuses_blocks(tmp_path):
    refused(
        tmp_path,
        "  - {box: [3, 0, 0, 3.5, 1, 1], blocks: [robot]}\nrobots: [[1, 2, 1]]\n",
        "obstacles[1].blocks",
        "obstacles take no `blocks` in 3D",
        BASE3D,
    )


def test_scenario_from_dict_without_lines():
    s = scenario_from_dict(
        {
            "workspace": [0, 0, 4, 4],
            "types": {"ground": {"radius": 0.5}},
            "robots": [{"name": "g", "at": [2, 2], "type": "ground"}],
        }
    )
    assert s.robot_names == ("g",)
    assert s.zones("ground").area == pytest.approx(16 - 9)
