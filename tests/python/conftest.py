"""Fixtures of the Python test suite: the built FMUs (a missing FMU fails the test with a message
telling to run `cargo build --release`), their extracted directories and model descriptions, and a
loader of the gzipped reference traces."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

import helpers  # noqa: E402
from helpers import Slave  # noqa: E402

@pytest.fixture(scope="session")
def speed_fmu() -> Path:
    return helpers.require_fmu(helpers.SPEED_FMU)


@pytest.fixture(scope="session")
def torque_fmu() -> Path:
    return helpers.require_fmu(helpers.TORQUE_FMU)


def _extract(fmu: Path, tmp_path_factory) -> Path:
    import fmpy

    d = tmp_path_factory.mktemp(fmu.stem)
    fmpy.extract(str(fmu), unzipdir=str(d))
    return d


@pytest.fixture(scope="session")
def speed_dir(speed_fmu, tmp_path_factory) -> Path:
    return _extract(speed_fmu, tmp_path_factory)


@pytest.fixture(scope="session")
def torque_dir(torque_fmu, tmp_path_factory) -> Path:
    return _extract(torque_fmu, tmp_path_factory)


@pytest.fixture(scope="session")
def speed_md(speed_fmu):
    from fmpy import read_model_description

    return read_model_description(str(speed_fmu))


@pytest.fixture(scope="session")
def torque_md(torque_fmu):
    from fmpy import read_model_description

    return read_model_description(str(torque_fmu))


@pytest.fixture(scope="session")
def load_trace():
    """load_trace(path or name) -> helpers.Trace (.data: numpy structured array, .start_values:
    the start values parsed from the header line)."""

    def load(path_or_name):
        p = Path(path_or_name)
        if not p.is_absolute() and p.parent == Path("."):
            name = p.name if p.name.endswith(".csv.gz") else p.name + ".csv.gz"
            p = helpers.TRACE_DIR / name
        return helpers.load_trace(p)

    return load


@pytest.fixture(scope="session")
def base_trace(load_trace):
    return load_trace("base_cycle")


def pytest_sessionfinish(session):
    # Under pytest-xdist each worker holds its own WORST_ERRORS: hand them to the controller.
    if hasattr(session.config, "workeroutput"):
        session.config.workeroutput["worst_errors"] = json.dumps(helpers.WORST_ERRORS)


@pytest.hookimpl(optionalhook=True)
def pytest_testnodedown(node, error):
    worst = getattr(node, "workeroutput", {}).get("worst_errors")
    if worst:
        helpers.WORST_ERRORS.update({k: {c: tuple(v) for c, v in chs.items()} for k, chs in json.loads(worst).items()})


def pytest_terminal_summary(terminalreporter):
    WORST_ERRORS = helpers.WORST_ERRORS
    if not WORST_ERRORS:
        return
    tr = terminalreporter
    tr.section("worst error per trace, as a fraction of the channel's range (limit 1e-3)")
    for trace in sorted(WORST_ERRORS):
        channels = WORST_ERRORS[trace]
        worst_ch = max(channels, key=lambda c: channels[c][0])
        rel, t = channels[worst_ch]
        detail = "  ".join(f"{c}={channels[c][0]:.1e}" for c in channels)
        tr.write_line(f"{trace:36s} worst {rel:.2e} ({worst_ch} at t={t:.3f} s)   {detail}")


@pytest.fixture
def new_slave(speed_dir, speed_md, torque_dir, torque_md):
    """new_slave(name, torque=False, logging_on=False, instantiate=True) -> Slave, freed at teardown."""
    made = []

    def make(name="eha", torque=False, logging_on=False, instantiate=True):
        d, md = (torque_dir, torque_md) if torque else (speed_dir, speed_md)
        s = Slave(d, md, instance_name=name, logging_on=logging_on, instantiate=instantiate)
        made.append(s)
        return s

    yield make
    for s in made:
        try:
            s.free()
        except Exception:
            pass
