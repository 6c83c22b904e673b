"""``petriplan drone ...`` through the real top-level ``petriplan.cli.main``."""

from __future__ import annotations

import csv
import json

import pytest

import petriplan.cli as cli

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def _leftovers(folder):
    return [p.name for p in folder.iterdir() if p.name.startswith(".")]


def test_hover_writes_csv_and_png_and_prints_the_summary(tmp_path, capsys):
    out, plot = tmp_path / "hover.csv", tmp_path / "hover.png"
    code = cli.main(
        [
            "drone",
            "hover",
            "--height",
            "1.2",
            "--duration",
            "12",
            "--out",
            str(out),
            "--plot",
            str(plot),
        ]
    )
    printed = capsys.readouterr().out
    assert code == 0
    assert "hover PWM" in printed and "rise time" in printed and "overshoot" in printed
    assert "settling" in printed
    with open(out, newline="") as fh:
        rows = list(csv.reader(fh))
    assert rows[0] == [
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
    ]
    assert len(rows) == 1 + 1201
    assert float(rows[-1][0]) == pytest.approx(12.0)
    assert float(rows[-1][3]) == pytest.approx(1.2, abs=0.05)
    assert max(float(r[3]) for r in rows[1:]) > 1.2
    assert all(0 <= int(v) <= 65535 for r in rows[1:] for v in r[7:])
    assert plot.read_bytes()[:8] == PNG_MAGIC
    assert _leftovers(tmp_path) == []


def test_hover_options_change_the_run(tmp_path, capsys):
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    assert cli.main(["drone", "hover", "--duration", "2", "--out", str(a)]) == 0
    assert (
        cli.main(
            [
                "drone",
                "hover",
                "--duration",
                "2",
                "--noise",
                "0.01",
                "--seed",
                "4",
                "--delay",
                "0.05",
                "--out",
                str(b),
            ]
        )
        == 0
    )
    capsys.readouterr()
    ya = [row.split(",")[2] for row in a.read_text().splitlines()[1:]]
    yb = [row.split(",")[2] for row in b.read_text().splitlines()[1:]]
    # the IMU's noise alone moves y by micrometres; 1 cm position noise and a delay, by more
    drift_a = max(abs(float(y)) for y in ya)
    drift_b = max(abs(float(y)) for y in yb)
    assert drift_a < 1e-3 and drift_b > 10 * drift_a


@pytest.mark.parametrize(
    ("argv", "option"),
    [
        (["--height", "-1"], "--height"),
        (["--height", "0"], "--height"),
        (["--delay", "-0.1"], "--delay"),
        (["--duration", "-5"], "--duration"),
        (["--duration", "0"], "--duration"),
        (["--noise", "-0.01"], "--noise"),
        (["--out", "/nonexistent-folder-xyz/h.csv"], "--out"),
    ],
)
def test_bad_values_exit_2_with_one_line_and_no_traceback(argv, option, capsys, tmp_path):
    code = cli.main(["drone", "hover", *argv])
    err = capsys.readouterr().err
    assert code == 2
    assert option in err
    assert "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


def test_failed_plot_leaves_the_old_file_and_no_temporary(tmp_path, capsys, monkeypatch):
    plot = tmp_path / "hover.png"
    plot.write_bytes(b"old")

    from matplotlib.figure import Figure

    def broken_savefig(self, fname, **kwargs):
        with open(fname, "wb") as fh:
            fh.write(PNG_MAGIC)  # half a file ...
        raise RuntimeError("disk full")

    monkeypatch.setattr(Figure, "savefig", broken_savefig)
    code = cli.main(["drone", "hover", "--duration", "1", "--plot", str(plot)])
    capsys.readouterr()
    assert code == 1
    assert plot.read_bytes() == b"old"
    assert _leftovers(tmp_path) == []


def test_delay_study_writes_json_and_png(tmp_path, capsys):
    out, plot = tmp_path / "delay.json", tmp_path / "delay.png"
    code = cli.main(["drone", "delay", "--out", str(out), "--plot", str(plot)])
    printed = capsys.readouterr().out
    assert code == 0
    data = json.loads(out.read_text())
    cases = {(c["feedback_delay_s"], c["gains_label"]): c for c in data["cases"]}
    fast = cases[(0.01, "firmware gains")]
    slow = cases[(0.15, "firmware gains")]
    assert fast["settled"] and not slow["settled"]
    assert slow["hold_rms_error_m"] > 10 * fast["hold_rms_error_m"]
    tuned = [c for c in data["cases"] if c["feedback_delay_s"] == 0.15 and c is not slow]
    assert tuned and tuned[0]["settled"]
    assert 0 < data["tolerant_gain_factors"]["velCtlPid (Kp, Ki)"] < 1
    assert "to tolerate 0.15 s" in printed
    assert plot.read_bytes()[:8] == PNG_MAGIC
    assert _leftovers(tmp_path) == []
