"""The measurement model (issue 15): instruments that blame themselves, not the physics.

Every measurement here is made by the test itself: the speed-driven FMU's clean outputs on the
excitation of `eha synth --seed N` (run by `eha simulate`, so with the FMU's defaults or a truth
of the test's), then an instrument applied in numpy (an offset, a gain, a first-order lag solved
exactly for a linear input, a delay of whole samples) and a noise of the test's: SPEC's white
sensor noise (helpers.SENSOR_SIGMA), AR(1) noise or noise averaged over a boxcar. The seeds,
excitations, magnitudes and noises are none of the committed datasets'.

Limits: the verdict is the artefact (or the hidden effect); an estimate is within 10 % of its
truth, a gain within 10 % of its deviation from 1 (the brief).

The diagnoses run one after the other: each one already uses both cores.
"""

from __future__ import annotations

import functools
import json
import zipfile
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import helpers
from helpers import MEASURED_CHANNELS, SENSOR_SIGMA, SPEED_FMU, run_eha, run_eha_json

REL_TOL = 0.10
COLUMNS = ["time", "motor_speed", "load_force", *MEASURED_CHANNELS]
DURATION = 12.0


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    return tmp_path_factory.mktemp("sensors")


@functools.lru_cache(maxsize=None)
def _clean(tmp, seed, truth_items):
    return helpers.clean_run(tmp, seed, DURATION, dict(truth_items))


def measure(tmp, name, seed, *, truth=None, offset=None, gain=None, tau=None, delay=0.0,
            noise="white", comments=()):
    """A measurement file: the plant under `truth`, seen through the instrument (per channel
    offset / gain / tau dicts, a delay in s for every channel) with noise of `noise`."""
    s = dict(_clean(tmp, seed, tuple(sorted((truth or {}).items()))))
    t = s["time"]
    rng = np.random.default_rng(seed + 1000)
    out = {c: s[c] for c in ["time", "motor_speed", "load_force"]}
    shift = int(round(delay / 1e-3))
    for c in MEASURED_CHANNELS:
        y = s[c].copy()
        if shift:
            y = np.concatenate([np.full(shift, y[0]), y[:-shift]])
        if tau and c in tau:
            y = helpers.first_order_lag(t, y, tau[c])
        y = (offset or {}).get(c, 0.0) + (gain or {}).get(c, 1.0) * y
        out[c] = y + helpers.noise(noise, len(t), SENSOR_SIGMA[c], rng)
    return helpers.write_measurement(tmp / f"{name}.csv", out, COLUMNS, comments=comments)


@functools.lru_cache(maxsize=None)
def diagnose(path, *extra):
    return run_eha_json("diagnose", "--fmu", SPEED_FMU, "--data", path, *extra)


def within(value, truth, tol=REL_TOL):
    return abs(value - truth) <= tol * abs(truth)


# ----------------------------------------------------------------------------------------------
# Each artefact alone, on a clean plant: the verdict is that sensor, no plant parameter changes
# ----------------------------------------------------------------------------------------------

# name: (seed, instrument, the verdict, its parameter, the truth to compare with (a gain's: its
# deviation from 1))
ALONE = {
    "p_A_offset": (301, {"offset": {"p_A": 0.5e5}}, "sensor.p_A.offset", 0.5e5),  # 0.5 bar high
    "torque_gain": (302, {"gain": {"motor_torque": 1.03}}, "sensor.motor_torque.gain", 0.03),  # 3 % high
    "p_B_lag": (303, {"tau": {"p_B": 5e-3}}, "sensor.p_B.tau", 5e-3),  # 5 ms lag
    "delay": (304, {"delay": 3e-3}, "sensor.delay", 3e-3),  # every channel 3 ms late
    "x_rod_offset": (305, {"offset": {"x_rod": -1e-3}}, "sensor.x_rod.offset", -1e-3),  # 1 mm low
}


@pytest.mark.parametrize("name", ALONE)
def test_an_artefact_alone_is_the_instruments(name, work):
    seed, instrument, sensor, truth = ALONE[name]
    d = diagnose(measure(work, name, seed, **instrument))
    top = [(c["name"], round(c["cost"], 3), c["significant"]) for c in d["candidates"][:4]]
    assert d["verdict"] == sensor, top
    assert d["verdict_belongs_to"] == "instrument"
    [c] = [c for c in d["candidates"] if c["name"] == sensor]
    assert c["kind"] == "sensor" and c["significant"] is True, c
    value = d["sensors"][sensor]
    got = value - 1.0 if sensor.endswith(".gain") else value
    assert within(got, truth), (sensor, value, truth)
    # the plant as it stands: no start value changed
    assert d["start_values"] == {}, d["start_values"]
    assert c["cost"] < 1.1, c


def test_an_x_rod_offset_and_a_wrong_x0_are_near_alike(work):
    """A small x_rod offset (0.3 mm, 15 sigma) does nearly what a wrong initial position x0 does
    (x0 also moves the chamber volumes): x0 is the best plant candidate and explains nearly all
    of it, and the verdict is still the instrument's, which explains it down to the noise."""
    d = diagnose(measure(work, "x_rod_offset_small", 306, offset={"x_rod": 3e-4}))
    assert d["verdict"] == "sensor.x_rod.offset", [(c["name"], c["cost"]) for c in d["candidates"][:3]]
    plant = [c for c in d["candidates"] if c["kind"] != "sensor"]
    assert plant[0]["name"] == "x0" and plant[0]["explained"] > 0.9, plant[:2]


# ----------------------------------------------------------------------------------------------
# An artefact with a physical effect: both found within two rounds of improve
# ----------------------------------------------------------------------------------------------

# name: (seed, truth, instrument, the effect and its magnitude parameter, the sensor and its truth)
WITH_EFFECT = {
    # the case: real Coulomb friction of 250 N plus the p_A transmitter 0.5 bar high
    "coulomb_and_p_A_offset": (311, {"cylinder_coulomb.enabled": True, "cylinder_coulomb.F_c": 250.0},
                               {"offset": {"p_A": 0.5e5}}, "cylinder_coulomb", "cylinder_coulomb.F_c",
                               "sensor.p_A.offset", 0.5e5),
    "leakage_and_torque_gain": (312, {"cross_piston_leakage.enabled": True, "cross_piston_leakage.K_i": 3e-12},
                                {"gain": {"motor_torque": 1.03}}, "cross_piston_leakage",
                                "cross_piston_leakage.K_i", "sensor.motor_torque.gain", 0.03),
    "pump_friction_and_delay": (313, {"pump_coulomb_torque.enabled": True, "pump_coulomb_torque.T_c": 0.4},
                                {"delay": 3e-3}, "pump_coulomb_torque", "pump_coulomb_torque.T_c",
                                "sensor.delay", 3e-3),
}


@pytest.mark.parametrize("name", WITH_EFFECT)
def test_an_artefact_and_an_effect_are_both_found(name, work):
    seed, truth, instrument, effect, param, sensor, sensor_truth = WITH_EFFECT[name]
    path = measure(work, name, seed, truth=truth, **instrument)
    r = run_eha_json("improve", "--fmu", SPEED_FMU, "--data", path, "--max-rounds", "3")
    found = r["verdicts"][:2]
    assert sorted(found) == sorted([effect, sensor]), [(s["round"], s["verdict"]) for s in r["steps"]]
    fitted = {p["name"]: p["value"] for p in r["steps"][1]["parameters"]}
    assert within(fitted[param], truth[param]), (param, fitted[param], truth[param])
    got = fitted[sensor] - 1.0 if sensor.endswith(".gain") else fitted[sensor]
    assert within(got, sensor_truth), (sensor, fitted[sensor], sensor_truth)
    # the plant got the effect, the instrument the artefact, and nothing else changed
    assert r["sensors"] == {sensor: fitted[sensor]}, r["sensors"]
    plant = {k for k in r["start_values"] if not k.startswith(effect + ".")}
    assert plant == set(), r["start_values"]


# ----------------------------------------------------------------------------------------------
# Nulls: a clean plant through ideal instruments, with white, coloured and averaged noise
# ----------------------------------------------------------------------------------------------

NULLS = {"white": (321, "white"), "ar1": (322, "ar1:0.9"), "boxcar": (323, "boxcar:10")}


@pytest.mark.parametrize("name", NULLS)
def test_a_clean_plant_gives_none_whatever_the_noise(name, work):
    seed, kind = NULLS[name]
    d = diagnose(measure(work, f"null_{name}", seed, noise=kind))
    significant = [c["name"] for c in d["candidates"] if c["significant"]]
    assert d["verdict"] == "none", significant
    # the noise floor is the noise's, coloured or not: the cost of the model as it stands is ~1
    assert 0.85 < d["baseline"]["cost"] < 1.15, (d["baseline"]["cost"], d["noise"])
    for ch, sigma in d["noise"].items():
        assert 0.9 < sigma / SENSOR_SIGMA[ch] < 1.1, (ch, sigma, d["noise_basis"][ch])
    if kind != "white":
        assert all("coloured" in b for b in d["noise_basis"].values()), d["noise_basis"]


# ----------------------------------------------------------------------------------------------
# Two files: the plant shared, the offsets per file
# ----------------------------------------------------------------------------------------------

def test_two_files_with_their_own_offsets_and_one_shared_effect(work):
    truth = {"cylinder_coulomb.enabled": True, "cylinder_coulomb.F_c": 300.0}
    a = measure(work, "two_a", 331, truth=truth, offset={"p_A": 0.4e5})
    b = measure(work, "two_b", 332, truth=truth, offset={"p_A": -0.3e5})
    r = run_eha_json("improve", "--fmu", SPEED_FMU, "--data", a, "--data", b, "--max-rounds", "3")
    assert sorted(r["verdicts"][:2]) == ["cylinder_coulomb", "sensor.p_A.offset"], r["verdicts"]
    fitted = {p["name"]: p["value"] for p in r["steps"][1]["parameters"]}
    assert within(fitted["cylinder_coulomb.F_c"], 300.0), fitted
    assert within(fitted["sensor.p_A.offset@1"], 0.4e5) and within(fitted["sensor.p_A.offset@2"], -0.3e5), fitted
    assert set(r["sensors"]) == {"sensor.p_A.offset@1", "sensor.p_A.offset@2"}, r["sensors"]
    # the channel errors per file
    after = r["steps"][1]["after"]
    assert [f["file"] for f in after["files"]] == [str(a), str(b)]
    for f in after["files"]:
        for ch, sigma in SENSOR_SIGMA.items():
            assert f["channels"][ch]["rmse"] < 1.2 * sigma, (f["file"], ch, f["channels"][ch])
    assert set(after["channels"]) == {f"{ch}@{k}" for ch in SENSOR_SIGMA for k in (1, 2)}


# ----------------------------------------------------------------------------------------------
# What is known about the instruments can be given; fit frees sensors by name
# ----------------------------------------------------------------------------------------------

def compare_cost(path, *extra):
    return run_eha_json("compare", "--fmu", SPEED_FMU, "--data", path, *extra)["cost"]


def test_a_known_sensor_is_given_by_option_or_in_the_file(work):
    seed, instrument, *_ = ALONE["p_A_offset"]
    path = measure(work, "p_A_offset", seed, **instrument)
    assert compare_cost(path) > 10
    assert compare_cost(path, "--sensor", "sensor.p_A.offset=50000") < 1.1
    stated = measure(work, "p_A_offset_stated", seed, **instrument,
                     comments=["a transmitter calibrated 0.5 bar high", "sensor: sensor.p_A.offset=50000"])
    assert compare_cost(stated) < 1.1
    # given, it is no candidate, and nothing else is wrong
    d = diagnose(stated)
    assert d["verdict"] == "none" and not any(c["name"] == "sensor.p_A.offset" for c in d["candidates"]), d["verdict"]


def test_fit_frees_a_sensor_and_writes_the_plant_alone(work, tmp_path):
    seed, instrument, *_ = ALONE["torque_gain"]
    path = measure(work, "torque_gain", seed, **instrument)
    out = tmp_path / "plant.fmu"
    f = run_eha_json("fit", "--fmu", SPEED_FMU, "--data", path, "--free", "sensor.motor_torque.gain",
                     "--write-fmu", out)
    [p] = f["parameters"]
    assert p["name"] == "sensor.motor_torque.gain" and within(p["value"] - 1.0, 0.03), p
    assert p["ci95"][0] < p["value"] < p["ci95"][1]
    assert f["sensors"] == {"sensor.motor_torque.gain": p["value"]} and f["start_values"] == {}, f
    # the FMU written is the plant: its start values are the original's
    with zipfile.ZipFile(SPEED_FMU) as z0, zipfile.ZipFile(out) as z1:
        starts = [{v.get("name"): [c.get("start") for c in v] for v in ET.fromstring(z.read("modelDescription.xml")).iter("ScalarVariable")}
                  for z in (z0, z1)]
    assert starts[0] == starts[1]


def test_bad_sensor_names_are_refused(work):
    seed, instrument, *_ = ALONE["p_A_offset"]
    path = measure(work, "p_A_offset", seed, **instrument)
    for args, word in [
        (["--sensor", "sensor.p_A.bias=1"], "bias"),
        (["--sensor", "sensor.p_Z.offset=1"], "p_Z"),
        (["--sensor", "sensor.p_A.offset@2=1"], "data files"),
    ]:
        p = run_eha("compare", "--fmu", SPEED_FMU, "--data", path, *args, "--json")
        assert p.returncode == 2 and word in p.stderr and p.stdout == "", (args, p.stderr)
    bad = measure(work, "bad_sensor_line", 301, comments=["sensor: sensor.p_A.gain=-1"])
    p = run_eha("compare", "--fmu", SPEED_FMU, "--data", bad, "--json")
    assert p.returncode == 2 and f"{bad}:1:11:" in p.stderr and "gain" in p.stderr, p.stderr


# ----------------------------------------------------------------------------------------------
# Data as the acquisition system wrote it: its own column names and units
# ----------------------------------------------------------------------------------------------

# FMU name: (column, unit, factor to SI: value_SI = factor * value + offset)
DAQ = {
    "time": ("t_ms", "ms", 1e-3, 0.0),
    "motor_speed": ("n_rpm", "rpm", 2 * np.pi / 60, 0.0),
    "load_force": ("F_kN", "kN", 1e3, 0.0),
    "x_rod": ("x_mm", "mm", 1e-3, 0.0),
    "p_A": ("pA_bar", "bar", 1e5, 0.0),
    "p_B": ("pB_kPa", "kPa", 1e3, 0.0),
    "p_R": ("pR_psi", "psi", 6894.757293168361, 0.0),  # 1 psi, exact by definition
    "motor_torque": ("T_Nm", "N m", 1.0, 0.0),
}


def daq_file(work, name, comments):
    """The null measurement of seed 321 as a DAQ writes it: its column names, its units."""
    if not (work / "null_white.csv").exists():
        measure(work, "null_white", 321)
    si = helpers.read_csv_columns(work / "null_white.csv")
    daq = {DAQ[c][0]: (si[c] - DAQ[c][3]) / DAQ[c][2] for c in COLUMNS}
    return helpers.write_measurement(work / f"{name}.csv", daq, [DAQ[c][0] for c in COLUMNS], comments=comments)


def test_a_daq_export_reads_as_the_si_file(work):
    measure(work, "null_white", 321)
    reference = run_eha_json("compare", "--fmu", SPEED_FMU, "--data", work / "null_white.csv")
    columns = ", ".join(f"{c}={DAQ[c][0]}" for c in COLUMNS)
    units = ", ".join(f"{DAQ[c][0]}={DAQ[c][1]}" for c in COLUMNS)
    stated = daq_file(work, "daq_stated", [f"columns: {columns}", f"units: {units}"])
    by_comment = run_eha_json("compare", "--fmu", SPEED_FMU, "--data", stated)
    plain = daq_file(work, "daq_plain", [])
    opts = [a for c in COLUMNS for a in ("--column", f"{c}={DAQ[c][0]}", "--unit", f"{DAQ[c][0]}={DAQ[c][1]}")]
    by_option = run_eha_json("compare", "--fmu", SPEED_FMU, "--data", plain, *opts)
    for got in (by_comment, by_option):
        # outputs keep SI and the FMU's names
        assert set(got["channels"]) == set(reference["channels"]) == set(MEASURED_CHANNELS)
        assert got["cost"] == pytest.approx(reference["cost"], rel=1e-6)
        for ch in MEASURED_CHANNELS:
            assert got["channels"][ch]["rmse"] == pytest.approx(reference["channels"][ch]["rmse"], rel=1e-6)


def test_daq_mistakes_are_refused_at_their_line_and_column(work):
    cases = [
        # an unknown unit in the units line: at the item
        (["columns: p_A=pA_bar", "units: pA_bar=bars"], 2, 10, "bars"),
        # a mapped column that is missing: at the item
        (["columns: time=t_ms, p_A=pA_psi"], 1, 23, "pA_psi"),
        # a unit of the wrong kind for its variable
        (["columns: x_rod=x_mm, time=t_ms", "units: x_mm=bar"], 2, 10, "bar converts to Pa"),
    ]
    for comments, line, column, word in cases:
        path = daq_file(work, "daq_bad", comments)
        p = run_eha("compare", "--fmu", SPEED_FMU, "--data", path, "--json")
        assert p.returncode == 2 and p.stdout == "", p.stderr
        assert f"{path}:{line}:{column}:" in p.stderr and word in p.stderr, (comments, p.stderr)
    plain = daq_file(work, "daq_plain", [])
    p = run_eha("compare", "--fmu", SPEED_FMU, "--data", plain, "--unit", "x_mm=furlong", "--json")
    assert p.returncode == 2 and "--unit x_mm=furlong" in p.stderr and "unknown unit" in p.stderr, p.stderr


def test_simulate_reads_a_daq_export_too(work, tmp_path):
    plain = daq_file(work, "daq_plain", [])
    opts = [a for c in ["time", "motor_speed", "load_force"]
            for a in ("--column", f"{c}={DAQ[c][0]}", "--unit", f"{DAQ[c][0]}={DAQ[c][1]}")]
    out = tmp_path / "out.csv"
    p = run_eha("simulate", "--fmu", SPEED_FMU, "--input", plain, "--out", out, *opts)
    assert p.returncode == 0, p.stderr
    got = helpers.read_csv_columns(out)
    ref = helpers.read_csv_columns(work / "null_white.csv")
    # the output keeps SI and the FMU's names
    assert np.allclose(got["time"], ref["time"], rtol=0, atol=1e-9)
    assert np.allclose(got["load_force"], ref["load_force"], rtol=1e-9, atol=1e-6)
    assert "x_rod" in got and "pA_bar" not in got


def test_several_files_compare_per_file_and_report_each(work, tmp_path):
    a = measure(work, "p_A_offset", *[ALONE["p_A_offset"][0]], **ALONE["p_A_offset"][1])
    b = measure(work, "null_white", 321)
    report = tmp_path / "r.html"
    c = run_eha_json("compare", "--fmu", SPEED_FMU, "--data", a, "--data", b, "--report", report)
    costs = [f["cost"] for f in c["per_file"]]
    assert [f["file"] for f in c["per_file"]] == [str(a), str(b)]
    assert costs[0] > 10 and costs[1] < 1.15, costs
    assert c["cost"] == pytest.approx(sum(costs) / 2, rel=1e-9)
    assert {"regimes", "worst_windows"} <= set(c["per_file"][0])
    text = report.read_text()
    for k, f in ((1, a), (2, b)):
        assert f"<h2>Measured and model (file {k}: {f})</h2>" in text
    # sensors given for one file only
    c = run_eha_json("compare", "--fmu", SPEED_FMU, "--data", a, "--data", b,
                     "--sensor", "sensor.p_A.offset@1=50000")
    assert all(f["cost"] < 1.15 for f in c["per_file"]), [f["cost"] for f in c["per_file"]]
