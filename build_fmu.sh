#!/usr/bin/env bash
# Every FMU packaged into dist/ (scripts_fmu.sh): the fmu profile's binary, built beside the
# release build of the packager. Extra arguments go to the release build: with --all-targets
# the packager and the tests share one feature resolution (the dev-dependencies turn on
# features of shared crates such as libc and typenum) and `cargo test --release` then builds
# nothing twice.
set -euo pipefail
cd "$(dirname "$0")"
source ./scripts_fmu.sh
start_fmu_build
if ! cargo build --release --bin package_fmu "$@"; then
    abort_fmu_build
    exit 1
fi
package_fmus
