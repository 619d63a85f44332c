#!/usr/bin/env bash
# Runs every test of wearsim on a fresh machine: installs what the tests need first
# (libclang for the `fmi` importer crate, a venv with pinned fmpy/numpy/pytest), builds the
# FMUs, then runs the Rust tests and the fmpy tests.
set -euo pipefail
cd "$(dirname "$0")"
source ./scripts_env.sh
# --all-targets: the packager's release build is the tests' build too (build_fmu.sh).
./build_fmu.sh --all-targets
cargo test --release --all-targets 2>&1
# Two workers: the fmpy runs are single-threaded, and one after another they took 9 of CI's 30
# minutes. Tests go to whichever worker is free, except the press line's, which share a module
# fixture (its xdist_group): whole files per worker (loadfile) left one worker with test_fmus.py,
# 470 s, while the other idled after 200 s.
.venv/bin/python -m pytest -q -n 2 --dist loadgroup --durations=10 tests/python
