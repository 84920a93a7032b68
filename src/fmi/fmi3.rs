//! The FMI 3.0 Model Exchange and Co-Simulation C API, generic over the
//! instance type: a thin translation onto [`FmiInstance`]. The symbols are
//! exported by [`export_fmi3!`](crate::export_fmi3) in each cdylib crate.
//!
//! Every export runs inside [`with_component`] (pointer check, mode check,
//! panic guard) and checks each array pointer before use. The allowed modes
//! per function are the FMI 3.0 state machine for a Co-Simulation FMU without
//! Event Mode (`notes/fmi-reference.md` B.1). All 75 functions of
//! `fmi3Functions.h` are exported; those for interface types or capabilities
//! this FMU does not have log the reason and return `fmi3Error`.
//!
//! Mode mapping: FMI 3.0 has no "step failed" state. A discarded step is
//! rolled back ([`DiscardPolicy::RollBack`]), so the instance stays in Step
//! Mode. [`Mode::Error`] is FMI 3.0's Terminated-after-error ("If any
//! function called in super state FMUStateSettable returns fmi3Error, the FMU
//! enters state Terminated"): getters (for debugging), Reset, FreeInstance,
//! SetDebugLogging and the FMU-state functions remain allowed.

#![allow(non_snake_case)]

use super::ffi::{
    self, bad_pointer, slice, slice_mut, string, with_component, writable, Api, Component,
};
use super::{Access, DiscardPolicy, FmiInstance, LogSink, Mode, ModeSet, Status};
use std::ffi::{c_char, c_int, c_void};

pub type Fmi3Status = c_int;
pub type Fmi3Boolean = bool;
pub type Fmi3Instance = *mut c_void;
pub type Fmi3InstanceEnvironment = *mut c_void;
pub type Fmi3FmuState = *mut c_void;
pub type Fmi3ValueReference = u32;
pub type Fmi3Float64 = f64;
pub type Fmi3Int32 = i32;
pub type Fmi3Int64 = i64;
pub type Fmi3Byte = u8;
pub type Fmi3String = *const c_char;
/// `fmi3Binary`: `const fmi3Byte*`.
pub type Fmi3Binary = *const Fmi3Byte;
/// `fmi3Clock`: `bool`.
pub type Fmi3Clock = bool;
/// `fmi3DependencyKind` and `fmi3IntervalQualifier` are C enums (int-sized).
pub type Fmi3Enum = c_int;

/// `fmi3LogMessageCallback`: not variadic, the message is plain text.
pub type Fmi3LogMessageCallback = unsafe extern "C" fn(
    instance_environment: Fmi3InstanceEnvironment,
    status: Fmi3Status,
    category: Fmi3String,
    message: Fmi3String,
);

/// `fmi3IntermediateUpdateCallback` (accepted, never called: this FMU has
/// no intermediate-update variables and never returns early).
pub type Fmi3IntermediateUpdateCallback = unsafe extern "C" fn(
    instance_environment: Fmi3InstanceEnvironment,
    intermediate_update_time: Fmi3Float64,
    intermediate_variable_set_requested: Fmi3Boolean,
    intermediate_variable_get_allowed: Fmi3Boolean,
    intermediate_step_finished: Fmi3Boolean,
    can_return_early: Fmi3Boolean,
    early_return_requested: *mut Fmi3Boolean,
    early_return_time: *mut Fmi3Float64,
);

/// `fmi3ClockUpdateCallback` (Scheduled Execution, unsupported).
pub type Fmi3ClockUpdateCallback =
    unsafe extern "C" fn(instance_environment: Fmi3InstanceEnvironment);
/// `fmi3LockPreemptionCallback` / `fmi3UnlockPreemptionCallback`.
pub type Fmi3PreemptionCallback = unsafe extern "C" fn();

/// The importer's logger and environment, kept for the instance's lifetime.
struct Fmi3Sink {
    logger: Fmi3LogMessageCallback,
    environment: Fmi3InstanceEnvironment,
}

impl LogSink for Fmi3Sink {
    fn log(&self, status: Status, category: &str, message: &str) {
        let category = ffi::c_string(category);
        // FMI 3.0 reads `#<vr>#` in messages as a variable reference; a literal '#' is "##".
        let message = ffi::c_string(&message.replace('#', "##"));
        // SAFETY: the importer promised a valid callback for the instance's lifetime; both strings are NUL-terminated.
        unsafe {
            (self.logger)(
                self.environment,
                to_c(status),
                category.as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

fn to_c(status: Status) -> Fmi3Status {
    match status {
        Status::Ok => 0,
        Status::Warning => 1,
        Status::Discard => 2,
        Status::Error => 3,
        Status::Fatal => 4,
    }
}

use Mode::{
    ContinuousTimeMode as Cont, Error as Err_, EventMode as Evt, InitializationMode as Init,
    Instantiated as Inst, StepFailed as Fail, StepMode as Step, Terminated as Term,
};

// `StepFailed` never arises through this API (discarded steps roll back); it
// could only come from an FMI 2.0 state deserialized here, and is then
// treated like Terminated: readable, resettable, not steppable.

/// Reset, SetDebugLogging and the FMU-state functions.
const ANY: ModeSet = ModeSet::ANY;
/// fmi3Get*: start values in Instantiated, debugging values after an error.
const GETTERS: ModeSet = ModeSet::of(&[Inst, Init, Step, Fail, Term, Err_, Evt, Cont]);
/// fmi3Set*: the instance enforces the per-variable rules.
const SETTERS: ModeSet = ModeSet::of(&[Inst, Init, Step, Evt, Cont]);
const OUTPUT_DERIVATIVES: ModeSet = ModeSet::of(&[Step, Fail, Term, Err_]);
const STEP: ModeSet = ModeSet::of(&[Step]);

/// Runs `body` on the instance behind `c` if `allowed` contains its mode.
///
/// # Safety
/// `c` must be null or a pointer returned by `fmi3InstantiateCoSimulation`
/// (see [`ffi::component`]).
unsafe fn call<I: FmiInstance>(
    c: Fmi3Instance,
    function: &'static str,
    allowed: ModeSet,
    body: impl FnOnce(&mut Component<I>) -> Status,
) -> Fmi3Status {
    // SAFETY: forwarded contract.
    to_c(unsafe { with_component(c, Api::Fmi3, function, allowed, body) })
}

/// All variables are scalars, so `nValues` must equal `nValueReferences`.
fn check_counts<I: FmiInstance>(
    instance: &mut I,
    n_value_references: usize,
    n_values: usize,
) -> Result<(), Status> {
    if n_values == n_value_references {
        Ok(())
    } else {
        Err(instance.fail(&format!(
            "nValues = {n_values} but nValueReferences = {n_value_references}: all variables of this FMU are scalars, so they must be equal"
        )))
    }
}

pub extern "C" fn fmi3GetVersion() -> *const c_char {
    ffi::guard(c"3.0".as_ptr(), || c"3.0".as_ptr())
}

/// Logs a failure during instantiation through the importer's callback, if
/// logging is on (FMI 3.0: with `loggingOn = false` the callback must not be called).
fn report_instantiation_error(
    logger: Option<Fmi3LogMessageCallback>,
    environment: Fmi3InstanceEnvironment,
    logging_on: bool,
    function: &str,
    message: &str,
) {
    if let (Some(logger), true) = (logger, logging_on) {
        Fmi3Sink {
            logger,
            environment,
        }
        .log(
            Status::Error,
            crate::logging::LogCategory::StatusError.name(),
            &format!("{function}: {message}"),
        );
    }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3InstantiateCoSimulation<I: FmiInstance>(
    instance_name: Fmi3String,
    instantiation_token: Fmi3String,
    _resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    event_mode_used: Fmi3Boolean,
    _early_return_allowed: Fmi3Boolean,
    _required_intermediate_variables: *const Fmi3ValueReference,
    n_required_intermediate_variables: usize,
    instance_environment: Fmi3InstanceEnvironment,
    log_message: Option<Fmi3LogMessageCallback>,
    _intermediate_update: Option<Fmi3IntermediateUpdateCallback>,
) -> Fmi3Instance {
    let report = |message: &str| {
        report_instantiation_error(
            log_message,
            instance_environment,
            logging_on,
            "fmi3InstantiateCoSimulation",
            message,
        )
    };
    ffi::guard_reporting(std::ptr::null_mut(), report, || {
        // SAFETY: a NUL-terminated string or null, per the standard.
        let Some(name) = (unsafe { string(instance_name) }).map(|s| s.into_owned()) else {
            report("instanceName is null");
            return std::ptr::null_mut();
        };
        // SAFETY: a NUL-terminated string or null, per the standard.
        let token = unsafe { string(instantiation_token) };
        let expected = I::instantiation_token();
        if token.as_deref() != Some(expected) {
            report(&format!(
                "instantiationToken {} does not match this binary's {expected}: the modelDescription.xml and the binary are from different builds",
                token.as_deref().unwrap_or("(null)")
            ));
            return std::ptr::null_mut();
        }
        if event_mode_used {
            report(&format!(
                "eventModeUsed = true, but {} has no Event Mode (hasEventMode = false); instantiate with eventModeUsed = false",
                I::MODEL_IDENTIFIER
            ));
            return std::ptr::null_mut();
        }
        // `requiredIntermediateVariables` is not read: with n = 0 it may be dangling.
        if n_required_intermediate_variables > 0 {
            report(&format!(
                "{n_required_intermediate_variables} requiredIntermediateVariables requested, but this FMU has no variables with intermediateUpdate = true"
            ));
            return std::ptr::null_mut();
        }
        let sink = log_message.map(|logger| {
            Box::new(Fmi3Sink {
                logger,
                environment: instance_environment,
            }) as Box<dyn LogSink>
        });
        // always_log_problems = false: with loggingOn = false FMI 3.0 forbids calling logMessage.
        let instance = I::new(&name, sink, logging_on, false);
        Component::<I>::into_handle(Api::Fmi3, instance)
    })
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3InstantiateModelExchange<I: FmiInstance>(
    instance_name: Fmi3String,
    instantiation_token: Fmi3String,
    _resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    instance_environment: Fmi3InstanceEnvironment,
    log_message: Option<Fmi3LogMessageCallback>,
) -> Fmi3Instance {
    let report = |message: &str| {
        report_instantiation_error(
            log_message,
            instance_environment,
            logging_on,
            "fmi3InstantiateModelExchange",
            message,
        )
    };
    ffi::guard_reporting(std::ptr::null_mut(), report, || {
        // SAFETY: a NUL-terminated string or null, per the standard.
        let Some(name) = (unsafe { string(instance_name) }).map(|s| s.into_owned()) else {
            report("instanceName is null");
            return std::ptr::null_mut();
        };
        // SAFETY: a NUL-terminated string or null, per the standard.
        let token = unsafe { string(instantiation_token) };
        let expected = I::instantiation_token();
        if token.as_deref() != Some(expected) {
            report(&format!(
                "instantiationToken {} does not match this binary's {expected}: the modelDescription.xml and the binary are from different builds",
                token.as_deref().unwrap_or("(null)")
            ));
            return std::ptr::null_mut();
        }
        if !I::PROVIDES_MODEL_EXCHANGE {
            report(&format!(
                "{} supports Co-Simulation only (no <ModelExchange> element)",
                I::MODEL_IDENTIFIER
            ));
            return std::ptr::null_mut();
        }
        let sink = log_message.map(|logger| {
            Box::new(Fmi3Sink {
                logger,
                environment: instance_environment,
            }) as Box<dyn LogSink>
        });
        // always_log_problems = false: with loggingOn = false FMI 3.0 forbids calling logMessage.
        let instance = I::new(&name, sink, logging_on, false).for_model_exchange();
        Component::<I>::into_handle(Api::Fmi3, instance)
    })
}

/// Scheduled Execution is not supported: logs (if logging is on) and returns NULL.
///
/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution<I: FmiInstance>(
    _instance_name: Fmi3String,
    _instantiation_token: Fmi3String,
    _resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    instance_environment: Fmi3InstanceEnvironment,
    log_message: Option<Fmi3LogMessageCallback>,
    _clock_update: Option<Fmi3ClockUpdateCallback>,
    _lock_preemption: Option<Fmi3PreemptionCallback>,
    _unlock_preemption: Option<Fmi3PreemptionCallback>,
) -> Fmi3Instance {
    ffi::guard(std::ptr::null_mut(), || {
        report_instantiation_error(
            log_message,
            instance_environment,
            logging_on,
            "fmi3InstantiateScheduledExecution",
            &format!(
                "{} supports Co-Simulation only (no <ScheduledExecution> element)",
                I::MODEL_IDENTIFIER
            ),
        );
        std::ptr::null_mut()
    })
}

/// # Safety
/// `instance` null or from `fmi3InstantiateCoSimulation`.
pub unsafe extern "C" fn fmi3FreeInstance<I: FmiInstance>(instance: Fmi3Instance) {
    // SAFETY: forwarded contract; a foreign or null pointer is ignored.
    ffi::guard((), || unsafe {
        ffi::free_component::<I>(instance, Api::Fmi3)
    });
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3SetDebugLogging<I: FmiInstance>(
    c: Fmi3Instance,
    logging_on: Fmi3Boolean,
    n_categories: usize,
    categories: *const Fmi3String,
) -> Fmi3Status {
    let body = |component: &mut Component<I>| {
        let instance = &mut component.instance;
        // SAFETY: `n_categories` pointers per the standard (NULL allowed when 0); null is checked.
        let Some(pointers) = (unsafe { slice(categories, n_categories) }) else {
            return bad_pointer(instance, "categories");
        };
        let mut names = Vec::with_capacity(pointers.len());
        for &pointer in pointers {
            // SAFETY: NUL-terminated strings per the standard; null is checked.
            match unsafe { string(pointer) } {
                Some(name) => names.push(name.into_owned()),
                None => return bad_pointer(instance, "a category name"),
            }
        }
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        instance.set_debug_logging(logging_on, &names)
    };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 3.0 contract and are checked before use.
    unsafe { call::<I>(c, "fmi3SetDebugLogging", ANY, body) }
}

/// # Safety
/// `c` null or from `fmi3InstantiateCoSimulation`.
pub unsafe extern "C" fn fmi3EnterInitializationMode<I: FmiInstance>(
    c: Fmi3Instance,
    tolerance_defined: Fmi3Boolean,
    tolerance: Fmi3Float64,
    start_time: Fmi3Float64,
    stop_time_defined: Fmi3Boolean,
    stop_time: Fmi3Float64,
) -> Fmi3Status {
    let body = |component: &mut Component<I>| {
        let instance = &mut component.instance;
        let status = instance.setup_experiment(
            tolerance_defined.then_some(tolerance),
            start_time,
            stop_time_defined.then_some(stop_time),
        );
        if status != Status::Ok {
            return status;
        }
        instance.enter_initialization_mode()
    };
    // SAFETY: `c` is checked by `call`.
    unsafe { call::<I>(c, "fmi3EnterInitializationMode", ModeSet::of(&[Inst]), body) }
}

/// # Safety
/// `c` null or from `fmi3InstantiateCoSimulation`.
pub unsafe extern "C" fn fmi3ExitInitializationMode<I: FmiInstance>(c: Fmi3Instance) -> Fmi3Status {
    // SAFETY: checked by `call`.
    unsafe {
        call::<I>(
            c,
            "fmi3ExitInitializationMode",
            ModeSet::of(&[Init]),
            |component| component.instance.exit_initialization_mode(),
        )
    }
}

/// Only meaningful with Event Mode, which this FMU does not have.
///
/// # Safety
/// `c` null or from `fmi3InstantiateCoSimulation`.
pub unsafe extern "C" fn fmi3EnterStepMode<I: FmiInstance>(c: Fmi3Instance) -> Fmi3Status {
    // SAFETY: checked by `call`.
    unsafe {
        call::<I>(c, "fmi3EnterStepMode", ANY, |component| {
            component.instance.fail(
                "only used with Event Mode, which this FMU does not have (hasEventMode = false): \
                 fmi3ExitInitializationMode already enters Step Mode",
            )
        })
    }
}

/// # Safety
/// `c` null or from `fmi3InstantiateCoSimulation`.
pub unsafe extern "C" fn fmi3Terminate<I: FmiInstance>(c: Fmi3Instance) -> Fmi3Status {
    // SAFETY: checked by `call`.
    unsafe {
        call::<I>(
            c,
            "fmi3Terminate",
            ModeSet::of(&[Step, Evt, Cont]),
            |component| component.instance.terminate(),
        )
    }
}

/// # Safety
/// `c` null or from `fmi3InstantiateCoSimulation`.
pub unsafe extern "C" fn fmi3Reset<I: FmiInstance>(c: Fmi3Instance) -> Fmi3Status {
    // SAFETY: checked by `call`.
    unsafe { call::<I>(c, "fmi3Reset", ANY, |component| component.instance.reset()) }
}

/// Shared body of the typed getters.
///
/// # Safety
/// `vr` points to `nvr` and `value` to `n_values` elements, or they are null (checked).
#[allow(clippy::too_many_arguments)]
unsafe fn get_values<I: FmiInstance, T: Copy>(
    c: Fmi3Instance,
    function: &'static str,
    access: Access,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    value: *mut T,
    n_values: usize,
    convert: impl Fn(f64) -> T,
) -> Fmi3Status {
    let body = |component: &mut Component<I>| {
        let instance = &mut component.instance;
        if let Err(status) = check_counts(instance, nvr, n_values) {
            return status;
        }
        // SAFETY: `nvr` and `n_values` elements per the standard; null/misalignment checked.
        let (Some(vrs), Some(out)) = (unsafe { slice(vr, nvr) }, unsafe {
            slice_mut(value, n_values)
        }) else {
            return bad_pointer(instance, "valueReferences or values");
        };
        instance.get(vrs, access, out, convert)
    };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 3.0 contract and are checked before use.
    unsafe { call::<I>(c, function, GETTERS, body) }
}

/// Shared body of the typed setters.
///
/// # Safety
/// `vr` points to `nvr` and `value` to `n_values` elements, or they are null (checked).
#[allow(clippy::too_many_arguments)]
unsafe fn set_values<I: FmiInstance, T: Copy>(
    c: Fmi3Instance,
    function: &'static str,
    access: Access,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    value: *const T,
    n_values: usize,
    convert: impl Fn(T) -> f64,
) -> Fmi3Status {
    let body = |component: &mut Component<I>| {
        let instance = &mut component.instance;
        if let Err(status) = check_counts(instance, nvr, n_values) {
            return status;
        }
        // SAFETY: `nvr` and `n_values` elements per the standard; null/misalignment checked.
        let (Some(vrs), Some(values)) =
            (unsafe { slice(vr, nvr) }, unsafe { slice(value, n_values) })
        else {
            return bad_pointer(instance, "valueReferences or values");
        };
        let values: Vec<f64> = values.iter().map(|&v| convert(v)).collect();
        instance.set(vrs, access, &values)
    };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 3.0 contract and are checked before use.
    unsafe { call::<I>(c, function, SETTERS, body) }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3GetFloat64<I: FmiInstance>(
    c: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: usize,
    values: *mut Fmi3Float64,
    n_values: usize,
) -> Fmi3Status {
    // SAFETY: forwarded.
    unsafe {
        get_values::<I, _>(
            c,
            "fmi3GetFloat64",
            Access::Real,
            value_references,
            n_value_references,
            values,
            n_values,
            |v| v,
        )
    }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3SetFloat64<I: FmiInstance>(
    c: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: usize,
    values: *const Fmi3Float64,
    n_values: usize,
) -> Fmi3Status {
    // SAFETY: forwarded.
    unsafe {
        set_values::<I, _>(
            c,
            "fmi3SetFloat64",
            Access::Real,
            value_references,
            n_value_references,
            values,
            n_values,
            |v| v,
        )
    }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3GetInt32<I: FmiInstance>(
    c: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: usize,
    values: *mut Fmi3Int32,
    n_values: usize,
) -> Fmi3Status {
    // SAFETY: forwarded.
    unsafe {
        get_values::<I, _>(
            c,
            "fmi3GetInt32",
            Access::Int32,
            value_references,
            n_value_references,
            values,
            n_values,
            |v| v as Fmi3Int32,
        )
    }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3SetInt32<I: FmiInstance>(
    c: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: usize,
    values: *const Fmi3Int32,
    n_values: usize,
) -> Fmi3Status {
    // SAFETY: forwarded.
    unsafe {
        set_values::<I, _>(
            c,
            "fmi3SetInt32",
            Access::Int32,
            value_references,
            n_value_references,
            values,
            n_values,
            f64::from,
        )
    }
}

/// Enumerations are read with fmi3GetInt64 in FMI 3.0.
///
/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3GetInt64<I: FmiInstance>(
    c: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: usize,
    values: *mut Fmi3Int64,
    n_values: usize,
) -> Fmi3Status {
    // SAFETY: forwarded.
    unsafe {
        get_values::<I, _>(
            c,
            "fmi3GetInt64",
            Access::Int64,
            value_references,
            n_value_references,
            values,
            n_values,
            |v| v as Fmi3Int64,
        )
    }
}

/// Enumerations are written with fmi3SetInt64 in FMI 3.0.
///
/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3SetInt64<I: FmiInstance>(
    c: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: usize,
    values: *const Fmi3Int64,
    n_values: usize,
) -> Fmi3Status {
    // Enumeration values are small, so the conversion is exact; an i64 beyond
    // 2^53 rounds and is then refused by the instance as no item's value.
    // SAFETY: forwarded.
    unsafe {
        set_values::<I, _>(
            c,
            "fmi3SetInt64",
            Access::Int64,
            value_references,
            n_value_references,
            values,
            n_values,
            |v| v as f64,
        )
    }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3GetBoolean<I: FmiInstance>(
    c: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: usize,
    values: *mut Fmi3Boolean,
    n_values: usize,
) -> Fmi3Status {
    // Written as bytes 0/1 (the representation of C `bool`), so that no
    // `&mut [bool]` is ever formed over the caller's possibly uninitialized array.
    // SAFETY: forwarded; `bool` and `u8` have the same size and alignment.
    unsafe {
        get_values::<I, _>(
            c,
            "fmi3GetBoolean",
            Access::Boolean,
            value_references,
            n_value_references,
            values.cast::<u8>(),
            n_values,
            |v| u8::from(v != 0.0),
        )
    }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3SetBoolean<I: FmiInstance>(
    c: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: usize,
    values: *const Fmi3Boolean,
    n_values: usize,
) -> Fmi3Status {
    // Read as bytes, any non-zero byte is true: a byte other than 0/1 from C is then no undefined behaviour.
    // SAFETY: forwarded; `bool` and `u8` have the same size and alignment.
    unsafe {
        set_values::<I, _>(
            c,
            "fmi3SetBoolean",
            Access::Boolean,
            value_references,
            n_value_references,
            values.cast::<u8>(),
            n_values,
            |v| if v != 0 { 1.0 } else { 0.0 },
        )
    }
}

/// There are no variables of `type_name`: any value reference is an error,
/// an empty call is fine.
///
/// # Safety
/// `vr` points to `nvr` elements or is null (checked).
unsafe fn no_variables_of_type<I: FmiInstance>(
    instance: &mut I,
    type_name: &str,
    vr: *const Fmi3ValueReference,
    nvr: usize,
) -> Status {
    // SAFETY: `nvr` elements per the standard; null checked.
    match unsafe { slice(vr, nvr) } {
        Some([]) => Status::Ok,
        Some(vrs) => instance.fail(&format!(
            "value reference {} is not a {type_name} variable (this FMU has none)",
            vrs[0]
        )),
        None => bad_pointer(instance, "valueReferences"),
    }
}

/// Getters and setters for value types this FMU has no variables of.
macro_rules! unused_type_accessors {
    ($($name:ident, $type_name:literal, $modes:expr, ($($arg:ident: $ty:ty),*);)*) => {$(
        #[doc = concat!("There are no ", $type_name, " variables: Ok for an empty call, else Error.")]
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
                pub unsafe extern "C" fn $name<I: FmiInstance>(
            c: Fmi3Instance,
            value_references: *const Fmi3ValueReference,
            n_value_references: usize,
            $(_: $ty),*
        ) -> Fmi3Status {
            let body = |component: &mut Component<I>| {
                // SAFETY: `n_value_references` elements per the standard; null checked.
                unsafe {
                    no_variables_of_type(
                        &mut component.instance,
                        $type_name,
                        value_references,
                        n_value_references,
                    )
                }
            };
            // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 3.0 contract and are checked before use.
            unsafe { call::<I>(c, stringify!($name), $modes, body) }
        }
    )*};
}

unused_type_accessors! {
    fmi3GetFloat32, "Float32", GETTERS, (values: *mut f32, n_values: usize);
    fmi3GetInt8, "Int8", GETTERS, (values: *mut i8, n_values: usize);
    fmi3GetUInt8, "UInt8", GETTERS, (values: *mut u8, n_values: usize);
    fmi3GetInt16, "Int16", GETTERS, (values: *mut i16, n_values: usize);
    fmi3GetUInt16, "UInt16", GETTERS, (values: *mut u16, n_values: usize);
    fmi3GetUInt32, "UInt32", GETTERS, (values: *mut u32, n_values: usize);
    fmi3GetUInt64, "UInt64", GETTERS, (values: *mut u64, n_values: usize);
    fmi3GetString, "String", GETTERS, (values: *mut Fmi3String, n_values: usize);
    fmi3GetBinary, "Binary", GETTERS, (value_sizes: *mut usize, values: *mut Fmi3Binary, n_values: usize);
    fmi3GetClock, "Clock", GETTERS, (values: *mut Fmi3Clock);
    fmi3SetFloat32, "Float32", SETTERS, (values: *const f32, n_values: usize);
    fmi3SetInt8, "Int8", SETTERS, (values: *const i8, n_values: usize);
    fmi3SetUInt8, "UInt8", SETTERS, (values: *const u8, n_values: usize);
    fmi3SetInt16, "Int16", SETTERS, (values: *const i16, n_values: usize);
    fmi3SetUInt16, "UInt16", SETTERS, (values: *const u16, n_values: usize);
    fmi3SetUInt32, "UInt32", SETTERS, (values: *const u32, n_values: usize);
    fmi3SetUInt64, "UInt64", SETTERS, (values: *const u64, n_values: usize);
    fmi3SetString, "String", SETTERS, (values: *const Fmi3String, n_values: usize);
    fmi3SetBinary, "Binary", SETTERS, (value_sizes: *const usize, values: *const Fmi3Binary, n_values: usize);
    fmi3SetClock, "Clock", SETTERS, (values: *const Fmi3Clock);
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3GetOutputDerivatives<I: FmiInstance>(
    c: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: usize,
    orders: *const Fmi3Int32,
    values: *mut Fmi3Float64,
    n_values: usize,
) -> Fmi3Status {
    let body = |component: &mut Component<I>| {
        let instance = &mut component.instance;
        if let Err(status) = check_counts(instance, n_value_references, n_values) {
            return status;
        }
        // SAFETY: `n_value_references` elements each per the standard; null checked.
        let (Some(vrs), Some(orders), Some(out)) = (
            unsafe { slice(value_references, n_value_references) },
            unsafe { slice(orders, n_value_references) },
            unsafe { slice_mut(values, n_values) },
        ) else {
            return bad_pointer(instance, "valueReferences, orders or values");
        };
        instance.get_output_derivatives(vrs, orders, out)
    };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 3.0 contract and are checked before use.
    unsafe { call::<I>(c, "fmi3GetOutputDerivatives", OUTPUT_DERIVATIVES, body) }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3DoStep<I: FmiInstance>(
    c: Fmi3Instance,
    current_communication_point: Fmi3Float64,
    communication_step_size: Fmi3Float64,
    _no_set_fmu_state_prior_to_current_point: Fmi3Boolean,
    event_handling_needed: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    early_return: *mut Fmi3Boolean,
    last_successful_time: *mut Fmi3Float64,
) -> Fmi3Status {
    let outputs_writable = writable(event_handling_needed)
        && writable(terminate_simulation)
        && writable(early_return)
        && writable(last_successful_time);
    // No Event Mode, no early return. On Discard the step was rolled back to
    // the communication point, so the master may simply retry; the last
    // successful time is then the good part of the step (informative).
    let write_outputs = move |last_successful: f64| {
        if outputs_writable {
            // SAFETY: all four checked non-null and aligned; written with `write`,
            // so the caller's possibly uninitialized values are never read.
            unsafe {
                event_handling_needed.write(false);
                terminate_simulation.write(false);
                early_return.write(false);
                last_successful_time.write(last_successful);
            }
        }
    };
    // `move`: the closures take the arguments in registers, not from the stack.
    let body = move |component: &mut Component<I>| {
        if !outputs_writable {
            return bad_pointer(
                &mut component.instance,
                "eventHandlingNeeded, terminateSimulation, earlyReturn or lastSuccessfulTime",
            );
        }
        let result = component.instance.do_step(
            current_communication_point,
            communication_step_size,
            DiscardPolicy::RollBack,
        );
        write_outputs(result.last_successful_time);
        result.status
    };
    let quick = move |component: &mut Component<I>| {
        if !outputs_writable {
            return None;
        }
        let end = component
            .instance
            .quick_step(current_communication_point, communication_step_size)?;
        write_outputs(end);
        Some(Status::Ok)
    };
    // SAFETY: `c` is checked by `with_component_quick`; the other pointers follow the FMI 3.0
    // contract and are checked before use.
    to_c(unsafe { ffi::with_component_quick(c, Api::Fmi3, "fmi3DoStep", STEP, quick, body) })
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3GetFMUState<I: FmiInstance>(
    c: Fmi3Instance,
    state: *mut Fmi3FmuState,
) -> Fmi3Status {
    // SAFETY: the standard makes `state` a readable and writable handle pointer (checked for null).
    let body = |component: &mut Component<I>| unsafe { component.get_fmu_state(state) };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 3.0 contract and are checked before use.
    unsafe { call::<I>(c, "fmi3GetFMUState", ANY, body) }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3SetFMUState<I: FmiInstance>(
    c: Fmi3Instance,
    state: Fmi3FmuState,
) -> Fmi3Status {
    let body = |component: &mut Component<I>| component.set_fmu_state(state);
    // SAFETY: `c` is checked by `call`; the state pointer is only used if this component handed it out.
    unsafe { call::<I>(c, "fmi3SetFMUState", ANY, body) }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3FreeFMUState<I: FmiInstance>(
    c: Fmi3Instance,
    state: *mut Fmi3FmuState,
) -> Fmi3Status {
    // SAFETY: the standard makes `state` a readable and writable handle pointer (checked for null).
    let body = |component: &mut Component<I>| unsafe { component.free_fmu_state(state) };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 3.0 contract and are checked before use.
    unsafe { call::<I>(c, "fmi3FreeFMUState", ANY, body) }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3SerializedFMUStateSize<I: FmiInstance>(
    c: Fmi3Instance,
    state: Fmi3FmuState,
    size: *mut usize,
) -> Fmi3Status {
    // SAFETY: the standard makes `size` a writable size_t (checked for null).
    let body =
        |component: &mut Component<I>| unsafe { component.serialized_fmu_state_size(state, size) };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 3.0 contract and are checked before use.
    unsafe { call::<I>(c, "fmi3SerializedFMUStateSize", ANY, body) }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3SerializeFMUState<I: FmiInstance>(
    c: Fmi3Instance,
    state: Fmi3FmuState,
    serialized_state: *mut Fmi3Byte,
    size: usize,
) -> Fmi3Status {
    // SAFETY: the standard makes the buffer `size` writable bytes (checked for null).
    let body = |component: &mut Component<I>| unsafe {
        component.serialize_fmu_state(state, serialized_state, size, "fmi3SerializedFMUStateSize")
    };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 3.0 contract and are checked before use.
    unsafe { call::<I>(c, "fmi3SerializeFMUState", ANY, body) }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3DeserializeFMUState<I: FmiInstance>(
    c: Fmi3Instance,
    serialized_state: *const Fmi3Byte,
    size: usize,
    state: *mut Fmi3FmuState,
) -> Fmi3Status {
    // SAFETY: the standard makes the buffer `size` readable bytes and `state` a handle pointer (checked).
    let body = |component: &mut Component<I>| unsafe {
        component.deserialize_fmu_state(serialized_state, size, state)
    };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 3.0 contract and are checked before use.
    unsafe { call::<I>(c, "fmi3DeserializeFMUState", ANY, body) }
}

const NO_EVENT_MODE: &str =
    "not available: this FMU has no Event Mode (hasEventMode = false, eventModeUsed must be false)";
const NO_CLOCKS: &str = "not available: this FMU has no Clocks";

/// Functions for capabilities or interface types this FMU does not have:
/// exported because FMI 3.0 §2.5 asks every FMU to export all of them; each
/// logs its reason and returns fmi3Error.
macro_rules! unsupported {
    ($($name:ident($($arg:ident: $ty:ty),*) => $reason:expr;)*) => {$(
        /// Not supported by this FMU: logs the reason and returns fmi3Error.
        ///
        /// # Safety
        /// `c` null or from `fmi3InstantiateCoSimulation`.
                pub unsafe extern "C" fn $name<I: FmiInstance>(c: Fmi3Instance, $(_: $ty),*) -> Fmi3Status {
            let body = |component: &mut Component<I>| component.instance.fail($reason);
            // SAFETY: `c` is checked by `call`; no other argument is used.
            unsafe { call::<I>(c, stringify!($name), ANY, body) }
        }
    )*};
}

unsupported! {
    fmi3EnterConfigurationMode() =>
        "not available: this FMU has no structural parameters";
    fmi3ExitConfigurationMode() =>
        "not available: this FMU has no structural parameters";
    fmi3GetNumberOfVariableDependencies(value_reference: Fmi3ValueReference, n_dependencies: *mut usize) =>
        "not available: providesPerElementDependencies = false (the dependencies are in <ModelStructure>)";
    fmi3GetVariableDependencies(
        dependent: Fmi3ValueReference,
        element_indices_of_dependent: *mut usize,
        independents: *mut Fmi3ValueReference,
        element_indices_of_independents: *mut usize,
        dependency_kinds: *mut Fmi3Enum,
        n_dependencies: usize
    ) =>
        "not available: providesPerElementDependencies = false (the dependencies are in <ModelStructure>)";
    fmi3GetIntervalDecimal(
        value_references: *const Fmi3ValueReference,
        n_value_references: usize,
        intervals: *mut Fmi3Float64,
        qualifiers: *mut Fmi3Enum
    ) => NO_CLOCKS;
    fmi3GetIntervalFraction(
        value_references: *const Fmi3ValueReference,
        n_value_references: usize,
        counters: *mut u64,
        resolutions: *mut u64,
        qualifiers: *mut Fmi3Enum
    ) => NO_CLOCKS;
    fmi3GetShiftDecimal(
        value_references: *const Fmi3ValueReference,
        n_value_references: usize,
        shifts: *mut Fmi3Float64
    ) => NO_CLOCKS;
    fmi3GetShiftFraction(
        value_references: *const Fmi3ValueReference,
        n_value_references: usize,
        counters: *mut u64,
        resolutions: *mut u64
    ) => NO_CLOCKS;
    fmi3SetIntervalDecimal(
        value_references: *const Fmi3ValueReference,
        n_value_references: usize,
        intervals: *const Fmi3Float64
    ) => NO_CLOCKS;
    fmi3SetIntervalFraction(
        value_references: *const Fmi3ValueReference,
        n_value_references: usize,
        counters: *const u64,
        resolutions: *const u64
    ) => NO_CLOCKS;
    fmi3SetShiftDecimal(
        value_references: *const Fmi3ValueReference,
        n_value_references: usize,
        shifts: *const Fmi3Float64
    ) => NO_CLOCKS;
    fmi3SetShiftFraction(
        value_references: *const Fmi3ValueReference,
        n_value_references: usize,
        counters: *const u64,
        resolutions: *const u64
    ) => NO_CLOCKS;
    fmi3EvaluateDiscreteStates() => NO_EVENT_MODE;
    fmi3ActivateModelPartition(clock_reference: Fmi3ValueReference, activation_time: Fmi3Float64) =>
        "Scheduled Execution is not supported by this FMU (Model Exchange and Co-Simulation only)";
}

const MODEL_EXCHANGE_ONLY: &str =
    "a Model Exchange function, but this instance was instantiated with fmi3InstantiateCoSimulation";

/// Runs a Model Exchange function: a Co-Simulation instance gets an Error
/// with `co_simulation_reason`, whatever its mode; otherwise the mode must be
/// in `allowed`.
///
/// # Safety
/// As for [`call`].
unsafe fn call_model_exchange<I: FmiInstance>(
    c: Fmi3Instance,
    function: &'static str,
    allowed: ModeSet,
    co_simulation_reason: &'static str,
    body: impl FnOnce(&mut Component<I>) -> Status,
) -> Fmi3Status {
    let checked = |component: &mut Component<I>| {
        if !component.instance.is_model_exchange() {
            return component.instance.fail(co_simulation_reason);
        }
        if let Err(status) = component.instance.check_mode(allowed) {
            return status;
        }
        body(component)
    };
    // SAFETY: forwarded contract.
    unsafe { call::<I>(c, function, ANY, checked) }
}

/// Readers of the continuous-state vectors share their modes.
const STATE_READERS: ModeSet = ModeSet::of(&[Init, Evt, Cont, Term, Err_]);

/// # Safety
/// `c` null or from an instantiate function.
pub unsafe extern "C" fn fmi3EnterEventMode<I: FmiInstance>(c: Fmi3Instance) -> Fmi3Status {
    // SAFETY: checked by `call_model_exchange`.
    unsafe {
        call_model_exchange::<I>(
            c,
            "fmi3EnterEventMode",
            ModeSet::of(&[Evt, Cont]),
            NO_EVENT_MODE,
            |component| component.instance.enter_event_mode(),
        )
    }
}

/// No discrete states and no time events: every flag is false.
///
/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3UpdateDiscreteStates<I: FmiInstance>(
    c: Fmi3Instance,
    discrete_states_need_update: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    nominals_of_continuous_states_changed: *mut Fmi3Boolean,
    values_of_continuous_states_changed: *mut Fmi3Boolean,
    next_event_time_defined: *mut Fmi3Boolean,
    next_event_time: *mut Fmi3Float64,
) -> Fmi3Status {
    let body = |component: &mut Component<I>| {
        let flags = [
            discrete_states_need_update,
            terminate_simulation,
            nominals_of_continuous_states_changed,
            values_of_continuous_states_changed,
            next_event_time_defined,
        ];
        if !(flags.iter().all(|&flag| writable(flag)) && writable(next_event_time)) {
            return bad_pointer(&mut component.instance, "an output argument");
        }
        // SAFETY: every pointer checked non-null and aligned.
        unsafe {
            for flag in flags {
                flag.write(false);
            }
            next_event_time.write(0.0);
        }
        Status::Ok
    };
    // SAFETY: `c` is checked by `call_model_exchange`; the pointers are checked before use.
    unsafe {
        call_model_exchange::<I>(
            c,
            "fmi3UpdateDiscreteStates",
            ModeSet::of(&[Evt]),
            NO_EVENT_MODE,
            body,
        )
    }
}

/// # Safety
/// `c` null or from an instantiate function.
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode<I: FmiInstance>(
    c: Fmi3Instance,
) -> Fmi3Status {
    // SAFETY: checked by `call_model_exchange`.
    unsafe {
        call_model_exchange::<I>(
            c,
            "fmi3EnterContinuousTimeMode",
            ModeSet::of(&[Evt]),
            MODEL_EXCHANGE_ONLY,
            |component| component.instance.enter_continuous_time_mode(),
        )
    }
}

/// No step events: never asks for Event Mode or termination.
///
/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3CompletedIntegratorStep<I: FmiInstance>(
    c: Fmi3Instance,
    _no_set_fmu_state_prior_to_current_point: Fmi3Boolean,
    enter_event_mode: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
) -> Fmi3Status {
    let body = |component: &mut Component<I>| {
        if !(writable(enter_event_mode) && writable(terminate_simulation)) {
            return bad_pointer(
                &mut component.instance,
                "enterEventMode or terminateSimulation",
            );
        }
        // SAFETY: both checked non-null and aligned.
        unsafe {
            enter_event_mode.write(false);
            terminate_simulation.write(false);
        }
        Status::Ok
    };
    // SAFETY: `c` is checked by `call_model_exchange`; the pointers are checked before use.
    unsafe {
        call_model_exchange::<I>(
            c,
            "fmi3CompletedIntegratorStep",
            ModeSet::of(&[Cont]),
            MODEL_EXCHANGE_ONLY,
            body,
        )
    }
}

/// # Safety
/// `c` null or from an instantiate function.
pub unsafe extern "C" fn fmi3SetTime<I: FmiInstance>(
    c: Fmi3Instance,
    time: Fmi3Float64,
) -> Fmi3Status {
    // SAFETY: checked by `call_model_exchange`.
    unsafe {
        call_model_exchange::<I>(
            c,
            "fmi3SetTime",
            ModeSet::of(&[Evt, Cont]),
            MODEL_EXCHANGE_ONLY,
            |component| component.instance.set_time(time),
        )
    }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3SetContinuousStates<I: FmiInstance>(
    c: Fmi3Instance,
    continuous_states: *const Fmi3Float64,
    n_continuous_states: usize,
) -> Fmi3Status {
    let body = |component: &mut Component<I>| {
        // SAFETY: `n_continuous_states` elements per the standard; null/misalignment checked.
        let Some(states) = (unsafe { slice(continuous_states, n_continuous_states) }) else {
            return bad_pointer(&mut component.instance, "continuousStates");
        };
        component.instance.set_continuous_states(states)
    };
    // SAFETY: `c` is checked by `call_model_exchange`; the array is checked before use.
    unsafe {
        call_model_exchange::<I>(
            c,
            "fmi3SetContinuousStates",
            ModeSet::of(&[Cont]),
            MODEL_EXCHANGE_ONLY,
            body,
        )
    }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives<I: FmiInstance>(
    c: Fmi3Instance,
    derivatives: *mut Fmi3Float64,
    n_continuous_states: usize,
) -> Fmi3Status {
    let body = |component: &mut Component<I>| {
        // SAFETY: `n_continuous_states` elements per the standard; null/misalignment checked.
        let Some(out) = (unsafe { slice_mut(derivatives, n_continuous_states) }) else {
            return bad_pointer(&mut component.instance, "derivatives");
        };
        component.instance.get_derivatives(out)
    };
    // SAFETY: `c` is checked by `call_model_exchange`; the array is checked before use.
    unsafe {
        call_model_exchange::<I>(
            c,
            "fmi3GetContinuousStateDerivatives",
            STATE_READERS,
            MODEL_EXCHANGE_ONLY,
            body,
        )
    }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3GetEventIndicators<I: FmiInstance>(
    c: Fmi3Instance,
    _event_indicators: *mut Fmi3Float64,
    n_event_indicators: usize,
) -> Fmi3Status {
    // No indicators: the array (possibly NULL for n = 0) is never touched.
    // SAFETY: checked by `call_model_exchange`.
    unsafe {
        call_model_exchange::<I>(
            c,
            "fmi3GetEventIndicators",
            STATE_READERS,
            MODEL_EXCHANGE_ONLY,
            |component| {
                component
                    .instance
                    .check_event_indicator_count(n_event_indicators)
            },
        )
    }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3GetContinuousStates<I: FmiInstance>(
    c: Fmi3Instance,
    continuous_states: *mut Fmi3Float64,
    n_continuous_states: usize,
) -> Fmi3Status {
    let body = |component: &mut Component<I>| {
        // SAFETY: `n_continuous_states` elements per the standard; null/misalignment checked.
        let Some(out) = (unsafe { slice_mut(continuous_states, n_continuous_states) }) else {
            return bad_pointer(&mut component.instance, "continuousStates");
        };
        component.instance.get_continuous_states(out)
    };
    // SAFETY: `c` is checked by `call_model_exchange`; the array is checked before use.
    unsafe {
        call_model_exchange::<I>(
            c,
            "fmi3GetContinuousStates",
            STATE_READERS,
            MODEL_EXCHANGE_ONLY,
            body,
        )
    }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates<I: FmiInstance>(
    c: Fmi3Instance,
    nominals: *mut Fmi3Float64,
    n_continuous_states: usize,
) -> Fmi3Status {
    let body = |component: &mut Component<I>| {
        // SAFETY: `n_continuous_states` elements per the standard; null/misalignment checked.
        let Some(out) = (unsafe { slice_mut(nominals, n_continuous_states) }) else {
            return bad_pointer(&mut component.instance, "nominals");
        };
        component.instance.get_nominals(out)
    };
    // SAFETY: `c` is checked by `call_model_exchange`; the array is checked before use.
    unsafe {
        call_model_exchange::<I>(
            c,
            "fmi3GetNominalsOfContinuousStates",
            ModeSet::of(&[Inst, Init, Evt, Cont, Term, Err_]),
            MODEL_EXCHANGE_ONLY,
            body,
        )
    }
}

/// Writes a count after checking the pointer.
///
/// # Safety
/// `c` null or from an instantiate function; `n` writable or null (checked).
unsafe fn get_count<I: FmiInstance>(
    c: Fmi3Instance,
    function: &'static str,
    n: *mut usize,
    count: usize,
) -> Fmi3Status {
    let body = |component: &mut Component<I>| {
        if !writable(n) {
            return bad_pointer(&mut component.instance, "the count");
        }
        // SAFETY: checked non-null and aligned.
        unsafe { n.write(count) };
        Status::Ok
    };
    // SAFETY: `c` is checked by `call_model_exchange`; `n` is checked before use.
    unsafe { call_model_exchange::<I>(c, function, ANY, MODEL_EXCHANGE_ONLY, body) }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators<I: FmiInstance>(
    c: Fmi3Instance,
    n_event_indicators: *mut usize,
) -> Fmi3Status {
    // SAFETY: forwarded.
    unsafe { get_count::<I>(c, "fmi3GetNumberOfEventIndicators", n_event_indicators, 0) }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates<I: FmiInstance>(
    c: Fmi3Instance,
    n_continuous_states: *mut usize,
) -> Fmi3Status {
    // SAFETY: forwarded.
    unsafe {
        get_count::<I>(
            c,
            "fmi3GetNumberOfContinuousStates",
            n_continuous_states,
            I::CONTINUOUS_STATES,
        )
    }
}

/// Shared body of the directional (`adjoint = false`) and adjoint
/// derivatives: `sensitivity = J seed` or `sensitivity = J^T seed`.
///
/// # Safety
/// Pointers as the FMI 3.0 standard specifies for these functions.
#[allow(clippy::too_many_arguments)]
unsafe fn derivatives<I: FmiInstance>(
    c: Fmi3Instance,
    function: &'static str,
    adjoint: bool,
    unknowns: *const Fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const Fmi3ValueReference,
    n_knowns: usize,
    seed: *const Fmi3Float64,
    n_seed: usize,
    sensitivity: *mut Fmi3Float64,
    n_sensitivity: usize,
) -> Fmi3Status {
    let body = |component: &mut Component<I>| {
        let instance = &mut component.instance;
        let (seed_len, sensitivity_len) = if adjoint {
            (n_unknowns, n_knowns)
        } else {
            (n_knowns, n_unknowns)
        };
        if n_seed != seed_len || n_sensitivity != sensitivity_len {
            return instance.fail(&format!(
                "nSeed = {n_seed} and nSensitivity = {n_sensitivity} must be {seed_len} and {sensitivity_len} \
                 (all variables are scalars)"
            ));
        }
        // SAFETY: array lengths per the standard; null/misalignment checked.
        let (Some(unknowns), Some(knowns), Some(seed), Some(out)) = (
            unsafe { slice(unknowns, n_unknowns) },
            unsafe { slice(knowns, n_knowns) },
            unsafe { slice(seed, n_seed) },
            unsafe { slice_mut(sensitivity, n_sensitivity) },
        ) else {
            return bad_pointer(instance, "unknowns, knowns, seed or sensitivity");
        };
        let matrix = match instance.partial_derivatives(unknowns, knowns) {
            Ok(matrix) => matrix,
            Err(status) => return status,
        };
        let columns = knowns.len();
        for (index, slot) in out.iter_mut().enumerate() {
            *slot = if adjoint {
                (0..unknowns.len())
                    .map(|row| matrix[row * columns + index] * seed[row])
                    .sum()
            } else {
                (0..columns)
                    .map(|column| matrix[index * columns + column] * seed[column])
                    .sum()
            };
        }
        Status::Ok
    };
    let allowed = ModeSet::of(&[Init, Step, Fail, Evt, Cont, Term, Err_]);
    // SAFETY: `c` is checked by `call`; the other pointers are checked before use.
    unsafe { call::<I>(c, function, allowed, body) }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative<I: FmiInstance>(
    c: Fmi3Instance,
    unknowns: *const Fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const Fmi3ValueReference,
    n_knowns: usize,
    seed: *const Fmi3Float64,
    n_seed: usize,
    sensitivity: *mut Fmi3Float64,
    n_sensitivity: usize,
) -> Fmi3Status {
    // SAFETY: forwarded.
    unsafe {
        derivatives::<I>(
            c,
            "fmi3GetDirectionalDerivative",
            false,
            unknowns,
            n_unknowns,
            knowns,
            n_knowns,
            seed,
            n_seed,
            sensitivity,
            n_sensitivity,
        )
    }
}

/// # Safety
/// Pointers as the FMI 3.0 standard specifies.
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetAdjointDerivative<I: FmiInstance>(
    c: Fmi3Instance,
    unknowns: *const Fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const Fmi3ValueReference,
    n_knowns: usize,
    seed: *const Fmi3Float64,
    n_seed: usize,
    sensitivity: *mut Fmi3Float64,
    n_sensitivity: usize,
) -> Fmi3Status {
    // SAFETY: forwarded.
    unsafe {
        derivatives::<I>(
            c,
            "fmi3GetAdjointDerivative",
            true,
            unknowns,
            n_unknowns,
            knowns,
            n_knowns,
            seed,
            n_seed,
            sensitivity,
            n_sensitivity,
        )
    }
}

// ---- export macro: generated from the functions above by
// scripts/gen-export-macros.py (rerun it after adding or changing an export;
// the panic-guard test calls every exported symbol)

/// Exports the 75 FMI 3.0 functions for `$instance` (a type
/// implementing [`FmiInstance`](crate::fmi::FmiInstance)) as unmangled C
/// symbols. Invoke it once, at the top level of a module, in the crate that
/// builds the FMU's cdylib.
#[macro_export]
macro_rules! export_fmi3 {
    ($instance:ty) => {
        /// `fmi3GetVersion` (the same for every model).
        #[no_mangle]
        pub extern "C" fn fmi3GetVersion() -> *const ::std::ffi::c_char {
            $crate::fmi::fmi3::fmi3GetVersion()
        }
        /// `fmi3InstantiateCoSimulation` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
            instance_name: $crate::fmi::fmi3::Fmi3String,
            instantiation_token: $crate::fmi::fmi3::Fmi3String,
            _resource_path: $crate::fmi::fmi3::Fmi3String,
            _visible: $crate::fmi::fmi3::Fmi3Boolean,
            logging_on: $crate::fmi::fmi3::Fmi3Boolean,
            event_mode_used: $crate::fmi::fmi3::Fmi3Boolean,
            _early_return_allowed: $crate::fmi::fmi3::Fmi3Boolean,
            _required_intermediate_variables: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_required_intermediate_variables: usize,
            instance_environment: $crate::fmi::fmi3::Fmi3InstanceEnvironment,
            log_message: Option<$crate::fmi::fmi3::Fmi3LogMessageCallback>,
            _intermediate_update: Option<$crate::fmi::fmi3::Fmi3IntermediateUpdateCallback>,
        ) -> $crate::fmi::fmi3::Fmi3Instance {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3InstantiateCoSimulation::<$instance>(
                    instance_name,
                    instantiation_token,
                    _resource_path,
                    _visible,
                    logging_on,
                    event_mode_used,
                    _early_return_allowed,
                    _required_intermediate_variables,
                    n_required_intermediate_variables,
                    instance_environment,
                    log_message,
                    _intermediate_update,
                )
            }
        }
        /// `fmi3InstantiateModelExchange` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3InstantiateModelExchange(
            instance_name: $crate::fmi::fmi3::Fmi3String,
            instantiation_token: $crate::fmi::fmi3::Fmi3String,
            _resource_path: $crate::fmi::fmi3::Fmi3String,
            _visible: $crate::fmi::fmi3::Fmi3Boolean,
            logging_on: $crate::fmi::fmi3::Fmi3Boolean,
            instance_environment: $crate::fmi::fmi3::Fmi3InstanceEnvironment,
            log_message: Option<$crate::fmi::fmi3::Fmi3LogMessageCallback>,
        ) -> $crate::fmi::fmi3::Fmi3Instance {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3InstantiateModelExchange::<$instance>(
                    instance_name,
                    instantiation_token,
                    _resource_path,
                    _visible,
                    logging_on,
                    instance_environment,
                    log_message,
                )
            }
        }
        /// `fmi3InstantiateScheduledExecution` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
            _instance_name: $crate::fmi::fmi3::Fmi3String,
            _instantiation_token: $crate::fmi::fmi3::Fmi3String,
            _resource_path: $crate::fmi::fmi3::Fmi3String,
            _visible: $crate::fmi::fmi3::Fmi3Boolean,
            logging_on: $crate::fmi::fmi3::Fmi3Boolean,
            instance_environment: $crate::fmi::fmi3::Fmi3InstanceEnvironment,
            log_message: Option<$crate::fmi::fmi3::Fmi3LogMessageCallback>,
            _clock_update: Option<$crate::fmi::fmi3::Fmi3ClockUpdateCallback>,
            _lock_preemption: Option<$crate::fmi::fmi3::Fmi3PreemptionCallback>,
            _unlock_preemption: Option<$crate::fmi::fmi3::Fmi3PreemptionCallback>,
        ) -> $crate::fmi::fmi3::Fmi3Instance {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3InstantiateScheduledExecution::<$instance>(
                    _instance_name,
                    _instantiation_token,
                    _resource_path,
                    _visible,
                    logging_on,
                    instance_environment,
                    log_message,
                    _clock_update,
                    _lock_preemption,
                    _unlock_preemption,
                )
            }
        }
        /// `fmi3FreeInstance` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3FreeInstance(instance: $crate::fmi::fmi3::Fmi3Instance) {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi3::fmi3FreeInstance::<$instance>(instance) }
        }
        /// `fmi3SetDebugLogging` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetDebugLogging(
            c: $crate::fmi::fmi3::Fmi3Instance,
            logging_on: $crate::fmi::fmi3::Fmi3Boolean,
            n_categories: usize,
            categories: *const $crate::fmi::fmi3::Fmi3String,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SetDebugLogging::<$instance>(
                    c,
                    logging_on,
                    n_categories,
                    categories,
                )
            }
        }
        /// `fmi3EnterInitializationMode` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3EnterInitializationMode(
            c: $crate::fmi::fmi3::Fmi3Instance,
            tolerance_defined: $crate::fmi::fmi3::Fmi3Boolean,
            tolerance: $crate::fmi::fmi3::Fmi3Float64,
            start_time: $crate::fmi::fmi3::Fmi3Float64,
            stop_time_defined: $crate::fmi::fmi3::Fmi3Boolean,
            stop_time: $crate::fmi::fmi3::Fmi3Float64,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3EnterInitializationMode::<$instance>(
                    c,
                    tolerance_defined,
                    tolerance,
                    start_time,
                    stop_time_defined,
                    stop_time,
                )
            }
        }
        /// `fmi3ExitInitializationMode` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3ExitInitializationMode(
            c: $crate::fmi::fmi3::Fmi3Instance,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi3::fmi3ExitInitializationMode::<$instance>(c) }
        }
        /// `fmi3EnterStepMode` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3EnterStepMode(
            c: $crate::fmi::fmi3::Fmi3Instance,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi3::fmi3EnterStepMode::<$instance>(c) }
        }
        /// `fmi3Terminate` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3Terminate(
            c: $crate::fmi::fmi3::Fmi3Instance,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi3::fmi3Terminate::<$instance>(c) }
        }
        /// `fmi3Reset` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3Reset(
            c: $crate::fmi::fmi3::Fmi3Instance,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi3::fmi3Reset::<$instance>(c) }
        }
        /// `fmi3GetFloat64` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetFloat64(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *mut $crate::fmi::fmi3::Fmi3Float64,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetFloat64::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3SetFloat64` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetFloat64(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *const $crate::fmi::fmi3::Fmi3Float64,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SetFloat64::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3GetInt32` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetInt32(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *mut $crate::fmi::fmi3::Fmi3Int32,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetInt32::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3SetInt32` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetInt32(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *const $crate::fmi::fmi3::Fmi3Int32,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SetInt32::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3GetInt64` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetInt64(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *mut $crate::fmi::fmi3::Fmi3Int64,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetInt64::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3SetInt64` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetInt64(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *const $crate::fmi::fmi3::Fmi3Int64,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SetInt64::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3GetBoolean` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetBoolean(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *mut $crate::fmi::fmi3::Fmi3Boolean,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetBoolean::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3SetBoolean` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetBoolean(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *const $crate::fmi::fmi3::Fmi3Boolean,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SetBoolean::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3GetOutputDerivatives` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetOutputDerivatives(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            orders: *const $crate::fmi::fmi3::Fmi3Int32,
            values: *mut $crate::fmi::fmi3::Fmi3Float64,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetOutputDerivatives::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    orders,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3DoStep` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3DoStep(
            c: $crate::fmi::fmi3::Fmi3Instance,
            current_communication_point: $crate::fmi::fmi3::Fmi3Float64,
            communication_step_size: $crate::fmi::fmi3::Fmi3Float64,
            _no_set_fmu_state_prior_to_current_point: $crate::fmi::fmi3::Fmi3Boolean,
            event_handling_needed: *mut $crate::fmi::fmi3::Fmi3Boolean,
            terminate_simulation: *mut $crate::fmi::fmi3::Fmi3Boolean,
            early_return: *mut $crate::fmi::fmi3::Fmi3Boolean,
            last_successful_time: *mut $crate::fmi::fmi3::Fmi3Float64,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3DoStep::<$instance>(
                    c,
                    current_communication_point,
                    communication_step_size,
                    _no_set_fmu_state_prior_to_current_point,
                    event_handling_needed,
                    terminate_simulation,
                    early_return,
                    last_successful_time,
                )
            }
        }
        /// `fmi3GetFMUState` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetFMUState(
            c: $crate::fmi::fmi3::Fmi3Instance,
            state: *mut $crate::fmi::fmi3::Fmi3FmuState,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi3::fmi3GetFMUState::<$instance>(c, state) }
        }
        /// `fmi3SetFMUState` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetFMUState(
            c: $crate::fmi::fmi3::Fmi3Instance,
            state: $crate::fmi::fmi3::Fmi3FmuState,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi3::fmi3SetFMUState::<$instance>(c, state) }
        }
        /// `fmi3FreeFMUState` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3FreeFMUState(
            c: $crate::fmi::fmi3::Fmi3Instance,
            state: *mut $crate::fmi::fmi3::Fmi3FmuState,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi3::fmi3FreeFMUState::<$instance>(c, state) }
        }
        /// `fmi3SerializedFMUStateSize` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
            c: $crate::fmi::fmi3::Fmi3Instance,
            state: $crate::fmi::fmi3::Fmi3FmuState,
            size: *mut usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi3::fmi3SerializedFMUStateSize::<$instance>(c, state, size) }
        }
        /// `fmi3SerializeFMUState` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SerializeFMUState(
            c: $crate::fmi::fmi3::Fmi3Instance,
            state: $crate::fmi::fmi3::Fmi3FmuState,
            serialized_state: *mut $crate::fmi::fmi3::Fmi3Byte,
            size: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SerializeFMUState::<$instance>(
                    c,
                    state,
                    serialized_state,
                    size,
                )
            }
        }
        /// `fmi3DeserializeFMUState` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3DeserializeFMUState(
            c: $crate::fmi::fmi3::Fmi3Instance,
            serialized_state: *const $crate::fmi::fmi3::Fmi3Byte,
            size: usize,
            state: *mut $crate::fmi::fmi3::Fmi3FmuState,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3DeserializeFMUState::<$instance>(
                    c,
                    serialized_state,
                    size,
                    state,
                )
            }
        }
        /// `fmi3EnterEventMode` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3EnterEventMode(
            c: $crate::fmi::fmi3::Fmi3Instance,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi3::fmi3EnterEventMode::<$instance>(c) }
        }
        /// `fmi3UpdateDiscreteStates` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
            c: $crate::fmi::fmi3::Fmi3Instance,
            discrete_states_need_update: *mut $crate::fmi::fmi3::Fmi3Boolean,
            terminate_simulation: *mut $crate::fmi::fmi3::Fmi3Boolean,
            nominals_of_continuous_states_changed: *mut $crate::fmi::fmi3::Fmi3Boolean,
            values_of_continuous_states_changed: *mut $crate::fmi::fmi3::Fmi3Boolean,
            next_event_time_defined: *mut $crate::fmi::fmi3::Fmi3Boolean,
            next_event_time: *mut $crate::fmi::fmi3::Fmi3Float64,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3UpdateDiscreteStates::<$instance>(
                    c,
                    discrete_states_need_update,
                    terminate_simulation,
                    nominals_of_continuous_states_changed,
                    values_of_continuous_states_changed,
                    next_event_time_defined,
                    next_event_time,
                )
            }
        }
        /// `fmi3EnterContinuousTimeMode` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(
            c: $crate::fmi::fmi3::Fmi3Instance,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi3::fmi3EnterContinuousTimeMode::<$instance>(c) }
        }
        /// `fmi3CompletedIntegratorStep` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
            c: $crate::fmi::fmi3::Fmi3Instance,
            _no_set_fmu_state_prior_to_current_point: $crate::fmi::fmi3::Fmi3Boolean,
            enter_event_mode: *mut $crate::fmi::fmi3::Fmi3Boolean,
            terminate_simulation: *mut $crate::fmi::fmi3::Fmi3Boolean,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3CompletedIntegratorStep::<$instance>(
                    c,
                    _no_set_fmu_state_prior_to_current_point,
                    enter_event_mode,
                    terminate_simulation,
                )
            }
        }
        /// `fmi3SetTime` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetTime(
            c: $crate::fmi::fmi3::Fmi3Instance,
            time: $crate::fmi::fmi3::Fmi3Float64,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi3::fmi3SetTime::<$instance>(c, time) }
        }
        /// `fmi3SetContinuousStates` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetContinuousStates(
            c: $crate::fmi::fmi3::Fmi3Instance,
            continuous_states: *const $crate::fmi::fmi3::Fmi3Float64,
            n_continuous_states: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SetContinuousStates::<$instance>(
                    c,
                    continuous_states,
                    n_continuous_states,
                )
            }
        }
        /// `fmi3GetContinuousStateDerivatives` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
            c: $crate::fmi::fmi3::Fmi3Instance,
            derivatives: *mut $crate::fmi::fmi3::Fmi3Float64,
            n_continuous_states: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetContinuousStateDerivatives::<$instance>(
                    c,
                    derivatives,
                    n_continuous_states,
                )
            }
        }
        /// `fmi3GetEventIndicators` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetEventIndicators(
            c: $crate::fmi::fmi3::Fmi3Instance,
            _event_indicators: *mut $crate::fmi::fmi3::Fmi3Float64,
            n_event_indicators: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetEventIndicators::<$instance>(
                    c,
                    _event_indicators,
                    n_event_indicators,
                )
            }
        }
        /// `fmi3GetContinuousStates` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetContinuousStates(
            c: $crate::fmi::fmi3::Fmi3Instance,
            continuous_states: *mut $crate::fmi::fmi3::Fmi3Float64,
            n_continuous_states: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetContinuousStates::<$instance>(
                    c,
                    continuous_states,
                    n_continuous_states,
                )
            }
        }
        /// `fmi3GetNominalsOfContinuousStates` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
            c: $crate::fmi::fmi3::Fmi3Instance,
            nominals: *mut $crate::fmi::fmi3::Fmi3Float64,
            n_continuous_states: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetNominalsOfContinuousStates::<$instance>(
                    c,
                    nominals,
                    n_continuous_states,
                )
            }
        }
        /// `fmi3GetNumberOfEventIndicators` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
            c: $crate::fmi::fmi3::Fmi3Instance,
            n_event_indicators: *mut usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetNumberOfEventIndicators::<$instance>(
                    c,
                    n_event_indicators,
                )
            }
        }
        /// `fmi3GetNumberOfContinuousStates` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
            c: $crate::fmi::fmi3::Fmi3Instance,
            n_continuous_states: *mut usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetNumberOfContinuousStates::<$instance>(
                    c,
                    n_continuous_states,
                )
            }
        }
        /// `fmi3GetDirectionalDerivative` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
            c: $crate::fmi::fmi3::Fmi3Instance,
            unknowns: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_unknowns: usize,
            knowns: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_knowns: usize,
            seed: *const $crate::fmi::fmi3::Fmi3Float64,
            n_seed: usize,
            sensitivity: *mut $crate::fmi::fmi3::Fmi3Float64,
            n_sensitivity: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetDirectionalDerivative::<$instance>(
                    c,
                    unknowns,
                    n_unknowns,
                    knowns,
                    n_knowns,
                    seed,
                    n_seed,
                    sensitivity,
                    n_sensitivity,
                )
            }
        }
        /// `fmi3GetAdjointDerivative` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetAdjointDerivative(
            c: $crate::fmi::fmi3::Fmi3Instance,
            unknowns: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_unknowns: usize,
            knowns: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_knowns: usize,
            seed: *const $crate::fmi::fmi3::Fmi3Float64,
            n_seed: usize,
            sensitivity: *mut $crate::fmi::fmi3::Fmi3Float64,
            n_sensitivity: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetAdjointDerivative::<$instance>(
                    c,
                    unknowns,
                    n_unknowns,
                    knowns,
                    n_knowns,
                    seed,
                    n_seed,
                    sensitivity,
                    n_sensitivity,
                )
            }
        }
        /// `fmi3GetFloat32` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetFloat32(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *mut f32,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetFloat32::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3GetInt8` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetInt8(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *mut i8,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetInt8::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3GetUInt8` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetUInt8(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *mut u8,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetUInt8::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3GetInt16` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetInt16(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *mut i16,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetInt16::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3GetUInt16` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetUInt16(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *mut u16,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetUInt16::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3GetUInt32` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetUInt32(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *mut u32,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetUInt32::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3GetUInt64` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetUInt64(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *mut u64,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetUInt64::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3GetString` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetString(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *mut $crate::fmi::fmi3::Fmi3String,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetString::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3GetBinary` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetBinary(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            value_sizes: *mut usize,
            values: *mut $crate::fmi::fmi3::Fmi3Binary,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetBinary::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    value_sizes,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3GetClock` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetClock(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *mut $crate::fmi::fmi3::Fmi3Clock,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetClock::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                )
            }
        }
        /// `fmi3SetFloat32` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetFloat32(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *const f32,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SetFloat32::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3SetInt8` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetInt8(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *const i8,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SetInt8::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3SetUInt8` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetUInt8(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *const u8,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SetUInt8::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3SetInt16` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetInt16(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *const i16,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SetInt16::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3SetUInt16` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetUInt16(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *const u16,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SetUInt16::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3SetUInt32` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetUInt32(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *const u32,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SetUInt32::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3SetUInt64` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetUInt64(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *const u64,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SetUInt64::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3SetString` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetString(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *const $crate::fmi::fmi3::Fmi3String,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SetString::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3SetBinary` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetBinary(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            value_sizes: *const usize,
            values: *const $crate::fmi::fmi3::Fmi3Binary,
            n_values: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SetBinary::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    value_sizes,
                    values,
                    n_values,
                )
            }
        }
        /// `fmi3SetClock` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetClock(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            values: *const $crate::fmi::fmi3::Fmi3Clock,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SetClock::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    values,
                )
            }
        }
        /// `fmi3EnterConfigurationMode` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3EnterConfigurationMode(
            c: $crate::fmi::fmi3::Fmi3Instance,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi3::fmi3EnterConfigurationMode::<$instance>(c) }
        }
        /// `fmi3ExitConfigurationMode` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3ExitConfigurationMode(
            c: $crate::fmi::fmi3::Fmi3Instance,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi3::fmi3ExitConfigurationMode::<$instance>(c) }
        }
        /// `fmi3GetNumberOfVariableDependencies` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_reference: $crate::fmi::fmi3::Fmi3ValueReference,
            n_dependencies: *mut usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetNumberOfVariableDependencies::<$instance>(
                    c,
                    value_reference,
                    n_dependencies,
                )
            }
        }
        /// `fmi3GetVariableDependencies` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetVariableDependencies(
            c: $crate::fmi::fmi3::Fmi3Instance,
            dependent: $crate::fmi::fmi3::Fmi3ValueReference,
            element_indices_of_dependent: *mut usize,
            independents: *mut $crate::fmi::fmi3::Fmi3ValueReference,
            element_indices_of_independents: *mut usize,
            dependency_kinds: *mut $crate::fmi::fmi3::Fmi3Enum,
            n_dependencies: usize,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetVariableDependencies::<$instance>(
                    c,
                    dependent,
                    element_indices_of_dependent,
                    independents,
                    element_indices_of_independents,
                    dependency_kinds,
                    n_dependencies,
                )
            }
        }
        /// `fmi3GetIntervalDecimal` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetIntervalDecimal(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            intervals: *mut $crate::fmi::fmi3::Fmi3Float64,
            qualifiers: *mut $crate::fmi::fmi3::Fmi3Enum,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetIntervalDecimal::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    intervals,
                    qualifiers,
                )
            }
        }
        /// `fmi3GetIntervalFraction` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetIntervalFraction(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            counters: *mut u64,
            resolutions: *mut u64,
            qualifiers: *mut $crate::fmi::fmi3::Fmi3Enum,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetIntervalFraction::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    counters,
                    resolutions,
                    qualifiers,
                )
            }
        }
        /// `fmi3GetShiftDecimal` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetShiftDecimal(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            shifts: *mut $crate::fmi::fmi3::Fmi3Float64,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetShiftDecimal::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    shifts,
                )
            }
        }
        /// `fmi3GetShiftFraction` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetShiftFraction(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            counters: *mut u64,
            resolutions: *mut u64,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3GetShiftFraction::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    counters,
                    resolutions,
                )
            }
        }
        /// `fmi3SetIntervalDecimal` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetIntervalDecimal(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            intervals: *const $crate::fmi::fmi3::Fmi3Float64,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SetIntervalDecimal::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    intervals,
                )
            }
        }
        /// `fmi3SetIntervalFraction` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetIntervalFraction(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            counters: *const u64,
            resolutions: *const u64,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SetIntervalFraction::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    counters,
                    resolutions,
                )
            }
        }
        /// `fmi3SetShiftDecimal` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetShiftDecimal(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            shifts: *const $crate::fmi::fmi3::Fmi3Float64,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SetShiftDecimal::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    shifts,
                )
            }
        }
        /// `fmi3SetShiftFraction` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetShiftFraction(
            c: $crate::fmi::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi::fmi3::Fmi3ValueReference,
            n_value_references: usize,
            counters: *const u64,
            resolutions: *const u64,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3SetShiftFraction::<$instance>(
                    c,
                    value_references,
                    n_value_references,
                    counters,
                    resolutions,
                )
            }
        }
        /// `fmi3EvaluateDiscreteStates` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(
            c: $crate::fmi::fmi3::Fmi3Instance,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi3::fmi3EvaluateDiscreteStates::<$instance>(c) }
        }
        /// `fmi3ActivateModelPartition` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 3.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3ActivateModelPartition(
            c: $crate::fmi::fmi3::Fmi3Instance,
            clock_reference: $crate::fmi::fmi3::Fmi3ValueReference,
            activation_time: $crate::fmi::fmi3::Fmi3Float64,
        ) -> $crate::fmi::fmi3::Fmi3Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi3::fmi3ActivateModelPartition::<$instance>(
                    c,
                    clock_reference,
                    activation_time,
                )
            }
        }
    };
}
