"""Run Bitcraze's own cflib examples and sys_tests, unchanged, against simulated Crazyflies.

Export them first (the commit before the examples moved to crazyflie-demos)::

    git -C crazyflie-lib-python archive 6e366ee^ examples sys_test | tar -x -C /tmp/cflib-examples
    python bench/cflib_examples.py /tmp/cflib-examples            # all, ~15 min
    python bench/cflib_examples.py /tmp/cflib-examples -k swarm   # the ones whose path has "swarm"

For every script a fresh :class:`~petriplan.crtp.CrazyflieServer` is started in this process
with as many drones as the script has URIs (and the decks it checks for, as ``petriplan
crazyflie serve --deck`` would), the script is copied with its directory tree into a
temporary directory and run there with this Python, each with a timeout.  **Only the URI
changes**, in one of two ways (the table's "URI" column says which):

* ``env``: the script reads its URI with ``uri_helper.uri_from_env`` and nothing else; it is run
  byte for byte unchanged with ``CFLIB_URI=udp://127.0.0.1:<port>``;
* ``text``: every other script; in the temporary copy each distinct ``radio://...`` or
  ``usb://...`` string literal of the script (and of the helper modules it imports) is replaced
  by the URI of its own drone, in order of first appearance.  Nothing else is edited.

A script passes when it exits 0 (for pytest files: every test passes), its output matches the
example's ``expect`` pattern if it has one, and, for flying examples, every run lifted a drone
at least ``FLEW_M`` above its start (the server is sampled at 20 Hz: a script that "succeeds"
without flying fails).  Scripts that run until Ctrl-C are interrupted after ``run_for_s`` and
judged by their output.  Scripts that need hardware the simulator cannot have are listed with
the reason and not run.  The table goes to stdout and, between the markers, into
``docs/crtp.md`` ("Bitcraze's examples"); ``--no-write`` leaves the file alone.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from petriplan.crtp import CrazyflieServer, ServerConfig  # noqa: E402
from petriplan.files.atomic import write_text  # noqa: E402

DOC = Path(__file__).resolve().parent.parent / "docs" / "crtp.md"
BEGIN, END = "<!-- cflib-examples:begin -->", "<!-- cflib-examples:end -->"
#: a flying example must lift a drone at least this far [m]
FLEW_M = 0.2
URI_RE = re.compile(r"""(['"])((?:radio|usb)://[^'"\s]*)\1""")
TAIL_LINES = 2


@dataclass(frozen=True)
class Example:
    """One script (or pytest file) of the export and how it is judged."""

    path: str
    flies: bool = False
    decks: tuple[str, ...] = ()
    args: tuple[str, ...] = ()
    timeout_s: float = 120.0
    #: runs until Ctrl-C: interrupted (SIGINT) after this many seconds
    run_for_s: float | None = None
    #: a regular expression the output must match
    expect: str | None = None
    #: a regular expression the output must not match (the script's own "cannot" message)
    reject: str | None = None
    #: not run: the hardware it needs, which the simulator cannot have
    hardware: str | None = None
    #: files (relative to the export) whose URIs are replaced too (helpers it imports)
    helpers: tuple[str, ...] = ()
    #: runs of the script on the same server (each must pass)
    repeat: int = 1
    pytest: bool = False
    note: str = ""
    #: what the script reads on its standard input (its interactive answers)
    stdin: str = ""
    #: files written next to the script before it runs (its input, e.g. a parameter file)
    files: dict[str, str] = field(default_factory=dict)
    #: ``text`` scripts: also set ``CFLIB_URI`` (the first drone); False when the script passes
    #: each of its literals through ``uri_from_env`` and every one must reach its own drone
    uri_env: bool = True


#: the parameter file given to persistent_params_from_file.py (cflib's ParamFileManager format)
PARAM_FILE = """type: persistent_param_state
version: '1'
params:
  ring.effect: {is_stored: true, default_value: 6, stored_value: 10}
  pid_rate.roll_kp: {is_stored: true, default_value: 250.0, stored_value: 240.0}
"""
#: the Lighthouse system configuration given to lighthouse_mass_upload.py (two base stations'
#: geometry and calibration, written by cflib's own LighthouseConfigFileManager)
LIGHTHOUSE_FILE = (DOC.parent.parent / "tests" / "data" / "lighthouse.yaml").read_text()
FLOW = ("bcFlow2",)
RING = ("bcLedRing",)
LIGHTHOUSE = ("bcLighthouse4",)
RIG = ("sys_test/swarm_test_rig/rig_support.py",)
GROUNDED = ("sys_test/single_cf_grounded/single_cf_grounded.py",)
_GUI = "a Qt GUI"

EXAMPLES: tuple[Example, ...] = (
    Example("examples/aideck/fpv.py", hardware="AI-deck camera stream over WiFi (CPX) and " + _GUI),
    Example("examples/autonomy/autonomous_sequence.py", flies=True),
    Example("examples/autonomy/autonomous_sequence_high_level.py", flies=True),
    Example("examples/autonomy/autonomous_sequence_high_level_compressed.py", flies=True),
    Example("examples/autonomy/circling_square_demo.py", flies=True),
    Example("examples/autonomy/full_state_setpoint_demo.py", flies=True),
    Example("examples/autonomy/motion_commander_demo.py", flies=True),
    Example(
        "examples/autonomy/motion_commander_demo.py",
        flies=True,
        repeat=2,
        note="twice on one drone",
    ),
    Example("examples/autonomy/position_commander_demo.py", flies=True),
    Example(
        "examples/cfbridge.py",
        hardware="bridges a Crazyradio channel to MAVLink (builds radio://0/<channel>/2M itself)",
    ),
    Example(
        "examples/color_led_deck/color_led_cycle.py",
        decks=("bcColorLedBot",),
        run_for_s=8.0,
        expect="Detected bottom-facing",
    ),
    Example(
        "examples/color_led_deck/color_led_set.py",
        decks=("bcColorLedBot",),
        run_for_s=5.0,
        expect="Setting LED to",
    ),
    Example("examples/console/console.py", run_for_s=5.0, expect=r"SYS: "),
    Example("examples/generic_led_deck/led_cycle.py", run_for_s=8.0),
    Example("examples/led-ring/led_mem_set.py", decks=RING),
    Example("examples/led-ring/led_param_set.py", decks=RING),
    Example("examples/led-ring/led_timing.py", decks=RING, reject="No LED ring present"),
    Example(
        "examples/lighthouse/lighthouse_config_visualization.py",
        hardware="no Crazyflie: plots a user's Lighthouse system configuration file",
    ),
    Example(
        "examples/lighthouse/lighthouse_mass_upload.py",
        decks=LIGHTHOUSE,
        files={"lighthouse.yaml": LIGHTHOUSE_FILE},
        uri_env=False,
        expect=r"(?s)(Success!.*){6}",
        reject="Couldnt connect",
        note="given lighthouse.yaml; each URI its own drone",
    ),
    Example(
        "examples/lighthouse/lighthouse_openvr_grab.py",
        hardware="SteamVR (openvr) controllers and Lighthouse base stations",
    ),
    Example(
        "examples/lighthouse/lighthouse_openvr_grab_color.py",
        hardware="SteamVR (openvr) controllers and Lighthouse base stations",
    ),
    Example(
        "examples/lighthouse/lighthouse_openvr_multigrab.py",
        hardware="SteamVR (openvr) controllers and Lighthouse base stations",
    ),
    Example(
        "examples/lighthouse/multi_bs_geometry_estimation.py",
        hardware="Lighthouse base-station sweep angles sampled by the deck's sensors",
    ),
    Example("examples/lighthouse/read_lighthouse_mem.py", decks=LIGHTHOUSE),
    Example(
        "examples/lighthouse/write_lighthouse_mem.py",
        decks=LIGHTHOUSE,
        expect=r"(?s)Data written.*Data written",
        reject="Write failed",
    ),
    Example("examples/link_quality/latency.py", run_for_s=5.0, expect=r"Latency: \d"),
    Example(
        "examples/loco_nodes/lps_reboot_to_bootloader.py",
        hardware="Loco Positioning anchors (lpslib, over the Crazyradio)",
    ),
    Example("examples/logging/basiclog.py"),
    Example("examples/logging/basiclog_sync.py"),
    Example(
        "examples/memory/flash_memory.py",
        decks=FLOW,
        stdin="1\n0xBC\n0x12\ny\n",
        expect="Data has been written to memory!",
        note="answers: memory 1, vid 0xBC, pid 0x12, y",
    ),
    Example("examples/memory/read_deck_mem.py", decks=FLOW),
    Example("examples/memory/read_eeprom.py"),
    Example(
        "examples/memory/read_l5.py",
        hardware="images of a VL53L5 multizone ToF sensor (a deck's sensor memory)",
    ),
    Example("examples/memory/read_ow.py", decks=FLOW),
    Example(
        "examples/memory/read_paa3905.py",
        hardware="images of the Flow deck's PAA3905 camera (a deck's sensor memory)",
    ),
    Example("examples/memory/write_eeprom.py"),
    Example("examples/memory/write_ow.py", decks=FLOW),
    Example("examples/mocap/mocap_hl_commander.py", hardware="a motion-capture system"),
    Example("examples/mocap/mocap_swarm.py", hardware="a motion-capture system"),
    Example("examples/mocap/mocap_swarm_multi_commander.py", hardware="a motion-capture system"),
    Example("examples/mocap/qualisys_hl_commander.py", hardware="a Qualisys motion-capture system"),
    Example("examples/motors/multiramp.py"),
    Example("examples/motors/ramp.py"),
    Example(
        "examples/multiranger/multiranger_pointcloud.py",
        hardware="Multi-ranger distances to a room's walls, and " + _GUI,
    ),
    Example(
        "examples/multiranger/multiranger_push.py",
        hardware="Multi-ranger distances to a hand pushing the drone",
    ),
    Example(
        "examples/multiranger/multiranger_wall_following.py",
        hardware="Multi-ranger distances to a room's walls",
    ),
    Example("examples/parameters/basicparam.py"),
    Example("examples/parameters/persistent_params.py", expect=r"Persisted ring\.effect!"),
    Example(
        "examples/parameters/persistent_params_from_file.py",
        args=("--file", "params.yaml"),
        files={"params.yaml": PARAM_FILE},
        expect=r"Persistent params: stored ring\.effect!",
        note="-f params.yaml",
    ),
    Example("examples/positioning/flowsequence_sync.py", flies=True, decks=FLOW),
    Example("examples/positioning/initial_position.py", flies=True),
    Example("examples/positioning/matrix_light_printer.py", flies=True, timeout_s=300),
    Example("examples/radio/radio_test.py", hardware="drives a Crazyradio directly (no URI)"),
    Example("examples/radio/scan.py", expect=r"udp://127\.0\.0\.1:1985\d"),
    Example("examples/step-by-step/sbs_connect_log_param.py"),
    Example("examples/step-by-step/sbs_motion_commander.py", flies=True, decks=FLOW),
    Example("examples/step-by-step/sbs_swarm.py", flies=True),
    Example("examples/swarm/asynchronized_swarm.py", flies=True),
    Example("examples/swarm/christmas_tree.py", flies=True),
    Example("examples/swarm/hl_commander_swarm.py", flies=True),
    Example("examples/swarm/leader_follower.py", flies=True),
    Example("examples/swarm/swarm_sequence.py", flies=True),
    Example("examples/swarm/swarm_sequence_circle.py", flies=True),
    Example("examples/swarm/synchronized_sequence.py", flies=True),
    Example(
        "sys_test/single_cf_grounded/test_bootloader.py",
        pytest=True,
        helpers=GROUNDED,
        hardware="the nRF51/STM32 bootloaders (firmware flashing)",
    ),
    Example("sys_test/single_cf_grounded/test_link.py", pytest=True, helpers=GROUNDED),
    Example("sys_test/single_cf_grounded/test_power_switch.py", pytest=True, helpers=GROUNDED),
    Example("sys_test/swarm_test_rig/test_connection.py", pytest=True, helpers=RIG, timeout_s=300),
    Example("sys_test/swarm_test_rig/test_logging.py", pytest=True, helpers=RIG, timeout_s=300),
    Example("sys_test/swarm_test_rig/test_memory_map.py", pytest=True, helpers=RIG, timeout_s=300),
    Example(
        "sys_test/swarm_test_rig/test_response_time.py", pytest=True, helpers=RIG, timeout_s=300
    ),
)


@dataclass
class Outcome:
    """What one example did."""

    example: Example
    result: str  # pass / fail / timeout / hardware / missing
    uri_mode: str = ""
    drones: int = 0
    seconds: float = 0.0
    max_lift_m: list[float] = field(default_factory=list)
    tail: str = ""
    tests: str = ""


def code_lines(text: str) -> str:
    """``text`` without its comment lines (a commented-out URI is no URI of the script)."""
    return "\n".join(ln for ln in text.splitlines() if not ln.lstrip().startswith("#"))


def uri_literals(root: Path, example: Example) -> list[str]:
    """The distinct radio/usb URI literals of the script and its helpers, in order."""
    seen: list[str] = []
    for rel in (example.path, *example.helpers):
        for m in URI_RE.finditer(code_lines((root / rel).read_text())):
            if m.group(2) not in seen:
                seen.append(m.group(2))
    return seen


def env_only(root: Path, example: Example, literals: Sequence[str]) -> bool:
    """True when the script's only URI is the default of ``uri_helper.uri_from_env``."""
    if example.helpers or len(literals) != 1:
        return False
    text = code_lines((root / example.path).read_text())
    return len(re.findall(r"uri_from_env\(\s*default\s*=\s*" + URI_RE.pattern, text)) == 1 and (
        len(URI_RE.findall(text)) == 1
    )


def prepare_copy(root: Path, work: Path, example: Example, mapping: dict[str, str]) -> Path:
    """Copy the export into ``work`` and replace the URI literals of the script and helpers."""
    dest = work / "tree"
    shutil.copytree(root, dest)

    def swap(line: str) -> str:
        return URI_RE.sub(lambda m: m.group(1) + mapping[m.group(2)] + m.group(1), line)

    for rel in (example.path, *example.helpers) if mapping else ():
        f = dest / rel
        lines = f.read_text().splitlines(keepends=True)
        f.write_text("".join(ln if ln.lstrip().startswith("#") else swap(ln) for ln in lines))
    for name, content in example.files.items():  # input files the script is given
        (dest / example.path).parent.joinpath(name).write_text(content)
    return dest


class LiftMonitor:
    """Samples the drones' heights at 20 Hz; ``lift()`` is the highest climb above the start."""

    def __init__(self, server: CrazyflieServer) -> None:
        self.server = server
        with server.lock:
            self.start_z = server.simulator.positions_m[:, 2].copy()
        self.best = 0.0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self) -> None:
        while not self._stop.wait(0.05):
            with self.server.lock:
                z = self.server.simulator.positions_m[:, 2] - self.start_z
            self.best = max(self.best, float(z.max()))

    def __enter__(self) -> LiftMonitor:
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        self._thread.join(2.0)


def run_process(cmd: list[str], cwd: Path, env: dict[str, str], example: Example):
    """Run ``cmd``; returns (returncode or None for a timeout, combined output)."""
    proc = subprocess.Popen(
        cmd,
        cwd=cwd,
        env=env,
        stdin=subprocess.PIPE if example.stdin else subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        errors="replace",
        start_new_session=True,
    )
    limit = example.run_for_s if example.run_for_s is not None else example.timeout_s
    try:
        out, _ = proc.communicate(example.stdin or None, timeout=limit)
        return proc.returncode, out
    except subprocess.TimeoutExpired:
        sig = signal.SIGINT if example.run_for_s is not None else signal.SIGKILL
        os.killpg(proc.pid, sig)
        try:
            out, _ = proc.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            out, _ = proc.communicate()
        return (0 if example.run_for_s is not None else None), out


ANSI = re.compile(r"\x1b\[[0-9;]*[A-Za-z]")  # terminal colours (lighthouse_mass_upload's)


def tail(text: str, n: int = TAIL_LINES) -> str:
    text = ANSI.sub("", text)
    lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
    return " / ".join(ln[:110] for ln in lines[-n:])


def pytest_summary(out: str) -> tuple[str, list[str]]:
    """('3/4 passed', failed names) from ``pytest -rA`` output."""
    passed = re.findall(r"^PASSED \S+::(\S+)", out, re.M)
    failed = re.findall(r"^(?:FAILED|ERROR) \S+::(\S+)", out, re.M)
    total = len(passed) + len(failed)
    return f"{len(passed)}/{total} passed", failed


def run_example(root: Path, example: Example, base_port: int, *, show: bool = False) -> Outcome:
    """Start a server, run the script (``repeat`` times), judge it."""
    if example.hardware is not None:
        return Outcome(example, "hardware")
    if not (root / example.path).exists():
        return Outcome(example, "missing")
    literals = uri_literals(root, example)
    n = max(1, len(literals))
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONUNBUFFERED="1", PYTHONDONTWRITEBYTECODE="1")
    cfg = ServerConfig(n_drones=n, base_port=base_port, decks=example.decks)
    outcome = Outcome(example, "pass", drones=n)
    t0 = time.monotonic()
    with CrazyflieServer(cfg) as server, tempfile.TemporaryDirectory() as tmp:
        uris = server.uris
        if example.uri_env or not literals:
            env["CFLIB_URI"] = uris[0]
        else:
            env.pop("CFLIB_URI", None)
        if env_only(root, example, literals):  # byte for byte, only CFLIB_URI set
            outcome.uri_mode, mapping = "env", {}
        else:
            outcome.uri_mode = "text" if literals else "none"
            mapping = dict(zip(literals, uris[: len(literals)], strict=True))
        # a copy even when unchanged: caches and outputs stay out of the export
        tree = prepare_copy(root, Path(tmp), example, mapping)
        script = tree / example.path
        if example.pytest:
            cmd = [sys.executable, "-m", "pytest", "-q", "-rA", "-p", "no:cacheprovider"]
            cmd += [str(script)]
            cwd = tree
        else:
            cmd = [sys.executable, str(script), *example.args]
            cwd = script.parent
        for _ in range(example.repeat):
            with LiftMonitor(server) as lift:
                code, out = run_process(cmd, cwd, env, example)
            outcome.max_lift_m.append(lift.best)
            if show:
                print(out)
            outcome.tail = tail(out)
            result = judge(example, code, out, lift.best)
            if example.pytest:
                summary, failed = pytest_summary(out)
                outcome.tests = summary + ("; failed: " + ", ".join(failed) if failed else "")
            if result != "pass":
                outcome.result = result
                break
    outcome.seconds = time.monotonic() - t0
    return outcome


def judge(example: Example, code: int | None, out: str, lift_m: float) -> str:
    if code is None:
        return "timeout"
    if code != 0:
        return "fail"
    if example.expect is not None and re.search(example.expect, out) is None:
        return "fail"
    if example.reject is not None and re.search(example.reject, out) is not None:
        return "fail"
    if example.flies and lift_m < FLEW_M:
        return "fail"
    return "pass"


HEAD_ROWS = (
    "| script | URI | drones | result | lift [m] | s | last output / reason |",
    "|---|---|---|---|---|---|---|",
)


def row(o: Outcome) -> str:
    """One table row."""
    e = o.example
    name = e.path.removeprefix("examples/") + (f" ({e.note})" if e.note else "")
    lift = " ".join(f"{v:.2f}" for v in o.max_lift_m) if e.flies else ""
    if o.result == "hardware":
        info = f"needs {e.hardware}"
    else:
        info = "; ".join(s for s in (o.tests, o.tail) if s)
    info = info.replace("|", "\\|").replace("`", "'")
    secs = f"{o.seconds:.0f}" if o.seconds else ""
    return (
        f"| `{name}` | {o.uri_mode} | {o.drones or ''} | **{o.result}** | {lift} | {secs} "
        f"| {info} |"
    )


def summary_line(results: Sequence[str], root_label: str) -> str:
    counts: dict[str, int] = {}
    for r in results:
        counts[r] = counts.get(r, 0) + 1
    summary = ", ".join(f"{v} {k}" for k, v in sorted(counts.items()))
    return f"{len(results)} runs from {root_label}: {summary}."


def merged_table(old: str, outcomes: Sequence[Outcome], root_label: str) -> str:
    """The table in ``old`` (the doc's section) with the rows of ``outcomes`` replaced."""
    lines = [ln for ln in old.splitlines() if ln.startswith("| `")]
    keys = [ln.split(" | ", 1)[0] for ln in lines]
    paths = [k.split("`")[1].split(" ")[0] for k in keys]
    for o in outcomes:
        new, key = row(o), row(o).split(" | ", 1)[0]
        path = key.split("`")[1].split(" ")[0]
        if key in keys:
            lines[keys.index(key)] = new
        elif paths.count(path) == 1:  # the same script under a changed note
            lines[paths.index(path)] = new
        else:
            lines.append(new)
    found = [re.search(r"\*\*(\w+)\*\*", ln) for ln in lines]
    results = [m.group(1) if m else "?" for m in found]
    text = summary_line(results, root_label) + "\n\n" + "\n".join((*HEAD_ROWS, *lines))
    return text + "\n"


def table(outcomes: Sequence[Outcome], root_label: str) -> str:
    """The markdown table of ``outcomes``."""
    lines = [row(o) for o in outcomes]
    text = summary_line([o.result for o in outcomes], root_label) + "\n\n"
    return text + "\n".join((*HEAD_ROWS, *lines)) + "\n"


def doc_section() -> str:
    doc = DOC.read_text()
    return doc.split(BEGIN, 1)[1].split(END, 1)[0]


def write_doc(text: str) -> None:
    doc = DOC.read_text()
    if BEGIN not in doc or END not in doc:
        raise SystemExit(f"{DOC} has no {BEGIN} ... {END} markers")
    head, rest = doc.split(BEGIN, 1)
    _, after = rest.split(END, 1)
    write_text(DOC, head + BEGIN + "\n" + text + END + after)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("root", type=Path, help="the exported examples/ and sys_test/ directory")
    ap.add_argument("-k", default=None, help="only the scripts whose path contains this")
    ap.add_argument("--port", type=int, default=19850, help="first UDP port (scan: 19850)")
    ap.add_argument("--no-write", action="store_true", help="do not update docs/crtp.md")
    ap.add_argument("--label", default="crazyflie-lib-python 6e366ee^", help="for the table")
    ap.add_argument("--show", action="store_true", help="print each script's whole output")
    ap.add_argument(
        "--merge", action="store_true", help="with -k: replace only those rows in docs/crtp.md"
    )
    args = ap.parse_args(argv)
    root = args.root.resolve()
    if not (root / "examples").is_dir():
        ap.error(f"{root} has no examples/ directory")
    chosen = [e for e in EXAMPLES if args.k is None or args.k in e.path]
    outcomes = []
    for e in chosen:
        o = run_example(root, e, args.port, show=args.show)
        outcomes.append(o)
        lift = " ".join(f"{v:.2f}" for v in o.max_lift_m)
        print(f"{o.result:8s} {e.path} {e.note} {lift} {o.tests} {o.tail[:150]}", flush=True)
    text = table(outcomes, args.label)
    print(text)
    if args.merge:  # re-ran some: replace their rows in the committed table
        write_doc(merged_table(doc_section(), outcomes, args.label))
    elif not args.no_write and args.k is None:
        write_doc(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
