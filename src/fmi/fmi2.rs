//! The FMI 2.0 Model Exchange and Co-Simulation C API, generic over the
//! instance type: a thin translation onto [`FmiInstance`]. The symbols are
//! exported by [`export_fmi2!`](crate::export_fmi2) in each cdylib crate.
//!
//! Every export runs inside [`with_component`] (pointer check, mode check,
//! panic guard) and checks each array pointer before use. The allowed modes
//! per function are the FMI 2.0 §4.2.4 table (`notes/fmi-reference.md` A.2).

#![allow(non_snake_case)]

use super::ffi::{
    self, bad_pointer, slice, slice_mut, string, with_component, writable, Api, Component,
};
use super::{Access, DiscardPolicy, FmiInstance, LogSink, Mode, ModeSet, Status};
use std::ffi::{c_char, c_int, c_void, CString};

pub type Fmi2Status = c_int;
pub type Fmi2Boolean = c_int;
pub type Fmi2Component = *mut c_void;
pub type Fmi2FmuState = *mut c_void;
pub type Fmi2ValueReference = u32;

const FMI2_TRUE: Fmi2Boolean = 1;
const FMI2_FALSE: Fmi2Boolean = 0;
const FMI2_MODEL_EXCHANGE: c_int = 0;
const FMI2_CO_SIMULATION: c_int = 1;

/// `fmi2CallbackLogger`: variadic, the message is a printf format.
pub type Fmi2Logger = unsafe extern "C" fn(
    environment: *mut c_void,
    instance_name: *const c_char,
    status: Fmi2Status,
    category: *const c_char,
    message: *const c_char,
    ...
);

/// `fmi2CallbackFunctions`, with every pointer nullable (importers pass NULL
/// for the memory functions when `canNotUseMemoryManagementFunctions`).
#[repr(C)]
pub struct Fmi2CallbackFunctions {
    logger: Option<Fmi2Logger>,
    allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: Option<unsafe extern "C" fn(*mut c_void, Fmi2Status)>,
    component_environment: *mut c_void,
}

/// The importer's logger, copied at instantiation (the struct itself is only
/// valid during `fmi2Instantiate`).
struct Fmi2Sink {
    logger: Fmi2Logger,
    environment: *mut c_void,
    instance_name: CString,
}

impl LogSink for Fmi2Sink {
    fn log(&self, status: Status, category: &str, message: &str) {
        let category = ffi::c_string(category);
        let message = ffi::c_string(message);
        // The message is passed as an argument of "%s" so that a '%' in it is never a format directive.
        // SAFETY: the importer promised a valid logger for the instance's lifetime; all strings are NUL-terminated.
        unsafe {
            (self.logger)(
                self.environment,
                self.instance_name.as_ptr(),
                to_c(status),
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

fn to_c(status: Status) -> Fmi2Status {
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
    Instantiated as Inst, StepFailed as Fail, StepMode as Cmpl, Terminated as Term,
};

const ANY: ModeSet = ModeSet::of(&[Inst, Init, Cmpl, Fail, Term, Err_, Evt, Cont]);
const GETTERS: ModeSet = ModeSet::of(&[Init, Cmpl, Fail, Term, Err_, Evt, Cont]);
/// The instance checks each variable's own rule (FMI 2.0 §4.2.4, §3.2.3).
const SETTERS: ModeSet = ModeSet::of(&[Inst, Init, Cmpl, Evt, Cont]);
const STATUS_GETTERS: ModeSet = ModeSet::of(&[Cmpl, Fail, Term]);
const OUTPUT_DERIVATIVES: ModeSet = ModeSet::of(&[Cmpl, Fail, Term, Err_]);

/// Runs `body` on the instance behind `c` if `allowed` contains its mode.
///
/// # Safety
/// `c` must be null or a pointer returned by `fmi2Instantiate` (see [`ffi::component`]).
unsafe fn call<I: FmiInstance>(
    c: Fmi2Component,
    function: &'static str,
    allowed: ModeSet,
    body: impl FnOnce(&mut Component<I>) -> Status,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    to_c(unsafe { with_component(c, Api::Fmi2, function, allowed, body) })
}

pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2Instantiate<I: FmiInstance>(
    instance_name: *const c_char,
    fmu_type: c_int,
    fmu_guid: *const c_char,
    _fmu_resource_location: *const c_char,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    // SAFETY: the standard makes `functions` valid during this call; null is checked.
    let callbacks = unsafe { functions.as_ref() };
    let logger = callbacks.and_then(|f| f.logger);
    let environment = callbacks.map_or(std::ptr::null_mut(), |f| f.component_environment);
    let report_panic = |message: &str| {
        if let Some(logger) = logger {
            let sink = Fmi2Sink {
                logger,
                environment,
                instance_name: CString::default(),
            };
            sink.log(
                Status::Error,
                "logStatusError",
                &format!("fmi2Instantiate: {message}"),
            );
        }
    };
    ffi::guard_reporting(std::ptr::null_mut(), report_panic, || {
        // SAFETY: a NUL-terminated string or null, per the standard.
        let name = unsafe { string(instance_name) }.map(|s| s.into_owned());
        let sink_name = ffi::c_string(name.as_deref().unwrap_or(""));
        let report = |message: &str| {
            if let Some(logger) = logger {
                let sink = Fmi2Sink {
                    logger,
                    environment,
                    instance_name: sink_name.clone(),
                };
                sink.log(
                    Status::Error,
                    "logStatusError",
                    &format!("fmi2Instantiate: {message}"),
                );
            }
        };
        let Some(name) = name else {
            report("instanceName is null");
            return std::ptr::null_mut();
        };
        if fmu_type != FMI2_CO_SIMULATION && fmu_type != FMI2_MODEL_EXCHANGE {
            report(&format!(
                "fmuType = {fmu_type} is neither fmi2ModelExchange = 0 nor fmi2CoSimulation = 1"
            ));
            return std::ptr::null_mut();
        }
        if fmu_type == FMI2_MODEL_EXCHANGE && !I::PROVIDES_MODEL_EXCHANGE {
            report(&format!(
                "fmuType = fmi2ModelExchange, but {} supports Co-Simulation only (no <ModelExchange> element)",
                I::MODEL_IDENTIFIER
            ));
            return std::ptr::null_mut();
        }
        // SAFETY: a NUL-terminated string or null, per the standard.
        let guid = unsafe { string(fmu_guid) };
        let expected = I::instantiation_token();
        if guid.as_deref() != Some(expected) {
            report(&format!(
                "GUID {} does not match this binary's {expected}: the modelDescription.xml and the binary are from different builds",
                guid.as_deref().unwrap_or("(null)")
            ));
            return std::ptr::null_mut();
        }
        let sink = logger.map(|logger| {
            Box::new(Fmi2Sink {
                logger,
                environment,
                instance_name: sink_name.clone(),
            }) as Box<dyn LogSink>
        });
        let mut instance = I::new(&name, sink, logging_on != FMI2_FALSE, true);
        if fmu_type == FMI2_MODEL_EXCHANGE {
            instance = instance.for_model_exchange();
        }
        Component::<I>::into_handle(Api::Fmi2, instance)
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe extern "C" fn fmi2FreeInstance<I: FmiInstance>(c: Fmi2Component) {
    // SAFETY: forwarded contract; a foreign or null pointer is ignored.
    ffi::guard((), || unsafe { ffi::free_component::<I>(c, Api::Fmi2) });
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2SetDebugLogging<I: FmiInstance>(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n_categories: usize,
    categories: *const *const c_char,
) -> Fmi2Status {
    let body = |component: &mut Component<I>| {
        let instance = &mut component.instance;
        // SAFETY: `n_categories` pointers per the standard; null is checked.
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
        instance.set_debug_logging(logging_on != FMI2_FALSE, &names)
    };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 2.0 contract and are checked before use.
    unsafe { call::<I>(c, "fmi2SetDebugLogging", ANY, body) }
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe extern "C" fn fmi2SetupExperiment<I: FmiInstance>(
    c: Fmi2Component,
    tolerance_defined: Fmi2Boolean,
    tolerance: f64,
    start_time: f64,
    stop_time_defined: Fmi2Boolean,
    stop_time: f64,
) -> Fmi2Status {
    let body = |component: &mut Component<I>| {
        component.instance.setup_experiment(
            (tolerance_defined != FMI2_FALSE).then_some(tolerance),
            start_time,
            (stop_time_defined != FMI2_FALSE).then_some(stop_time),
        )
    };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 2.0 contract and are checked before use.
    unsafe { call::<I>(c, "fmi2SetupExperiment", ModeSet::of(&[Inst]), body) }
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe extern "C" fn fmi2EnterInitializationMode<I: FmiInstance>(
    c: Fmi2Component,
) -> Fmi2Status {
    // SAFETY: checked by `call`.
    unsafe {
        call::<I>(
            c,
            "fmi2EnterInitializationMode",
            ModeSet::of(&[Inst]),
            |component| component.instance.enter_initialization_mode(),
        )
    }
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe extern "C" fn fmi2ExitInitializationMode<I: FmiInstance>(
    c: Fmi2Component,
) -> Fmi2Status {
    // SAFETY: checked by `call`.
    unsafe {
        call::<I>(
            c,
            "fmi2ExitInitializationMode",
            ModeSet::of(&[Init]),
            |component| component.instance.exit_initialization_mode(),
        )
    }
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe extern "C" fn fmi2Terminate<I: FmiInstance>(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: checked by `call`.
    unsafe {
        call::<I>(
            c,
            "fmi2Terminate",
            ModeSet::of(&[Cmpl, Fail, Evt, Cont]),
            |component| component.instance.terminate(),
        )
    }
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe extern "C" fn fmi2Reset<I: FmiInstance>(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: checked by `call`.
    unsafe { call::<I>(c, "fmi2Reset", ANY, |component| component.instance.reset()) }
}

/// Shared body of the typed getters.
///
/// # Safety
/// `vr` and `value` point to `nvr` elements or are null (checked).
unsafe fn get_values<I: FmiInstance, T: Copy>(
    c: Fmi2Component,
    function: &'static str,
    access: Access,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    convert: impl Fn(f64) -> T,
) -> Fmi2Status {
    let body = |component: &mut Component<I>| {
        let instance = &mut component.instance;
        // SAFETY: `nvr` elements per the standard; null/misalignment checked.
        let (Some(vrs), Some(out)) = (unsafe { slice(vr, nvr) }, unsafe { slice_mut(value, nvr) })
        else {
            return bad_pointer(instance, "vr or value");
        };
        instance.get(vrs, access, out, convert)
    };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 2.0 contract and are checked before use.
    unsafe { call::<I>(c, function, GETTERS, body) }
}

/// Shared body of the typed setters.
///
/// # Safety
/// `vr` and `value` point to `nvr` elements or are null (checked).
unsafe fn set_values<I: FmiInstance, T: Copy>(
    c: Fmi2Component,
    function: &'static str,
    access: Access,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const T,
    convert: impl Fn(T) -> f64,
) -> Fmi2Status {
    let body = |component: &mut Component<I>| {
        let instance = &mut component.instance;
        // SAFETY: `nvr` elements per the standard; null/misalignment checked.
        let (Some(vrs), Some(values)) = (unsafe { slice(vr, nvr) }, unsafe { slice(value, nvr) })
        else {
            return bad_pointer(instance, "vr or value");
        };
        let values: Vec<f64> = values.iter().map(|&v| convert(v)).collect();
        instance.set(vrs, access, &values)
    };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 2.0 contract and are checked before use.
    unsafe { call::<I>(c, function, SETTERS, body) }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2GetReal<I: FmiInstance>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut f64,
) -> Fmi2Status {
    // SAFETY: forwarded.
    unsafe { get_values::<I, _>(c, "fmi2GetReal", Access::Real, vr, nvr, value, |v| v) }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2GetInteger<I: FmiInstance>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut c_int,
) -> Fmi2Status {
    // SAFETY: forwarded.
    unsafe {
        get_values::<I, _>(
            c,
            "fmi2GetInteger",
            Access::Fmi2Integer,
            vr,
            nvr,
            value,
            |v| v as c_int,
        )
    }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2GetBoolean<I: FmiInstance>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: forwarded.
    unsafe {
        get_values::<I, _>(c, "fmi2GetBoolean", Access::Boolean, vr, nvr, value, |v| {
            if v != 0.0 {
                FMI2_TRUE
            } else {
                FMI2_FALSE
            }
        })
    }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2GetString<I: FmiInstance>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    _value: *mut *const c_char,
) -> Fmi2Status {
    // SAFETY: checked by `call`.
    unsafe {
        call::<I>(c, "fmi2GetString", GETTERS, |component| {
            no_strings(&mut component.instance, vr, nvr)
        })
    }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2SetReal<I: FmiInstance>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const f64,
) -> Fmi2Status {
    // SAFETY: forwarded.
    unsafe { set_values::<I, _>(c, "fmi2SetReal", Access::Real, vr, nvr, value, |v| v) }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2SetInteger<I: FmiInstance>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const c_int,
) -> Fmi2Status {
    // SAFETY: forwarded.
    unsafe {
        set_values::<I, _>(
            c,
            "fmi2SetInteger",
            Access::Fmi2Integer,
            vr,
            nvr,
            value,
            f64::from,
        )
    }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2SetBoolean<I: FmiInstance>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: forwarded.
    unsafe {
        set_values::<I, _>(c, "fmi2SetBoolean", Access::Boolean, vr, nvr, value, |v| {
            if v != FMI2_FALSE {
                1.0
            } else {
                0.0
            }
        })
    }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2SetString<I: FmiInstance>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    _value: *const *const c_char,
) -> Fmi2Status {
    // SAFETY: checked by `call`.
    unsafe {
        call::<I>(c, "fmi2SetString", SETTERS, |component| {
            no_strings(&mut component.instance, vr, nvr)
        })
    }
}

/// There are no String variables: any value reference is unknown.
///
/// # Safety
/// `vr` points to `nvr` elements or is null (checked).
unsafe fn no_strings<I: FmiInstance>(
    instance: &mut I,
    vr: *const Fmi2ValueReference,
    nvr: usize,
) -> Status {
    // SAFETY: `nvr` elements per the standard; null checked.
    match unsafe { slice(vr, nvr) } {
        Some([]) => Status::Ok,
        Some(vrs) => instance.fail(&format!(
            "value reference {} is not a String variable (this FMU has none)",
            vrs[0]
        )),
        None => bad_pointer(instance, "vr"),
    }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2GetFMUstate<I: FmiInstance>(
    c: Fmi2Component,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    // SAFETY: the standard makes `state` a readable and writable handle pointer (checked for null).
    let body = |component: &mut Component<I>| unsafe { component.get_fmu_state(state) };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 2.0 contract and are checked before use.
    unsafe { call::<I>(c, "fmi2GetFMUstate", ANY, body) }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2SetFMUstate<I: FmiInstance>(
    c: Fmi2Component,
    state: Fmi2FmuState,
) -> Fmi2Status {
    let body = |component: &mut Component<I>| component.set_fmu_state(state);
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 2.0 contract and are checked before use.
    unsafe { call::<I>(c, "fmi2SetFMUstate", ANY, body) }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2FreeFMUstate<I: FmiInstance>(
    c: Fmi2Component,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    // SAFETY: the standard makes `state` a readable and writable handle pointer (checked for null).
    let body = |component: &mut Component<I>| unsafe { component.free_fmu_state(state) };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 2.0 contract and are checked before use.
    unsafe { call::<I>(c, "fmi2FreeFMUstate", ANY, body) }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2SerializedFMUstateSize<I: FmiInstance>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    // SAFETY: the standard makes `size` a writable size_t (checked for null).
    let body =
        |component: &mut Component<I>| unsafe { component.serialized_fmu_state_size(state, size) };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 2.0 contract and are checked before use.
    unsafe { call::<I>(c, "fmi2SerializedFMUstateSize", ANY, body) }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2SerializeFMUstate<I: FmiInstance>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    serialized: *mut u8,
    size: usize,
) -> Fmi2Status {
    // SAFETY: the standard makes the buffer `size` writable bytes (checked for null).
    let body = |component: &mut Component<I>| unsafe {
        component.serialize_fmu_state(state, serialized, size, "fmi2SerializedFMUstateSize")
    };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 2.0 contract and are checked before use.
    unsafe { call::<I>(c, "fmi2SerializeFMUstate", ANY, body) }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2DeSerializeFMUstate<I: FmiInstance>(
    c: Fmi2Component,
    serialized: *const u8,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    // SAFETY: the standard makes the buffer `size` readable bytes and `state` a handle pointer (checked).
    let body = |component: &mut Component<I>| unsafe {
        component.deserialize_fmu_state(serialized, size, state)
    };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 2.0 contract and are checked before use.
    unsafe { call::<I>(c, "fmi2DeSerializeFMUstate", ANY, body) }
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe extern "C" fn fmi2GetDirectionalDerivative<I: FmiInstance>(
    c: Fmi2Component,
    v_unknown_ref: *const Fmi2ValueReference,
    n_unknown: usize,
    v_known_ref: *const Fmi2ValueReference,
    n_known: usize,
    dv_known: *const f64,
    dv_unknown: *mut f64,
) -> Fmi2Status {
    let body = |component: &mut Component<I>| {
        let instance = &mut component.instance;
        // SAFETY: array lengths per the standard; null/misalignment checked.
        let (Some(unknowns), Some(knowns), Some(seed), Some(out)) = (
            unsafe { slice(v_unknown_ref, n_unknown) },
            unsafe { slice(v_known_ref, n_known) },
            unsafe { slice(dv_known, n_known) },
            unsafe { slice_mut(dv_unknown, n_unknown) },
        ) else {
            return bad_pointer(instance, "vUnknown_ref, vKnown_ref, dvKnown or dvUnknown");
        };
        match instance.partial_derivatives(unknowns, knowns) {
            Ok(matrix) => {
                for (i, slot) in out.iter_mut().enumerate() {
                    let row = &matrix[i * knowns.len()..(i + 1) * knowns.len()];
                    *slot = row.iter().zip(seed).map(|(a, b)| a * b).sum();
                }
                Status::Ok
            }
            Err(status) => status,
        }
    };
    let allowed = ModeSet::of(&[Init, Cmpl, Fail, Evt, Cont, Term, Err_]);
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 2.0 contract and are checked before use.
    unsafe { call::<I>(c, "fmi2GetDirectionalDerivative", allowed, body) }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2SetRealInputDerivatives<I: FmiInstance>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    order: *const c_int,
    value: *const f64,
) -> Fmi2Status {
    let body = |component: &mut Component<I>| {
        // SAFETY: `nvr` elements each per the standard; null checked.
        let (Some(vrs), Some(orders), Some(values)) = (
            unsafe { slice(vr, nvr) },
            unsafe { slice(order, nvr) },
            unsafe { slice(value, nvr) },
        ) else {
            return bad_pointer(&mut component.instance, "vr, order or value");
        };
        component
            .instance
            .set_input_derivatives(vrs, orders, values)
    };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 2.0 contract and are checked before use.
    unsafe { call::<I>(c, "fmi2SetRealInputDerivatives", SETTERS, body) }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives<I: FmiInstance>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    order: *const c_int,
    value: *mut f64,
) -> Fmi2Status {
    let body = |component: &mut Component<I>| {
        // SAFETY: `nvr` elements each per the standard; null checked.
        let (Some(vrs), Some(orders), Some(out)) = (
            unsafe { slice(vr, nvr) },
            unsafe { slice(order, nvr) },
            unsafe { slice_mut(value, nvr) },
        ) else {
            return bad_pointer(&mut component.instance, "vr, order or value");
        };
        component.instance.get_output_derivatives(vrs, orders, out)
    };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 2.0 contract and are checked before use.
    unsafe { call::<I>(c, "fmi2GetRealOutputDerivatives", OUTPUT_DERIVATIVES, body) }
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe extern "C" fn fmi2DoStep<I: FmiInstance>(
    c: Fmi2Component,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior: Fmi2Boolean,
) -> Fmi2Status {
    // `move`: the closures take the arguments in registers, not from the stack.
    let body = move |component: &mut Component<I>| {
        component
            .instance
            .do_step(
                current_communication_point,
                communication_step_size,
                DiscardPolicy::KeepPartialStep,
            )
            .status
    };
    let quick = move |component: &mut Component<I>| {
        component
            .instance
            .quick_step(current_communication_point, communication_step_size)
            .map(|_| Status::Ok)
    };
    // SAFETY: `c` is checked by `with_component_quick`; there are no other pointers.
    to_c(unsafe {
        ffi::with_component_quick(
            c,
            Api::Fmi2,
            "fmi2DoStep",
            ModeSet::of(&[Cmpl]),
            quick,
            body,
        )
    })
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe extern "C" fn fmi2CancelStep<I: FmiInstance>(c: Fmi2Component) -> Fmi2Status {
    // Only valid after fmi2DoStep returned fmi2Pending, which this synchronous FMU never does.
    // SAFETY: checked by `call`.
    unsafe { call::<I>(c, "fmi2CancelStep", ModeSet::of(&[]), |_| Status::Error) }
}

const FMI2_DO_STEP_STATUS: c_int = 0;
const FMI2_PENDING_STATUS: c_int = 1;
const FMI2_LAST_SUCCESSFUL_TIME: c_int = 2;
const FMI2_TERMINATED: c_int = 3;

fn status_kind_name(kind: c_int) -> String {
    match kind {
        FMI2_DO_STEP_STATUS => "fmi2DoStepStatus".into(),
        FMI2_PENDING_STATUS => "fmi2PendingStatus".into(),
        FMI2_LAST_SUCCESSFUL_TIME => "fmi2LastSuccessfulTime".into(),
        FMI2_TERMINATED => "fmi2Terminated".into(),
        other => format!("status kind {other}"),
    }
}

/// A status the FMU cannot give: Discard, as the standard prescribes, with a reason.
fn status_not_available<I: FmiInstance>(instance: &mut I, kind: c_int, function: &str) -> Status {
    instance.log(
        Status::Discard,
        crate::logging::LogCategory::StatusDiscard,
        &format!(
            "{} is not available through {function} (this FMU runs synchronously)",
            status_kind_name(kind)
        ),
    );
    Status::Discard
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2GetStatus<I: FmiInstance>(
    c: Fmi2Component,
    kind: c_int,
    _value: *mut Fmi2Status,
) -> Fmi2Status {
    // SAFETY: checked by `call`.
    unsafe {
        call::<I>(c, "fmi2GetStatus", STATUS_GETTERS, |component| {
            status_not_available(&mut component.instance, kind, "fmi2GetStatus")
        })
    }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2GetRealStatus<I: FmiInstance>(
    c: Fmi2Component,
    kind: c_int,
    value: *mut f64,
) -> Fmi2Status {
    let body = |component: &mut Component<I>| {
        if kind != FMI2_LAST_SUCCESSFUL_TIME {
            return status_not_available(&mut component.instance, kind, "fmi2GetRealStatus");
        }
        if !writable(value) {
            return bad_pointer(&mut component.instance, "value");
        }
        // SAFETY: non-null, per the standard a writable fmi2Real.
        unsafe { *value = component.instance.last_successful_time() };
        Status::Ok
    };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 2.0 contract and are checked before use.
    unsafe { call::<I>(c, "fmi2GetRealStatus", STATUS_GETTERS, body) }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2GetIntegerStatus<I: FmiInstance>(
    c: Fmi2Component,
    kind: c_int,
    _value: *mut c_int,
) -> Fmi2Status {
    // SAFETY: checked by `call`.
    unsafe {
        call::<I>(c, "fmi2GetIntegerStatus", STATUS_GETTERS, |component| {
            status_not_available(&mut component.instance, kind, "fmi2GetIntegerStatus")
        })
    }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2GetBooleanStatus<I: FmiInstance>(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    let body = |component: &mut Component<I>| {
        if kind != FMI2_TERMINATED {
            return status_not_available(&mut component.instance, kind, "fmi2GetBooleanStatus");
        }
        if !writable(value) {
            return bad_pointer(&mut component.instance, "value");
        }
        // After leaving the mechanism's range the FMU cannot go on from its own state,
        // so it asks to terminate (masters that saved a state restore it instead).
        // SAFETY: non-null, per the standard a writable fmi2Boolean.
        unsafe {
            *value = if component.instance.wants_termination() {
                FMI2_TRUE
            } else {
                FMI2_FALSE
            }
        };
        Status::Ok
    };
    // SAFETY: `c` is checked by `call`; the other pointers follow the FMI 2.0 contract and are checked before use.
    unsafe { call::<I>(c, "fmi2GetBooleanStatus", STATUS_GETTERS, body) }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2GetStringStatus<I: FmiInstance>(
    c: Fmi2Component,
    kind: c_int,
    _value: *mut *const c_char,
) -> Fmi2Status {
    // SAFETY: checked by `call`.
    unsafe {
        call::<I>(c, "fmi2GetStringStatus", STATUS_GETTERS, |component| {
            status_not_available(&mut component.instance, kind, "fmi2GetStringStatus")
        })
    }
}

/// `fmi2EventInfo`.
#[repr(C)]
pub struct Fmi2EventInfo {
    new_discrete_states_needed: Fmi2Boolean,
    terminate_simulation: Fmi2Boolean,
    nominals_of_continuous_states_changed: Fmi2Boolean,
    values_of_continuous_states_changed: Fmi2Boolean,
    next_event_time_defined: Fmi2Boolean,
    next_event_time: f64,
}

const MODEL_EXCHANGE_ONLY: &str =
    "a Model Exchange function, but this instance was instantiated for Co-Simulation (fmuType = fmi2CoSimulation)";

/// Runs a Model Exchange function: an instance instantiated for
/// Co-Simulation gets an Error saying so, whatever its mode; otherwise the
/// mode must be in `allowed`.
///
/// # Safety
/// As for [`call`].
unsafe fn call_model_exchange<I: FmiInstance>(
    c: Fmi2Component,
    function: &'static str,
    allowed: ModeSet,
    body: impl FnOnce(&mut Component<I>) -> Status,
) -> Fmi2Status {
    let checked = |component: &mut Component<I>| {
        if !component.instance.is_model_exchange() {
            return component.instance.fail(MODEL_EXCHANGE_ONLY);
        }
        if let Err(status) = component.instance.check_mode(allowed) {
            return status;
        }
        body(component)
    };
    // SAFETY: forwarded contract.
    unsafe { call::<I>(c, function, ANY, checked) }
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe extern "C" fn fmi2EnterEventMode<I: FmiInstance>(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: checked by `call_model_exchange`.
    unsafe {
        call_model_exchange::<I>(
            c,
            "fmi2EnterEventMode",
            ModeSet::of(&[Evt, Cont]),
            |component| component.instance.enter_event_mode(),
        )
    }
}

/// No discrete states and no time events: every flag is false.
///
/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2NewDiscreteStates<I: FmiInstance>(
    c: Fmi2Component,
    event_info: *mut Fmi2EventInfo,
) -> Fmi2Status {
    let body = |component: &mut Component<I>| {
        if !writable(event_info) {
            return bad_pointer(&mut component.instance, "fmi2EventInfo");
        }
        // SAFETY: checked non-null and aligned; the importer provides the struct.
        unsafe {
            event_info.write(Fmi2EventInfo {
                new_discrete_states_needed: FMI2_FALSE,
                terminate_simulation: FMI2_FALSE,
                nominals_of_continuous_states_changed: FMI2_FALSE,
                values_of_continuous_states_changed: FMI2_FALSE,
                next_event_time_defined: FMI2_FALSE,
                next_event_time: 0.0,
            });
        }
        Status::Ok
    };
    // SAFETY: `c` is checked by `call_model_exchange`; `event_info` is checked before use.
    unsafe { call_model_exchange::<I>(c, "fmi2NewDiscreteStates", ModeSet::of(&[Evt]), body) }
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode<I: FmiInstance>(
    c: Fmi2Component,
) -> Fmi2Status {
    // SAFETY: checked by `call_model_exchange`.
    unsafe {
        call_model_exchange::<I>(
            c,
            "fmi2EnterContinuousTimeMode",
            ModeSet::of(&[Evt]),
            |component| component.instance.enter_continuous_time_mode(),
        )
    }
}

/// No step events: never asks for Event Mode or termination.
///
/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2CompletedIntegratorStep<I: FmiInstance>(
    c: Fmi2Component,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
    enter_event_mode: *mut Fmi2Boolean,
    terminate_simulation: *mut Fmi2Boolean,
) -> Fmi2Status {
    let body = |component: &mut Component<I>| {
        if !(writable(enter_event_mode) && writable(terminate_simulation)) {
            return bad_pointer(
                &mut component.instance,
                "enterEventMode or terminateSimulation",
            );
        }
        // SAFETY: both checked non-null and aligned.
        unsafe {
            enter_event_mode.write(FMI2_FALSE);
            terminate_simulation.write(FMI2_FALSE);
        }
        Status::Ok
    };
    // SAFETY: `c` is checked by `call_model_exchange`; the pointers are checked before use.
    unsafe {
        call_model_exchange::<I>(c, "fmi2CompletedIntegratorStep", ModeSet::of(&[Cont]), body)
    }
}

/// # Safety
/// `c` null or from `fmi2Instantiate`.
pub unsafe extern "C" fn fmi2SetTime<I: FmiInstance>(c: Fmi2Component, time: f64) -> Fmi2Status {
    // SAFETY: checked by `call_model_exchange`.
    unsafe {
        call_model_exchange::<I>(c, "fmi2SetTime", ModeSet::of(&[Evt, Cont]), |component| {
            component.instance.set_time(time)
        })
    }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2SetContinuousStates<I: FmiInstance>(
    c: Fmi2Component,
    x: *const f64,
    nx: usize,
) -> Fmi2Status {
    let body = |component: &mut Component<I>| {
        // SAFETY: `nx` elements per the standard; null/misalignment checked.
        let Some(states) = (unsafe { slice(x, nx) }) else {
            return bad_pointer(&mut component.instance, "x");
        };
        component.instance.set_continuous_states(states)
    };
    // SAFETY: `c` is checked by `call_model_exchange`; `x` is checked before use.
    unsafe { call_model_exchange::<I>(c, "fmi2SetContinuousStates", ModeSet::of(&[Cont]), body) }
}

/// Readers of the continuous-state vectors share their modes.
const STATE_READERS: ModeSet = ModeSet::of(&[Init, Evt, Cont, Term, Err_]);

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2GetDerivatives<I: FmiInstance>(
    c: Fmi2Component,
    derivatives: *mut f64,
    nx: usize,
) -> Fmi2Status {
    let body = |component: &mut Component<I>| {
        // SAFETY: `nx` elements per the standard; null/misalignment checked.
        let Some(out) = (unsafe { slice_mut(derivatives, nx) }) else {
            return bad_pointer(&mut component.instance, "derivatives");
        };
        component.instance.get_derivatives(out)
    };
    // SAFETY: `c` is checked by `call_model_exchange`; `derivatives` is checked before use.
    unsafe { call_model_exchange::<I>(c, "fmi2GetDerivatives", STATE_READERS, body) }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2GetEventIndicators<I: FmiInstance>(
    c: Fmi2Component,
    _event_indicators: *mut f64,
    ni: usize,
) -> Fmi2Status {
    // No indicators: the array (possibly NULL for ni = 0) is never touched.
    // SAFETY: checked by `call_model_exchange`.
    unsafe {
        call_model_exchange::<I>(c, "fmi2GetEventIndicators", STATE_READERS, |component| {
            component.instance.check_event_indicator_count(ni)
        })
    }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2GetContinuousStates<I: FmiInstance>(
    c: Fmi2Component,
    x: *mut f64,
    nx: usize,
) -> Fmi2Status {
    let body = |component: &mut Component<I>| {
        // SAFETY: `nx` elements per the standard; null/misalignment checked.
        let Some(out) = (unsafe { slice_mut(x, nx) }) else {
            return bad_pointer(&mut component.instance, "x");
        };
        component.instance.get_continuous_states(out)
    };
    // SAFETY: `c` is checked by `call_model_exchange`; `x` is checked before use.
    unsafe { call_model_exchange::<I>(c, "fmi2GetContinuousStates", STATE_READERS, body) }
}

/// # Safety
/// Pointers as the FMI 2.0 standard specifies.
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates<I: FmiInstance>(
    c: Fmi2Component,
    x_nominal: *mut f64,
    nx: usize,
) -> Fmi2Status {
    let body = |component: &mut Component<I>| {
        // SAFETY: `nx` elements per the standard; null/misalignment checked.
        let Some(out) = (unsafe { slice_mut(x_nominal, nx) }) else {
            return bad_pointer(&mut component.instance, "x_nominal");
        };
        component.instance.get_nominals(out)
    };
    let allowed = ModeSet::of(&[Inst, Init, Evt, Cont, Term, Err_]);
    // SAFETY: `c` is checked by `call_model_exchange`; `x_nominal` is checked before use.
    unsafe { call_model_exchange::<I>(c, "fmi2GetNominalsOfContinuousStates", allowed, body) }
}

// ---- export macro: generated from the functions above by
// scripts/gen-export-macros.py (rerun it after adding or changing an export;
// the panic-guard test calls every exported symbol)

/// Exports the 44 FMI 2.0 functions for `$instance` (a type
/// implementing [`FmiInstance`](crate::fmi::FmiInstance)) as unmangled C
/// symbols. Invoke it once, at the top level of a module, in the crate that
/// builds the FMU's cdylib.
#[macro_export]
macro_rules! export_fmi2 {
    ($instance:ty) => {
        /// `fmi2GetTypesPlatform` (the same for every model).
        #[no_mangle]
        pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
            $crate::fmi::fmi2::fmi2GetTypesPlatform()
        }
        /// `fmi2GetVersion` (the same for every model).
        #[no_mangle]
        pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
            $crate::fmi::fmi2::fmi2GetVersion()
        }
        /// `fmi2Instantiate` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2Instantiate(
            instance_name: *const ::std::ffi::c_char,
            fmu_type: ::std::ffi::c_int,
            fmu_guid: *const ::std::ffi::c_char,
            _fmu_resource_location: *const ::std::ffi::c_char,
            functions: *const $crate::fmi::fmi2::Fmi2CallbackFunctions,
            _visible: $crate::fmi::fmi2::Fmi2Boolean,
            logging_on: $crate::fmi::fmi2::Fmi2Boolean,
        ) -> $crate::fmi::fmi2::Fmi2Component {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi2::fmi2Instantiate::<$instance>(
                    instance_name,
                    fmu_type,
                    fmu_guid,
                    _fmu_resource_location,
                    functions,
                    _visible,
                    logging_on,
                )
            }
        }
        /// `fmi2FreeInstance` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2FreeInstance(c: $crate::fmi::fmi2::Fmi2Component) {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2FreeInstance::<$instance>(c) }
        }
        /// `fmi2SetDebugLogging` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SetDebugLogging(
            c: $crate::fmi::fmi2::Fmi2Component,
            logging_on: $crate::fmi::fmi2::Fmi2Boolean,
            n_categories: usize,
            categories: *const *const ::std::ffi::c_char,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi2::fmi2SetDebugLogging::<$instance>(
                    c,
                    logging_on,
                    n_categories,
                    categories,
                )
            }
        }
        /// `fmi2SetupExperiment` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SetupExperiment(
            c: $crate::fmi::fmi2::Fmi2Component,
            tolerance_defined: $crate::fmi::fmi2::Fmi2Boolean,
            tolerance: f64,
            start_time: f64,
            stop_time_defined: $crate::fmi::fmi2::Fmi2Boolean,
            stop_time: f64,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi2::fmi2SetupExperiment::<$instance>(
                    c,
                    tolerance_defined,
                    tolerance,
                    start_time,
                    stop_time_defined,
                    stop_time,
                )
            }
        }
        /// `fmi2EnterInitializationMode` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2EnterInitializationMode(
            c: $crate::fmi::fmi2::Fmi2Component,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2EnterInitializationMode::<$instance>(c) }
        }
        /// `fmi2ExitInitializationMode` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2ExitInitializationMode(
            c: $crate::fmi::fmi2::Fmi2Component,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2ExitInitializationMode::<$instance>(c) }
        }
        /// `fmi2Terminate` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2Terminate(
            c: $crate::fmi::fmi2::Fmi2Component,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2Terminate::<$instance>(c) }
        }
        /// `fmi2Reset` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2Reset(
            c: $crate::fmi::fmi2::Fmi2Component,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2Reset::<$instance>(c) }
        }
        /// `fmi2GetReal` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetReal(
            c: $crate::fmi::fmi2::Fmi2Component,
            vr: *const $crate::fmi::fmi2::Fmi2ValueReference,
            nvr: usize,
            value: *mut f64,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2GetReal::<$instance>(c, vr, nvr, value) }
        }
        /// `fmi2GetInteger` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetInteger(
            c: $crate::fmi::fmi2::Fmi2Component,
            vr: *const $crate::fmi::fmi2::Fmi2ValueReference,
            nvr: usize,
            value: *mut ::std::ffi::c_int,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2GetInteger::<$instance>(c, vr, nvr, value) }
        }
        /// `fmi2GetBoolean` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetBoolean(
            c: $crate::fmi::fmi2::Fmi2Component,
            vr: *const $crate::fmi::fmi2::Fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::fmi::fmi2::Fmi2Boolean,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2GetBoolean::<$instance>(c, vr, nvr, value) }
        }
        /// `fmi2GetString` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetString(
            c: $crate::fmi::fmi2::Fmi2Component,
            vr: *const $crate::fmi::fmi2::Fmi2ValueReference,
            nvr: usize,
            _value: *mut *const ::std::ffi::c_char,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2GetString::<$instance>(c, vr, nvr, _value) }
        }
        /// `fmi2SetReal` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SetReal(
            c: $crate::fmi::fmi2::Fmi2Component,
            vr: *const $crate::fmi::fmi2::Fmi2ValueReference,
            nvr: usize,
            value: *const f64,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2SetReal::<$instance>(c, vr, nvr, value) }
        }
        /// `fmi2SetInteger` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SetInteger(
            c: $crate::fmi::fmi2::Fmi2Component,
            vr: *const $crate::fmi::fmi2::Fmi2ValueReference,
            nvr: usize,
            value: *const ::std::ffi::c_int,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2SetInteger::<$instance>(c, vr, nvr, value) }
        }
        /// `fmi2SetBoolean` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SetBoolean(
            c: $crate::fmi::fmi2::Fmi2Component,
            vr: *const $crate::fmi::fmi2::Fmi2ValueReference,
            nvr: usize,
            value: *const $crate::fmi::fmi2::Fmi2Boolean,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2SetBoolean::<$instance>(c, vr, nvr, value) }
        }
        /// `fmi2SetString` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SetString(
            c: $crate::fmi::fmi2::Fmi2Component,
            vr: *const $crate::fmi::fmi2::Fmi2ValueReference,
            nvr: usize,
            _value: *const *const ::std::ffi::c_char,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2SetString::<$instance>(c, vr, nvr, _value) }
        }
        /// `fmi2GetFMUstate` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetFMUstate(
            c: $crate::fmi::fmi2::Fmi2Component,
            state: *mut $crate::fmi::fmi2::Fmi2FmuState,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2GetFMUstate::<$instance>(c, state) }
        }
        /// `fmi2SetFMUstate` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SetFMUstate(
            c: $crate::fmi::fmi2::Fmi2Component,
            state: $crate::fmi::fmi2::Fmi2FmuState,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2SetFMUstate::<$instance>(c, state) }
        }
        /// `fmi2FreeFMUstate` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2FreeFMUstate(
            c: $crate::fmi::fmi2::Fmi2Component,
            state: *mut $crate::fmi::fmi2::Fmi2FmuState,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2FreeFMUstate::<$instance>(c, state) }
        }
        /// `fmi2SerializedFMUstateSize` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
            c: $crate::fmi::fmi2::Fmi2Component,
            state: $crate::fmi::fmi2::Fmi2FmuState,
            size: *mut usize,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2SerializedFMUstateSize::<$instance>(c, state, size) }
        }
        /// `fmi2SerializeFMUstate` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SerializeFMUstate(
            c: $crate::fmi::fmi2::Fmi2Component,
            state: $crate::fmi::fmi2::Fmi2FmuState,
            serialized: *mut u8,
            size: usize,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi2::fmi2SerializeFMUstate::<$instance>(c, state, serialized, size)
            }
        }
        /// `fmi2DeSerializeFMUstate` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
            c: $crate::fmi::fmi2::Fmi2Component,
            serialized: *const u8,
            size: usize,
            state: *mut $crate::fmi::fmi2::Fmi2FmuState,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi2::fmi2DeSerializeFMUstate::<$instance>(c, serialized, size, state)
            }
        }
        /// `fmi2GetDirectionalDerivative` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
            c: $crate::fmi::fmi2::Fmi2Component,
            v_unknown_ref: *const $crate::fmi::fmi2::Fmi2ValueReference,
            n_unknown: usize,
            v_known_ref: *const $crate::fmi::fmi2::Fmi2ValueReference,
            n_known: usize,
            dv_known: *const f64,
            dv_unknown: *mut f64,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi2::fmi2GetDirectionalDerivative::<$instance>(
                    c,
                    v_unknown_ref,
                    n_unknown,
                    v_known_ref,
                    n_known,
                    dv_known,
                    dv_unknown,
                )
            }
        }
        /// `fmi2SetRealInputDerivatives` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
            c: $crate::fmi::fmi2::Fmi2Component,
            vr: *const $crate::fmi::fmi2::Fmi2ValueReference,
            nvr: usize,
            order: *const ::std::ffi::c_int,
            value: *const f64,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi2::fmi2SetRealInputDerivatives::<$instance>(
                    c, vr, nvr, order, value,
                )
            }
        }
        /// `fmi2GetRealOutputDerivatives` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
            c: $crate::fmi::fmi2::Fmi2Component,
            vr: *const $crate::fmi::fmi2::Fmi2ValueReference,
            nvr: usize,
            order: *const ::std::ffi::c_int,
            value: *mut f64,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi2::fmi2GetRealOutputDerivatives::<$instance>(
                    c, vr, nvr, order, value,
                )
            }
        }
        /// `fmi2DoStep` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2DoStep(
            c: $crate::fmi::fmi2::Fmi2Component,
            current_communication_point: f64,
            communication_step_size: f64,
            _no_set_fmu_state_prior: $crate::fmi::fmi2::Fmi2Boolean,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi2::fmi2DoStep::<$instance>(
                    c,
                    current_communication_point,
                    communication_step_size,
                    _no_set_fmu_state_prior,
                )
            }
        }
        /// `fmi2CancelStep` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2CancelStep(
            c: $crate::fmi::fmi2::Fmi2Component,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2CancelStep::<$instance>(c) }
        }
        /// `fmi2GetStatus` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetStatus(
            c: $crate::fmi::fmi2::Fmi2Component,
            kind: ::std::ffi::c_int,
            _value: *mut $crate::fmi::fmi2::Fmi2Status,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2GetStatus::<$instance>(c, kind, _value) }
        }
        /// `fmi2GetRealStatus` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetRealStatus(
            c: $crate::fmi::fmi2::Fmi2Component,
            kind: ::std::ffi::c_int,
            value: *mut f64,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2GetRealStatus::<$instance>(c, kind, value) }
        }
        /// `fmi2GetIntegerStatus` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetIntegerStatus(
            c: $crate::fmi::fmi2::Fmi2Component,
            kind: ::std::ffi::c_int,
            _value: *mut ::std::ffi::c_int,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2GetIntegerStatus::<$instance>(c, kind, _value) }
        }
        /// `fmi2GetBooleanStatus` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetBooleanStatus(
            c: $crate::fmi::fmi2::Fmi2Component,
            kind: ::std::ffi::c_int,
            value: *mut $crate::fmi::fmi2::Fmi2Boolean,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2GetBooleanStatus::<$instance>(c, kind, value) }
        }
        /// `fmi2GetStringStatus` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetStringStatus(
            c: $crate::fmi::fmi2::Fmi2Component,
            kind: ::std::ffi::c_int,
            _value: *mut *const ::std::ffi::c_char,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2GetStringStatus::<$instance>(c, kind, _value) }
        }
        /// `fmi2EnterEventMode` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2EnterEventMode(
            c: $crate::fmi::fmi2::Fmi2Component,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2EnterEventMode::<$instance>(c) }
        }
        /// `fmi2NewDiscreteStates` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2NewDiscreteStates(
            c: $crate::fmi::fmi2::Fmi2Component,
            event_info: *mut $crate::fmi::fmi2::Fmi2EventInfo,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2NewDiscreteStates::<$instance>(c, event_info) }
        }
        /// `fmi2EnterContinuousTimeMode` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(
            c: $crate::fmi::fmi2::Fmi2Component,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2EnterContinuousTimeMode::<$instance>(c) }
        }
        /// `fmi2CompletedIntegratorStep` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
            c: $crate::fmi::fmi2::Fmi2Component,
            _no_set_fmu_state_prior_to_current_point: $crate::fmi::fmi2::Fmi2Boolean,
            enter_event_mode: *mut $crate::fmi::fmi2::Fmi2Boolean,
            terminate_simulation: *mut $crate::fmi::fmi2::Fmi2Boolean,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi2::fmi2CompletedIntegratorStep::<$instance>(
                    c,
                    _no_set_fmu_state_prior_to_current_point,
                    enter_event_mode,
                    terminate_simulation,
                )
            }
        }
        /// `fmi2SetTime` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SetTime(
            c: $crate::fmi::fmi2::Fmi2Component,
            time: f64,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2SetTime::<$instance>(c, time) }
        }
        /// `fmi2SetContinuousStates` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SetContinuousStates(
            c: $crate::fmi::fmi2::Fmi2Component,
            x: *const f64,
            nx: usize,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2SetContinuousStates::<$instance>(c, x, nx) }
        }
        /// `fmi2GetDerivatives` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetDerivatives(
            c: $crate::fmi::fmi2::Fmi2Component,
            derivatives: *mut f64,
            nx: usize,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2GetDerivatives::<$instance>(c, derivatives, nx) }
        }
        /// `fmi2GetEventIndicators` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetEventIndicators(
            c: $crate::fmi::fmi2::Fmi2Component,
            _event_indicators: *mut f64,
            ni: usize,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi2::fmi2GetEventIndicators::<$instance>(c, _event_indicators, ni)
            }
        }
        /// `fmi2GetContinuousStates` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetContinuousStates(
            c: $crate::fmi::fmi2::Fmi2Component,
            x: *mut f64,
            nx: usize,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe { $crate::fmi::fmi2::fmi2GetContinuousStates::<$instance>(c, x, nx) }
        }
        /// `fmi2GetNominalsOfContinuousStates` of this model (the generic layer does the work).
        ///
        /// # Safety
        /// Pointers as the FMI 2.0 standard specifies.
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
            c: $crate::fmi::fmi2::Fmi2Component,
            x_nominal: *mut f64,
            nx: usize,
        ) -> $crate::fmi::fmi2::Fmi2Status {
            // SAFETY: the importer's arguments are passed on unchanged; the generic layer checks them.
            unsafe {
                $crate::fmi::fmi2::fmi2GetNominalsOfContinuousStates::<$instance>(c, x_nominal, nx)
            }
        }
    };
}
