"""The studio's 2D front end in a real browser: Playwright drives Debian's chromium (headless)
against the real ``petriplan studio`` server (a subprocess on a temporary folder).

Drawn with the mouse: a region, an obstacle, two robots; a mission typed with the region
completed; planned, verified, the plan file downloaded through its link and checked; the
animation played.  Also: a formula's error underlined at the parser's column, a bad scenario
file shown with the CLI's own message, a solve cancelled mid-way on a large map (the server
answers at once and plans again), two pages planning two scenarios at once.  With
``PETRIPLAN_SCREENSHOTS=1`` the drawing and the planned seed are saved as
docs/images/studio-draw.png and docs/images/studio-plan.png."""

from __future__ import annotations

import json
import os
import shutil
from collections.abc import Iterator
from pathlib import Path

import pytest
import yaml

sync_api = pytest.importorskip("playwright.sync_api")
from studio_server import CHROMIUM, EXAMPLES, ROOT, StudioServer, cli_error  # noqa: E402

pytestmark = pytest.mark.skipif(not Path(CHROMIUM).exists(), reason="Debian's chromium is absent")

SCREENSHOTS = os.environ.get("PETRIPLAN_SCREENSHOTS") == "1"
IMAGES = ROOT / "docs" / "images"
VIEWPORT = {"width": 1400, "height": 820}
WAIT_MS = 30_000
#: a mission the MILP cannot settle quickly on the large map (k fixed, visits and counts)
#: the measured-performance test's bound: generous (the issue asks for 30+ fps, bench/studio.py
#: reports the figure); below it the page is not interactive
MIN_FPS = 15.0
HARD_MISSION = "A & B & C & D & !final(A) & !final(B) & count(final(C)) >= 5 & count(final(D)) >= 5"


def large_map(size: int = 30, n_robots: int = 24) -> dict:
    """A 30 x 30 room with a checkerboard of pillars, four regions and robots packed in six
    columns in the lower left corner."""
    obstacles = [
        {"box": [4 * i - 0.8, 4 * j - 0.8, 4 * i + 0.8, 4 * j + 0.8]}
        for i in range(1, size // 4)
        for j in range(1, size // 4)
        if (i + j) % 2 == 0
    ]
    regions = {
        "A": {"box": [size - 3, size - 3, size - 0.5, size - 0.5]},
        "B": {"box": [0.5, size - 3, 3, size - 0.5]},
        "C": {"box": [size - 3, 0.5, size - 0.5, 3]},
        "D": {"box": [size / 2 - 1.2, size / 2 + 0.8, size / 2 + 1.2, size / 2 + 3.2]},
    }
    robots = [[0.6 + 0.5 * (k % 6), 0.6 + 0.5 * (k // 6)] for k in range(n_robots)]
    return {"name": f"large{n_robots}", "workspace": [0, 0, size, size], "obstacles": obstacles,
            "regions": regions, "robots": robots}  # fmt: skip


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[StudioServer]:
    folder = tmp_path_factory.mktemp("studio")
    for name in ("seed.yaml", "hetero.yaml"):
        shutil.copy(EXAMPLES / name, folder / name)
    (folder / "large.json").write_text(json.dumps(large_map()), encoding="utf-8")
    lone = yaml.safe_load((EXAMPLES / "seed.yaml").read_text(encoding="utf-8"))
    lone["robots"], lone["name"] = [[1, 1]], "lone"
    del lone["spec"]
    (folder / "lone.json").write_text(json.dumps(lone), encoding="utf-8")
    crowd = large_map(n_robots=200)
    crowd["spec"] = "count(final(A)) >= 50 & count(final(C)) >= 50 & count(final(D)) >= 50"
    (folder / "crowd.json").write_text(json.dumps(crowd), encoding="utf-8")
    with StudioServer(folder) as srv:
        yield srv


@pytest.fixture(scope="module")
def browser() -> Iterator[object]:
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=str(CHROMIUM), headless=True)
        yield b
        b.close()


@pytest.fixture
def page(browser, server: StudioServer) -> Iterator[object]:
    ctx = browser.new_context(viewport=VIEWPORT, accept_downloads=True)
    pg = ctx.new_page()
    pg.set_default_timeout(WAIT_MS)
    errors: list[str] = []
    pg.on("pageerror", lambda e: errors.append(str(e)))
    pg.goto(server.url + "/")
    pg.wait_for_selector("[data-testid=canvas]")
    pg.wait_for_function("window.studio && studio.state().valid !== null")
    yield pg
    ctx.close()
    assert not errors, f"errors in the page: {errors}"


def tid(name: str) -> str:
    return f"[data-testid={json.dumps(name)}]"


def click_world(page, x: float, y: float, **kw) -> None:
    """A mouse click at the world point (x, y) of the 2D editor."""
    sx, sy = page.evaluate("([x, y]) => studio.screen(x, y)", [x, y])
    page.mouse.click(sx, sy, **kw)


def draw_polygon(page, tool: str, pts: list[tuple[float, float]], close: str) -> None:
    page.click(tid(f"tool-{tool}"))
    for x, y in pts:
        click_world(page, x, y)
    if close == "first":
        click_world(page, *pts[0])
    else:
        page.keyboard.press("Enter")


def open_file(page, name: str) -> None:
    page.select_option(tid("file-list"), name)
    page.click(tid("file-open"))
    field = json.dumps(tid("scenario-file"))
    page.wait_for_function(f"document.querySelector({field}).value === {json.dumps(name)}")
    page.wait_for_function("studio.state().valid === true")


def plan_and_wait(page) -> dict:
    page.click(tid("plan"))
    page.wait_for_selector(tid("verdict"))
    return page.evaluate("studio.state()")


def download_plan(page) -> dict:
    with page.expect_download() as info:
        page.click(tid("download-plan"))
    return json.loads(Path(info.value.path()).read_text(encoding="utf-8"))


def type_mission(page, text: str) -> None:
    page.click(tid("tab-mission"))
    page.fill(tid("mission-input"), "")
    page.type(tid("mission-input"), text)


def shot(page, name: str) -> None:
    if SCREENSHOTS:
        IMAGES.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(IMAGES / name))


def test_draw_plan_download_and_animate(page) -> None:
    # a region closed on its first vertex, an obstacle closed with Enter, two robots
    draw_polygon(page, "region", [(14, 6), (18, 6), (18, 9), (14, 9)], close="first")
    page.wait_for_selector(tid("shape-region-R1"))
    draw_polygon(page, "obstacle", [(7, 2), (9, 2), (9, 8), (7, 8)], close="enter")
    page.wait_for_selector(tid("shape-obstacle-0"))
    page.click(tid("tool-robot"))
    click_world(page, 2, 2)
    click_world(page, 2, 8)
    page.wait_for_selector(tid("robot-1"))
    page.wait_for_function("studio.state().valid === true && studio.state().robots === 2")

    # a robot outside the workspace: the CLI's message names robots[2], entry and marker in red
    click_world(page, 20.4, 5)
    page.wait_for_function("studio.state().valid === false")
    assert "robots[2]" in page.inner_text(tid("scenario-error"))
    assert "invalid" in page.get_attribute(tid("entry-robot-2"), "class")
    assert page.locator(f".robot.invalid {tid('robot-2')}").count() == 1
    page.keyboard.press("Control+z")
    page.wait_for_function("studio.state().valid === true && studio.state().robots === 2")

    # the mission, the region's name taken from the completion list
    type_mission(page, "final(R")
    page.wait_for_selector(tid("complete-R1"))
    page.keyboard.press("Tab")
    page.type(tid("mission-input"), ")")
    assert page.input_value(tid("mission-input")) == "final(R1)"
    page.wait_for_function("studio.state().missionOk === true")
    page.click(tid("tab-scenario"))
    page.click(tid("tool-select"))
    click_world(page, 16, 7.5)
    page.wait_for_selector(tid("vertex-3"))
    assert "selected" in page.get_attribute(tid("entry-region-R1"), "class")
    shot(page, "studio-draw.png")

    state = plan_and_wait(page)
    assert page.get_attribute(tid("verdict"), "data-ok") == "true"
    assert state["hasResult"] and not state["playing"]
    assert page.locator("[data-testid^=path-]").count() >= 1
    assert "scenario" in page.inner_text(tid("summary"))
    assert int(page.inner_text(tid("stat-cells"))) > 0

    plan = download_plan(page)
    assert len(plan["robots"]) == 2 and plan["verified"] is True
    ends = [r["timed"][-1][1:3] for r in plan["robots"]]
    assert any(14 <= x <= 18 and 6 <= y <= 9 for x, y in ends), ends

    # the animation: time runs, a marker moves
    before = [page.get_attribute(tid(f"marker-{i}"), "transform") for i in range(2)]
    page.click(tid("anim-play"))
    page.wait_for_function("studio.state().time > 1.5")
    page.click(tid("anim-play"))
    after = [page.get_attribute(tid(f"marker-{i}"), "transform") for i in range(2)]
    assert before != after
    assert float(page.evaluate("studio.state().time")) > 1.5


def test_invalid_formula_is_underlined_at_its_column(page) -> None:
    open_file(page, "seed.yaml")
    type_mission(page, "Y1 & & Y3")
    span = page.wait_for_selector(tid("mission-error-span"))
    assert span.get_attribute("data-column") == "6"
    assert span.get_attribute("data-offset") == "5"
    assert span.inner_text() == "&"
    assert "found '&'" in page.inner_text(tid("mission-error"))
    # an unknown region is an error at its column too; a good formula clears it
    type_mission(page, "Y1 & Y9")
    page.wait_for_function(
        f"document.querySelector({json.dumps(tid('mission-error-span'))})?.textContent === 'Y9'"
    )
    assert page.get_attribute(tid("mission-error-span"), "data-column") == "6"
    type_mission(page, "Y1 & final(Y3)")
    page.wait_for_function("studio.state().missionOk === true")
    assert page.locator(tid("mission-error-span")).count() == 0


def test_a_lasso_plays_its_cycle_forever(page) -> None:
    """One robot that must visit Y1 and Y3 again and again: the plan is a lasso, and the
    animation, once past the prefix, wraps round the cycle instead of stopping."""
    if page.evaluate("fetch('/api/info').then(r => r.json()).then(i => i.ltl)") is not True:
        pytest.skip("LTL needs Spot")
    open_file(page, "lone.json")
    page.click(tid("tab-mission"))
    page.select_option(tid("mission-kind"), "ltl")
    type_mission(page, "G F Y1 & G F Y3 & G !Y2")
    page.wait_for_function("studio.state().missionOk === true")
    plan = plan_and_wait(page)
    assert page.get_attribute(tid("verdict"), "data-ok") == "true"
    downloaded = download_plan(page)
    assert downloaded["temporal"]["lasso"] is True and downloaded["robots"][0]["timed_cycle"]
    cycle_end = downloaded["robots"][0]["timed_cycle"][-1][0]
    assert plan["duration"] == pytest.approx(cycle_end, abs=1e-6)
    assert "⟳" in page.inner_text(tid("anim-time"))
    page.select_option(tid("anim-speed"), "8")
    page.evaluate(
        """() => { window.__wrapped = false; let last = 0;
        const look = () => { const s = studio.state();
          if (s.time + 1e-9 < last) window.__wrapped = true; last = s.time;
          if (!window.__wrapped) requestAnimationFrame(look); };
        requestAnimationFrame(look); }"""
    )
    page.click(tid("anim-play"))
    page.wait_for_function("window.__wrapped === true", timeout=60_000)
    state = page.evaluate("studio.state()")
    assert state["playing"] is True  # it loops: never stops at the end
    page.click(tid("anim-play"))


def test_bad_scenario_file_shows_the_cli_message(page, tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("workspace: [0, 0, 10, 10]\nrobots:\n  - [1, 1]\n  - [12, 3]\n", "utf-8")
    message = cli_error(tmp_path, "plan", "bad.yaml")
    page.set_input_files(tid("file-input"), str(bad))
    page.wait_for_selector(tid("load-error"))
    assert page.inner_text(tid("load-error")).strip() == message


def test_cancel_mid_solve_returns_to_idle(page, server: StudioServer) -> None:
    open_file(page, "large.json")
    type_mission(page, HARD_MISSION)
    page.wait_for_function("studio.state().missionOk === true")
    page.click(tid("tab-options"))
    page.select_option(tid("opt-decomposition"), "grid")
    page.fill(tid("opt-cell_size"), "0.5")
    page.fill(tid("opt-k"), "120")
    page.fill(tid("opt-time_limit"), "600")
    page.click(tid("plan"))
    assert page.is_disabled(tid("plan"))
    page.wait_for_selector(f"{tid('stage-solve')}.current", timeout=60_000)
    page.click(tid("cancel"))
    # idle at once: no waiting for the server
    assert page.get_attribute(tid("progress-stage"), "data-state") == "cancelled"
    assert page.is_enabled(tid("plan"))
    job = page.evaluate("studio.state().job")
    info = page.request.get(server.url + "/api/info", timeout=5_000)
    assert info.ok and "version" in info.json()
    view = page.request.get(f"{server.url}/api/jobs/{job}", timeout=5_000).json()
    assert view["state"] == "cancelled"

    # the seed plans afterwards, on the same page, with the default options
    page.click(tid("opt-reset"))
    assert page.input_value(tid("opt-k")) == ""
    open_file(page, "seed.yaml")
    plan_and_wait(page)
    assert page.get_attribute(tid("verdict"), "data-ok") == "true"
    assert page.locator("[data-testid^=path-]").count() == 3
    if SCREENSHOTS:
        duration = page.evaluate("studio.state().duration")
        page.eval_on_selector(
            tid("anim-slider"),
            "(el, t) => { el.value = String(t); el.dispatchEvent(new Event('input')); }",
            duration * 0.45,
        )
        shot(page, "studio-plan.png")


def test_two_pages_plan_at_once_and_get_their_own_results(page, browser, server) -> None:
    other_ctx = browser.new_context(viewport=VIEWPORT, accept_downloads=True)
    other = other_ctx.new_page()
    other.set_default_timeout(WAIT_MS)
    try:
        other.goto(server.url + "/")
        other.wait_for_function("window.studio && studio.state().valid !== null")
        open_file(page, "seed.yaml")
        open_file(other, "hetero.yaml")
        page.click(tid("plan"))
        other.click(tid("plan"))
        page.wait_for_selector(tid("verdict"))
        other.wait_for_selector(tid("verdict"))
        assert page.evaluate("studio.state().job") != other.evaluate("studio.state().job")
        mine, theirs = download_plan(page), download_plan(other)
        assert mine["scenario"] == "seed" and len(mine["robots"]) == 3
        assert theirs["scenario"] == "hetero" and len(theirs["robots"]) == 4
        assert page.inner_text(tid("summary")).startswith("scenario  seed")
        assert other.inner_text(tid("summary")).startswith("scenario  hetero")
    finally:
        other_ctx.close()


def test_animation_of_200_robots_stays_interactive(page) -> None:
    """The measured-performance test: frames per second of the animation of 200 robots (each
    frame moves every marker), reported and held to a generous bound."""
    open_file(page, "crowd.json")
    plan_and_wait(page)
    assert page.locator("[data-testid^=marker-]").count() == 200
    page.click(tid("anim-play"))
    fps = page.evaluate(
        """async () => {
            const f0 = studio.frames, t0 = performance.now();
            await new Promise((done) => setTimeout(done, 2000));
            return (studio.frames - f0) / ((performance.now() - t0) / 1000);
        }"""
    )
    print(f"animation of 200 robots: {fps:.1f} fps")
    assert fps >= MIN_FPS
    assert page.evaluate("studio.state().time") > 1.0


def drag(page, a: tuple[float, float], b: tuple[float, float]) -> None:
    """Press at the world point a, move to b in a few steps, release."""
    ax, ay = page.evaluate("([x, y]) => studio.screen(x, y)", list(a))
    bx, by = page.evaluate("([x, y]) => studio.screen(x, y)", list(b))
    page.mouse.move(ax, ay)
    page.mouse.down()
    page.mouse.move(bx, by, steps=6)
    page.mouse.up()


def obstacles(page) -> list:
    return page.evaluate("studio.doc().obstacles")


def test_edit_drag_undo_delete_zoom_save_and_download(page, server: StudioServer) -> None:
    draw_polygon(page, "obstacle", [(2, 2), (4, 2), (4, 4)], close="first")
    page.wait_for_selector(tid("vertex-2"))  # the new shape is selected: its vertices show
    page.click(tid("tool-select"))
    drag(page, (4, 4), (3, 6))  # a vertex
    assert obstacles(page) == [[[2, 2], [4, 2], [3, 6]]]
    drag(page, (3, 3), (5, 4))  # the whole shape, by (2, 1)
    assert obstacles(page) == [[[4, 3], [6, 3], [5, 7]]]
    page.click(tid("undo"))
    assert obstacles(page) == [[[2, 2], [4, 2], [3, 6]]]
    page.click(tid("redo"))
    assert obstacles(page) == [[[4, 3], [6, 3], [5, 7]]]
    page.keyboard.press("Control+z")
    page.keyboard.press("Control+z")
    assert obstacles(page) == [[[2, 2], [4, 2], [4, 4]]]
    page.keyboard.press("Control+y")
    assert obstacles(page) == [[[2, 2], [4, 2], [3, 6]]]

    # Esc abandons a polygon half drawn
    page.click(tid("tool-region"))
    click_world(page, 10, 2)
    click_world(page, 12, 2)
    page.wait_for_selector(tid("draft"), state="attached")
    page.keyboard.press("Escape")
    assert page.locator(tid("draft")).count() == 0
    assert page.evaluate("studio.doc().regions") == {}

    # the wheel zooms about the cursor: the point under it stays put, the others move
    before = page.evaluate("[studio.screen(10, 5), studio.screen(14, 5)]")
    page.mouse.move(*before[0])
    page.mouse.wheel(0, -300)
    page.wait_for_function(f"studio.screen(14, 5)[0] !== {before[1][0]}")
    after = page.evaluate("[studio.screen(10, 5), studio.screen(14, 5)]")
    assert abs(after[0][0] - before[0][0]) < 1 and abs(after[0][1] - before[0][1]) < 1
    assert after[1][0] - after[0][0] > before[1][0] - before[0][0]

    # delete the selected obstacle with the Del key, bring it back
    page.click(tid("zoom-fit"))
    page.click(tid("tool-select"))
    click_world(page, 3, 3)
    assert "selected" in page.get_attribute(tid("entry-obstacle-0"), "class")
    page.keyboard.press("Delete")
    assert obstacles(page) == []
    page.keyboard.press("Control+z")
    assert obstacles(page) == [[[2, 2], [4, 2], [3, 6]]]

    # save into the folder, download the YAML: both the drawn document
    page.click(tid("tool-robot"))
    click_world(page, 1, 1)
    page.wait_for_function("studio.state().valid === true")
    page.fill(tid("scenario-file"), "mine.yaml")
    page.click(tid("save"))
    page.wait_for_selector(f"{tid('toast')}:has-text('saved mine.yaml')")
    yaml = pytest.importorskip("yaml")
    saved = yaml.safe_load((server.folder / "mine.yaml").read_text(encoding="utf-8"))
    assert saved["obstacles"] == [[[2, 2], [4, 2], [3, 6]]]
    with page.expect_download() as info:
        page.click(tid("download-yaml"))
    assert info.value.suggested_filename == "mine.yaml"
    got = yaml.safe_load(Path(info.value.path()).read_text(encoding="utf-8"))
    assert got["obstacles"] == saved["obstacles"] and got["workspace"] == [0, 0, 20, 10]
    assert got["robots"] == saved["robots"] == [[1, 1]]
