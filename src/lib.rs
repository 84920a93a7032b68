//! Coupled multi-directional QZS vibration isolator: physics, integrators and
//! the FMI 2.0 / 3.0 Co-Simulation FMU built on them.

pub mod model;
pub mod solver;
