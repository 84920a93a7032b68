//! The FMI layer, generic over the model: the C translation of FMI 2.0
//! ([`fmi2`]) and FMI 3.0 ([`fmi3`]), their shared pointer checks, panic
//! guards and FMU-state handling ([`ffi`]), and the two traits a model plugs
//! into it.
//!
//! - [`FmiInstance`] is what the C layers call: the state machine, variable
//!   access, stepping and FMU state of one instance. The isolator's
//!   [`crate::instance::Instance`] implements it (by delegating to its own
//!   methods, see `src/fmu.rs`); [`model::ModelInstance`] implements it for
//!   any [`model::FmuModel`].
//! - [`model::FmuModel`] is what is model-specific for a Co-Simulation model
//!   that uses the generic state machine of [`model::ModelInstance`]: its
//!   variable table, parameter validation, start, `do_step` and outputs.
//!
//! The C symbols are not defined here: a cdylib exports every `#[no_mangle]`
//! function of every crate it links, so two models in one binary would clash.
//! Each cdylib crate invokes [`export_fmi2!`](crate::export_fmi2) and
//! [`export_fmi3!`](crate::export_fmi3) once with its instance type; the
//! isolator's own crate does so behind its default feature `exports`.

pub mod ffi;
pub mod fmi2;
pub mod fmi3;
pub mod model;
pub mod rules;

pub use crate::instance::{Access, DiscardPolicy, LogSink, Mode, ModeSet, Status, StepResult};
use crate::logging::LogCategory;

/// One FMU instance as the C layers see it. Every method that can fail logs
/// its reason (through [`FmiInstance::fail`], which also enters the error
/// mode) before returning Error.
pub trait FmiInstance: Sized + 'static {
    /// A saved FMU state (FMI get/set/serialize FMU state).
    type SavedState: Clone;
    /// The shared library's name inside the FMU (`modelIdentifier`).
    const MODEL_IDENTIFIER: &'static str;
    /// Whether the model description declares `<ModelExchange>`; without
    /// it, instantiation for Model Exchange is refused.
    const PROVIDES_MODEL_EXCHANGE: bool;
    /// Number of Model Exchange continuous states.
    const CONTINUOUS_STATES: usize;

    /// The GUID (FMI 2.0) / instantiationToken (FMI 3.0) of this build.
    fn instantiation_token() -> &'static str;
    /// A new instance in mode Instantiated with all start values.
    fn new(
        name: &str,
        sink: Option<Box<dyn LogSink>>,
        logging_on: bool,
        always_log_problems: bool,
    ) -> Self;
    /// The same instance, for Model Exchange (only called when
    /// [`FmiInstance::PROVIDES_MODEL_EXCHANGE`]).
    fn for_model_exchange(self) -> Self;
    /// Whether it was instantiated for Model Exchange.
    fn is_model_exchange(&self) -> bool;

    /// Names the FMI function being executed (prefix of messages).
    fn enter(&mut self, function: &'static str);
    /// Logs `message` in `category` if the category is enabled.
    fn log(&self, status: Status, category: LogCategory, message: &str);
    /// Logs an error and moves to the error mode.
    fn fail(&mut self, message: &str) -> Status;
    /// Error (logged) unless the current mode is in `allowed`.
    fn check_mode(&mut self, allowed: ModeSet) -> Result<(), Status>;
    /// Switches debug logging; `categories` empty means all.
    fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status;

    /// FMI 2.0 fmi2SetupExperiment; FMI 3.0 enter-initialization arguments.
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Status;
    /// Enters Initialization Mode.
    fn enter_initialization_mode(&mut self) -> Status;
    /// Leaves Initialization Mode (validates and starts the model).
    fn exit_initialization_mode(&mut self) -> Status;
    /// Terminates.
    fn terminate(&mut self) -> Status;
    /// Back to Instantiated with all start values.
    fn reset(&mut self) -> Status;

    /// Reads values of the type `access` handles.
    fn get<T>(
        &mut self,
        vrs: &[u32],
        access: Access,
        out: &mut [T],
        convert: impl Fn(f64) -> T,
    ) -> Status;
    /// Writes values after checking each (nothing is written unless all are valid).
    fn set(&mut self, vrs: &[u32], access: Access, values: &[f64]) -> Status;
    /// FMI 2.0 fmi2SetRealInputDerivatives.
    fn set_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Status;
    /// FMI 2.0 fmi2GetRealOutputDerivatives / FMI 3.0 fmi3GetOutputDerivatives.
    fn get_output_derivatives(&mut self, vrs: &[u32], orders: &[i32], out: &mut [f64]) -> Status;

    /// Advances from `current_time` by `step` (FMI doStep; the FMI layers
    /// call it where [`FmiInstance::quick_step`] did not take the step).
    fn do_step(&mut self, current_time: f64, step: f64, policy: DiscardPolicy) -> StepResult;
    /// [`FmiInstance::do_step`] where it is cheap and cannot fail, in Step
    /// Mode only (the FMI layers call it first, before checking the mode):
    /// the end of the step taken, or `None`, changing nothing, where the
    /// general path must decide.
    #[inline(always)]
    fn quick_step(&mut self, _current_time: f64, _step: f64) -> Option<f64> {
        None
    }
    /// End of the last successful step.
    fn last_successful_time(&self) -> f64;
    /// Whether the FMU cannot continue by itself (FMI 2.0 fmi2Terminated).
    fn wants_termination(&self) -> bool;

    /// Copy of the FMU state.
    fn save_state(&self) -> Box<Self::SavedState>;
    /// Why `state` cannot be restored into this instance, if it cannot.
    fn state_mismatch(&self, state: &Self::SavedState) -> Option<String>;
    /// Restores a saved state.
    fn restore_state(&mut self, state: &Self::SavedState);
    /// Serializes a saved state.
    fn serialize_state(state: &Self::SavedState) -> Result<Vec<u8>, String>;
    /// Reads a serialized state, checking that it came from this FMU build.
    fn deserialize_state(bytes: &[u8]) -> Result<Box<Self::SavedState>, String>;

    /// Model Exchange: into Event Mode.
    fn enter_event_mode(&mut self) -> Status {
        self.fail(NO_MODEL_EXCHANGE)
    }
    /// Model Exchange: into Continuous-Time Mode.
    fn enter_continuous_time_mode(&mut self) -> Status {
        self.fail(NO_MODEL_EXCHANGE)
    }
    /// Model Exchange: sets the independent variable.
    fn set_time(&mut self, _time: f64) -> Status {
        self.fail(NO_MODEL_EXCHANGE)
    }
    /// Model Exchange: sets the continuous states.
    fn set_continuous_states(&mut self, _states: &[f64]) -> Status {
        self.fail(NO_MODEL_EXCHANGE)
    }
    /// Model Exchange: the continuous states.
    fn get_continuous_states(&mut self, _out: &mut [f64]) -> Status {
        self.fail(NO_MODEL_EXCHANGE)
    }
    /// Model Exchange: the state derivatives.
    fn get_derivatives(&mut self, _out: &mut [f64]) -> Status {
        self.fail(NO_MODEL_EXCHANGE)
    }
    /// Model Exchange: nominal magnitudes of the continuous states.
    fn get_nominals(&mut self, _out: &mut [f64]) -> Status {
        self.fail(NO_MODEL_EXCHANGE)
    }
    /// Model Exchange: checks the number of event indicators asked for.
    fn check_event_indicator_count(&mut self, _n: usize) -> Status {
        self.fail(NO_MODEL_EXCHANGE)
    }
    /// Model Exchange: `d unknown / d known`, row-major. Also what the directional and
    /// adjoint derivative calls ask for, so the default names the missing capability.
    fn partial_derivatives(
        &mut self,
        _unknowns: &[u32],
        _knowns: &[u32],
    ) -> Result<Vec<f64>, Status> {
        Err(self.fail(NO_PARTIAL_DERIVATIVES))
    }
}

/// What the Model Exchange defaults say. The C layers refuse Model Exchange
/// calls on a Co-Simulation instance before they get here, so a model
/// without Model Exchange never reaches them through the C API.
const NO_MODEL_EXCHANGE: &str = "Model Exchange is not provided by this FMU";

/// What the partial-derivative default says (the capability flags of FMI 2.0 / 3.0).
const NO_PARTIAL_DERIVATIVES: &str =
    "directional and adjoint derivatives are not provided by this \
FMU (providesDirectionalDerivative(s) = false)";

/// Bytes of the checksum that ends a serialized FMU state.
const STATE_CHECKSUM_LEN: usize = 8;

/// FNV-1a (64 bit) of a serialized state's header and body: detects truncation and any
/// single-bit error (not a cryptographic hash: it guards against accidents, not attackers).
fn state_checksum(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |hash, &byte| {
        (hash ^ u64::from(byte)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// A serialized FMU state, the same layout for every model: `magic` (the model's state
/// format), the instantiation token (the build), the postcard body, the checksum.
pub(crate) fn serialize_fmu_state<T: serde::Serialize>(
    magic: &[u8],
    token: &str,
    state: &T,
) -> Result<Vec<u8>, String> {
    let mut bytes = magic.to_vec();
    bytes.extend_from_slice(token.as_bytes());
    let body =
        postcard::to_stdvec(state).map_err(|e| format!("cannot serialize the FMU state: {e}"))?;
    bytes.extend_from_slice(&body);
    let sum = state_checksum(&bytes);
    bytes.extend_from_slice(&sum.to_le_bytes());
    Ok(bytes)
}

/// Reads what [`serialize_fmu_state`] wrote, refusing another model's or build's state and
/// any truncated or altered bytes: without the checksum a flipped bit in a value, the mode
/// or a length could decode into a different, valid-looking state.
pub(crate) fn deserialize_fmu_state<T: serde::de::DeserializeOwned>(
    magic: &[u8],
    token: &str,
    bytes: &[u8],
) -> Result<T, String> {
    let token = token.as_bytes();
    let header = magic.len() + token.len();
    if bytes.len() < header || &bytes[..magic.len()] != magic {
        return Err(format!(
            "{} bytes are not a serialized state of this FMU (wrong header)",
            bytes.len()
        ));
    }
    if &bytes[magic.len()..header] != token {
        return Err("the serialized state comes from a different build of this FMU (instantiation token differs)".into());
    }
    let end = bytes.len().saturating_sub(STATE_CHECKSUM_LEN);
    let (Some(body), Ok(stored)) = (
        bytes.get(header..end).filter(|_| end >= header),
        <[u8; STATE_CHECKSUM_LEN]>::try_from(&bytes[end.max(header)..]),
    ) else {
        return Err(format!(
            "the serialized state is corrupt: {} bytes are too short (truncated)",
            bytes.len()
        ));
    };
    if u64::from_le_bytes(stored) != state_checksum(&bytes[..end]) {
        return Err(
            "the serialized state is corrupt: its checksum does not match (truncated or altered)"
                .into(),
        );
    }
    postcard::from_bytes(body).map_err(|e| format!("the serialized state is corrupt: {e}"))
}
