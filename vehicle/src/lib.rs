//! A road vehicle that carries the isolator: a pitch-plane half-car ([`half_car`]) driven over a
//! reproducible ISO 8608 random road ([`road`]).
//!
//! Its body motion at the mount point is the isolator's base motion ([`half_car::BaseMotion`],
//! in the isolator's axes and signs), and the isolator's load on its base acts back on the body
//! ([`half_car::MountLoad`]): two-way coupling. The equations are integrated with the
//! isolator crate's own solvers (`coupled_isolator::solver`) through [`half_car::HalfCarSystem`];
//! [`simulation::Vehicle`] steps the car over its road like a co-simulation slave, and
//! [`fmu`] makes that an FMU model (variable table and `FmuModel`) for the isolator crate's
//! generic FMI layer (the C symbols are exported by the `vehicle-fmu` cdylib crate).

// Comparisons are written `!(x > 0.0)` on purpose: they are false for NaN,
// so a NaN never passes a validity check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
#![forbid(unsafe_code)]

pub mod fmu;
pub mod half_car;
pub mod road;
pub mod simulation;

pub use half_car::{
    BaseMotion, DrivenRoad, HalfCar, HalfCarParameters, HalfCarSystem, MountLoad, RoadUnderWheel,
    WheelInputs,
};
pub use road::{RoadClass, RoadProfile, RoadSettings};
