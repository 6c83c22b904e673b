"""The studio's 3D view and Fly panel in a real browser: Playwright drives Debian's chromium
(headless, SwiftShader's WebGL) against the real server started as a subprocess on a copy of
examples/small3d.yaml.  Plan, Fly, then the tracking-error table, the downloaded flight file
and the 3D view's trajectories are checked; with ``PETRIPLAN_SCREENSHOTS=1`` the 3D view is
saved as docs/images/studio-fly3d.png."""

from __future__ import annotations

import json
import math
import os
import shutil
from collections.abc import Iterator
from pathlib import Path

import pytest

sync_api = pytest.importorskip("playwright.sync_api")
from studio_server import StudioServer  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
CHROMIUM = Path("/usr/bin/chromium")
SCREENSHOT = ROOT / "docs" / "images" / "studio-fly3d.png"
#: headless chromium has no GPU: WebGL through SwiftShader
BROWSER_ARGS = ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist"]
FLY_TIMEOUT_MS = 90_000
CANVAS = "document.querySelector('[data-testid=view3d-canvas]')"

pytestmark = pytest.mark.skipif(not CHROMIUM.exists(), reason="Debian's chromium is not installed")


@pytest.fixture
def studio(tmp_path: Path) -> Iterator[str]:
    """The studio serving a folder with small3d.yaml, opened on it; yields its URL."""
    shutil.copy(ROOT / "examples" / "small3d.yaml", tmp_path / "small3d.yaml")
    with StudioServer(tmp_path, "small3d.yaml") as server:
        assert server.url.startswith("http://127.0.0.1:")
        yield server.url + "/"


def _canvas_colours(page) -> int:
    """How many distinct colours the 3D view's WebGL canvas shows (sampled on a 64 x 40
    grid): 1 for a blank canvas."""
    return page.eval_on_selector(
        "[data-testid=view3d-canvas]",
        """c => {
            const w = 64, h = 40, t = document.createElement('canvas');
            t.width = w; t.height = h;
            const g = t.getContext('2d');
            g.drawImage(c, 0, 0, w, h);
            const px = g.getImageData(0, 0, w, h).data, seen = new Set();
            for (let i = 0; i < px.length; i += 4)
                seen.add((px[i] >> 3) << 10 | (px[i + 1] >> 3) << 5 | px[i + 2] >> 3);
            return seen.size;
        }""",
    )


@pytest.mark.slow
def test_fly_small3d_in_the_browser(studio: str, tmp_path: Path) -> None:
    with sync_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=BROWSER_ARGS)
        try:
            page = browser.new_page(viewport={"width": 1400, "height": 900}, accept_downloads=True)
            errors: list[str] = []
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.set_default_timeout(20_000)
            page.goto(studio)
            _open_3d(page)
            canvas = page.locator("[data-testid=view3d-canvas]")
            canvas.wait_for(state="visible")
            page.wait_for_function(f"() => {CANVAS}?.dataset.regions === '3'")
            assert canvas.get_attribute("data-obstacles") == "1"
            page.wait_for_function(f"() => {CANVAS}.dataset.frames > 0")
            # the view follows its box (a ResizeObserver): room within a few frames
            page.wait_for_function(
                f"() => Math.min({CANVAS}.clientWidth, {CANVAS}.clientHeight) > 200"
            )
            size = canvas.bounding_box()
            assert size is not None and min(size["width"], size["height"]) > 200, size
            assert _canvas_colours(page) > 8, "the WebGL canvas is blank"
            labels = page.locator("[data-testid=view3d-region-label]").all_inner_texts()
            assert sorted(labels) == ["A", "B", "C"]
            _orbit(page)

            page.click("[data-testid=plan]")
            page.wait_for_function(f"() => {CANVAS}?.dataset.planned === '3'")

            page.click("[data-testid=fly-button]")
            rows = page.locator("[data-testid=fly-errors] tbody tr")
            rows.nth(2).wait_for(timeout=FLY_TIMEOUT_MS)
            assert rows.count() == 3
            for i in range(3):
                rms = float(rows.nth(i).get_attribute("data-rms") or "nan")
                peak = float(rows.nth(i).get_attribute("data-max") or "nan")
                assert math.isfinite(rms) and math.isfinite(peak), (i, rms, peak)
                assert 0 < rms < 0.10 and rms <= peak, (i, rms, peak)
                cells = rows.nth(i).locator("td").all_inner_texts()
                assert cells[1] == f"{100 * rms:.1f}", cells
            assert page.get_attribute("[data-testid=fly-verdict]", "data-ok") == "true"
            assert "RMS" in page.inner_text("[data-testid=fly-summary]")
            assert canvas.get_attribute("data-flown") == "3"

            with page.expect_download() as info:
                page.click("[data-testid=fly-download]")
            target = tmp_path / "flight.json"
            info.value.save_as(target)
            flight = json.loads(target.read_text(encoding="utf-8"))
            assert flight["format"] == "petriplan-flight/1"
            # the animation bar now runs on the flight's clock (the drones as flown)
            ends = [d["t"][-1] for d in flight["drones"]]
            duration = page.evaluate("studio.state().duration")
            assert duration == pytest.approx(max(ends), abs=0.1)
            assert flight["verified"] is True
            assert len(flight["drones"]) == 3
            for drone in flight["drones"]:
                assert len(drone["t"]) == len(drone["xyz"]) > 100
                assert drone["stats"]["rms_error"] < 0.10

            if os.environ.get("PETRIPLAN_SCREENSHOTS") == "1":
                _screenshot(page)
            assert errors == []
        finally:
            browser.close()


def _orbit(page) -> None:
    """A drag on the canvas orbits the camera: the view is drawn again and the region
    labels move."""
    frames = int(page.get_attribute("[data-testid=view3d-canvas]", "data-frames") or "0")
    label = page.locator("[data-testid=view3d-region-label]").first
    before = label.bounding_box()
    box = page.locator("[data-testid=view3d-canvas]").bounding_box()
    assert before is not None and box is not None
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 120, y + 30, steps=6)
    page.mouse.up()
    page.wait_for_function(f"() => {CANVAS}.dataset.frames > {frames}")
    after = label.bounding_box()
    assert after is not None and (after["x"], after["y"]) != (before["x"], before["y"])
    page.dblclick("[data-testid=view3d-canvas]")  # back to the fitted view


@pytest.mark.slow
def test_fly_shows_the_cli_message_for_a_refused_speed(studio: str) -> None:
    with sync_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=BROWSER_ARGS)
        try:
            page = browser.new_page(viewport={"width": 1400, "height": 900})
            page.set_default_timeout(20_000)
            page.goto(studio)
            _open_3d(page)
            page.locator("[data-testid=tab-results]").click()
            page.fill("[data-testid=fly-speed]", "0")
            page.click("[data-testid=fly-button]")
            error = page.locator("[data-testid=fly-error]")
            error.wait_for(timeout=FLY_TIMEOUT_MS)
            assert "--speed: expected a positive number, found '0'" in error.inner_text()
            assert page.locator("[data-testid=fly-errors]").count() == 0
            assert page.is_enabled("[data-testid=fly-button]")
            assert page.is_disabled("[data-testid=fly-cancel]")
        finally:
            browser.close()


def _open_3d(page) -> None:
    """Show the 3D view (the studio's 3D tab)."""
    page.click("[data-testid=view-3d]")


def _screenshot(page) -> None:
    """The studio with the drones a third into the replayed flight, the Fly panel's results
    in sight."""
    slider = page.locator("[data-testid=fly-slider]")
    t = round(float(slider.get_attribute("max") or "0") / 3, 1)
    frames = int(page.get_attribute("[data-testid=view3d-canvas]", "data-frames") or "0")
    slider.fill(str(t))
    page.wait_for_function(f"() => {CANVAS}.dataset.frames > {frames}")
    page.eval_on_selector("[data-testid=fly-panel] h3", "h => h.scrollIntoView({block: 'start'})")
    SCREENSHOT.parent.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(SCREENSHOT))
