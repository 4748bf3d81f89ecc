"""A seeded fuzz test of the FMI 2.0 Co-Simulation and Model Exchange interfaces: random call
sequences against eha_crane, eha_crane_torque, hst and loader_lift, each sequence in a child process
so that a crash (a signal, an abort) or a hang (a timeout) fails the test instead of taking the
suite down.

The child drives the FMU through fmpy's low-level FMU2Slave and keeps its own model of the FMI
2.0 CS state machine (FMI 2.0, 4.2.4; docs/fmi.md has the table). For every call it checks:
- a call the state does not allow returns fmi2Error and changes nothing;
- an allowed call returns fmi2OK or fmi2Warning, or fmi2Error where its arguments are bad (a wrong
  communication point, a value the model refuses, a state of another model, a crafted blob);
  never fmi2Discard or fmi2Fatal (fmi2Get*Status may answer fmi2Discard for kinds it does not
  know);
- a failed step with good arguments puts the instance in the error state;
- no fmi2GetReal returns fmi2OK with a NaN or an infinity; after initialization and after every
  step every Real variable is read.
"Changes nothing" is checked by reading every Real variable before and after a refused call
(where reading is allowed).

The Model Exchange sequences (`_child_me`, FMI 2.0, 3.2.3) check the same rules on their state
machine (event mode, continuous-time mode): refusals change nothing, allowed calls with good
arguments succeed, and no fmi2GetReal, fmi2GetContinuousStates, fmi2GetDerivatives,
fmi2GetEventIndicators or fmi2GetDirectionalDerivative returns fmi2OK with a non-finite value.

Run as `python test_fuzz.py --child FMU OTHER_FMU SEED CALLS` (or `--child-me`) for one sequence;
it prints one JSON line: {"calls": n, "violations": [...]}.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

# The models under test, each with the FMU whose states it must refuse; the seeds and the number
# of operations per sequence bound the run (40 sequences of 80 operations: about 4,700 FMI calls
# with the reads before and after them, 15 to 30 s).
TARGETS = {
    "eha_crane": "eha_crane_torque",
    "eha_crane_torque": "eha_crane",
    "hst": "loader_lift",
    "loader_lift": "hst",
}
SEQUENCES = 10
CALLS = 80
TIMEOUT_S = 120

OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4

# FMI 2.0 CS, the states that occur here (docs/fmi.md): which call is allowed where.
INSTANTIATED, INIT, STEP, TERMINATED, ERROR_STATE = "instantiated", "initializationMode", "stepComplete", "terminated", "error"
ANY = {INSTANTIATED, INIT, STEP, TERMINATED, ERROR_STATE}
ALLOWED = {
    "setupExperiment": {INSTANTIATED},
    "enterInitializationMode": {INSTANTIATED},
    "exitInitializationMode": {INIT},
    "terminate": {STEP},
    "reset": ANY,
    "setDebugLogging": ANY,
    "getReal": {INIT, STEP, TERMINATED, ERROR_STATE},
    "getBoolean": {INIT, STEP, TERMINATED, ERROR_STATE},
    "setReal": {INSTANTIATED, INIT, STEP},
    "setBoolean": {INSTANTIATED, INIT, STEP},
    "doStep": {STEP},
    "getFMUstate": ANY,
    "setFMUstate": ANY,
    "serialize": ANY,
    "deserialize": ANY,
    "getRealStatus": {STEP, TERMINATED},
    "getBooleanStatus": {STEP, TERMINATED},
    "cancelStep": set(),  # stepInProgress only, which never occurs
}


class _Run:
    """What both children share: the seeded choices, the instances, the call counter, the reads
    before and after a call, the verdict on each call and the summary."""

    def __init__(self, seed: int, prefix: str, allowed: dict):
        import random
        import tempfile

        self.rng = random.Random(seed)
        self.tmp = Path(tempfile.mkdtemp(prefix=prefix))
        self.allowed = allowed
        self.violations: list[str] = []
        self.calls = 0
        self.seen: dict[str, int] = {}  # "op in state -> status": how often, for the coverage summary
        self.m = {"state": INSTANTIATED, "t": 0.0, "stop": None}  # the model of the state machine

    def load(self, path, name, kind):
        """An instance of `kind` (fmpy's FMU2Slave or FMU2Model) of the FMU at `path`."""
        import fmpy
        from fmpy import read_model_description

        import helpers

        md = read_model_description(path)
        d = self.tmp / name
        fmpy.extract(path, unzipdir=str(d))
        interface = md.coSimulation if kind.__name__ == "FMU2Slave" else md.modelExchange
        f = kind(guid=md.guid, unzipDirectory=str(d), modelIdentifier=interface.modelIdentifier, instanceName=name)
        f.instantiate(callbacks=helpers.CALLBACKS, loggingOn=False)
        return f, md

    def invoke(self, f):
        """(status, result) of one call; fmpy raises for statuses above fmi2Warning."""
        from fmpy.fmi1 import FMICallException

        self.calls += 1
        try:
            return OK, f()
        except FMICallException as e:
            return e.status, None

    def finite_or(self, where, values, names=None):
        bad = [(n, v) for n, v in zip(names or range(len(values)), values) if not math.isfinite(v)]
        if bad:
            self.violations.append(f"{where}: fmi2OK with a non-finite value {bad[:3]}")

    def read_all(self, fmu, reals, where):
        """Every Real variable, if reading is allowed: fmi2OK with finite values, or fmi2Error."""
        if self.m["state"] not in self.allowed["getReal"]:
            return None
        status, values = self.invoke(lambda: fmu.getReal([v.valueReference for v in reals]))
        if status == OK:
            self.finite_or(f"{where}: getReal", values, [v.name for v in reals])
            return values
        if status != ERROR:
            self.violations.append(f"{where}: getReal of all variables returned {status}")
        return None

    def value(self):
        rng = self.rng
        return rng.choice([0.0, 1.0, -1.0, 100.0, 2e3, 1e-9, 1e308, -1e308, float("nan"), float("inf"),
                           rng.uniform(-1e3, 1e3), rng.uniform(0, 1e6)])

    def judge(self, k, op, state, status, good_args, changed_on_purpose, before, after):
        """The verdict on call k: a refused call is fmi2Error and changes nothing; an allowed one
        with good arguments succeeds; none is fmi2Discard or fmi2Fatal."""
        key = f"{op} in {state} -> {status}"
        self.seen[key] = self.seen.get(key, 0) + 1
        if state not in self.allowed[op]:
            if status != ERROR:
                self.violations.append(f"call {k}: {op} in state {state} returned {status}, not fmi2Error")
            if self.m["state"] != state:
                self.violations.append(f"call {k}: the refused {op} changed the model's state")
                self.m["state"] = state
        elif status in (DISCARD, FATAL) or status > FATAL:
            self.violations.append(f"call {k}: {op} in state {state} returned {status}")
        elif status == ERROR and good_args and not changed_on_purpose:
            self.violations.append(f"call {k}: {op} in state {state} with good arguments returned fmi2Error")
        if before is not None and status == ERROR and not changed_on_purpose:
            values = after()
            if values is not None and not all(
                    (math.isnan(a) and math.isnan(b)) or a == b for a, b in zip(values, before[1])):
                changed = [n for n, a, b in zip(before[0], values, before[1]) if a != b][:3]
                self.violations.append(f"call {k}: the refused {op} (state {state}) changed {changed}")

    def finish(self, fmu, other, saved, foreign_state):
        for st, _ in saved:
            fmu.freeFMUstate(st)
        other.freeFMUstate(foreign_state)
        fmu.freeInstance()
        other.freeInstance()
        return {"calls": self.calls, "violations": self.violations, "seen": self.seen}


def _child(fmu_path: str, other_path: str, seed: int, n_calls: int) -> dict:
    import struct
    import zlib

    from fmpy.fmi2 import FMU2Slave

    run = _Run(seed, "eha-fuzz-", ALLOWED)
    rng, violations, m = run.rng, run.violations, run.m
    fmu, md = run.load(fmu_path, "target", FMU2Slave)
    other, _ = run.load(other_path, "other", FMU2Slave)
    reals = [v for v in md.modelVariables if v.type == "Real"]
    bools = [v for v in md.modelVariables if v.type == "Boolean"]
    real_vrs = [v.valueReference for v in reals]
    n_vars = len(md.modelVariables)

    # A state of the other model, in memory and serialized.
    other.setupExperiment(startTime=0.0)
    other.enterInitializationMode()
    other.exitInitializationMode()
    other.doStep(0.0, 1e-3)
    foreign_state = other.getFMUstate()
    foreign_blob = other.serializeFMUstate(foreign_state)

    saved: list[tuple] = []  # (pointer, copy of m)
    blobs: list[tuple] = []  # (bytes, copy of m, the Real variables then or None)

    def invoke(name, f):
        return run.invoke(f)

    def read_all(where):
        return run.read_all(fmu, reals, where)

    value = run.value

    def crafted():
        """One of our blobs with a number of the state set to NaN or an infinity, and a correct
        CRC: to be refused. The number is a variable's value when the state was taken, found in
        the payload by its 8 bytes (so it is a number of the state, not 8 bytes across fields)."""
        if not blobs:
            return None
        blob, _, values = rng.choice(blobs)
        spots = [blob.find(struct.pack("<d", v)) for v in values or [] if math.isfinite(v) and v != 0.0]
        spots = [k for k in spots if k >= 0]
        if not spots:
            return None
        b = bytearray(blob)
        struct.pack_into("<d", b, rng.choice(spots), rng.choice([float("nan"), float("inf"), float("-inf")]))
        struct.pack_into("<I", b, len(b) - 4, zlib.crc32(bytes(b[:-4])))
        return bytes(b)

    ops = ["setupExperiment", "enterInitializationMode", "exitInitializationMode", "terminate", "reset",
           "setDebugLogging", "getReal", "getBoolean", "setReal", "setBoolean", "doStep", "doStep", "doStep",
           "doStep", "getFMUstate", "setFMUstate", "serialize", "deserialize", "getRealStatus",
           "getBooleanStatus", "cancelStep"]

    # Half the calls move the run on (so that the sequences reach the later states, the error
    # state among them), half are any call at all.
    onward = {INSTANTIATED: ["setupExperiment", "enterInitializationMode", "setReal"],
              INIT: ["exitInitializationMode", "setReal", "setBoolean"],
              STEP: ["doStep", "doStep", "doStep", "setReal", "terminate", "serialize", "getFMUstate"],
              TERMINATED: ["reset", "getReal", "setFMUstate"],
              ERROR_STATE: ["setFMUstate", "reset", "getReal", "terminate", "doStep"]}

    for k in range(n_calls):
        state = m["state"]
        op = rng.choice(onward[state]) if rng.random() < 0.5 else rng.choice(ops)
        allowed = state in ALLOWED[op]
        before = read_all(f"call {k} ({op}), before") if rng.random() < 0.3 else None
        expect_change = False
        good_args = True
        if op == "setupExperiment":
            stop = rng.choice([None, None, 0.05, 0.5, 2.0])
            # 1e-300 is a tolerance no step can meet: the steps fail, to the error state.
            tol = rng.choice([None, None, 1e-6, 1e-4, 1e-300])
            status, _ = invoke(op, lambda: fmu.setupExperiment(tolerance=tol, startTime=0.0, stopTime=stop))
            if status == OK:
                m["stop"] = stop
        elif op == "enterInitializationMode":
            status, _ = invoke(op, fmu.enterInitializationMode)
            if status == OK:
                m["state"] = INIT
        elif op == "exitInitializationMode":
            status, _ = invoke(op, fmu.exitInitializationMode)
            good_args = False  # parameters set at random may be inconsistent: fmi2Error is allowed
            if status in (OK, WARNING):
                m["state"] = STEP
                read_all(f"call {k}: after exitInitializationMode")
        elif op == "terminate":
            status, _ = invoke(op, fmu.terminate)
            if status == OK:
                m["state"] = TERMINATED
        elif op == "reset":
            status, _ = invoke(op, fmu.reset)
            if status == OK:
                m.update(state=INSTANTIATED, t=0.0, stop=None)
        elif op == "setDebugLogging":
            status, _ = invoke(op, lambda: fmu.setDebugLogging(rng.random() < 0.5, []))
        elif op == "getReal":
            vrs = [rng.choice(real_vrs + [n_vars + 5]) for _ in range(rng.randint(1, 4))]
            good_args = all(vr in real_vrs for vr in vrs)
            status, values = invoke(op, lambda: fmu.getReal(vrs))
            if status == OK and any(not math.isfinite(x) for x in values):
                violations.append(f"call {k}: getReal({vrs}) returned fmi2OK with {values}")
            if status == ERROR:
                good_args = False  # a non-finite variable is an error, named in the log
        elif op == "getBoolean":
            vrs = [rng.choice([b.valueReference for b in bools] or [0])]
            good_args = bool(bools)
            status, _ = invoke(op, lambda: fmu.getBoolean(vrs))
        elif op == "setReal":
            var = rng.choice(reals + [None])
            vr = var.valueReference if var is not None else n_vars + 5
            good_args = False  # causality, variability and the model's checks decide
            status, _ = invoke(op, lambda: fmu.setReal([vr], [value()]))
        elif op == "setBoolean":
            good_args = False
            vr = rng.choice([b.valueReference for b in bools] or [0])
            status, _ = invoke(op, lambda: fmu.setBoolean([vr], [rng.random() < 0.5]))
        elif op == "doStep":
            t = m["t"] if rng.random() < 0.9 else m["t"] + rng.choice([0.5, -1e-3, float("nan")])
            h = rng.choice([1e-3, 1e-3, 1e-2, 0.1, 0.3, 1e-6, 0.0, -1e-3, float("inf")])
            good_args = (math.isfinite(t) and abs(t - m["t"]) <= 1e-9 * max(1.0, abs(m["t"]))
                         and math.isfinite(h) and h > 0
                         and (m["stop"] is None or m["t"] + h <= m["stop"] + 1e-9 * max(1.0, m["stop"], h)))
            status, _ = invoke(op, lambda: fmu.doStep(t, h))
            if allowed and status in (OK, WARNING):
                if not good_args:
                    violations.append(f"call {k}: doStep({t}, {h}) with bad arguments returned {status}")
                m["t"] = m["t"] + h
                read_all(f"call {k}: after doStep to t = {m['t']}")
            elif allowed and status == ERROR and good_args:
                m["state"] = ERROR_STATE  # a step that failed
                expect_change = True
        elif op == "getFMUstate":
            status, st = invoke(op, fmu.getFMUstate)
            if status == OK:
                saved.append((st, dict(m)))
        elif op == "setFMUstate":
            choice = rng.random()
            if saved and choice < 0.6:
                st, sm = rng.choice(saved)
                status, _ = invoke(op, lambda: fmu.setFMUstate(st))
                if status == OK:
                    m.update(sm)
            elif blobs and choice < 0.8:
                blob, sm, _ = rng.choice(blobs)
                status, st = invoke("deserialize", lambda: fmu.deSerializeFMUstate(blob))
                if allowed and status != OK:
                    violations.append(f"call {k}: deserializing our own blob returned {status}")
                if status == OK:
                    status, _ = invoke(op, lambda: fmu.setFMUstate(st))
                    if status == OK:
                        m.update(sm)
                    fmu.freeFMUstate(st)
            else:
                good_args = False
                status, _ = invoke(op, lambda: fmu.setFMUstate(foreign_state))
                if status != ERROR:
                    violations.append(f"call {k}: setFMUstate with a state of another model returned {status}")
        elif op == "serialize":
            values = read_all(f"call {k} ({op})")
            status, st = invoke("getFMUstate", fmu.getFMUstate)
            if status == OK:
                status, blob = invoke(op, lambda: fmu.serializeFMUstate(st))
                if status == OK:
                    blobs.append((blob, dict(m), values))
                fmu.freeFMUstate(st)
        elif op == "deserialize":
            good_args = False
            bad = crafted() if rng.random() < 0.6 else foreign_blob
            if bad is None:
                continue
            status, st = invoke(op, lambda: fmu.deSerializeFMUstate(bad))
            if status != ERROR:
                violations.append(f"call {k}: a {'foreign' if bad is foreign_blob else 'crafted'} blob "
                                  f"deserialized with {status}")
                if status == OK:
                    fmu.freeFMUstate(st)
        elif op == "getRealStatus":
            status, _ = invoke(op, lambda: fmu.getRealStatus(2))  # fmi2LastSuccessfulTime
        elif op == "getBooleanStatus":
            status, _ = invoke(op, lambda: fmu.getBooleanStatus(3))  # fmi2Terminated
        elif op == "cancelStep":
            status, _ = invoke(op, fmu.cancelStep)
        else:
            raise AssertionError(op)

        run.judge(k, op, state, status, good_args, expect_change, before and ([v.name for v in reals], before),
                  lambda: read_all(f"call {k} ({op}), after"))
        if len(violations) > 20:
            break

    return run.finish(fmu, other, saved, foreign_state)


# FMI 2.0 ME, the states that occur here (docs/fmi.md).
EVENT, CT = "eventMode", "continuousTimeMode"
ME_ANY = {INSTANTIATED, INIT, EVENT, CT, TERMINATED}
ME_READ = {INIT, EVENT, CT, TERMINATED, ERROR_STATE}
ME_ALLOWED = {
    "setupExperiment": {INSTANTIATED},
    "enterInitializationMode": {INSTANTIATED},
    "exitInitializationMode": {INIT},
    "newDiscreteStates": {EVENT},
    "enterContinuousTimeMode": {EVENT},
    "enterEventMode": {EVENT, CT},
    "setTime": {EVENT, CT},
    "setContinuousStates": {CT},
    "getContinuousStates": ME_READ,
    "getDerivatives": ME_READ,
    "getEventIndicators": ME_READ,
    "getNominals": ME_READ | {INSTANTIATED},
    "completedIntegratorStep": {CT},
    "getReal": ME_READ,
    "setReal": {INSTANTIATED, INIT, EVENT, CT},
    "getDirectionalDerivative": ME_READ,
    "terminate": {EVENT, CT},
    "reset": ME_ANY,
    "getFMUstate": ME_ANY,
    "setFMUstate": ME_ANY,
    "serialize": ME_ANY,
    "doStep": set(),  # a Co-Simulation function
}


def _child_me(fmu_path: str, other_path: str, seed: int, n_calls: int) -> dict:
    import ctypes

    import numpy as np
    from fmpy.fmi2 import FMU2Model

    run = _Run(seed, "eha-fuzz-me-", ME_ALLOWED)
    rng, violations, m = run.rng, run.violations, run.m
    fmu, md = run.load(fmu_path, "target", FMU2Model)
    other, _ = run.load(other_path, "other", FMU2Model)
    nx, nz = md.numberOfContinuousStates, md.numberOfEventIndicators
    reals = [v for v in md.modelVariables if v.type == "Real"]
    real_vrs = [v.valueReference for v in reals]
    state_vrs = [d.variable.derivative.valueReference for d in md.derivatives]
    inputs = [v.valueReference for v in md.modelVariables if v.causality == "input"]
    n_vars = len(md.modelVariables)
    do_step = fmu.dll.fmi2DoStep
    do_step.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
    do_step.restype = ctypes.c_int

    other.setupExperiment(startTime=0.0)
    other.enterInitializationMode()
    other.exitInitializationMode()
    foreign_state = other.getFMUstate()

    saved: list[tuple] = []
    blobs: list[tuple] = []
    x_last = [None]
    invoke, value = run.invoke, run.value

    def array(n, fill=0.0):
        return np.full(n, fill, dtype=np.float64)

    def ptr(a):
        return a.ctypes.data_as(ctypes.POINTER(ctypes.c_double))

    def finite_or(where, values):
        run.finite_or(where, values)

    def read_all(where):
        return run.read_all(fmu, reals, where)

    ops = list(ME_ALLOWED) + ["setContinuousStates", "getDerivatives", "setTime", "completedIntegratorStep"]
    onward = {INSTANTIATED: ["setupExperiment", "enterInitializationMode", "setReal", "getNominals"],
              INIT: ["exitInitializationMode", "setReal", "getContinuousStates"],
              EVENT: ["newDiscreteStates", "enterContinuousTimeMode", "setReal", "setTime", "serialize"],
              CT: ["setContinuousStates", "getDerivatives", "getEventIndicators", "setTime", "completedIntegratorStep",
                   "getDirectionalDerivative", "enterEventMode", "setReal", "getFMUstate", "terminate"],
              TERMINATED: ["reset", "getReal", "setFMUstate"]}

    for k in range(n_calls):
        state = m["state"]
        op = rng.choice(onward[state]) if rng.random() < 0.6 else rng.choice(ops)
        allowed = state in ME_ALLOWED[op]
        before = read_all(f"call {k} ({op}), before") if rng.random() < 0.3 else None
        good_args = True
        if op == "setupExperiment":
            stop = rng.choice([None, None, 0.05, 2.0])
            status, _ = invoke(lambda: fmu.setupExperiment(tolerance=None, startTime=0.0, stopTime=stop))
            if status == OK:
                m["stop"] = stop
        elif op == "enterInitializationMode":
            status, _ = invoke(fmu.enterInitializationMode)
            if status == OK:
                m["state"] = INIT
        elif op == "exitInitializationMode":
            status, _ = invoke(fmu.exitInitializationMode)
            good_args = False  # random parameters may be inconsistent
            if status in (OK, WARNING):
                m["state"] = EVENT
                read_all(f"call {k}: after exitInitializationMode")
        elif op == "newDiscreteStates":
            status, info = invoke(fmu.newDiscreteStates)
            if status == OK and (info[0] or info[1]):
                violations.append(f"call {k}: newDiscreteStates asked for more iterations or the end: {info}")
        elif op == "enterContinuousTimeMode":
            status, _ = invoke(fmu.enterContinuousTimeMode)
            if status == OK:
                m["state"] = CT
        elif op == "enterEventMode":
            status, _ = invoke(fmu.enterEventMode)
            if status == OK:
                m["state"] = EVENT
        elif op == "setTime":
            t = rng.choice([0.0, 1e-3, 0.01, 1.0, 3.0, float("nan")])
            good_args = math.isfinite(t)  # the stop time does not bound it (docs/fmi.md)
            status, _ = invoke(lambda: fmu.setTime(t))
        elif op == "setContinuousStates":
            n = nx if rng.random() < 0.9 else nx + rng.choice([-1, 1])
            base = x_last[0] if x_last[0] is not None and len(x_last[0]) == nx else array(nx, 1.0)
            x = np.array(base[:n].tolist() + [0.0] * max(0, n - nx), dtype=np.float64)
            kind = rng.random()
            if kind < 0.5:
                x = x * (1 + rng.uniform(-1e-3, 1e-3))  # near the current states: good
            elif kind < 0.7:
                x[rng.randrange(len(x))] = rng.choice([float("nan"), float("inf")])
                good_args = False
            else:
                x[rng.randrange(len(x))] = value()
                good_args = False  # a state the model may refuse or overflow on
            good_args = good_args and n == nx
            status, _ = invoke(lambda: fmu.setContinuousStates(ptr(x), n))
        elif op in ("getContinuousStates", "getDerivatives", "getEventIndicators", "getNominals"):
            n = {"getEventIndicators": nz}.get(op, nx)
            if rng.random() < 0.1:
                n += 1
                good_args = False
            a = array(n)
            f = {"getContinuousStates": fmu.getContinuousStates, "getDerivatives": fmu.getDerivatives,
                 "getEventIndicators": fmu.getEventIndicators,
                 "getNominals": fmu.getNominalsOfContinuousStates}[op]
            status, _ = invoke(lambda: f(ptr(a), n))
            if status == OK:
                finite_or(f"call {k}: {op}", a)
                if op == "getContinuousStates":
                    x_last[0] = a.copy()
            elif status == ERROR and op != "getNominals":
                good_args = False  # a non-finite value is an error, named in the log
        elif op == "completedIntegratorStep":
            status, _ = invoke(lambda: fmu.completedIntegratorStep())
        elif op == "getReal":
            vrs = [rng.choice(real_vrs + [n_vars + 5]) for _ in range(rng.randint(1, 4))]
            good_args = all(vr in real_vrs for vr in vrs)
            status, values = invoke(lambda: fmu.getReal(vrs))
            if status == OK:
                finite_or(f"call {k}: getReal({vrs})", values)
            if status == ERROR:
                good_args = False
        elif op == "setReal":
            var = rng.choice(reals + [None])
            vr = var.valueReference if var is not None else n_vars + 5
            good_args = False
            status, _ = invoke(lambda: fmu.setReal([vr], [value()]))
        elif op == "getDirectionalDerivative":
            unknowns = rng.sample(real_vrs, min(3, len(real_vrs)))
            knowns = rng.sample(state_vrs + inputs, min(2, len(state_vrs + inputs)))
            if rng.random() < 0.1:
                knowns[0] = rng.choice(real_vrs)  # maybe neither a state nor an input
                good_args = False
            status, dv = invoke(lambda: fmu.getDirectionalDerivative(unknowns, knowns, [1.0] * len(knowns)))
            if status == OK:
                finite_or(f"call {k}: getDirectionalDerivative", dv)
            elif status == ERROR:
                good_args = False  # an overflowed state gives a non-finite slope: an error
        elif op == "terminate":
            status, _ = invoke(fmu.terminate)
            if status == OK:
                m["state"] = TERMINATED
        elif op == "reset":
            status, _ = invoke(fmu.reset)
            if status == OK:
                m.update(state=INSTANTIATED, stop=None)
        elif op == "getFMUstate":
            status, st = invoke(fmu.getFMUstate)
            if status == OK:
                saved.append((st, dict(m)))
        elif op == "setFMUstate":
            choice = rng.random()
            if saved and choice < 0.6:
                st, sm = rng.choice(saved)
                status, _ = invoke(lambda: fmu.setFMUstate(st))
                if status == OK:
                    m.update(sm)
            elif blobs and choice < 0.8:
                blob, sm = rng.choice(blobs)
                status, st = invoke(lambda: fmu.deSerializeFMUstate(blob))
                if status != OK:
                    violations.append(f"call {k}: deserializing our own blob returned {status}")
                else:
                    status, _ = invoke(lambda: fmu.setFMUstate(st))
                    if status == OK:
                        m.update(sm)
                    fmu.freeFMUstate(st)
            else:
                good_args = False
                status, _ = invoke(lambda: fmu.setFMUstate(foreign_state))
                if status != ERROR:
                    violations.append(f"call {k}: setFMUstate with a state of another model returned {status}")
        elif op == "serialize":
            status, st = invoke(fmu.getFMUstate)
            if status == OK:
                status, blob = invoke(lambda: fmu.serializeFMUstate(st))
                if status == OK:
                    blobs.append((blob, dict(m)))
                fmu.freeFMUstate(st)
        elif op == "doStep":
            run.calls += 1
            status = do_step(fmu.component, 0.0, 1e-3, 1)
        else:
            raise AssertionError(op)

        run.judge(k, op, state, status, good_args, False, before and ([v.name for v in reals], before),
                  lambda: read_all(f"call {k} ({op}), after"))
        if len(violations) > 20:
            break

    return run.finish(fmu, other, saved, foreign_state)


CASES = [(ident, seed) for ident in TARGETS for seed in range(SEQUENCES)]
ME_SEQUENCES = 5
ME_CASES = [(ident, seed) for ident in TARGETS for seed in range(ME_SEQUENCES)]


@pytest.mark.parametrize("ident,seed", CASES, ids=[f"{i}-seed{s}" for i, s in CASES])
def test_random_call_sequences(ident, seed):
    _run_child("--child", ident, seed)


@pytest.mark.parametrize("ident,seed", ME_CASES, ids=[f"{i}-me-seed{s}" for i, s in ME_CASES])
def test_random_model_exchange_sequences(ident, seed):
    _run_child("--child-me", ident, seed)


def _run_child(mode, ident, seed):
    import helpers

    fmu = helpers.require_fmu(helpers.FMU_DIR / f"{ident}.fmu")
    other = helpers.require_fmu(helpers.FMU_DIR / f"{TARGETS[ident]}.fmu")
    # The seed differs per model and sequence, and is fixed: a failure is reproduced by the
    # command in its message.
    full_seed = 1000 * list(TARGETS).index(ident) + seed
    cmd = [sys.executable, __file__, mode, str(fmu), str(other), str(full_seed), str(CALLS)]
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT_S, cwd=HERE)
    except subprocess.TimeoutExpired:
        pytest.fail(f"hung (no answer within {TIMEOUT_S} s): {' '.join(cmd)}", pytrace=False)
    if r.returncode != 0:
        how = f"signal {-r.returncode}" if r.returncode < 0 else f"exit code {r.returncode}"
        pytest.fail(f"the child crashed ({how}): {' '.join(cmd)}\n{r.stderr[-3000:]}", pytrace=False)
    lines = [line for line in r.stdout.splitlines() if line.startswith("{")]
    assert lines, f"no result from the child: {' '.join(cmd)}\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}"
    result = json.loads(lines[-1])
    assert result["calls"] >= CALLS // 2, result
    assert not result["violations"], f"{' '.join(cmd)}:\n  " + "\n  ".join(result["violations"])


if __name__ == "__main__" and len(sys.argv) == 6 and sys.argv[1] in ("--child", "--child-me"):
    # The FMU's messages go to the helpers' dispatcher, which prints them: stdout is ours.
    child = _child if sys.argv[1] == "--child" else _child_me
    out = child(sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5]))
    sys.stdout.flush()
    print(json.dumps(out))
    sys.stdout.flush()
    os._exit(0)
