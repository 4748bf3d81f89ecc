"""Model Exchange (issue 14): every FMU declares <ModelExchange> beside <CoSimulation>, implemented
by the same binary. Checked here with fmpy: its CVODE (BDF, dense Newton, atol = rtol * nominal)
and an explicit Euler at a small step reproduce SPEC's traces; CVODE passes every preset's kinks
without a step-size collapse; every preset's default experiment in ME agrees with its CS run;
fmpy's validation is clean; the directional derivatives (from the engine's Jacobian) agree with
central differences taken through the C API, kinks handled.

The ME runs drive the FMU themselves (fmpy's FMU2Model and its CVodeSolver) rather than through
simulate_fmu, so that the inputs are held over each 1 ms row exactly as the traces were computed
(SPEC.md, "How the traces were computed": the inputs of row k from t_k to t_k+1; CVODE is stopped
at every row), and so that CVODE's own step counts can be read."""

from __future__ import annotations

import shutil
import zipfile
from ctypes import POINTER, byref, c_double, c_int, c_long, c_void_p
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Model
from fmpy.sundials import CVodeSolver
from fmpy.sundials.libraries import sundials_cvode
from fmpy.validation import validate_fmu

import helpers

REL_TOL = 1e-3  # the traces' acceptance threshold (test_reference_traces.py)
TRACES = helpers.trace_files()
# As in test_reference_traces.py: on the Stribeck trace the plant amplifies integration errors
# about 4000-fold around 13.95 s, so it is checked at rtol 1e-8 (CS does the same).
SOLVER_RTOL = {"effect_cylinder_stribeck": 1e-10}
# Explicit Euler's step where 10 us is not enough: its first-order error on the Stribeck trace
# (which amplifies errors, as CVODE's rtol above shows) was 4.5e-3 of a range at 10 us and 8.8e-4
# at 2 us, proportional to the step: 1 us leaves a margin.
EULER_STEP = {"effect_cylinder_stribeck": 1e-6}
PRESET_FMUS = sorted(p for p in helpers.FMU_DIR.glob("*.fmu"))
STOP_S = 2.0  # of the default experiments run through the kinks with CVODE

# Both integrators' rtol in the ME vs CS comparison (see its test). The loader at 1e-13: its
# open pilot check valve passes between two 15 bar volumes a flow whose whole range, 2.8e-9
# m3/s, is 0.14 Pa of their difference, 1e-7 of the pressures, so that 1e-4 of it asks the
# pressures to 1e-11 (measured, the runs' difference: 2.9e-10 m3/s at 1e-9, 6.5e-12 at 1e-11,
# 1.5e-12 at 1e-12, 8.7e-14 at 1e-13). hst at 1e-13 too: over its whole 10 s at rest its units'
# flows are round-off small (pump.q's range is the floor, 1e-13 m3/s), and at 1e-11 the two
# runs' pressures, 1e-5 Pa apart, give flows 6.5e-16 m3/s apart through the leak coefficients
# (6.5e-3 of that range; 6e-5 at 1e-13). The others at 1e-11: at 1e-13 the Co-Simulation
# integrator gives up at eha_vane's end stop (its step falls to 1e-14 s).
ME_CS_RTOL = {"loader_lift": 1e-13, "hst": 1e-13}


def _cvode(name, *argtypes):
    # CVODE's functions that fmpy does not bind: its stop time and its counters.
    f = getattr(sundials_cvode, name)
    f.argtypes, f.restype = [c_void_p, *argtypes], c_int
    return f


CVodeSetStopTime = _cvode("CVodeSetStopTime", c_double)
CVodeGetNumSteps = _cvode("CVodeGetNumSteps", POINTER(c_long))
CVodeGetNumErrTestFails = _cvode("CVodeGetNumErrTestFails", POINTER(c_long))


class _NoInput:
    """fmpy's CVodeSolver calls input.apply(t) in its root function; inputs are set here by hand."""

    def apply(self, t, **_):
        pass


def _unzip(fmu: Path, tmp: Path) -> Path:
    d = tmp / fmu.stem
    if not d.exists():
        with zipfile.ZipFile(fmu) as z:
            z.extractall(d)
    return d


class Me:
    """One ME instance of an FMU, initialized with start values and inputs, in continuous-time mode."""

    def __init__(self, fmu: Path, tmp: Path, start_values=None, inputs=None, tolerance=None, name="me"):
        self.md = read_model_description(str(fmu))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.dir = _unzip(fmu, tmp)
        self.fmu = FMU2Model(
            guid=self.md.guid,
            unzipDirectory=str(self.dir),
            modelIdentifier=self.md.modelExchange.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate(callbacks=helpers.CALLBACKS, loggingOn=False)
        self.fmu.setupExperiment(tolerance=tolerance, startTime=0.0)
        self.set(start_values or {})
        self.fmu.enterInitializationMode()
        self.set(inputs or {})
        self.fmu.exitInitializationMode()
        self.event_iteration()
        self.fmu.enterContinuousTimeMode()
        self.nx = self.md.numberOfContinuousStates
        self.nz = self.md.numberOfEventIndicators
        self.states = [d.variable.derivative for d in self.md.derivatives]

    def event_iteration(self):
        while True:
            info = self.fmu.newDiscreteStates()
            if not info[0]:
                return info

    def set(self, values: dict):
        for name, value in values.items():
            v = self.vars[name]
            if v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(value)])
            else:
                self.fmu.setReal([v.valueReference], [float(value)])

    def vr(self, name):
        return self.vars[name].valueReference

    def get(self, names) -> np.ndarray:
        return np.array(self.fmu.getReal([self.vr(n) for n in names]))

    def x(self) -> np.ndarray:
        x = np.zeros(self.nx)
        self.fmu.getContinuousStates(x.ctypes.data_as(POINTER(c_double)), self.nx)
        return x

    def set_x(self, x: np.ndarray):
        x = np.ascontiguousarray(x, dtype=np.float64)
        self.fmu.setContinuousStates(x.ctypes.data_as(POINTER(c_double)), self.nx)

    def dx(self) -> np.ndarray:
        dx = np.zeros(self.nx)
        self.fmu.getDerivatives(dx.ctypes.data_as(POINTER(c_double)), self.nx)
        return dx

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def run_cvode(me: Me, times, inputs: dict, outputs, rtol, restart=True):
    """Integrates row by row with CVODE, stopped at every row's end, the inputs of row k held over
    it; returns the outputs at every row (the first from the initial state) and CVODE's counts.
    With restart (for inputs that jump at every row) each row ends in an input event and a
    restart of CVODE; without, CVODE goes on across the rows (only stopped at their ends)."""
    solver = CVodeSolver(
        nx=me.nx,
        nz=me.nz,
        get_x=me.fmu.getContinuousStates,
        set_x=me.fmu.setContinuousStates,
        get_dx=me.fmu.getDerivatives,
        get_z=me.fmu.getEventIndicators,
        get_nominals=me.fmu.getNominalsOfContinuousStates,
        set_time=me.fmu.setTime,
        input=_NoInput(),
        startTime=float(times[0]),
        maxStep=float(times[-1] - times[0]) / 50.0,
        relativeTolerance=rtol,
        maxNumSteps=5000,
    )
    names = list(inputs)
    vrs = [me.vr(n) for n in names]
    out_vrs = [me.vr(n) for n in outputs]
    res = np.zeros((len(times), len(outputs)))
    res[0] = me.fmu.getReal(out_vrs)
    t = float(times[0])
    events = 0
    totals = {"steps": 0, "error_test_failures": 0}  # of the finished CVODE runs (before resets)
    worst_row, worst_at = 0, float(times[0])  # the most steps a row took per (re)start in it, and where
    for k in range(len(times) - 1):
        if names:
            me.fmu.setReal(vrs, [float(inputs[n][k]) for n in names])
        t1 = float(times[k + 1])
        CVodeSetStopTime(solver.cvode_mem, t1)
        row_steps, row_events = -count(solver)["steps"], 0
        while True:
            returned, roots, t = solver.step(t, t1)
            me.fmu.setTime(t)
            me.fmu.completedIntegratorStep()
            # fmpy reports CVODE's return at the stop time as an event too: a root is one.
            if not (returned and np.any(roots)):
                break
            # A kink the model declared an event indicator for: an event, then on from there.
            events += 1
            row_events += 1
            me.fmu.enterEventMode()
            me.event_iteration()
            me.fmu.enterContinuousTimeMode()
            counted = count(solver)
            totals = {key: totals[key] + counted[key] for key in totals}
            row_steps += counted["steps"]
            solver.reset(t)
            if t >= t1 - 1e-12 * max(1.0, abs(t1)):
                break
        res[k + 1] = me.fmu.getReal(out_vrs)
        counted = count(solver)
        # Each (re)start climbs from CVODE's initial step size: steps per start of the row.
        if (row_steps + counted["steps"]) / (1 + row_events) > worst_row:
            worst_row, worst_at = (row_steps + counted["steps"]) / (1 + row_events), float(times[k])
        if not restart:
            continue
        # The held inputs jump at every row: an input event, as fmpy handles one (an event
        # iteration, and the integrator restarted there).
        me.fmu.enterEventMode()
        me.event_iteration()
        me.fmu.enterContinuousTimeMode()
        totals = {key: totals[key] + counted[key] for key in totals}
        solver.reset(t)
    if not restart:
        counted = count(solver)
        totals = {key: totals[key] + counted[key] for key in totals}
    return res, {**totals, "events": events, "most_steps_per_start": worst_row, "in_the_row_at_s": worst_at}


def count(solver):
    """CVODE's counters since its last (re)initialization."""
    steps, fails = c_long(), c_long()
    CVodeGetNumSteps(solver.cvode_mem, byref(steps))
    CVodeGetNumErrTestFails(solver.cvode_mem, byref(fails))
    return {"steps": steps.value, "error_test_failures": fails.value}


def run_euler(me: Me, times, inputs: dict, outputs, h):
    """Explicit Euler at step h (a divisor of the row interval), the inputs of row k held."""
    names = list(inputs)
    vrs = [me.vr(n) for n in names]
    out_vrs = [me.vr(n) for n in outputs]
    res = np.zeros((len(times), len(outputs)))
    res[0] = me.fmu.getReal(out_vrs)
    x = me.x()
    for k in range(len(times) - 1):
        if names:
            me.fmu.setReal(vrs, [float(inputs[n][k]) for n in names])
        n = int(round((times[k + 1] - times[k]) / h))
        for j in range(n):
            me.fmu.setTime(float(times[k]) + j * h)
            me.set_x(x)
            x = x + h * me.dx()
        me.fmu.setTime(float(times[k + 1]))
        me.set_x(x)
        me.fmu.completedIntegratorStep()
        res[k + 1] = me.fmu.getReal(out_vrs)
    return res


def check_trace(tr, res, rows=None):
    """max |sim - ref| <= 1e-3 of the channel's range (over the whole trace), per channel."""
    rows = slice(None) if rows is None else rows
    worst, failures = {}, []
    for j, ch in enumerate(tr.outputs):
        ref_all = tr.data[ch]
        span = float(ref_all.max() - ref_all.min())
        ref = ref_all[rows]
        err = np.abs(res[:, j] - ref)
        k = int(np.argmax(err))
        worst[ch] = float(err[k] / span)
        if not np.all(np.isfinite(res[:, j])) or err[k] > REL_TOL * span:
            failures.append(f"{ch}: {err[k] / span:.3g} of the range at t = {tr.data['time'][rows][k]:.3f} s")
    return worst, failures


def test_every_fmu_declares_model_exchange_with_the_same_identifier():
    assert PRESET_FMUS, "no FMUs: run `cargo build --release`"
    for fmu in PRESET_FMUS:
        md = read_model_description(str(fmu))
        assert md.modelExchange is not None, fmu.name
        assert md.coSimulation is not None, fmu.name
        assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier == fmu.stem
        assert md.modelExchange.providesDirectionalDerivative and md.coSimulation.providesDirectionalDerivative
        assert md.numberOfContinuousStates == len(md.derivatives) > 0
        # Every derivative names its state, a continuous Real; the states are distinct.
        states = [d.variable.derivative for d in md.derivatives]
        assert len({s.name for s in states}) == len(states)
        for d in md.derivatives:
            assert d.variable.name == f"der({d.variable.derivative.name})"
            assert d.variable.derivative.variability == "continuous"
        # The oil's temperature and the five energy integrals are states of every FMU.
        names = [s.name for s in states]
        assert [n.split(".")[-1] for n in names[-5:]] == [
            "E_supplied", "E_regenerated", "E_delivered", "E_assisted", "E_loss"
        ], names


@pytest.mark.parametrize("fmu", ["eha_crane", "eha_crane_torque"])
def test_contract_states_are_the_contract_variables(fmu):
    """SPEC's variables keep their names and value references (those of the CS contract: the first
    variables, unchanged); the states that SPEC publishes are those variables."""
    md = read_model_description(str(helpers.FMU_DIR / f"{fmu}.fmu"))
    states = [d.variable.derivative.name for d in md.derivatives]
    expected = ["p_A", "p_B", "x_rod", "v_rod", "accumulator.V_oil", "thermal_viscosity.T_oil"]
    if fmu == "eha_crane_torque":
        expected.insert(2, "motor_speed")
    assert states[: len(expected)] == expected
    # What ME adds comes after SPEC's variables: derivatives only (every state is a contract
    # variable); after them only the restart parameters of multiple shooting (docs/diagnosis.md).
    by_vr = sorted(md.modelVariables, key=lambda v: v.valueReference)
    first_added = next(i for i, v in enumerate(by_vr) if v.name.startswith("der("))
    ders = [v for v in by_vr[first_added:] if v.name.startswith("der(")]
    assert by_vr[first_added:first_added + len(ders)] == ders and len(ders) >= len(expected)
    restarts = by_vr[first_added + len(ders):]
    assert restarts and all(v.causality == "parameter" and v.name.rsplit(".", 1)[1] in ("p_start", "v_start", "w_start")
                            for v in restarts), [v.name for v in restarts]
    assert all(v.causality != "local" for v in by_vr[:first_added])
    assert [v.valueReference for v in by_vr] == list(range(len(by_vr)))


@pytest.mark.parametrize("fmu", PRESET_FMUS, ids=[p.stem for p in PRESET_FMUS])
def test_validate_fmu_is_clean(fmu):
    assert validate_fmu(str(fmu)) == []


@pytest.mark.parametrize("path", TRACES, ids=[p.name.removesuffix(".csv.gz") for p in TRACES])
def test_cvode_reproduces_the_trace(path, load_trace, tmp_path_factory):
    tr = load_trace(path)
    name = path.name.removesuffix(".csv.gz")
    rtol = SOLVER_RTOL.get(name, 1e-6)
    t = tr.data["time"]
    inputs = {n: tr.data[n] for n in tr.inputs}
    me = Me(
        helpers.require_fmu(tr.fmu),
        tmp_path_factory.mktemp("me"),
        start_values=tr.start_values,
        inputs={n: inputs[n][0] for n in inputs},
        tolerance=rtol,
    )
    try:
        res, stats = run_cvode(me, t, inputs, tr.outputs, rtol)
    finally:
        me.free()
    worst, failures = check_trace(tr, res)
    rows = len(t) - 1
    print(f"ME CVODE {name}: worst {max(worst.values()):.2e} {worst}; {stats['steps']} steps "
          f"({stats['steps'] / rows:.2f} per 1 ms row), {stats['error_test_failures']} error-test failures, "
          f"{stats['events']} events, at most {stats['most_steps_per_start']:.0f} steps per start in the row at "
          f"{stats['in_the_row_at_s']:.3f} s")
    assert not failures, f"{name}:\n  " + "\n  ".join(failures)
    # No step-size collapse: CVODE restarts at every row (the inputs jump), so it needs a few
    # steps per row from its initial step size up; a collapse at a kink would show as hundreds of
    # steps in a row. Bounds at rtol 1e-6: 10 per row on average, 40 in any row (measured: 6.3 to
    # 7.9 and 12 to 21, the Stribeck trace apart); at a tighter rtol the steps shrink as
    # rtol^(1/5) (BDF up to order 5), and the bounds grow so.
    more = (1e-6 / rtol) ** 0.2
    assert stats["steps"] <= 10 * more * rows and stats["most_steps_per_start"] <= 40 * more, stats


@pytest.mark.parametrize("path", TRACES, ids=[p.name.removesuffix(".csv.gz") for p in TRACES])
def test_explicit_euler_reproduces_the_start_of_the_trace(path, load_trace, tmp_path_factory):
    """Explicit Euler at 10 us (the plant's fastest mode, the end stops' and valves', is a few
    thousand per second: 1e-5 s is well inside Euler's stability limit, and its first-order error
    over a row is small) on the first 0.5 s of every trace, with its effect on (a whole 20 s
    trace is 2e6 Euler steps through Python: minutes per trace)."""
    tr = load_trace(path)
    name = path.name.removesuffix(".csv.gz")
    n = 501
    t = tr.data["time"][:n]
    inputs = {c: tr.data[c][:n] for c in tr.inputs}
    me = Me(helpers.require_fmu(tr.fmu), tmp_path_factory.mktemp("euler"),
            start_values=tr.start_values, inputs={c: inputs[c][0] for c in inputs})
    try:
        res = run_euler(me, t, inputs, tr.outputs, EULER_STEP.get(name, 1e-5))
    finally:
        me.free()
    worst, failures = check_trace(tr, res, rows=slice(0, n))
    print(f"ME Euler {name} (first {t[-1]:.1f} s): worst {max(worst.values()):.2e} {worst}")
    assert not failures, failures


def _real_outputs(md):
    return [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]


# Start values that make a preset's first STOP_S seconds cross the kinks its default experiment
# (a plant settling at rest) does not: the loader lifts 0.1 m with its valves commanded open (the
# PMSM's voltage and current limits, the pilot check valves' opening, the 1 mm rule).
EXCITATIONS = {
    "loader_lift": {"drive.x_ref": 0.3, "drive.lhv_command": 1.0, "lhv_A.command": 1.0, "lhv_B.command": 1.0},
}
# The presets whose run must cross an event indicator (the others stay off their kinks then).
CROSSES = {"eha_vane": "the servo's torque limit, the jack's end stop", "hst": "a make-up valve cracking",
           "loader_lift": "the PMSM's limits, the 1 mm rule"}


@pytest.mark.parametrize("fmu", PRESET_FMUS, ids=[p.stem for p in PRESET_FMUS])
def test_cvode_passes_the_presets_kinks_without_a_step_size_collapse(fmu, tmp_path_factory):
    """The presets' kinks beyond SPEC's traces (servo and PMSM limits, the loader's valves): each
    preset's first STOP_S seconds (its default experiment, or EXCITATIONS) with CVODE at rtol 1e-6,
    stopped at every 1 ms row and restarted only at events. A collapse at a kink would show as
    thousands of steps in a row (CVODE's step down at round-off, 1e-14 s); bounds: 3 steps per
    row on average (measured 1.0 to 1.7) and 100 per start of CVODE in any row (each start climbs
    from its initial step; measured 7 to 52, the most where eha_vane's jack bounces on its stop
    with the servo's torque limit flipping sign)."""
    md = read_model_description(str(fmu))
    stop = min(float(md.defaultExperiment.stopTime), STOP_S)
    t = np.arange(0.0, stop + 1e-9, float(md.defaultExperiment.stepSize))
    me = Me(fmu, tmp_path_factory.mktemp("kinks"), inputs=EXCITATIONS.get(fmu.stem, {}), tolerance=1e-6)
    try:
        values, stats = run_cvode(me, t, {}, _real_outputs(md), 1e-6, restart=False)
    finally:
        me.free()
    rows = len(t) - 1
    print(f"{fmu.stem}: {stats['steps']} steps ({stats['steps'] / rows:.2f} per row), {stats['events']} events, "
          f"{stats['error_test_failures']} error-test failures, at most {stats['most_steps_per_start']:.0f} steps "
          f"per start in the row at {stats['in_the_row_at_s']:.3f} s")
    assert np.all(np.isfinite(values))
    if fmu.stem in CROSSES:
        assert stats["events"] > 0, f"no event indicator crossed: expected {CROSSES[fmu.stem]}"
    assert stats["steps"] <= 3 * rows and stats["most_steps_per_start"] <= 100, stats


@pytest.mark.parametrize("fmu", PRESET_FMUS, ids=[p.stem for p in PRESET_FMUS])
def test_default_experiment_in_me_agrees_with_cs(fmu, tmp_path_factory):
    """Both over the FMU's default experiment (no inputs: their start values) on its output grid,
    at rtol 1e-11 both (the loader at 1e-13, see ME_CS_RTOL), so that the difference is the
    interfaces' and not the two integrators' errors. At 1e-9 the integrators differ by more than 1e-4 of some ranges, each converging as
    rtol is tightened (measured against runs at 1e-12): hst's make-up valve opens within a
    millisecond, and its flow sampled mid-way is 2e-11 m3/s (1e-3 of its range) off in both; the
    loader's PMSM currents, which move by 1e-5 of their magnitude at rest, differ by 1e-3 of that
    span. A channel's range is its span, but at least 1e-6 of the largest value of its unit among
    the outputs and the start values (a span at round-off, as of a loss that is zero, is no
    range). The whole experiment, to its stopTime.

    The ME run is CVODE (fmpy's CVodeSolver) stopped at every output point, as an importer with
    a communication grid runs it, not fmpy's simulate_fmu: that lets CVODE step up to 1/50 of
    the run past the output points and the kinks, and a root it finds after such a step is
    placed on the step's interpolant, computed with the law past the kink (hst at rtol 1e-11:
    the charge pressure 0.03 Pa off at the make-up valve's cracking, 3000 times its atol)."""
    md = read_model_description(str(fmu))
    outputs = _real_outputs(md)
    units = {v.name: v.unit for v in md.modelVariables}
    interval = float(md.defaultExperiment.stepSize)
    stop = float(md.defaultExperiment.stopTime)
    rtol = ME_CS_RTOL.get(fmu.stem, 1e-11)
    cs = simulate_fmu(str(fmu), fmi_type="CoSimulation", output=outputs, output_interval=interval,
                      stop_time=stop, relative_tolerance=rtol)
    model = Me(fmu, tmp_path_factory.mktemp("me_cs"), tolerance=rtol)
    try:
        values, _ = run_cvode(model, cs["time"], {}, outputs, rtol, restart=False)
    finally:
        model.free()
    me = {ch: values[:, j] for j, ch in enumerate(outputs)}
    me["time"] = cs["time"]
    largest = _largest_per_unit(md)
    for ch in outputs:
        largest[units[ch]] = max(largest.get(units[ch], 0.0), float(np.max(np.abs(cs[ch]))))
    worst = (0.0, None)
    failures = []
    for ch in outputs:
        span = float(cs[ch].max() - cs[ch].min())
        span = max(span, 1e-6 * largest[units[ch]])
        err = float(np.max(np.abs(cs[ch] - me[ch])))
        if span == 0.0:
            assert err == 0.0, ch
            continue
        if err / span > worst[0]:
            worst = (err / span, ch)
        if err > 1e-4 * span:
            failures.append(f"{ch}: {err / span:.3g} of its range {span:.6g}")
    print(f"{fmu.stem}: ME vs CS worst {worst[0]:.2e} of the range ({worst[1]})")
    assert not failures, failures


def _largest_per_unit(md) -> dict:
    """The largest magnitude of each unit among the start values of the parameters and inputs."""
    out = {}
    for v in md.modelVariables:
        if v.type == "Real" and v.start is not None and v.unit is not None:
            out[v.unit] = max(out.get(v.unit, 0.0), abs(float(v.start)))
    return out


class _Differences:
    """Central differences through the C API (fmi2SetContinuousStates, or fmi2SetReal on an input,
    then fmi2GetReal) at one point of a plant, one known at a time, with steps of 1e-5 of the
    known's magnitude or nominal (the FMU's own are eps^(1/3), 6e-6: another step and another
    path, so that the comparison checks the FMU's derivatives and not a copy of its arithmetic)."""

    def __init__(self, me: Me, unknowns, knowns, nominal):
        self.me, self.unknowns, self.knowns, self.nominal = me, unknowns, knowns, np.asarray(nominal)
        self.u_vrs = [me.vr(n) for n in unknowns]
        self.state_names = [s.name for s in me.states]

    def _value(self, j):
        name = self.knowns[j]
        if name in self.state_names:
            return self.me.x()[self.state_names.index(name)]
        return self.me.get([name])[0]

    def shift(self, j, offset):
        """Moves known j by `offset` (until moved back)."""
        me, name = self.me, self.knowns[j]
        if name in self.state_names:
            x = me.x()
            x[self.state_names.index(name)] += offset
            me.set_x(x)
        else:
            me.fmu.setReal([me.vr(name)], [me.get([name])[0] + offset])

    def _at(self, j, offset):
        """The unknowns with known j moved by `offset`, then put back exactly."""
        me, name = self.me, self.knowns[j]
        if name in self.state_names:
            x0 = me.x()
            x = x0.copy()
            x[self.state_names.index(name)] += offset
            me.set_x(x)
            values = np.array(me.fmu.getReal(self.u_vrs))
            me.set_x(x0)
        else:
            u0 = me.get([name])[0]
            me.fmu.setReal([me.vr(name)], [u0 + offset])
            values = np.array(me.fmu.getReal(self.u_vrs))
            me.fmu.setReal([me.vr(name)], [u0])
        return values

    def step(self, j):
        return 1e-5 * max(abs(self._value(j)), self.nominal[j])

    def column(self, j):
        """Column j: Richardson's extrapolation of the central differences at h and h/2
        (truncation error O(h^4), a reference better than the FMU's plain central difference
        at its own step), and what shows that no slope is defined at the
        point's scale: the one-sided differences at h (forward, backward) and the two central
        differences, which agree to h f'' (1e-5 of the slope) and O(h^2) (1e-10) where smooth."""
        h = self.step(j)
        f0 = np.array(self.me.fmu.getReal(self.u_vrs))
        fp, fm = self._at(j, h), self._at(j, -h)
        hp, hm = self._at(j, h / 2), self._at(j, -h / 2)
        d1, d2 = (fp - fm) / (2 * h), (hp - hm) / h
        one_sided = np.abs((fp - f0) / h - (f0 - fm) / h)
        # Where smooth, the one-sided differences agree to h f'' (1e-5 of the slope), the
        # central ones to O(h^2) (1e-10): 1e-4 and 1e-7 of the scale are far beyond either.
        return (4 * d2 - d1) / 3, np.maximum(one_sided * 1e-3, np.abs(d1 - d2))


def _operating_points(fmu: Path):
    """(start values, inputs per row, times) to run to, for three operating points of a plant: the
    contract FMUs along the first 3 s of their SPEC cycles, the presets along their default
    experiment (their inputs at their start values)."""
    if fmu.stem in ("eha_crane", "eha_crane_torque"):
        tr = helpers.load_trace(helpers.TRACE_DIR / ("base_cycle.csv.gz" if fmu.stem == "eha_crane" else "torque_cycle.csv.gz"))
        n = 3001 if fmu.stem == "eha_crane" else 2001
        t = tr.data["time"][:n]
        return {c: tr.data[c][:n] for c in tr.inputs}, t, [(n - 1) // 3, 2 * (n - 1) // 3, n - 1]
    md = read_model_description(str(fmu))
    stop = float(md.defaultExperiment.stopTime)
    t = np.linspace(0.0, 0.6 * stop, 7)
    return {}, t, [2, 4, 6]


@pytest.mark.parametrize("fmu", PRESET_FMUS, ids=[p.stem for p in PRESET_FMUS])
def test_directional_derivatives_agree_with_central_differences(fmu, tmp_path_factory):
    """Every derivative and output with respect to every state and input, at three operating
    points along a run (SPEC's cycles on the contract FMUs, the default experiment on the
    presets): each entry of the Jacobian, in the known's nominal units (d unknown_i / d known_j
    times known_j's nominal), to 1e-6 of its scale. The scale of an entry is the largest entry of
    its unit in its row or in its column (a loss computed as power in minus power out is zero to
    the round-off of those powers, which the other entries of its unit in the column measure),
    and at least 1e-6 of the largest value of its unit in the plant.

    Kinks: where a law has a kink (a valve at cracking, a closed valve's clamped opening, a rod at
    a stop, the energy split at zero power) or a singular point (|w|^2.5 at rest) within the
    steps, no slope is defined at the point. Such an entry shows it: its forward and backward
    differences, or its central differences at h and h/2, disagree by more than 1e-4 of its
    scale (where the laws are smooth they agree to 1e-5 of the slope, or to 1e-10). Its column is
    then checked on either side instead, at the point moved by +-4 h along the known (past a
    kink within h, 3 h from it), where every entry of the column must agree to 1e-6. An entry
    that fails with no kink shown is a failure, and so is any entry of a moved column."""
    inputs, t, points = _operating_points(fmu)
    me = Me(fmu, tmp_path_factory.mktemp("dd"), inputs={n: inputs[n][0] for n in inputs})
    md = me.md
    states = [s.name for s in me.states]
    input_names = [v.name for v in md.modelVariables if v.causality == "input"]
    unknowns = [d.variable.name for d in md.derivatives] + _real_outputs(md)
    knowns = states + input_names
    units = {v.name: v.unit for v in md.modelVariables}
    unit_of = np.array([units[n] for n in unknowns])
    same_unit = [np.flatnonzero(unit_of == u) for u in unit_of]
    largest = _largest_per_unit(md)
    nominal_x = np.zeros(me.nx)
    me.fmu.getNominalsOfContinuousStates(nominal_x.ctypes.data_as(POINTER(c_double)), me.nx)
    u_vrs = [me.vr(n) for n in unknowns]
    worst, moved, failures = 0.0, [], []

    def floor():
        """1e-6 of the largest value of each row's unit (start values and unknowns now)."""
        f = {}
        for name, v in zip(unknowns, np.abs(me.get(unknowns))):
            f[units[name]] = max(f.get(units[name], largest.get(units[name], 0.0)), v)
        return np.array([1e-6 * f[units[n]] for n in unknowns])

    def check(diff, j, row_max, low):
        """Column j here (the rows' scales those of the operating point, also where a column
        is moved off a kink): the FMU's and the differences' columns, the error relative to
        each entry's scale, and whether each entry shows a kink."""
        dd = np.array(me.fmu.getDirectionalDerivative(u_vrs, [me.vr(knowns[j])], [1.0]))
        fd, spread = diff.column(j)
        n = diff.nominal[j]
        col = np.abs(fd) * n
        scale = np.maximum.reduce([row_max, np.array([col[k].max() for k in same_unit]), low])
        scale = np.where(scale > 0, scale, np.inf)
        return dd, fd, np.abs(dd - fd) * n / scale, spread * n / scale > 1e-7

    try:
        done = 0
        for p in points:
            if p > done:
                run_cvode(me, t[done : p + 1], {n: inputs[n][done:p] for n in inputs}, [], 1e-6)
                done = p
            where = f"{fmu.stem} at t = {t[p]:.3f} s"
            u_nominal = [max(abs(me.get([n])[0]), 1.0) for n in input_names]
            nominal = np.array(list(nominal_x) + u_nominal)
            diff = _Differences(me, unknowns, knowns, nominal)
            low = floor()
            # The rows' scales need the whole Jacobian first.
            row_max = np.max(np.abs(np.array([diff.column(j)[0] for j in range(len(knowns))]).T) * nominal, axis=1)
            for j in range(len(knowns)):
                dd, fd, rel, kink = check(diff, j, row_max, low)
                bad = rel > 1e-6
                failures += [f"{where}: d {unknowns[i]} / d {knowns[j]}: {dd[i]:.9g} vs {fd[i]:.9g}"
                             for i in np.flatnonzero(bad & ~kink)]
                worst = max(worst, float(np.max(rel[~kink], initial=0.0)))
                if not np.any(bad & kink):
                    continue
                # A kink within the steps: the column on either side of it, as near as the
                # laws are smooth at the steps' scale there (a power law's singularity, as of an
                # opening's area at 0, reaches further than a kink).
                moved.append(f"d {unknowns[np.flatnonzero(bad & kink)[0]]} / d {knowns[j]} at t = {t[p]:.3f} s")
                h = diff.step(j)
                for side in (1.0, -1.0):
                    pending = bad & kink
                    for distance in (4.0, 40.0, 400.0):
                        diff.shift(j, side * distance * h)
                        try:
                            dd2, fd2, rel2, kink2 = check(diff, j, row_max, floor())
                        finally:
                            diff.shift(j, -side * distance * h)
                        worst = max(worst, float(np.max(rel2[~kink2], initial=0.0)))
                        failures += [f"{where}, {knowns[j]} moved by {side * distance:+.0f} h: d {unknowns[i]} / d "
                                     f"{knowns[j]}: {dd2[i]:.9g} vs {fd2[i]:.9g}"
                                     for i in np.flatnonzero((rel2 > 1e-6) & ~kink2)]
                        pending = pending & (rel2 > 1e-6) & kink2
                        if not pending.any():
                            break
                    failures += [f"{where}: d {unknowns[i]} / d {knowns[j]}: no smooth point within 400 h "
                                 f"{'above' if side > 0 else 'below'}" for i in np.flatnonzero(pending)]
            # The seeded call is J v, to round-off of the columns' sum.
            dd_all = np.array([me.fmu.getDirectionalDerivative(u_vrs, [me.vr(k)], [1.0]) for k in knowns]).T
            seed = np.linspace(0.5, 1.5, len(knowns)) / nominal
            combined = np.array(me.fmu.getDirectionalDerivative(u_vrs, [me.vr(k) for k in knowns], list(seed)))
            assert np.allclose(combined, dd_all @ seed, rtol=1e-9, atol=1e-12 * np.max(np.abs(dd_all @ seed), initial=1.0))
    finally:
        me.free()
    print(f"{fmu.stem}: directional derivatives vs central differences, worst {worst:.2e} of the scale "
          f"({len(unknowns)} unknowns x {len(knowns)} knowns at {len(points)} points; {len(moved)} columns "
          f"checked either side of a kink, as {moved[:6]})")
    assert not failures, f"{len(failures)} entries:\n  " + "\n  ".join(failures[:12])


def test_an_effects_own_state_in_me_agrees_with_cs(tmp_path_factory):
    """An effect with a state of its own (LuGre friction on the boom cylinder's rod, F_c 200 N,
    switched on through its start values) is a continuous state of Model Exchange with its
    derivative, and CVODE on it reproduces Co-Simulation: the boom driven at a constant 20 rad/s
    of the pump shaft for 0.5 s, both at rtol 1e-10, every output within 1e-4 of its range."""
    fmu = helpers.FMU_DIR / "eha_crane_boom.fmu"
    md = read_model_description(str(fmu))
    names = [d.variable.name for d in md.derivatives]
    assert "der(cylinder.friction_lugre.z)" in names, names
    start = {"cylinder.friction_lugre.enabled": True, "cylinder.friction_lugre.F_c": 200.0,
             "drive.speed": 20.0}
    outputs = ["cylinder.x", "A.p", "B.p", "cylinder.friction_lugre.F", "cylinder.friction_lugre.z"]
    rtol = 1e-10
    cs = simulate_fmu(str(fmu), fmi_type="CoSimulation", output=outputs, output_interval=1e-3,
                      stop_time=0.5, relative_tolerance=rtol, start_values=start)
    model = Me(fmu, tmp_path_factory.mktemp("me_lugre"), start_values=start, tolerance=rtol)
    try:
        values, _ = run_cvode(model, cs["time"], {}, outputs, rtol, restart=False)
    finally:
        model.free()
    # The brush is loaded: the rod slides and the friction is its Coulomb level or more.
    assert float(np.max(np.abs(cs["cylinder.friction_lugre.F"]))) >= 200.0
    for j, ch in enumerate(outputs):
        span = float(cs[ch].max() - cs[ch].min())
        err = float(np.max(np.abs(cs[ch] - values[:, j])))
        print(f"{ch}: ME vs CS {err / span:.2e} of its range {span:.4g}")
        assert span > 0.0 and err <= 1e-4 * span, f"{ch}: {err:.3g} of its range {span:.3g}"
