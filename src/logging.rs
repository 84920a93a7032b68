//! Log categories the FMU declares (standard FMI names) and uses.

/// A log category.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LogCategory {
    /// State transitions, initialization results, solver summaries.
    Events,
    /// Newton iterations of the static equilibrium.
    NonlinearSystems,
    /// Messages that come with a Warning status.
    StatusWarning,
    /// Messages that come with a Discard status.
    StatusDiscard,
    /// Messages that come with an Error status.
    StatusError,
    /// Messages that come with a Fatal status.
    StatusFatal,
}

/// `(category, name in the XML, description)`, in declaration order.
pub static LOG_CATEGORIES: [(LogCategory, &str, &str); 6] = [
    (
        LogCategory::Events,
        "logEvents",
        "State transitions, initialization results and step summaries",
    ),
    (
        LogCategory::NonlinearSystems,
        "logNonlinearSystems",
        "Newton iterations of the static equilibrium",
    ),
    (
        LogCategory::StatusWarning,
        "logStatusWarning",
        "Messages returned with status Warning",
    ),
    (
        LogCategory::StatusDiscard,
        "logStatusDiscard",
        "Messages returned with status Discard (a step that left the mechanism's range)",
    ),
    (
        LogCategory::StatusError,
        "logStatusError",
        "Messages returned with status Error",
    ),
    (
        LogCategory::StatusFatal,
        "logStatusFatal",
        "Messages returned with status Fatal",
    ),
];

/// FMI 2.0's catch-all category name, accepted by `fmi2SetDebugLogging`.
pub const LOG_ALL: &str = "logAll";

impl LogCategory {
    /// The XML name.
    pub fn name(self) -> &'static str {
        LOG_CATEGORIES
            .iter()
            .find(|(category, _, _)| *category == self)
            .map_or("logEvents", |(_, name, _)| name)
    }

    /// Position in [`LOG_CATEGORIES`] (a bit in the enabled mask).
    pub fn bit(self) -> u32 {
        1 << (self as u32)
    }

    /// The category with this XML name.
    pub fn from_name(name: &str) -> Option<Self> {
        LOG_CATEGORIES
            .iter()
            .find(|(_, n, _)| *n == name)
            .map(|(category, _, _)| *category)
    }
}

/// SetDebugLogging for any instance: `categories` empty switches every category on or off;
/// named ones (or [`LOG_ALL`]) are added to or removed from `enabled`. An unknown name changes
/// nothing and is the error message.
pub fn switch_debug_logging(
    logging_on: &mut bool,
    enabled: &mut u32,
    on: bool,
    categories: &[&str],
) -> Result<(), String> {
    if categories.is_empty() {
        *logging_on = on;
        *enabled = if on { u32::MAX } else { 0 };
        return Ok(());
    }
    let mut mask = 0;
    for name in categories {
        if *name == LOG_ALL {
            mask = u32::MAX;
        } else if let Some(category) = LogCategory::from_name(name) {
            mask |= category.bit();
        } else {
            let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(_, n, _)| *n).collect();
            return Err(format!(
                "unknown log category \"{name}\" (known: {})",
                known.join(", ")
            ));
        }
    }
    if on {
        *logging_on = true;
        *enabled |= mask;
    } else {
        *enabled &= !mask;
    }
    Ok(())
}

/// The model identifier: name of the shared library inside the FMUs.
pub const MODEL_IDENTIFIER: &str = "CoupledIsolator";
/// The model name.
pub const MODEL_NAME: &str = "CoupledIsolator";
