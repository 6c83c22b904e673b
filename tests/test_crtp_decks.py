"""Decks from a scenario: a robot type's ``decks`` make its simulated Crazyflies report them
(``deck.<name>`` = 1, as cflib's ``sbs_motion_commander.py`` checks for the Flow deck), through
``ServerConfig.drone_decks``, ``petriplan crazyflie serve --scenario`` and bad names refused."""

from __future__ import annotations

import subprocess
import sys
import textwrap
import threading

import pytest

from petriplan.crtp import CrazyflieServer, ServerConfig
from petriplan.errors import InputError, ScenarioError
from petriplan.scenario import load_scenario

pytest.importorskip("cflib", reason="cflib (pip install 'petriplan[crazyflie]') is not installed")

SCENARIO = """\
name: decks
workspace: [0, 0, 0, 2, 2, 1.5]
types:
  flow: {decks: [bcFlow2]}
  lh: {decks: [bcLighthouse4, bcLedRing]}
robots:
  - {at: [0.3, 0.3, 0.5], type: flow}
  - {at: [1.0, 0.3, 0.5], type: lh}
  - [1.5, 1.5, 0.5]
spec: "true"
"""


def write(tmp_path, text: str):
    path = tmp_path / "decks.yaml"
    path.write_text(textwrap.dedent(text))
    return path


def test_a_robot_type_names_its_decks(tmp_path):
    scen = load_scenario(write(tmp_path, SCENARIO))
    assert [scen.robot_type(i).decks for i in range(3)] == [
        ("bcFlow2",),
        ("bcLighthouse4", "bcLedRing"),
        (),
    ]


@pytest.mark.parametrize(
    ("decks", "field"),
    [
        ("bcFlow2", "types.flow.decks"),
        ("[flow2]", "types.flow.decks[0]"),
        ("[3]", "types.flow.decks[0]"),
    ],
)
def test_a_malformed_deck_list_is_a_scenario_error(tmp_path, decks, field):
    text = SCENARIO.replace("{decks: [bcFlow2]}", f"{{decks: {decks}}}")
    with pytest.raises(ScenarioError) as info:
        load_scenario(write(tmp_path, text))
    assert info.value.field == field


def test_each_drone_reports_its_own_decks_to_cflib():
    import cflib.crtp
    from cflib.crazyflie import Crazyflie
    from cflib.crazyflie.syncCrazyflie import SyncCrazyflie

    cflib.crtp.init_drivers()
    cfg = ServerConfig(
        n_drones=2,
        base_port=0,
        decks=("bcZRanger2",),
        drone_decks=(("bcFlow2",), ("bcLighthouse4",)),
    )
    got: dict[int, dict[str, int]] = {}
    with CrazyflieServer(cfg) as srv:
        for i, uri in enumerate(srv.uris):

            def read(i=i, uri=uri) -> None:
                with SyncCrazyflie(uri, cf=Crazyflie(rw_cache=None)) as scf:
                    scf.wait_for_params()
                    got[i] = {
                        d: int(scf.cf.param.get_value(f"deck.{d}"))
                        for d in ("bcFlow2", "bcLighthouse4", "bcZRanger2")
                    }

            t = threading.Thread(target=read, daemon=True)
            t.start()
            t.join(30.0)
            assert not t.is_alive(), "cflib did not connect within 30 s"
    assert got[0] == {"bcFlow2": 1, "bcLighthouse4": 0, "bcZRanger2": 1}
    assert got[1] == {"bcFlow2": 0, "bcLighthouse4": 1, "bcZRanger2": 1}


def test_per_drone_decks_are_checked():
    with pytest.raises(InputError) as info:
        ServerConfig(n_drones=2, drone_decks=(("bcFlow2",),))
    assert info.value.field == "drone_decks"
    with pytest.raises(InputError):
        ServerConfig(n_drones=1, drone_decks=(("bcNoSuchDeck",),))


def test_serve_refuses_a_scenario_deck_the_simulator_has_not(tmp_path):
    path = write(tmp_path, SCENARIO.replace("bcFlow2", "bcNoSuchDeck"))
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "petriplan",
            "crazyflie",
            "serve",
            "--scenario",
            str(path),
            "--port",
            "0",
            "--duration",
            "0.2",
            "--quiet",
        ],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 2
    assert "--scenario" in proc.stderr and "bcNoSuchDeck" in proc.stderr
    assert "Traceback" not in proc.stderr
