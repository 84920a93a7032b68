//! A generic FMU instance for Co-Simulation models: [`ModelInstance<M>`]
//! keeps the FMI state machine, variable access with its checks, logging,
//! stepping with its Discard semantics and the FMU state, and asks the model
//! ([`FmuModel`]) only for what is its own: the variable table, the
//! parameters' validation, the start, `do_step` and the outputs.
//!
//! The rules are the isolator's (`src/instance.rs`), for a model without
//! Model Exchange, input derivatives or tunable physics: parameters are set
//! before the end of initialization (tunable ones also between steps, taking
//! effect from the next step), inputs at any time before a step, and outputs
//! are computed from the state and the inputs when read.

use super::rules::{self, settable};
use super::{Access, DiscardPolicy, FmiInstance, LogSink, Mode, ModeSet, Status, StepResult};
use crate::logging::LogCategory;
use crate::variables::{Causality, ValueType, Variability};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

/// One variable of a model's table; its value reference is its index.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelVariable {
    /// Structured name (`mount.y`).
    pub name: &'static str,
    /// One line for the XML and the documentation.
    pub description: &'static str,
    /// Real, Integer or Boolean (enumerations: see [`ModelVariable::check`]).
    pub value_type: ValueType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Start value (parameters and inputs; booleans 0/1).
    pub start: Option<f64>,
    /// Unit name (one of the model's [`FmuModel::UNITS`]).
    pub unit: Option<&'static str>,
    /// Smallest allowed value.
    pub min: Option<f64>,
    /// Largest allowed value.
    pub max: Option<f64>,
    /// Outputs: whether they depend directly on the inputs (at the same
    /// communication point); otherwise they depend on the state only.
    pub feedthrough: bool,
}

impl ModelVariable {
    /// A variable with only its name, description, causality and variability
    /// (Real, no start, unit or range): the base of the constructors.
    pub const fn new(
        name: &'static str,
        causality: Causality,
        variability: Variability,
        description: &'static str,
    ) -> Self {
        Self {
            name,
            description,
            value_type: ValueType::Real,
            causality,
            variability,
            start: None,
            unit: None,
            min: None,
            max: None,
            feedthrough: false,
        }
    }

    /// A fixed Real parameter with a start value, a unit and an optional range.
    pub const fn parameter(
        name: &'static str,
        start: f64,
        unit: &'static str,
        min: Option<f64>,
        max: Option<f64>,
        description: &'static str,
    ) -> Self {
        Self {
            start: Some(start),
            unit: Some(unit),
            min,
            max,
            ..Self::new(name, Causality::Parameter, Variability::Fixed, description)
        }
    }

    /// A fixed Integer parameter with its range.
    pub const fn integer_parameter(
        name: &'static str,
        start: i32,
        min: i32,
        max: i32,
        description: &'static str,
    ) -> Self {
        Self {
            value_type: ValueType::Integer,
            start: Some(start as f64),
            min: Some(min as f64),
            max: Some(max as f64),
            ..Self::new(name, Causality::Parameter, Variability::Fixed, description)
        }
    }

    /// A continuous Real input with start value 0.
    pub const fn input(name: &'static str, unit: &'static str, description: &'static str) -> Self {
        Self {
            start: Some(0.0),
            unit: Some(unit),
            ..Self::new(name, Causality::Input, Variability::Continuous, description)
        }
    }

    /// A continuous Real output; `feedthrough` if it depends on the inputs directly.
    pub const fn output(
        name: &'static str,
        unit: &'static str,
        feedthrough: bool,
        description: &'static str,
    ) -> Self {
        Self {
            unit: Some(unit),
            feedthrough,
            ..Self::new(
                name,
                Causality::Output,
                Variability::Continuous,
                description,
            )
        }
    }

    /// Checks a value against the type and the declared range (the rules of every model:
    /// [`rules::check_value`]).
    pub fn check(&self, value: f64) -> Result<(), String> {
        rules::check_value(self, value)
    }
}

rules::variable_rules_from_fields!(ModelVariable);

/// The token that ties a binary to its `modelDescription.xml`: a hash of
/// what the binary's value handling depends on in `variables`, as a GUID
/// (the isolator's `variables::instantiation_token` recipe, over a
/// [`ModelVariable`] table and prefixed with the model identifier).
pub fn instantiation_token_of(model_identifier: &str, variables: &[ModelVariable]) -> String {
    let mut text = format!("{model_identifier};");
    for (vr, v) in variables.iter().enumerate() {
        text.push_str(&format!(
            "{vr}|{}|{:?}|{:?}|{:?}|{:?};",
            v.name,
            v.value_type,
            v.causality,
            v.variability,
            v.start.map(f64::to_bits)
        ));
    }
    let hash = |seed: u64| {
        text.bytes()
            .fold(seed, |h, b| (h ^ u64::from(b)).wrapping_mul(0x100000001b3))
    };
    let (a, b) = (hash(0xcbf29ce484222325), hash(0x84222325cbf29ce4));
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

/// A step the model could not complete: the instance returns Discard with
/// `reason` and keeps the state of the step's start.
#[derive(Debug, Clone, PartialEq)]
pub struct StepFailure {
    /// What went wrong, for the log.
    pub reason: String,
}

/// What is model-specific in a Co-Simulation FMU built on [`ModelInstance`].
///
/// `Self` is the model built from the parameter values (not part of the FMU
/// state: it is rebuilt from the values when a state is restored);
/// [`FmuModel::State`] is what evolves in time and is saved with the FMU state.
pub trait FmuModel: Sized + 'static {
    /// What evolves in time (serialized with the FMU state via serde).
    type State: Clone + std::fmt::Debug + PartialEq + Serialize + DeserializeOwned;
    /// The shared library's name inside the FMU.
    const MODEL_IDENTIFIER: &'static str;
    /// The variable table: value reference = index.
    const VARIABLES: &'static [ModelVariable];
    /// Eight bytes at the head of a serialized FMU state (a format version).
    const STATE_MAGIC: &'static [u8; 8];

    /// The GUID / instantiationToken (normally [`instantiation_token_of`] in a `OnceLock`).
    fn instantiation_token() -> &'static str;
    /// Validates the parameters in `values` (indexed by value reference)
    /// beyond their declared ranges and builds the model; the message names
    /// the offending parameter.
    fn build(values: &[f64]) -> Result<Self, String>;
    /// The state at `start_time`.
    fn start(&self, values: &[f64], start_time: f64) -> Result<Self::State, String>;
    /// Advances `state` from `time` to `end` with the inputs in `values`.
    fn do_step(
        &self,
        state: &mut Self::State,
        values: &[f64],
        time: f64,
        end: f64,
    ) -> Result<(), StepFailure>;
    /// Writes every output and local variable for `state` and the inputs
    /// into `values`.
    fn outputs(&self, state: &Self::State, time: f64, values: &mut [f64]);
}

/// The part of a [`ModelInstance`] an FMU state captures.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(bound = "S: Serialize + DeserializeOwned")]
pub struct ModelCore<S> {
    mode: Mode,
    /// Every variable's value by value reference.
    values: Vec<f64>,
    start_time: f64,
    stop_time: Option<f64>,
    /// The model's time (the start time until the model is started).
    time: f64,
    /// The model's state once started (Initialization Mode and later).
    state: Option<S>,
    /// Whether the outputs in `values` are those of `state` and the inputs.
    outputs_current: bool,
    /// FMI 2.0: a step was discarded, the FMU asks to terminate.
    step_discarded: bool,
}

impl<S> ModelCore<S> {
    fn new(variables: &[ModelVariable]) -> Self {
        Self {
            mode: Mode::Instantiated,
            values: variables.iter().map(|v| v.start.unwrap_or(0.0)).collect(),
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            state: None,
            outputs_current: false,
            step_discarded: false,
        }
    }
}

/// One instance of a Co-Simulation FMU of the model `M`.
pub struct ModelInstance<M: FmuModel> {
    sink: Option<Box<dyn LogSink>>,
    logging_on: bool,
    /// Messages with status Warning and worse reach the sink even with logging off (FMI 2.0).
    always_log_problems: bool,
    enabled_categories: u32,
    /// The FMI function being executed, for messages.
    function: &'static str,
    /// The model built from the current parameters (None until needed).
    model: Option<M>,
    core: ModelCore<M::State>,
}

fn type_name(value_type: ValueType) -> &'static str {
    match value_type {
        ValueType::Real => "Real",
        ValueType::Integer => "Integer",
        ValueType::Boolean => "Boolean",
        ValueType::Enumeration(_) => "Enumeration",
    }
}

fn accepts(access: Access, value_type: ValueType) -> bool {
    matches!(
        (access, value_type),
        (Access::Real, ValueType::Real)
            | (
                Access::Fmi2Integer,
                ValueType::Integer | ValueType::Enumeration(_)
            )
            | (Access::Int32, ValueType::Integer)
            | (Access::Int64, ValueType::Enumeration(_))
            | (Access::Boolean, ValueType::Boolean)
    )
}

impl<M: FmuModel> ModelInstance<M> {
    /// The current mode.
    pub fn mode(&self) -> Mode {
        self.core.mode
    }

    /// The model's current time.
    pub fn time(&self) -> f64 {
        self.core.time
    }

    fn lookup(&mut self, vr: u32, access: Access) -> Result<&'static ModelVariable, Status> {
        let Some(variable) = M::VARIABLES.get(vr as usize) else {
            return Err(self.fail(&format!(
                "unknown value reference {vr} (valid: 0 to {})",
                M::VARIABLES.len() - 1
            )));
        };
        if !accepts(access, variable.value_type) {
            return Err(self.fail(&format!(
                "variable {} (value reference {vr}) is of type {}, not accessible as {access:?}",
                variable.name,
                type_name(variable.value_type)
            )));
        }
        Ok(variable)
    }

    /// Builds the model from the parameters and its start state (once per
    /// initialization; again after parameters changed before the end of it).
    fn ensure_started(&mut self) -> Result<(), Status> {
        if self.core.state.is_some() && self.model.is_some() {
            return Ok(());
        }
        if let Err(message) = self.check_inputs() {
            return Err(self.fail(&message));
        }
        let started = M::build(&self.core.values).and_then(|model| {
            let state = model.start(&self.core.values, self.core.start_time)?;
            Ok((model, state))
        });
        match started {
            Ok((model, state)) => {
                self.model = Some(model);
                self.core.state = Some(state);
                self.core.time = self.core.start_time;
                self.core.outputs_current = false;
                Ok(())
            }
            Err(message) => Err(self.fail(&message)),
        }
    }

    /// The model for the current parameters (rebuilt after a restored state
    /// or a tunable change).
    fn ensure_model(&mut self) -> Result<(), Status> {
        if self.model.is_some() {
            return Ok(());
        }
        match M::build(&self.core.values) {
            Ok(model) => {
                self.model = Some(model);
                Ok(())
            }
            Err(message) => Err(self.fail(&message)),
        }
    }

    fn check_inputs(&self) -> Result<(), String> {
        for (variable, value) in M::VARIABLES.iter().zip(&self.core.values) {
            if variable.causality == Causality::Input && !value.is_finite() {
                return Err(format!("input {} = {value} is not finite", variable.name));
            }
        }
        Ok(())
    }

    /// Makes the outputs current (Initialization Mode: starts the model first).
    fn ensure_outputs(&mut self) -> Result<(), Status> {
        if self.core.outputs_current {
            return Ok(());
        }
        if self.core.mode == Mode::InitializationMode {
            self.ensure_started()?;
        }
        self.ensure_model()?;
        let (Some(model), Some(state)) = (self.model.as_ref(), self.core.state.as_ref()) else {
            return Err(self.fail("outputs are not available before initialization"));
        };
        let time = self.core.time;
        model.outputs(state, time, &mut self.core.values);
        self.core.outputs_current = true;
        Ok(())
    }
}

impl<M: FmuModel> FmiInstance for ModelInstance<M> {
    type SavedState = ModelCore<M::State>;
    const MODEL_IDENTIFIER: &'static str = M::MODEL_IDENTIFIER;
    const PROVIDES_MODEL_EXCHANGE: bool = false;
    const CONTINUOUS_STATES: usize = 0;

    fn instantiation_token() -> &'static str {
        M::instantiation_token()
    }

    fn new(
        _name: &str,
        sink: Option<Box<dyn LogSink>>,
        logging_on: bool,
        always_log_problems: bool,
    ) -> Self {
        Self {
            sink,
            logging_on,
            always_log_problems,
            enabled_categories: if logging_on { u32::MAX } else { 0 },
            function: "",
            model: None,
            core: ModelCore::new(M::VARIABLES),
        }
    }

    /// Never called ([`FmiInstance::PROVIDES_MODEL_EXCHANGE`] is false).
    fn for_model_exchange(self) -> Self {
        self
    }

    fn is_model_exchange(&self) -> bool {
        false
    }

    fn enter(&mut self, function: &'static str) {
        self.function = function;
    }

    fn log(&self, status: Status, category: LogCategory, message: &str) {
        let Some(sink) = &self.sink else { return };
        let problem = status >= Status::Warning;
        let enabled = self.logging_on && self.enabled_categories & category.bit() != 0;
        if enabled || (problem && self.always_log_problems) {
            let text = if self.function.is_empty() {
                message.to_string()
            } else {
                format!("{}: {}", self.function, message)
            };
            sink.log(status, category.name(), &text);
        }
    }

    fn fail(&mut self, message: &str) -> Status {
        self.log(Status::Error, LogCategory::StatusError, message);
        self.core.mode = Mode::Error;
        Status::Error
    }

    fn check_mode(&mut self, allowed: ModeSet) -> Result<(), Status> {
        if allowed.contains(self.core.mode) {
            Ok(())
        } else {
            let mode = self.core.mode;
            Err(self.fail(&format!(
                "not allowed in mode {mode:?} (illegal call sequence)"
            )))
        }
    }

    fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        match crate::logging::switch_debug_logging(
            &mut self.logging_on,
            &mut self.enabled_categories,
            on,
            categories,
        ) {
            Ok(()) => Status::Ok,
            Err(message) => self.fail(&message),
        }
    }

    fn setup_experiment(
        &mut self,
        _tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Status {
        if let Err(message) = rules::check_experiment(start_time, stop_time) {
            return self.fail(&message);
        }
        self.core.start_time = start_time;
        self.core.stop_time = stop_time;
        self.core.time = start_time;
        self.core.outputs_current = false;
        Status::Ok
    }

    fn enter_initialization_mode(&mut self) -> Status {
        self.core.mode = Mode::InitializationMode;
        self.core.state = None;
        self.model = None;
        self.core.outputs_current = false;
        self.log(
            Status::Ok,
            LogCategory::Events,
            "entered initialization mode",
        );
        Status::Ok
    }

    fn exit_initialization_mode(&mut self) -> Status {
        if let Err(status) = self.ensure_started() {
            return status;
        }
        self.core.mode = Mode::StepMode;
        self.log(
            Status::Ok,
            LogCategory::Events,
            &format!("initialized at t = {}", self.core.time),
        );
        Status::Ok
    }

    fn terminate(&mut self) -> Status {
        self.core.mode = Mode::Terminated;
        self.log(
            Status::Ok,
            LogCategory::Events,
            &format!("terminated at t = {}", self.core.time),
        );
        Status::Ok
    }

    fn reset(&mut self) -> Status {
        self.core = ModelCore::new(M::VARIABLES);
        self.model = None;
        self.log(Status::Ok, LogCategory::Events, "reset");
        Status::Ok
    }

    fn get<T>(
        &mut self,
        vrs: &[u32],
        access: Access,
        out: &mut [T],
        convert: impl Fn(f64) -> T,
    ) -> Status {
        if vrs.len() != out.len() {
            return self.fail(&format!(
                "{} value references but room for {} values",
                vrs.len(),
                out.len()
            ));
        }
        let mut computed = false;
        for &vr in vrs {
            match self.lookup(vr, access) {
                Ok(variable) => {
                    computed |= matches!(
                        variable.causality,
                        Causality::Output | Causality::Local | Causality::Independent
                    )
                }
                Err(status) => return status,
            }
        }
        // Instantiated: outputs are not defined yet; the stored values (0) are returned.
        if computed && self.core.mode != Mode::Instantiated {
            if let Err(status) = self.ensure_outputs() {
                return status;
            }
        }
        let time = self.core.time;
        for (slot, &vr) in out.iter_mut().zip(vrs) {
            let variable = &M::VARIABLES[vr as usize];
            let value = if variable.causality == Causality::Independent {
                time
            } else {
                self.core.values[vr as usize]
            };
            *slot = convert(value);
        }
        Status::Ok
    }

    fn set(&mut self, vrs: &[u32], access: Access, values: &[f64]) -> Status {
        if vrs.len() != values.len() {
            return self.fail(&format!(
                "{} value references but {} values",
                vrs.len(),
                values.len()
            ));
        }
        let mode = self.core.mode;
        let mut parameters_changed = false;
        for (&vr, &value) in vrs.iter().zip(values) {
            let variable = match self.lookup(vr, access) {
                Ok(variable) => variable,
                Err(status) => return status,
            };
            if let Err(message) = settable(variable, mode).and_then(|()| variable.check(value)) {
                return self.fail(&message);
            }
            parameters_changed |= variable.causality == Causality::Parameter;
        }
        let previous = self.core.values.clone();
        for (&vr, &value) in vrs.iter().zip(values) {
            self.core.values[vr as usize] = value;
        }
        if parameters_changed {
            if mode == Mode::StepMode {
                // Tunable parameters take effect from the next step; refuse values the model cannot use.
                if let Err(message) = M::build(&self.core.values) {
                    self.core.values = previous;
                    return self.fail(&message);
                }
                self.model = None;
            } else {
                // Before the end of initialization: the start is recomputed.
                self.model = None;
                self.core.state = None;
            }
        }
        self.core.outputs_current = false;
        Status::Ok
    }

    fn set_input_derivatives(&mut self, _vrs: &[u32], _orders: &[i32], _values: &[f64]) -> Status {
        self.fail("input derivatives are not supported (canInterpolateInputs = false)")
    }

    fn get_output_derivatives(
        &mut self,
        _vrs: &[u32],
        _orders: &[i32],
        _out: &mut [f64],
    ) -> Status {
        self.fail("output derivatives are not provided (maxOutputDerivativeOrder = 0)")
    }

    fn do_step(&mut self, current_time: f64, step: f64, policy: DiscardPolicy) -> StepResult {
        let time = self.core.time;
        let fail = |instance: &mut Self, message: String| StepResult {
            status: instance.fail(&message),
            last_successful_time: time,
        };
        let end =
            match rules::check_communication_step(time, current_time, step, self.core.stop_time) {
                Ok(end) => end,
                Err(message) => return fail(self, message),
            };
        if let Err(message) = self.check_inputs() {
            return fail(self, message);
        }
        if let Err(status) = self.ensure_model() {
            return StepResult {
                status,
                last_successful_time: time,
            };
        }
        let (Some(model), Some(state)) = (self.model.as_ref(), self.core.state.as_mut()) else {
            return fail(self, "no model state (internal error)".to_string());
        };
        let saved = state.clone();
        let outcome = model.do_step(state, &self.core.values, time, end);
        self.core.outputs_current = false;
        match outcome {
            Ok(()) => {
                self.core.time = end;
                StepResult {
                    status: Status::Ok,
                    last_successful_time: end,
                }
            }
            Err(failure) => {
                // Either way the FMU is as before the call (FMI 3.0 asks for it;
                // in FMI 2.0 the master reads lastSuccessfulTime = the step's start).
                *state = saved;
                if policy == DiscardPolicy::KeepPartialStep {
                    self.core.mode = Mode::StepFailed;
                    self.core.step_discarded = true;
                }
                self.log(
                    Status::Discard,
                    LogCategory::StatusDiscard,
                    &format!(
                        "step from t = {time} to {end} discarded: {}; the FMU is back at t = {time}",
                        failure.reason
                    ),
                );
                StepResult {
                    status: Status::Discard,
                    last_successful_time: time,
                }
            }
        }
    }

    fn last_successful_time(&self) -> f64 {
        self.core.time
    }

    fn wants_termination(&self) -> bool {
        self.core.step_discarded
    }

    fn save_state(&self) -> Box<Self::SavedState> {
        Box::new(self.core.clone())
    }

    fn state_mismatch(&self, _state: &Self::SavedState) -> Option<String> {
        None
    }

    fn restore_state(&mut self, state: &Self::SavedState) {
        self.core.clone_from(state);
        // The parameters may differ: the model is rebuilt from the restored values when needed.
        self.model = None;
        self.log(
            Status::Ok,
            LogCategory::Events,
            &format!(
                "restored FMU state at t = {} (mode {:?})",
                self.core.time, self.core.mode
            ),
        );
    }

    fn serialize_state(state: &Self::SavedState) -> Result<Vec<u8>, String> {
        super::serialize_fmu_state(M::STATE_MAGIC, M::instantiation_token(), state)
    }

    fn deserialize_state(bytes: &[u8]) -> Result<Box<Self::SavedState>, String> {
        let core: ModelCore<M::State> =
            super::deserialize_fmu_state(M::STATE_MAGIC, M::instantiation_token(), bytes)?;
        if core.values.len() != M::VARIABLES.len() {
            return Err("the serialized state has the wrong number of variables".into());
        }
        Ok(Box::new(core))
    }
}
