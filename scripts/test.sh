#!/usr/bin/env bash
# The second command of the README: installs what is missing, builds the FMUs, runs the Rust
# tests (which also compiles the benches) and the Python test suite. Exits non-zero on any failure.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

bash scripts/setup.sh
cargo build --release
cargo test --release
# The benchmark prints its figures (real-time factor, error against the reference); no threshold.
cargo bench --bench speed
# Two workers (the machine has 2 cores; the FMU runs inside a test are mostly single-threaded),
# a file's tests on one worker so that its module fixtures are computed once.
.venv/bin/python -m pytest tests/python -q -n 2 --dist loadfile --durations=12
# The diagnosis benchmark prints its figures (median wall time against the 10 s target).
bash scripts/bench_diagnose.sh 3
# The same with the full candidate set of a preset: a 10 s, 1 kHz ddh measurement (target 10 s);
# one run here, to keep CI short (`scripts/bench_diagnose_ddh.sh 5` for a median).
bash scripts/bench_diagnose_ddh.sh 1
