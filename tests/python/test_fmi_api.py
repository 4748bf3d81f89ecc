"""The FMI 2.0 Co-Simulation API of both FMUs, driven through fmpy's low-level FMU2Slave:
validation, the model description, FMU states, variable communication steps, parallel instances,
call order, rejected values, logging, reset."""

from __future__ import annotations

import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

import helpers
from helpers import FMI2_ERROR, Slave, capture_log, real_outputs, run_schedule, run_trace_steps

# Tolerance of the comparisons of two runs of the FMU with different communication steps: 1e-3
# of each channel's range in the base cycle reference trace (the brief; helpers.base_ranges).
STEP_REL_TOL = 1e-3

N_CLEAN = 100  # steps of the short reference run that the error-path tests compare against


# ----------------------------------------------------------------------------------------------
# fixtures
# ----------------------------------------------------------------------------------------------

def first_inputs(trace):
    return {c: float(trace.data[c][0]) for c in trace.inputs}


@pytest.fixture(scope="module")
def clean_run(speed_dir, speed_md):
    """All Real outputs over the first N_CLEAN 1 ms steps of the base cycle, from a fresh instance
    used in the right order only."""
    tr = helpers.base_cycle()
    s = Slave(speed_dir, speed_md, instance_name="clean")
    try:
        s.initialize(inputs=first_inputs(tr))
        return run_trace_steps(s, tr, 0, N_CLEAN, real_outputs(speed_md))
    finally:
        s.free()


def assert_clean(slave, k0=0, prefix=None):
    """Runs the base cycle from row k0 to N_CLEAN and asserts (==) the outputs equal the clean run."""
    tr = helpers.base_cycle()
    rows = run_trace_steps(slave, tr, k0, N_CLEAN, real_outputs(slave.md))
    if prefix is not None:
        rows = np.vstack([prefix, rows])
    return rows


def expect_error(call, *args, **kwargs):
    with pytest.raises(FMICallException) as exc:
        call(*args, **kwargs)
    assert exc.value.status == FMI2_ERROR, f"{exc.value.function} returned {exc.value.status}, expected fmi2Error"
    return exc.value


# ----------------------------------------------------------------------------------------------
# model description
# ----------------------------------------------------------------------------------------------

@pytest.mark.parametrize("variant", ["speed", "torque"])
def test_validate_fmu(variant, speed_fmu, torque_fmu):
    fmu = speed_fmu if variant == "speed" else torque_fmu
    problems = validate_fmu(str(fmu))
    assert problems == [], "\n".join(problems)


@pytest.mark.parametrize("variant", ["speed", "torque"])
def test_units_and_descriptions(variant, speed_md, torque_md):
    md = speed_md if variant == "speed" else torque_md
    declared = {u.name for u in md.unitDefinitions}
    no_unit, undeclared, no_description = [], [], []
    for v in md.modelVariables:
        if not (v.description or "").strip():
            no_description.append(v.name)
        if v.type == "Real":
            unit = v.unit or (v.declaredType.unit if v.declaredType is not None else None)
            if not unit:
                no_unit.append(v.name)
            elif unit not in declared:
                undeclared.append(f"{v.name} [{unit}]")
    assert not no_unit, f"Real variables without a unit: {no_unit}"
    assert not undeclared, f"units not in UnitDefinitions: {undeclared}"
    assert not no_description, f"variables without a description: {no_description}"


# Base-unit exponents (kg, m, s) of SPEC.md's units of the contract variables.
_DIMENSIONS = {
    "m": (0, 1, 0), "m/s": (0, 1, -1), "Pa": (1, -1, -2), "N": (1, 1, -2),
    "N m": (1, 2, -2), "rad/s": (0, 0, -1),
}
_CONTRACT_UNITS = {
    "motor_speed": "rad/s", "load_force": "N", "motor_torque": "N m", "x_rod": "m", "v_rod": "m/s",
    "p_A": "Pa", "p_B": "Pa", "p_R": "Pa",
}


@pytest.mark.parametrize("variant", ["speed", "torque"])
def test_name_contract(variant, speed_md, torque_md):
    """SPEC.md "FMI names (a contract)" and the brief's capabilities, outputs and parameters."""
    md = speed_md if variant == "speed" else torque_md
    ident = "eha_crane" if variant == "speed" else "eha_crane_torque"
    assert md.fmiVersion == "2.0"
    assert md.coSimulation is not None and md.coSimulation.modelIdentifier == ident
    cs = md.coSimulation
    assert cs.canHandleVariableCommunicationStepSize
    assert cs.canGetAndSetFMUstate
    assert cs.canSerializeFMUstate
    assert [c.name for c in md.logCategories] == [
        "logStatusWarning", "logStatusError", "logStatusFatal", "logCalls", "logSolver"
    ]

    by_name = {v.name: v for v in md.modelVariables}
    inputs = sorted(v.name for v in md.modelVariables if v.causality == "input")
    outputs = {v.name for v in md.modelVariables if v.causality == "output"}
    exp_in = helpers.SPEED_INPUTS if variant == "speed" else helpers.TORQUE_INPUTS
    exp_out = helpers.SPEED_OUTPUTS if variant == "speed" else helpers.TORQUE_OUTPUTS
    assert inputs == sorted(exp_in)
    missing = [n for n in exp_out + helpers.EXTRA_OUTPUTS if n not in outputs]
    assert not missing, f"outputs missing: {missing}"
    assert float(by_name["load_force"].start) == 0.0  # the brief: load_force start 0

    units = {u.name: u for u in md.unitDefinitions}
    for name in exp_in + exp_out:
        v = by_name[name]
        assert v.type == "Real"
        u = units[v.unit]
        bu = u.baseUnit
        assert bu is not None, f"unit {v.unit} of {name} has no BaseUnit"
        assert (bu.kg, bu.m, bu.s) == _DIMENSIONS[_CONTRACT_UNITS[name]], f"{name} [{v.unit}]"
        assert bu.factor == 1.0 and bu.offset == 0.0, f"{name} [{v.unit}] is not SI"

    params = dict(helpers.PLANT_PARAMETERS)
    if variant == "torque":
        params["J_motor"] = helpers.J_MOTOR_DEFAULT
    for name, default in params.items():
        assert name in by_name, f"plant parameter {name} missing"
        v = by_name[name]
        assert v.causality == "parameter" and v.variability == "fixed", f"{name}: {v.causality}/{v.variability}"
        assert math.isclose(float(v.start), default, rel_tol=1e-12), f"{name} start {v.start}, SPEC.md {default}"
    if variant == "speed":
        assert "J_motor" not in by_name

    rtol = by_name["solver.rtol"]
    assert rtol.causality == "parameter" and rtol.variability == "fixed"
    assert float(rtol.start) == 1e-6

    for effect, eparams in helpers.EFFECTS.items():
        sw = by_name[f"{effect}.enabled"]
        assert sw.type == "Boolean" and sw.causality == "parameter" and sw.variability == "tunable"
        assert sw.start in ("false", False, "0"), f"{effect}.enabled starts {sw.start}"
        for p in eparams:
            v = by_name[f"{effect}.{p}"]
            assert v.type == "Real" and v.causality == "parameter" and v.variability == "tunable", v.name


# ----------------------------------------------------------------------------------------------
# FMU state
# ----------------------------------------------------------------------------------------------

def _trace_for(variant):
    return helpers.base_cycle() if variant == "speed" else helpers.load_trace(helpers.TRACE_DIR / "torque_cycle.csv.gz")


@pytest.mark.parametrize("variant", ["speed", "torque"])
def test_get_set_fmu_state(variant, new_slave):
    tr = _trace_for(variant)
    s = new_slave(f"state-{variant}", torque=variant == "torque")
    outs = real_outputs(s.md)
    s.initialize(inputs=first_inputs(tr))
    run_trace_steps(s, tr, 0, 2000, outs)  # 2 s
    at_2s = s.fmu.getReal([s.vr(n) for n in outs])
    state = s.fmu.getFMUstate()
    first = run_trace_steps(s, tr, 2000, 3000, outs)  # 1 more second

    s.fmu.setFMUstate(state)
    assert s.fmu.getReal([s.vr(n) for n in outs]) == at_2s
    again = run_trace_steps(s, tr, 2000, 3000, outs)
    assert np.array_equal(first, again), _first_difference(first, again, outs, 2.0)

    # the state stays valid after it was used once
    s.fmu.setFMUstate(state)
    third = run_trace_steps(s, tr, 2000, 2100, outs)
    assert np.array_equal(first[:100], third)
    s.fmu.freeFMUstate(state)


@pytest.mark.parametrize("variant", ["speed", "torque"])
def test_effect_with_a_state_is_switched_between_steps(variant, new_slave):
    """thermal_viscosity carries the oil temperature: on, it heats through the run and is part of
    the FMU state; switched off between steps its state leaves (the output returns to T0), switched
    on again it starts anew from T0."""
    tr = _trace_for(variant)
    s = new_slave(f"thermal-{variant}", torque=variant == "torque")
    outs = real_outputs(s.md)
    t_oil = "thermal_viscosity.T_oil"
    s.initialize(start_values={"thermal_viscosity.enabled": True, "thermal_viscosity.inv_C": 0.05},
                 inputs=first_inputs(tr))
    assert s.get([t_oil]) == [313.15]
    run_trace_steps(s, tr, 0, 1000, outs)
    warm = s.get([t_oil])[0]
    assert warm > 313.16, warm
    state = s.fmu.getFMUstate()
    first = run_trace_steps(s, tr, 1000, 1500, outs)
    s.fmu.setFMUstate(state)
    assert s.get([t_oil]) == [warm]
    assert np.array_equal(first, run_trace_steps(s, tr, 1000, 1500, outs))
    s.fmu.freeFMUstate(state)

    x = s.get(["x_rod"])
    s.set({"thermal_viscosity.enabled": False})
    assert s.get([t_oil, "x_rod"]) == [313.15] + x
    run_trace_steps(s, tr, 1500, 1600, outs)
    s.set({"thermal_viscosity.enabled": True})
    assert s.get([t_oil]) == [313.15]
    run_trace_steps(s, tr, 1600, 1700, outs)
    assert s.get([t_oil])[0] > 313.15


def _first_difference(a, b, names, t0):
    diff = np.argwhere(a != b)
    if len(diff) == 0:
        return "equal"
    k, j = diff[0]
    return f"first difference at t={t0 + (k + 1) * 1e-3:.3f} s in {names[j]}: {a[k, j]!r} != {b[k, j]!r}"


@pytest.mark.parametrize("variant", ["speed", "torque"])
def test_serialized_state_into_fresh_instance(variant, new_slave):
    tr = _trace_for(variant)
    torque = variant == "torque"
    s = new_slave(f"ser-{variant}", torque=torque)
    outs = real_outputs(s.md)
    s.initialize(inputs=first_inputs(tr))
    run_trace_steps(s, tr, 0, 2000, outs)
    at_2s = s.fmu.getReal([s.vr(n) for n in outs])
    state = s.fmu.getFMUstate()
    blob = s.fmu.serializeFMUstate(state)
    s.fmu.freeFMUstate(state)
    assert isinstance(blob, bytes) and len(blob) > 0
    first = run_trace_steps(s, tr, 2000, 3000, outs)

    # a fresh instance, only instantiated (as fmpy's simulate_fmu(fmu_state=...) does)
    fresh = new_slave(f"ser-{variant}-fresh", torque=torque)
    st = fresh.fmu.deSerializeFMUstate(blob)
    fresh.fmu.setFMUstate(st)
    fresh.fmu.freeFMUstate(st)
    assert fresh.fmu.getReal([fresh.vr(n) for n in outs]) == at_2s
    again = run_trace_steps(fresh, tr, 2000, 3000, outs)
    assert np.array_equal(first, again), _first_difference(first, again, outs, 2.0)


@pytest.fixture(scope="module")
def serialized_states(speed_dir, speed_md, torque_dir, torque_md):
    """A serialized state of each variant after 0.1 s of its cycle."""
    out = {}
    for variant, d, md in [("speed", speed_dir, speed_md), ("torque", torque_dir, torque_md)]:
        tr = _trace_for(variant)
        s = Slave(d, md, instance_name=f"blob-{variant}")
        try:
            s.initialize(inputs=first_inputs(tr))
            run_trace_steps(s, tr, 0, 100, real_outputs(md))
            st = s.fmu.getFMUstate()
            out[variant] = s.fmu.serializeFMUstate(st)
            s.fmu.freeFMUstate(st)
        finally:
            s.free()
    return out


def _flip(blob: bytes, i: int) -> bytes:
    b = bytearray(blob)
    b[i] ^= 0x5A
    return bytes(b)


BAD_STATES = {
    "corrupt-middle": lambda s: _flip(s["speed"], len(s["speed"]) // 2),
    "corrupt-first": lambda s: _flip(s["speed"], 0),
    "corrupt-last": lambda s: _flip(s["speed"], len(s["speed"]) - 1),
    "truncated": lambda s: s["speed"][: len(s["speed"]) // 2],
    "truncated-by-one": lambda s: s["speed"][:-1],
    "empty": lambda s: b"",
    "other-model": lambda s: s["torque"],
}


@pytest.mark.parametrize("kind", list(BAD_STATES))
def test_bad_serialized_state_refused(kind, serialized_states, new_slave, clean_run):
    bad = BAD_STATES[kind](serialized_states)
    assert bad != serialized_states["speed"]
    s = new_slave(f"badstate-{kind}")
    outs = real_outputs(s.md)
    s.initialize(inputs=first_inputs(helpers.base_cycle()))
    prefix = run_trace_steps(s, helpers.base_cycle(), 0, 10, outs)
    before = s.fmu.getReal([s.vr(n) for n in outs])

    def restore():
        st = s.fmu.deSerializeFMUstate(bad)
        try:
            s.fmu.setFMUstate(st)
        finally:
            try:
                s.fmu.freeFMUstate(st)
            except FMICallException:
                pass

    expect_error(restore)
    # the refused state changed nothing
    assert s.fmu.getReal([s.vr(n) for n in outs]) == before
    rows = assert_clean(s, k0=10, prefix=prefix)
    assert np.array_equal(rows, clean_run)


# ----------------------------------------------------------------------------------------------
# variable communication steps
# ----------------------------------------------------------------------------------------------

def _compare_at_common_times(t_a, a, t_b, b, names, what):
    """Rows of a (at times t_a) and b (at t_b) at the times both have, within 1e-3 of each
    channel's base-cycle range."""
    ranges = helpers.base_ranges()
    key_b = {round(t * 1e9): i for i, t in enumerate(t_b)}
    pairs = [(i, key_b[round(t * 1e9)]) for i, t in enumerate(t_a) if round(t * 1e9) in key_b]
    assert len(pairs) >= 3, f"{what}: only {len(pairs)} common times"
    ia, ib = map(np.array, zip(*pairs))
    failures = []
    for j, ch in enumerate(names):
        err = np.abs(a[ia, j] - b[ib, j])
        k = int(np.argmax(err))
        if err[k] > STEP_REL_TOL * ranges[ch]:
            failures.append(
                f"{ch}: |diff| {err[k]:.6g} = {err[k] / ranges[ch]:.3g} of the range at t={t_a[ia[k]]:.6f} s "
                f"({a[ia[k], j]:.9g} vs {b[ib[k], j]:.9g} of the 1 ms run)"
            )
    assert not failures, f"{what} ({len(pairs)} common times):\n  " + "\n  ".join(failures)
    return len(pairs)


def _grid(t_end, h=1e-3):
    n = int(round(t_end / h))
    return [k * h for k in range(n + 1)]


def _run(new_slave, name, times, hold, trace=None):
    tr = trace or helpers.base_cycle()
    s = new_slave(name)
    s.initialize(inputs=helpers.zoh_input(tr, 0.0, hold))
    return np.array(times[1:]), run_schedule(s, tr, times, tr.outputs, hold=hold)


def _schedule(change_points, t_end, next_step):
    """Communication points from 0 to t_end: steps from next_step(), cut at every change point of
    the inputs and at t_end."""
    times = [0.0]
    cps = iter(sorted(change_points) + [t_end])
    cp = next(cps)
    t = 0.0
    while t < t_end - 1e-12:
        h = next_step()
        if t + h >= cp - 1e-12:
            t = cp
            cp = next(cps, t_end)
        else:
            t = t + h
        times.append(t)
    return times


def test_random_communication_steps(new_slave):
    """Random steps between 1e-5 and 5e-3 s (fixed seed) over the first 5 s of the base cycle (fast
    strokes, relief and check valves), its inputs held over 20 ms so that a step can be longer
    than 1 ms and still see the same inputs as the 1 ms run."""
    hold, t_end = 0.02, 5.0
    rng = np.random.default_rng(20240607)
    cps = [k * hold for k in range(1, int(round(t_end / hold)))]
    times = _schedule(cps, t_end, lambda: float(rng.uniform(1e-5, 5e-3)))
    steps = np.diff(times)
    assert steps.min() > 0 and steps.max() <= 5e-3 + 1e-12
    assert np.count_nonzero(steps > 1e-3) > 500, "the schedule must contain steps longer than 1 ms"
    t_var, y_var = _run(new_slave, "random-steps", times, hold)
    t_ref, y_ref = _run(new_slave, "random-steps-ref", _grid(t_end), hold)
    n = _compare_at_common_times(t_var, y_var, t_ref, y_ref, helpers.base_cycle().outputs, "random steps")
    assert n >= len(cps)


def test_one_second_steps_on_resting_plant(new_slave):
    """Three 1 s steps with the inputs of the base cycle's first row held (motor at rest, the load of
    the initial equilibrium) against 3000 steps of 1 ms."""
    hold = 1e9  # inputs of row 0 for ever
    t_var, y_var = _run(new_slave, "rest-1s", [0.0, 1.0, 2.0, 3.0], hold)
    t_ref, y_ref = _run(new_slave, "rest-1ms", _grid(3.0), hold)
    assert _compare_at_common_times(t_var, y_var, t_ref, y_ref, helpers.base_cycle().outputs, "1 s steps") == 3


def test_steps_that_do_not_divide_the_stop_time(new_slave):
    """Steps of 70 ms over the first 2 s of the base cycle with its inputs held over 250 ms: neither
    the hold time nor the stop time is a multiple of the step, so steps are cut short."""
    hold, t_end = 0.25, 2.0
    cps = [k * hold for k in range(1, int(round(t_end / hold)))]
    times = _schedule(cps, t_end, lambda: 0.07)
    steps = np.diff(times)
    assert np.count_nonzero(np.abs(steps - 0.07) > 1e-9) >= len(cps)  # cut steps
    assert times[-1] == t_end
    t_var, y_var = _run(new_slave, "odd-steps", times, hold)
    t_ref, y_ref = _run(new_slave, "odd-steps-ref", _grid(t_end), hold)
    n = _compare_at_common_times(t_var, y_var, t_ref, y_ref, helpers.base_cycle().outputs, "70 ms steps")
    assert n == len(times) - 1


# ----------------------------------------------------------------------------------------------
# parallel instances
# ----------------------------------------------------------------------------------------------

PARALLEL_CONFIGS = [
    {},
    {"b_visc": 1500.0},
    {"cylinder_coulomb.enabled": True, "cylinder_coulomb.F_c": 300.0},  # the trace value, SPEC.md
    {"b_visc": 6000.0, "cylinder_coulomb.enabled": True},
]


def _parallel_run(slave, config, n_steps):
    tr = helpers.base_cycle()
    if slave.fmu.component is None:
        slave.instantiate()
    slave.initialize(start_values=config, inputs=first_inputs(tr))
    return run_trace_steps(slave, tr, 0, n_steps, real_outputs(slave.md))


def test_parallel_instances(new_slave):
    n_steps = 2000  # 2 s of the base cycle
    alone = [_parallel_run(new_slave(f"alone-{i}"), c, n_steps) for i, c in enumerate(PARALLEL_CONFIGS)]
    # the parameters take effect: no two configurations give the same run
    for i in range(len(alone)):
        for j in range(i + 1, len(alone)):
            assert not np.array_equal(alone[i], alone[j]), f"configs {i} and {j} gave the same outputs"

    # the slaves are constructed here (FMU2Slave's constructor changes the working directory),
    # instantiated and run each in its own thread
    slaves = [new_slave(f"parallel-{i}", instantiate=False) for i in range(len(PARALLEL_CONFIGS))]
    with ThreadPoolExecutor(max_workers=len(slaves)) as pool:
        futures = [pool.submit(_parallel_run, s, c, n_steps) for s, c in zip(slaves, PARALLEL_CONFIGS)]
        together = [f.result() for f in futures]
    names = real_outputs(slaves[0].md)
    for i, (a, b) in enumerate(zip(alone, together)):
        assert np.array_equal(a, b), f"config {PARALLEL_CONFIGS[i]}: " + _first_difference(a, b, names, 0.0)


# ----------------------------------------------------------------------------------------------
# call order
# ----------------------------------------------------------------------------------------------

def _setup(s):
    s.fmu.setupExperiment(tolerance=None, startTime=0.0, stopTime=None)


def _enter(s):
    s.fmu.enterInitializationMode()
    s.set(first_inputs(helpers.base_cycle()))


def _exit(s):
    s.fmu.exitInitializationMode()


def _init(s):
    _setup(s)
    _enter(s)
    _exit(s)


WRONG_ORDER = {
    # name: (calls before the wrong call, the wrong call, calls after it to finish initialization)
    "doStep-before-initialization": ([], lambda s: s.fmu.doStep(0.0, 1e-3), [_setup, _enter, _exit]),
    "doStep-in-initialization-mode": ([_setup, _enter], lambda s: s.fmu.doStep(0.0, 1e-3), [_exit]),
    "exitInitializationMode-twice": ([_setup, _enter, _exit], lambda s: s.fmu.exitInitializationMode(), []),
    "enterInitializationMode-after-init": ([_init], lambda s: s.fmu.enterInitializationMode(), []),
    "setupExperiment-after-init": ([_init], lambda s: s.fmu.setupExperiment(startTime=0.0), []),
    "getReal-before-enterInitializationMode": (
        [_setup], lambda s: s.fmu.getReal([s.vr("x_rod")]), [_enter, _exit]
    ),
}


@pytest.mark.parametrize("case", list(WRONG_ORDER))
def test_wrong_call_order(case, new_slave, clean_run):
    before, wrong, after = WRONG_ORDER[case]
    s = new_slave(f"order-{case}")
    for f in before:
        f(s)
    expect_error(wrong, s)
    for f in after:
        f(s)
    s.time = 0.0
    rows = assert_clean(s)
    assert np.array_equal(rows, clean_run), "the instance does not work as a fresh one after the refused call"


def test_wrong_communication_point(new_slave, clean_run):
    s = new_slave("comm-point", logging_on=True)
    tr = helpers.base_cycle()
    outs = real_outputs(s.md)
    s.initialize(inputs=first_inputs(tr))
    prefix = run_trace_steps(s, tr, 0, 10, outs)  # now at t = 0.010 s
    with capture_log("comm-point") as log:
        expect_error(s.fmu.doStep, 0.5, 1e-3)  # ahead of the FMU's time
        expect_error(s.fmu.doStep, 0.005, 1e-3)  # behind it
        expect_error(s.fmu.doStep, 0.0, 1e-3)
    assert any(st >= FMI2_ERROR for st, _, _ in log), f"no error message logged: {log}"
    rows = assert_clean(s, k0=10, prefix=prefix)
    assert np.array_equal(rows, clean_run)


# ----------------------------------------------------------------------------------------------
# rejected values and logging
# ----------------------------------------------------------------------------------------------

NON_FINITE = [
    ("motor_speed", float("nan")),
    ("motor_speed", float("inf")),
    ("load_force", float("-inf")),
    ("load_force", float("nan")),
]


@pytest.mark.parametrize("name,value", NON_FINITE, ids=[f"{n}={v}" for n, v in NON_FINITE])
def test_non_finite_input_rejected(name, value, new_slave, clean_run):
    inst = f"nonfinite-{name}-{value}"
    s = new_slave(inst, logging_on=True)
    tr = helpers.base_cycle()
    outs = real_outputs(s.md)
    s.initialize(inputs=first_inputs(tr))
    prefix = run_trace_steps(s, tr, 0, 10, outs)
    previous = s.get([name])[0]
    assert previous == float(tr.data[name][9])
    with capture_log(inst) as log:
        expect_error(s.fmu.setReal, [s.vr(name)], [value])
    assert s.get([name])[0] == previous, "the rejected value was stored"
    errors = [m for st, _, m in log if st >= FMI2_ERROR]
    assert any(name in m for m in errors), f"no error message naming {name}: {log}"
    rows = assert_clean(s, k0=10, prefix=prefix)
    assert np.array_equal(rows, clean_run)


@pytest.mark.parametrize("name,value", [("b_visc", float("nan")), ("mass", float("inf"))])
def test_non_finite_parameter_rejected(name, value, new_slave):
    inst = f"nonfinite-param-{name}"
    s = new_slave(inst, logging_on=True)
    _setup(s)
    with capture_log(inst) as log:
        expect_error(s.fmu.setReal, [s.vr(name)], [value])
    assert any(name in m for st, _, m in log if st >= FMI2_ERROR), f"no error message naming {name}: {log}"
    _enter(s)
    assert s.get([name])[0] == helpers.PLANT_PARAMETERS[name]


@pytest.mark.parametrize("name", ["cylinder_coulomb.F_c", "entrained_air.X0"])
def test_non_finite_tunable_parameter_rejected_after_init(name, new_slave):
    s = new_slave(f"nonfinite-tunable-{name}")
    _init(s)
    before = s.get([name])[0]
    expect_error(s.fmu.setReal, [s.vr(name)], [float("nan")])
    assert s.get([name])[0] == before


BAD_PARAMETERS = [
    ("stroke", -1.0),
    ("mass", 0.0),
    ("beta", 0.0),
    ("K_leak_A", -1e-12),
    ("V_A0", -1e-4),
]


@pytest.mark.parametrize("name,value", BAD_PARAMETERS, ids=[f"{n}={v:g}" for n, v in BAD_PARAMETERS])
def test_non_physical_parameter_rejected(name, value, new_slave, clean_run):
    inst = f"badparam-{name}"
    s = new_slave(inst, logging_on=True)
    _setup(s)
    with capture_log(inst) as log:
        expect_error(s.fmu.setReal, [s.vr(name)], [value])  # instantiated
    assert any(name in m for st, _, m in log if st >= FMI2_ERROR), f"no error message naming {name}: {log}"
    _enter(s)
    assert s.get([name])[0] == helpers.PLANT_PARAMETERS[name], "the rejected value was stored"
    expect_error(s.fmu.setReal, [s.vr(name)], [value])  # initialization mode
    assert s.get([name])[0] == helpers.PLANT_PARAMETERS[name]
    _exit(s)
    assert np.array_equal(assert_clean(s), clean_run)


@pytest.mark.parametrize("name,value", [("b_visc", 2000.0), ("d_piston", 0.05), ("solver.rtol", 1e-4)])
def test_fixed_parameter_after_initialization_rejected(name, value, new_slave, clean_run):
    s = new_slave(f"fixed-{name}")
    _init(s)
    default = s.get([name])[0]
    expect_error(s.fmu.setReal, [s.vr(name)], [value])
    assert s.get([name])[0] == default
    # a tunable parameter is accepted after initialization; with its effect off it changes nothing
    s.set({"cylinder_coulomb.F_c": 123.0})
    assert s.get(["cylinder_coulomb.F_c"])[0] == 123.0
    assert np.array_equal(assert_clean(s), clean_run)


INCONSISTENT = [
    ("d_rod", 0.07),  # d_rod >= d_piston (0.06, SPEC.md)
    ("p_R0", 3e5),  # p_R0 < p_pre (4e5, SPEC.md)
    ("x0", 0.5),  # x0 > stroke (0.4, SPEC.md)
]


@pytest.mark.parametrize("name,value", INCONSISTENT, ids=[f"{n}={v:g}" for n, v in INCONSISTENT])
def test_inconsistent_parameters_rejected_at_exit_initialization(name, value, new_slave, clean_run):
    inst = f"inconsistent-{name}"
    s = new_slave(inst, logging_on=True)
    _setup(s)
    s.set({name: value})  # valid on its own
    _enter(s)
    with capture_log(inst) as log:
        expect_error(s.fmu.exitInitializationMode)
    assert any(st >= FMI2_ERROR for st, _, _ in log), f"no error message logged: {log}"
    # still in initialization mode: repair the parameter and go on
    s.set({name: helpers.PLANT_PARAMETERS[name]})
    _exit(s)
    assert np.array_equal(assert_clean(s), clean_run)


def test_debug_logging_categories(new_slave):
    s = new_slave("categories")
    for c in [c.name for c in s.md.logCategories]:
        s.fmu.setDebugLogging(True, [c])
    s.fmu.setDebugLogging(False, [])
    s.fmu.setDebugLogging(True, [])
    expect_error(s.fmu.setDebugLogging, True, ["noSuchCategory"])


def _log_with_only(category, inst, new_slave):
    """Instantiates with logging off, turns on only `category`, initializes and takes one step."""
    s = new_slave(inst, logging_on=False)
    s.fmu.setDebugLogging(True, [category])
    with capture_log(inst) as log:
        _init(s)
        s.step(1e-3)
    return log


def test_log_calls_logs_every_call(new_slave):
    """logCalls, "every FMI function call with its arguments" (the FMU's own LogCategories)."""
    log = _log_with_only("logCalls", "logcalls", new_slave)
    text = "\n".join(m for _, cat, m in log if cat == "logCalls")
    missing = [f for f in ["fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode",
                           "fmi2SetReal", "fmi2DoStep"] if f not in text]
    assert not missing, f"logCalls did not log {missing}; the log: {log}"


def test_debug_logging_only_listed_categories(new_slave):
    """FMI 2.0, fmi2SetDebugLogging: with loggingOn = fmi2True and nCategories > 0 only the listed
    categories are output."""
    log = _log_with_only("logCalls", "onlycalls", new_slave)
    others = [(st, cat, m) for st, cat, m in log if cat != "logCalls" and st < FMI2_ERROR]
    assert not others, f"messages of categories that were not enabled: {others}"


# ----------------------------------------------------------------------------------------------
# reset and tolerance
# ----------------------------------------------------------------------------------------------

def test_reset_returns_to_start_values(new_slave, clean_run):
    s = new_slave("reset")
    tr = helpers.base_cycle()
    starts = {n: s.vars[n].start for n in ["b_visc", "cylinder_coulomb.F_c"]}
    _setup(s)
    s.set({"b_visc": 1234.0, "cylinder_coulomb.enabled": True, "cylinder_coulomb.F_c": 111.0})
    _enter(s)
    assert s.get(["b_visc", "cylinder_coulomb.enabled"]) == [1234.0, True]
    _exit(s)
    run_trace_steps(s, tr, 0, 500, real_outputs(s.md))
    s.fmu.reset()
    _setup(s)
    s.fmu.enterInitializationMode()
    assert s.get(["b_visc"])[0] == float(starts["b_visc"])
    assert s.get(["cylinder_coulomb.F_c"])[0] == float(starts["cylinder_coulomb.F_c"])
    assert s.get(["cylinder_coulomb.enabled"])[0] is False
    s.set(first_inputs(tr))
    _exit(s)
    assert np.array_equal(assert_clean(s), clean_run), "a run after reset differs from a fresh run"


def test_reset_after_terminate(new_slave, clean_run):
    s = new_slave("reset-terminated")
    _init(s)
    run_trace_steps(s, helpers.base_cycle(), 0, 50, real_outputs(s.md))
    s.fmu.terminate()
    s.fmu.reset()
    _init(s)
    assert np.array_equal(assert_clean(s), clean_run)


def _tolerance_run(new_slave, name, tolerance, rtol):
    s = new_slave(name)
    tr = helpers.base_cycle()
    s.initialize(start_values={} if rtol is None else {"solver.rtol": rtol}, inputs=first_inputs(tr), tolerance=tolerance)
    return run_trace_steps(s, tr, 0, 1000, tr.outputs)


def test_setup_experiment_tolerance_overrides_solver_rtol(new_slave):
    """The brief: solver.rtol (default 1e-6) is the solver's relative tolerance unless
    fmi2SetupExperiment defines one."""
    a = _tolerance_run(new_slave, "tol-defined", 1e-4, None)
    b = _tolerance_run(new_slave, "tol-rtol", None, 1e-4)
    c = _tolerance_run(new_slave, "tol-default", None, None)
    d = _tolerance_run(new_slave, "tol-both", 1e-4, 1e-8)
    assert np.array_equal(a, b), "tolerance=1e-4 in fmi2SetupExperiment differs from solver.rtol=1e-4"
    assert np.array_equal(a, d), "fmi2SetupExperiment's tolerance did not override solver.rtol"
    assert not np.array_equal(a, c), "the tolerance has no effect"


def test_cavitation_is_a_warning(new_slave):
    """With the check valves held shut (cracking 20 bar, above the accumulator's 6 bar), the pumps
    at -200 rad/s pull 0.41 l/s out of chamber A (0.48 l) faster than the 100 kg rod can follow:
    A's pressure falls through 0.1 bar absolute within the first step, where real oil would
    cavitate, and then oscillates through it (-12 .. +16 bar: nothing holds it at the vapour
    pressure). The first step returns fmi2Warning with a message naming p_A, once per run; the
    run goes on."""
    inst = "cavitation"
    s = new_slave(inst, logging_on=True)
    s.initialize(start_values={"cv_crack": 2e6})
    s.set({"motor_speed": -200.0})
    p_a = [s.get(["p_A"])[0]]
    with capture_log(inst) as log:
        for k in range(500):
            s.fmu.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
            p_a.append(s.get(["p_A"])[0])
    calls = [m for _, cat, m in log if cat == "logCalls" and m.startswith("fmi2DoStep(")]
    assert len(calls) == 500
    warned = [k for k, m in enumerate(calls) if m.endswith("-> Warning")]
    # The step after which p_A first sits below 0.1 bar absolute.
    first_below = next(k for k in range(500) if p_a[k + 1] < 1e4 <= p_a[k])
    assert sum(p_a[k + 1] < 1e4 <= p_a[k] for k in range(500)) > 5, "it crosses again and again"
    messages = [m.split(": ", 1)[1] for _, cat, m in log if cat == "logStatusWarning"]
    names = [m.split(":")[0] for m in messages]
    # p_A first, at that step; each pressure once per run (B follows when the rod swings back).
    assert warned[0] == first_below and names[0] == "p_A", (warned, first_below, names)
    assert len(names) == len(set(names)) == len(warned) and set(names) <= {"p_A", "p_B"}, names
    assert all("cavitate" in m for m in messages), messages
    assert all(m.endswith("-> Ok") for k, m in enumerate(calls) if k not in warned)
    assert min(p_a) < 0, "the model goes on below zero: hence the warning"


# ----------------------------------------------------------------------------------------------
# hardening (issue 10): the identity of FMU states, no non-finite value with OK, the stop time,
# the error state, crafted states, missing resources, the status of the logCalls line
# ----------------------------------------------------------------------------------------------

def _any_slave(ident, tmp_path_factory, name, logging_on=False):
    """A Slave of fmu/<ident>.fmu, extracted into a folder of its own."""
    import fmpy
    from fmpy import read_model_description

    fmu = helpers.require_fmu(helpers.FMU_DIR / f"{ident}.fmu")
    d = tmp_path_factory.mktemp(f"{ident}-{name}")
    fmpy.extract(str(fmu), unzipdir=str(d))
    return Slave(d, read_model_description(str(fmu)), instance_name=name, logging_on=logging_on)


def _readable_reals(s):
    return [v.name for v in s.md.modelVariables if v.type == "Real" and v.causality in ("output", "local")]


STATE_PAIRS = [("eha_crane", "eha_crane_torque"), ("eha_crane_torque", "eha_crane"),
               ("hst", "loader_lift"), ("loader_lift", "hst")]


@pytest.mark.parametrize("ident,other", STATE_PAIRS, ids=[f"{a}<-{b}" for a, b in STATE_PAIRS])
def test_in_memory_state_of_another_model_refused(ident, other, tmp_path_factory):
    """The fuzzing found a crane taking a torque model's state, hst taking loader_lift's (NaN
    with OK) and loader_lift taking hst's (a panic). A state carries its model's identity: another
    model refuses it with fmi2Error naming both, and nothing changes."""
    name = f"foreign-{ident}-{other}"
    s = _any_slave(ident, tmp_path_factory, name, logging_on=True)
    o = _any_slave(other, tmp_path_factory, f"{name}-other")
    try:
        for x in (s, o):
            x.initialize()
            for _ in range(10):
                x.step(1e-3)
        foreign = o.fmu.getFMUstate()
        reals = _readable_reals(s)
        before = s.get(reals)
        with capture_log(name) as log:
            expect_error(s.fmu.setFMUstate, foreign)
        errors = [m for st, _, m in log if st >= FMI2_ERROR]
        assert any(f"belongs to the model {other} " in m and f"this instance's model {ident} " in m
                   for m in errors), errors
        assert s.get(reals) == before
        s.step(1e-3)  # still running as itself
        assert all(math.isfinite(v) for v in s.get(reals))
        o.fmu.freeFMUstate(foreign)
    finally:
        s.free()
        o.free()


# Values that made variables non-finite with fmi2OK (issue 10: "What the fuzzing found", 2-4).
# Each is set on the speed-driven crane (effect switches first); the run then steps 100 ms with
# the motor at 100 rad/s against 2 kN.
OVERFLOWS = {
    "d_piston": {"d_piston": 1e308},
    "D_A_rev": {"D_A_rev": 1e308},
    "D_B_rev": {"D_B_rev": 1e308},
    "K_leak_A": {"K_leak_A": 1e308},
    "p_R0": {"p_R0": 1e308},
    "B_pump": {"B_pump": 1e308},
    "k_pf": {"cylinder_pressure_friction.enabled": True, "cylinder_pressure_friction.k_pf": 1e308},
    "K_i": {"cross_piston_leakage.enabled": True, "cross_piston_leakage.K_i": 1e308},
    "K_e": {"rod_seal_leakage.enabled": True, "rod_seal_leakage.K_e": 1e308},
    "K_t": {"turbulent_pump_leakage.enabled": True, "turbulent_pump_leakage.K_t": 1e308},
    "C2": {"speed_dependent_leakage.enabled": True, "speed_dependent_leakage.C2": 1e308},
    "T_c": {"pump_coulomb_torque.enabled": True, "pump_coulomb_torque.T_c": 1e308},
    "c_p": {"pump_pressure_torque.enabled": True, "pump_pressure_torque.c_p": 1e308},
    "T0=1K": {"thermal_viscosity.enabled": True, "thermal_viscosity.T0": 1.0},
    "T0=20K": {"thermal_viscosity.enabled": True, "thermal_viscosity.T0": 20.0},
    "motor_speed": {"motor_speed": 1e308},
    "load_force+pressure_friction": {"cylinder_pressure_friction.enabled": True, "load_force": 1e308},
}


@pytest.mark.parametrize("case", list(OVERFLOWS))
def test_overflow_is_an_error_never_ok_with_a_non_finite_value(case, new_slave):
    """Each case either is refused where the value is set, or fails later (exit of initialization,
    a step, a read) with fmi2Error and a message naming a variable; no call returns fmi2OK with a
    non-finite value. (The parameter ranges refuse most of them at fmi2SetReal; either is right.)"""
    inst = f"overflow-{case}"
    s = new_slave(inst, logging_on=True)
    values = OVERFLOWS[case]
    inputs = {"motor_speed": 100.0, "load_force": 2000.0}
    inputs.update({k: v for k, v in values.items() if k in inputs})
    params = {k: v for k, v in values.items() if k not in inputs}
    reals = _readable_reals(s)
    names = {v.name for v in s.md.modelVariables}
    failed_at = None
    with capture_log(inst) as log:
        try:
            s.fmu.setupExperiment(startTime=0.0)
            s.set(params)
            s.fmu.enterInitializationMode()
            s.set(inputs)
            s.fmu.exitInitializationMode()
            for name, v in zip(reals, s.get(reals)):
                assert math.isfinite(v), f"{name} = {v} with fmi2OK after initialization"
            for k in range(100):
                s.fmu.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
                for name, v in zip(reals, s.get(reals)):
                    assert math.isfinite(v), f"{name} = {v} with fmi2OK at t = {(k + 1) * 1e-3} s"
        except FMICallException as e:
            assert e.status == FMI2_ERROR, f"{e.function} returned {e.status}"
            failed_at = e.function
    errors = [m for st, _, m in log if st >= FMI2_ERROR]
    assert failed_at is not None, f"{case}: ran 100 steps with finite values: nothing overflowed?"
    named = [m for m in errors if any(n in m for n in names)]
    assert named, f"{case}: {failed_at} failed without a message naming a variable: {errors}"


@pytest.mark.parametrize("energy", [False, True], ids=["energy-off", "energy-on"])
def test_overflow_after_initialization_is_an_error(energy, new_slave):
    """B_pump = 1e308 initializes finite at rest (its torque is B_pump times the speed, 0); the
    motor started after initialization makes motor_torque infinite. Without the energy counters
    the step succeeds (the state is finite) and reading motor_torque is fmi2Error naming it; with
    them the integrator meets the overflow in the energy integrals and the step fails."""
    inst = f"overflow-later-{energy}"
    s = new_slave(inst, logging_on=True)
    with capture_log(inst) as log:
        try:
            s.initialize(start_values={"B_pump": 1e308, "energy.enabled": energy})
        except FMICallException as e:
            # A range on B_pump refuses the value where it is set: as good, if it says so.
            assert e.function == "fmi2SetReal", e.function
            assert any("B_pump" in m for st, _, m in log if st >= FMI2_ERROR), log
            return
    s.set({"motor_speed": 100.0})
    with capture_log(inst) as log:
        if energy:
            expect_error(s.fmu.doStep, 0.0, 1e-3)
        else:
            s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
            expect_error(s.fmu.getReal, [s.vr("motor_torque")])
            assert s.get(["x_rod"])[0] == pytest.approx(0.1, abs=1e-3)  # the finite ones read
    errors = [m for st, _, m in log if st >= FMI2_ERROR and "->" not in m]
    expected = "fmi2DoStep from t = 0" if energy else "fmi2GetReal: motor_torque = inf is not finite"
    assert any(expected in m for m in errors), errors


def test_stop_time_enforced(new_slave):
    """FMI 2.0: with stopTimeDefined, a step past the stop time is an error (issue 10, 5)."""
    inst = "stop-time"
    s = new_slave(inst, logging_on=True)
    s.initialize(stop_time=1.0)
    with capture_log(inst) as log:
        expect_error(s.fmu.doStep, 0.0, 2.0)
    assert any("past the stopTime = 1" in m for st, _, m in log if st >= FMI2_ERROR), log
    for k in range(4):
        s.fmu.doStep(currentCommunicationPoint=k * 0.25, communicationStepSize=0.25)  # to exactly 1 s
    expect_error(s.fmu.doStep, 1.0, 1e-3)
    assert s.fmu.getRealStatus(2) == 1.0  # fmi2LastSuccessfulTime: the refused step changed nothing
    s.fmu.reset()  # a new experiment without a stop time runs on
    s.initialize()
    s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=2.0)
    assert s.fmu.getRealStatus(2) == 2.0


def _failed_step(s):
    """Makes one step fail with fmi2Error: a relative tolerance of 1e-300 is out of the solver's
    reach (the tolerance is accepted: it lies in (0, 1))."""
    s.initialize(tolerance=1e-300, inputs={"motor_speed": 100.0})
    expect_error(s.fmu.doStep, 0.0, 1e-3)


def test_error_state_allows_only_what_fmi_allows(new_slave):
    """FMI 2.0, 4.2.4: after fmi2Error from a step, the getters, the FMU-state functions, reset,
    debug logging and free; fmi2Terminate is refused (issue 10, 6)."""
    s = new_slave("error-state")
    _failed_step(s)
    expect_error(s.fmu.terminate)
    expect_error(s.fmu.doStep, 0.0, 1e-3)
    expect_error(s.fmu.setReal, [s.vr("motor_speed")], [0.0])
    with pytest.raises(FMICallException):
        s.fmu.getRealStatus(2)
    s.get(["x_rod"])  # allowed
    s.fmu.setDebugLogging(True, [])
    st = s.fmu.getFMUstate()
    s.fmu.serializeFMUstate(st)
    s.fmu.setFMUstate(st)
    s.fmu.freeFMUstate(st)
    expect_error(s.fmu.terminate)  # restored: still the error state
    s.fmu.reset()
    s.initialize()
    s.step(1e-3)
    s.fmu.terminate()


def _blob_with(blob: bytes, at: int, value: float) -> bytes:
    """The blob with the 8 bytes at `at` replaced by `value` and a correct CRC-32 at its end."""
    import struct
    import zlib

    b = bytearray(blob)
    b[at:at + 8] = struct.pack("<d", value)
    b[-4:] = struct.pack("<I", zlib.crc32(bytes(b[:-4])))
    return bytes(b)


@pytest.mark.parametrize("ident", ["eha_crane", "hst"])
def test_crafted_state_with_non_finite_payload_refused(ident, tmp_path_factory):
    """A blob with a correct CRC and a NaN (or infinite) number is refused at
    fmi2DeSerializeFMUstate with a message (issue 10, 7). The number replaced is an output's
    value, found in the payload by its 8 bytes."""
    import struct

    inst = f"crafted-{ident}"
    s = _any_slave(ident, tmp_path_factory, inst, logging_on=True)
    try:
        s.initialize(inputs={"motor_speed": 50.0} if ident == "eha_crane" else None)
        for _ in range(20):
            s.step(1e-3)
        st = s.fmu.getFMUstate()
        blob = s.fmu.serializeFMUstate(st)
        s.fmu.freeFMUstate(st)
        reals = _readable_reals(s)
        found = [(n, v) for n, v in zip(reals, s.get(reals)) if v != 0 and blob.count(struct.pack("<d", v)) == 1]
        assert found, "no output value in the payload"
        name, v = found[0]
        at = blob.index(struct.pack("<d", v))
        st = s.fmu.deSerializeFMUstate(_blob_with(blob, at, v))  # the same value: accepted
        s.fmu.freeFMUstate(st)
        for bad in (float("nan"), float("inf"), float("-inf")):
            with capture_log(inst) as log:
                expect_error(s.fmu.deSerializeFMUstate, _blob_with(blob, at, bad))
            assert any("non-finite number" in m for st_, _, m in log if st_ >= FMI2_ERROR), (name, log)
    finally:
        s.free()


@pytest.mark.parametrize("damage", ["missing", "folder", "not-utf8", "no-resources"])
def test_missing_or_unreadable_plant_description_is_named(damage, tmp_path_factory):
    """A preset whose resources/plant.toml is missing or unreadable fails to instantiate with a
    message naming the resource and where it was looked for, not "different builds" (issue 10, 8)."""
    import fmpy
    import shutil
    from fmpy import read_model_description
    from fmpy.fmi2 import FMU2Slave

    fmu = helpers.require_fmu(helpers.FMU_DIR / "hst.fmu")
    d = tmp_path_factory.mktemp(f"hst-{damage}")
    fmpy.extract(str(fmu), unzipdir=str(d))
    res = d / "resources"
    plant = res / "plant.toml"
    if damage == "missing":
        plant.unlink()
    elif damage == "folder":
        plant.unlink()
        plant.mkdir()
    elif damage == "not-utf8":
        plant.write_bytes(b"\xff\xfe not text")
    else:
        shutil.rmtree(res)
    md = read_model_description(str(fmu))
    inst = f"hst-{damage}"
    slave = FMU2Slave(guid=md.guid, unzipDirectory=str(d), modelIdentifier="hst", instanceName=inst)
    with capture_log(inst) as log:
        with pytest.raises(Exception, match="Failed to instantiate"):
            slave.instantiate(callbacks=helpers.CALLBACKS, loggingOn=True)
    slave.freeLibrary()
    text = " ".join(m for st, _, m in log if st >= FMI2_ERROR)
    assert "plant.toml" in text and str(res) in text, text
    expected = {
        "missing": f"the resources folder {res} holds no plant.toml",
        "no-resources": f"the resources folder {res} does not exist",
        "folder": f"fmi2Instantiate: {plant}: ",  # the file and why it cannot be read
        "not-utf8": f"fmi2Instantiate: {plant}: ",
    }[damage]
    assert expected in text, text


def test_log_calls_line_has_the_call_status(new_slave):
    """The logCalls line of a refused call is labelled with the call's status (issue 10, 9)."""
    inst = "calls-status"
    s = new_slave(inst, logging_on=True)
    s.fmu.setDebugLogging(True, ["logCalls"])
    with capture_log(inst) as log:
        expect_error(s.fmu.setReal, [s.vr("mass")], [-1.0])
        s.fmu.setReal([s.vr("mass")], [120.0])
    calls = [(st, m) for st, cat, m in log if cat == "logCalls"]
    vr = s.vr("mass")
    assert (FMI2_ERROR, f"fmi2SetReal(vr = [{vr}]) -> Error") in calls, calls
    assert (0, f"fmi2SetReal(vr = [{vr}]) -> Ok") in calls, calls
