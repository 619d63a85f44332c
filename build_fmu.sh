#!/usr/bin/env bash
# The FMU binary in the `fmu` profile (release without debug info, stripped, fat LTO; see
# Cargo.toml), then every FMU packaged into dist/ by the Rust packager (release build, zip crate).
# Extra arguments go to the release build: test.sh passes --all-targets, so that the packager
# and the tests share one feature resolution (the dev-dependencies turn on features of shared
# crates such as libc and typenum) and `cargo test --release` builds nothing twice.
set -euo pipefail
cd "$(dirname "$0")"
cargo build --profile fmu --lib
cargo build --release --bin package_fmu "$@"
target/release/package_fmu --out dist --lib target/fmu/libwearsim.so
