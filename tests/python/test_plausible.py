"""Plausible ranges of the plant's parameters (docs/diagnosis.md, "Plausibility"): a verdict that
moves a parameter outside its range is reported as implausible, and `eha improve` does not apply
it.

Measurements of our own: `eha synth` on eha_crane (4 s of its excitation, seeds 1202 and 1203,
SPEC's sensor noise) with one plant parameter changed from the FMU's start value
(modelDescription/eha_crane.xml, helpers.PLANT_PARAMETERS):
- the relief setting rv_set 3.0e6 -> 3.3e6 Pa, +10 %: plausible by kind (a valve setting, +/- 15 %),
  implausible once the data file states that the valve was calibrated to +/- 5 %;
- the dead volume V_A0 2.0e-4 -> 1.2e-4 m3, -40 %: implausible by kind (a volume, +/- 30 %).
Each diagnosis takes about 2 s.
"""

from __future__ import annotations

import functools

import pytest

from helpers import PLANT_PARAMETERS, SPEED_FMU, run_eha, run_eha_json
from test_cli import assert_refused

RV_SET, RV_TRUTH = PLANT_PARAMETERS["rv_set"], 3.3e6
V_A0, V_TRUTH = PLANT_PARAMETERS["V_A0"], 1.2e-4
CALIBRATED = (0.95 * RV_SET, 1.05 * RV_SET)  # the user's +/- 5 %


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    return tmp_path_factory.mktemp("plausible")


@functools.lru_cache(maxsize=None)
def measurement(workdir, name: str, truth: str, seed: int, comment: str | None = None):
    """eha synth's measurement of the truth; `comment` goes in after synth's first line."""
    path = workdir / f"{name}.csv"
    p = run_eha("synth", "--fmu", SPEED_FMU, "--truth", truth, "--seed", seed, "--duration", 4, "--out", path)
    assert p.returncode == 0, p.stderr
    if comment is not None:
        lines = path.read_text().splitlines()
        path.write_text("\n".join([lines[0], comment, *lines[1:]]) + "\n")
    return path


def relief(workdir, stated: bool):
    comment = f"# plausible: rv_set={CALIBRATED[0]}:{CALIBRATED[1]}" if stated else None
    return measurement(workdir, "rv_stated" if stated else "rv", f"rv_set={RV_TRUTH}", 1202, comment)


def test_a_ten_percent_valve_setting_is_plausible_by_kind(workdir):
    r = run_eha_json("improve", "--fmu", SPEED_FMU, "--data", relief(workdir, False))
    assert r["verdicts"] == ["rv_set"] and r["implausible"] == [], r
    assert r["start_values"]["rv_set"] == pytest.approx(RV_TRUTH, rel=0.01)


def test_a_verdict_outside_the_stated_range_is_implausible_and_not_applied(workdir):
    data = relief(workdir, True)
    d = run_eha_json("diagnose", "--fmu", SPEED_FMU, "--data", data)
    assert d["verdict"] == "rv_set", d["verdict"]
    (i,) = d["verdict_implausible"]
    assert i["name"] == "rv_set" and i["value"] == pytest.approx(RV_TRUTH, rel=0.01)
    assert (i["lo"], i["hi"], i["nominal"]) == pytest.approx((*CALIBRATED, RV_SET))
    assert i["basis"] == f"{data}:2:14", i  # the file's statement, at its line and column
    assert d["candidates"][0]["implausible"] == d["verdict_implausible"]

    out, report = workdir / "improved.fmu", workdir / "r.html"
    p = run_eha("improve", "--fmu", SPEED_FMU, "--data", data, "--write-fmu", out, "--report", report)
    assert p.returncode == 0, p.stderr
    # In bar, as engineers read it: 33 bar against 28.5 .. 31.5 bar.
    assert "implausible" in p.stderr and "rv_set = 33" in p.stderr and "28.5 .. 31.5 bar" in p.stderr, p.stderr
    assert "found in the plant: nothing" in p.stderr and "outside its plausible range" in report.read_text()
    r = run_eha_json("improve", "--fmu", SPEED_FMU, "--data", data)
    assert r["verdicts"] == [] and [s["verdict"] for s in r["steps"]] == ["rv_set"], r
    assert "after" not in r["steps"][0] and "rv_set" not in r["start_values"], r  # not applied
    assert [i["name"] for i in r["steps"][0]["implausible"]] == ["rv_set"] == [i["name"] for i in r["implausible"]]


def test_the_command_line_overrides_the_file(workdir):
    # The file's +/- 5 % widened on the command line (open above): applied again.
    d = run_eha_json("diagnose", "--fmu", SPEED_FMU, "--data", relief(workdir, True),
                     "--plausible", f"rv_set={0.9 * RV_SET}:")
    assert d["verdict"] == "rv_set" and d["verdict_implausible"] == [], d["verdict_implausible"]


def test_a_volume_off_by_forty_percent_is_implausible_by_kind(workdir):
    data = measurement(workdir, "va", f"V_A0={V_TRUTH}", 1203)
    r = run_eha_json("improve", "--fmu", SPEED_FMU, "--data", data)
    assert r["verdicts"] == [] and [s["verdict"] for s in r["steps"]] == ["V_A0"], r
    (i,) = r["implausible"]
    assert (i["name"], i["kind"]) == ("V_A0", "volume") and i["value"] == pytest.approx(V_TRUTH, rel=0.05)
    assert (i["lo"], i["hi"]) == pytest.approx((0.7 * V_A0, 1.3 * V_A0))


def test_bad_ranges_are_refused_where_they_were_given(workdir, tmp_path):
    data = tmp_path / "bad.csv"
    data.write_text(relief(workdir, False).read_text().replace(
        "\n", "\n# plausible: rv_set=2e6:4e6, no_such=1:2\n", 1))
    p = run_eha("diagnose", "--fmu", SPEED_FMU, "--data", data, "--report", tmp_path / "r.html")
    assert_refused(p, tmp_path, {data.name}, f"{data}:2:30:", "no_such")
    p = run_eha("improve", "--fmu", SPEED_FMU, "--data", relief(workdir, False),
                "--plausible", "rv_set=4e6:2e6", "--write-fmu", tmp_path / "x.fmu")
    assert_refused(p, tmp_path, {data.name}, "--plausible rv_set=4e6:2e6", "LO is above HI")
    p = run_eha("synth", "--fmu", SPEED_FMU, "--plausible", "rv_set=1:2", "--out", tmp_path / "s.csv")
    assert_refused(p, tmp_path, {data.name}, None, "--plausible")
