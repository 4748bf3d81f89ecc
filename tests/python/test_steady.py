"""Steady-state experiments: `# experiment: steady` files, one row per operating point, each held
until steady (docs/tools.md, "Steady-state experiments").

The expected values do not come from the tool: the locked rod's chamber pressures follow from the
force balance of SPEC's reference plant, and the synthetic measurement is made with fmpy (another
importer, its own start values, a long run) plus seeded sensor noise of SPEC's size. Bad files are
refused as time series are (test_cli.py): exit code 2, `path:line:column: message`, nothing written.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from helpers import ROOT, SENSOR_SIGMA, SPEED_FMU, run_eha, run_eha_json
from test_cli import assert_refused

MARKER = "# experiment: steady"

# SPEC, the reference plant (defaults of modelDescription/eha_crane.xml): piston and rod diameter,
# accumulator and chamber B start at p_R0, the rod side sees the atmosphere.
D_PISTON, D_ROD, P_R0, P_ATM = 0.06, 0.03, 6e5, 1e5
A_A = math.pi / 4 * D_PISTON**2
A_B = A_A - math.pi / 4 * D_ROD**2


def locked_rod_pressure(load_force: float) -> float:
    """p_A at rest from SPEC's force balance on the rod, p_A A_A - p_B A_B - p_atm (A_A - A_B) = F,
    with p_B = p_R0 (chamber B is not fed while the motor stands)."""
    return (load_force + P_R0 * A_B + P_ATM * (A_A - A_B)) / A_A


LOADS = [0.0, 2000.0, 4000.0, 6000.0, 8000.0]  # N: below the relief valve A opens (p_A < p_R0 + 3 MPa)


def write(path, lines):
    path.write_text("\n".join(lines) + "\n")
    return path


def locked_rod_lines() -> list[str]:
    """Motor stopped, pumps without leakage (parameter columns): the rod is hydraulically locked,
    so the force balance holds exactly. The data rows are on lines 4..8."""
    lines = [MARKER, "# locked rod: leak-free pumps, motor stopped",
             "motor_speed,load_force,K_leak_A,K_leak_B,p_A,p_B"]
    lines += [f"0,{f!r},0,0,{locked_rod_pressure(f)!r},{P_R0!r}" for f in LOADS]
    return lines


def test_locked_rod_pressures_follow_the_force_balance(tmp_path):
    data = write(tmp_path / "locked.csv", locked_rod_lines())
    c = run_eha_json("compare", "--fmu", SPEED_FMU, "--data", data)
    assert {"cost", "channels", "noise", "noise_basis", "points"} <= set(c), sorted(c)
    assert "regimes" not in c and "worst_windows" not in c, "time-series notions in a steady comparison"
    assert [p["line"] for p in c["points"]] == [4, 5, 6, 7, 8]
    for p, f in zip(c["points"], LOADS):
        assert p["inputs"] == {"motor_speed": 0.0, "load_force": f, "K_leak_A": 0.0, "K_leak_B": 0.0}
        for ch in ("p_A", "p_B"):
            assert p["error"][ch] == pytest.approx(p["simulated"][ch] - p["measured"][ch], abs=1e-9)
            # within 1e-6 of the pressure: the integrator's tolerance
            assert abs(p["error"][ch]) <= 1e-6 * p["measured"][ch], (f, ch, p)
    assert c["channels"]["p_A"]["max_error"] <= 1e-6 * locked_rod_pressure(LOADS[-1])
    # no sigma given: 0.5 % of the span, stated as an assumption
    assert c["noise_basis"]["p_A"].startswith("assumed")
    assert c["noise"]["p_A"] == pytest.approx(0.005 * (locked_rod_pressure(8000) - locked_rod_pressure(0)))


def test_compare_prints_the_point_table(tmp_path):
    data = write(tmp_path / "locked.csv", locked_rod_lines())
    p = run_eha("compare", "--fmu", SPEED_FMU, "--data", data, "--report", tmp_path / "r.html")
    assert p.returncode == 0, p.stderr
    assert "at 5 steady-state points" in p.stderr and "line 8" in p.stderr, p.stderr
    # The text shows the units engineers read: the 8000 N load as 8 kN, pressures in bar.
    assert "load_force=8 kN" in p.stderr and " bar" in p.stderr, p.stderr
    html = (tmp_path / "r.html").read_text()
    assert "steady-state points" in html and "<svg" not in html.split("steady-state points")[1][:200]


def test_a_leaking_hold_is_not_steady(tmp_path):
    """With SPEC's pump leakage the held rod creeps and chamber B drifts: no steady state within
    the settle time, and the error names the row."""
    lines = [MARKER, "motor_speed,load_force,p_A,p_B"]
    lines += [f"0,{f!r},{locked_rod_pressure(f)!r},{P_R0!r}" for f in (2000.0, 4000.0)]
    data = write(tmp_path / "data.csv", lines)
    p = run_eha("compare", "--fmu", SPEED_FMU, "--data", data, "--settle-time", "3", "--report",
                tmp_path / "r.html", "--json")
    assert_refused(p, tmp_path, {data.name}, f"{data}:3:0: ", "not steady after 3 s")


# ----------------------------------------------------------------------------------------------
# A synthetic steady measurement: the rod driven into its end stop until a relief valve opens
# ----------------------------------------------------------------------------------------------

POINTS = [(20.0, 2000.0), (50.0, 2000.0), (100.0, 5000.0), (-20.0, 2000.0), (-50.0, 0.0), (-100.0, -1000.0)]
CHANNELS = ["x_rod", "p_A", "p_B", "p_R", "motor_torque"]
TRUTH = {"rv_set": 3.3e6}  # the plant's relief setting is 3.0e6
EXAMPLE = ROOT / "tests" / "data" / "steady" / "wrong_rv_set.csv"  # docs/tools.md's example: measurement(TRUTH, 11)


def steady_by_fmpy(start_values: dict, speed: float, force: float) -> dict:
    """The outputs after 40 s of fmpy holding the inputs at their start values; checked steady
    over the last second."""
    r = simulate_fmu(str(SPEED_FMU), stop_time=40.0, output_interval=0.01, output=CHANNELS,
                     start_values={**start_values, "motor_speed": speed, "load_force": force})
    last = r["time"] >= 39.0
    for ch in CHANNELS:
        spread = np.ptp(r[ch][last])
        assert spread <= 1e-6 * np.max(np.abs(r[ch])) + 1e-3 * SENSOR_SIGMA[ch], (ch, speed, force, spread)
    return {ch: float(r[ch][-1]) for ch in CHANNELS}


def measurement(path, truth: dict, seed: int, points=POINTS, channels=CHANNELS):
    rng = np.random.default_rng(seed)
    sigma = ", ".join(f"{ch}={SENSOR_SIGMA[ch]}" for ch in channels)
    lines = [MARKER, f"# synthetic (fmpy, 40 s per point): truth {truth or 'defaults'}, seed {seed}",
             f"# sigma: {sigma}", ",".join(["motor_speed", "load_force", *channels])]
    for w, f in points:
        y = steady_by_fmpy(truth, w, f)
        noisy = [y[ch] + rng.normal(0.0, SENSOR_SIGMA[ch]) for ch in channels]
        lines.append(",".join(repr(float(v)) for v in [w, f, *noisy]))
    return write(path, lines)


@pytest.fixture(scope="module")
def wrong_relief(tmp_path_factory):
    return measurement(tmp_path_factory.mktemp("steady") / "wrong_rv_set.csv", TRUTH, seed=11)


def test_the_shipped_example_is_this_measurement(wrong_relief):
    def values(path):
        return np.array([[float(x) for x in l.split(",")] for l in path.read_text().splitlines()[4:]])

    assert EXAMPLE.read_text().splitlines()[:4] == wrong_relief.read_text().splitlines()[:4]
    np.testing.assert_allclose(values(EXAMPLE), values(wrong_relief), rtol=1e-9, atol=1e-12)


def test_diagnose_names_the_changed_parameter(wrong_relief):
    d = run_eha_json("diagnose", "--fmu", SPEED_FMU, "--data", wrong_relief)
    assert d["verdict"] == "rv_set", [(c["name"], c["cost"], c["significant"]) for c in d["candidates"][:5]]
    best = d["candidates"][0]
    assert best["estimate"]["rv_set"] == pytest.approx(TRUTH["rv_set"], rel=0.01)
    assert d["noise_basis"]["p_A"].startswith("# sigma")
    # friction cannot act on a rod at rest: never a cause on steady data
    friction = next(c for c in d["candidates"] if c["name"] == "cylinder_coulomb")
    assert not friction["significant"]


def test_fit_recovers_the_parameter_within_its_interval(wrong_relief):
    f = run_eha_json("fit", "--fmu", SPEED_FMU, "--data", wrong_relief, "--free", "rv_set")
    (p,) = f["parameters"]
    lo, hi = p["ci95"]
    assert lo < TRUTH["rv_set"] < hi, p
    assert hi - lo < 0.01 * TRUTH["rv_set"], p
    for ch, s in f["after"]["channels"].items():
        assert s["rmse"] <= 2.0 * SENSOR_SIGMA[ch], (ch, s)  # 6 points: RMSE of noise alone scatters


def test_improve_fits_the_verdict_and_stops(wrong_relief, tmp_path):
    out = tmp_path / "fitted.fmu"
    i = run_eha_json("improve", "--fmu", SPEED_FMU, "--data", wrong_relief, "--write-fmu", out,
                     "--report", tmp_path / "r.html")
    assert i["verdicts"] == ["rv_set"] and [s["verdict"] for s in i["steps"]] == ["rv_set", "none"], i
    assert i["start_values"]["rv_set"] == pytest.approx(TRUTH["rv_set"], rel=0.01)
    assert out.is_file() and "steady-state points" in (tmp_path / "r.html").read_text()


def test_the_model_as_it_is_gives_none(tmp_path):
    data = measurement(tmp_path / "null.csv", {}, seed=12)
    d = run_eha_json("diagnose", "--fmu", SPEED_FMU, "--data", data)
    assert d["verdict"] == "none", [(c["name"], c["cost"], c["significant"]) for c in d["candidates"][:5]]


def test_one_point_cannot_tell_a_cause(tmp_path):
    """One point and one channel: every one-parameter candidate fits it exactly, with no degree of
    freedom left for the F test; none may be claimed, however far off the model is."""
    data = measurement(tmp_path / "one.csv", TRUTH, seed=13, points=POINTS[:1], channels=["p_A"])
    d = run_eha_json("diagnose", "--fmu", SPEED_FMU, "--data", data)
    assert d["baseline"]["cost"] > 100.0, d["baseline"]
    assert d["verdict"] == "none" and not any(c["significant"] for c in d["candidates"])


# ----------------------------------------------------------------------------------------------
# Bad steady files: exit 2, file:line:column, nothing written
# ----------------------------------------------------------------------------------------------

HEADER = "motor_speed,load_force,K_leak_A,p_A,p_B"
ROWS = ["0,1000,0,8.6e5,6e5", "0,3000,0,1.57e6,6e5"]

BAD_STEADY = {
    # name: (lines, line, column, a word of the message)
    "no_time_no_marker": ([HEADER, *ROWS], 1, 0, "experiment: steady"),
    "time_column_with_marker": ([MARKER, "time," + HEADER, *("0," + r for r in ROWS)], 2, 1, "time"),
    "unknown_column": ([MARKER, HEADER + ",no_such_signal", *(r + ",1" for r in ROWS)], 2, 6,
                       "no_such_signal"),
    "unknown_kind": (["# experiment: stationary", HEADER, *ROWS], 1, 3, "stationary"),
    "sigma_of_unmeasured_column": ([MARKER, "# sigma: p_A=5e3, x_rod=2e-5", HEADER, *ROWS], 2, 19, "x_rod"),
    "parameter_out_of_range": ([MARKER, HEADER, ROWS[0], "0,3000,-1e-12,1.57e6,6e5"], 4, 3, "K_leak_A"),
    "nan_value": ([MARKER, HEADER, ROWS[0], "0,3000,0,NaN,6e5"], 4, 4, "p_A"),
}

COMMANDS = {
    "compare": ["compare", "--report", "r.html"],
    "diagnose": ["diagnose", "--report", "r.html"],
    "fit": ["fit", "--free", "b_visc", "--write-fmu", "out.fmu", "--report", "r.html"],
    "improve": ["improve", "--write-fmu", "out.fmu", "--report", "r.html"],
}


@pytest.mark.parametrize("cmd", COMMANDS)
@pytest.mark.parametrize("case", BAD_STEADY)
def test_bad_steady_file_is_refused(case, cmd, tmp_path):
    lines, line, column, word = BAD_STEADY[case]
    data = write(tmp_path / "data.csv", lines)
    words = [tmp_path / w if w in ("r.html", "out.fmu") else w for w in COMMANDS[cmd]]
    p = run_eha(words[0], "--fmu", SPEED_FMU, "--data", data, *words[1:], "--json")
    assert_refused(p, tmp_path, {data.name}, f"{data}:{line}:{column}: ", word)


def test_sigma_option_names_a_measured_column(tmp_path):
    data = write(tmp_path / "data.csv", [MARKER, HEADER, *ROWS])
    p = run_eha("compare", "--fmu", SPEED_FMU, "--data", data, "--sigma", "x_rod=1e-5", "--json")
    assert_refused(p, tmp_path, {data.name}, f"{data}:0:0: --sigma x_rod: ", "not a measured output")
    p = run_eha("compare", "--fmu", SPEED_FMU, "--data", data, "--sigma", "p_A", "--json")
    assert_refused(p, tmp_path, {data.name}, "--sigma p_A: ", "NAME=VALUE")


def test_sigma_option_wins_over_the_comment(tmp_path):
    data = write(tmp_path / "data.csv", [MARKER, "# sigma: p_A=5e3", HEADER, *ROWS])
    c = run_eha_json("compare", "--fmu", SPEED_FMU, "--data", data, "--sigma", "p_A=7e3")
    assert c["noise_basis"]["p_A"] == "--sigma" and c["noise"]["p_A"] == pytest.approx(7e3, rel=1e-6)
    c = run_eha_json("compare", "--fmu", SPEED_FMU, "--data", data)
    assert c["noise_basis"]["p_A"] == "# sigma (line 2)" and c["noise"]["p_A"] == pytest.approx(5e3, rel=1e-6)
