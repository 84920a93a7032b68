#!/usr/bin/env bash
# Builds the shared libraries in release mode and packages the FMUs into dist/:
# the isolator (CoupledIsolator.fmu) and the vehicle (VehicleRoadInput.fmu), FMI 2.0 and 3.0.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
cargo build --release --quiet -p coupled-isolator
# vehicle-fmu is outside the workspace (see its Cargo.toml: it must link coupled-isolator
# without the isolator's exports) and builds into target/vehicle-fmu/, so that its
# no-exports build of coupled-isolator never replaces target/release/libcoupled_isolator.so.
cargo build --release --quiet --manifest-path vehicle-fmu/Cargo.toml --target-dir target/vehicle-fmu
cargo run --release --quiet -p build-fmu -- --library target/release/libcoupled_isolator.so \
    --vehicle-library target/vehicle-fmu/release/libvehicle_fmu.so --out dist
