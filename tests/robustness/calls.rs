//! One valid call of every exported function that takes an instance, by
//! name: the state-machine matrix and the panic-guard test both go through it.

#![allow(dead_code)]

use crate::common::{Fmu, OK};
use coupled_isolator::variables::Var;
use coupled_isolator::{fmi2, fmi3};
use std::ffi::{c_char, c_void};
use std::ptr::{null, null_mut};

/// What a call needs besides the instance: an FMU state this instance handed
/// out, its serialization, the current time, and whether fixed parameters may
/// still be set (before the end of initialization).
pub struct Ctx {
    pub fmu: Fmu,
    pub state: *mut c_void,
    pub bytes: Vec<u8>,
    pub time: f64,
    pub fixed_settable: bool,
}

impl Ctx {
    /// Prepares the FMU state and its bytes in the instance's current mode
    /// (GetFMUstate and serialization are allowed in every mode).
    pub fn new(mut fmu: Fmu, time: f64, fixed_settable: bool) -> Self {
        let state = fmu.get_state();
        let bytes = fmu.serialize(state);
        Self {
            fmu,
            state,
            bytes,
            time,
            fixed_settable,
        }
    }
}

/// Calls `name` with valid arguments; `None` if `name` is not an exported
/// function taking an instance. FreeInstance returns `Some(OK)` (it has no status)
/// and nulls the handle so that the instance is not freed twice.
pub fn call(name: &str, x: &mut Ctx) -> Option<i32> {
    let c = x.fmu.c;
    let y = [Var::PlatformY.vr()];
    let input = [Var::BaseY.vr()];
    let tunable = [Var::Cy.vr()];
    let zero = [0.0f64];
    let one = [1.0f64];
    let order = [1i32];
    let integers = [Var::InputExtrapolationOrder.vr(), Var::SolverMethod.vr()];
    let integer_values = [2i32, 1];
    let extrapolation = [Var::InputExtrapolationOrder.vr()];
    let enumeration = [Var::SolverMethod.vr()];
    let boolean = [Var::StartAtEquilibrium.vr()];
    let n_fixed = usize::from(x.fixed_settable);
    let mut real = [f64::NAN; 2];
    let mut int = [-1i32; 2];
    let mut int64 = [-1i64; 2];
    let mut byte = [7u8; 2];
    let mut size = 0usize;
    let mut handle: *mut c_void = null_mut();
    let mut string: *const c_char = null();
    let mut buffer = vec![0u8; x.bytes.len()];
    let mut event_info = [0u8; 64];
    let (mut b1, mut b2, mut b3, mut b4, mut b5) = (false, false, false, false, false);
    let mut t = 0.0f64;
    let time = x.time;
    // SAFETY: `c` is a live instance of the version the name belongs to (or
    // null after FreeInstance, which every function accepts); every pointer
    // is a local array or slot with at least as many elements as its count
    // says, or null with a count of 0.
    let status = unsafe {
        match name {
            // FMI 2.0
            "fmi2SetDebugLogging" => fmi2::fmi2SetDebugLogging(c, 1, 0, null()),
            "fmi2SetupExperiment" => fmi2::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi2EnterInitializationMode" => fmi2::fmi2EnterInitializationMode(c),
            "fmi2ExitInitializationMode" => fmi2::fmi2ExitInitializationMode(c),
            "fmi2Terminate" => fmi2::fmi2Terminate(c),
            "fmi2Reset" => fmi2::fmi2Reset(c),
            "fmi2GetReal" => fmi2::fmi2GetReal(c, y.as_ptr(), 1, real.as_mut_ptr()),
            "fmi2GetInteger" => fmi2::fmi2GetInteger(c, integers.as_ptr(), 2, int.as_mut_ptr()),
            "fmi2GetBoolean" => fmi2::fmi2GetBoolean(c, boolean.as_ptr(), 1, int.as_mut_ptr()),
            "fmi2GetString" => fmi2::fmi2GetString(c, null(), 0, null_mut()),
            "fmi2SetReal" => fmi2::fmi2SetReal(c, tunable.as_ptr(), 1, zero.as_ptr()),
            "fmi2SetInteger" => {
                fmi2::fmi2SetInteger(c, integers.as_ptr(), 2 * n_fixed, integer_values.as_ptr())
            }
            "fmi2SetBoolean" => fmi2::fmi2SetBoolean(c, boolean.as_ptr(), n_fixed, [1].as_ptr()),
            "fmi2SetString" => fmi2::fmi2SetString(c, null(), 0, null()),
            "fmi2GetFMUstate" => fmi2::fmi2GetFMUstate(c, &mut handle),
            "fmi2SetFMUstate" => fmi2::fmi2SetFMUstate(c, x.state),
            "fmi2FreeFMUstate" => fmi2::fmi2FreeFMUstate(c, &mut x.state),
            "fmi2SerializedFMUstateSize" => fmi2::fmi2SerializedFMUstateSize(c, x.state, &mut size),
            "fmi2SerializeFMUstate" => {
                fmi2::fmi2SerializeFMUstate(c, x.state, buffer.as_mut_ptr(), buffer.len())
            }
            "fmi2DeSerializeFMUstate" => {
                fmi2::fmi2DeSerializeFMUstate(c, x.bytes.as_ptr(), x.bytes.len(), &mut handle)
            }
            "fmi2GetDirectionalDerivative" => fmi2::fmi2GetDirectionalDerivative(
                c,
                y.as_ptr(),
                1,
                input.as_ptr(),
                1,
                one.as_ptr(),
                real.as_mut_ptr(),
            ),
            "fmi2SetRealInputDerivatives" => fmi2::fmi2SetRealInputDerivatives(
                c,
                input.as_ptr(),
                1,
                order.as_ptr(),
                zero.as_ptr(),
            ),
            "fmi2GetRealOutputDerivatives" => fmi2::fmi2GetRealOutputDerivatives(
                c,
                y.as_ptr(),
                1,
                order.as_ptr(),
                real.as_mut_ptr(),
            ),
            "fmi2DoStep" => fmi2::fmi2DoStep(c, time, 1e-3, 0),
            "fmi2CancelStep" => fmi2::fmi2CancelStep(c),
            // fmi2DoStepStatus, fmi2LastSuccessfulTime, (none), fmi2Terminated, fmi2PendingStatus
            "fmi2GetStatus" => fmi2::fmi2GetStatus(c, 0, int.as_mut_ptr()),
            "fmi2GetRealStatus" => fmi2::fmi2GetRealStatus(c, 2, real.as_mut_ptr()),
            "fmi2GetIntegerStatus" => fmi2::fmi2GetIntegerStatus(c, 0, int.as_mut_ptr()),
            "fmi2GetBooleanStatus" => fmi2::fmi2GetBooleanStatus(c, 3, int.as_mut_ptr()),
            "fmi2GetStringStatus" => fmi2::fmi2GetStringStatus(c, 1, &mut string),
            "fmi2FreeInstance" => {
                fmi2::fmi2FreeInstance(c);
                x.fmu.c = null_mut();
                OK
            }
            "fmi2EnterEventMode" => fmi2::fmi2EnterEventMode(c),
            "fmi2NewDiscreteStates" => {
                fmi2::fmi2NewDiscreteStates(c, event_info.as_mut_ptr().cast())
            }
            "fmi2EnterContinuousTimeMode" => fmi2::fmi2EnterContinuousTimeMode(c),
            "fmi2CompletedIntegratorStep" => {
                fmi2::fmi2CompletedIntegratorStep(c, 1, int.as_mut_ptr(), int[1..].as_mut_ptr())
            }
            "fmi2SetTime" => fmi2::fmi2SetTime(c, 0.0),
            "fmi2SetContinuousStates" => fmi2::fmi2SetContinuousStates(c, null(), 0),
            "fmi2GetDerivatives" => fmi2::fmi2GetDerivatives(c, null_mut(), 0),
            "fmi2GetEventIndicators" => fmi2::fmi2GetEventIndicators(c, null_mut(), 0),
            "fmi2GetContinuousStates" => fmi2::fmi2GetContinuousStates(c, null_mut(), 0),
            "fmi2GetNominalsOfContinuousStates" => {
                fmi2::fmi2GetNominalsOfContinuousStates(c, null_mut(), 0)
            }

            // FMI 3.0
            "fmi3SetDebugLogging" => fmi3::fmi3SetDebugLogging(c, true, 0, null()),
            "fmi3EnterInitializationMode" => {
                fmi3::fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0)
            }
            "fmi3ExitInitializationMode" => fmi3::fmi3ExitInitializationMode(c),
            "fmi3EnterStepMode" => fmi3::fmi3EnterStepMode(c),
            "fmi3Terminate" => fmi3::fmi3Terminate(c),
            "fmi3Reset" => fmi3::fmi3Reset(c),
            "fmi3FreeInstance" => {
                fmi3::fmi3FreeInstance(c);
                x.fmu.c = null_mut();
                OK
            }
            "fmi3GetFloat64" => fmi3::fmi3GetFloat64(c, y.as_ptr(), 1, real.as_mut_ptr(), 1),
            "fmi3GetInt32" => fmi3::fmi3GetInt32(c, extrapolation.as_ptr(), 1, int.as_mut_ptr(), 1),
            "fmi3GetInt64" => fmi3::fmi3GetInt64(c, enumeration.as_ptr(), 1, int64.as_mut_ptr(), 1),
            "fmi3GetBoolean" => {
                fmi3::fmi3GetBoolean(c, boolean.as_ptr(), 1, byte.as_mut_ptr().cast(), 1)
            }
            "fmi3SetFloat64" => fmi3::fmi3SetFloat64(c, tunable.as_ptr(), 1, zero.as_ptr(), 1),
            "fmi3SetInt32" => {
                fmi3::fmi3SetInt32(c, extrapolation.as_ptr(), n_fixed, [2].as_ptr(), n_fixed)
            }
            "fmi3SetInt64" => {
                fmi3::fmi3SetInt64(c, enumeration.as_ptr(), n_fixed, [1].as_ptr(), n_fixed)
            }
            "fmi3SetBoolean" => {
                fmi3::fmi3SetBoolean(c, boolean.as_ptr(), n_fixed, [true].as_ptr(), n_fixed)
            }
            "fmi3GetFloat32" => fmi3::fmi3GetFloat32(c, null(), 0, null_mut(), 0),
            "fmi3GetInt8" => fmi3::fmi3GetInt8(c, null(), 0, null_mut(), 0),
            "fmi3GetUInt8" => fmi3::fmi3GetUInt8(c, null(), 0, null_mut(), 0),
            "fmi3GetInt16" => fmi3::fmi3GetInt16(c, null(), 0, null_mut(), 0),
            "fmi3GetUInt16" => fmi3::fmi3GetUInt16(c, null(), 0, null_mut(), 0),
            "fmi3GetUInt32" => fmi3::fmi3GetUInt32(c, null(), 0, null_mut(), 0),
            "fmi3GetUInt64" => fmi3::fmi3GetUInt64(c, null(), 0, null_mut(), 0),
            "fmi3GetString" => fmi3::fmi3GetString(c, null(), 0, null_mut(), 0),
            "fmi3GetBinary" => fmi3::fmi3GetBinary(c, null(), 0, null_mut(), null_mut(), 0),
            "fmi3GetClock" => fmi3::fmi3GetClock(c, null(), 0, null_mut()),
            "fmi3SetFloat32" => fmi3::fmi3SetFloat32(c, null(), 0, null(), 0),
            "fmi3SetInt8" => fmi3::fmi3SetInt8(c, null(), 0, null(), 0),
            "fmi3SetUInt8" => fmi3::fmi3SetUInt8(c, null(), 0, null(), 0),
            "fmi3SetInt16" => fmi3::fmi3SetInt16(c, null(), 0, null(), 0),
            "fmi3SetUInt16" => fmi3::fmi3SetUInt16(c, null(), 0, null(), 0),
            "fmi3SetUInt32" => fmi3::fmi3SetUInt32(c, null(), 0, null(), 0),
            "fmi3SetUInt64" => fmi3::fmi3SetUInt64(c, null(), 0, null(), 0),
            "fmi3SetString" => fmi3::fmi3SetString(c, null(), 0, null(), 0),
            "fmi3SetBinary" => fmi3::fmi3SetBinary(c, null(), 0, null(), null(), 0),
            "fmi3SetClock" => fmi3::fmi3SetClock(c, null(), 0, null()),
            "fmi3GetOutputDerivatives" => fmi3::fmi3GetOutputDerivatives(
                c,
                y.as_ptr(),
                1,
                order.as_ptr(),
                real.as_mut_ptr(),
                1,
            ),
            "fmi3DoStep" => {
                fmi3::fmi3DoStep(c, time, 1e-3, false, &mut b1, &mut b2, &mut b3, &mut t)
            }
            "fmi3GetFMUState" => fmi3::fmi3GetFMUState(c, &mut handle),
            "fmi3SetFMUState" => fmi3::fmi3SetFMUState(c, x.state),
            "fmi3FreeFMUState" => fmi3::fmi3FreeFMUState(c, &mut x.state),
            "fmi3SerializedFMUStateSize" => fmi3::fmi3SerializedFMUStateSize(c, x.state, &mut size),
            "fmi3SerializeFMUState" => {
                fmi3::fmi3SerializeFMUState(c, x.state, buffer.as_mut_ptr(), buffer.len())
            }
            "fmi3DeserializeFMUState" => {
                fmi3::fmi3DeserializeFMUState(c, x.bytes.as_ptr(), x.bytes.len(), &mut handle)
            }
            "fmi3EnterConfigurationMode" => fmi3::fmi3EnterConfigurationMode(c),
            "fmi3ExitConfigurationMode" => fmi3::fmi3ExitConfigurationMode(c),
            "fmi3GetNumberOfVariableDependencies" => {
                fmi3::fmi3GetNumberOfVariableDependencies(c, y[0], &mut size)
            }
            "fmi3GetVariableDependencies" => fmi3::fmi3GetVariableDependencies(
                c,
                y[0],
                null_mut(),
                null_mut(),
                null_mut(),
                null_mut(),
                0,
            ),
            "fmi3GetDirectionalDerivative" => fmi3::fmi3GetDirectionalDerivative(
                c,
                y.as_ptr(),
                1,
                input.as_ptr(),
                1,
                one.as_ptr(),
                1,
                real.as_mut_ptr(),
                1,
            ),
            "fmi3GetAdjointDerivative" => fmi3::fmi3GetAdjointDerivative(
                c,
                y.as_ptr(),
                1,
                input.as_ptr(),
                1,
                one.as_ptr(),
                1,
                real.as_mut_ptr(),
                1,
            ),
            "fmi3GetIntervalDecimal" => {
                fmi3::fmi3GetIntervalDecimal(c, null(), 0, null_mut(), null_mut())
            }
            "fmi3GetIntervalFraction" => {
                fmi3::fmi3GetIntervalFraction(c, null(), 0, null_mut(), null_mut(), null_mut())
            }
            "fmi3GetShiftDecimal" => fmi3::fmi3GetShiftDecimal(c, null(), 0, null_mut()),
            "fmi3GetShiftFraction" => {
                fmi3::fmi3GetShiftFraction(c, null(), 0, null_mut(), null_mut())
            }
            "fmi3SetIntervalDecimal" => fmi3::fmi3SetIntervalDecimal(c, null(), 0, null()),
            "fmi3SetIntervalFraction" => {
                fmi3::fmi3SetIntervalFraction(c, null(), 0, null(), null())
            }
            "fmi3SetShiftDecimal" => fmi3::fmi3SetShiftDecimal(c, null(), 0, null()),
            "fmi3SetShiftFraction" => fmi3::fmi3SetShiftFraction(c, null(), 0, null(), null()),
            "fmi3EvaluateDiscreteStates" => fmi3::fmi3EvaluateDiscreteStates(c),
            "fmi3UpdateDiscreteStates" => fmi3::fmi3UpdateDiscreteStates(
                c, &mut b1, &mut b2, &mut b3, &mut b4, &mut b5, &mut t,
            ),
            "fmi3EnterEventMode" => fmi3::fmi3EnterEventMode(c),
            "fmi3EnterContinuousTimeMode" => fmi3::fmi3EnterContinuousTimeMode(c),
            "fmi3CompletedIntegratorStep" => {
                fmi3::fmi3CompletedIntegratorStep(c, true, &mut b1, &mut b2)
            }
            "fmi3SetTime" => fmi3::fmi3SetTime(c, 0.0),
            "fmi3SetContinuousStates" => fmi3::fmi3SetContinuousStates(c, null(), 0),
            "fmi3GetContinuousStateDerivatives" => {
                fmi3::fmi3GetContinuousStateDerivatives(c, null_mut(), 0)
            }
            "fmi3GetEventIndicators" => fmi3::fmi3GetEventIndicators(c, null_mut(), 0),
            "fmi3GetContinuousStates" => fmi3::fmi3GetContinuousStates(c, null_mut(), 0),
            "fmi3GetNominalsOfContinuousStates" => {
                fmi3::fmi3GetNominalsOfContinuousStates(c, null_mut(), 0)
            }
            "fmi3GetNumberOfEventIndicators" => fmi3::fmi3GetNumberOfEventIndicators(c, &mut size),
            "fmi3GetNumberOfContinuousStates" => {
                fmi3::fmi3GetNumberOfContinuousStates(c, &mut size)
            }
            "fmi3ActivateModelPartition" => fmi3::fmi3ActivateModelPartition(c, 0, 0.0),
            _ => return None,
        }
    };
    Some(status)
}
