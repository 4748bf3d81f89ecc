"""Shared helpers of the Python test suite: paths, trace loading, a thin FMU2Slave wrapper.

Everything physical here comes from /work/shared/reference/SPEC.md as copied into the traces under
tests/data (the tests never read /work/shared).
"""

from __future__ import annotations

import functools
import gzip
import json
import re
import threading
from contextlib import contextmanager
from ctypes import byref
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from fmpy import calloc, free
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "fmu"
TRACE_DIR = ROOT / "tests" / "data" / "traces"
MEASURED_DIR = ROOT / "tests" / "data" / "measured"

SPEED_FMU = FMU_DIR / "eha_crane.fmu"
TORQUE_FMU = FMU_DIR / "eha_crane_torque.fmu"

# SPEC.md, "FMI names (a contract)".
SPEED_INPUTS = ["motor_speed", "load_force"]
TORQUE_INPUTS = ["motor_torque", "load_force"]
SPEED_OUTPUTS = ["x_rod", "v_rod", "p_A", "p_B", "p_R", "motor_torque"]
TORQUE_OUTPUTS = ["x_rod", "v_rod", "p_A", "p_B", "p_R", "motor_speed"]

# SPEC.md, "Parameters (defaults)": the plant parameters and their default values.
PLANT_PARAMETERS = {
    "d_piston": 0.060,
    "d_rod": 0.030,
    "stroke": 0.400,
    "V_A0": 2.0e-4,
    "V_B0": 2.0e-4,
    "mass": 100.0,
    "b_visc": 3000.0,
    "k_end": 1e8,
    "b_end": 2e4,
    "x0": 0.10,
    "D_A_rev": 13.03e-6,
    "D_B_rev": 9.35e-6,
    "K_leak_A": 1e-12,
    "K_leak_B": 1e-12,
    "B_pump": 1e-3,
    "beta": 0.8e9,
    "V_acc": 0.7e-3,
    "p_pre": 4e5,
    "n_poly": 1.4,
    "p_R0": 6e5,
    "cv_crack": 2.5e5,
    "K_cv": 2e-9,
    "rv_set": 30e5,
    "K_rv": 2e-9,
}
J_MOTOR_DEFAULT = 2e-3  # SPEC.md, torque-driven variant only

# SPEC.md, "Effects": each effect and its parameters.
EFFECTS = {
    "cylinder_coulomb": ["F_c", "v_c"],
    "cylinder_stribeck": ["F_s", "v_s", "v_c"],
    "cylinder_pressure_friction": ["k_pf", "v_c"],
    "cross_piston_leakage": ["K_i"],
    "rod_seal_leakage": ["K_e"],
    "pump_coulomb_torque": ["T_c", "w_c"],
    "pump_pressure_torque": ["c_p", "w_c"],
    "entrained_air": ["X0"],
    "turbulent_pump_leakage": ["K_t"],
    "speed_dependent_leakage": ["C2"],
}

# The brief of the FMUs: further outputs besides SPEC's six.
EXTRA_OUTPUTS = [
    "T_shaft", "pump_A.q", "pump_B.q", "pump_A.q_leak", "pump_B.q_leak",
    "check_valve_A.q", "check_valve_B.q", "relief_valve_A.q", "relief_valve_B.q",
    "accumulator.V_oil", "cylinder.F_friction", "cylinder.F_end",
    "cylinder_coulomb.F", "cylinder_stribeck.F", "cylinder_pressure_friction.F",
    "cross_piston_leakage.q", "rod_seal_leakage.q", "pump_coulomb_torque.T",
    "pump_pressure_torque.T", "entrained_air.beta_A", "entrained_air.beta_B",
    "turbulent_pump_leakage.q_A", "turbulent_pump_leakage.q_B",
    "speed_dependent_leakage.q_A", "speed_dependent_leakage.q_B",
]

FMI2_ERROR = 3

# Worst relative error (max |sim - ref| / range, time) per trace and channel, filled by
# test_reference_traces.py and printed by conftest.py at the end of the run.
WORST_ERRORS: dict[str, dict[str, tuple[float, float]]] = {}

# fmi2Functions.h: the common functions and those of Co-Simulation.
FMI2_CS_FUNCTIONS = """
fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate fmi2Reset
fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger fmi2SetBoolean
fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate fmi2SerializedFMUstateSize
fmi2SerializeFMUstate fmi2DeSerializeFMUstate fmi2GetDirectionalDerivative
fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives fmi2DoStep fmi2CancelStep fmi2GetStatus
fmi2GetRealStatus fmi2GetIntegerStatus fmi2GetBooleanStatus fmi2GetStringStatus
""".split()


def require_fmu(path: Path) -> Path:
    """Fails (never skips) when an FMU has not been built."""
    if not path.is_file():
        shown = path.relative_to(ROOT) if path.is_relative_to(ROOT) else path
        pytest.fail(
            f"{shown} is missing: run `cargo build --release` in {ROOT} first "
            "(it builds and packages fmu/*.fmu)",
            pytrace=False,
        )
    return path


# ----------------------------------------------------------------------------------------------
# Traces
# ----------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Trace:
    name: str
    path: Path
    comments: tuple[str, ...]
    columns: tuple[str, ...]
    data: np.ndarray  # structured array, one field per column
    start_values: dict

    @property
    def torque_driven(self) -> bool:
        return "motor_torque" in self.columns[1:3]

    @property
    def inputs(self) -> list[str]:
        return TORQUE_INPUTS if self.torque_driven else SPEED_INPUTS

    @property
    def outputs(self) -> list[str]:
        return [c for c in self.columns if c != "time" and c not in self.inputs]

    @property
    def fmu(self) -> Path:
        return TORQUE_FMU if self.torque_driven else SPEED_FMU

    def input_signals(self, n: int | None = None) -> np.ndarray:
        """The structured array of time and the input columns that fmpy's `input=` takes."""
        names = ["time"] + self.inputs
        dtype = [(c, np.float64) for c in names]
        rows = self.data if n is None else self.data[:n]
        out = np.zeros(len(rows), dtype=dtype)
        for c in names:
            out[c] = rows[c]
        return out


_EFFECT_HEADER = re.compile(r"only effect (\w+) on: (\{.*\})\s*$")


def parse_start_values(comment: str) -> dict:
    """Start values from a trace's first comment line.

    `# reference plant, speed-driven, only effect cylinder_coulomb on: {"F_c": 300.0, "v_c": 0.001}`
    gives {"cylinder_coulomb.enabled": True, "cylinder_coulomb.F_c": 300.0, "cylinder_coulomb.v_c": 0.001};
    a trace with all effects off gives {}.
    """
    m = _EFFECT_HEADER.search(comment)
    if m is None:
        if "all effects off" not in comment:
            raise ValueError(f"cannot read the effect from the trace header {comment!r}")
        return {}
    effect, params = m.group(1), json.loads(m.group(2))
    values = {f"{effect}.enabled": True}
    values.update({f"{effect}.{k}": float(v) for k, v in params.items()})
    return values


@functools.lru_cache(maxsize=None)
def load_trace(path: Path) -> Trace:
    path = Path(path)
    with gzip.open(path, "rt") as f:
        lines = f.read().splitlines()
    comments = tuple(line for line in lines if line.startswith("#"))
    body = [line for line in lines if line and not line.startswith("#")]
    columns = tuple(body[0].split(","))
    values = np.array([[float(x) for x in line.split(",")] for line in body[1:]], dtype=np.float64)
    data = np.zeros(len(values), dtype=[(c, np.float64) for c in columns])
    for i, c in enumerate(columns):
        data[c] = values[:, i]
    data.setflags(write=False)
    name = path.name.removesuffix(".csv.gz")
    start_values = parse_start_values(comments[0]) if name != "demo_hidden_effect" else {}
    return Trace(name, path, comments, columns, data, start_values)


def trace_files() -> list[Path]:
    return sorted(TRACE_DIR.glob("*.csv.gz"))


def base_cycle() -> Trace:
    return load_trace(TRACE_DIR / "base_cycle.csv.gz")


def base_ranges() -> dict[str, float]:
    """max - min of each output channel of the base cycle reference trace: the scale of the
    tolerances of the tests that compare two runs of the FMU."""
    tr = base_cycle()
    return {c: float(tr.data[c].max() - tr.data[c].min()) for c in tr.outputs}


# ----------------------------------------------------------------------------------------------
# Logging: fmpy's native logger proxy keeps ONE global Python logger (the last one given to
# addLoggerProxy). So one permanent dispatcher is installed, and tests register a list per
# instance name to collect that instance's messages.
# ----------------------------------------------------------------------------------------------

_LOG_LOCK = threading.Lock()
_LOG_SINKS: dict[str, list] = {}


def _dispatch(env, instance_name, status, category, message):
    name = instance_name.decode("utf-8", "replace") if instance_name else ""
    entry = (
        status,
        category.decode("utf-8", "replace") if category else "",
        message.decode("utf-8", "replace") if message else "",
    )
    with _LOG_LOCK:
        sink = _LOG_SINKS.get(name)
    if sink is not None:
        sink.append(entry)
    else:
        label = ["OK", "WARNING", "DISCARD", "ERROR", "FATAL", "PENDING"][status] if 0 <= status <= 5 else status
        print(f"[{label}] {name}: {entry[2]}")


_LOGGER = fmi2CallbackLoggerTYPE(_dispatch)
CALLBACKS = fmi2CallbackFunctions()
CALLBACKS.logger = _LOGGER
CALLBACKS.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
CALLBACKS.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
addLoggerProxy(byref(CALLBACKS))


@contextmanager
def capture_log(instance_name: str):
    """Collects (status, category, message) of every message the instance logs."""
    sink: list = []
    with _LOG_LOCK:
        _LOG_SINKS[instance_name] = sink
    try:
        yield sink
    finally:
        with _LOG_LOCK:
            _LOG_SINKS.pop(instance_name, None)


# ----------------------------------------------------------------------------------------------
# A thin wrapper of fmpy's low-level FMU2Slave
# ----------------------------------------------------------------------------------------------

class Slave:
    """One FMU instance: fmpy's FMU2Slave plus name look-ups. Construct it in the main thread
    (FMU2Slave's constructor changes the working directory while it loads the library)."""

    def __init__(self, unzipdir, md, instance_name="eha", logging_on=False, instantiate=True):
        self.md = md
        self.vars = {v.name: v for v in md.modelVariables}
        self.instance_name = instance_name
        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=str(unzipdir),
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self.logging_on = logging_on
        self.time = 0.0
        if instantiate:
            self.instantiate()

    def instantiate(self):
        self.fmu.instantiate(callbacks=CALLBACKS, loggingOn=self.logging_on)

    def vr(self, name: str) -> int:
        return self.vars[name].valueReference

    def set(self, values: dict):
        """Sets variables by name, Reals and Booleans, one call per variable so that an error names
        exactly one variable."""
        for name, value in values.items():
            v = self.vars[name]
            if v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(value)])
            elif v.type == "Real":
                self.fmu.setReal([v.valueReference], [float(value)])
            else:
                raise TypeError(f"{name}: type {v.type} not handled")

    def get(self, names) -> list:
        reals = [n for n in names if self.vars[n].type == "Real"]
        out = {}
        if reals:
            out.update(zip(reals, self.fmu.getReal([self.vr(n) for n in reals])))
        for n in names:
            if self.vars[n].type == "Boolean":
                out[n] = bool(self.fmu.getBoolean([self.vr(n)])[0])
        return [out[n] for n in names]

    def initialize(self, start_values=None, inputs=None, tolerance=None, start_time=0.0, stop_time=None):
        """setupExperiment, start values, enter/exit initialization mode (inputs set in
        initialization mode, as fmpy does)."""
        start_values = dict(start_values or {})
        self.fmu.setupExperiment(tolerance=tolerance, startTime=start_time, stopTime=stop_time)
        self.set(start_values)
        self.fmu.enterInitializationMode()
        if inputs:
            self.set(inputs)
        self.fmu.exitInitializationMode()
        self.time = start_time

    def step(self, h: float, t: float | None = None):
        t = self.time if t is None else t
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        self.time = t + h

    def free(self):
        if self.fmu.component is None:  # never instantiated
            self.fmu.freeLibrary()
            return
        try:
            self.fmu.terminate()
        except FMICallException:
            pass
        self.fmu.freeInstance()
        self.fmu.component = None


def real_outputs(md) -> list[str]:
    return [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]


def zoh_input(trace: Trace, t: float, hold: float = 1e-3) -> dict:
    """The inputs that an FMI master sets at time t: the trace row at the last multiple of `hold`
    at or before t (SPEC.md, "How the traces were computed": held over the step)."""
    k = int(np.floor(t / hold + 1e-9))
    row = int(round(k * hold / 1e-3))
    return {c: float(trace.data[c][row]) for c in trace.inputs}


def run_schedule(slave: Slave, trace: Trace, times, outputs, hold: float = 1e-3) -> np.ndarray:
    """Steps the slave from times[0] through every communication point in `times`; before the step
    from t the inputs are those of the trace held on a `hold` grid. Returns the outputs after each
    step (rows 1.. of `times`)."""
    rows = np.empty((len(times) - 1, len(outputs)))
    vrs = [slave.vr(n) for n in outputs]
    in_vrs = [slave.vr(n) for n in trace.inputs]
    for k in range(len(times) - 1):
        t, t_next = times[k], times[k + 1]
        u = zoh_input(trace, t, hold)
        slave.fmu.setReal(in_vrs, [u[n] for n in trace.inputs])
        slave.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=t_next - t)
        rows[k] = slave.fmu.getReal(vrs)
    slave.time = times[-1]
    return rows


def run_trace_steps(slave: Slave, trace: Trace, k0: int, k1: int, outputs) -> np.ndarray:
    """1 ms steps from trace row k0 to row k1 with the trace's inputs; outputs after each step."""
    vrs = [slave.vr(n) for n in outputs]
    in_vrs = [slave.vr(n) for n in trace.inputs]
    t = trace.data["time"]
    u = np.stack([trace.data[c] for c in trace.inputs], axis=1)
    rows = np.empty((k1 - k0, len(outputs)))
    for i, k in enumerate(range(k0, k1)):
        slave.fmu.setReal(in_vrs, list(u[k]))
        slave.fmu.doStep(currentCommunicationPoint=float(t[k]), communicationStepSize=float(t[k + 1] - t[k]))
        rows[i] = slave.fmu.getReal(vrs)
    slave.time = float(t[k1])
    return rows


# ----------------------------------------------------------------------------------------------
# The `eha` command-line tool (tests/python/test_cli.py, test_diagnosis.py, test_report.py)
# ----------------------------------------------------------------------------------------------

EHA = ROOT / "target" / "release" / "eha"
SYNTHETIC_DIR = ROOT / "tests" / "data" / "synthetic"

# SPEC.md, "How the traces were computed" (measured/demo_hidden_effect): the sensor noise of a
# measurement, one sigma: x_rod 2e-5 m, pressures 5e3 Pa, motor_torque 0.01 N m.
SENSOR_SIGMA = {"x_rod": 2e-5, "p_A": 5e3, "p_B": 5e3, "p_R": 5e3, "motor_torque": 0.01}


def require_eha() -> Path:
    """Fails (never skips) when the tool has not been built."""
    if not EHA.is_file():
        pytest.fail(
            f"{EHA.relative_to(ROOT)} is missing: run `cargo build --release` in {ROOT} first",
            pytrace=False,
        )
    return EHA


def run_eha(*args, cwd=None, timeout=600):
    """Runs `eha ARGS...`; returns the CompletedProcess (text mode, stdout and stderr captured)."""
    import subprocess

    return subprocess.run(
        [str(require_eha()), *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=timeout
    )


def run_eha_json(*args, timeout=600):
    """Runs `eha ARGS... --json`, fails the test on a non-zero exit, returns the parsed stdout."""
    p = run_eha(*args, "--json", timeout=timeout)
    if p.returncode != 0:
        pytest.fail(f"eha {' '.join(map(str, args))} exited {p.returncode}:\n{p.stderr}", pytrace=False)
    return json.loads(p.stdout)


# ----------------------------------------------------------------------------------------------
# Measurements made here: the FMU's clean outputs (eha synth's excitation, run by eha simulate),
# then an instrument and a noise of the test's own (tests/python/test_sensors.py)
# ----------------------------------------------------------------------------------------------

MEASURED_CHANNELS = ["x_rod", "p_A", "p_B", "p_R", "motor_torque"]


def clean_run(tmp: Path, seed: int, duration: float, truth: dict | None = None) -> dict:
    """time, inputs and the outputs of the speed-driven FMU under `truth` (start values) on the
    excitation of `eha synth --seed SEED` (its own noisy outputs are not used): name -> array."""
    inputs = tmp / f"excitation_{seed}_{duration:g}.csv"
    if not inputs.exists():
        p = run_eha("synth", "--fmu", SPEED_FMU, "--seed", seed, "--duration", duration, "--out", inputs)
        assert p.returncode == 0, p.stderr
    out = tmp / f"clean_{seed}_{abs(hash(tuple(sorted((truth or {}).items()))))}.csv"
    sets = [a for k, v in (truth or {}).items() for a in ("--set", f"{k}={str(v).lower()}")]
    p = run_eha("simulate", "--fmu", SPEED_FMU, "--input", inputs, "--out", out, *sets)
    assert p.returncode == 0, p.stderr
    with open(out) as f:
        lines = [l for l in f.read().splitlines() if l and not l.startswith("#")]
    names = lines[0].split(",")
    values = np.array([[float(x) for x in l.split(",")] for l in lines[1:]])
    return {n: values[:, i] for i, n in enumerate(names)}


def first_order_lag(t: np.ndarray, y: np.ndarray, tau: float) -> np.ndarray:
    """dz/dt = (y - z) / tau for y linear between samples (its exact solution), settled at the
    first sample."""
    z = np.empty_like(y)
    z[0] = y[0]
    for k in range(1, len(y)):
        dt = t[k] - t[k - 1]
        a = np.exp(-dt / tau)
        z[k] = a * z[k - 1] + y[k] - a * y[k - 1] - (y[k] - y[k - 1]) * (tau / dt) * (1 - a)
    return z


def noise(kind: str, n: int, sigma: float, rng: np.random.Generator) -> np.ndarray:
    """Sensor noise of marginal standard deviation sigma: "white"; "ar1:PHI" (each sample PHI
    times the last plus a white innovation); "boxcar:N" (white noise averaged over N samples,
    as a DAQ's averaging filter does)."""
    if kind == "white":
        return sigma * rng.standard_normal(n)
    name, _, arg = kind.partition(":")
    if name == "ar1":
        phi = float(arg)
        w = sigma * np.sqrt(1 - phi * phi) * rng.standard_normal(n)
        e = np.empty(n)
        e[0] = sigma * rng.standard_normal()
        for k in range(1, n):
            e[k] = phi * e[k - 1] + w[k]
        return e
    if name == "boxcar":
        m = int(arg)
        w = rng.standard_normal(n + m - 1)
        return sigma * np.convolve(w, np.ones(m) / np.sqrt(m), mode="valid")
    raise ValueError(kind)


def write_measurement(path: Path, signals: dict, columns: list[str], comments=(), names=None):
    """A CSV of `columns` of `signals`, under `names` (default: the same) with `comments` first."""
    names = names or columns
    lines = [f"# {c}" for c in comments] + [",".join(names)]
    data = np.column_stack([signals[c] for c in columns])
    lines += [",".join(f"{v:.9e}" for v in row) for row in data]
    text = "\n".join(lines) + "\n"
    if path.suffix == ".gz":
        with gzip.open(path, "wt") as f:
            f.write(text)
    else:
        path.write_text(text)
    return path


def read_csv_columns(path: Path) -> dict:
    """name -> array of a CSV's columns (`#` comments and blank lines skipped)."""
    opener = gzip.open if path.suffix == ".gz" else open
    with opener(path, "rt") as f:
        lines = [l for l in f.read().splitlines() if l.strip() and not l.startswith("#")]
    names = lines[0].split(",")
    values = np.array([[float(x) for x in l.split(",")] for l in lines[1:]])
    return {n: values[:, i] for i, n in enumerate(names)}
