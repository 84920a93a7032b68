//! A road vehicle that carries the isolator: a pitch-plane half-car ([`half_car`]) driven over a
//! reproducible ISO 8608 random road ([`road`]).
//!
//! Its body motion at the mount point is the isolator's base motion ([`half_car::BaseMotion`],
//! in the isolator's axes and signs), and the isolator's load on its base acts back on the body
//! ([`half_car::MountLoad`]): two-way coupling. The equations are integrated with the
//! isolator crate's own solvers (`coupled_isolator::solver`) through [`half_car::HalfCarSystem`].

// Comparisons are written `!(x > 0.0)` on purpose: they are false for NaN,
// so a NaN never passes a validity check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
#![forbid(unsafe_code)]

pub mod half_car;
pub mod road;

pub use half_car::{
    BaseMotion, DrivenRoad, HalfCar, HalfCarParameters, HalfCarSystem, MountLoad, RoadUnderWheel,
    WheelInputs,
};
pub use road::{RoadClass, RoadProfile, RoadSettings};
