#!/usr/bin/env bash
# The engine's cost by instruction count, which a shared machine does not disturb:
# - each case of `cargo bench --bench speed` (the same cycles, through the FMI API, 1 ms steps,
#   rtol 1e-6), run once under valgrind's callgrind, counting only inside fmi2DoStep, fmi2SetReal
#   and fmi2GetReal (the run, not the loading): instructions per simulated millisecond;
# - issue 11's "an effect costs nothing while it is off": the hst cycle once on the preset as
#   shipped (every applicable effect present, those it does not declare off) and once built with
#   `effects = "declared"`, and the ratio of the two counts against the target (<= 1.03); the
#   same for the loader_lift cycle (a cylinder: LuGre friction present and off, a held state).
# Wall-clock ratios on a shared 2-core machine scatter by a few per cent between runs; these
# counts are the same every run.
#
# Usage: scripts/bench_instructions.sh [NAME]   (only the speed cases whose name contains NAME,
#        and the effects-off pair when NAME is empty or `effects`; needs valgrind)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

command -v valgrind >/dev/null || { echo "bench_instructions: valgrind is not installed" >&2; exit 1; }
BIN=$(cargo bench --bench speed --no-run 2>&1 | sed -n 's/.*Executable .*(\(.*speed-[0-9a-f]*\)).*/\1/p' | tail -1)
[[ -x $BIN ]] || { echo "bench_instructions: could not find the speed bench's binary" >&2; exit 1; }
FILTER=${1:-}

TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
# count VAR=VALUE...: the instructions inside the FMI calls of one run of the bench with these
# variables; the bench's own line goes to $TMP/last.txt.
count() {
    env "$@" valgrind --tool=callgrind --callgrind-out-file="$TMP/cg.out" \
        --toggle-collect=fmi2DoStep --toggle-collect=fmi2SetReal --toggle-collect=fmi2GetReal \
        "$BIN" >"$TMP/last.txt" 2>"$TMP/err.txt"
    sed -n 's/.*Collected : *\([0-9]*\).*/\1/p' "$TMP/err.txt"
}

CASES=("eha_crane, base cycle" "eha_crane_torque" "hst, displacement" "loader_lift" "32 hoses")
echo "instructions inside the FMI calls, per simulated millisecond (1 ms steps, rtol 1e-6):"
for c in "${CASES[@]}"; do
    [[ -z $FILTER || $c == *"$FILTER"* ]] || continue
    n=$(count "EHA_BENCH_ONCE=$c")
    # The bench prints NAME, simulated seconds, states and the solver's counters, tab-separated.
    awk -v n="$n" -F'\t' 'NR == 1 {
        printf "  %-46s %8.0f per ms (%.0f over %s s); %d states, %s\n", $1, n / ($2 * 1000), n, $2, $3, $4
    }' "$TMP/last.txt"
done

if [[ -z $FILTER || $FILTER == effects ]]; then
    echo "effects off (hst, 10 s at 1 ms steps):"
    ALL=$(count EHA_BENCH_EFFECTS_OFF_ONCE=all)
    sed 's/^/  /' "$TMP/last.txt"
    DECLARED=$(count EHA_BENCH_EFFECTS_OFF_ONCE=declared)
    sed 's/^/  /' "$TMP/last.txt"
    awk -v a="$ALL" -v d="$DECLARED" 'BEGIN {
        r = a / d
        printf "  every effect present and off: %.0f instructions; only the declared ones: %.0f; ratio %.4f (target <= 1.030, %s)\n",
            a, d, r, (r <= 1.03 ? "met" : "NOT met")
    }'
    echo "effects off (loader_lift, 4.5 s at 1 ms steps; LuGre friction off: a held state):"
    ALL=$(count "EHA_BENCH_ONCE=loader_lift")
    awk -F'\t' '{ printf "  all: %s states, %s\n", $3, $4 }' "$TMP/last.txt"
    DECLARED=$(count "EHA_BENCH_ONCE=loader_lift" EHA_BENCH_EFFECTS=declared)
    awk -F'\t' '{ printf "  declared: %s states, %s\n", $3, $4 }' "$TMP/last.txt"
    awk -v a="$ALL" -v d="$DECLARED" 'BEGIN {
        r = a / d
        printf "  every effect present and off: %.0f instructions; only the declared ones: %.0f; ratio %.4f (target <= 1.030, %s)\n",
            a, d, r, (r <= 1.03 ? "met" : "NOT met")
    }'
fi
