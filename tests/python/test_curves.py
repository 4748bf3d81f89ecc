"""Curves as candidates (docs/diagnosis.md, "Curves"): a law the library lacks is shown as the
curve of its family's table, fitted in place of the best parametric law.

Measurements of our own: `eha synth` on eha_crane_boom (3 s of its own excitation, the drive within
+/- 35 rad/s and the load within +/- 1.5 kN as in test_every_fmu.py, seeds 1211 and 1212, our noise)
with a hidden law that no parametric law of the library has, made by the FMU's own table on a grid
of knots of its own (not the diagnosis' knots, which go over the range the run covers):
- friction on the rod: 250 N of Coulomb friction plus a 300 N peak decaying as exp(-v / 8 mm/s)
  (the issue's law), smoothed over 1 mm/s, at knots 0.1 m/s (k / 7)^2;
- a leak across the piston that grows much faster than linearly, as a gap that opens under
  pressure, q = 1.5e-5 m3/s (dp / 30 bar)^3 (0.9 l/min at 30 bar), at knots 1e7 Pa (k / 8)^2,
  with the load within +/- 12 kN so that the chambers see up to about 30 bar across the piston.
  (The issue's example, dp^0.75, is not off the library on this plant: hidden in pump A, at up to
  10 bar, the thesis's regression alpha0 + beta1 |dp| + beta2 sqrt|dp| reproduces it to the
  noise, cost 0.995 with seed 1212; so does it dp^1.5.)
- a pump's torque loss over its speed and its pressure load whose pressure part fades with speed
  (a lubricating film building up; the library's torque_pressure is c_p D |dp| at every speed):
  T = tanh(w / 1 rad/s) 0.15 N m [1 + |dp| / 12 bar 0.8 exp(-|w| / 8 rad/s)] on pump A, at the
  truth's knots 30 rad/s (k / 7)^2 (4 s at seed 1301, the shaft's torque measured too). The two
  pumps share the shaft, so their speed laws are confounded; their loads tell them apart.
The true curve is the truth's table evaluated here (numpy, the same formula as physics/table.rs).
Each must come out within 10 % of the true curve, relative to its largest value, over the range
the measurement covers, with no implausible change applied.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest

from helpers import FMU_DIR, run_eha, run_eha_json

FMU = FMU_DIR / "eha_crane_boom.fmu"
KNOTS = 8  # physics/table.rs
EXCITATION = ["--duration", "3", "--range", "drive.speed=-35:35", "--range", "cylinder.load_force=-1500:1500"]
SIGMA = {"A.p": 6e3, "B.p": 6e3, "R.p": 6e3, "cylinder.x": 2.5e-5}  # test_every_fmu.py's for this plant
CURVE_TOL = 0.10  # the issue: within 10 % of the true curve's largest value


def knot(k, n, span):
    return span * (k / (n - 1)) ** 2


def interpolate(y, span, x):
    """physics/table.rs `interpolate`: piecewise linear through the knots, extrapolated."""
    n = len(y)
    s = min(int(math.floor(math.sqrt(max(x / span, 0.0)) * (n - 1))), n - 2)
    x0, x1 = knot(s, n, span), knot(s + 1, n, span)
    return y[s] + (y[s + 1] - y[s]) * (x - x0) / (x1 - x0)


def friction_table(mag, shapes, span, v_c, v):
    return mag * math.tanh(v / v_c) * interpolate(shapes, span, abs(v))


def leak_table(mag, slopes, span, dp):
    n = len(slopes) + 1
    x, y = abs(dp), 0.0
    for k, s in enumerate(slopes):
        x0, x1 = knot(k, n, span), knot(k + 1, n, span)
        if x <= x0:
            break
        y += max(s, 0.0) * ((x if k + 1 == len(slopes) else min(x, x1)) - x0)
    return math.copysign(mag * y, dp)


# The hidden friction: the law at the truth's own knots.
F_SPAN, F_VC = 0.1, 1e-3
F_LEVELS = [250.0 + 300.0 * math.exp(-knot(k, KNOTS, F_SPAN) / 8e-3) for k in range(KNOTS)]
F_MAG = max(F_LEVELS)
F_TRUTH = {"cylinder.friction_table.enabled": "true", "cylinder.friction_table.F_0": F_MAG,
           "cylinder.friction_table.v_span": F_SPAN, "cylinder.friction_table.v_c": F_VC,
           **{f"cylinder.friction_table.s{k}": F_LEVELS[k] / F_MAG for k in range(KNOTS)}}

# The hidden leak: q = Q_REF (dp / P_REF)^3, slopes (relative to K_REF) between the truth's knots.
Q_REF, P_REF, L_SPAN = 1.5e-5, 3e6, 1e7
LEAK_EXCITATION = ["--duration", "5", "--range", "drive.speed=-35:35", "--range", "cylinder.load_force=-12000:12000"]
K_REF = Q_REF / P_REF


def power_leak(dp):
    return math.copysign(Q_REF * (abs(dp) / P_REF) ** 3, dp)


L_SLOPES = [(power_leak(knot(k + 1, KNOTS + 1, L_SPAN)) - power_leak(knot(k, KNOTS + 1, L_SPAN)))
            / (knot(k + 1, KNOTS + 1, L_SPAN) - knot(k, KNOTS + 1, L_SPAN)) / K_REF for k in range(KNOTS)]
L_TRUTH = {"cylinder.leak_table.enabled": "true", "cylinder.leak_table.K": K_REF,
           "cylinder.leak_table.dp_span": L_SPAN, **{f"cylinder.leak_table.s{k}": L_SLOPES[k] for k in range(KNOTS)}}


# The hidden torque loss of pump A: speed curve flat at T_MAG, load curve (at T_DP) at the knots.
T_MAG, T_SPAN, T_DP = 0.15, 30.0, 1.2e6
T_LOAD = [0.8 * math.exp(-knot(k, KNOTS, T_SPAN) / 8.0) for k in range(KNOTS)]
T_TRUTH = {"pump_A.torque_loss_table.enabled": "true", "pump_A.torque_loss_table.T_0": T_MAG,
           "pump_A.torque_loss_table.w_span": T_SPAN, "pump_A.torque_loss_table.dp_span": T_DP,
           "pump_A.torque_loss_table.w_c": 1.0,
           **{f"pump_A.torque_loss_table.s{k}": 1.0 for k in range(KNOTS)},
           **{f"pump_A.torque_loss_table.r{k}": T_LOAD[k] for k in range(KNOTS)}}
T_SIGMA = {**SIGMA, "drive.torque": 0.01}  # synth's default for N m (docs/diagnosis.md)


def torque_table(w, dp):
    """physics/table.rs `torque_loss` with the truth's shapes."""
    return T_MAG * math.tanh(w / 1.0) * (1.0 + abs(dp) / T_DP * interpolate(T_LOAD, T_SPAN, abs(w)))


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    if not FMU.exists():
        pytest.skip(f"{FMU} is missing (run `cargo build --release`)")
    return tmp_path_factory.mktemp("curves")


@functools.lru_cache(maxsize=None)
def measurement(workdir, name, truth: tuple, seed, excitation=tuple(EXCITATION), sigma=None):
    """synth's default channels with SIGMA, or exactly the channels of `sigma`."""
    out = workdir / f"{name}.csv"
    args = ["synth", "--fmu", FMU, "--out", out, "--seed", seed, *excitation]
    for k, v in truth:
        args += ["--truth", f"{k}={v}"]
    for k, v in sigma or SIGMA.items():
        args += (["--measure", k] if sigma else []) + ["--sigma", f"{k}={v}"]
    run_eha_json(*args)
    return out


def given(sigma=SIGMA):
    return [a for ch, s in sigma.items() for a in ("--sigma", f"{ch}={s}")]


def curve_error(curve, truth):
    """The largest difference from the true curve over the points, relative to its largest value."""
    pts = np.array(curve["points"])
    true = np.array([truth(x) for x in pts[:, 0]])
    return float(np.max(np.abs(pts[:, 1] - true)) / np.max(np.abs(true)))


def table_candidate(d, name):
    c = next((c for c in d["candidates"] if c["name"] == name), None)
    assert c is not None and "curve" in c, ([(c["name"], c["cost"]) for c in d["candidates"][:5]], d["verdict"])
    return c


def test_an_off_library_friction_is_named_with_its_curve(workdir):
    data = measurement(workdir, "friction", tuple(F_TRUTH.items()), 1211)
    d = run_eha_json("diagnose", "--fmu", FMU, "--data", data, *given())
    c = table_candidate(d, "cylinder.friction_table")
    top = [(x["name"], round(x["cost"], 3), x["significant"]) for x in d["candidates"][:4]]
    assert d["verdict"] == "cylinder.friction_table" and c["significant"], top
    curve = c["curve"]
    assert curve["x"] == "cylinder.v" and curve["y"] == "cylinder.friction_table.F", curve
    e = curve_error(curve, lambda v: friction_table(F_MAG, [l / F_MAG for l in F_LEVELS], F_SPAN, F_VC, v))
    assert e < CURVE_TOL, (e, curve["points"])
    assert all(p[2] <= p[1] <= p[3] for p in curve["points"]), curve["points"]
    assert d["verdict_implausible"] == []


def test_an_off_library_leak_is_shown_as_its_curve(workdir):
    data = measurement(workdir, "leak", tuple(L_TRUTH.items()), 1212, tuple(LEAK_EXCITATION))
    d = run_eha_json("diagnose", "--fmu", FMU, "--data", data, *given())
    top = [(x["name"], round(x["cost"], 3), x["significant"]) for x in d["candidates"][:4]]
    c = table_candidate(d, "cylinder.leak_table")
    assert d["verdict"] == "cylinder.leak_table" and c["significant"], top
    curve = c["curve"]
    # The pair of nodes is the diagnosis' own choice, oriented so that the flow rises with it:
    # the chambers, either way round (the true curve is odd).
    assert curve["x"] in ("A.p - B.p", "B.p - A.p"), curve["x"]
    e = curve_error(curve, lambda dp: leak_table(K_REF, L_SLOPES, L_SPAN, dp))
    assert e < CURVE_TOL, (e, curve["x"], curve["points"], top)
    assert d["verdict_implausible"] == []


def test_a_pumps_torque_loss_over_speed_and_load_is_shown_as_its_curves(workdir):
    excitation = ("--duration", "4", *EXCITATION[2:])
    data = measurement(workdir, "torque", tuple(T_TRUTH.items()), 1301, excitation, tuple(T_SIGMA.items()))
    d = run_eha_json("diagnose", "--fmu", FMU, "--data", data, *given(T_SIGMA))
    top = [(x["name"], round(x["cost"], 3), x["significant"]) for x in d["candidates"][:4]]
    # The right pump: its load, not its speed, tells it from pump B.
    c = table_candidate(d, "pump_A.torque_loss_table")
    assert d["verdict"] == "pump_A.torque_loss_table" and c["significant"], top
    curve = c["curve"]
    assert (curve["x"], curve["y"], curve["z"], curve["z_unit"]) == (
        "pump_A.speed", "pump_A.torque_loss_table.T", "pump_A.dp", "Pa"), curve
    # Curves at four loads across the covered range, each within 10 % of the true curve there.
    slices = [(curve["z_value"], curve["points"])] + [(s["z"], s["points"]) for s in curve["slices"]]
    assert len(slices) == 4 and slices[0][0] < slices[-1][0], [z for z, _ in slices]
    top_value = max(abs(torque_table(p[0], z)) for z, pts in slices for p in pts)
    for z, pts in slices:
        e = max(abs(p[1] - torque_table(p[0], z)) for p in pts) / top_value
        assert e < CURVE_TOL, (z, e, pts)
        assert all(p[2] <= p[1] <= p[3] for p in pts), pts
    assert d["verdict_implausible"] == []
