from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"


@pytest.fixture(scope="session")
def seed_scenario():
    from petriplan.scenario import load_scenario

    return load_scenario(EXAMPLES / "seed.yaml")


@pytest.fixture(scope="session")
def grid_scenario():
    from petriplan.scenario import load_scenario

    return load_scenario(EXAMPLES / "rmtool_grid.yaml")


@pytest.fixture(scope="session")
def seed_model(seed_scenario):
    from petriplan.geometry import decompose
    from petriplan.petri import team_model

    d = decompose(seed_scenario)
    return d, team_model(d, seed_scenario.robots)


@pytest.fixture
def servers():
    """Factory of started simulated-Crazyflie servers (``ServerConfig`` keywords, system-picked
    ports by default), all stopped at the end of the test."""
    from petriplan.crtp import CrazyflieServer, ServerConfig

    made: list = []

    def make(**kwargs):
        kwargs.setdefault("base_port", 0)
        srv = CrazyflieServer(ServerConfig(**kwargs)).start()
        made.append(srv)
        return srv

    yield make
    for srv in made:
        srv.stop()


def pytest_configure(config):
    """Register the ``slow`` marker (tests of more than about 5 s) unless a config file does."""
    registered = config.getini("markers")
    if not any(line.split(":")[0].strip() == "slow" for line in registered):
        config.addinivalue_line("markers", "slow: takes more than about 5 s")
