#!/usr/bin/env bash
# Release build of the FMU binary, then every FMU packaged into dist/ (Rust packager, zip crate).
set -euo pipefail
cd "$(dirname "$0")"
cargo build --release --lib --bin package_fmu
target/release/package_fmu --out dist --lib target/release/libwearsim.so
