"""Flight documents: the simulated flight (``petriplan-flight/1``) and the CRTP mission
(``petriplan-crtp-mission/1``) files, written, read back validated and judged by verify."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from petriplan.cli import main
from petriplan.errors import PlanFileError
from petriplan.io.flight_json import read_flight
from petriplan.io.judged import read_judged
from petriplan.io.mission_json import parse_mission, read_mission

SMALL3D = str(Path(__file__).resolve().parent.parent / "examples" / "small3d.yaml")


@pytest.fixture(scope="module")
def flight_file(tmp_path_factory):
    out = tmp_path_factory.mktemp("fly") / "flight.json"
    assert main(["fly", SMALL3D, "--out", str(out), "-q"]) == 0
    return out


def test_flight_file_reads_back_and_verifies(flight_file, capsys):
    doc = read_flight(flight_file)
    raw = json.loads(flight_file.read_text())
    assert raw["format"] == "petriplan-flight/1" and doc.verified is True
    assert len(doc.drones) == len(raw["drones"])
    d0 = doc.drones[0]
    assert d0.xyz.shape == (len(d0.t), 3) and d0.reference is not None
    assert np.allclose(d0.xyz, raw["drones"][0]["xyz"])
    assert read_judged(flight_file).verified is True
    capsys.readouterr()
    assert main(["verify", SMALL3D, str(flight_file)]) == 0
    assert "meets the mission" in capsys.readouterr().out


def test_a_tampered_flight_fails_verify(flight_file, tmp_path, capsys):
    raw = json.loads(flight_file.read_text())
    d = raw["drones"][0]
    d["xyz"] = [d["xyz"][0]] * len(d["xyz"])  # drone 0 never leaves its start
    bad = tmp_path / "tampered.json"
    bad.write_text(json.dumps(raw))
    assert main(["verify", SMALL3D, str(bad)]) == 3
    assert "meets the mission" not in capsys.readouterr().out


def test_the_wrong_tag_is_refused(flight_file, tmp_path, capsys):
    with pytest.raises(PlanFileError, match="expected format 'petriplan-crtp-mission/1'") as e:
        read_mission(flight_file)
    assert e.value.field == "format" and e.value.source == str(flight_file)
    raw = json.loads(flight_file.read_text())
    raw["format"] = "petriplan-crtp-mission/1"  # a flight file passed off as a CRTP mission
    other = tmp_path / "other.json"
    other.write_text(json.dumps(raw))
    with pytest.raises(PlanFileError, match="expected format 'petriplan-flight/1'"):
        read_flight(other)
    with pytest.raises(PlanFileError) as e:
        read_judged(other)  # judged as a CRTP mission: its fields are missing
    assert e.value.field in ("uris", "tolerance_m") and e.value.source == str(other)
    raw["format"] = "petriplan-flight/2"
    other.write_text(json.dumps(raw))
    assert main(["verify", SMALL3D, str(other)]) == 2
    err = capsys.readouterr().err
    assert "other.json" in err and "petriplan-crtp-mission/1" in err and "flight/2" in err


def _mission(**change):
    doc = {
        "format": "petriplan-crtp-mission/1",
        "spec": "F",
        "scenario": "s",
        "uris": ["udp://127.0.0.1:1"],
        "tolerance_m": 0.1,
        "verified": True,
        "problems": [],
        "drones": [
            {
                "t": [0.0, 0.1, 0.2],
                "xyz": [[0, 0, 0], [0, 0, 1], [1, 0, 1]],
                "start": [0, 0, 1],
                "judged": [1, 3],
            }
        ],
    }
    doc.update(change)
    return doc


def test_mission_document_fields_are_checked():
    m = parse_mission(_mission(), "m.json")
    assert m.drones[0].judged_xyz.tolist() == [[0, 0, 1], [1, 0, 1]]
    bad_drone = dict(_mission()["drones"][0], judged=[2, 5])
    for change, field in [
        ({"tolerance_m": 0}, "tolerance_m"),
        ({"uris": "udp://x"}, "uris"),
        ({"verified": "yes"}, "verified"),
        ({"drones": []}, "drones"),
        ({"drones": [bad_drone]}, "drones[0].judged"),
        ({"drones": [dict(bad_drone, judged=[0, 1], t=[0.0, 0.2, 0.1])]}, "drones[0].t"),
    ]:
        with pytest.raises(PlanFileError) as e:
            parse_mission(_mission(**change), "m.json")
        assert e.value.field == field and e.value.source == "m.json"
