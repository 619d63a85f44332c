#!/usr/bin/env bash
# The FMU binary in the `fmu` profile (release without debug info, stripped, fat LTO; see
# Cargo.toml), then every FMU packaged into dist/ by the Rust packager (release build, zip crate).
# Extra arguments go to the release build: test.sh passes --all-targets, so that the packager
# and the tests share one feature resolution (the dev-dependencies turn on features of shared
# crates such as libc and typenum) and `cargo test --release` builds nothing twice.
# The two builds run side by side: the fmu profile's fat LTO in one codegen unit keeps a single
# core busy for minutes, which the release build fills.
set -euo pipefail
cd "$(dirname "$0")"
cargo build --profile fmu --lib &
fmu_build=$!
if ! cargo build --release --bin package_fmu "$@"; then
    kill "$fmu_build" 2>/dev/null || true
    wait "$fmu_build" || true
    exit 1
fi
wait "$fmu_build"
target/release/package_fmu --out dist --lib target/fmu/libwearsim.so
