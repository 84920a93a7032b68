#!/usr/bin/env bash
# Command 2 of the README: every test, Rust and fmpy, installing what it needs.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
echo "== formatting and lints"
cargo fmt --all -- --check
cargo clippy --release --quiet --workspace --all-targets -- -D warnings
# vehicle-fmu is a workspace of its own (see its Cargo.toml).
(cd vehicle-fmu && cargo fmt -- --check &&
    cargo clippy --release --quiet --target-dir ../target/vehicle-fmu -- -D warnings)
echo "== panic guard (test-only hook; runs first: the FMU build below replaces its library)"
# The test lists the exports of target/release/libcoupled_isolator.so, so build that first,
# with the test target in the same command: selecting a test switches on the dev-dependencies,
# whose features unify into the library's dependencies. A plain `cargo build` of the library
# resolves them differently, and `cargo test` then compiled the whole library a second time.
cargo build --release --quiet --features panic-hook -p coupled-isolator --lib --test panic_guard
cargo test --release --quiet --features panic-hook --test panic_guard
echo "== building the FMUs"
"$root/scripts/build-fmus.sh"
echo "== Rust tests (unit, model-description, fmi-rs importer)"
cargo test --release --workspace
echo "== memory check (valgrind)"
"$root/scripts/memcheck.sh"
echo "== fmpy tests"
python="$("$root/scripts/venv.sh")"
"$python" -m pytest -q "$root/tests/python"
