#!/usr/bin/env bash
# Times `eha diagnose` with the full candidate set of a preset (issue 11): every effect that is
# off, every fitted parameter of the effects that are on, every plant and oil parameter, the
# sensors, on a 10 s, 1 kHz measurement of fmu/ddh.fmu. The measurement is made here with
# `eha synth` (its own excitation, the motor within +/- 40 rad/s, a load of +/- 400 N on the rod,
# seed 5, the default noise by unit), with the issue's hidden defect: pump B's laminar leak at
# 3e-12 m3/(s Pa). Then scripts/bench_diagnose.sh times diagnose RUNS times against one compare
# and prints the medians, CPU times, candidate counts and the verdict. Figures only, no threshold:
# the target is a median of at most 10 s on this machine (2 cores, often shared: the load average
# is printed beside it).
#
# Usage: scripts/bench_diagnose_ddh.sh [RUNS]     (default 5; env EHA overrides the binary)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

EHA=${EHA:-target/release/eha}
FMU=fmu/ddh.fmu
for f in "$EHA" "$FMU"; do
    [[ -e $f ]] || { echo "bench_diagnose_ddh: $f is missing (run \`cargo build --release\` first)" >&2; exit 1; }
done
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
"$EHA" synth --fmu "$FMU" --duration 10 --step 0.001 --seed 5 \
    --range drive.speed=-40:40 --range cylinder.load_force=-400:400 \
    --truth pump_B.leak_laminar.enabled=true --truth pump_B.leak_laminar.K=3e-12 \
    --out "$TMP/ddh_10s_1kHz.csv" --json >/dev/null
EHA=$EHA FMU=$FMU DATA="$TMP/ddh_10s_1kHz.csv" TARGET_S=10 bash scripts/bench_diagnose.sh "${1:-5}"
