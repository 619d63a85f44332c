//! The FMI 2.0 Co-Simulation C ABI: `#[repr(C)]` types and the 34 exported functions. Every
//! entry point checks its pointers, runs inside `catch_unwind` (a panic becomes fmi2Fatal with
//! a log message) and hands over to `cosim::Instance`, which checks the call against the state
//! machine. This module is the only place with `unsafe`.

// The exported functions take raw pointers from the master by the FMI contract; each checks them
// for null before use, so they are safe to call from Rust with valid or null pointers.
#![allow(non_snake_case, non_camel_case_types, non_upper_case_globals, clippy::missing_safety_doc, clippy::not_unsafe_ptr_arg_deref)]

use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::cosim::variables::VarType;
use crate::cosim::{instantiate_slave, Instance, SavedState, Status};

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
pub type fmi2String = *const fmi2Char;
pub type fmi2Byte = c_char;
pub type fmi2Status = c_int;
pub type fmi2Type = c_int;
pub type fmi2StatusKind = c_int;

pub const fmi2True: fmi2Boolean = 1;
pub const fmi2False: fmi2Boolean = 0;
const FMI2_COSIMULATION: fmi2Type = 1;
const FMI2_LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
const FMI2_TERMINATED: fmi2StatusKind = 3;
const FMI2_DO_STEP_STATUS: fmi2StatusKind = 0;

pub type fmi2CallbackLogger = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...)>;
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
pub type fmi2StepFinished = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>;

#[repr(C)]
pub struct fmi2CallbackFunctions {
    pub logger: fmi2CallbackLogger,
    pub allocateMemory: fmi2CallbackAllocateMemory,
    pub freeMemory: fmi2CallbackFreeMemory,
    pub stepFinished: fmi2StepFinished,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// The master's logger and environment pointer, owned by one instance.
struct MasterLogger {
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    name: CString,
}

// SAFETY: the environment pointer is only handed back to the master's logger, which the
// standard requires to be callable from the thread that calls the FMU.
unsafe impl Send for MasterLogger {}

impl MasterLogger {
    fn log(&self, status: Status, category: &str, message: &str) {
        let Some(f) = self.logger else { return };
        let category = CString::new(category.replace('\0', " ")).unwrap_or_default();
        let message = CString::new(message.replace('\0', " ")).unwrap_or_default();
        // Always a "%s" format: the message is never interpreted as one.
        // SAFETY: valid C strings for the duration of the call; logger given by the master.
        unsafe { f(self.env, self.name.as_ptr(), status as fmi2Status, category.as_ptr(), c"%s".as_ptr(), message.as_ptr()) };
    }
}

struct Component {
    instance: Instance,
}

fn cstr<'a>(p: fmi2String) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        // SAFETY: non-null C string from the master, valid for the call.
        unsafe { CStr::from_ptr(p) }.to_str().ok()
    }
}

/// Runs `f` on the instance behind `c`: null check and panic guard.
fn with_instance(c: fmi2Component, f: impl FnOnce(&mut Instance) -> Status) -> fmi2Status {
    if c.is_null() {
        return Status::Error as fmi2Status;
    }
    // SAFETY: `c` was created by fmi2Instantiate and not yet freed (the master's obligation).
    let comp = unsafe { &mut *(c as *mut Component) };
    match catch_unwind(AssertUnwindSafe(|| f(&mut comp.instance))) {
        Ok(s) => s as fmi2Status,
        Err(_) => {
            let _ = catch_unwind(AssertUnwindSafe(|| comp.instance.log(Status::Fatal, "logStatusFatal", "internal error (panic) in wearsim; the instance cannot be used further")));
            Status::Fatal as fmi2Status
        }
    }
}

fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the master passes arrays of length n.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the master passes arrays of length n.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

fn null_argument(inst: &Instance, function: &str) -> Status {
    inst.log(Status::Error, "logStatusError", &format!("{function}: null pointer argument"));
    Status::Error
}

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2SetDebugLogging(c: fmi2Component, logging_on: fmi2Boolean, n: usize, categories: *const fmi2String) -> fmi2Status {
    with_instance(c, |inst| {
        if let Err(s) = inst.check("fmi2SetDebugLogging", crate::cosim::state_machine::mask::SET_DEBUG_LOGGING) {
            return s;
        }
        if slice(categories, n).is_none() {
            return null_argument(inst, "fmi2SetDebugLogging");
        }
        inst.debug_logging = logging_on != fmi2False;
        Status::Ok
    })
}

#[no_mangle]
pub extern "C" fn fmi2Instantiate(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-null pointer to the master's callback struct.
        let f = unsafe { &*functions };
        let name = cstr(instance_name).unwrap_or("");
        let logger = MasterLogger { logger: f.logger, env: f.componentEnvironment, name: CString::new(name).unwrap_or_default() };
        let fail = |msg: String| {
            logger.log(Status::Error, "logStatusError", &msg);
            std::ptr::null_mut()
        };
        if instance_name.is_null() || name.is_empty() {
            return fail("fmi2Instantiate: missing instance name".into());
        }
        if fmu_type != FMI2_COSIMULATION {
            return fail(format!("fmi2Instantiate: only Co-Simulation is supported (fmuType {fmu_type})"));
        }
        let Some(guid) = cstr(guid) else { return fail("fmi2Instantiate: missing GUID".into()) };
        let slave = match instantiate_slave(guid, cstr(resource_location)) {
            Ok(s) => s,
            Err(e) => return fail(format!("fmi2Instantiate: {e}")),
        };
        let sink: crate::cosim::Logger = Box::new(move |status, category, message| logger.log(status, category, message));
        let instance = Instance::new(name, slave, sink, logging_on != fmi2False);
        Box::into_raw(Box::new(Component { instance })) as fmi2Component
    });
    result.unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(|| {
        // SAFETY: created by fmi2Instantiate; the master frees it once.
        drop(unsafe { Box::from_raw(c as *mut Component) });
    });
}

#[no_mangle]
pub extern "C" fn fmi2SetupExperiment(c: fmi2Component, tolerance_defined: fmi2Boolean, _tolerance: fmi2Real, start_time: fmi2Real, stop_time_defined: fmi2Boolean, stop_time: fmi2Real) -> fmi2Status {
    let _ = tolerance_defined;
    with_instance(c, |inst| inst.setup_experiment(start_time, (stop_time_defined != fmi2False).then_some(stop_time)))
}

#[no_mangle]
pub extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, |inst| inst.enter_initialization_mode())
}

#[no_mangle]
pub extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, |inst| inst.exit_initialization_mode())
}

#[no_mangle]
pub extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with_instance(c, |inst| inst.terminate())
}

#[no_mangle]
pub extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with_instance(c, |inst| inst.reset())
}

fn get_values<T>(c: fmi2Component, function: &str, ty: VarType, vr: *const fmi2ValueReference, n: usize, value: *mut T, convert: fn(f64) -> T) -> fmi2Status {
    with_instance(c, |inst| {
        let (Some(vrs), Some(out)) = (slice(vr, n), slice_mut(value, n)) else { return null_argument(inst, function) };
        inst.get(function, ty, vrs, &mut |i, v| out[i] = convert(v))
    })
}

fn set_values<T: Copy>(c: fmi2Component, function: &str, ty: VarType, vr: *const fmi2ValueReference, n: usize, value: *const T, convert: fn(T) -> f64) -> fmi2Status {
    with_instance(c, |inst| {
        let (Some(vrs), Some(vals)) = (slice(vr, n), slice(value, n)) else { return null_argument(inst, function) };
        let values: Vec<f64> = vals.iter().map(|v| convert(*v)).collect();
        inst.set(function, ty, vrs, &values)
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut fmi2Real) -> fmi2Status {
    get_values(c, "fmi2GetReal", VarType::Real, vr, n, value, |v| v)
}

#[no_mangle]
pub extern "C" fn fmi2GetInteger(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut fmi2Integer) -> fmi2Status {
    get_values(c, "fmi2GetInteger", VarType::Integer, vr, n, value, |v| v as fmi2Integer)
}

#[no_mangle]
pub extern "C" fn fmi2GetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut fmi2Boolean) -> fmi2Status {
    get_values(c, "fmi2GetBoolean", VarType::Boolean, vr, n, value, |v| if v != 0.0 { fmi2True } else { fmi2False })
}

/// String access: this FMU has no String variables, so only empty requests succeed.
fn no_string_variables(c: fmi2Component, function: &str, mask: u32, pointers_ok: bool, n: usize) -> fmi2Status {
    with_instance(c, |inst| {
        if let Err(s) = inst.check(function, mask) {
            return s;
        }
        if !pointers_ok {
            return null_argument(inst, function);
        }
        if n > 0 {
            inst.log(Status::Error, "logStatusError", &format!("{function}: this FMU has no String variables"));
            return Status::Error;
        }
        Status::Ok
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut fmi2String) -> fmi2Status {
    let ok = slice(vr, n).is_some() && slice_mut(value, n).is_some();
    no_string_variables(c, "fmi2GetString", crate::cosim::state_machine::mask::GET_VALUES, ok, n)
}

#[no_mangle]
pub extern "C" fn fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const fmi2Real) -> fmi2Status {
    set_values(c, "fmi2SetReal", VarType::Real, vr, n, value, |v| v)
}

#[no_mangle]
pub extern "C" fn fmi2SetInteger(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const fmi2Integer) -> fmi2Status {
    set_values(c, "fmi2SetInteger", VarType::Integer, vr, n, value, |v| v as f64)
}

#[no_mangle]
pub extern "C" fn fmi2SetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const fmi2Boolean) -> fmi2Status {
    set_values(c, "fmi2SetBoolean", VarType::Boolean, vr, n, value, |v| (v != fmi2False) as i32 as f64)
}

#[no_mangle]
pub extern "C" fn fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const fmi2String) -> fmi2Status {
    let ok = slice(vr, n).is_some() && slice(value, n).is_some();
    no_string_variables(c, "fmi2SetString", crate::cosim::state_machine::mask::SET_VALUES, ok, n)
}

#[no_mangle]
pub extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with_instance(c, |inst| {
        if state.is_null() {
            return null_argument(inst, "fmi2GetFMUstate");
        }
        match inst.get_fmu_state() {
            Ok(saved) => {
                // SAFETY: `state` points to the master's slot; a non-null old value is ours.
                unsafe {
                    if !(*state).is_null() {
                        drop(Box::from_raw(*state as *mut SavedState));
                    }
                    *state = Box::into_raw(Box::new(saved)) as fmi2FMUstate;
                }
                Status::Ok
            }
            Err(s) => s,
        }
    })
}

#[no_mangle]
pub extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    with_instance(c, |inst| {
        if state.is_null() {
            return null_argument(inst, "fmi2SetFMUstate");
        }
        // SAFETY: created by fmi2GetFMUstate or fmi2DeSerializeFMUstate of this library.
        let saved = unsafe { &*(state as *const SavedState) };
        inst.set_fmu_state(saved)
    })
}

#[no_mangle]
pub extern "C" fn fmi2FreeFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with_instance(c, |inst| {
        if let Err(s) = inst.check("fmi2FreeFMUstate", crate::cosim::state_machine::mask::FMU_STATE) {
            return s;
        }
        if state.is_null() {
            return null_argument(inst, "fmi2FreeFMUstate");
        }
        // SAFETY: slot of a state created by this library, freed once, then nulled.
        unsafe {
            if !(*state).is_null() {
                drop(Box::from_raw(*state as *mut SavedState));
                *state = std::ptr::null_mut();
            }
        }
        Status::Ok
    })
}

fn saved<'a>(state: fmi2FMUstate) -> Option<&'a SavedState> {
    // SAFETY: created by this library (the master's obligation).
    (!state.is_null()).then(|| unsafe { &*(state as *const SavedState) })
}

#[no_mangle]
pub extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, state: fmi2FMUstate, size: *mut usize) -> fmi2Status {
    with_instance(c, |inst| {
        let Some(s) = saved(state).filter(|_| !size.is_null()) else { return null_argument(inst, "fmi2SerializedFMUstateSize") };
        match inst.serialize(s) {
            Ok(bytes) => {
                // SAFETY: non-null output slot.
                unsafe { *size = bytes.len() };
                Status::Ok
            }
            Err(e) => e,
        }
    })
}

#[no_mangle]
pub extern "C" fn fmi2SerializeFMUstate(c: fmi2Component, state: fmi2FMUstate, buffer: *mut fmi2Byte, size: usize) -> fmi2Status {
    with_instance(c, |inst| {
        let (Some(s), Some(out)) = (saved(state), slice_mut(buffer, size)) else { return null_argument(inst, "fmi2SerializeFMUstate") };
        match inst.serialize(s) {
            Ok(bytes) if bytes.len() <= out.len() => {
                for (o, b) in out.iter_mut().zip(&bytes) {
                    *o = *b as fmi2Byte;
                }
                Status::Ok
            }
            Ok(bytes) => {
                inst.log(Status::Error, "logStatusError", &format!("fmi2SerializeFMUstate: buffer of {size} bytes, {} needed", bytes.len()));
                Status::Error
            }
            Err(e) => e,
        }
    })
}

#[no_mangle]
pub extern "C" fn fmi2DeSerializeFMUstate(c: fmi2Component, buffer: *const fmi2Byte, size: usize, state: *mut fmi2FMUstate) -> fmi2Status {
    with_instance(c, |inst| {
        let (Some(bytes), false) = (slice(buffer, size), state.is_null()) else { return null_argument(inst, "fmi2DeSerializeFMUstate") };
        let bytes: Vec<u8> = bytes.iter().map(|b| *b as u8).collect();
        match inst.deserialize(&bytes) {
            Ok(s) => {
                // SAFETY: master's output slot; a non-null old value is ours.
                unsafe {
                    if !(*state).is_null() {
                        drop(Box::from_raw(*state as *mut SavedState));
                    }
                    *state = Box::into_raw(Box::new(s)) as fmi2FMUstate;
                }
                Status::Ok
            }
            Err(e) => e,
        }
    })
}

fn unsupported(c: fmi2Component, function: &str, mask: u32) -> fmi2Status {
    with_instance(c, |inst| {
        if let Err(s) = inst.check(function, mask) {
            return s;
        }
        inst.log(Status::Error, "logStatusError", &format!("{function} is not supported by this FMU (see its capability flags)"));
        Status::Error
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetDirectionalDerivative(c: fmi2Component, _u: *const fmi2ValueReference, _nu: usize, _z: *const fmi2ValueReference, _nz: usize, _dv: *const fmi2Real, _dz: *mut fmi2Real) -> fmi2Status {
    unsupported(c, "fmi2GetDirectionalDerivative", crate::cosim::state_machine::mask::DIRECTIONAL_DERIVATIVE)
}

#[no_mangle]
pub extern "C" fn fmi2SetRealInputDerivatives(c: fmi2Component, _vr: *const fmi2ValueReference, _n: usize, _order: *const fmi2Integer, _value: *const fmi2Real) -> fmi2Status {
    unsupported(c, "fmi2SetRealInputDerivatives", crate::cosim::state_machine::mask::SET_INPUT_DERIVATIVES)
}

#[no_mangle]
pub extern "C" fn fmi2GetRealOutputDerivatives(c: fmi2Component, _vr: *const fmi2ValueReference, _n: usize, _order: *const fmi2Integer, _value: *mut fmi2Real) -> fmi2Status {
    unsupported(c, "fmi2GetRealOutputDerivatives", crate::cosim::state_machine::mask::GET_OUTPUT_DERIVATIVES)
}

#[no_mangle]
pub extern "C" fn fmi2DoStep(c: fmi2Component, t: fmi2Real, h: fmi2Real, _no_set_prior: fmi2Boolean) -> fmi2Status {
    with_instance(c, |inst| inst.do_step(t, h))
}

#[no_mangle]
pub extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    with_instance(c, |inst| {
        inst.log(Status::Error, "logStatusError", "fmi2CancelStep: no asynchronous step is pending (canRunAsynchronuously = false)");
        Status::Error
    })
}

fn status_query(c: fmi2Component, function: &str, f: impl FnOnce(&mut Instance) -> Status) -> fmi2Status {
    with_instance(c, |inst| match inst.check(function, crate::cosim::state_machine::mask::GET_STATUS) {
        Err(s) => s,
        Ok(()) => f(inst),
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetStatus(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    status_query(c, "fmi2GetStatus", |inst| {
        if value.is_null() {
            return null_argument(inst, "fmi2GetStatus");
        }
        if kind != FMI2_DO_STEP_STATUS {
            inst.log(Status::Error, "logStatusError", &format!("fmi2GetStatus: status kind {kind} is not available"));
            return Status::Error;
        }
        // SAFETY: non-null output slot.
        unsafe { *value = inst.last_step_status() as fmi2Status };
        Status::Ok
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetRealStatus(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    status_query(c, "fmi2GetRealStatus", |inst| {
        if value.is_null() {
            return null_argument(inst, "fmi2GetRealStatus");
        }
        if kind != FMI2_LAST_SUCCESSFUL_TIME {
            inst.log(Status::Error, "logStatusError", &format!("fmi2GetRealStatus: status kind {kind} is not available"));
            return Status::Error;
        }
        // SAFETY: non-null output slot.
        unsafe { *value = inst.last_successful_time() };
        Status::Ok
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, kind: fmi2StatusKind, _value: *mut fmi2Integer) -> fmi2Status {
    status_query(c, "fmi2GetIntegerStatus", |inst| {
        inst.log(Status::Error, "logStatusError", &format!("fmi2GetIntegerStatus: status kind {kind} is not available"));
        Status::Error
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Boolean) -> fmi2Status {
    status_query(c, "fmi2GetBooleanStatus", |inst| {
        if value.is_null() {
            return null_argument(inst, "fmi2GetBooleanStatus");
        }
        if kind != FMI2_TERMINATED {
            inst.log(Status::Error, "logStatusError", &format!("fmi2GetBooleanStatus: status kind {kind} is not available"));
            return Status::Error;
        }
        // SAFETY: non-null output slot.
        unsafe { *value = if inst.terminate_requested() { fmi2True } else { fmi2False } };
        Status::Ok
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetStringStatus(c: fmi2Component, kind: fmi2StatusKind, _value: *mut fmi2String) -> fmi2Status {
    status_query(c, "fmi2GetStringStatus", |inst| {
        inst.log(Status::Error, "logStatusError", &format!("fmi2GetStringStatus: status kind {kind} is not available"));
        Status::Error
    })
}
