#!/usr/bin/env bash
# Builds the shared library in release mode and packages both FMUs into dist/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
cargo build --release --quiet -p coupled-isolator
cargo run --release --quiet -p build-fmu -- --library target/release/libcoupled_isolator.so --out dist
