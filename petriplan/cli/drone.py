"""``petriplan drone ...``: fly the simulated Crazyflie 2.0 validation experiments.

Sub-commands:

``petriplan drone hover --height 1.9 [--delay S] [--duration S] [--max-duration S]
[--noise M] [--seed N] [--out hover.csv] [--plot hover.png] [-q]``
    Take off from the floor to ``--height`` with the firmware's position controller; print
    the analytic hover PWM and the climb's rise time, overshoot and 2 % settling time; write
    the trajectory as CSV (``t_s, x_m, y_m, z_m, roll_deg, pitch_deg, yaw_deg,
    m1_pwm..m4_pwm``; ENU ZYX angles, positive pitch = nose down) and a plot.  The simulated
    ``--duration`` may not exceed ``--max-duration`` (default :data:`MAX_DURATION_S`, an hour
    of flight: about a minute of computing and 50 MB per simulated hour on one core).

``petriplan drone delay [--noise M] [--seed N] [--plot FILE] [--out FILE.json] [-q]``
    Position hold and a 1 m step with 0.01 s and 0.15 s feedback delay, with the firmware
    gains and with the reduced gains the study finds for 0.15 s.

Runs that take more than two seconds report their progress on stderr (``-q``: no progress and
no summary).  Ctrl-C or SIGTERM stops a run within a second (exit code 130 or 143), before any
file is written.  Bad option values raise :class:`~petriplan.errors.InputError` naming the
option; the top-level ``main`` turns that into exit code 2 and a one-line message.
"""

from __future__ import annotations

import argparse
import io
import json
import math

from petriplan.cli.common import Printer, check_output_path
from petriplan.errors import InputError
from petriplan.files.atomic import write_text

__all__ = ["add_parser", "run_hover", "run_delay", "MAX_DURATION_S"]

#: Default bound on ``drone hover --duration`` (simulated seconds); ``--max-duration`` raises it.
MAX_DURATION_S = 3600.0
_PLOT_SUFFIXES = (".png", ".svg", ".pdf")

_TOLERANT_NAMES = (
    "posCtlPid.xKp",
    "posCtlPid.zKp",
    "posCtlPid.zKi",
    "velCtlPid.vxKp",
    "velCtlPid.vxKi",
    "velCtlPid.vzKp",
    "velCtlPid.vzKi",
)
CSV_COLUMNS = (
    "t_s",
    "x_m",
    "y_m",
    "z_m",
    "roll_deg",
    "pitch_deg",
    "yaw_deg",
    "m1_pwm",
    "m2_pwm",
    "m3_pwm",
    "m4_pwm",
)


def add_parser(subparsers) -> argparse.ArgumentParser:
    """Register ``drone`` and its sub-commands on the top-level sub-parser set."""
    parser = subparsers.add_parser(
        "drone",
        help="simulate a Crazyflie 2.0 (model, firmware PID, validation runs)",
        description="Fly the simulated Crazyflie 2.0 validation experiments.",
    )
    sub = parser.add_subparsers(dest="drone_command", metavar="SUBCOMMAND")
    sub.required = True

    hover = sub.add_parser(
        "hover",
        help="climb from the floor to a height and hover",
        description="Climb from the floor to --height with the firmware PID.",
    )
    hover.add_argument("--height", type=float, default=1.9, help="target height [m] (1.9)")
    hover.add_argument(
        "--delay", type=float, default=0.0, help="position/velocity feedback delay [s] (0)"
    )
    hover.add_argument("--duration", type=float, default=20.0, help="simulated time [s] (20)")
    hover.add_argument(
        "--max-duration",
        type=float,
        default=MAX_DURATION_S,
        metavar="S",
        help=f"refuse a --duration above S simulated seconds ({MAX_DURATION_S:g})",
    )
    hover.add_argument(
        "--noise",
        type=float,
        default=0.0,
        help="position-estimate noise standard deviation [m] (0)",
    )
    hover.add_argument("--seed", type=int, default=0, help="noise seed (0)")
    hover.add_argument("--out", metavar="FILE.csv", help="write the trajectory as CSV")
    hover.add_argument("--plot", metavar="FILE.png", help="write z(t) with the step metrics")
    hover.add_argument("--quiet", "-q", action="store_true", help="no progress, no summary")
    hover.set_defaults(func=run_hover)

    delay = sub.add_parser(
        "delay",
        help="feedback-delay study (0.01 s vs 0.15 s)",
        description="Hold and 1 m step with 0.01 s and 0.15 s feedback delay.",
    )
    delay.add_argument(
        "--noise",
        type=float,
        default=0.002,
        help="position-estimate noise standard deviation [m] (0.002)",
    )
    delay.add_argument("--seed", type=int, default=0, help="noise seed (0)")
    delay.add_argument("--plot", metavar="FILE.png", help="write the side-by-side figure")
    delay.add_argument("--out", metavar="FILE.json", help="write the figures as JSON")
    delay.add_argument("--quiet", "-q", action="store_true", help="no progress, no summary")
    delay.set_defaults(func=run_delay)
    return parser


def _check(value: float, option: str, *, positive: bool) -> float:
    ok = math.isfinite(value) and (value > 0 if positive else value >= 0)
    if not ok:
        need = "a positive number" if positive else "a number >= 0"
        raise InputError(f"must be {need}, got {value:g}", field=option)
    return value


def _fmt(value: float, spec: str, unit: str) -> str:
    return f"{value:{spec}} {unit}" if math.isfinite(value) else "not reached"


def _csv_text(result) -> str:
    rec = result.recording
    buf = io.StringIO()
    buf.write(",".join(CSV_COLUMNS) + "\n")
    for k in range(len(rec.t_s)):
        p, e, m = rec.position_m[k, 0], rec.euler_deg[k, 0], rec.motor_pwm[k, 0]
        buf.write(
            f"{rec.t_s[k]:.3f},{p[0]:.6f},{p[1]:.6f},{p[2]:.6f},"
            f"{e[0]:.4f},{e[1]:.4f},{e[2]:.4f},"
            f"{int(m[0])},{int(m[1])},{int(m[2])},{int(m[3])}\n"
        )
    return buf.getvalue()


def run_hover(args: argparse.Namespace) -> int:
    """Handler of ``petriplan drone hover``."""
    height = _check(args.height, "--height", positive=True)
    delay = _check(args.delay, "--delay", positive=False)
    duration = _check(args.duration, "--duration", positive=True)
    noise = _check(args.noise, "--noise", positive=False)
    limit = _check(args.max_duration, "--max-duration", positive=True)
    if duration > limit:
        raise InputError(
            f"{duration:g} s of simulated flight exceeds the limit of {limit:g} s "
            "(raise it with --max-duration)",
            field="--duration",
        )
    if delay >= duration:
        raise InputError("must be shorter than --duration", field="--delay")
    check_output_path(args.out, "--out")
    check_output_path(args.plot, "--plot", _PLOT_SUFFIXES)
    say = Printer(quiet=args.quiet)

    from petriplan.drone.experiments import climb, hover_analysis
    from petriplan.drone.params import CrazyflieParams

    params = CrazyflieParams()
    hover = hover_analysis(params)
    result = climb(
        height,
        duration,
        feedback_delay_s=delay,
        position_noise_std_m=noise,
        seed=args.seed,
        params=params,
        progress=say.progress("simulated"),
    )
    m = result.metrics
    say(
        f"hover PWM (analytic, m = {params.mass_kg} kg, C_T = {params.thrust_coeff_n_per_rpm2:g}"
        f" N/rpm^2): {hover.hover_pwm:.0f} ({hover.hover_rpm:.0f} rpm); "
        f"firmware thrustBase {hover.firmware_thrust_base_pwm}"
    )
    say(
        f"climb to {height:g} m (delay {result.feedback_delay_s:g} s, noise {noise:g} m): "
        f"rise time (10-90 %) {_fmt(m.rise_time_s, '.2f', 's')}, "
        f"overshoot {m.overshoot_pct:.1f} %, "
        f"settling (2 %) {_fmt(m.settling_time_s, '.2f', 's')}, "
        f"z at {duration:g} s {m.final_value:.3f} m"
    )
    say(f"mean motor PWM over the last second: {result.hover_pwm_measured:.0f}")
    if args.out:
        write_text(args.out, _csv_text(result))
        say(f"wrote {args.out}")
    if args.plot:
        from petriplan.viz.drone import plot_climb

        plot_climb(result, args.plot)
        say(f"wrote {args.plot}")
    return 0


def run_delay(args: argparse.Namespace) -> int:
    """Handler of ``petriplan drone delay``."""
    noise = _check(args.noise, "--noise", positive=False)
    check_output_path(args.out, "--out", (".json",))
    check_output_path(args.plot, "--plot", _PLOT_SUFFIXES)
    say = Printer(quiet=args.quiet)

    from petriplan.drone.experiments import delay_study

    study = delay_study(
        position_noise_std_m=noise, seed=args.seed, progress=say.progress("simulated")
    )
    say(f"feedback-delay study: hold at (0, 0, 1) m then 1 m step in x; noise {noise:g} m")
    header = (
        f"{'case':<32} {'hold RMS':>9} {'hold max':>9} {'step RMS':>9} {'step max':>9}"
        f" {'overshoot':>9} {'settle 2%':>9}"
    )
    say(header)
    say("-" * len(header))
    for c in study.cases:
        s = c.step_metrics
        settle = f"{s.settling_time_s:.2f} s" if math.isfinite(s.settling_time_s) else "never"
        say(
            f"{c.label:<32} {c.hold_rms_error_m * 1000:>6.1f} mm"
            f" {c.hold_max_error_m * 1000:>6.1f} mm"
            f" {c.step_rms_error_m:>7.3f} m {c.step_max_error_m:>7.3f} m"
            f" {s.overshoot_pct:>7.1f} % {settle:>9}"
        )
    say(
        f"to tolerate {max(c.feedback_delay_s for c in study.cases):g} s: scale posCtlPid Kp/Ki "
        f"by {study.tolerant_pos_factor:g} and velCtlPid Kp/Ki by {study.tolerant_vel_factor:g}"
        " (best of the grid search by 2 % settling time):"
    )
    tg = study.tolerant_gains
    say("  " + ", ".join(f"{n} {tg.value(n):g}" for n in _TOLERANT_NAMES))
    if args.out:
        write_text(args.out, json.dumps(study.to_dict(), indent=2) + "\n")
        say(f"wrote {args.out}")
    if args.plot:
        from petriplan.viz.drone import plot_delay_study

        plot_delay_study(study, args.plot)
        say(f"wrote {args.plot}")
    return 0
