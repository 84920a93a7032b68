//! The version-neutral FMU instance: parameters, inputs, outputs, stepping,
//! FMU state and the state machine. The FMI 2.0 and 3.0 layers only translate
//! C calls into these methods; every rule that both versions share lives here.

use crate::excitation::Sweep;
use crate::fmi::rules::{
    check_communication_step, check_experiment, check_value, communication_step_end, settable,
};
use crate::input::{InputDerivatives, VelocitySource};
use crate::logging::LogCategory;
use crate::model::{known, ResponseJacobian, KNOWNS};
use crate::model::{Isolator, Parameters};
use crate::simulation::{
    BaseInputs, BaseSettings, FailureKind, Simulation, Solver, StartCondition, STATE_SIZE,
};
use crate::solver::{DormandPrince45, DormandPrince853, Rk4};
use crate::variables::{
    by_vr, derivative_output, is_state, Causality, ValueType, Var, Variable, STATES, VARIABLES,
    VARIABLE_COUNT,
};
use serde::{Deserialize, Serialize};

/// Status of a call, ordered by severity (as in FMI).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    /// All well.
    Ok,
    /// Done, but something deserves attention.
    Warning,
    /// The step could not be completed; the master may retry from a saved state.
    Discard,
    /// The call failed; the instance is in its error state.
    Error,
    /// The instance is unusable.
    Fatal,
}

/// Where the instance is in the FMI life cycle. The FMI layers decide which
/// calls each mode allows; the names follow FMI 2.0.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    /// After instantiation or reset.
    Instantiated,
    /// Between enter and exit of initialization.
    InitializationMode,
    /// Initialized and ready for a step (FMI 2.0 stepComplete, FMI 3.0 Step Mode).
    StepMode,
    /// The last step returned Discard (FMI 2.0 stepFailed).
    StepFailed,
    /// After terminate.
    Terminated,
    /// A call returned Error.
    Error,
    /// Model Exchange: Event Mode (after initialization and at events).
    EventMode,
    /// Model Exchange: Continuous-Time Mode (the importer integrates).
    ContinuousTimeMode,
}

impl Mode {
    /// Bit for [`ModeSet`].
    pub const fn bit(self) -> u8 {
        1 << (self as u8)
    }
}

/// A set of modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ModeSet(pub u8);

impl ModeSet {
    /// Builds a set from modes.
    pub const fn of(modes: &[Mode]) -> Self {
        let mut bits = 0;
        let mut i = 0;
        while i < modes.len() {
            bits |= modes[i].bit();
            i += 1;
        }
        Self(bits)
    }
    /// Every mode.
    pub const ANY: ModeSet = ModeSet(0xff);
    /// Whether `mode` is in the set.
    pub const fn contains(self, mode: Mode) -> bool {
        self.0 & mode.bit() != 0
    }
}

/// Receives the instance's log messages (the importer's callback, wrapped by
/// the FMI layer).
pub trait LogSink {
    /// Delivers one message.
    fn log(&self, status: Status, category: &str, message: &str);
}

/// The part of the instance that an FMU state captures.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Core {
    mode: Mode,
    /// Every variable's value by index (booleans 0/1, enumerations their value).
    values: Vec<f64>,
    start_time: f64,
    stop_time: Option<f64>,
    master_tolerance: Option<f64>,
    simulation: Option<Simulation>,
    /// Whether `values` holds the outputs for the current time and inputs.
    outputs_current: bool,
    /// Whether `values` holds the outputs that need only the state (pose,
    /// velocity, kinetic energy, integrals); cheaper than all outputs.
    state_outputs_current: bool,
    /// Whether base inputs were set since the simulation last took them.
    inputs_pending: bool,
    /// Input derivatives sent for the next step (FMI 2.0).
    derivatives: InputDerivatives,
    /// End of the last successful communication step (or the good part of a discarded one).
    last_successful_time: f64,
    /// Set when a step was discarded part-way (FMI 2.0): the FMU cannot go on
    /// from there by itself, only from a restored state.
    stopped_part_way: bool,
}

impl Core {
    fn invalidate_outputs(&mut self) {
        self.outputs_current = false;
        self.state_outputs_current = false;
    }

    fn new() -> Self {
        let mut values = vec![0.0; VARIABLE_COUNT];
        for variable in &VARIABLES {
            if let Some(start) = variable.start {
                values[variable.id.index()] = start;
            }
        }
        Self {
            mode: Mode::Instantiated,
            values,
            start_time: 0.0,
            stop_time: None,
            master_tolerance: None,
            simulation: None,
            outputs_current: false,
            state_outputs_current: false,
            inputs_pending: true,
            derivatives: [[None; 6]; 2],
            last_successful_time: 0.0,
            stopped_part_way: false,
        }
    }
}

/// A saved FMU state.
pub type SavedState = Core;

/// Magic bytes and format version at the head of a serialized FMU state (v2: ends in a
/// checksum; v3: the simulation records whether its state is still to be evaluated, a
/// field postcard reads by position, so a v2 state would be misread and is refused).
const STATE_MAGIC: &[u8; 8] = b"CISOSTv3";

/// What an FMI layer asks a step to do when it cannot be completed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DiscardPolicy {
    /// Keep the state at the last good time (FMI 2.0: the master reads it, then restores).
    KeepPartialStep,
    /// Restore the state at the start of the step (FMI 3.0: "the FMU is in the same state as before the call").
    RollBack,
}

/// The outcome of a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepResult {
    /// Status to return.
    pub status: Status,
    /// The last good time (end of the step on success).
    pub last_successful_time: f64,
}

/// One FMU instance.
pub struct Instance {
    name: String,
    sink: Option<Box<dyn LogSink>>,
    logging_on: bool,
    /// Messages with status Warning and worse reach the sink even with logging off (FMI 2.0 practice).
    always_log_problems: bool,
    enabled_categories: u32,
    /// The FMI function being executed, for messages.
    function: &'static str,
    /// Instantiated for Model Exchange (the importer integrates) rather than Co-Simulation.
    model_exchange: bool,
    core: Core,
}

/// Number of Model Exchange continuous states.
pub const CONTINUOUS_STATES: usize = STATES.len();

/// The running modes of Model Exchange.
fn is_model_exchange_running(mode: Mode) -> bool {
    matches!(mode, Mode::EventMode | Mode::ContinuousTimeMode)
}

/// Modes in which the simulation runs and parameters change it in place.
fn is_running(mode: Mode) -> bool {
    mode == Mode::StepMode || is_model_exchange_running(mode)
}

fn type_name(value_type: ValueType) -> &'static str {
    match value_type {
        ValueType::Real => "Real",
        ValueType::Integer => "Integer",
        ValueType::Boolean => "Boolean",
        ValueType::Enumeration(_) => "Enumeration",
    }
}

/// Which value type a get/set call handles (the FMI layer maps its functions onto these).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Access {
    /// fmi2Get/SetReal, fmi3Get/SetFloat64.
    Real,
    /// fmi2Get/SetInteger (Integer and Enumeration in FMI 2.0).
    Fmi2Integer,
    /// fmi3Get/SetInt32 (Integer).
    Int32,
    /// fmi3Get/SetInt64 (Enumeration).
    Int64,
    /// Boolean.
    Boolean,
}

impl Access {
    fn accepts(self, value_type: ValueType) -> bool {
        matches!(
            (self, value_type),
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
}

impl Instance {
    /// A new instance in mode Instantiated with all start values.
    pub fn new(
        name: &str,
        sink: Option<Box<dyn LogSink>>,
        logging_on: bool,
        always_log_problems: bool,
    ) -> Self {
        Self {
            name: name.to_string(),
            sink,
            logging_on,
            always_log_problems,
            enabled_categories: if logging_on { u32::MAX } else { 0 },
            function: "",
            model_exchange: false,
            core: Core::new(),
        }
    }

    /// The same instance, for Model Exchange.
    pub fn for_model_exchange(mut self) -> Self {
        self.model_exchange = true;
        self
    }

    /// Whether it was instantiated for Model Exchange.
    pub fn is_model_exchange(&self) -> bool {
        self.model_exchange
    }

    /// Instance name given at instantiation.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Current mode.
    pub fn mode(&self) -> Mode {
        self.core.mode
    }

    /// Names the FMI function being executed (prefix of messages).
    pub fn enter(&mut self, function: &'static str) {
        self.function = function;
    }

    /// Logs `message` in `category` if the category is enabled.
    pub fn log(&self, status: Status, category: LogCategory, message: &str) {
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

    /// Logs an error and moves to the error mode.
    pub fn fail(&mut self, message: &str) -> Status {
        self.log(Status::Error, LogCategory::StatusError, message);
        self.core.mode = Mode::Error;
        Status::Error
    }

    /// Logs an error for a call the state machine forbids. Per FMI, an illegal
    /// call is an error like any other.
    #[inline]
    pub fn check_mode(&mut self, allowed: ModeSet) -> Result<(), Status> {
        if allowed.contains(self.core.mode) {
            Ok(())
        } else {
            Err(self.refuse_in_this_mode())
        }
    }

    /// The error of [`Instance::check_mode`].
    #[cold]
    #[inline(never)]
    fn refuse_in_this_mode(&mut self) -> Status {
        let mode = self.core.mode;
        self.fail(&format!(
            "not allowed in mode {mode:?} (illegal call sequence)"
        ))
    }

    /// Switches debug logging. `categories` empty means all.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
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

    /// Records the experiment setup (FMI 2.0 fmi2SetupExperiment; FMI 3.0 enter-initialization arguments).
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Status {
        if let Err(message) = check_experiment(start_time, stop_time) {
            return self.fail(&message);
        }
        if let Some(tol) = tolerance {
            if !(tol > 0.0 && tol.is_finite()) {
                return self.fail(&format!("tolerance {tol} must be finite and positive"));
            }
        }
        self.core.start_time = start_time;
        self.core.stop_time = stop_time;
        self.core.master_tolerance = tolerance;
        self.core.last_successful_time = start_time;
        self.core.invalidate_outputs();
        Status::Ok
    }

    /// Enters initialization mode.
    pub fn enter_initialization_mode(&mut self) -> Status {
        self.core.mode = Mode::InitializationMode;
        self.core.simulation = None;
        self.core.invalidate_outputs();
        self.log(
            Status::Ok,
            LogCategory::Events,
            "entered initialization mode",
        );
        Status::Ok
    }

    /// Leaves initialization mode: validates everything and starts the simulation.
    pub fn exit_initialization_mode(&mut self) -> Status {
        if let Err(status) = self.ensure_simulation() {
            return status;
        }
        self.core.mode = if self.model_exchange {
            Mode::EventMode
        } else {
            Mode::StepMode
        };
        self.core.last_successful_time = self.core.start_time;
        if let Err(status) = self.ensure_outputs() {
            return status;
        }
        let q = [
            self.value(Var::DeflectionX),
            self.value(Var::DeflectionY),
            self.value(Var::DeflectionTheta),
        ];
        self.log(
            Status::Ok,
            LogCategory::Events,
            &format!(
                "initialized at t = {}: relative pose ({:.9e} m, {:.9e} m, {:.9e} rad), compression {:.6}",
                self.core.start_time,
                q[0],
                q[1],
                q[2],
                self.value(Var::DeflectionCompression)
            ),
        );
        Status::Ok
    }

    /// Terminates.
    pub fn terminate(&mut self) -> Status {
        self.core.mode = Mode::Terminated;
        if self.model_exchange {
            self.log(
                Status::Ok,
                LogCategory::Events,
                &format!("terminated at t = {}", self.time()),
            );
        } else if let Some(simulation) = &self.core.simulation {
            let stats = simulation.solver.statistics();
            self.log(
                Status::Ok,
                LogCategory::Events,
                &format!(
                    "terminated at t = {}: {} accepted and {} rejected internal steps, {} right-hand-side evaluations",
                    simulation.time(), stats.accepted_steps, stats.rejected_steps, stats.rhs_evaluations
                ),
            );
        }
        Status::Ok
    }

    /// Back to mode Instantiated with all start values, as if newly instantiated.
    pub fn reset(&mut self) -> Status {
        self.core = Core::new();
        self.log(Status::Ok, LogCategory::Events, "reset");
        Status::Ok
    }

    #[inline]
    fn value(&self, var: Var) -> f64 {
        self.core.values[var.index()]
    }

    #[inline]
    fn lookup(&mut self, vr: u32, access: Access) -> Result<&'static Variable, Status> {
        match by_vr(vr) {
            Some(variable) if access.accepts(variable.value_type) => Ok(variable),
            _ => Err(self.lookup_failed(vr, access)),
        }
    }

    #[cold]
    fn lookup_failed(&mut self, vr: u32, access: Access) -> Status {
        let Some(variable) = by_vr(vr) else {
            return self.fail(&format!(
                "unknown value reference {vr} (valid: 0 to {})",
                VARIABLE_COUNT - 1
            ));
        };
        self.fail(&format!(
            "variable {} (value reference {vr}) is of type {}, not accessible as {access:?}",
            variable.name,
            type_name(variable.value_type)
        ))
    }

    /// Reads values. `read` receives the variable and its stored value.
    pub fn get<T>(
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
        // One pass: check every reference, and find what the reads need.
        let mut needs = Needs::Stored;
        for &vr in vrs {
            if let Err(status) = self.lookup(vr, access) {
                return status;
            }
            needs = needs.max(NEEDS[vr as usize]);
        }
        let ready = match needs {
            Needs::Evaluation => self.ensure_outputs(),
            Needs::State => self.ensure_state_outputs(),
            Needs::Stored => Ok(()),
        };
        if let Err(status) = ready {
            return status;
        }
        for (slot, &vr) in out.iter_mut().zip(vrs) {
            *slot = convert(self.core.values[vr as usize]);
        }
        Status::Ok
    }

    /// Writes values after checking each (nothing is written unless all are valid).
    pub fn set(&mut self, vrs: &[u32], access: Access, values: &[f64]) -> Status {
        if vrs.len() != values.len() {
            return self.fail(&format!(
                "{} value references but {} values",
                vrs.len(),
                values.len()
            ));
        }
        let mode = self.core.mode;
        let mut tunable_changed = false;
        for (&vr, &value) in vrs.iter().zip(values) {
            let variable = match self.lookup(vr, access) {
                Ok(variable) => variable,
                Err(status) => return status,
            };
            if let Err(message) = settable(variable, mode) {
                return self.fail(&message);
            }
            if let Err(message) = check_value(variable, value) {
                return self.fail(&message);
            }
            tunable_changed |= variable.causality == Causality::Parameter && is_running(mode);
        }
        let previous = self.core.values.clone();
        for (&vr, &value) in vrs.iter().zip(values) {
            let variable = &VARIABLES[vr as usize];
            self.core.values[vr as usize] = value;
            match variable.causality {
                Causality::Input => self.core.inputs_pending = true,
                Causality::Parameter if !is_running(mode) => self.core.simulation = None,
                _ => {}
            }
        }
        if tunable_changed {
            // Tunable parameters take effect from the next step; refuse values the physics cannot use.
            let parameters = parameters_from(&self.core.values);
            match Isolator::new(parameters) {
                Ok(isolator) => {
                    if let Some(simulation) = &mut self.core.simulation {
                        simulation.set_isolator(isolator);
                    }
                }
                Err(error) => {
                    self.core.values = previous;
                    return self.fail(&error.to_string());
                }
            }
        }
        self.core.invalidate_outputs();
        Status::Ok
    }

    /// Input derivatives for the next step (FMI 2.0 fmi2SetRealInputDerivatives).
    pub fn set_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Status {
        if vrs.len() != orders.len() || vrs.len() != values.len() {
            return self.fail("value references, orders and values differ in length");
        }
        let mut updates = Vec::with_capacity(vrs.len());
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let variable = match self.lookup(vr, Access::Real) {
                Ok(variable) => variable,
                Err(status) => return status,
            };
            if variable.causality != Causality::Input {
                return self.fail(&format!(
                    "{} is not an input; derivatives can only be set for inputs",
                    variable.name
                ));
            }
            if !(1..=2).contains(&order) {
                return self.fail(&format!(
                    "derivative order {order} for {} is not supported (1 or 2)",
                    variable.name
                ));
            }
            if !value.is_finite() {
                return self.fail(&format!(
                    "derivative of order {order} for {} is {value}",
                    variable.name
                ));
            }
            let input_index = vr as usize - Var::BaseX.index();
            updates.push((order as usize - 1, input_index, value));
        }
        for (order, input, value) in updates {
            self.core.derivatives[order][input] = Some(value);
        }
        self.core.inputs_pending = true;
        self.core.invalidate_outputs();
        Status::Ok
    }

    /// Output derivatives at the current time: platform pose orders 1 and 2,
    /// platform velocity order 1.
    pub fn get_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Status {
        if vrs.len() != orders.len() || vrs.len() != out.len() {
            return self.fail("value references, orders and values differ in length");
        }
        if let Err(status) = self.ensure_outputs() {
            return status;
        }
        for ((&vr, &order), slot) in vrs.iter().zip(orders).zip(out.iter_mut()) {
            let variable = match self.lookup(vr, Access::Real) {
                Ok(variable) => variable,
                Err(status) => return status,
            };
            let source = match (variable.id, order) {
                (Var::PlatformX, 1) => Var::PlatformVx,
                (Var::PlatformY, 1) => Var::PlatformVy,
                (Var::PlatformTheta, 1) => Var::PlatformOmega,
                (Var::PlatformX, 2) | (Var::PlatformVx, 1) => Var::PlatformAx,
                (Var::PlatformY, 2) | (Var::PlatformVy, 1) => Var::PlatformAy,
                (Var::PlatformTheta, 2) | (Var::PlatformOmega, 1) => Var::PlatformAlpha,
                _ => {
                    return self.fail(&format!(
                        "no derivative of order {order} for {}: derivatives are provided for platform.x, \
                         platform.y, platform.theta (orders 1 and 2) and platform.vx, platform.vy, \
                         platform.omega (order 1)",
                        variable.name
                    ))
                }
            };
            *slot = self.value(source);
        }
        Status::Ok
    }

    /// Advances from `current_time` by `step` (FMI doStep).
    #[inline]
    pub fn do_step(&mut self, current_time: f64, step: f64, policy: DiscardPolicy) -> StepResult {
        match self.quick_step(current_time, step) {
            Some(end) => StepResult {
                status: Status::Ok,
                last_successful_time: end,
            },
            None => self.do_step_in_general(current_time, step, policy),
        }
    }

    /// [`Instance::do_step`] in general (the FMI layers call it after
    /// trying [`Instance::quick_step`] themselves): out of line, so that the
    /// common case does not pay for its stack frame.
    #[inline(never)]
    pub fn do_step_in_general(
        &mut self,
        current_time: f64,
        step: f64,
        policy: DiscardPolicy,
    ) -> StepResult {
        let time = self
            .core
            .simulation
            .as_ref()
            .map_or(self.core.start_time, |s| s.time());
        let fail = |instance: &mut Self, message: String| StepResult {
            status: instance.fail(&message),
            last_successful_time: time,
        };
        let end = match check_communication_step(time, current_time, step, self.core.stop_time) {
            Ok(end) => end,
            Err(message) => return fail(self, message),
        };
        if let Err(status) = self.take_inputs() {
            return StepResult {
                status,
                last_successful_time: time,
            };
        }
        let saved = match policy {
            DiscardPolicy::RollBack => self.core.simulation.clone(),
            DiscardPolicy::KeepPartialStep => None,
        };
        let Some(simulation) = self.core.simulation.as_mut() else {
            return fail(self, "no simulation (internal error)".to_string());
        };
        let outcome = simulation.advance(end);
        self.core.derivatives = [[None; 6]; 2];
        self.core.invalidate_outputs();
        match outcome {
            Ok(()) => {
                self.core.last_successful_time = end;
                StepResult {
                    status: Status::Ok,
                    last_successful_time: end,
                }
            }
            Err(failure) if failure.kind != FailureKind::InvalidArguments => {
                let rolled_back = saved.is_some();
                let whereabouts = if let Some(saved) = saved {
                    // As before the call: the FMU's time and state are those at the step's start.
                    self.core.simulation = Some(saved);
                    format!(
                        "; the FMU is back at t = {time}, the start of the step. \
                         Retry with a smaller step, or with gentler inputs."
                    )
                } else {
                    self.core.last_successful_time = failure.last_good_time;
                    // The FMU cannot go on from a partial step by itself (only a
                    // restored state can), so it asks to terminate: fmpy's FMI 2.0
                    // loop then stops cleanly at the last good time instead of
                    // retrying the same step.
                    self.core.stopped_part_way = true;
                    self.core.mode = Mode::StepFailed;
                    format!(
                        "; the FMU stays at t = {}. Restore a saved state and retry with \
                         a smaller step, or with gentler inputs.",
                        failure.last_good_time
                    )
                };
                self.log(
                    Status::Discard,
                    LogCategory::StatusDiscard,
                    &format!(
                        "step from t = {time} to {end} discarded at t = {}: {}{whereabouts}",
                        failure.last_good_time, failure.reason
                    ),
                );
                StepResult {
                    status: Status::Discard,
                    // The FMU's own time when the call returns (FMI 3.0 lastSuccessfulTime).
                    last_successful_time: if rolled_back {
                        time
                    } else {
                        failure.last_good_time
                    },
                }
            }
            Err(failure) => StepResult {
                status: self.fail(&failure.reason),
                last_successful_time: failure.last_good_time,
            },
        }
    }

    /// [`Instance::do_step`] in the common case of a master stepping faster
    /// than the integrator with the base inputs held (none set since the
    /// last step): where the step needs no integration
    /// ([`Simulation::hold_inputs_and_advance_within_step`]), takes it and
    /// returns its end; it cannot fail, so there is nothing to roll back
    /// either. `None`, changing nothing, otherwise: the general path decides.
    #[inline(always)]
    pub fn quick_step(&mut self, current_time: f64, step: f64) -> Option<f64> {
        // Inputs not pending: neither values nor derivatives were set since
        // the last step took them (setting either marks them), so
        // `take_inputs` would hand the simulation the same inputs again.
        if self.core.inputs_pending || self.core.mode != Mode::StepMode || self.model_exchange {
            return None;
        }
        let simulation = self.core.simulation.as_mut()?;
        // The cheapest refusal first: landing, the window is always closed.
        if !(current_time + step <= simulation.hold_window_end()) {
            return None;
        }
        let end =
            communication_step_end(simulation.time(), current_time, step, self.core.stop_time)?;
        if !simulation.hold_inputs_and_advance_within_step(end) {
            return None;
        }
        self.core.invalidate_outputs();
        self.core.last_successful_time = end;
        Some(end)
    }

    /// End of the last successful step (or the good part of a discarded one).
    pub fn last_successful_time(&self) -> f64 {
        self.core.last_successful_time
    }

    /// Whether the FMU cannot continue (a step was discarded part-way).
    pub fn wants_termination(&self) -> bool {
        self.core.stopped_part_way
    }

    /// Current simulation time.
    pub fn time(&self) -> f64 {
        self.core
            .simulation
            .as_ref()
            .map_or(self.core.start_time, |s| s.time())
    }

    /// Copy of the FMU state.
    pub fn save_state(&self) -> Box<SavedState> {
        Box::new(self.core.clone())
    }

    /// Overwrites an existing saved state in place (reuses its allocation).
    pub fn save_state_into(&self, target: &mut SavedState) {
        target.clone_from(&self.core);
    }

    /// Why `state` cannot be restored into this instance: a state of a
    /// Model Exchange instance into a Co-Simulation one, or the reverse.
    pub fn state_mismatch(&self, state: &SavedState) -> Option<String> {
        let model_exchange_state = is_model_exchange_running(state.mode)
            || state
                .simulation
                .as_ref()
                .is_some_and(|s| s.continuous_inputs.is_some());
        let co_simulation_state = matches!(state.mode, Mode::StepMode | Mode::StepFailed)
            || state
                .simulation
                .as_ref()
                .is_some_and(|s| s.continuous_inputs.is_none());
        let interface = |me: bool| {
            if me {
                "Model Exchange"
            } else {
                "Co-Simulation"
            }
        };
        let mismatch = if self.model_exchange {
            co_simulation_state
        } else {
            model_exchange_state
        };
        mismatch.then(|| {
            format!(
                "the FMU state comes from a {} instance; this instance was instantiated for {}",
                interface(!self.model_exchange),
                interface(self.model_exchange)
            )
        })
    }

    /// Restores a saved state.
    pub fn restore_state(&mut self, state: &SavedState) {
        self.core.clone_from(state);
        self.log(
            Status::Ok,
            LogCategory::Events,
            &format!(
                "restored FMU state at t = {} (mode {:?})",
                self.time(),
                self.core.mode
            ),
        );
    }

    /// Serializes a saved state (the layout and checks of every model's: `crate::fmi`).
    pub fn serialize_state(state: &SavedState) -> Result<Vec<u8>, String> {
        crate::fmi::serialize_fmu_state(STATE_MAGIC, crate::variables::instantiation_token(), state)
    }

    /// Reads a serialized state, checking that it came from this FMU version and is intact.
    pub fn deserialize_state(bytes: &[u8]) -> Result<Box<SavedState>, String> {
        let core: Core = crate::fmi::deserialize_fmu_state(
            STATE_MAGIC,
            crate::variables::instantiation_token(),
            bytes,
        )?;
        if core.values.len() != VARIABLE_COUNT {
            return Err("the serialized state has the wrong number of variables".into());
        }
        Ok(Box::new(core))
    }

    /// Takes pending inputs into the simulation (building it first if needed).
    fn take_inputs(&mut self) -> Result<(), Status> {
        self.ensure_simulation()?;
        if let Some(simulation) = self.core.simulation.as_mut() {
            if self.model_exchange {
                if self.core.inputs_pending || simulation.continuous_inputs.is_none() {
                    let inputs = base_inputs_from(&self.core.values);
                    if let Err(message) = check_inputs(&inputs) {
                        return Err(self.fail(&message));
                    }
                    simulation.set_continuous_inputs(inputs);
                    self.core.inputs_pending = false;
                }
            } else if self.core.mode == Mode::StepMode || self.core.inputs_pending {
                let inputs = base_inputs_from(&self.core.values);
                if let Err(message) = check_inputs(&inputs) {
                    return Err(self.fail(&message));
                }
                simulation.set_inputs(inputs, &self.core.derivatives);
                self.core.inputs_pending = false;
            }
        }
        Ok(())
    }

    /// Builds the simulation from the current values (in Instantiated and
    /// InitializationMode this recomputes the start, e.g. the equilibrium).
    fn ensure_simulation(&mut self) -> Result<(), Status> {
        if self.core.simulation.is_some() {
            return Ok(());
        }
        match build_simulation(&self.core, self.model_exchange) {
            Ok((simulation, iterations)) => {
                if let Some(iterations) = iterations {
                    self.log(
                        Status::Ok,
                        LogCategory::NonlinearSystems,
                        &format!("static equilibrium found in {iterations} Newton iterations"),
                    );
                }
                self.core.simulation = Some(simulation);
                self.core.inputs_pending = false;
                Ok(())
            }
            Err(message) => Err(self.fail(&message)),
        }
    }

    /// Makes the outputs that need only the state current (see [`from_state_alone`]).
    fn ensure_state_outputs(&mut self) -> Result<(), Status> {
        if self.core.state_outputs_current || self.core.outputs_current {
            return Ok(());
        }
        if matches!(
            self.core.mode,
            Mode::Instantiated | Mode::InitializationMode
        ) {
            // The start depends on everything (equilibrium): take the full path.
            return self.ensure_outputs();
        }
        let Some(simulation) = self.core.simulation.as_mut() else {
            return Err(self.fail("outputs are not available before initialization"));
        };
        if !simulation.isolator.parameters.rod_masses().are_zero() {
            // The rods' kinetic energy needs the base motion and the leg angles.
            return self.ensure_outputs();
        }
        simulation.settle();
        let platform = simulation.platform();
        let kinetic = simulation.isolator.kinetic_energy(&platform);
        let time = simulation.time();
        let state = simulation.state();
        let values = &mut self.core.values;
        values[Var::Time.index()] = time;
        values[Var::PlatformX.index()..=Var::PlatformOmega.index()].copy_from_slice(&state[..6]);
        values[Var::EnergyKinetic.index()] = kinetic;
        values[Var::EnergyDissipated.index()] = state[crate::simulation::state_index::DISSIPATED];
        values[Var::EnergyBaseWork.index()] = state[crate::simulation::state_index::BASE_WORK];
        self.core.state_outputs_current = true;
        Ok(())
    }

    /// Makes all stored outputs current.
    fn ensure_outputs(&mut self) -> Result<(), Status> {
        if self.core.outputs_current {
            return Ok(());
        }
        if matches!(
            self.core.mode,
            Mode::Instantiated | Mode::InitializationMode
        ) {
            // Parameters or inputs may have changed: start afresh.
            if self.core.inputs_pending {
                self.core.simulation = None;
            }
            self.ensure_simulation()?;
        } else if self.core.inputs_pending
            && (self.core.mode == Mode::StepMode || is_model_exchange_running(self.core.mode))
        {
            // New inputs at this communication point (Model Exchange: at this
            // instant): outputs that feed through use them.
            self.take_inputs()?;
        }
        let Some(simulation) = self.core.simulation.as_mut() else {
            return Err(self.fail("outputs are not available before initialization"));
        };
        simulation.settle();
        let evaluation = match simulation.evaluate() {
            Ok(evaluation) => evaluation,
            Err(error) if is_model_exchange_running(self.core.mode) => {
                // The importer's integrator tried a state out of the
                // mechanism's range: it may retry with a smaller step.
                let time = simulation.time();
                self.log(
                    Status::Discard,
                    LogCategory::StatusDiscard,
                    &format!(
                        "the state at t = {time} is out of the mechanism's range: {error}. \
                         Reduce the integration step or restore a valid state."
                    ),
                );
                return Err(Status::Discard);
            }
            Err(error) => return Err(self.fail(&format!("outputs cannot be evaluated: {error}"))),
        };
        let time = simulation.time();
        let h0 = simulation.isolator.parameters.reference_height;
        let values = &mut self.core.values;
        let mut put = |var: Var, value: f64| values[var.index()] = value;
        let r = &evaluation.response;
        put(Var::Time, time);
        put(Var::PlatformX, evaluation.platform.pose[0]);
        put(Var::PlatformY, evaluation.platform.pose[1]);
        put(Var::PlatformTheta, evaluation.platform.pose[2]);
        put(Var::PlatformVx, evaluation.platform.velocity[0]);
        put(Var::PlatformVy, evaluation.platform.velocity[1]);
        put(Var::PlatformOmega, evaluation.platform.velocity[2]);
        put(Var::PlatformAx, r.platform_acceleration[0]);
        put(Var::PlatformAy, r.platform_acceleration[1]);
        put(Var::PlatformAlpha, r.platform_acceleration[2]);
        put(Var::DerPlatformX, evaluation.platform.velocity[0]);
        put(Var::DerPlatformY, evaluation.platform.velocity[1]);
        put(Var::DerPlatformTheta, evaluation.platform.velocity[2]);
        put(Var::DerPlatformVx, r.platform_acceleration[0]);
        put(Var::DerPlatformVy, r.platform_acceleration[1]);
        put(Var::DerPlatformOmega, r.platform_acceleration[2]);
        put(Var::DeflectionX, r.relative_pose[0]);
        put(Var::DeflectionY, r.relative_pose[1]);
        put(Var::DeflectionTheta, r.relative_pose[2]);
        put(Var::DeflectionCompression, -r.relative_pose[1] / h0);
        put(Var::BaseFx, r.base_load[0]);
        put(Var::BaseFy, r.base_load[1]);
        put(Var::BaseTorque, r.base_load[2]);
        put(Var::EnergyPotential, evaluation.potential_energy);
        put(Var::EnergyKinetic, evaluation.kinetic_energy);
        put(Var::EnergyDissipated, evaluation.dissipated_energy);
        put(Var::EnergyBaseWork, evaluation.base_work);
        for (leg, angles) in r.elastic.angles.iter().enumerate() {
            for hinge in 0..3 {
                values[Var::Leg1Alpha.index() + 3 * leg + hinge] = angles[hinge];
            }
        }
        self.core.outputs_current = true;
        Ok(())
    }

    /// Model Exchange: from Continuous-Time Mode (or Event Mode) into Event Mode.
    pub fn enter_event_mode(&mut self) -> Status {
        self.core.mode = Mode::EventMode;
        Status::Ok
    }

    /// Model Exchange: into Continuous-Time Mode.
    pub fn enter_continuous_time_mode(&mut self) -> Status {
        self.core.mode = Mode::ContinuousTimeMode;
        Status::Ok
    }

    /// Model Exchange: sets the independent variable.
    pub fn set_time(&mut self, time: f64) -> Status {
        if !time.is_finite() {
            return self.fail(&format!("time {time} is not finite"));
        }
        let Some(simulation) = self.core.simulation.as_mut() else {
            return self.fail("no simulation (internal error)");
        };
        simulation.set_time(time);
        self.core.last_successful_time = time;
        self.core.invalidate_outputs();
        Status::Ok
    }

    fn check_state_count(&mut self, n: usize, what: &str) -> Result<(), Status> {
        if n == CONTINUOUS_STATES {
            Ok(())
        } else {
            Err(self.fail(&format!(
                "{what} has {n} elements, but this FMU has {CONTINUOUS_STATES} continuous states \
                 (platform.x, platform.y, platform.theta, platform.vx, platform.vy, platform.omega)"
            )))
        }
    }

    /// Model Exchange: sets the continuous states (absolute platform pose and velocity).
    pub fn set_continuous_states(&mut self, states: &[f64]) -> Status {
        if let Err(status) = self.check_state_count(states.len(), "the state vector") {
            return status;
        }
        if let Some((index, value)) = states.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return self.fail(&format!(
                "continuous state {} = {value} is not finite",
                STATES[index].info().name
            ));
        }
        let Some(simulation) = self.core.simulation.as_mut() else {
            return self.fail("no simulation (internal error)");
        };
        simulation.state_mut()[..CONTINUOUS_STATES].copy_from_slice(states);
        self.core.invalidate_outputs();
        Status::Ok
    }

    /// Model Exchange: the continuous states.
    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> Status {
        if let Err(status) = self.check_state_count(out.len(), "the state vector") {
            return status;
        }
        if let Err(status) = self.ensure_state_outputs() {
            return status;
        }
        for (slot, var) in out.iter_mut().zip(STATES) {
            *slot = self.value(var);
        }
        Status::Ok
    }

    /// Model Exchange: the state derivatives (platform velocity and
    /// acceleration). A state out of the mechanism's range gives Discard.
    pub fn get_derivatives(&mut self, out: &mut [f64]) -> Status {
        if let Err(status) = self.check_state_count(out.len(), "the derivative vector") {
            return status;
        }
        if let Err(status) = self.ensure_outputs() {
            return status;
        }
        for (slot, var) in out.iter_mut().zip(crate::variables::STATE_DERIVATIVES) {
            *slot = self.value(var);
        }
        Status::Ok
    }

    /// Model Exchange: nominal magnitudes of the continuous states.
    pub fn get_nominals(&mut self, out: &mut [f64]) -> Status {
        if let Err(status) = self.check_state_count(out.len(), "the nominal vector") {
            return status;
        }
        for (slot, var) in out.iter_mut().zip(STATES) {
            *slot = var.info().nominal.unwrap_or(1.0);
        }
        Status::Ok
    }

    /// Model Exchange: there are no event indicators.
    pub fn check_event_indicator_count(&mut self, n: usize) -> Status {
        if n == 0 {
            Status::Ok
        } else {
            self.fail(&format!(
                "{n} event indicators requested, but this FMU has none (numberOfEventIndicators = 0)"
            ))
        }
    }

    /// The partial derivatives `d unknown / d known` (row-major, one row per
    /// unknown) at the current state, inputs and time, from the exact
    /// Jacobian of the model. Model Exchange only: the knowns are the
    /// continuous states and the inputs.
    pub fn partial_derivatives(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
    ) -> Result<Vec<f64>, Status> {
        if !self.model_exchange {
            return Err(self.fail(
                "directional derivatives are provided in Model Exchange only \
                 (providesDirectionalDerivative is declared on <ModelExchange>, not on <CoSimulation>)",
            ));
        }
        let mut columns = Vec::with_capacity(knowns.len());
        for &vr in knowns {
            let variable = self.lookup(vr, Access::Real)?;
            let column = match variable.id {
                id if is_state(id) => id.index() - Var::PlatformX.index(),
                id if variable.causality == Causality::Input => {
                    known::BASE_POSE + id.index() - Var::BaseX.index()
                }
                _ => {
                    return Err(self.fail(&format!(
                        "{} (value reference {vr}) is not a known of the directional derivative \
                         (knowns: the continuous states platform.* and the inputs base.*)",
                        variable.name
                    )))
                }
            };
            columns.push(column);
        }
        for &vr in unknowns {
            let variable = self.lookup(vr, Access::Real)?;
            if !matches!(variable.causality, Causality::Output | Causality::Local) {
                return Err(self.fail(&format!(
                    "{} (value reference {vr}) is not an unknown of the directional derivative \
                     (unknowns: state derivatives, outputs, local variables)",
                    variable.name
                )));
            }
        }
        self.ensure_outputs()?;
        let Some(simulation) = self.core.simulation.as_ref() else {
            return Err(self.fail("no simulation (internal error)"));
        };
        let platform = simulation.platform();
        let base = simulation.base_motion(simulation.time());
        let isolator = simulation.isolator;
        let jacobian = match isolator.respond_with_jacobian(&platform, &base) {
            Ok((_, jacobian)) => jacobian,
            // ensure_outputs evaluated the same state successfully.
            Err(error) => {
                return Err(self.fail(&format!("derivatives cannot be evaluated: {error}")))
            }
        };
        let mut matrix = Vec::with_capacity(unknowns.len() * knowns.len());
        for &vr in unknowns {
            let row = unknown_row(VARIABLES[vr as usize].id, &jacobian, &isolator, &platform);
            matrix.extend(columns.iter().map(|&k| row[k]));
        }
        Ok(matrix)
    }

    /// The integrated state, for tests and benchmarks.
    pub fn state_vector(&self) -> Option<[f64; STATE_SIZE]> {
        self.core.simulation.as_ref().map(Simulation::state)
    }
}

/// `d unknown / d z` for one unknown (see [`crate::model::known`]).
fn unknown_row(
    unknown: Var,
    jacobian: &ResponseJacobian,
    isolator: &Isolator,
    platform: &crate::model::PlatformState,
) -> [f64; KNOWNS] {
    let mut row = [0.0; KNOWNS];
    let unknown = derivative_output(unknown);
    let index = unknown.index();
    let parameters = &isolator.parameters;
    if is_state(unknown) {
        row[index - Var::PlatformX.index()] = 1.0;
        return row;
    }
    match unknown {
        Var::PlatformAx | Var::PlatformAy | Var::PlatformAlpha => {
            row = jacobian.platform_acceleration[index - Var::PlatformAx.index()]
        }
        Var::DeflectionX | Var::DeflectionY | Var::DeflectionTheta => {
            row = jacobian.relative_pose[index - Var::DeflectionX.index()]
        }
        Var::DeflectionCompression => {
            for (value, dq) in row.iter_mut().zip(&jacobian.relative_pose[1]) {
                *value = -dq / parameters.reference_height;
            }
        }
        Var::BaseFx | Var::BaseFy | Var::BaseTorque => {
            row = jacobian.base_load[index - Var::BaseFx.index()]
        }
        Var::EnergyPotential => {
            row = jacobian.elastic_energy;
            row[known::PLATFORM_POSE + 1] += parameters.mass * parameters.gravity;
            for (value, rods) in row.iter_mut().zip(&jacobian.rod_gravitational_energy) {
                *value += rods;
            }
        }
        Var::EnergyKinetic => {
            row = jacobian.rod_kinetic_energy;
            let v = &platform.velocity;
            row[known::PLATFORM_VELOCITY] += parameters.mass * v[0];
            row[known::PLATFORM_VELOCITY + 1] += parameters.mass * v[1];
            row[known::PLATFORM_VELOCITY + 2] += parameters.inertia * v[2];
        }
        id if (Var::Leg1Alpha.index()..=Var::Leg4Gamma.index()).contains(&id.index()) => {
            row = jacobian.leg_angles[index - Var::Leg1Alpha.index()]
        }
        // energy.dissipated and energy.baseWork stay 0 in Model Exchange.
        _ => {}
    }
    row
}

/// What reading a variable needs, cheapest first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Needs {
    /// Its stored value (parameters, inputs).
    Stored,
    /// The outputs computed from the state alone ([`from_state_alone`]).
    State,
    /// Every output: an evaluation of the forces.
    Evaluation,
}

/// [`Needs`] by value reference.
static NEEDS: [Needs; VARIABLE_COUNT] = {
    let mut needs = [Needs::Stored; VARIABLE_COUNT];
    let mut i = 0;
    while i < VARIABLE_COUNT {
        let variable = &VARIABLES[i];
        if matches!(
            variable.causality,
            Causality::Output | Causality::Local | Causality::Independent
        ) {
            needs[i] = if from_state_alone(variable.id) {
                Needs::State
            } else {
                Needs::Evaluation
            };
        }
        i += 1;
    }
    needs
};

/// Outputs that are read off the state without evaluating the forces: a
/// master that records only these pays no right-hand-side evaluation.
const fn from_state_alone(var: Var) -> bool {
    matches!(
        var,
        Var::Time
            | Var::PlatformX
            | Var::PlatformY
            | Var::PlatformTheta
            | Var::PlatformVx
            | Var::PlatformVy
            | Var::PlatformOmega
            | Var::EnergyKinetic
            | Var::EnergyDissipated
            | Var::EnergyBaseWork
    )
}

fn check_inputs(inputs: &BaseInputs) -> Result<(), String> {
    if inputs
        .pose
        .iter()
        .chain(&inputs.velocity)
        .all(|v| v.is_finite())
    {
        return Ok(());
    }
    for (value, name) in inputs.pose.iter().chain(&inputs.velocity).zip([
        "base.x",
        "base.y",
        "base.theta",
        "base.vx",
        "base.vy",
        "base.omega",
    ]) {
        if !value.is_finite() {
            return Err(format!("input {name} = {value} is not finite"));
        }
    }
    Ok(())
}

fn base_inputs_from(values: &[f64]) -> BaseInputs {
    let v = |var: Var| values[var.index()];
    BaseInputs {
        pose: [v(Var::BaseX), v(Var::BaseY), v(Var::BaseTheta)],
        velocity: [v(Var::BaseVx), v(Var::BaseVy), v(Var::BaseOmega)],
    }
}

/// The physical parameters from the values array.
pub fn parameters_from(values: &[f64]) -> Parameters {
    let v = |var: Var| values[var.index()];
    Parameters {
        rod1_length: v(Var::L1),
        rod2_length: v(Var::L2),
        hinge_offset: v(Var::L3),
        pair_distance: v(Var::D0),
        reference_height: v(Var::H0),
        alpha0: v(Var::Alpha0),
        beta0: v(Var::Beta0),
        hinge_stiffness: [v(Var::K1), v(Var::K2), v(Var::K3)],
        hinge_damping: [v(Var::C1), v(Var::C2), v(Var::C3)],
        generalised_damping: [v(Var::Cx), v(Var::Cy), v(Var::Ctheta)],
        mass: v(Var::Mass),
        inertia: v(Var::Inertia),
        gravity: v(Var::Gravity),
        rod1_mass: v(Var::RodMass1),
        rod2_mass: v(Var::RodMass2),
    }
}

/// Builds the simulation from the values; returns the Newton iteration count
/// when it started at equilibrium.
fn build_simulation(
    core: &Core,
    model_exchange: bool,
) -> Result<(Simulation, Option<usize>), String> {
    let values = &core.values;
    let v = |var: Var| values[var.index()];
    let isolator = Isolator::new(parameters_from(values)).map_err(|e| e.to_string())?;
    let duration = v(Var::ExcitationDuration);
    if !(duration > 0.0) {
        return Err(format!(
            "parameter excitation.duration = {duration} must be greater than zero"
        ));
    }
    let sweep = Sweep {
        amplitude: [
            v(Var::ExcitationAmplitudeX),
            v(Var::ExcitationAmplitudeY),
            v(Var::ExcitationAmplitudeTheta),
        ],
        start_frequency: v(Var::ExcitationFStart),
        end_frequency: v(Var::ExcitationFEnd),
        duration,
    };
    // 1 FromDisplacement, 2 FromInputs, 3 Automatic (by interface).
    let velocity_source = match (v(Var::BaseVelocitySource) as i64, model_exchange) {
        (2, _) | (3, true) => VelocitySource::FromInputs,
        (1, true) => {
            return Err(
                "baseVelocitySource = FromDisplacement is not available in Model Exchange: \
                 the importer sets the base displacement continuously, so there are no \
                 communication points to derive its velocity from; connect base.vx, base.vy, \
                 base.omega and use FromInputs or Automatic"
                    .to_string(),
            )
        }
        _ => VelocitySource::FromDisplacement,
    };
    let base_settings = BaseSettings {
        velocity_source,
        extrapolation_order: v(Var::InputExtrapolationOrder) as usize,
        sweep,
        interpolate: v(Var::SolverInterpolate) != 0.0,
    };
    // A validated Integer parameter (>= 1), so the conversion is exact.
    let max_steps = v(Var::SolverMaxStepsPerCommunicationStep) as u64;
    let solver = if v(Var::SolverMethod) == 2.0 {
        Solver::RungeKutta4(Rk4::new(v(Var::SolverFixedStep)).with_max_steps_per_call(max_steps))
    } else {
        let relative_tolerance = core
            .master_tolerance
            .unwrap_or(v(Var::SolverRelativeTolerance));
        let absolute = v(Var::SolverAbsoluteTolerance);
        // Energies are weighed like a position error times the payload weight.
        let energy_tolerance =
            absolute * (isolator.parameters.mass * isolator.parameters.gravity).max(1.0);
        let mut atol = [absolute; STATE_SIZE];
        atol[6] = energy_tolerance;
        atol[7] = energy_tolerance;
        let max_step = v(Var::SolverMaxStep);
        if v(Var::SolverMethod) == 3.0 {
            Solver::DormandPrince853(
                DormandPrince853::new(relative_tolerance, atol, max_step)
                    .with_max_steps_per_call(max_steps),
            )
        } else {
            Solver::DormandPrince45(
                DormandPrince45::new(relative_tolerance, atol, max_step)
                    .with_max_steps_per_call(max_steps),
            )
        }
    };
    let start = if v(Var::StartAtEquilibrium) != 0.0 {
        StartCondition::Equilibrium
    } else {
        StartCondition::Relative {
            pose: [v(Var::Q0X), v(Var::Q0Y), v(Var::Q0Theta)],
            velocity: [v(Var::Q0Vx), v(Var::Q0Vy), v(Var::Q0Omega)],
        }
    };
    let inputs = base_inputs_from(values);
    check_inputs(&inputs)?;
    let mass = isolator.parameters.mass;
    let (simulation, equilibrium) = Simulation::start(
        isolator,
        base_settings,
        solver,
        core.start_time,
        inputs,
        &core.derivatives,
        start,
    )
    .map_err(|e| match e {
        crate::simulation::StartError::Equilibrium(error) => {
            format!("parameter m = {mass}: {error}")
        }
        other => other.to_string(),
    })?;
    let mut simulation = simulation;
    if model_exchange {
        simulation.set_continuous_inputs(inputs);
    }
    let iterations = equilibrium.map(|e| e.iterations);
    Ok((simulation, iterations))
}
