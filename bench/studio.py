"""The studio in a browser: (i) click on Plan -> paths drawn for examples/seed.yaml, (ii) the
animation's frame rate with 200 robots.

Starts ``petriplan studio --no-browser --port 0`` on a temporary folder (seed.yaml and a
generated 200-robot room with a Boolean mission), drives Debian's chromium headless with
Playwright, and reads the page's own clock: ``studio.timings.planMs`` is from the Plan click
handler to the result's paths in the DOM (POST /api/plan, the worker's whole pipeline, the
polling at 100 ms, the drawing); the frame rate counts animation frames (``studio.frames``,
one per requestAnimationFrame that moved the 200 markers) over a few seconds of play, and
the frame intervals' 95th percentile.  Seed: 5 plans back to back and 5 plans each after a
3 s pause, after one warm-up.

Prints a table and replaces the ``studio`` section of ``bench/RESULTS.md``
(``bench/_results.update_section``).
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _results import machine, table, update_section  # noqa: E402  (puts the repo on the path)

ROOT = Path(__file__).resolve().parent.parent
CHROMIUM = "/usr/bin/chromium"
WAIT_MS = 120_000
#: seconds between the "after a pause" plans (a user editing between two plans)
IDLE_S = 3.0


def crowd(n: int = 200, size: int = 40) -> dict:
    """A 40 x 40 room with 16 pillars, three corner regions, ``n`` robots packed in a corner
    and the Boolean mission that 60 of them end in each region."""
    obstacles = [
        {"box": [8 * i - 1, 8 * j - 1, 8 * i + 1, 8 * j + 1]}
        for i in range(1, size // 8)
        for j in range(1, size // 8)
    ]
    regions = {
        "A": {"box": [size - 6, size - 6, size - 0.5, size - 0.5]},
        "B": {"box": [0.5, size - 6, 6, size - 0.5]},
        "C": {"box": [size - 6, 0.5, size - 0.5, 6]},
    }
    side = int(n**0.5) + 1
    robots = [[1 + 0.45 * (k % side), 1 + 0.45 * (k // side)] for k in range(n)]
    each = n * 3 // 10
    spec = f"count(final(A)) >= {each} & count(final(B)) >= {each} & count(final(C)) >= {each}"
    return {"name": f"crowd{n}", "workspace": [0, 0, size, size], "obstacles": obstacles,
            "regions": regions, "robots": robots, "spec": spec}  # fmt: skip


def start_server(folder: Path) -> tuple[subprocess.Popen[str], str]:
    proc = subprocess.Popen(
        [sys.executable, "-m", "petriplan", "studio", "--no-browser", "--port", "0",
         "--folder", str(folder)],
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        text=True,
    )  # fmt: skip
    assert proc.stdout is not None
    line = proc.stdout.readline()
    found = re.search(r"http://127\.0\.0\.1:\d+", line)
    if not found:
        proc.kill()
        raise SystemExit(f"the studio did not start: {line!r}")
    return proc, found.group(0)


def open_file(page, name: str) -> None:
    page.select_option("[data-testid=file-list]", name)
    page.click("[data-testid=file-open]")
    page.wait_for_function(
        f"document.querySelector('[data-testid=scenario-file]').value === {json.dumps(name)}"
        " && studio.state().valid === true"
    )


def plan_ms(page) -> float:
    """One click on Plan -> paths drawn, by the page's clock (ms)."""
    page.click("[data-testid=plan]")
    page.wait_for_function("studio.timings.pathsDrawn !== undefined", timeout=WAIT_MS)
    page.wait_for_selector("[data-testid^=path-]", state="attached")
    return float(page.evaluate("studio.timings.planMs"))


FPS_PROBE = """async (seconds) => {
    const f0 = studio.frames, times = [];
    const t0 = performance.now();
    await new Promise((done) => {
        const tick = (now) => {
            times.push(now);
            if (now - t0 < seconds * 1000) requestAnimationFrame(tick); else done();
        };
        requestAnimationFrame(tick);
    });
    const frames = studio.frames - f0, dt = (performance.now() - t0) / 1000;
    const gaps = times.slice(1).map((t, i) => t - times[i]).sort((a, b) => a - b);
    return {fps: frames / dt, p95: gaps[Math.floor(gaps.length * 0.95)] ?? null, frames};
}"""


def measure(n_plans: int, robots: int, seconds: float) -> dict:
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory(prefix="petriplan-studio-") as tmp:
        folder = Path(tmp)
        shutil.copy(ROOT / "examples" / "seed.yaml", folder / "seed.yaml")
        (folder / "crowd.json").write_text(json.dumps(crowd(robots)), encoding="utf-8")
        proc, url = start_server(folder)
        try:
            with sync_playwright() as p:
                browser = p.chromium.launch(executable_path=CHROMIUM, headless=True)
                page = browser.new_page(viewport={"width": 1400, "height": 820})
                page.set_default_timeout(WAIT_MS)
                page.goto(url + "/")
                page.wait_for_function("window.studio && studio.state().valid !== null")
                open_file(page, "seed.yaml")
                plan_ms(page)  # warm-up: the worker's imports
                plans = [plan_ms(page) for _ in range(n_plans)]
                idle = []
                for _ in range(n_plans):
                    page.wait_for_timeout(IDLE_S * 1000)
                    idle.append(plan_ms(page))
                open_file(page, "crowd.json")
                t0 = time.perf_counter()
                crowd_ms = plan_ms(page)
                wall = time.perf_counter() - t0
                markers = page.locator("[data-testid^=marker-]").count()
                conflicts = int(page.inner_text("[data-testid=stat-conflicts]"))
                page.select_option("[data-testid=anim-speed]", "1")
                page.click("[data-testid=anim-play]")
                probe = page.evaluate(FPS_PROBE, seconds)
                moved = page.evaluate("studio.state().time")
                browser.close()
        finally:
            proc.terminate()
            proc.wait(timeout=20)
    return {"plans": plans, "idle": idle, "crowd_ms": crowd_ms, "crowd_wall": wall,
            "markers": markers, "conflicts": conflicts, "probe": probe, "time": moved}  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-n", type=int, default=5, help="timed plans of the seed (5)")
    ap.add_argument("--robots", type=int, default=200, help="robots in the animated room (200)")
    ap.add_argument("--seconds", type=float, default=4.0, help="seconds of animation (4)")
    ap.add_argument("--no-write", action="store_true", help="do not update bench/RESULTS.md")
    opts = ap.parse_args()
    r = measure(opts.n, opts.robots, opts.seconds)
    probe = r["probe"]

    def spread(ms: list[float]) -> str:
        return f"median {statistics.median(ms):.0f} ms (min {min(ms):.0f}, max {max(ms):.0f})"

    rows = [
        ["click on Plan -> paths drawn, examples/seed.yaml, back to back", spread(r["plans"])],
        [f"the same, {IDLE_S:g} s after the previous plan", spread(r["idle"])],
        [
            f"click on Plan -> paths drawn, {opts.robots} robots",
            f"{r['crowd_ms']:.0f} ms ({r['markers']} markers, {r['conflicts']} conflicts)",
        ],
        [
            f"animation, {opts.robots} robots",
            f"{probe['fps']:.1f} fps ({probe['frames']} frames in {opts.seconds:g} s; 95th "
            f"percentile frame interval {probe['p95']:.1f} ms)",
        ],
    ]
    tab = table(["measure", "result"], rows)
    print(tab)
    if opts.no_write:
        return
    body = (
        "## Studio in the browser (`python bench/studio.py`)\n\n"
        f"Machine: {machine()}; Debian's chromium headless (software rendering) driven by "
        "Playwright, the real `petriplan studio` server on loopback.  Times by the page's "
        "clock: from the Plan click handler to the result's paths in the DOM (POST /api/plan, "
        "the worker's whole pipeline, polling every 100 ms, drawing).  Frame rate: animation "
        "frames that moved every marker (one SVG transform each), counted over the play.  "
        f"{len(r['plans'])} seed plans back to back, {len(r['idle'])} after a pause each, after "
        "one warm-up.\n\n" + tab + "\n"
    )
    update_section("studio", body)


if __name__ == "__main__":
    main()
