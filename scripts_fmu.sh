# Shared by build_fmu.sh and test.sh: the FMU binary in the `fmu` profile (release without
# debug info, stripped, fat LTO; see Cargo.toml), built in the background while the caller
# runs the release build (and, in test.sh, the Rust tests that need no FMU), then packaged into
# dist/ by the Rust packager (release build, zip crate). The fmu profile's fat LTO in one
# codegen unit keeps a single core busy for minutes, which the other work fills.

# Starts the fmu profile's build in the background.
start_fmu_build() {
    cargo build --profile fmu --lib &
    fmu_build=$!
}

# Stops that build (after a failure of the work beside it).
abort_fmu_build() {
    kill "$fmu_build" 2>/dev/null || true
    wait "$fmu_build" || true
}

# Waits for it and packages every FMU into dist/ (needs target/release/package_fmu).
package_fmus() {
    wait "$fmu_build"
    target/release/package_fmu --out dist --lib target/fmu/libwearsim.so
}
