"""The preset FMUs (one binary, each preset's description in resources/plant.toml) and `eha build`,
which generates such an FMU from a user's description: loading in fmpy, validation, the same
results from a built FMU as from the shipped one, state save/restore, parallel instances, and bad
descriptions refused with file:line:column and key, writing nothing."""

from __future__ import annotations

import math
import shutil
import subprocess
import threading
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

import helpers

PRESETS = ["eha_vane", "ddh", "hst", "eha_crane_boom", "loader_lift"]
PRESET_DIR = helpers.ROOT / "presets"
EHA = helpers.ROOT / "target" / "release" / "eha"
FILE_OF: dict = {}


def preset_fmu(name: str) -> Path:
    return helpers.require_fmu(helpers.FMU_DIR / f"{name}.fmu")


def preset_file(name: str) -> Path:
    return PRESET_DIR / f"{FILE_OF.get(name, name)}.toml"


def eha(*args, cwd=None):
    return subprocess.run([str(EHA), *map(str, args)], capture_output=True, text=True, cwd=cwd)


@pytest.mark.parametrize("name", PRESETS)
def test_preset_fmu_is_valid_and_complete(name):
    fmu = preset_fmu(name)
    assert validate_fmu(str(fmu)) == []
    with zipfile.ZipFile(fmu) as z:
        names = set(z.namelist())
        assert "resources/plant.toml" in names and f"binaries/linux64/{name}.so" in names
        assert z.read("resources/plant.toml") == preset_file(name).read_bytes()
    md = fmpy.read_model_description(str(fmu))
    assert md.coSimulation.modelIdentifier == name
    for v in md.modelVariables:
        assert v.description, v.name
        assert v.type == "Boolean" or v.unit, v.name


@pytest.mark.parametrize("name", PRESETS)
def test_preset_runs_its_default_experiment(name):
    fmu = preset_fmu(name)
    md = fmpy.read_model_description(str(fmu))
    r = fmpy.simulate_fmu(str(fmu), stop_time=min(2.0, float(md.defaultExperiment.stopTime)), output_interval=1e-2)
    for field in r.dtype.names:
        assert np.all(np.isfinite(r[field])), field


def hst_point(fmu, fraction):
    r = fmpy.simulate_fmu(
        str(fmu),
        stop_time=8.0,
        output_interval=0.05,
        start_values={"drive.speed": 1500 * math.pi / 30, "pump.fraction": fraction},
        output=["motor.speed", "P1.p", "P2.p"],
    )
    return r[-1]


def test_built_fmu_equals_the_shipped_preset(tmp_path):
    out = tmp_path / "my_hst.fmu"
    res = eha("build", "--config", preset_file("hst"), "--out", out)
    assert res.returncode == 0, res.stderr
    assert "hst (" in res.stdout and "GUID" in res.stdout
    a = hst_point(out, 0.5)
    b = hst_point(preset_fmu("hst"), 0.5)
    assert tuple(a) == tuple(b)


def test_user_variant_without_compilation(tmp_path):
    # A user's own variant: a heavier flywheel and a bigger motor, built and run at once.
    text = preset_file("hst").read_text()
    text = text.replace('name = "hst"', 'name = "my_hst"').replace("J = 0.1635", "J = 0.5")
    text = text.replace("[components.motor]\ntype = \"motor\"\nD = 10.55e-6", "[components.motor]\ntype = \"motor\"\nD = 12e-6")
    cfg = tmp_path / "my_hst.toml"
    cfg.write_text(text)
    out = tmp_path / "my_hst.fmu"
    res = eha("build", "--config", cfg, "--out", out)
    assert res.returncode == 0, res.stderr
    md = fmpy.read_model_description(str(out))
    assert md.coSimulation.modelIdentifier == "my_hst"
    start = {v.name: v.start for v in md.modelVariables}
    assert float(start["flywheel.J"]) == 0.5 and float(start["motor.D"]) == 12e-6
    # The heavier flywheel settles with K J (2 pi / D)^2 = 3.3 s (K the thesis's K_P + K_M): 40 s.
    r = fmpy.simulate_fmu(
        str(out), stop_time=40.0, output_interval=0.05,
        start_values={"drive.speed": 1500 * math.pi / 30, "pump.fraction": 1.0}, output=["motor.speed"],
    )
    # A bigger motor turns slower: the pump's flow, less the leakage (K_P + K_M) dp at the motor's
    # constant-loss drop dp = T_loss 2 pi / D, over the motor's displacement.
    k, dp = (0.0889 + 0.0555) * 1e-3 / 60 / 1e5, 1.691 * 2 * math.pi / 12e-6
    w_model = (10.55e-6 * 1500 / 60 - k * dp) / 12e-6 * 2 * math.pi
    assert abs(r["motor.speed"][-1] / w_model - 1) < 0.005, (r["motor.speed"][-1], w_model)
    assert r["motor.speed"][-1] < 1500 * math.pi / 30 * 10.55e-6 / 12e-6


BAD = [
    # (replace this, with that, expected key, expected words)
    ('type = "variable_pump"', 'type = "variable_pmp"', "pump.type", "unknown component type"),
    ("J = 0.1635", "Jx = 0.1635", "flywheel.Jx", "unknown parameter"),
    ("J = 0.1635\n", "\n", "flywheel.J", "missing parameter J"),
    ('"pump_drain.a"]', "]", "pump_drain.a", "not connected"),
    ('"motor.b", ', '"motor.a", ', "connect[2].ports", "connected twice"),
    ("J = 0.1635", "J = -0.1635", "flywheel.J", "non-physical value"),
]


@pytest.mark.parametrize("old,new,key,words", BAD, ids=[b[2] + ":" + b[3] for b in BAD])
def test_bad_description_is_refused_by_line_and_key(tmp_path, old, new, key, words):
    text = preset_file("hst").read_text()
    assert old in text
    bad = text.replace(old, new, 1)
    cfg = tmp_path / "bad.toml"
    cfg.write_text(bad)
    out = tmp_path / "bad.fmu"
    res = eha("build", "--config", cfg, "--out", out)
    assert res.returncode == 2
    msg = res.stderr
    assert f"{cfg}:" in msg and f"`{key}`" in msg and words in msg, msg
    line = int(msg.split(f"{cfg}:")[1].split(":")[0])
    assert 1 <= line <= bad.count("\n") + 1
    assert not out.exists() and list(tmp_path.iterdir()) == [cfg], "something was written"


def test_existing_output_is_kept_when_the_description_is_bad(tmp_path):
    out = tmp_path / "keep.fmu"
    out.write_bytes(b"previous")
    cfg = tmp_path / "bad.toml"
    cfg.write_text("[plant]\nname = \"x\"\n")
    res = eha("build", "--config", cfg, "--out", out)
    assert res.returncode == 2 and "components" in res.stderr
    assert out.read_bytes() == b"previous"


def test_broken_resources_refuse_instantiation_with_the_file_error(tmp_path):
    d = tmp_path / "hst"
    fmpy.extract(str(preset_fmu("hst")), unzipdir=str(d))
    (d / "resources" / "plant.toml").write_text(preset_file("hst").read_text().replace("J = 0.1635", "J = -1"))
    md = fmpy.read_model_description(str(d))
    slave = helpers.Slave(d, md, instance_name="broken", instantiate=False)
    with helpers.capture_log("broken") as log:
        with pytest.raises(Exception):
            slave.instantiate()
    messages = " ".join(m for _, _, m in log)
    assert "plant.toml:" in messages and "`flywheel.J`" in messages and "non-physical" in messages, messages
    slave.free()


def make_slave(fmu_dir, md, name):
    return helpers.Slave(fmu_dir, md, instance_name=name)


def run_slave(slave, settings, steps, h=0.01, state_at=None):
    slave.initialize(start_values=settings)
    out, saved = [], None
    for i in range(steps):
        if state_at == i:
            saved = slave.fmu.serializeFMUstate(slave.fmu.getFMUstate())
        slave.step(h, i * h)
        out.append(slave.get(["motor.speed", "P1.p"]))
    if saved is not None:
        slave.fmu.setFMUstate(slave.fmu.deSerializeFMUstate(saved))
        again = []
        for i in range(state_at, steps):
            slave.step(h, i * h)
            again.append(slave.get(["motor.speed", "P1.p"]))
        assert again == out[state_at:], "the restored state did not continue bit-identically"
    slave.free()
    return out


def test_state_restore_and_parallel_instances(tmp_path):
    d = tmp_path / "hst"
    fmpy.extract(str(preset_fmu("hst")), unzipdir=str(d))
    md = fmpy.read_model_description(str(d))
    base = {"drive.speed": 150.0}
    run_slave(make_slave(d, md, "saved"), {**base, "pump.fraction": 0.7}, 200, state_at=120)
    fractions = [1.0, 0.5, 0.25, 0.8]
    alone = [run_slave(make_slave(d, md, f"alone{i}"), {**base, "pump.fraction": f}, 150) for i, f in enumerate(fractions)]
    slaves = [make_slave(d, md, f"thread{i}") for i in range(len(fractions))]
    together = [None] * len(fractions)

    def work(i):
        together[i] = run_slave(slaves[i], {**base, "pump.fraction": fractions[i]}, 150)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(fractions))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert together == alone


STEADY_HST = helpers.ROOT / "tests" / "data" / "steady" / "hst_thesis.csv"


def test_hst_against_the_thesis_steady_points():
    """The thesis's three steady points (shipped as a steady-state experiment) against its model as
    it publishes it (docs/validation.md): compare reports the motor 6.4 / 8.1 / 24.8 % slow, what
    the flow balance gives with its leakage K_P + K_M at the constant-loss drop, 137.9 rpm short at
    every displacement, where the measured shortfall is 46 / 85 / 61 rpm. Diagnose names no
    verdict: it ranks the pressure level first (boost relief setting, make-up cracking and tank
    pressure explain the same, confounded: the measured low side sits at 8.6 bar, below the 10 bar
    relief), and with that corrected, the units' displacements, the volumetric side, ahead of the
    speed-dependent motor losses; three points do not make any of them significant."""
    import json

    res = eha("compare", "--fmu", preset_fmu("hst"), "--data", STEADY_HST, "--json")
    assert res.returncode == 0, res.stderr
    out = json.loads(res.stdout)
    assert len(out["points"]) == 3
    k, dp = (0.0889 + 0.0555) * 1e-3 / 60 / 1e5, 1.691 * 2 * math.pi / 10.55e-6
    for p, eps in zip(out["points"], [1.0, 0.5, 0.25]):
        w_model = (eps * 10.55e-6 * 1500 / 60 - k * dp) / 10.55e-6 * 2 * math.pi
        w = p["measured"]["motor.speed"] + p["error"]["motor.speed"]
        assert abs(w / w_model - 1) < 0.005, (eps, w, w_model)
    speed_err = [p["error"]["motor.speed"] / p["measured"]["motor.speed"] for p in out["points"]]
    assert -0.07 < speed_err[0] < -0.06 and -0.09 < speed_err[1] < -0.075 and -0.26 < speed_err[2] < -0.24, speed_err

    res = eha("diagnose", "--fmu", preset_fmu("hst"), "--data", STEADY_HST, "--json")
    assert res.returncode == 0, res.stderr
    first = json.loads(res.stdout)
    level = {"boost_relief.p_set", "makeup_2.p_crack", "tank.p"}
    plant = [c for c in first["candidates"] if c["kind"] != "sensor"]
    # First: the pressure level, or what the three points cannot tell from it (the boost pump's
    # leaks lower the low side as its relief setting does: confounded, at the same cost to 1e-6).
    top = plant[0]
    best_level = min(c["cost"] for c in plant if c["name"] in level)
    assert top["name"] in level or level & set(top["confounded_with"]), [c["name"] for c in plant[:3]]
    assert top["cost"] >= best_level * (1 - 1e-6), (top, best_level)
    assert first["verdict"] == "none", first["verdict"]
    est = [c for c in first["candidates"] if c["name"] == "boost_relief.p_set"][0]
    p_set = list(est["estimate"].values())[0]
    res = eha("diagnose", "--fmu", preset_fmu("hst"), "--data", STEADY_HST, "--json", "--set", f"boost_relief.p_set={p_set}")
    assert res.returncode == 0, res.stderr
    second = json.loads(res.stdout)
    # The plant's candidates; the speed transmitter's offset and gain (issue 15) explain three
    # points as well as a displacement does, and three points cannot tell them apart.
    names = [c["name"] for c in second["candidates"] if c["kind"] != "sensor"]
    # The volumetric side: a displacement, or the laminar leak of a unit (on in the preset, so its
    # coefficient is a candidate), both of which take flow from the motor.
    assert names[0] in {"pump.D", "motor.D", "pump.leak_laminar.K", "motor.leak_laminar.K"}, names[:3]
    speed_losses = {"motor.torque_hydrodynamic", "motor.torque_viscous_mu"}
    assert min(names.index(n) for n in speed_losses) < names.index("pump_drain.K"), names
    assert second["verdict"] == "none"


def test_cavitation_in_a_network_is_a_warning(tmp_path):
    """A described plant (the crane boom EHA) with its check valves held shut (20 bar): the pumps at
    -200 rad/s empty node A below 0.1 bar absolute within milliseconds. The step returns
    fmi2Warning and names the pressure as the FMU publishes it (A.p), once per run."""
    d = tmp_path / "net"
    fmpy.extract(str(preset_fmu("eha_crane_boom")), unzipdir=str(d))
    md = fmpy.read_model_description(str(d))
    s = helpers.Slave(d, md, instance_name="net-cavitation", logging_on=True)
    s.initialize(start_values={"check_A.p_crack": 2e6, "check_B.p_crack": 2e6})
    s.set({"drive.speed": -200.0})
    p_a = []
    with helpers.capture_log("net-cavitation") as log:
        for k in range(200):
            s.step(1e-3, k * 1e-3)
            p_a.append(s.get(["A.p"])[0])
    warnings = [m for _, cat, m in log if cat == "logStatusWarning"]
    calls = [m for _, cat, m in log if cat == "logCalls" and m.startswith("fmi2DoStep(")]
    assert min(p_a) < 1e4 and len(warnings) >= 1, (min(p_a), warnings)
    assert "A.p: pressure" in warnings[0] and "cavitate" in warnings[0], warnings
    names = [w.split(": ", 2)[1] for w in warnings]
    assert len(names) == len(set(names)) == sum(c.endswith("-> Warning") for c in calls), (names, warnings)
    s.free()
