"""Every tool on every FMU (issue 11): `synth`, `diagnose` and `fit` on each preset FMU and on one
`eha build` makes from a description written here, under the FMU's own channel names, with the
candidates of any FMU (every effect that is off, every fitted parameter of an effect that is on,
every physical parameter of the components and the oil).

For each plant, measurements of our own (a cycle written here or synth's own excitation with
ranges chosen here, our own noise sigmas, seeds): an effect the description never declared, a
changed parameter of a declared term, an effect of the oil, and a null case. Each must give the
right verdict (the cause is the verdict, or a member of the confounded group the verdict names),
a fit of the cause whose RMSE is at most 1.2 times the noise sigma on every channel, and an
estimate within 10 % of the truth (the brief). The null case must give `none`.

The noise is given to diagnose and fit (`--sigma`, as a user with the instruments' data sheets
would): at 5 ms sampling the estimate from the residual takes a servo's fast misfit for noise.

The truths' magnitudes are chosen from each plant's own scale (stated beside each case): large
enough to matter beyond the noise over a few seconds, small enough to be a plausible defect.
The runs are short (3-4 s at 5 ms) to keep CI lean; each diagnosis already uses both cores.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np
import pytest

import helpers
from helpers import FMU_DIR, run_eha, run_eha_json

RMSE_LIMIT = 1.2  # times the noise sigma of the channel (the brief)
REL_TOL = 0.10  # estimate vs truth (the brief)
STEP = 0.005  # s: sampling of every measurement here (the plants' slowest dynamics are > 20 ms)


# ----------------------------------------------------------------------------------------------
# Cycles of our own: smooth random levels with cosine ramps (not synth's smoothstep excitation)
# ----------------------------------------------------------------------------------------------

def levels(seed: int, t: np.ndarray, lo: float, hi: float, rest: float, hold=(0.4, 0.9), ramp=0.2):
    """Levels drawn uniformly in [lo, hi], each held `hold` s, with a cosine ramp of `ramp` s
    between them, from `rest` at t = 0."""
    rng = np.random.default_rng(seed)
    corners = [(0.0, rest)]
    tc = 0.3
    while tc < t[-1]:
        corners.append((tc, rng.uniform(lo, hi)))
        tc += rng.uniform(*hold)
    out = np.empty_like(t)
    for i, ti in enumerate(t):
        j = max(k for k, (tk, _) in enumerate(corners) if tk <= ti)
        prev = corners[j - 1][1] if j > 0 else rest
        s = min(1.0, (ti - corners[j][0]) / ramp)
        out[i] = prev + (corners[j][1] - prev) * 0.5 * (1 - math.cos(math.pi * s))
    return out


def there_and_back(seed: int, t: np.ndarray, amp: float, hold=(0.3, 0.6), ramp=0.15):
    """A rate (speed) that moves out and back by the same integral: +a for a while, rest, -a for
    as long, rest; a drawn in [0.3, 1] amp, either sign first. What it drives returns."""
    rng = np.random.default_rng(seed)
    out = np.zeros_like(t)
    tc = 0.2
    while tc < t[-1]:
        a = amp * rng.uniform(0.3, 1.0) * rng.choice([-1.0, 1.0])
        h = rng.uniform(*hold)
        for sign in (1.0, -1.0):
            m = (t >= tc) & (t < tc + h + ramp)
            s = t[m] - tc
            up = np.clip(s / ramp, 0, 1)
            down = np.clip((tc + h + ramp - t[m]) / ramp, 0, 1)
            out[m] += sign * a * 0.25 * (1 - np.cos(np.pi * up)) * (1 - np.cos(np.pi * down))
            tc += h + ramp + rng.uniform(0.1, 0.3)
    return out


def write_cycle(path, columns: dict) -> None:
    names = list(columns)
    data = np.column_stack([columns[n] for n in names])
    np.savetxt(path, data, delimiter=",", header=",".join(names), comments="", fmt="%.9g")


def grid(duration: float) -> np.ndarray:
    return np.round(np.arange(0.0, duration + STEP / 2, STEP), 9)


def cycle_eha_vane(path):
    # Position servo of a 0.2 m jack from 0.1 m: set points within +/- 30 mm, loads up to 6 kN
    # (the 50 mm piston at 200 bar holds 39 kN).
    t = grid(3.0)
    write_cycle(path, {"time": t, "servo.x_ref": levels(11, t, 0.07, 0.13, 0.1),
                       "jack.load_force": levels(12, t, -6000.0, 6000.0, 0.0)})


def cycle_hst(path):
    # The thesis's pump at 1500 rpm (reached over 0.5 s), its displacement moved between 20 and
    # 100 %, a load torque on the flywheel up to 8 N m (the motor's 10.55 cm3/rev at 50 bar: 8.4).
    t = grid(3.0)
    speed = 1500 * math.pi / 30 * np.clip(t / 0.5, 0, 1)
    write_cycle(path, {"time": t, "drive.speed": speed, "pump.fraction": levels(21, t, 0.2, 1.0, 0.5),
                       "flywheel.load_torque": levels(22, t, 0.0, 8.0, 2.0)})


def cycle_loader_lift(path):
    # The lift cylinder from its 0.2 m start within +/- 40 mm, the load-holding valves open, the
    # bucket's 50 kN varied by +/- 10 kN.
    t = grid(3.0)
    x = levels(31, t, 0.16, 0.24, 0.2, hold=(0.6, 1.0), ramp=0.4)
    one = np.ones_like(t)
    write_cycle(path, {"time": t, "drive.x_ref": x, "drive.v_ref": 0 * t, "drive.lhv_command": one,
                       "cylinder.load_force": levels(32, t, 40e3, 60e3, 50e3),
                       "lhv_A.command": one, "lhv_A.x_ref": x, "lhv_B.command": one, "lhv_B.x_ref": x})


def cycle_ddh(path):
    # The motor at up to 40 rad/s (the pumps at 27 rad/s lift the rod at about 0.035 m/s), out
    # and back so the boom returns; a load on the rod of +/- 400 N on top of the boom's weight.
    t = grid(4.0)
    write_cycle(path, {"time": t, "drive.speed": there_and_back(41, t, 40.0),
                       "cylinder.load_force": levels(42, t, -400.0, 400.0, 0.0), "acc_valve.command": 1 + 0 * t})


# The plant of a description written here (not a preset): a speed-driven 8 cm3/rev pump between
# the two chambers of a balanced 50/28x300 cylinder with a 200 kg mass, make-up check valves and
# relief valves to a small accumulator.
CUSTOM_TOML = """
[plant]
name = "test_eha"
description = "Test plant of test_every_fmu.py: speed-driven pump, balanced cylinder with a mass, accumulator reservoir"
stop_time = 10.0

[fluid]
beta_oil = 1.2e9

[components.drive]
type = "speed_drive"

[components.pump]
type = "pump"
D = 8e-6
[components.pump.terms.leak_laminar]
K = 8e-13

[components.cylinder]
type = "cylinder"
d_piston = 0.050
d_rod = 0.028
d_rod_a = 0.028
stroke = 0.3
V_a0 = 1.5e-4
V_b0 = 1.5e-4
mass = 200.0
x0 = 0.15

[components.accumulator]
type = "accumulator"
V_gas = 0.5e-3
p_pre = 3e5

[components.check_A]
type = "check_valve"
p_crack = 0.5e5

[components.check_B]
type = "check_valve"
p_crack = 0.5e5

[components.relief_A]
type = "relief_valve"
p_set = 100e5

[components.relief_B]
type = "relief_valve"
p_set = 100e5

[[connect]]
name = "A"
ports = ["pump.b", "cylinder.a", "check_A.b", "relief_A.a"]
p0 = 8e5

[[connect]]
name = "B"
ports = ["pump.a", "cylinder.b", "check_B.b", "relief_B.a"]
p0 = 8e5

[[connect]]
name = "R"
ports = ["accumulator.a", "check_A.a", "check_B.a", "relief_A.b", "relief_B.b"]
volume = 1e-5
p0 = 8e5

[[connect]]
name = "shaft"
ports = ["drive.shaft", "pump.shaft"]
"""


# ----------------------------------------------------------------------------------------------
# Plants and cases
# ----------------------------------------------------------------------------------------------

@dataclass
class Case:
    label: str
    truth: dict
    # ("effect", name) to --enable, ("parameter", name) to --free, or None for the null case.
    cause: tuple | None = None
    magnitude: str | None = None  # the estimated parameter checked against the truth
    xfail: str | None = None

    @property
    def value(self):
        return self.truth[self.magnitude]


def effect(name, param, value, **kw):
    return Case("undeclared effect", {f"{name}.enabled": "true", f"{name}.{param}": value},
                ("effect", name), f"{name}.{param}", **kw)


def changed(name, value, label="changed parameter of a declared term", **kw):
    return Case(label, {name: value}, ("parameter", name), name, **kw)


def air(x0, **kw):
    return Case("oil effect", {"fluid.entrained_air.enabled": "true", "fluid.entrained_air.X0": x0},
                ("effect", "fluid.entrained_air"), "fluid.entrained_air.X0", **kw)


NULL = Case("null", {})


@dataclass
class Plant:
    name: str
    # Synth arguments for the excitation: a cycle writer (-> --input) or synth's own (args).
    cycle: object = None
    own: list = field(default_factory=list)
    # Our own noise, per channel (the rest: synth's default by unit).
    sigma: dict = field(default_factory=dict)
    cases: list = field(default_factory=list)


PLANTS = [
    # The servo's torque from its current: 0.05 N m, 0.17 % of its 30 N m.
    Plant("eha_vane", cycle=cycle_eha_vane, sigma={"A.p": 1e4, "B.p": 1e4, "jack.x": 3e-5, "servo.torque": 0.05},
          cases=[
              # Jack friction: 400 N is 1 % of what the 50 mm piston takes at 200 bar.
              effect("jack.friction_coulomb", "F_c", 400.0),
              # The vane pump's laminar leak four times the preset's 5e-13 m3/(s Pa).
              changed("pump.leak_laminar.K", 2e-12),
              # 2 % free air (the library's value), undeclared in the preset.
              air(0.02),
              NULL,
          ]),
    Plant("ddh", cycle=cycle_ddh, sigma={"A.p": 8e3, "B.p": 8e3, "acc.p": 8e3, "cylinder.x": 3e-5},
          cases=[
              # The case: pump B's laminar leak at 3e-12 m3/(s Pa).
              effect("pump_B.leak_laminar", "K", 3e-12),
              # LuGre's Coulomb level of the declared friction: 87.61 N -> 150 N.
              changed("friction.F_c", 150.0, label="changed parameter of a declared friction"),
              # The preset's 4.5 % air is 1.5 % in the truth.
              changed("fluid.entrained_air.X0", 0.015, label="oil effect"),
              NULL,
          ]),
    Plant("hst", cycle=cycle_hst, sigma={"P1.p": 2e4, "P2.p": 2e4, "flywheel.speed": 0.1},
          cases=[
              # A viscous loss of the motor: 5e-3 N m s/rad takes 0.8 N m at 1500 rpm.
              effect("motor.torque_viscous", "B", 5e-3),
              # The thesis's constant motor loss 1.691 N m at 2.5 N m.
              changed("motor.torque_coulomb.T_c", 2.5),
              air(0.02),
              NULL,
          ]),
    Plant("eha_crane_boom", own=["--duration", "3", "--range", "drive.speed=-35:35",
                                 "--range", "cylinder.load_force=-1500:1500"],
          sigma={"A.p": 6e3, "B.p": 6e3, "R.p": 6e3, "cylinder.x": 2.5e-5},
          cases=[
              # Coulomb friction on the rod, 300 N beside LuGre's 240 N.
              effect("cylinder.friction_coulomb", "F_c", 300.0),
              # Pump A's laminar leak three times the preset's 1e-12 m3/(s Pa).
              changed("pump_A.leak_laminar.K", 3e-12),
              # A seat leak of check valve A, 2e-12 m3/(s Pa): across the same two lines as pump
              # A's leak and relief valve A's seat, so the verdict is their group. Pump A's
              # four-coefficient leak regression fits it as well; the simpler laminar law is the
              # one to believe (the diagnosis once named the regression).
              effect("check_A.leak_laminar", "K", 2e-12),
              # The case: 1 % entrained air.
              air(0.01),
              # LuGre friction on the cylinder's own rod (the effect every cylinder carries, with
              # its bristle state), 200 N Coulomb with the library's 1.5 breakaway ratio.
              effect("cylinder.friction_lugre", "F_c", 200.0),
              NULL,
          ]),
    Plant("loader_lift", cycle=cycle_loader_lift, sigma={"A.p": 2e4, "B.p": 2e4, "cylinder.x": 5e-5},
          cases=[
              # Coulomb friction of the lift cylinder: 2 kN beside the bucket's 50 kN.
              effect("cylinder.friction_coulomb", "F_c", 2000.0),
              # The declared viscous friction 5000 -> 15000 N s/m.
              changed("cylinder.friction_viscous.b", 15000.0),
              air(0.02),
              NULL,
          ]),
    Plant("custom", own=["--duration", "3", "--range", "drive.speed=-60:60",
                         "--range", "cylinder.load_force=-3000:3000"],
          sigma={"A.p": 1e4, "B.p": 1e4},
          cases=[
              # A leak across the piston of 2e-12 m3/(s Pa): 1.2 l/min at 100 bar.
              effect("cylinder.leak_internal", "K", 2e-12),
              # The declared pump leak 8e-13 -> 2.4e-12 m3/(s Pa).
              changed("pump.leak_laminar.K", 2.4e-12),
              air(0.02),
              NULL,
          ]),
]


def _params():
    for plant in PLANTS:
        for case in plant.cases:
            marks = [pytest.mark.xfail(strict=True, reason=case.xfail)] if case.xfail else []
            yield pytest.param(plant, case, id=f"{plant.name}-{case.label.split()[0]}-{case.label.split()[-1]}",
                               marks=marks)


# ----------------------------------------------------------------------------------------------
# Runs
# ----------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    return tmp_path_factory.mktemp("every_fmu")


@functools.lru_cache(maxsize=None)
def _custom_fmu(workdir):
    cfg = workdir / "test_eha.toml"
    cfg.write_text(CUSTOM_TOML)
    out = workdir / "test_eha.fmu"
    p = run_eha("build", "--config", cfg, "--out", out)
    assert p.returncode == 0, p.stderr
    return out


def fmu_of(plant, workdir):
    if plant.name == "custom":
        return _custom_fmu(workdir)
    path = FMU_DIR / f"{plant.name}.fmu"
    if not path.exists():
        pytest.skip(f"{path} is missing (run `cargo build --release`)")
    return path


def measure(plant, case, workdir, seed):
    """synth: the truth of the case, the plant's excitation and our noise; -> (file, channels)."""
    fmu = fmu_of(plant, workdir)
    out = workdir / f"{plant.name}-{case.label.replace(' ', '_')}.csv"
    args = ["synth", "--fmu", fmu, "--out", out, "--seed", seed]
    if plant.cycle:
        cyc = workdir / f"{plant.name}-cycle.csv"
        plant.cycle(cyc)
        args += ["--input", cyc]
    args += plant.own
    for k, v in case.truth.items():
        args += ["--truth", f"{k}={v}"]
    for k, v in plant.sigma.items():
        args += ["--sigma", f"{k}={v}"]
    s = run_eha_json(*args)
    return fmu, out, {c["name"]: c["sigma"] for c in s["channels"]}


def rmse_problems(summary, sigma, label):
    problems = []
    for ch, s in sigma.items():
        r = summary["channels"][ch]["rmse"]
        if not r <= RMSE_LIMIT * s:
            problems.append(f"{label}: {ch} RMSE {r:.4g} = {r / s:.2f} sigma > {RMSE_LIMIT}")
    return problems


@pytest.mark.parametrize("plant,case", list(_params()))
def test_every_fmu_diagnosis(plant, case, workdir):
    seed = 7 + PLANTS.index(plant) * 10 + plant.cases.index(case)
    fmu, data, sigma = measure(plant, case, workdir, seed)
    given = [a for ch, s in sigma.items() for a in ("--sigma", f"{ch}={s}")]
    d = run_eha_json("diagnose", "--fmu", fmu, "--data", data, *given)
    top = [(c["name"], round(c["cost"], 3), c["significant"]) for c in d["candidates"][:5]]
    if case.cause is None:
        significant = [c["name"] for c in d["candidates"] if c["significant"]]
        assert d["verdict"] == "none", f"verdict {d['verdict']!r}; significant {significant}; top {top}"
        assert rmse_problems(d["baseline"], sigma, "model as it stands") == []
        return
    kind, cause = case.cause
    problems = []
    if cause not in d["verdict_group"]:
        problems.append(f"verdict {d['verdict']!r} (group {d['verdict_group']}), not {cause}; "
                        f"baseline cost {d['baseline']['cost']:.3g}; top {top}")
    # The fit starts where the diagnosis left the cause (as `improve` fits a verdict): from the
    # FMU's own start a fit may stall in a local minimum of a controlled plant.
    found = next((c for c in d["candidates"] if c["name"] == cause), None)
    start = [a for k, v in (found or {}).get("estimate", {}).items() for a in ("--set", f"{k}={v!r}")]
    f = run_eha_json("fit", "--fmu", fmu, "--data", data, "--enable" if kind == "effect" else "--free", cause,
                     *given, *start)
    problems += rmse_problems(f["after"], sigma, f"after fitting {cause}")
    values = {p["name"]: p["value"] for p in f["parameters"]}
    est = values.get(case.magnitude)
    if est is None:
        problems.append(f"{case.magnitude} was not estimated ({sorted(values)})")
    elif not abs(est - case.value) <= REL_TOL * abs(case.value):
        problems.append(f"{case.magnitude} = {est:.5g}, truth {case.value:g} "
                        f"({100 * abs(est / case.value - 1):.1f} % off)")
    assert not problems, "; ".join(problems)


# ----------------------------------------------------------------------------------------------
# The tools on every FMU, and synth's options
# ----------------------------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["eha_crane", "eha_crane_torque", "eha_vane", "ddh", "hst",
                                  "eha_crane_boom", "loader_lift", "custom"])
def test_every_tool_runs_under_the_fmus_own_names(name, workdir):
    """synth with its own excitation, then compare, diagnose, fit (of one candidate the diagnosis
    lists) and improve, on every shipped FMU and one from `eha build`: each runs, and works on the
    FMU's own output names."""
    plant = next((p for p in PLANTS if p.name == name), Plant(name))
    fmu = fmu_of(plant, workdir)
    out = workdir / f"tools-{name}.csv"
    s = run_eha_json("synth", "--fmu", fmu, "--duration", "2", "--step", "0.01", "--out", out)
    channels = [c["name"] for c in s["channels"]]
    assert channels and all(helpers_var(fmu, ch) == "output" for ch in channels), channels
    c = run_eha_json("compare", "--fmu", fmu, "--data", out)
    assert set(c["channels"]) == set(channels)
    d = run_eha_json("diagnose", "--fmu", fmu, "--data", out)
    plant_cands = [x for x in d["candidates"] if x["kind"] == "effect"]
    assert plant_cands, "no effect is a candidate"
    f = run_eha_json("fit", "--fmu", fmu, "--data", out, "--enable", plant_cands[0]["name"])
    assert f["after"]["cost"] <= f["before"]["cost"] * (1 + 1e-6)
    i = run_eha_json("improve", "--fmu", fmu, "--data", out, "--max-rounds", "1")
    assert i["steps"], i


@functools.lru_cache(maxsize=None)
def _causalities(fmu):
    import zipfile
    import xml.etree.ElementTree as ET

    with zipfile.ZipFile(fmu) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    return {v.get("name"): v.get("causality") for v in root.iter("ScalarVariable")}


def helpers_var(fmu, name):
    return _causalities(str(fmu)).get(name)


def test_candidates_of_a_preset(workdir):
    """ddh's candidates (issue 11, point 3): every effect that is off (pump B's laminar leak), none
    that is on (the leak regressions, the entrained air), every fitted parameter of an effect that
    is on (pump B's regression alpha0, the air's X0), the components' physical parameters and the
    oil's (fluid.beta_oil), none of the numerical ones (solver.rtol)."""
    fmu = FMU_DIR / "ddh.fmu"
    out = workdir / "candidates-ddh.csv"
    run_eha_json("synth", "--fmu", fmu, "--duration", "1", "--step", "0.01", "--out", out)
    d = run_eha_json("diagnose", "--fmu", fmu, "--data", out)
    kinds = {c["name"]: c["kind"] for c in d["candidates"]}
    expected = {
        "pump_B.leak_laminar": "effect",
        "cylinder.friction_coulomb": "effect",
        "fluid.heating": "effect",
        "pump_B.leak_regression.alpha0": "parameter",
        "fluid.entrained_air.X0": "parameter",
        "pump_A.D": "parameter",
        "friction.F_c": "parameter",
        "fluid.beta_oil": "parameter",
    }
    assert {k: kinds.get(k) for k in expected} == expected
    for absent in ["pump_A.leak_regression", "fluid.entrained_air", "solver.rtol"]:
        assert absent not in kinds, absent


def test_coarse_samples_are_replayed_in_holds_of_1_ms(workdir):
    """A cycle sampled at 5 ms is replayed as 1 ms holds, each starting from the inputs interpolated
    linearly between the two samples (src/tools/fmu.rs, MAX_HOLD): `eha simulate` gives exactly what
    an FMI master stepping 1 ms that way gives (fmpy here). Held over the whole 5 ms instead, the
    ramp of eha_vane's position set point is a staircase, and its stairs move the sampled servo
    torque by far more than a torque shaft's noise (0.05 N m, the sigma of the cases above)."""
    import fmpy

    from helpers import Slave

    fmu = fmu_of(next(p for p in PLANTS if p.name == "eha_vane"), workdir)
    # 0.5 s of a 10 mm sine of the set point (the rod at up to 0.1 m/s) against a 3 kN load.
    t = np.round(np.arange(0.0, 0.5 + STEP / 2, STEP), 9)
    x_ref = 0.1 + 0.01 * np.sin(2 * np.pi * t / 0.5)
    load = 3000.0 * np.cos(2 * np.pi * t / 0.5)
    cyc = workdir / "holds-cycle.csv"
    write_cycle(cyc, {"time": t, "servo.x_ref": x_ref, "jack.load_force": load})
    out = workdir / "holds-out.csv"
    p = run_eha("simulate", "--fmu", fmu, "--input", cyc, "--out", out)
    assert p.returncode == 0, p.stderr
    sim = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    # The cycle as written (9 digits), as simulate read it.
    t, x_ref, load = sim["time"], sim["servo.x_ref"], sim["jack.load_force"]

    d = workdir / "holds-fmu"
    fmpy.extract(str(fmu), unzipdir=str(d))
    md = fmpy.read_model_description(str(d))

    def master(subs):
        s = Slave(d, md, instance_name=f"holds-{subs}")
        s.initialize(inputs={"servo.x_ref": x_ref[0], "jack.load_force": load[0]})
        vin = [s.vr("servo.x_ref"), s.vr("jack.load_force")]
        torque = [s.get(["servo.torque"])[0]]
        for k in range(1, len(t)):
            ta, tb = float(t[k - 1]), float(t[k])
            for j in range(subs):
                # The same doubles as fmu.rs: ta + (tb - ta) * (j / n), the inputs likewise.
                f = j / subs
                ts = ta if j == 0 else ta + (tb - ta) * f
                te = tb if j + 1 == subs else ta + (tb - ta) * ((j + 1) / subs)
                u = [x_ref[k - 1], load[k - 1]] if j == 0 else \
                    [x_ref[k - 1] + (x_ref[k] - x_ref[k - 1]) * f, load[k - 1] + (load[k] - load[k - 1]) * f]
                s.fmu.setReal(vin, [float(v) for v in u])
                s.fmu.doStep(currentCommunicationPoint=ts, communicationStepSize=te - ts)
            torque.append(s.get(["servo.torque"])[0])
        s.free()
        return np.array(torque)

    held_1ms, held_5ms = master(5), master(1)
    # The same doubles into the same FMU: the same run, to the bit.
    assert np.array_equal(sim["servo.torque"], held_1ms), "simulate is not 1 ms holds of the interpolated cycle"
    assert np.max(np.abs(held_5ms - held_1ms)) > 20 * 0.05, "the 5 ms staircase moved the torque by less than 20 sigma"
