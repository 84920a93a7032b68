//! The vehicle FMU's robustness suite: its C API (the generic FMI layer of
//! `coupled_isolator::fmi` for `ModelInstance<VehicleModel>`) called in-process, to the
//! standard of the isolator's `tests/robustness/` (see ROBUSTNESS.md, "The vehicle FMU").
//!
//! One test binary on purpose: every integration-test binary costs a fat-LTO link in release.

mod bad_input;
mod calls;
mod common;
mod discard;
mod fmu_state;
mod fuzz;
mod state_machine;
