#!/usr/bin/env bash
# Every FMU packaged into dist/ by the Rust packager (zip crate), around the release build's
# cdylib (Cargo.toml: stripped, one codegen unit). Extra arguments go to the release build:
# test.sh passes --all-targets, so that the packager, the FMU binary and the tests come from one
# build with one feature resolution (the dev-dependencies turn on features of shared crates
# such as libc and typenum) and `cargo test --release` builds nothing twice.
set -euo pipefail
cd "$(dirname "$0")"
cargo build --release --lib --bin package_fmu "$@"
target/release/package_fmu --out dist --lib target/release/libwearsim.so
