#!/usr/bin/env bash
# Runs every test of wearsim on a fresh machine: installs what the tests need first.
set -euo pipefail
cd "$(dirname "$0")"

# System packages: libclang for the `fmi` importer crate used by the FMU tests (bindgen).
need_apt=()
dpkg -s libclang-dev >/dev/null 2>&1 || need_apt+=(libclang-dev)
if [ ${#need_apt[@]} -gt 0 ]; then
  if [ "$(id -u)" = 0 ]; then SUDO=""; else SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${need_apt[@]}" >/dev/null
fi

cargo test --all-targets 2>&1
