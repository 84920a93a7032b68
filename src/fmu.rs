//! The isolator's [`Instance`] as an [`FmiInstance`]: every method delegates
//! to the instance's own method of the same name, so the generic C layers
//! behave exactly as when they called `Instance` directly.

use crate::fmi::{Access, DiscardPolicy, FmiInstance, LogSink, ModeSet, Status, StepResult};
use crate::instance::{Instance, SavedState, CONTINUOUS_STATES};
use crate::logging::{LogCategory, MODEL_IDENTIFIER};

impl FmiInstance for Instance {
    type SavedState = SavedState;
    const MODEL_IDENTIFIER: &'static str = MODEL_IDENTIFIER;
    const PROVIDES_MODEL_EXCHANGE: bool = true;
    const CONTINUOUS_STATES: usize = CONTINUOUS_STATES;

    fn instantiation_token() -> &'static str {
        crate::variables::instantiation_token()
    }
    fn new(
        name: &str,
        sink: Option<Box<dyn LogSink>>,
        logging_on: bool,
        always_log_problems: bool,
    ) -> Self {
        Instance::new(name, sink, logging_on, always_log_problems)
    }
    fn for_model_exchange(self) -> Self {
        Instance::for_model_exchange(self)
    }
    fn is_model_exchange(&self) -> bool {
        Instance::is_model_exchange(self)
    }
    fn enter(&mut self, function: &'static str) {
        Instance::enter(self, function)
    }
    fn log(&self, status: Status, category: LogCategory, message: &str) {
        Instance::log(self, status, category, message)
    }
    fn fail(&mut self, message: &str) -> Status {
        Instance::fail(self, message)
    }
    fn check_mode(&mut self, allowed: ModeSet) -> Result<(), Status> {
        Instance::check_mode(self, allowed)
    }
    fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        Instance::set_debug_logging(self, on, categories)
    }
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Status {
        Instance::setup_experiment(self, tolerance, start_time, stop_time)
    }
    fn enter_initialization_mode(&mut self) -> Status {
        Instance::enter_initialization_mode(self)
    }
    fn exit_initialization_mode(&mut self) -> Status {
        Instance::exit_initialization_mode(self)
    }
    fn terminate(&mut self) -> Status {
        Instance::terminate(self)
    }
    fn reset(&mut self) -> Status {
        Instance::reset(self)
    }
    fn get<T>(
        &mut self,
        vrs: &[u32],
        access: Access,
        out: &mut [T],
        convert: impl Fn(f64) -> T,
    ) -> Status {
        Instance::get(self, vrs, access, out, convert)
    }
    fn set(&mut self, vrs: &[u32], access: Access, values: &[f64]) -> Status {
        Instance::set(self, vrs, access, values)
    }
    fn set_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Status {
        Instance::set_input_derivatives(self, vrs, orders, values)
    }
    fn get_output_derivatives(&mut self, vrs: &[u32], orders: &[i32], out: &mut [f64]) -> Status {
        Instance::get_output_derivatives(self, vrs, orders, out)
    }
    // The FMI layers tried `quick_step` already.
    fn do_step(&mut self, current_time: f64, step: f64, policy: DiscardPolicy) -> StepResult {
        Instance::do_step_in_general(self, current_time, step, policy)
    }
    // Inlined into the FMI layers' doStep: the common step is a few dozen instructions.
    #[inline(always)]
    fn quick_step(&mut self, current_time: f64, step: f64) -> Option<f64> {
        Instance::quick_step(self, current_time, step)
    }
    fn last_successful_time(&self) -> f64 {
        Instance::last_successful_time(self)
    }
    fn wants_termination(&self) -> bool {
        Instance::wants_termination(self)
    }
    fn save_state(&self) -> Box<SavedState> {
        Instance::save_state(self)
    }
    fn state_mismatch(&self, state: &SavedState) -> Option<String> {
        Instance::state_mismatch(self, state)
    }
    fn restore_state(&mut self, state: &SavedState) {
        Instance::restore_state(self, state)
    }
    fn serialize_state(state: &SavedState) -> Result<Vec<u8>, String> {
        Instance::serialize_state(state)
    }
    fn deserialize_state(bytes: &[u8]) -> Result<Box<SavedState>, String> {
        Instance::deserialize_state(bytes)
    }
    fn enter_event_mode(&mut self) -> Status {
        Instance::enter_event_mode(self)
    }
    fn enter_continuous_time_mode(&mut self) -> Status {
        Instance::enter_continuous_time_mode(self)
    }
    fn set_time(&mut self, time: f64) -> Status {
        Instance::set_time(self, time)
    }
    fn set_continuous_states(&mut self, states: &[f64]) -> Status {
        Instance::set_continuous_states(self, states)
    }
    fn get_continuous_states(&mut self, out: &mut [f64]) -> Status {
        Instance::get_continuous_states(self, out)
    }
    fn get_derivatives(&mut self, out: &mut [f64]) -> Status {
        Instance::get_derivatives(self, out)
    }
    fn get_nominals(&mut self, out: &mut [f64]) -> Status {
        Instance::get_nominals(self, out)
    }
    fn check_event_indicator_count(&mut self, n: usize) -> Status {
        Instance::check_event_indicator_count(self, n)
    }
    fn partial_derivatives(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
    ) -> Result<Vec<f64>, Status> {
        Instance::partial_derivatives(self, unknowns, knowns)
    }
}
