//! Robustness tests through the exported C API, called in-process (see
//! ROBUSTNESS.md for the figures and how to rerun each part).
//!
//! One test binary on purpose: every integration-test binary costs a
//! fat-LTO link in release mode.

mod calls;
mod common;
mod concurrency;
mod faults;
mod fmu_state;
mod fuzz_api;
mod memory;
mod model_exchange;
mod quick_step;
mod state_machine;
