"""Energy accounting of the built-in FMUs (eha_crane, eha_crane_torque), through fmpy: the power
flows and per-part losses are outputs always; the energy counters with `energy.enabled`. The
balance is checked against the stored energy computed from the outputs alone (SPEC.md's
parameters: kinetic energy, accumulator gas, oil compression)."""

from __future__ import annotations

import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest

import helpers
from helpers import FMI2_ERROR, real_outputs, run_trace_steps

P_ATM = 1e5  # SPEC.md: pressures are absolute, atmosphere 1 bar
PARTS = [
    "pump_A",
    "pump_B",
    "shaft",
    "check_valve_A",
    "check_valve_B",
    "relief_valve_A",
    "relief_valve_B",
    "cylinder",
    "end_stops",
]
COUNTERS = ["energy.E_supplied", "energy.E_regenerated", "energy.E_delivered", "energy.E_assisted", "energy.E_loss"]


def stored_from_outputs(row: dict) -> float:
    """Energy held at one instant, from the outputs and SPEC.md's parameters (gauge pressures,
    as the accounting counts them); the difference of two instants is what the plant stored."""
    p = helpers.PLANT_PARAMETERS
    a_a = np.pi / 4 * p["d_piston"] ** 2
    a_b = a_a - np.pi / 4 * p["d_rod"] ** 2
    x, v = row["x_rod"], row["v_rod"]
    v_a, v_b = p["V_A0"] + a_a * x, p["V_B0"] + a_b * (p["stroke"] - x)
    kinetic = 0.5 * p["mass"] * v**2
    # Polytropic gas: int p dV_oil = p V_gas / (n - 1) + const, less the atmosphere's share.
    v_oil = row["accumulator.V_oil"]
    gas = row["p_R"] * (p["V_acc"] - v_oil) / (p["n_poly"] - 1) - P_ATM * v_oil
    oil = ((row["p_A"] - P_ATM) ** 2 * v_a + (row["p_B"] - P_ATM) ** 2 * v_b) / (2 * p["beta"])
    return kinetic + gas + oil


def run_base_cycle(new_slave, energy: bool, names):
    tr = helpers.base_cycle()
    s = new_slave(f"energy-{energy}")
    s.initialize(start_values={"energy.enabled": energy}, inputs={c: float(tr.data[c][0]) for c in tr.inputs})
    first = dict(zip(names, s.get(names)))
    rows = run_trace_steps(s, tr, 0, len(tr.data["time"]) - 1, names)
    return s, first, rows


def test_counters_close_the_balance_over_the_base_cycle(new_slave, speed_md):
    names = real_outputs(speed_md)
    on, first, rows = run_base_cycle(new_slave, True, names)
    col = {n: i for i, n in enumerate(names)}
    last = dict(zip(names, rows[-1]))
    supplied = last["energy.E_supplied"]
    assert supplied > 0 and last["energy.E_regenerated"] > 0 and last["energy.E_loss"] > 0
    stored = stored_from_outputs(last) - stored_from_outputs(first)
    # The test: input = output + losses + stored, to 0.5 % of the input.
    assert abs(last["energy.E_stored"] - stored) < 5e-3 * supplied, (last["energy.E_stored"], stored, supplied)
    # The counters are integrals of the powers' positive and negative parts: check by quadrature
    # of the sampled powers (1 ms samples of a 20 s cycle; trapezoids are good to about 1 %).
    t = helpers.base_cycle().data["time"][1:]
    for counter, power, sign in [
        ("energy.E_supplied", "energy.P_supplied", 1),
        ("energy.E_regenerated", "energy.P_supplied", -1),
        ("energy.E_loss", "energy.P_loss", 1),
    ]:
        integral = np.trapezoid(np.maximum(sign * rows[:, col[power]], 0.0), t)
        assert abs(rows[-1, col[counter]] - integral) < 1e-2 * supplied, (counter, rows[-1, col[counter]], integral)
    # eta_cycle as defined in docs/energy.md.
    e = {n: last[n] for n in COUNTERS}
    eta = (e["energy.E_delivered"] + e["energy.E_regenerated"]) / (e["energy.E_supplied"] + e["energy.E_assisted"])
    assert last["energy.eta_cycle"] == pytest.approx(eta, rel=1e-12)


def test_counters_do_not_change_the_plant(new_slave, speed_md):
    """The counters are quadratures of the integrator: the other outputs are bit-identical with
    them off, and the counters are zero then."""
    names = real_outputs(speed_md)
    _, _, on = run_base_cycle(new_slave, True, names)
    _, _, off = run_base_cycle(new_slave, False, names)
    energy = [i for i, n in enumerate(names) if n.startswith("energy.E_") or n == "energy.eta_cycle"]
    rest = [i for i in range(len(names)) if i not in energy]
    assert np.array_equal(on[:, rest], off[:, rest])
    assert not np.any(off[:, energy])
    assert on[-1, names.index("energy.E_supplied")] > 0 and on[-1, names.index("energy.E_loss")] > 0


def test_powers_and_losses_are_consistent(new_slave, speed_md):
    names = real_outputs(speed_md)
    tr = helpers.base_cycle()
    _, _, rows = run_base_cycle(new_slave, False, names)
    col = {n: i for i, n in enumerate(names)}
    losses = rows[:, [col[f"{p}.P_loss"] for p in PARTS]]
    scale = np.abs(rows[:, col["P_shaft"]]).max()
    # The parts' losses add up to the total; all but the end stops' to the oil's P_loss.
    assert np.allclose(losses.sum(axis=1), rows[:, col["energy.P_loss"]], rtol=0, atol=1e-12 * scale)
    assert np.allclose(losses[:, :-1].sum(axis=1), rows[:, col["P_loss"]], rtol=0, atol=1e-12 * scale)
    # The speed drive supplies motor_torque times the imposed speed (held over the step).
    speed = tr.data["motor_speed"][:-1]
    assert np.allclose(rows[:, col["P_shaft"]], rows[:, col["motor_torque"]] * speed, rtol=1e-12, atol=1e-9)
    assert np.array_equal(rows[:, col["P_shaft"]], rows[:, col["energy.P_supplied"]])
    # The load takes load_force v; the pumps' shaft power is their hydraulic power plus their losses.
    assert np.allclose(rows[:, col["P_load"]], tr.data["load_force"][:-1] * rows[:, col["v_rod"]], rtol=1e-12, atol=1e-9)
    pumps = losses[:, 0] + losses[:, 1] + losses[:, 2]
    assert np.allclose(rows[:, col["P_shaft"]], rows[:, col["P_hydraulic"]] + pumps, rtol=0, atol=1e-9 * scale)
    # Losses dissipate; they never feed power in.
    assert np.all(losses >= -1e-12 * scale)


def test_torque_variant_supplies_torque_times_speed(new_slave, torque_md):
    tr = helpers.load_trace(helpers.TRACE_DIR / "torque_cycle.csv.gz")
    s = new_slave("energy-torque", torque=True)
    names = real_outputs(torque_md)
    s.initialize(start_values={"energy.enabled": True}, inputs={c: float(tr.data[c][0]) for c in tr.inputs})
    rows = run_trace_steps(s, tr, 0, 2000, names)
    col = {n: i for i, n in enumerate(names)}
    torque = tr.data["motor_torque"][:2000]
    assert np.allclose(rows[:, col["P_shaft"]], torque * rows[:, col["motor_speed"]], rtol=1e-12, atol=1e-9)
    assert rows[-1, col["energy.E_supplied"]] > 0


def test_energy_enabled_is_fixed(new_slave):
    from fmpy.fmi1 import FMICallException

    s = new_slave("energy-fixed")
    s.initialize()
    with pytest.raises(FMICallException) as exc:
        s.fmu.setBoolean([s.vr("energy.enabled")], [True])
    assert exc.value.status == FMI2_ERROR
    assert s.get(["energy.enabled"]) == [False]


def test_counters_survive_a_serialized_fmu_state(new_slave, speed_md):
    """The counters are part of the FMU state: restored into a fresh instance, the run goes on to
    bit-identical counters (and so does the run that kept going)."""
    tr = helpers.base_cycle()
    names = real_outputs(speed_md)
    inputs = {c: float(tr.data[c][0]) for c in tr.inputs}
    s = new_slave("energy-state")
    s.initialize(start_values={"energy.enabled": True}, inputs=inputs)
    run_trace_steps(s, tr, 0, 2000, names)
    state = s.fmu.getFMUstate()
    blob = s.fmu.serializeFMUstate(state)
    s.fmu.freeFMUstate(state)
    first = run_trace_steps(s, tr, 2000, 3000, names)

    fresh = new_slave("energy-state-fresh")
    fresh.initialize(inputs=inputs)  # counters off here: the state brings the switch along
    restored = fresh.fmu.deSerializeFMUstate(blob)
    fresh.fmu.setFMUstate(restored)
    fresh.fmu.freeFMUstate(restored)
    assert fresh.get(["energy.enabled"]) == [True]
    again = run_trace_steps(fresh, tr, 2000, 3000, names)
    assert np.array_equal(first, again)
    assert first[-1, names.index("energy.E_supplied")] > 0


def test_every_fmu_names_its_counters_and_their_switch():
    """The vendor annotation's EnergyCounters: the switch, and exactly the outputs whose
    description says they are 0 unless it is on (the tools switch the counters off in runs that
    read none of them)."""
    for path in sorted(helpers.FMU_DIR.glob("*.fmu")):
        with zipfile.ZipFile(path) as z:
            root = ET.fromstring(z.read("modelDescription.xml"))
        counters = root.findall(".//EnergyCounters")
        assert len(counters) == 1, path.name
        switch = counters[0].get("switch")
        outputs = set(counters[0].get("outputs").split())
        variables = {v.get("name"): v for v in root.iter("ScalarVariable")}
        assert variables[switch].find("Boolean") is not None, path.name
        dependent = {
            n
            for n, v in variables.items()
            if v.get("causality") == "output" and v.get("description", "").endswith("(0 unless energy.enabled)")
        }
        assert outputs == dependent and len(outputs) == 7, (path.name, outputs ^ dependent)


def test_tools_run_without_the_counters_unless_a_counter_is_measured(tmp_path):
    """ddh's counters are on by default. A compare that measures no counter runs with them off:
    its figures are those of the same compare with the switch set on, to the bit. One that
    measures a counter keeps them on: the noise-free E_loss is reproduced (off, the model's
    would be 0)."""
    ddh = helpers.FMU_DIR / "ddh.fmu"
    inputs = tmp_path / "cycle.csv"
    p = helpers.run_eha("synth", "--fmu", ddh, "--seed", 11, "--duration", 3, "--out", inputs)
    assert p.returncode == 0, p.stderr
    clean = tmp_path / "clean.csv"
    p = helpers.run_eha("simulate", "--fmu", ddh, "--input", inputs, "--out", clean)
    assert p.returncode == 0, p.stderr
    signals = helpers.read_csv_columns(clean)
    cycle = ["time", "drive.speed", "cylinder.load_force", "acc_valve.command"]
    assert signals["energy.E_loss"][-1] > 0
    # A bias of the noise's size on the pressure, so that the figures are not all zero.
    signals["A.p"] = signals["A.p"] + 5000.0
    plain = helpers.write_measurement(
        tmp_path / "plain.csv", signals, cycle + ["A.p", "cylinder.x"], ["sigma: A.p=5000, cylinder.x=2e-5"]
    )
    off = helpers.run_eha_json("compare", "--fmu", ddh, "--data", plain)
    on = helpers.run_eha_json("compare", "--fmu", ddh, "--data", plain, "--set", "energy.enabled=true")
    assert off["channels"] == on["channels"] and off["cost"] == on["cost"]
    assert off["channels"]["A.p"]["bias"] == pytest.approx(-5000.0, rel=1e-6)
    counted = helpers.write_measurement(
        tmp_path / "counted.csv", signals, cycle + ["A.p", "energy.E_loss"], ["sigma: A.p=5000, energy.E_loss=0.01"]
    )
    c = helpers.run_eha_json("compare", "--fmu", ddh, "--data", counted)
    # The same runs as the measurement's (same steps, same inputs): E_loss to its 9 digits.
    assert c["channels"]["energy.E_loss"]["max_error"] <= 1e-8 * signals["energy.E_loss"][-1]
