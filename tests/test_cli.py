"""The command line: plan, generate, verify, demo; errors in one line."""

import json
import subprocess
import sys

import pytest

from uavugv.cli import main


def run(*args):
    """Run the CLI in a fresh interpreter, as a user would."""
    return subprocess.run(
        [sys.executable, "-m", "uavugv", *args],
        capture_output=True,
        text=True,
        timeout=600,
    )


def test_generate_plan_verify(tmp_path):
    """generate -> plan --out -> verify, all exit 0 with a valid plan."""
    scenario, out = tmp_path / "s.json", tmp_path / "p.json"
    assert (
        main(
            [
                "generate",
                "small",
                "--points",
                "10",
                "--seed",
                "3",
                "--out",
                str(scenario),
            ]
        )
        == 0
    )
    r = run(
        "plan", str(scenario), "--method", "paper-greedy", "--out", str(out)
    )
    assert r.returncode == 0, r.stderr
    assert "mission min" in r.stdout and "ugv-only" in r.stdout
    assert json.loads(out.read_text())["format"] == "uavugv-plan/1"
    r = run("verify", str(out))
    assert r.returncode == 0 and "valid" in r.stdout


def test_vehicle_options(tmp_path, capsys):
    """Capacity, speeds and the recharge model reach the plan file."""
    out = tmp_path / "p.json"
    code = main(
        [
            "plan",
            "small",
            "--seed",
            "1",
            "--method",
            "paper-greedy",
            "--capacity",
            "350",
            "--recharge",
            "constant",
            "--uav-speed",
            "12",
            "--ugv-speed",
            "5",
            "--time-limit",
            "30",
            "--out",
            str(out),
        ]
    )
    assert code == 0
    data = json.loads(out.read_text())
    assert data["uav"]["capacity"] == 350_000
    assert data["uav"]["recharge"] == {"model": "constant", "time": 900.0}
    assert data["uav"]["speed"] == 12 and data["ugv"]["speed"] == 5


def test_verify_reports_a_broken_plan(tmp_path):
    """A corrupted plan fails verify with exit 1 and names the problem."""
    out = tmp_path / "p.json"
    assert (
        main(["plan", "small", "--method", "ugv-only", "--out", str(out)]) == 0
    )
    data = json.loads(out.read_text())
    data["ugv_legs"][0]["t1"] += 100
    out.write_text(json.dumps(data))
    r = run("verify", str(out))
    assert r.returncode == 1 and "violation" in r.stdout


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["plan", "nofile.json"], "no such file"),
        (["plan", "small", "--capacity", "-5"], "must be positive"),
        (["plan", "small", "--ugv-speed", "0"], "must be positive"),
        (["plan", "small", "--method", "teleport"], "invalid choice"),
        (["verify", "nofile.json"], "no such file"),
        (["plan", "small", "--uavs", "0"], "must be positive"),
        (["plan", "small", "--chargers", "two"], "not a number"),
    ],
)
def test_user_errors_are_one_line(args, message):
    """Bad input: exit 2, one line on stderr, no traceback."""
    r = run(*args)
    assert r.returncode == 2
    assert message in r.stderr
    assert "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1


def test_malformed_scenario_file(tmp_path):
    """A truncated scenario file is a one-line error."""
    bad = tmp_path / "bad.json"
    bad.write_text('{"depot": [0, 0], "targets": [[1, ')
    r = run("plan", str(bad))
    assert r.returncode == 2 and "truncated" in r.stderr
    assert "Traceback" not in r.stderr


def test_plan_writes_views(tmp_path):
    """--html and --plot write the 3D page and the 2D figure."""
    html, png = tmp_path / "v" / "s.html", tmp_path / "v" / "m.png"
    code = main(
        [
            "plan",
            "small",
            "--method",
            "paper-greedy",
            "--html",
            str(html),
            "--plot",
            str(png),
        ]
    )
    assert code == 0
    assert html.exists() and png.exists()


def test_generate_a_grid(tmp_path):
    """``generate --grid`` writes a street grid whose points are all off
    the streets; ``plan`` serves it with best and it verifies."""
    from uavugv import read_scenario

    path, out = tmp_path / "g.json", tmp_path / "p.json"
    args = ["generate", "small", "--grid", "--points", "8", "--seed", "2"]
    assert main([*args, "--out", str(path)]) == 0
    s = read_scenario(path)
    assert s.road is not None and (s.point_nodes < 0).all()
    assert (
        main(["plan", str(path), "--time-limit", "30", "--out", str(out)]) == 0
    )
    assert run("verify", str(out)).returncode == 0


def test_plan_a_fleet_and_verify_it(tmp_path):
    """--uavs/--ugvs/--chargers plan a fleet; the uavugv-plan/2 file
    verifies from the command line."""
    scenario, out = tmp_path / "s.json", tmp_path / "fleet.json"
    main(["generate", "small", "--points", "10", "--out", str(scenario)])
    r = run(
        "plan",
        str(scenario),
        "--method",
        "paper-cp",
        "--uavs",
        "3",
        "--ugvs",
        "2",
        "--chargers",
        "2",
        "--time-limit",
        "20",
        "--out",
        str(out),
    )
    assert r.returncode == 0, r.stderr
    assert "paper-cp 3x2" in r.stdout
    assert json.loads(out.read_text())["format"] == "uavugv-plan/2"
    v = run("verify", str(out))
    assert v.returncode == 0 and "valid" in v.stdout


def test_an_empty_scenario_plans_without_a_traceback(tmp_path):
    """No targets: a trivial plan, the table and exit 0 (it divided by
    zero once)."""
    path = tmp_path / "empty.json"
    path.write_text(json.dumps({"depot": [0, 0], "targets": []}))
    for method in ("best", "paper-cp", "ugv-only"):
        r = run(
            "plan",
            str(path),
            "--method",
            method,
            "--out",
            str(tmp_path / "p.json"),
        )
        assert r.returncode == 0, r.stderr
        assert "Traceback" not in r.stderr
        assert "0.0" in r.stdout
    assert run("verify", str(tmp_path / "p.json")).returncode == 0


def test_progress_on_a_terminal_only(tmp_path):
    """On a terminal, a live line with the elapsed time against the budget
    and the best mission so far; in a pipe, nothing."""
    import os
    import pty

    main_fd, child_fd = pty.openpty()
    try:
        r = subprocess.run(
            [sys.executable, "-m", "uavugv", "plan", "small", "--seed", "2",
             "--time-limit", "15"],
            stdout=subprocess.PIPE, stderr=child_fd, text=True, timeout=600,
        )  # fmt: skip
        os.close(child_fd)
        seen = b""
        while True:
            try:
                chunk = os.read(main_fd, 65536)
            except OSError:
                break
            if not chunk:
                break
            seen += chunk
    finally:
        os.close(main_fd)
    assert r.returncode == 0
    text = seen.decode(errors="replace")
    assert "planning:" in text and "of 15 s" in text
    assert "best so far" in text and " min (" in text
    # In a pipe (any method: the same display decides by its stream).
    piped = run("plan", "small", "--seed", "2", "--method", "paper-greedy")
    assert piped.returncode == 0 and "paper-greedy" in piped.stdout
    assert "planning:" not in piped.stderr
