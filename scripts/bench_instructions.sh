#!/usr/bin/env bash
# Issue 11's "an effect costs nothing while it is off", by instruction count: the hst cycle of
# `cargo bench --bench speed` (10 s, 1 ms steps) through the FMI API, once on the preset as
# shipped (every applicable effect present, those it does not declare off) and once built with
# `effects = "declared"`, each under valgrind's callgrind counting only inside fmi2DoStep,
# fmi2SetReal and fmi2GetReal (the run, not the loading). It prints both counts and their ratio
# against the target (<= 1.03). Wall-clock ratios on a shared 2-core machine scatter by a few per
# cent between runs; the instruction counts are the same every run.
#
# Usage: scripts/bench_effects_off.sh        (needs valgrind: apt-get install valgrind)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

command -v valgrind >/dev/null || { echo "bench_effects_off: valgrind is not installed" >&2; exit 1; }
BIN=$(cargo bench --bench speed --no-run 2>&1 | sed -n 's/.*Executable .*(\(.*speed-[0-9a-f]*\)).*/\1/p' | tail -1)
[[ -x $BIN ]] || { echo "bench_effects_off: could not find the speed bench's binary" >&2; exit 1; }

TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
count() {
    EHA_BENCH_EFFECTS_OFF_ONCE=$1 valgrind --tool=callgrind --callgrind-out-file="$TMP/$1.out" \
        --toggle-collect=fmi2DoStep --toggle-collect=fmi2SetReal --toggle-collect=fmi2GetReal \
        "$BIN" >"$TMP/$1.txt" 2>"$TMP/$1.err"
    sed -n 's/.*Collected : *\([0-9]*\).*/\1/p' "$TMP/$1.err"
}
echo "effects off, by instruction count inside the FMI calls (hst, 10 s at 1 ms steps):"
ALL=$(count all)
DECLARED=$(count declared)
cat "$TMP/all.txt" "$TMP/declared.txt"
awk -v a="$ALL" -v d="$DECLARED" 'BEGIN {
    r = a / d
    printf "  every effect present and off: %d instructions; only the declared ones: %d; ratio %.4f (target <= 1.030, %s)\n",
        a, d, r, (r <= 1.03 ? "met" : "NOT met")
}'
