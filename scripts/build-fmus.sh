#!/usr/bin/env bash
# Builds the shared libraries in release mode and packages the FMUs into dist/:
# the isolator (CoupledIsolator.fmu) and the vehicle (VehicleRoadInput.fmu), FMI 2.0 and 3.0.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
# vehicle-fmu is outside the workspace (see its Cargo.toml: it must link coupled-isolator
# without the isolator's exports) and builds into target/vehicle-fmu/, so that its
# no-exports build of coupled-isolator never replaces target/release/libcoupled_isolator.so.
# Sharing nothing with the two builds below (its own target directory and lock), it runs
# beside them: their ends are single-threaded (codegen-units = 1, fat LTO) and leave a core idle.
cargo build --release --quiet --manifest-path vehicle-fmu/Cargo.toml --target-dir target/vehicle-fmu &
vehicle_build=$!
trap 'kill "$vehicle_build" 2>/dev/null || true' EXIT  # if a build below fails
cargo build --release --quiet -p coupled-isolator
cargo build --release --quiet -p build-fmu
wait "$vehicle_build"
trap - EXIT
cargo run --release --quiet -p build-fmu -- --library target/release/libcoupled_isolator.so \
    --vehicle-library target/vehicle-fmu/release/libvehicle_fmu.so --out dist
