#!/usr/bin/env bash
# Builds every FMU and simulates the default scenario, the report's bending-under-tension test
# (30 mm of pull in 300 steps), through fmpy, then the sliding block: CSV and PNG files in out/.
set -euo pipefail
cd "$(dirname "$0")"
source ./scripts_env.sh
./build_fmu.sh
.venv/bin/python examples/bending_under_tension_fmpy.py out
.venv/bin/python examples/sliding_block_fmpy.py out
