"""The diagnosis' speed-ups change nothing it finds (docs/diagnosis.md, "Speed").

- The speculation in Levenberg-Marquardt (src/tools/fit.rs, `Problem::fit_on`): a trial point
  runs in one batch with what may be needed next, one run per idle worker beside it: the
  Jacobian's plant columns at the trial point, or the trial points of stronger damping after it.
  With one worker it never speculates; with two or three it does. The runs are deterministic, so
  a fit must give the same values, cost, intervals, iterations and trial points to the last bit
  whatever the number of workers; only its count of FMU runs differs, which shows that the
  speculation did happen.
- The look-alike refits side by side (src/tools/diagnosis.rs, each in a thread of its own on the
  shared pool, src/tools/pool.rs): the diagnosis' JSON must be the same byte for byte with one
  worker (one refit after the other, no speculation) and with two.

The measurements are made here with `eha synth` (its own excitation, seeds and truths chosen
here, its default noise by unit), short (3-4 s at 5 ms) to keep CI lean.
"""

from __future__ import annotations

import re

import pytest

from helpers import FMU_DIR, run_eha

FIT_LINE = re.compile(r"fit: cost (\S+) after (\d+) iterations, (\d+) trial points \((\d+) FMU runs\)")


def synth(tmp_path, fmu, name, *args):
    out = tmp_path / f"{name}.csv"
    p = run_eha("synth", "--fmu", fmu, "--step", 0.005, "--out", out, *args)
    assert p.returncode == 0, p.stderr
    return out


def run(*args):
    p = run_eha(*args, "--json")
    assert p.returncode == 0, p.stderr
    return p.stdout, p.stderr


@pytest.mark.parametrize(
    "free",
    [
        [],  # one plant column
        ["--free", "b_visc"],  # two: with two workers only the trials after a rejection fit beside
    ],
)
def test_a_fit_is_the_same_to_the_last_bit_with_and_without_speculation(tmp_path, free):
    fmu = FMU_DIR / "eha_crane.fmu"
    # Coulomb friction of 300 N on the rod: the demo's kind of hidden effect (SPEC), a magnitude
    # well above what 4 s of synth's default noise can hide.
    data = synth(
        tmp_path, fmu, "coulomb", "--duration", 4, "--seed", 11,
        "--truth", "cylinder_coulomb.enabled=true", "--truth", "cylinder_coulomb.F_c=300",
    )
    outs = {}
    for w in (1, 2, 3):
        stdout, stderr = run("fit", "--fmu", fmu, "--data", data, "--enable", "cylinder_coulomb", *free,
                             "--workers", w)
        lines = FIT_LINE.findall(stderr)
        assert len(lines) == 1, stderr
        cost, iterations, trials, runs = lines[0]
        outs[w] = (stdout, cost, int(iterations), int(trials), int(runs))
    base = outs[1]
    assert base[2] >= 2, "the fit took a single iteration: nothing to speculate on"
    for w in (2, 3):
        stdout, cost, iterations, trials, runs = outs[w]
        # The JSON holds the fitted values, their intervals (from the last Jacobian) and the
        # errors after the fit, printed to round-trip every bit.
        assert stdout == base[0], f"--workers {w} fits other values than --workers 1"
        assert (cost, iterations, trials) == base[1:4]
        assert runs > base[4], f"--workers {w} did not speculate ({runs} runs, as many as without)"


def test_diagnosis_with_parallel_look_alike_refits_is_the_same_as_one_after_the_other(tmp_path):
    fmu = FMU_DIR / "ddh.fmu"
    # Issue 11's defect: pump B's laminar leak at 3e-12 m3/(s Pa) (the preset has it off), whose
    # look-alikes are the other leaks across the same two nodes.
    data = synth(
        tmp_path, fmu, "ddh_leak", "--duration", 3, "--seed", 7,
        "--range", "drive.speed=-40:40", "--range", "cylinder.load_force=-400:400",
        "--truth", "pump_B.leak_laminar.enabled=true", "--truth", "pump_B.leak_laminar.K=3e-12",
    )
    one, err1 = run("diagnose", "--fmu", fmu, "--data", data, "--workers", 1)
    two, err2 = run("diagnose", "--fmu", fmu, "--data", data, "--workers", 2)
    # The case must exercise the parallel refits: several look-alikes refitted at once.
    assert err2.count("which looks like") >= 2, err2
    assert two == one
