#!/usr/bin/env bash
# The first command of the README: installs what is missing, builds the FMUs, simulates the base
# cycle with fmpy and plots it against the reference trace (out/demo_base_cycle.png).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

bash scripts/setup.sh
cargo build --release
.venv/bin/python scripts/demo.py "$@"
# The diagnosis workflow on SPEC's synthetic measurement (docs/tools.md, "Worked example").
target/release/eha improve --fmu fmu/eha_crane.fmu --data tests/data/measured/demo_hidden_effect.csv.gz \
    --report out/demo_report.html --write-fmu out/eha_crane_fitted.fmu
echo "wrote out/demo_base_cycle.csv, out/demo_base_cycle.png, out/demo_report.html, out/eha_crane_fitted.fmu"
