//! The isolator's FMI 2.0 C symbols (feature `exports`, on by default): the
//! generic layer [`crate::fmi::fmi2`] instantiated for [`Instance`]. A crate
//! that builds another model's FMU depends on this one with
//! `default-features = false` and invokes [`export_fmi2!`](crate::export_fmi2)
//! for its own instance type instead.

pub use crate::fmi::fmi2::Fmi2CallbackFunctions;
#[cfg(feature = "exports")]
use crate::instance::Instance;

#[cfg(feature = "exports")]
crate::export_fmi2!(Instance);
