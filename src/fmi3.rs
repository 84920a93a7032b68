//! The isolator's FMI 3.0 C symbols (feature `exports`, on by default): the
//! generic layer [`crate::fmi::fmi3`] instantiated for [`Instance`]. A crate
//! that builds another model's FMU depends on this one with
//! `default-features = false` and invokes [`export_fmi3!`](crate::export_fmi3)
//! for its own instance type instead.

#[cfg(feature = "exports")]
use crate::instance::Instance;

#[cfg(feature = "exports")]
crate::export_fmi3!(Instance);
