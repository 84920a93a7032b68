//! Coupled multi-directional QZS vibration isolator: physics, integrators and
//! the FMI 2.0 / 3.0 Co-Simulation FMU built on them.
//!
//! - [`model`]: the physics (`MODEL.md`), usable as a plain Rust library.
//! - [`solver`]: the integrators.
//! - [`variables`]: the one variable table both `modelDescription.xml` files
//!   are generated from.
//! - [`instance`]: the version-neutral FMU instance and its state machine.
//! - [`fmi`]: the FMI 2.0 / 3.0 C layers, generic over an [`fmi::FmiInstance`]
//!   (the isolator's `Instance`, or [`fmi::model::ModelInstance`] for another
//!   model), with the `export_fmi2!` / `export_fmi3!` macros that emit the C
//!   symbols; [`fmi2`] and [`fmi3`] invoke them for the isolator (feature
//!   `exports`, default).

// Comparisons are written `!(x > 0.0)` on purpose: they are false for NaN,
// so a NaN never passes a validity check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
// Index loops over the three axes read like the equations they implement.
#![allow(clippy::needless_range_loop)]
// Each unsafe operation gets its own block with its reason, also inside unsafe fns.
#![deny(unsafe_op_in_unsafe_fn)]

pub mod excitation;
pub mod fmi;
pub mod fmi2;
pub mod fmi3;
mod fmu;
pub mod input;
pub mod instance;
pub mod logging;
pub mod model;
pub mod simulation;
pub mod solver;
pub mod variables;
