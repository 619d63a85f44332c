#!/usr/bin/env bash
# The FMU binary in the `fmu` profile (release without debug info, stripped, fat LTO; see
# Cargo.toml), then every FMU packaged into dist/ by the Rust packager (release build, zip crate).
set -euo pipefail
cd "$(dirname "$0")"
cargo build --profile fmu --lib
cargo build --release --bin package_fmu
target/release/package_fmu --out dist --lib target/fmu/libwearsim.so
