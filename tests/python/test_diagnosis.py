"""`eha diagnose`, `eha fit` and `eha improve` against data whose truth is known.

The truths come from scripts/make_datasets.sh, the generator of tests/data/synthetic/ (each file's
first comment line states the same truth; the first test checks that they agree), and from SPEC.md
for the demo measurement (hidden cylinder_coulomb, F_c = 250 N). The limits come from SPEC.md's
sensor noise (helpers.SENSOR_SIGMA): after fitting the right cause, every channel's RMSE against
the measurement is at most 1.2 sigma, and the magnitude is within 10 % of the truth.

The diagnoses run one after the other: each one already uses both cores.
"""

from __future__ import annotations

import functools
import gzip
import re
import shlex
import zipfile
import xml.etree.ElementTree as ET

import pytest

import helpers
from helpers import ROOT, SENSOR_SIGMA, SPEED_FMU, SYNTHETIC_DIR, run_eha_json

MAKE_DATASETS = ROOT / "scripts" / "make_datasets.sh"
DEMO = helpers.MEASURED_DIR / "demo_hidden_effect.csv.gz"

RMSE_LIMIT = 1.2  # times SPEC's sensor sigma of the channel (the brief)
REL_TOL = 0.10  # estimate vs truth (the brief)

# SPEC.md, "How the traces were computed": "The hidden effect is cylinder_coulomb with F_c = 250 N."
DEMO_EFFECT, DEMO_PARAM, DEMO_VALUE = "cylinder_coulomb", "cylinder_coulomb.F_c", 250.0


# ----------------------------------------------------------------------------------------------
# Truths
# ----------------------------------------------------------------------------------------------

def _value(text: str):
    """A truth value as make_datasets.sh writes it: true/false or a number."""
    return text == "true" if text in ("true", "false") else float(text)


@functools.lru_cache(maxsize=None)
def datasets() -> dict:
    """name -> {"seed": int, "truth": {NAME: value}} from the `gen` lines of make_datasets.sh
    (a line may start with the run's DURATION=... STEP=... settings)."""
    out = {}
    for line in MAKE_DATASETS.read_text().splitlines():
        words = shlex.split(line, comments=True)
        while words and re.fullmatch(r"[A-Z_]+=\S*", words[0]):
            words = words[1:]
        if len(words) < 3 or words[0] != "gen" or not words[2].isdigit():
            continue
        truth = {}
        for item in words[3:]:
            name, value = item.split("=", 1)
            truth[name] = _value(value)
        out[words[1]] = {"seed": int(words[2]), "truth": truth}
    assert out, f"no `gen NAME SEED TRUTH...` lines in {MAKE_DATASETS}"
    return out


@functools.lru_cache(maxsize=None)
def effect_magnitudes() -> dict:
    """effect -> its magnitude parameter, from the FMU's vendor annotation (<Effect magnitude=...>)."""
    with zipfile.ZipFile(SPEED_FMU) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    return {e.get("name"): e.get("magnitude") for e in root.iter("Effect")}


def causes(truth: dict) -> list[tuple[str, str]]:
    """The hidden causes of a truth: ("effect", name) for each `NAME.enabled=true`, ("parameter",
    name) for each plant parameter changed."""
    out = []
    for name, value in truth.items():
        if name.endswith(".enabled"):
            if value is True:
                out.append(("effect", name.removesuffix(".enabled")))
        elif "." not in name:
            out.append(("parameter", name))
    return out


def magnitude_truth(kind: str, cause: str, truth: dict) -> tuple[str, float]:
    """(FMI name, true value) of the magnitude parameter of a cause."""
    name = cause if kind == "parameter" else effect_magnitudes()[cause]
    assert name in truth, f"make_datasets.sh gives no value of {name} for {cause}"
    return name, truth[name]


def header_truth(path) -> tuple[dict, int]:
    """The truth and the seed stated by a synthetic file's first comment line."""
    with gzip.open(path, "rt") as f:
        first = f.readline().strip()
    m = re.match(r"# synthetic measurement of .*: truth (.*); excitation seed (\d+)$", first)
    assert m, f"{path.name}: unexpected first line {first!r}"
    text, seed = m.group(1), int(m.group(2))
    if text == "the FMU's defaults":
        return {}, seed
    truth = {}
    for item in text.split(", "):
        name, value = item.split("=", 1)
        truth[name] = _value(value)
    return truth, seed


def _names_by_count(n: int) -> list[str]:
    return sorted(k for k, d in datasets().items() if len(causes(d["truth"])) == n)


SINGLE = _names_by_count(1)
NULL = _names_by_count(0)
DOUBLE = _names_by_count(2)

def _single_params():
    # cylinder_stribeck (stick-slip) was a strict xfail until multiple shooting (docs/diagnosis.md,
    # "Needle-shaped costs"): it passes like every other single cause now.
    for name in SINGLE:
        yield pytest.param(name, id=name)


# ----------------------------------------------------------------------------------------------
# Runs (each at most once per session)
# ----------------------------------------------------------------------------------------------

@functools.lru_cache(maxsize=None)
def diagnose(path) -> dict:
    return run_eha_json("diagnose", "--fmu", SPEED_FMU, "--data", path)


@functools.lru_cache(maxsize=None)
def fit(path, kind: str, cause: str) -> dict:
    flag = "--enable" if kind == "effect" else "--free"
    return run_eha_json("fit", "--fmu", SPEED_FMU, "--data", path, flag, cause)


def rmse_problems(summary: dict, label: str) -> list[str]:
    """Channels whose RMSE exceeds RMSE_LIMIT x SPEC's sigma; a measured channel missing from the
    summary counts as a problem too."""
    channels = summary["channels"]
    problems = []
    if set(channels) != set(SENSOR_SIGMA):
        problems.append(f"{label}: channels {sorted(channels)}, expected {sorted(SENSOR_SIGMA)}")
    for ch, sigma in SENSOR_SIGMA.items():
        if ch in channels and not channels[ch]["rmse"] <= RMSE_LIMIT * sigma:
            problems.append(
                f"{label}: {ch} RMSE {channels[ch]['rmse']:.4g} > {RMSE_LIMIT} x sigma {sigma:g} "
                f"({channels[ch]['rmse'] / sigma:.2f} sigma)"
            )
    return problems


def estimate_problem(parameters: list[dict], name: str, true: float, label: str) -> list[str]:
    values = {p["name"]: p["value"] for p in parameters}
    if name not in values:
        return [f"{label}: {name} was not estimated (parameters: {sorted(values)})"]
    rel = abs(values[name] - true) / abs(true)
    if not rel <= REL_TOL:
        return [f"{label}: {name} = {values[name]:.6g}, truth {true:g} ({100 * rel:.1f} % off)"]
    return []


# ----------------------------------------------------------------------------------------------
# Tests
# ----------------------------------------------------------------------------------------------

def test_datasets_match_their_generator():
    """Every `gen` line has its file, every file its `gen` line, and each file's header states
    the truth and seed that make_datasets.sh gives it (so the truths below are the real ones)."""
    files = {p.name.removesuffix(".csv.gz") for p in SYNTHETIC_DIR.glob("*.csv.gz")}
    assert files == set(datasets()), f"files {sorted(files)} vs make_datasets.sh {sorted(datasets())}"
    for name, d in datasets().items():
        truth, seed = header_truth(SYNTHETIC_DIR / f"{name}.csv.gz")
        assert (truth, seed) == (d["truth"], d["seed"]), name
    assert NULL == ["null"] and len(DOUBLE) == 1 and len(SINGLE) == len(datasets()) - 2


@pytest.mark.parametrize("name", list(_single_params()))
def test_single_cause_is_named_and_fitted(name):
    """diagnose names the hidden cause; fitting it brings every channel to the noise and its
    magnitude to within 10 % of the truth."""
    path = SYNTHETIC_DIR / f"{name}.csv.gz"
    truth = datasets()[name]["truth"]
    [(kind, cause)] = causes(truth)
    problems = []

    d = diagnose(path)
    if d["verdict"] != cause:
        top = ", ".join(f"{c['name']} (cost {c['cost']:.3g})" for c in d["candidates"][:3])
        problems.append(f"verdict {d['verdict']!r}, truth {cause!r}; best candidates: {top}")
    else:
        verdict = next(c for c in d["candidates"] if c["name"] == cause)
        if verdict["kind"] != kind or verdict["significant"] is not True:
            problems.append(f"verdict candidate {verdict}: expected kind {kind!r}, significant")

    f = fit(path, kind, cause)
    problems += rmse_problems(f["after"], f"fit {cause}")
    pname, true = magnitude_truth(kind, cause, truth)
    problems += estimate_problem(f["parameters"], pname, true, f"fit {cause}")
    assert not problems, f"{name}:\n  " + "\n  ".join(problems)


@pytest.mark.parametrize("name", NULL)
def test_nothing_missing_gives_verdict_none(name):
    path = SYNTHETIC_DIR / f"{name}.csv.gz"
    d = diagnose(path)
    significant = [c["name"] for c in d["candidates"] if c["significant"]]
    assert d["verdict"] == "none", f"verdict {d['verdict']!r} (significant: {significant})"
    # the model as it stands already explains the data down to the sensor noise
    problems = rmse_problems(d["baseline"], "baseline")
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize("name", DOUBLE)
def test_two_causes_are_found_by_improve(name):
    """improve: two rounds with a verdict (one per hidden cause), then a round with none; the
    final fit is at the noise and both magnitudes within 10 %."""
    path = SYNTHETIC_DIR / f"{name}.csv.gz"
    truth = datasets()[name]["truth"]
    hidden = causes(truth)
    r = run_eha_json("improve", "--fmu", SPEED_FMU, "--data", path)

    assert sorted(r["verdicts"]) == sorted(c for _, c in hidden), r["verdicts"]
    rounds = [(s["round"], s["verdict"]) for s in r["steps"]]
    assert [v for _, v in rounds] == r["verdicts"] + ["none"], rounds
    assert [k for k, _ in rounds] == list(range(1, len(rounds) + 1)), rounds

    final = r["steps"][-2]  # the last round that fitted something
    problems = rmse_problems(final["after"], "final fit")
    for kind, cause in hidden:
        pname, true = magnitude_truth(kind, cause, truth)
        problems += estimate_problem(final["parameters"], pname, true, "final fit")
        if kind == "effect":
            if r["start_values"].get(f"{cause}.enabled") is not True:
                problems.append(f"start_values lack {cause}.enabled = true: {r['start_values']}")
    for p in final["parameters"]:
        if r["start_values"].get(p["name"]) != p["value"]:
            problems.append(f"start_values[{p['name']}] = {r['start_values'].get(p['name'])}, fit {p['value']}")
    assert not problems, "\n".join(problems)


def test_demo_verdict_is_the_hidden_effect():
    d = diagnose(DEMO)
    assert d["verdict"] == DEMO_EFFECT, [(c["name"], c["cost"]) for c in d["candidates"][:3]]
    assert d["start_values"].get(f"{DEMO_EFFECT}.enabled") is True, d["start_values"]


def test_demo_fit_recovers_the_hidden_magnitude():
    f = fit(DEMO, "effect", DEMO_EFFECT)
    problems = estimate_problem(f["parameters"], DEMO_PARAM, DEMO_VALUE, "fit demo")
    problems += rmse_problems(f["after"], "fit demo")
    assert not problems, "\n".join(problems)


# SPEC's reference traces are noise-free: the noise floor is then the model's own numerical error
# (eha adds the RMS difference between a run at the FMU's tolerance and one at 1e-9). Each effect
# trace has exactly one effect on at its trace value (SPEC.md, "Effects"); the base and torque
# cycles have none.
REFERENCE_TRACES = sorted(p.name for p in (ROOT / "tests/data/traces").glob("*.csv.gz"))


@pytest.mark.parametrize("name", REFERENCE_TRACES)
def test_noise_free_reference_traces_are_diagnosed(name):
    path = ROOT / "tests/data/traces" / name
    fmu = helpers.require_fmu(ROOT / "fmu" / ("eha_crane_torque.fmu" if name.startswith("torque") else "eha_crane.fmu"))
    d = run_eha_json("diagnose", "--fmu", fmu, "--data", path)
    expected = name.removeprefix("effect_").removesuffix(".csv.gz") if name.startswith("effect_") else "none"
    assert d["verdict"] == expected, (d["verdict"], d["baseline"]["cost"], d["candidates"][:3])
