"""3D scenarios: loading and validation, the prism decomposition, planning and verification."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import shapely

from petriplan.cli import main
from petriplan.geometry import decompose
from petriplan.pipeline import plan_mission
from petriplan.scenario import load_scenario
from petriplan.spec import parse
from petriplan.verify import verify_paths

LAB = Path(__file__).resolve().parent.parent / "examples" / "lab3d.yaml"


@pytest.fixture(scope="module")
def lab():
    return load_scenario(LAB)


def free_volume(scenario, clearance):
    """Free volume by integrating the free footprint area over z (exact for prisms)."""
    ws, obs = scenario.inflated(clearance)
    cuts = sorted(
        {ws.zmin, ws.zmax, *[min(max(z, ws.zmin), ws.zmax) for o in obs for z in (o.zmin, o.zmax)]}
    )
    total = 0.0
    for z0, z1 in zip(cuts[:-1], cuts[1:], strict=True):
        zm = 0.5 * (z0 + z1)
        blocked = [o.footprint for o in obs if o.zmin < zm < o.zmax]
        fp = ws.footprint.difference(shapely.union_all(blocked)) if blocked else ws.footprint
        total += fp.area * (z1 - z0)
    return total


@pytest.mark.parametrize("method", ["triangular", "rectangular"])
def test_prism_cells_partition_free_space(lab, method):
    d = decompose(lab, method)
    assert d.dim == 3
    assert d.volumes.sum() == pytest.approx(free_volume(lab, lab.clearance), rel=1e-9)
    ws, obs = lab.inflated(lab.clearance)
    for cell in d.cells:
        assert cell.zmin >= ws.zmin - 1e-12 and cell.zmax <= ws.zmax + 1e-12
        # inside no inflated obstacle
        for o in obs:
            overlap_z = min(cell.zmax, o.zmax) - max(cell.zmin, o.zmin)
            if overlap_z > 1e-12:
                assert cell.footprint.intersection(o.footprint).area < 1e-12
    # cells do not overlap: in every layer their footprints partition the layer
    for dec in d.layer_cells:
        if dec is None:
            continue
        areas = shapely.area(np.array(dec.cells, dtype=object))
        union = shapely.union_all(list(dec.cells))
        assert areas.sum() == pytest.approx(union.area, rel=1e-9)


@pytest.mark.parametrize("method", ["triangular", "rectangular"])
def test_prism_labels_are_exact(lab, method):
    d = decompose(lab, method)
    for g, region in enumerate(lab.region_prisms):
        for c, cell in enumerate(d.cells):
            dz = max(0.0, min(cell.zmax, region.zmax) - max(cell.zmin, region.zmin))
            vol = cell.footprint.intersection(region.footprint).area * dz
            if d.labels[c, g]:
                assert vol == pytest.approx(cell.volume, rel=1e-7)
            else:
                assert vol == pytest.approx(0.0, abs=1e-9)


def test_prism_adjacency_is_symmetric_with_faces_of_positive_area(lab):
    d = decompose(lab)
    A = d.adjacency
    assert (A != A.T).nnz == 0
    assert (d.edges[:, 0] < d.edges[:, 1]).all()
    assert (d.face_areas > 1e-9).all()
    for (i, j), mid, vertical in zip(d.edges, d.edge_midpoints, d.face_vertical, strict=True):
        a, b = d.cells[i], d.cells[j]
        for cell in (a, b):  # the face centroid lies on both cells' boundaries
            assert d.boundary_distance(int(i if cell is a else j), mid) < 1e-9
        if vertical:
            assert a.zmax == pytest.approx(b.zmin) or b.zmax == pytest.approx(a.zmin)
        else:
            assert a.zmin == pytest.approx(b.zmin) and a.zmax == pytest.approx(b.zmax)


def test_3d_plan_is_verified(lab):
    res = plan_mission(lab)
    assert res.plan.status.has_plan and res.verdict.ok
    assert all(np.asarray(p).shape[1] == 3 for p in res.paths)
    assert set(res.verdict.final) >= {"C", "D"} and "N" not in res.verdict.visited


def test_3d_verifier_catches_collisions_and_misses(lab):
    res = plan_mission(lab)
    spec = parse(lab.spec, lab.region_names)
    paths = [np.array(p) for p in res.paths]
    bad = [p.copy() for p in paths]
    bad[0] = np.vstack([bad[0][:1], [[1.95, 0.5, 1.0]], bad[0][1:]])  # into the wall
    v = verify_paths(lab, spec, bad)
    assert any("obstacle" in p for p in v.problems)
    bad = [p.copy() for p in paths]
    bad[1] = np.vstack([bad[1][:1], [[2.75, 0.5, 0.9]], bad[1][:1], bad[1][1:]])  # into N
    v = verify_paths(lab, spec, bad)
    assert any("'!N' is false" in p for p in v.problems)
    flat = [p[:, :2] for p in paths]
    v = verify_paths(lab, spec, flat)
    assert any("[x, y, z]" in p for p in v.problems)


def test_3d_cli_plan_and_verify(tmp_path, capsys):
    out = tmp_path / "p.json"
    assert main(["plan", str(LAB), "--out", str(out), "--plot", str(tmp_path / "p.png")]) == 0
    assert (tmp_path / "p.png").read_bytes()[:4] == b"\x89PNG"
    assert main(["verify", str(LAB), str(out)]) == 0
    capsys.readouterr()


GOOD3D = """\
workspace: [0, 0, 0, 4, 2.5, 2.8]
obstacles:
  - {box: [1.5, 0, 0, 2.0, 1.5, 2.8]}
regions:
  A: {box: [0.2, 0.2, 0.8, 0.8, 0.8, 1.4]}
  B: {polygon: [[3, 1.5], [3.8, 1.5], [3.8, 2.3], [3, 2.3]], z: [0.5, 1.5]}
robots:
  - [0.3, 2.2, 0.3]
spec: "A & final(B)"
"""


@pytest.mark.parametrize(
    "text, needle",
    [
        (GOOD3D.replace("[0.3, 2.2, 0.3]", "[1.7, 0.5, 1.0]"), "inside an obstacle"),
        (GOOD3D.replace("[0.3, 2.2, 0.3]", "[0.3, 2.2, 3.5]"), "outside the workspace"),
        (
            GOOD3D.replace("[0.3, 2.2, 0.3]", "[0.3, 2.45, 0.3]"),
            "closer than robot_radius + margin",
        ),
        (GOOD3D.replace("[0.3, 2.2, 0.3]", "[0.3, 2.2]"), "expected a point"),
        (
            GOOD3D.replace("{box: [1.5, 0, 0, 2.0, 1.5, 2.8]}", "{box: [1.5, 0, 0, 2.0, 1.5]}"),
            "6 numbers",
        ),
        (
            GOOD3D.replace(
                "{box: [1.5, 0, 0, 2.0, 1.5, 2.8]}", "{box: [1.5, 0, 0, 2.0, 1.5, 3.8]}"
            ),
            "not inside the workspace",
        ),
        (GOOD3D.replace("z: [0.5, 1.5]", "z: [1.5, 0.5]"), "zmin < zmax"),
        (GOOD3D.replace("z: [0.5, 1.5]", "height: [0.5, 1.5]"), "expected keys"),
        (GOOD3D + "robot_radius: -1\n", "must be >= 0"),
        (GOOD3D + "wind: 3\n", "unknown key 'wind'"),
        (GOOD3D.replace('"A & final(B)"', '"A & final(Q)"'), "unknown region 'Q'"),
    ],
)
def test_bad_3d_input_exits_2(tmp_path, capsys, text, needle):
    path = tmp_path / "s3.yaml"
    path.write_text(text)
    code = main(["plan", str(path)])
    err = capsys.readouterr().err
    assert code == 2 and needle in err and "Traceback" not in err
