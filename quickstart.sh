#!/usr/bin/env bash
# Builds every FMU and simulates the default scenario (the report's sliding block) through fmpy
# with the report's load program: out/sliding_block_fmpy.csv and out/sliding_block_fmpy.png.
set -euo pipefail
cd "$(dirname "$0")"
source ./scripts_env.sh
./build_fmu.sh
.venv/bin/python examples/sliding_block_fmpy.py out
