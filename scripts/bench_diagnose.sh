#!/usr/bin/env bash
# Times `eha diagnose` on SPEC's demo measurement (tests/data/measured/demo_hidden_effect.csv.gz:
# 20 s at 1 kHz, every candidate: the effects, the plant parameters and the sensors) RUNS times
# and prints each wall time, the median, the CPU time and the verdict; as a baseline, times
# `eha compare` (one model run and the numerical-error run) on the same data and prints the ratio
# of the medians. It prints figures only: no threshold, so a slow machine does not make it fail.
# The target (issue 15) is a diagnose median <= 2 s; the load average is printed beside it, since
# the machine's 2 cores are often shared.
#
# Usage: scripts/bench_diagnose.sh [RUNS]     (default 5; env EHA, FMU, DATA override the paths,
#        TARGET_S the target; scripts/bench_diagnose_ddh.sh runs it on a ddh measurement)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

RUNS=${1:-5}
EHA=${EHA:-target/release/eha}
FMU=${FMU:-fmu/eha_crane.fmu}
DATA=${DATA:-tests/data/measured/demo_hidden_effect.csv.gz}
TARGET_S=${TARGET_S:-2}

for f in "$EHA" "$FMU" "$DATA"; do
    [[ -e $f ]] || { echo "bench_diagnose: $f is missing (run \`cargo build --release\` first)" >&2; exit 1; }
done

TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", b - a }'; }
median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2]; else printf "%.3f\n", (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# cpu_of FILE CMD...: runs CMD and writes its user and system CPU seconds to FILE (GNU time when
# installed, else bash's own accounting of the children).
cpu_of() {
    local out=$1
    shift
    if [[ -x /usr/bin/time ]]; then
        /usr/bin/time -f "%U %S" -o "$out" "$@"
    else
        local before after
        before=$(times | tail -1)
        "$@"
        after=$(times | tail -1)
        python3 -c 'import sys
def s(t): m, _, r = t.partition("m"); return 60 * float(m) + float(r.rstrip("s"))
b, a = sys.argv[1].split(), sys.argv[2].split()
print(s(a[0]) - s(b[0]), s(a[1]) - s(b[1]))' "$before" "$after" >"$out"
    fi
}

# time_runs LABEL CMD...: runs CMD RUNS times (stdout of the last run kept in $TMP/LABEL.json),
# prints each wall time, leaves the times in the array TIMES.
time_runs() {
    local label=$1
    shift
    TIMES=()
    CPUS=()
    for ((i = 1; i <= RUNS; i++)); do
        local t0 t1
        t0=$(now)
        cpu_of "$TMP/$label.cpu" "$@" >"$TMP/$label.json" 2>"$TMP/$label.err" || {
            echo "bench_diagnose: $label run $i failed:" >&2
            cat "$TMP/$label.err" >&2
            exit 1
        }
        t1=$(now)
        TIMES+=("$(elapsed "$t0" "$t1")")
        CPUS+=("$(awk '{ printf "%.3f", $1 + $2 }' "$TMP/$label.cpu")")
        printf '  %-8s run %d: %8s s  (CPU %s s)\n' "$label" "$i" "${TIMES[-1]}" "${CPUS[-1]}"
    done
}

echo "eha diagnose vs eha compare on $DATA ($(nproc) cores, $RUNS runs each)"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
time_runs diagnose "$EHA" diagnose --fmu "$FMU" --data "$DATA" --json
DIAG=("${TIMES[@]}")
DIAG_CPU=("${CPUS[@]}")
CANDIDATES=$(python3 - "$TMP/diagnose.json" <<'PY'
import json, sys
k = [c["kind"] for c in json.load(open(sys.argv[1]))["candidates"]]
print(f"{len(k)} candidates: {k.count('effect')} effects, {k.count('parameter')} parameters, {k.count('sensor')} sensors")
PY
)
VERDICT=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["verdict"])' "$TMP/diagnose.json")
time_runs compare "$EHA" compare --fmu "$FMU" --data "$DATA" --json
COMP=("${TIMES[@]}")

MD=$(median "${DIAG[@]}")
MC=$(median "${COMP[@]}")
echo
echo "diagnose: median $MD s   (runs: ${DIAG[*]}; CPU median $(median "${DIAG_CPU[@]}") s; $CANDIDATES)"
echo "compare:  median $MC s   (runs: ${COMP[*]})"
echo "ratio diagnose/compare (medians): $(awk -v a="$MD" -v b="$MC" 'BEGIN { printf "%.1f", a / b }')"
echo "verdict: $VERDICT"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "target: diagnose median <= $TARGET_S s: $(awk -v a="$MD" -v t="$TARGET_S" 'BEGIN { print (a <= t) ? "met" : "NOT met" }')"
