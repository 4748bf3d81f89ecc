"""The binaries in the FMUs: both export every function of fmi2Functions.h that a Co-Simulation
FMU must have (the common ones and the Co-Simulation ones); the linux64 library needs no glibc
newer than 2.17 (the manylinux2014 floor); the win64 DLL imports only DLLs that every Windows has,
and not ProcessPrng (which Windows before 10 and Wine 8 lack), and it runs: a small FMI master in C
(tests/c/fmi_master.c), cross-compiled with mingw-w64, steps it under Wine through a cycle, and
the same master compiled natively steps the linux64 library; the two runs agree to 1e-9 of each
channel's range.

The win64 DLL is checked with mingw's objdump and run with Debian's wine64: both must be present
on CI (CI=true); locally a test is skipped with a reason when the FMU was built without the DLL
or Wine is not installed. The linux64 library is checked with nm and objdump."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest

import helpers

ON_CI = os.environ.get("CI", "").lower() == "true"
OBJDUMP = "x86_64-w64-mingw32-objdump"

# DLLs that every Windows has; a win64 FMU that imports anything else (libgcc_s_seh-1.dll,
# libwinpthread-1.dll, ...) does not load on a machine without MinGW.
_SYSTEM_DLL = re.compile(
    r"^(kernel32|kernelbase|ntdll|msvcrt|ucrtbase|advapi32|bcrypt|bcryptprimitives|userenv|ws2_32|"
    r"user32|shell32|ole32|oleaut32|secur32|crypt32|synchronization|api-ms-win-.*|ext-ms-win-.*)\.dll$",
    re.IGNORECASE,
)

VARIANTS = {"eha_crane": helpers.SPEED_FMU, "eha_crane_torque": helpers.TORQUE_FMU}


def _extract_member(fmu, member, tmp_path):
    with zipfile.ZipFile(fmu) as z:
        names = z.namelist()
        if member not in names:
            return None, names
        out = tmp_path / os.path.basename(member)
        out.write_bytes(z.read(member))
        return out, names


def _missing_functions(exported):
    return [f for f in helpers.FMI2_CS_FUNCTIONS if f not in exported]


@pytest.mark.parametrize("ident", list(VARIANTS))
def test_win64_dll_exports(ident, tmp_path):
    fmu = helpers.require_fmu(VARIANTS[ident])
    member = f"binaries/win64/{ident}.dll"
    dll, names = _extract_member(fmu, member, tmp_path)
    if dll is None:
        msg = f"{fmu.name} has no {member} (its binaries: {[n for n in names if n.startswith('binaries/')]})"
        if ON_CI:
            pytest.fail(msg + "; on CI the win64 DLL must be built (scripts/setup.sh installs mingw-w64 "
                        "and the Rust target x86_64-pc-windows-gnu)", pytrace=False)
        pytest.skip(msg + " (built without mingw-w64 or the x86_64-pc-windows-gnu target)")
    if shutil.which(OBJDUMP) is None:
        pytest.fail(f"{OBJDUMP} is not installed: run scripts/setup.sh (gcc-mingw-w64-x86-64)", pytrace=False)

    out = subprocess.run([OBJDUMP, "-p", str(dll)], capture_output=True, text=True, check=True).stdout
    assert "file format pei-x86-64" in out, "not a 64-bit PE image"

    # "[Ordinal/Name Pointer] Table" lists the exported names: "\t[   3] fmi2DoStep"
    m = re.search(r"\[Ordinal/Name Pointer\] Table(.*?)(?:\n\n|\Z)", out, re.S)
    assert m, f"no export table in {member}"
    exported = set(re.findall(r"^\s*\[\s*\d+\]\s+(\S+)\s*$", m.group(1), re.M))
    missing = _missing_functions(exported)
    assert not missing, f"{member} does not export {missing}"

    imported = re.findall(r"^\s*DLL Name:\s*(\S+)", out, re.M)
    assert imported, f"no import table found in {member}"
    foreign = [d for d in imported if not _SYSTEM_DLL.match(d)]
    assert not foreign, f"{member} needs DLLs that Windows does not have: {foreign}"


@pytest.mark.parametrize("ident", list(VARIANTS))
def test_linux64_so_exports(ident, tmp_path):
    fmu = helpers.require_fmu(VARIANTS[ident])
    member = f"binaries/linux64/{ident}.so"
    so, names = _extract_member(fmu, member, tmp_path)
    assert so is not None, f"{fmu.name} has no {member}: {[n for n in names if n.startswith('binaries/')]}"
    if shutil.which("nm") is None:
        pytest.fail("nm is not installed: run scripts/setup.sh (binutils)", pytrace=False)
    out = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True, check=True).stdout
    exported = {parts[-1] for parts in (line.split() for line in out.splitlines()) if len(parts) >= 3 and parts[1] == "T"}
    missing = _missing_functions(exported)
    assert not missing, f"{member} does not export (as text symbols) {missing}"


# ----------------------------------------------------------------------------------------------
# glibc floor of the linux64 binary
# ----------------------------------------------------------------------------------------------

GLIBC_FLOOR = (2, 17)  # manylinux2014: RHEL/CentOS 7, Debian 8, Ubuntu 14.04 and later


def _glibc_versions(so):
    out = subprocess.run(["objdump", "-T", str(so)], capture_output=True, text=True, check=True).stdout
    return {tuple(int(x) for x in v.split(".")) for v in re.findall(r"GLIBC_(\d+(?:\.\d+)+)", out)}


@pytest.mark.parametrize("fmu", sorted(helpers.FMU_DIR.glob("*.fmu")), ids=lambda p: p.stem)
def test_linux64_needs_no_glibc_newer_than_2_17(fmu, tmp_path):
    if shutil.which("objdump") is None:
        pytest.fail("objdump is not installed: run scripts/setup.sh (binutils)", pytrace=False)
    so, names = _extract_member(fmu, f"binaries/linux64/{fmu.stem}.so", tmp_path)
    assert so is not None, f"{fmu.name} has no linux64 binary: {names}"
    versions = _glibc_versions(so)
    assert versions, f"{so.name}: no GLIBC_ symbol versions found (objdump -T)"
    newest = max(versions)
    assert newest <= GLIBC_FLOOR, (
        f"{fmu.name}: binaries/linux64 needs GLIBC_{'.'.join(map(str, newest))}, newer than "
        f"{'.'.join(map(str, GLIBC_FLOOR))} (build.rs links it with cargo-zigbuild for "
        f"x86_64-unknown-linux-gnu.2.17 when .venv has cargo-zigbuild and ziglang)")


# ----------------------------------------------------------------------------------------------
# the win64 DLL under Wine
# ----------------------------------------------------------------------------------------------

def _dll_of(ident, tmp_path):
    fmu = helpers.require_fmu(helpers.FMU_DIR / f"{ident}.fmu")
    member = f"binaries/win64/{ident}.dll"
    dll, names = _extract_member(fmu, member, tmp_path)
    if dll is None:
        msg = f"{fmu.name} has no {member}"
        if ON_CI:
            pytest.fail(msg + "; on CI the win64 DLL must be built", pytrace=False)
        pytest.skip(msg + " (built without mingw-w64 or the x86_64-pc-windows-gnu target)")
    return fmu, dll


@pytest.mark.parametrize("ident", list(VARIANTS))
def test_win64_dll_does_not_import_process_prng(ident, tmp_path):
    """std imports ProcessPrng from bcryptprimitives.dll (Windows 10 and later); src/fmi/exports.rs
    provides it inside the DLL, on BCryptGenRandom, so the DLL loads on older Windows and Wine 8."""
    _, dll = _dll_of(ident, tmp_path)
    if shutil.which(OBJDUMP) is None:
        pytest.fail(f"{OBJDUMP} is not installed: run scripts/setup.sh (gcc-mingw-w64-x86-64)", pytrace=False)
    out = subprocess.run([OBJDUMP, "-p", str(dll)], capture_output=True, text=True, check=True).stdout
    imported = [d.lower() for d in re.findall(r"^\s*DLL Name:\s*(\S+)", out, re.M)]
    assert "bcryptprimitives.dll" not in imported, imported
    assert "ProcessPrng" not in out
    # Nor is the replacement exported.
    m = re.search(r"\[Ordinal/Name Pointer\] Table(.*?)(?:\n\n|\Z)", out, re.S)
    assert m and "ProcessPrng" not in m.group(1)


def _wine():
    for w in ("wine64", "/usr/lib/wine/wine64", "wine"):
        path = shutil.which(w) or (w if os.path.isfile(w) else None)
        if path:
            return path
    return None


@pytest.fixture(scope="module")
def wine_env(tmp_path_factory):
    """Wine in a prefix of its own: created on the first start (a few seconds), no display, no
    Mono or Gecko installers, no debug output; its wineserver is stopped at the end."""
    wine = _wine()
    if wine is None:
        msg = "Wine is not installed (Debian's wine64; scripts/setup.sh installs it)"
        if ON_CI:
            pytest.fail(msg, pytrace=False)
        pytest.skip(msg)
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    env.update(WINEPREFIX=str(tmp_path_factory.mktemp("wineprefix")), WINEDEBUG="-all",
               WINEDLLOVERRIDES="mscoree,mshtml=", WINEARCH="win64")
    yield wine, env
    server = shutil.which("wineserver") or os.path.join(os.path.dirname(os.path.realpath(wine)), "wineserver")
    if os.path.exists(server):
        subprocess.run([server, "-k"], env=env, capture_output=True, timeout=60)


@pytest.fixture(scope="module")
def masters(tmp_path_factory):
    """tests/c/fmi_master.c built natively and for win64."""
    src = helpers.ROOT / "tests" / "c" / "fmi_master.c"
    d = tmp_path_factory.mktemp("master")
    native, win = d / "fmi_master", d / "fmi_master.exe"
    flags = ["-O1", "-std=c99", "-Wall", "-Wextra", "-Werror"]
    for cc, out, extra in (("cc", native, ["-ldl"]), ("x86_64-w64-mingw32-gcc", win, [])):
        if shutil.which(cc) is None:
            pytest.fail(f"{cc} is not installed: run scripts/setup.sh", pytrace=False)
        r = subprocess.run([cc, *flags, "-o", str(out), str(src), *extra], capture_output=True, text=True)
        assert r.returncode == 0, f"{cc} failed on {src}:\n{r.stderr}"
    return native, win


def _winpath(p: Path) -> str:
    return "Z:" + str(p).replace("/", "\\")


def _hst_inputs(names):
    """2 s of made-up excitation for hst: the drive ramps to 150 rad/s in 1 s, the pump at 60 % of
    its displacement, 20 N m of load from 0.5 s on."""
    import numpy as np

    t = np.round(np.arange(0, 2001) * 1e-3, 9)
    cols = {"drive.speed": np.minimum(t, 1.0) * 150.0, "pump.fraction": np.full_like(t, 0.6),
            "flywheel.load_torque": np.where(t >= 0.5, 20.0, 0.0)}
    return t, [cols[n] for n in names]


# ident: (trace or None, inputs)
RUNS = {
    "eha_crane": "base_cycle",
    "eha_crane_torque": "torque_cycle",
    "hst": None,
}


@pytest.mark.parametrize("ident", list(RUNS))
def test_win64_dll_runs_under_wine_as_linux64(ident, tmp_path, wine_env, masters):
    import numpy as np
    from fmpy import read_model_description

    fmu, dll = _dll_of(ident, tmp_path)
    so, _ = _extract_member(fmu, f"binaries/linux64/{ident}.so", tmp_path)
    md = read_model_description(str(fmu))
    res = tmp_path / "resources"
    res.mkdir()
    with zipfile.ZipFile(fmu) as z:
        for n in z.namelist():
            if n.startswith("resources/") and not n.endswith("/"):
                (res / os.path.basename(n)).write_bytes(z.read(n))
    by_name = {v.name: v for v in md.modelVariables}
    trace = RUNS[ident]
    if trace is not None:
        tr = helpers.load_trace(helpers.TRACE_DIR / f"{trace}.csv.gz")
        in_names, out_names = tr.inputs, tr.outputs
        t, cols = tr.data["time"], [tr.data[c] for c in in_names]
    else:
        in_names = [v.name for v in md.modelVariables if v.causality == "input"]
        out_names = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
        t, cols = _hst_inputs(in_names)
    inputs = tmp_path / "inputs.csv"
    with open(inputs, "w") as f:
        f.write("time," + ",".join(in_names) + "\n")
        for k in range(len(t)):
            f.write(",".join(repr(float(x)) for x in [t[k]] + [c[k] for c in cols]) + "\n")
    in_vrs = ",".join(str(by_name[n].valueReference) for n in in_names)
    out_vrs = ",".join(str(by_name[n].valueReference) for n in out_names)

    native, win = masters
    wine, env = wine_env
    lin_out, win_out = tmp_path / "linux64.csv", tmp_path / "win64.csv"
    r = subprocess.run([str(native), str(so), md.guid, res.as_uri(), str(inputs), str(lin_out), in_vrs, out_vrs],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, f"linux64 run failed:\n{r.stderr[-3000:]}"
    uri = "file:///" + _winpath(res).replace("\\", "/")
    r = subprocess.run([wine, str(win), _winpath(dll), md.guid, uri, _winpath(inputs), _winpath(win_out),
                        in_vrs, out_vrs], capture_output=True, text=True, timeout=600, env=env,
                       stdin=subprocess.DEVNULL)
    assert r.returncode == 0, f"win64 run under Wine failed (exit {r.returncode}):\n{r.stdout[-2000:]}\n{r.stderr[-3000:]}"
    a = np.loadtxt(lin_out, delimiter=",", ndmin=2)
    b = np.loadtxt(win_out, delimiter=",", ndmin=2)
    assert a.shape == b.shape == (len(t) - 1, len(out_names) + 1), (a.shape, b.shape)
    assert np.array_equal(a[:, 0], b[:, 0])
    failures = []
    for j, name in enumerate(out_names, start=1):
        scale = max(np.ptp(a[:, j]), 1e-300)
        err = np.abs(a[:, j] - b[:, j])
        k = int(np.argmax(err))
        if not np.all(np.isfinite(b[:, j])) or err[k] > 1e-9 * scale:
            failures.append(f"{name}: win64 {b[k, j]!r} vs linux64 {a[k, j]!r} at t = {a[k, 0]} s "
                            f"({err[k] / scale:.2e} of the range)")
    assert not failures, "\n".join(failures)
