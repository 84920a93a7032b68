//! The vehicle FMU's C symbols: the isolator crate's generic FMI layer for the vehicle model.
//! Everything model-specific is in `vehicle::fmu`; everything FMI-generic (state machine,
//! argument checks, panic guards, logging, FMU state) in `coupled_isolator::fmi`. The export
//! macros are the only code here; their `unsafe` blocks (passing the importer's pointers on to
//! the generic layer, which checks them) are written in `coupled_isolator`'s C-boundary files.

#![deny(unsafe_op_in_unsafe_fn)]

use coupled_isolator::fmi::model::ModelInstance;
use vehicle::fmu::VehicleModel;

/// The instance type behind the vehicle FMU's C handles.
pub type VehicleInstance = ModelInstance<VehicleModel>;

coupled_isolator::export_fmi2!(VehicleInstance);
coupled_isolator::export_fmi3!(VehicleInstance);
