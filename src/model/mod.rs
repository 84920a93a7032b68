//! The physics of the isolator, pure Rust: parameters, leg kinematics, forces,
//! equations of motion and static equilibrium (`MODEL.md`). No FFI, no FMI.

mod inertia;
mod isolator;
mod jacobian;
mod kinematics;
mod params;
pub mod trig;

pub use inertia::{rod_dynamics, rod_momentum_rate, rod_weight, RodDynamics, RodMasses, Rods};
pub use isolator::{
    BaseMotion, Elastic, ElasticState, Equilibrium, EquilibriumError, Isolator, PlatformState,
    Response,
};
pub use jacobian::{known, ResponseJacobian, Rows, KNOWNS};
pub use kinematics::{LegAngles, LegGeometry, Matrix3, Mechanism, PitchTrig, Pose, RangeError};
pub use params::{ParameterError, Parameters, DEFAULT_HINGE_STIFFNESS};

#[cfg(test)]
mod rod_tests;
#[cfg(test)]
mod tests;
