"""Stick-slip, a needle-shaped cost (docs/diagnosis.md, "Needle-shaped costs: multiple shooting").

A measurement of our own, beside tests/data/synthetic/cylinder_stribeck (F_s 300 N, v_s 8 mm/s,
seed 103, 12 s, which test_diagnosis.py checks): `eha synth` on the speed-driven crane with a
hidden Stribeck friction of F_s 220 N and v_s 5 mm/s, 8 s of synth's excitation with seed 1301
(its own strokes, creeping and loads, and its own noise draw; SPEC's sensor noise). Its creeping
phases stick and slip: over the whole record the cost of F_s and v_s is a needle (single shooting
from the library's values stalls at cost 8.3, with F_s 200 N and v_s 6.8 mm/s).

diagnose must name cylinder_stribeck, and `fit --enable cylinder_stribeck` bring every channel
to SPEC's noise (RMSE at most 1.2 sigma, as test_diagnosis.py asks) and F_s, v_s to within 10 %
of the truth.
"""

from __future__ import annotations

import functools

import pytest

from helpers import SENSOR_SIGMA, SPEED_FMU, run_eha, run_eha_json

TRUTH = {"cylinder_stribeck.F_s": 220.0, "cylinder_stribeck.v_s": 0.005}
SEED, DURATION = 1301, 8
RMSE_LIMIT = 1.2  # times SPEC's sensor sigma of the channel, as in test_diagnosis.py
REL_TOL = 0.10  # the brief: within 10 % of the truth


@pytest.fixture(scope="module")
def measurement(tmp_path_factory):
    path = tmp_path_factory.mktemp("stick_slip") / "stick_slip.csv"
    truth = ["--truth", "cylinder_stribeck.enabled=true"]
    for name, value in TRUTH.items():
        truth += ["--truth", f"{name}={value}"]
    p = run_eha("synth", "--fmu", SPEED_FMU, "--seed", str(SEED), "--duration", str(DURATION), "--out", path, *truth)
    assert p.returncode == 0, p.stderr
    return path


@functools.lru_cache(maxsize=None)
def _fit(path):
    return run_eha_json("fit", "--fmu", SPEED_FMU, "--data", path, "--enable", "cylinder_stribeck")


def test_diagnose_names_the_stick_slip(measurement):
    d = run_eha_json("diagnose", "--fmu", SPEED_FMU, "--data", measurement)
    top = [(c["name"], round(c["cost"], 3)) for c in d["candidates"][:3]]
    assert d["verdict"] == "cylinder_stribeck", top
    verdict = next(c for c in d["candidates"] if c["name"] == "cylinder_stribeck")
    assert verdict["kind"] == "effect" and verdict["significant"] is True, verdict
    # Issue 12: no implausible change (an effect's own magnitudes have wide ranges; a plant
    # parameter moved to absorb the stick-slip would be named here).
    assert d["verdict_implausible"] == [] and verdict["implausible"] == [], (d["verdict_implausible"], verdict)


def test_fit_brings_every_channel_to_the_noise_and_the_law_to_the_truth(measurement):
    f = _fit(measurement)
    problems = []
    channels = f["after"]["channels"]
    assert set(channels) == set(SENSOR_SIGMA), sorted(channels)
    for ch, sigma in SENSOR_SIGMA.items():
        if not channels[ch]["rmse"] <= RMSE_LIMIT * sigma:
            problems.append(f"{ch}: RMSE {channels[ch]['rmse'] / sigma:.2f} sigma")
    values = {p["name"]: p["value"] for p in f["parameters"]}
    for name, true in TRUTH.items():
        rel = abs(values[name] - true) / true
        if not rel <= REL_TOL:
            problems.append(f"{name} = {values[name]:.6g}, truth {true:g} ({100 * rel:.1f} % off)")
    assert not problems, "\n".join(problems)
    # When the fit is multiple shooting's, it says over what: some segments compared, not all
    # (those whose restart falls into the stick-slip cannot be), and the whole record's errors.
    if f["shooting"] is not None:
        s = f["shooting"]
        assert 2 <= s["compared"] < s["segments"], s
        assert s["single_shooting"]["channels"].keys() == channels.keys()
