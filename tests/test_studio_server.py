"""The studio's server, run for real (``petriplan studio`` on a loopback port) and asked over
HTTP: loopback only, errors as JSON with the command line's messages, bounded requests, no file
outside its folder, jobs that do not mix and that Cancel really stops."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

pytest.importorskip("starlette")
pytest.importorskip("uvicorn")
httpx = pytest.importorskip("httpx")

from studio_server import EXAMPLES, StudioServer, cli_error, wait_job  # noqa: E402

BAD = "workspace: [0, 0, 10, 10]\nrobots:\n  - [1, 1]\n  - [20, 1]\n"


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    root = tmp_path_factory.mktemp("studio")
    for name in ("seed.yaml", "small3d.yaml"):
        shutil.copy(EXAMPLES / name, root / name)
    (root / "bad.yaml").write_text(BAD)
    outside = root.parent / "outside.yaml"
    outside.write_text((EXAMPLES / "seed.yaml").read_text())
    (root / "link.yaml").symlink_to(outside)
    return root


@pytest.fixture(scope="module")
def server(folder):
    with StudioServer(folder, "seed.yaml") as s:
        yield s


@pytest.fixture()
def client(server):
    with httpx.Client(base_url=server.url, timeout=60) as c:
        yield c


def _seed(client) -> dict:
    return client.get("/api/scenario", params={"name": "seed.yaml"}).json()["document"]


def _plan(client, document, name="seed.yaml", mission=None, **options) -> str:
    body = {
        "name": name,
        "document": document,
        "mission": mission or {"kind": "boolean", "text": ""},
        "options": options,
    }
    r = client.post("/api/plan", json=body)
    assert r.status_code == 202, r.text
    return r.json()["job"]


def _is_error(r, status: int, *words: str) -> dict:
    assert r.status_code == status, (r.status_code, r.text)
    assert r.headers["content-type"].startswith("application/json")
    body = r.json()
    assert set(body) >= {"error", "field"} and body["error"]
    assert "Traceback" not in r.text and 'File "' not in r.text
    for w in words:
        assert w in body["error"], body["error"]
    return body


# -- where it listens ---------------------------------------------------------------------------
def test_the_first_line_says_loopback_and_the_url(server):
    assert server.first_line.startswith("petriplan studio on http://127.0.0.1:")
    assert "this machine only: 127.0.0.1" in server.first_line
    assert server.first_line.split(" ")[3].endswith("/?scenario=seed.yaml")


def _listening_addresses(port: int) -> set[str]:
    """The local addresses of the listening TCP sockets on ``port`` (Linux /proc)."""
    found = set()
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        if not os.path.exists(table):
            continue
        for line in Path(table).read_text().splitlines()[1:]:
            local, state = line.split()[1], line.split()[3]
            address, hexport = local.split(":")
            if int(hexport, 16) == port and state == "0A":  # LISTEN
                found.add(address)
    return found


@pytest.mark.skipif(not os.path.exists("/proc/net/tcp"), reason="reads Linux's /proc/net/tcp")
def test_it_binds_loopback_only(server):
    port = int(server.url.rsplit(":", 1)[1])
    assert _listening_addresses(port) == {"0100007F"}  # 127.0.0.1, nothing else


def test_a_host_that_is_not_loopback_is_refused(server):
    r = httpx.get(server.url + "/api/info", headers={"Host": "evil.example:80"})
    _is_error(r, 403, "only on this machine")
    assert httpx.get(server.url + "/api/info", headers={"Host": "localhost:1"}).status_code == 200


def test_a_taken_port_is_exit_5(server, folder):
    port = server.url.rsplit(":", 1)[1]
    run = subprocess.run(
        [sys.executable, "-m", "petriplan", "studio", "--no-browser", "--port", port],
        capture_output=True,
        text=True,
        timeout=60,
        cwd=folder,
    )
    assert run.returncode == 5
    assert f"cannot listen on 127.0.0.1:{port}" in run.stderr and "Traceback" not in run.stderr


def test_ctrl_c_stops_it_cleanly(folder):
    with StudioServer(folder) as s:
        assert httpx.get(s.url + "/api/info").status_code == 200
        code = s.stop()
    assert code == 0, s.stderr
    assert "petriplan studio stopped" in s.stderr and "Traceback" not in s.stderr


# -- bad requests -------------------------------------------------------------------------------
def test_malformed_json_is_400_with_a_message(client):
    r = client.post("/api/scenario/check", content=b'{"document": {', headers={})
    _is_error(r, 400, "malformed JSON", "line 1")
    _is_error(client.post("/api/plan", content=b"[1, 2]"), 400, "expected a JSON object")
    _is_error(client.post("/api/plan", content=b"\xff\xfe"), 400, "not UTF-8")
    _is_error(client.post("/api/plan", content=b'{"a": NaN}'), 400, "NaN")
    _is_error(client.post("/api/plan", content=b"[" * 100_000), 400, "malformed JSON")
    body = client.post("/api/mission/check", json={"kind": "boolean", "text": 3})
    _is_error(body, 400, "'text' must be a text")
    opts = {"name": "seed.yaml", "document": {}, "options": {"k": [1]}}
    _is_error(client.post("/api/plan", json=opts), 400, "'options.k'")


def test_oversized_requests_are_413(client):
    big = b'{"text": "' + b"x" * (9 * 1024 * 1024) + b'"}'
    _is_error(client.post("/api/scenario/parse", content=big), 413, "limit")

    def chunks():  # no Content-Length: the body is counted as it comes
        yield b'{"text": "'
        for _ in range(10):
            yield b"x" * (1024 * 1024)
        yield b'"}'

    _is_error(client.post("/api/scenario/parse", content=chunks()), 413, "more than")


def test_unknown_routes_methods_and_jobs_are_json(client):
    _is_error(client.get("/api/nothing"), 404)
    _is_error(client.get("/api/plan"), 405)
    _is_error(client.get("/api/jobs/not-a-job"), 404, "no such job")
    _is_error(client.post("/api/jobs/not-a-job/cancel"), 404)


def test_unknown_options_and_mission_kinds_are_refused(client):
    body = {"name": "seed.yaml", "document": _seed(client), "options": {"colour": "red"}}
    _is_error(client.post("/api/plan", json=body), 422, "unknown option 'colour'")
    job = _plan(client, _seed(client), mission={"kind": "ctl", "text": "E F Y1"})
    view = wait_job(client, job)
    assert view["state"] == "failed" and "unknown mission kind 'ctl'" in view["error"]["error"]


# -- files: the folder and nothing else ---------------------------------------------------------
@pytest.mark.parametrize(
    "name",
    [
        "../outside.yaml",
        "..",
        "/etc/passwd",
        "sub/seed.yaml",
        "..\\outside.yaml",
        ".hidden.yaml",
        "seed.yaml\0.yaml",
        "C:seed.yaml",
        "seed.txt",
        "link.yaml",  # a symbolic link out of the folder
    ],
)
def test_no_file_outside_the_folder_is_read(client, name):
    body = _is_error(client.get("/api/scenario", params={"name": name}), 400)
    assert body["field"] == "name"


def test_path_tricks_in_urls_reach_nothing(client, server):
    for path in (
        "/static/../../pyproject.toml",
        "/static/%2e%2e/%2e%2e/pyproject.toml",
        "/api/jobs/x/..%2f..%2fpyproject.toml",
    ):
        r = httpx.get(server.url + path)
        assert r.status_code == 404 and "[project]" not in r.text


def test_no_file_outside_the_folder_is_written(client, folder):
    document = _seed(client)
    before = sorted(p.name for p in folder.parent.iterdir())
    for name in ("../evil.yaml", "/tmp/evil.yaml", "sub/evil.yaml", "link.yaml", "evil.sh"):
        r = client.post("/api/scenario/save", json={"name": name, "document": document})
        _is_error(r, 400)
    assert sorted(p.name for p in folder.parent.iterdir()) == before
    assert (folder.parent / "outside.yaml").read_text() == (EXAMPLES / "seed.yaml").read_text()


def test_the_listing_holds_the_folders_scenarios_only(client):
    names = [f["name"] for f in client.get("/api/files").json()["files"]]
    assert names == ["bad.yaml", "seed.yaml", "small3d.yaml"]  # not the link out


def test_save_validates_then_writes_atomically(client, folder):
    document = _seed(client)
    document["robots"] = [[1, 1], [2, 2]]
    r = client.post("/api/scenario/save", json={"name": "mine.yaml", "document": document})
    assert r.status_code == 200 and r.json() == {"saved": "mine.yaml"}
    back = client.get("/api/scenario", params={"name": "mine.yaml"}).json()
    assert back["document"] == document
    document["robots"] = [[1, 1], [99, 2]]
    r = client.post("/api/scenario/save", json={"name": "mine.yaml", "document": document})
    body = _is_error(r, 422, "mine.yaml", "outside the workspace")
    assert body["field"] == "robots[1]"
    assert client.get("/api/scenario", params={"name": "mine.yaml"}).json()["robots"] == 2
    assert not [p for p in folder.iterdir() if p.name.startswith(".") or "tmp" in p.name]


# -- the command line's messages ----------------------------------------------------------------
def test_a_bad_scenario_gives_the_command_lines_message(client, folder):
    expected = cli_error(folder, "plan", "bad.yaml")
    body = _is_error(client.get("/api/scenario", params={"name": "bad.yaml"}), 422)
    assert body["error"] == expected and body["field"] == "robots[1]" and body["line"] == 4
    parsed = client.post("/api/scenario/parse", json={"name": "bad.yaml", "text": BAD})
    assert _is_error(parsed, 422)["error"] == expected
    checked = client.post(
        "/api/scenario/check",
        json={"name": "bad.yaml", "document": {"workspace": [0, 0, 1], "robots": [[0, 0]]}},
    ).json()
    assert checked["ok"] is False and checked["field"].startswith("workspace")


def test_a_plan_option_the_command_line_refuses_fails_the_job_with_its_message(client, folder):
    expected = cli_error(folder, "plan", "seed.yaml", "--stages", "3")
    view = wait_job(client, _plan(client, _seed(client), stages=3))
    assert view["state"] == "failed"
    assert view["error"]["error"] == expected
    view = wait_job(client, _plan(client, _seed(client), k=0))
    assert view["state"] == "failed" and "argument --k" in view["error"]["error"]


@pytest.mark.parametrize(
    ("kind", "text", "column", "length"),
    [
        ("boolean", "Y1 & final(Y9)", 12, 2),
        ("boolean", "Y1 & & Y2", 6, 1),
        ("regex", ".* ; Y1 ; (Y2", 14, 1),
        ("omega", "(.* ; Y1)", None, None),
    ],
)
def test_missions_are_checked_at_their_column(client, kind, text, column, length):
    body = {"kind": kind, "text": text, "regions": ["Y1", "Y2"]}
    answer = client.post("/api/mission/check", json=body).json()
    assert answer["ok"] is False and answer["error"]
    if column is not None:
        assert answer["column"] == column and answer["length"] == length
        assert f"(column {column})" in answer["error"]
    ok = client.post(
        "/api/mission/check", json={"kind": "boolean", "text": "Y1 & !Y2", "regions": ["Y1", "Y2"]}
    ).json()
    assert ok == {"ok": True, "regions_used": ["Y1", "Y2"]}


# -- jobs --------------------------------------------------------------------------------------
def test_the_seed_plans_with_stages_downloads_and_the_clis_plan_file(client, folder, tmp_path):
    view = wait_job(client, _plan(client, _seed(client)))
    assert view["state"] == "done", view["error"]
    assert [s["name"] for s in view["stages"]] == ["decompose", "net", "solve", "paths", "verify"]
    result = view["result"]
    assert result["verdict"]["ok"] is True and result["has_plan"]
    assert len(result["cells"]) == 48 and all(len(c["polygon"]) >= 3 for c in result["cells"])
    cli_out = tmp_path / "cli.json"
    subprocess.run(
        [sys.executable, "-m", "petriplan", "plan", "seed.yaml", "--out", str(cli_out), "-q"],
        check=True,
        cwd=folder,
        timeout=60,
    )
    cli_doc = json.loads(cli_out.read_text())
    downloaded = client.get(f"/api/jobs/{view['job']}/plan.json")
    assert downloaded.headers["content-disposition"] == 'attachment; filename="seed-plan.json"'
    for doc in (downloaded.json(), result["plan"]):
        assert doc["robots"] == cli_doc["robots"] and doc["verified"] is True
    png = client.get(f"/api/jobs/{view['job']}/figure.png")
    assert png.headers["content-type"] == "image/png" and png.content[:4] == b"\x89PNG"
    svg = client.get(f"/api/jobs/{view['job']}/figure.svg").text
    assert "<svg" in svg
    assert "Y1" in client.get(f"/api/jobs/{view['job']}/scenario.yaml").text
    _is_error(client.get(f"/api/jobs/{view['job']}/secrets.txt"), 404)


def test_concurrent_plans_from_two_tabs_do_not_mix(server):
    with (
        httpx.Client(base_url=server.url, timeout=60) as a,
        httpx.Client(base_url=server.url, timeout=60) as b,
    ):
        seed = _seed(a)
        other = {**seed, "name": "other", "robots": [[1, 1], [3, 5.5], [4, 1.5], [1, 4]]}
        other["spec"] = "final(Y5) & final(Y3)"
        jobs: dict[str, str] = {}

        def go(tab, client, document, name):
            jobs[tab] = _plan(client, document, name=name)

        threads = [
            threading.Thread(target=go, args=("a", a, seed, "seed.yaml")),
            threading.Thread(target=go, args=("b", b, other, "other.yaml")),
        ]
        for t in threads:
            t.start()
        for t in threads:
            t.join(60)
        va, vb = wait_job(a, jobs["a"]), wait_job(b, jobs["b"])
    assert jobs["a"] != jobs["b"]
    pa, pb = va["result"]["plan"], vb["result"]["plan"]
    assert pa["scenario"] == "seed" and pb["scenario"] == "other"
    assert [r["start"] for r in pa["robots"]] == seed["robots"]
    assert [r["start"] for r in pb["robots"]] == other["robots"]
    assert pb["spec"] == "final(Y5) & final(Y3)"


def _slow_plan(client) -> str:
    """A plan that solves for many seconds: hard collisions on fine rectangular cells."""
    return _plan(
        client,
        _seed(client),
        decomposition="rectangular",
        cell_size=0.2,
        collisions="hard",
    )


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    with open(f"/proc/{pid}/stat") as f:  # a zombie not yet reaped is dead too
        return f.read().split(")")[-1].split()[0] != "Z"


@pytest.mark.skipif(not os.path.exists("/proc"), reason="reads /proc")
def test_cancel_kills_the_solve_and_the_server_stays_responsive(client):
    job = _slow_plan(client)
    view = wait_job(client, job, states=("running",))
    deadline = time.monotonic() + 60
    while view["stage"] != "solve" and view["state"] == "running":
        assert time.monotonic() < deadline, view
        time.sleep(0.05)
        view = client.get(f"/api/jobs/{job}").json()
    assert view["state"] == "running", view
    pid = view["worker"]
    assert _alive(pid)
    t0 = time.monotonic()
    assert client.post(f"/api/jobs/{job}/cancel").json() == {"state": "cancelled"}
    while _alive(pid):
        assert time.monotonic() - t0 < 5, "the worker still runs after Cancel"
        time.sleep(0.05)
    assert client.get(f"/api/jobs/{job}").json()["state"] == "cancelled"
    assert client.get("/api/info").status_code == 200
    after = wait_job(client, _plan(client, _seed(client)))
    assert after["state"] == "done" and after["result"]["verdict"]["ok"]
    assert client.get(f"/api/jobs/{job}").json()["state"] == "cancelled"
    _is_error(client.get(f"/api/jobs/{job}/plan.json"), 409, "no plan")


def test_the_server_answers_while_a_plan_solves(client):
    job = _slow_plan(client)
    wait_job(client, job, states=("running",))
    for _ in range(5):
        assert client.get("/api/info", timeout=2).status_code == 200
    client.post(f"/api/jobs/{job}/cancel")


def test_a_movingai_map_imports_and_plans(client):
    grid = "type octile\nheight 4\nwidth 6\nmap\n......\n.@@...\n.@@.@.\n......\n"
    scen = "version 1\n0\tm.map\t6\t4\t0\t0\t5\t3\t8\n0\tm.map\t6\t4\t5\t0\t0\t3\t8\n"
    r = client.post("/api/import/movingai", json={"map": grid, "scen": scen, "agents": 2})
    answer = r.json()
    assert r.status_code == 200 and answer["ok"] is True, answer
    document = answer["document"]
    assert document["workspace"] == [0, 0, 6, 4]
    blocked = sum(
        (b["box"][2] - b["box"][0]) * (b["box"][3] - b["box"][1])
        for b in (o for o in document["obstacles"])
    )
    assert blocked == grid.count("@")
    view = wait_job(client, _plan(client, document, name="m.yaml"))
    assert view["state"] == "done" and view["result"]["verdict"]["ok"], view["error"]
    bad = client.post("/api/import/movingai", json={"map": "type octile\nheight x\n", "agents": 1})
    _is_error(bad, 422, "m")


def test_animation_downloads_are_the_animate_commands(client):
    view = wait_job(client, _plan(client, _seed(client)))
    gif = client.get(f"/api/jobs/{view['job']}/animation.gif", timeout=180)
    assert gif.status_code == 200 and gif.content[:6] in (b"GIF89a", b"GIF87a")
    mp4 = client.get(f"/api/jobs/{view['job']}/animation.mp4", timeout=180)
    assert mp4.status_code == 200 and mp4.content[4:8] == b"ftyp"
    assert client.get(f"/api/jobs/{view['job']}").json()["files"] == sorted(
        ["animation.gif", "animation.mp4", "figure.png", "figure.svg", "plan.json"]
    )


def test_a_flight_of_a_3d_scenario(client):
    document = client.get("/api/scenario", params={"name": "small3d.yaml"}).json()["document"]
    body = {"name": "small3d.yaml", "document": document, "options": {"settle": 1}}
    r = client.post("/api/fly", json=body)
    assert r.status_code == 202
    view = wait_job(client, r.json()["job"], timeout_s=300)
    assert view["state"] == "done", view["error"]
    result = view["result"]
    assert result["verdict"]["ok"] is True and len(result["drones"]) == 3
    for drone in result["drones"]:
        assert 0 < drone["rms_error"] <= drone["max_error"] < 0.2
        t = [row[0] for row in drone["flown"]]
        assert t == sorted(t) and len(drone["flown"][0]) == 4
    assert view["progress"]["simulated"] == view["progress"]["total"] > 0
    flight = client.get(f"/api/jobs/{view['job']}/flight.json").json()
    assert flight == result["flight"] and flight["verified"] is True
    bad = {**body, "mission": {"kind": "ltl", "text": "F A"}}
    failed = wait_job(client, client.post("/api/fly", json=bad).json()["job"])
    assert "a flight plans a Boolean mission" in failed["error"]["error"]


def test_a_3d_plan_has_its_3d_picture(client):
    document = client.get("/api/scenario", params={"name": "small3d.yaml"}).json()["document"]
    view = wait_job(client, _plan(client, document, name="small3d.yaml"))
    assert view["state"] == "done" and view["result"]["dim"] == 3
    cells = view["result"]["cells"]
    assert cells and all(c["z"] is not None and c["z"][0] < c["z"][1] for c in cells)
    png = client.get(f"/api/jobs/{view['job']}/figure.png")
    assert png.status_code == 200 and png.content[:4] == b"\x89PNG"
    _is_error(client.get(f"/api/jobs/{view['job']}/animation.gif"), 409, "2D")
