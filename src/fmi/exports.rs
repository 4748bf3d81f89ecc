//! The C entry points of fmi2Functions.h (common, Model Exchange and Co-Simulation), generated for one model type
//! by `export_fmi2!`. Each one checks its pointers, runs inside `catch_unwind` so that a Rust panic
//! becomes fmi2Fatal rather than an abort, and hands over to `Instance`.

use std::panic::{catch_unwind, AssertUnwindSafe};

use fmi_sys::fmi2 as sys;

use super::instance::{Instance, Status};
use super::model::FmuModel;

/// Text of a panic payload, for the fatal log line.
pub fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "panic".to_string()
    }
}

/// Runs `f` on the instance behind `c`; NULL gives fmi2Error, a panic gives fmi2Fatal.
///
/// # Safety
/// `c` must be NULL or a pointer returned by this library's fmi2Instantiate and not yet freed.
/// With the logCalls category on, the call is logged with `args` (built only then) and its status.
pub unsafe fn with_instance<M: FmuModel>(
    c: sys::fmi2Component,
    function: &str,
    args: impl FnOnce() -> String,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> sys::fmi2Status {
    if c.is_null() {
        return Status::Error.code();
    }
    let inst = &mut *(c as *mut Instance<M>);
    match catch_unwind(AssertUnwindSafe(|| {
        let status = f(&mut *inst);
        inst.log_call(status, || format!("{function}({}) -> {status:?}", args()));
        status
    })) {
        Ok(s) => s.code(),
        Err(payload) => {
            let what = panic_text(&*payload);
            // Logging itself must not unwind into C.
            let _ = catch_unwind(AssertUnwindSafe(|| inst.fatal(function, &what)));
            Status::Fatal.code()
        }
    }
}

/// Slices from C arrays; NULL is accepted only for an empty array.
///
/// # Safety
/// Non-NULL pointers must point to `n` valid elements.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts(p, n))
    }
}

/// # Safety
/// As `slice`, for writable arrays.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts_mut(p, n))
    }
}

/// `ProcessPrng` for std, without bcryptprimitives.dll. Rust's standard library for Windows
/// imports `ProcessPrng` from bcryptprimitives.dll (for HashMap's random seeds), which Windows
/// before 10 and Wine 8 lack, so the DLL would not load there. The FMU code uses no HashMap, but
/// the precompiled std object that holds the seed function is linked all the same, and with it
/// the import. Defining the two symbols the import library would provide (the function and its
/// import-table slot) here, in the crate's own object, keeps the linker from pulling in the
/// import: std's call lands in BCryptGenRandom of bcrypt.dll (Windows Vista and later, Wine).
/// tests/python/test_win64_dll.py checks that the import is gone and runs the DLL under Wine.
#[cfg(all(windows, target_env = "gnu", target_arch = "x86_64"))]
mod process_prng {
    #[link(name = "bcrypt")]
    extern "system" {
        fn BCryptGenRandom(algorithm: *mut core::ffi::c_void, buffer: *mut u8, len: u32, flags: u32) -> i32;
    }

    const BCRYPT_USE_SYSTEM_PREFERRED_RNG: u32 = 2;

    /// BOOL ProcessPrng(PBYTE pbData, SIZE_T cbData): documented to always return TRUE; std
    /// treats anything else as fatal, so a failure of the system RNG aborts there as it would.
    unsafe extern "system" fn process_prng(data: *mut u8, len: usize) -> i32 {
        let mut done = 0;
        while done < len {
            let n = (len - done).min(u32::MAX as usize);
            // SAFETY: std passes a writable buffer of `len` bytes.
            if unsafe {
                BCryptGenRandom(
                    core::ptr::null_mut(),
                    data.add(done),
                    n as u32,
                    BCRYPT_USE_SYSTEM_PREFERRED_RNG,
                )
            } < 0
            {
                return 0;
            }
            done += n;
        }
        1
    }

    // The import-table slot std calls through, and the thunk it may call directly; global, so
    // that the linker resolves std's references here, and not exported (rustc lists only Rust
    // items in the DLL's export table).
    core::arch::global_asm!(
        ".section .rdata,\"dr\"",
        ".globl __imp_ProcessPrng",
        ".p2align 3",
        "__imp_ProcessPrng:",
        ".quad {f}",
        ".text",
        ".globl ProcessPrng",
        ".p2align 4",
        "ProcessPrng:",
        "jmp qword ptr [rip + __imp_ProcessPrng]",
        f = sym process_prng,
    );
}

/// Generates the `#[no_mangle]` FMI 2.0 functions for the model type `$model`.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        pub mod fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use super::*;
            use fmi_sys::fmi2 as sys;
            use std::ffi::CStr;
            use std::os::raw::c_char;
            use $crate::fmi::exports::{panic_text, slice, slice_mut, with_instance};
            use $crate::fmi::instance::{c_str, log_raw, Instance, Snapshot, Status};
            use $crate::fmi::model::Kind;

            type M = $model;
            type Inst = Instance<M>;

            fn bad_arrays(i: &Inst, function: &str) -> Status {
                i.error(&format!("{function}: NULL array with a non-zero length"))
            }

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                sys::fmi2TypesPlatform.as_ptr() as *const c_char
            }

            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                sys::fmi2Version.as_ptr() as *const c_char
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                instance_name: sys::fmi2String,
                fmu_type: sys::fmi2Type,
                guid: sys::fmi2String,
                resource_location: sys::fmi2String,
                functions: *const sys::fmi2CallbackFunctions,
                _visible: sys::fmi2Boolean,
                logging_on: sys::fmi2Boolean,
            ) -> sys::fmi2Component {
                if functions.is_null() {
                    return std::ptr::null_mut();
                }
                let callbacks = *functions;
                let result = std::panic::catch_unwind(|| {
                    let name = c_str(instance_name, "fmi2Instantiate: instanceName")?;
                    if name.is_empty() {
                        return Err("fmi2Instantiate: instanceName is empty".to_string());
                    }
                    let kind = if fmu_type == sys::fmi2Type_fmi2CoSimulation {
                        Kind::CoSimulation
                    } else if fmu_type == sys::fmi2Type_fmi2ModelExchange {
                        Kind::ModelExchange
                    } else {
                        return Err(format!(
                            "fmi2Instantiate: fmuType {fmu_type} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
                        ));
                    };
                    let guid = c_str(guid, "fmi2Instantiate: fmuGUID")?;
                    let resources = if resource_location.is_null() {
                        None
                    } else {
                        Some(c_str(resource_location, "fmi2Instantiate: fmuResourceLocation")?)
                    };
                    Inst::new(name, kind, guid, resources, callbacks, logging_on != 0).map_err(|e| e.0)
                });
                let name = if instance_name.is_null() { c"?" } else { CStr::from_ptr(instance_name) };
                match result {
                    Ok(Ok(inst)) => Box::into_raw(Box::new(inst)) as sys::fmi2Component,
                    Ok(Err(message)) => {
                        log_raw(&callbacks, name, Status::Error, "logStatusError", &message);
                        std::ptr::null_mut()
                    }
                    Err(payload) => {
                        let message = format!("fmi2Instantiate: internal error ({})", panic_text(&*payload));
                        log_raw(&callbacks, name, Status::Fatal, "logStatusFatal", &message);
                        std::ptr::null_mut()
                    }
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: sys::fmi2Component) {
                if !c.is_null() {
                    let _ = std::panic::catch_unwind(|| drop(Box::from_raw(c as *mut Inst)));
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: sys::fmi2Component,
                logging_on: sys::fmi2Boolean,
                n: usize,
                categories: *const sys::fmi2String,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2SetDebugLogging", String::new, |i| {
                    let Some(cats) = slice(categories, n) else { return bad_arrays(i, "fmi2SetDebugLogging") };
                    let mut names = Vec::with_capacity(n);
                    for &p in cats {
                        match c_str(p, "fmi2SetDebugLogging: category") {
                            Ok(s) => names.push(s),
                            Err(e) => return i.error(&e),
                        }
                    }
                    i.set_debug_logging(logging_on != 0, &names)
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: sys::fmi2Component,
                tolerance_defined: sys::fmi2Boolean,
                tolerance: sys::fmi2Real,
                start_time: sys::fmi2Real,
                stop_time_defined: sys::fmi2Boolean,
                stop_time: sys::fmi2Real,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2SetupExperiment", || format!("tolerance = {tolerance} (defined: {tolerance_defined}), startTime = {start_time}, stopTime = {stop_time} (defined: {stop_time_defined})"), |i| {
                    i.setup_experiment(
                        (tolerance_defined != 0).then_some(tolerance),
                        start_time,
                        (stop_time_defined != 0).then_some(stop_time),
                    )
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: sys::fmi2Component) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2EnterInitializationMode", String::new, |i| i.enter_initialization_mode())
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: sys::fmi2Component) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2ExitInitializationMode", String::new, |i| i.exit_initialization_mode())
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: sys::fmi2Component) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2Terminate", String::new, |i| i.terminate())
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: sys::fmi2Component) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2Reset", String::new, |i| i.reset())
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: sys::fmi2Component,
                vr: *const sys::fmi2ValueReference,
                n: usize,
                value: *mut sys::fmi2Real,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2GetReal", || format!("vr = {:?}", slice(vr, n).unwrap_or(&[])), |i| match (slice(vr, n), slice_mut(value, n)) {
                    (Some(vr), Some(out)) => i.get_real(vr, out),
                    _ => bad_arrays(i, "fmi2GetReal"),
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: sys::fmi2Component,
                vr: *const sys::fmi2ValueReference,
                n: usize,
                _value: *mut sys::fmi2Integer,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2GetInteger", String::new, |i| match slice(vr, n) {
                    Some(vr) => i.no_variables_of("fmi2GetInteger", vr, Inst::readable_modes()),
                    None => bad_arrays(i, "fmi2GetInteger"),
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: sys::fmi2Component,
                vr: *const sys::fmi2ValueReference,
                n: usize,
                value: *mut sys::fmi2Boolean,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2GetBoolean", || format!("vr = {:?}", slice(vr, n).unwrap_or(&[])), |i| match (slice(vr, n), slice_mut(value, n)) {
                    (Some(vr), Some(out)) => {
                        let mut b = vec![false; n];
                        let s = i.get_boolean(vr, &mut b);
                        if s == Status::Ok {
                            for (o, v) in out.iter_mut().zip(b) {
                                *o = v as sys::fmi2Boolean;
                            }
                        }
                        s
                    }
                    _ => bad_arrays(i, "fmi2GetBoolean"),
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: sys::fmi2Component,
                vr: *const sys::fmi2ValueReference,
                n: usize,
                _value: *mut sys::fmi2String,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2GetString", String::new, |i| match slice(vr, n) {
                    Some(vr) => i.no_variables_of("fmi2GetString", vr, Inst::readable_modes()),
                    None => bad_arrays(i, "fmi2GetString"),
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: sys::fmi2Component,
                vr: *const sys::fmi2ValueReference,
                n: usize,
                value: *const sys::fmi2Real,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2SetReal", || format!("vr = {:?}", slice(vr, n).unwrap_or(&[])), |i| match (slice(vr, n), slice(value, n)) {
                    (Some(vr), Some(v)) => i.set_real(vr, v),
                    _ => bad_arrays(i, "fmi2SetReal"),
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: sys::fmi2Component,
                vr: *const sys::fmi2ValueReference,
                n: usize,
                _value: *const sys::fmi2Integer,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2SetInteger", String::new, |i| match slice(vr, n) {
                    Some(vr) => i.no_variables_of("fmi2SetInteger", vr, Inst::settable_modes()),
                    None => bad_arrays(i, "fmi2SetInteger"),
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: sys::fmi2Component,
                vr: *const sys::fmi2ValueReference,
                n: usize,
                value: *const sys::fmi2Boolean,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2SetBoolean", || format!("vr = {:?}", slice(vr, n).unwrap_or(&[])), |i| match (slice(vr, n), slice(value, n)) {
                    (Some(vr), Some(v)) => {
                        let b: Vec<bool> = v.iter().map(|&x| x != 0).collect();
                        i.set_boolean(vr, &b)
                    }
                    _ => bad_arrays(i, "fmi2SetBoolean"),
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: sys::fmi2Component,
                vr: *const sys::fmi2ValueReference,
                n: usize,
                _value: *const sys::fmi2String,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2SetString", String::new, |i| match slice(vr, n) {
                    Some(vr) => i.no_variables_of("fmi2SetString", vr, Inst::settable_modes()),
                    None => bad_arrays(i, "fmi2SetString"),
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: sys::fmi2Component, state: *mut sys::fmi2FMUstate) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2GetFMUstate", String::new, |i| {
                    if state.is_null() {
                        return i.error("fmi2GetFMUstate: FMUstate pointer is NULL");
                    }
                    if (*state).is_null() {
                        match i.get_state() {
                            Ok(b) => {
                                *state = Box::into_raw(b) as sys::fmi2FMUstate;
                                Status::Ok
                            }
                            Err(s) => s,
                        }
                    } else {
                        // The importer hands back a state of ours to be overwritten in place.
                        i.store_state(&mut *(*state as *mut Snapshot<M>))
                    }
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: sys::fmi2Component, state: sys::fmi2FMUstate) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2SetFMUstate", String::new, |i| {
                    if state.is_null() {
                        return i.error("fmi2SetFMUstate: FMUstate is NULL");
                    }
                    i.set_state(&*(state as *const Snapshot<M>))
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: sys::fmi2Component, state: *mut sys::fmi2FMUstate) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2FreeFMUstate", String::new, |_| {
                    if !state.is_null() && !(*state).is_null() {
                        drop(Box::from_raw(*state as *mut Snapshot<M>));
                        *state = std::ptr::null_mut();
                    }
                    Status::Ok
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: sys::fmi2Component,
                state: sys::fmi2FMUstate,
                size: *mut usize,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2SerializedFMUstateSize", String::new, |i| {
                    if state.is_null() || size.is_null() {
                        return i.error("fmi2SerializedFMUstateSize: NULL argument");
                    }
                    match i.serialize(&*(state as *const Snapshot<M>)) {
                        Ok(b) => {
                            *size = b.len();
                            Status::Ok
                        }
                        Err(s) => s,
                    }
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: sys::fmi2Component,
                state: sys::fmi2FMUstate,
                bytes: *mut sys::fmi2Byte,
                size: usize,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2SerializeFMUstate", String::new, |i| {
                    if state.is_null() || bytes.is_null() {
                        return i.error("fmi2SerializeFMUstate: NULL argument");
                    }
                    match i.serialize(&*(state as *const Snapshot<M>)) {
                        Ok(b) if b.len() <= size => {
                            std::ptr::copy_nonoverlapping(b.as_ptr(), bytes as *mut u8, b.len());
                            Status::Ok
                        }
                        Ok(b) => i.error(&format!(
                            "fmi2SerializeFMUstate: buffer of {size} bytes is too small, the state needs {} (see fmi2SerializedFMUstateSize)",
                            b.len()
                        )),
                        Err(s) => s,
                    }
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: sys::fmi2Component,
                bytes: *const sys::fmi2Byte,
                size: usize,
                state: *mut sys::fmi2FMUstate,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2DeSerializeFMUstate", String::new, |i| {
                    let Some(b) = slice(bytes as *const u8, size) else { return bad_arrays(i, "fmi2DeSerializeFMUstate") };
                    if state.is_null() {
                        return i.error("fmi2DeSerializeFMUstate: FMUstate pointer is NULL");
                    }
                    match i.deserialize(b) {
                        Ok(snapshot) => {
                            if (*state).is_null() {
                                *state = Box::into_raw(Box::new(snapshot)) as sys::fmi2FMUstate;
                            } else {
                                *(*state as *mut Snapshot<M>) = snapshot;
                            }
                            Status::Ok
                        }
                        Err(s) => s,
                    }
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: sys::fmi2Component,
                unknown: *const sys::fmi2ValueReference,
                n_unknown: usize,
                known: *const sys::fmi2ValueReference,
                n_known: usize,
                dv_known: *const sys::fmi2Real,
                dv_unknown: *mut sys::fmi2Real,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2GetDirectionalDerivative", || format!("vUnknown = {:?}, vKnown = {:?}", slice(unknown, n_unknown).unwrap_or(&[]), slice(known, n_known).unwrap_or(&[])), |i| {
                    match (slice(unknown, n_unknown), slice(known, n_known), slice(dv_known, n_known), slice_mut(dv_unknown, n_unknown)) {
                        (Some(u), Some(k), Some(dv), Some(out)) => i.get_directional_derivative(u, k, dv, out),
                        _ => bad_arrays(i, "fmi2GetDirectionalDerivative"),
                    }
                })
            }

            // Model Exchange.

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: sys::fmi2Component) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2EnterEventMode", String::new, |i| i.enter_event_mode())
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(c: sys::fmi2Component, info: *mut sys::fmi2EventInfo) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2NewDiscreteStates", String::new, |i| {
                    if info.is_null() {
                        return i.error("fmi2NewDiscreteStates: fmi2EventInfo pointer is NULL");
                    }
                    match i.new_discrete_states() {
                        Ok(e) => {
                            let info = &mut *info;
                            info.newDiscreteStatesNeeded = e.new_discrete_states_needed as sys::fmi2Boolean;
                            info.terminateSimulation = e.terminate_simulation as sys::fmi2Boolean;
                            info.nominalsOfContinuousStatesChanged = e.nominals_changed as sys::fmi2Boolean;
                            info.valuesOfContinuousStatesChanged = e.values_changed as sys::fmi2Boolean;
                            info.nextEventTimeDefined = 0;
                            info.nextEventTime = 0.0;
                            Status::Ok
                        }
                        Err(s) => s,
                    }
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: sys::fmi2Component) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2EnterContinuousTimeMode", String::new, |i| i.enter_continuous_time_mode())
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: sys::fmi2Component,
                _no_set_fmu_state_prior: sys::fmi2Boolean,
                enter_event_mode: *mut sys::fmi2Boolean,
                terminate_simulation: *mut sys::fmi2Boolean,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2CompletedIntegratorStep", String::new, |i| {
                    if enter_event_mode.is_null() || terminate_simulation.is_null() {
                        return i.error("fmi2CompletedIntegratorStep: NULL argument");
                    }
                    let s = i.completed_integrator_step();
                    if matches!(s, Status::Ok | Status::Warning) {
                        *enter_event_mode = 0;
                        *terminate_simulation = 0;
                    }
                    s
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: sys::fmi2Component, time: sys::fmi2Real) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2SetTime", || format!("time = {time}"), |i| i.set_time(time))
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(c: sys::fmi2Component, x: *const sys::fmi2Real, nx: usize) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2SetContinuousStates", || format!("nx = {nx}"), |i| match slice(x, nx) {
                    Some(x) => i.set_continuous_states(x),
                    None => bad_arrays(i, "fmi2SetContinuousStates"),
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(c: sys::fmi2Component, dx: *mut sys::fmi2Real, nx: usize) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2GetDerivatives", || format!("nx = {nx}"), |i| match slice_mut(dx, nx) {
                    Some(dx) => i.get_derivatives(dx),
                    None => bad_arrays(i, "fmi2GetDerivatives"),
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(c: sys::fmi2Component, z: *mut sys::fmi2Real, ni: usize) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2GetEventIndicators", || format!("ni = {ni}"), |i| match slice_mut(z, ni) {
                    Some(z) => i.get_event_indicators(z),
                    None => bad_arrays(i, "fmi2GetEventIndicators"),
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(c: sys::fmi2Component, x: *mut sys::fmi2Real, nx: usize) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2GetContinuousStates", || format!("nx = {nx}"), |i| match slice_mut(x, nx) {
                    Some(x) => i.get_continuous_states(x),
                    None => bad_arrays(i, "fmi2GetContinuousStates"),
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(c: sys::fmi2Component, x: *mut sys::fmi2Real, nx: usize) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2GetNominalsOfContinuousStates", || format!("nx = {nx}"), |i| match slice_mut(x, nx) {
                    Some(x) => i.get_nominals(x),
                    None => bad_arrays(i, "fmi2GetNominalsOfContinuousStates"),
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: sys::fmi2Component,
                _vr: *const sys::fmi2ValueReference,
                _n: usize,
                _order: *const sys::fmi2Integer,
                _value: *const sys::fmi2Real,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2SetRealInputDerivatives", String::new, |i| {
                    if let Err(s) = i.require_kind("fmi2SetRealInputDerivatives", Kind::CoSimulation) {
                        return s;
                    }
                    i.error("fmi2SetRealInputDerivatives: this FMU holds its inputs constant over a step (canInterpolateInputs = false)")
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: sys::fmi2Component,
                _vr: *const sys::fmi2ValueReference,
                _n: usize,
                _order: *const sys::fmi2Integer,
                _value: *mut sys::fmi2Real,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2GetRealOutputDerivatives", String::new, |i| {
                    if let Err(s) = i.require_kind("fmi2GetRealOutputDerivatives", Kind::CoSimulation) {
                        return s;
                    }
                    i.error("fmi2GetRealOutputDerivatives: not provided by this FMU (maxOutputDerivativeOrder = 0)")
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: sys::fmi2Component,
                t: sys::fmi2Real,
                h: sys::fmi2Real,
                _no_set_fmu_state_prior: sys::fmi2Boolean,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2DoStep", || format!("currentCommunicationPoint = {t}, communicationStepSize = {h}"), |i| i.do_step(t, h))
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: sys::fmi2Component) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2CancelStep", String::new, |i| {
                    if let Err(s) = i.require_kind("fmi2CancelStep", Kind::CoSimulation) {
                        return s;
                    }
                    i.error("fmi2CancelStep: steps are computed synchronously; there is none to cancel")
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: sys::fmi2Component,
                _kind: sys::fmi2StatusKind,
                _value: *mut sys::fmi2Status,
            ) -> sys::fmi2Status {
                // Only meaningful after an fmi2Pending, which this FMU never returns.
                with_instance::<M>(c, "fmi2GetStatus", String::new, |i| match i.require_status_query("fmi2GetStatus") {
                    Ok(()) => Status::Discard,
                    Err(s) => s,
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: sys::fmi2Component,
                kind: sys::fmi2StatusKind,
                value: *mut sys::fmi2Real,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2GetRealStatus", String::new, |i| {
                    if let Err(s) = i.require_status_query("fmi2GetRealStatus") {
                        return s;
                    }
                    if kind == sys::fmi2StatusKind_fmi2LastSuccessfulTime && !value.is_null() {
                        *value = i.last_successful_time();
                        Status::Ok
                    } else {
                        Status::Discard
                    }
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: sys::fmi2Component,
                _kind: sys::fmi2StatusKind,
                _value: *mut sys::fmi2Integer,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2GetIntegerStatus", String::new, |i| match i.require_status_query("fmi2GetIntegerStatus") {
                    Ok(()) => Status::Discard,
                    Err(s) => s,
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: sys::fmi2Component,
                kind: sys::fmi2StatusKind,
                value: *mut sys::fmi2Boolean,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2GetBooleanStatus", String::new, |i| {
                    if let Err(s) = i.require_status_query("fmi2GetBooleanStatus") {
                        return s;
                    }
                    if kind == sys::fmi2StatusKind_fmi2Terminated && !value.is_null() {
                        // The model never asks the master to end the simulation.
                        *value = 0;
                        Status::Ok
                    } else {
                        Status::Discard
                    }
                })
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: sys::fmi2Component,
                _kind: sys::fmi2StatusKind,
                _value: *mut sys::fmi2String,
            ) -> sys::fmi2Status {
                with_instance::<M>(c, "fmi2GetStringStatus", String::new, |i| match i.require_status_query("fmi2GetStringStatus") {
                    Ok(()) => Status::Discard,
                    Err(s) => s,
                })
            }
        }
    };
}

#[cfg(test)]
mod tests {
    //! The FMI layer against a toy model: call sequence, failures and panics, and the choice of
    //! the model by GUID among the built-in one and the one the resources describe.
    use super::*;
    use crate::fmi::instance::{EventInfo, InstantiateError, Mode};
    use crate::fmi::model::{Causality, Kind, VarType, Variability, Variable, Variant};
    use crate::fmi::model_description::guid;
    use serde::{Deserialize, Serialize};
    use std::path::{Path, PathBuf};
    use std::sync::Mutex;

    /// dx/dt = -x; `do_step` fails past t = 1 and panics past t = 2; a step of exactly 0.125
    /// overflows x (to +inf), and a start time below 0 leaves it undefined (NaN).
    #[derive(Clone, Serialize, Deserialize)]
    struct Toy {
        t: f64,
        x: f64,
    }

    /// The built-in toy has one output (x0); `resources/toy.txt` (`n = <count>`) describes one
    /// with n outputs x0..x(n-1), all reading x.
    #[derive(Clone, Debug)]
    struct ToyConfig {
        id: &'static str,
        n: usize,
    }

    impl FmuModel for Toy {
        type Config = ToyConfig;
        fn builtin() -> Vec<ToyConfig> {
            vec![ToyConfig { id: "toy", n: 1 }]
        }
        fn from_resources(resources: &Path) -> Result<Option<ToyConfig>, String> {
            let file = resources.join("toy.txt");
            let text = match std::fs::read_to_string(&file) {
                Ok(t) => t,
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
                Err(e) => return Err(format!("{}: {e}", file.display())),
            };
            let value = text.trim().strip_prefix("n =").map(str::trim);
            match value.and_then(|v| v.parse::<usize>().ok()).filter(|&n| n > 0) {
                Some(n) => Ok(Some(ToyConfig { id: "toy_resources", n })),
                None => Err(format!("{}:1: n: expected `n = <count>` with a count > 0", file.display())),
            }
        }
        fn description_file() -> Option<&'static str> {
            Some("toy.txt")
        }
        fn variant(c: &ToyConfig) -> Variant {
            Variant { model_identifier: c.id.into(), model_name: "toy".into(), description: "toy".into() }
        }
        fn new(_: &ToyConfig) -> Self {
            Toy { t: 0.0, x: 1.0 }
        }
        fn variables(c: &ToyConfig) -> Vec<Variable> {
            (0..c.n)
                .map(|k| Variable {
                    name: format!("x{k}"),
                    var_type: VarType::Real,
                    causality: Causality::Output,
                    variability: Variability::Continuous,
                    unit: Some("1"),
                    description: "state".into(),
                    start: None,
                    min: None,
                    max: None,
                    derivative: None,
                })
                .collect()
        }
        fn get_real(&self, _: usize) -> f64 {
            self.x
        }
        fn check_real(&self, _: usize, _: f64) -> Result<(), String> {
            Err("x cannot be set".into())
        }
        fn set_real(&mut self, i: usize, v: f64) -> Result<(), String> {
            self.check_real(i, v)
        }
        fn get_boolean(&self, _: usize) -> bool {
            false
        }
        fn check_boolean(&self, _: usize, _: bool) -> Result<(), String> {
            Err("no Booleans".into())
        }
        fn set_boolean(&mut self, i: usize, v: bool) -> Result<(), String> {
            self.check_boolean(i, v)
        }
        fn initialize(&mut self, t0: f64, _: Option<f64>) -> Result<(), String> {
            self.t = t0;
            self.x = if t0 < 0.0 { f64::NAN } else { 1.0 };
            Ok(())
        }
        fn do_step(&mut self, h: f64) -> Result<(), String> {
            if self.t >= 2.0 {
                panic!("toy panics");
            }
            if self.t >= 1.0 {
                return Err(format!("cannot meet the tolerance at t = {}, x = {}", self.t, self.x));
            }
            self.x = if h == 0.125 { f64::INFINITY } else { self.x * (-h).exp() };
            self.t += h;
            Ok(())
        }
        fn time(&self) -> f64 {
            self.t
        }
        fn solver_summary(&self) -> String {
            String::new()
        }
    }

    static LOG: Mutex<Vec<(u32, String)>> = Mutex::new(Vec::new());

    /// A non-variadic stand-in for the importer's logger: on x86_64 System V the first six
    /// arguments travel in registers either way, so it reads the "%s" argument correctly.
    unsafe extern "C" fn logger(
        _env: sys::fmi2ComponentEnvironment,
        _name: sys::fmi2String,
        status: sys::fmi2Status,
        _category: sys::fmi2String,
        format: sys::fmi2String,
        message: sys::fmi2String,
    ) {
        assert_eq!(std::ffi::CStr::from_ptr(format).to_str().unwrap(), "%s");
        let m = std::ffi::CStr::from_ptr(message).to_string_lossy().into_owned();
        LOG.lock().unwrap().push((status, m));
    }

    fn logging_callbacks() -> sys::fmi2CallbackFunctions {
        sys::fmi2CallbackFunctions {
            logger: Some(unsafe {
                std::mem::transmute::<
                    *const (),
                    unsafe extern "C" fn(
                        sys::fmi2ComponentEnvironment,
                        sys::fmi2String,
                        sys::fmi2Status,
                        sys::fmi2String,
                        sys::fmi2String,
                        ...
                    ),
                >(logger as *const ())
            }),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        }
    }

    fn instance() -> Box<Instance<Toy>> {
        let guid = guid::<Toy>(&Toy::builtin()[0]);
        Box::new(
            Instance::<Toy>::new("toy".into(), Kind::CoSimulation, guid, None, logging_callbacks(), false)
                .ok()
                .unwrap(),
        )
    }

    fn call(i: &mut Instance<Toy>, f: impl FnOnce(&mut Instance<Toy>) -> Status) -> sys::fmi2Status {
        unsafe { with_instance::<Toy>(i as *mut _ as sys::fmi2Component, "test", String::new, f) }
    }

    #[test]
    #[cfg(all(target_arch = "x86_64", unix))]
    fn call_sequence_failures_and_panics() {
        let mut i = instance();
        let err = sys::fmi2Status_fmi2Error;
        // DoStep before initialization: refused, nothing changes.
        assert_eq!(call(&mut i, |i| i.do_step(0.0, 0.1)), err);
        assert_eq!(i.mode(), Mode::Instantiated);
        assert!(LOG.lock().unwrap().iter().any(|(_, m)| m.contains("illegal call sequence")));
        assert_eq!(call(&mut i, |i| i.enter_initialization_mode()), 0);
        assert_eq!(call(&mut i, |i| i.exit_initialization_mode()), 0);
        assert_eq!(call(&mut i, |i| i.exit_initialization_mode()), err);
        // A wrong communication point is refused.
        assert_eq!(call(&mut i, |i| i.do_step(0.5, 0.1)), err);
        for _ in 0..4 {
            assert_eq!(call(&mut i, |i| i.do_step(i.last_successful_time(), 0.25)), 0);
        }
        // A failing step: fmi2Error, logged with time and state, the instance in the error state.
        assert_eq!(call(&mut i, |i| i.do_step(i.last_successful_time(), 0.1)), err);
        assert_eq!(i.mode(), Mode::Error);
        assert!(LOG
            .lock()
            .unwrap()
            .iter()
            .any(|(s, m)| *s == err && m.contains("cannot meet the tolerance at t = 1")));
        // Reset, run to t = 2, then the panic becomes fmi2Fatal.
        assert_eq!(call(&mut i, |i| i.reset()), 0);
        assert_eq!(call(&mut i, |i| i.enter_initialization_mode()), 0);
        assert_eq!(call(&mut i, |i| i.exit_initialization_mode()), 0);
        let s = call(&mut i, |i| {
            i.do_step(0.0, 2.0);
            i.do_step(2.0, 0.1)
        });
        assert_eq!(s, sys::fmi2Status_fmi2Fatal);
        assert_eq!(i.mode(), Mode::Fatal);
        assert!(LOG.lock().unwrap().iter().any(|(_, m)| m.contains("toy panics")));
        assert_eq!(call(&mut i, |i| i.reset()), err);
    }

    /// A resources folder of its own for a test, holding `toy.txt` with the given text.
    fn resources(test: &str, toy: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("eha-fmi-{}-{test}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("toy.txt"), toy).unwrap();
        dir
    }

    fn instantiate(guid: &str, dir: Option<&Path>) -> Result<Instance<Toy>, InstantiateError> {
        let callbacks = sys::fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let uri = dir.map(|d| format!("file://{}", d.display()));
        Instance::<Toy>::new("toy".into(), Kind::CoSimulation, guid.into(), uri, callbacks, false)
    }

    #[test]
    fn the_model_the_resources_describe_is_instantiated_by_its_guid() {
        let dir = resources("described", "n = 3\n");
        let config = Toy::from_resources(&dir).unwrap().unwrap();
        let g = guid::<Toy>(&config);
        assert_ne!(g, guid::<Toy>(&Toy::builtin()[0]));
        let Ok(mut i) = instantiate(&g, Some(&dir)) else { panic!("not instantiated") };
        let mut y = [0.0; 3];
        for _ in 0..2 {
            assert_eq!(i.enter_initialization_mode(), Status::Ok);
            assert_eq!(i.exit_initialization_mode(), Status::Ok);
            assert_eq!(i.get_real(&[0, 1, 2], &mut y), Status::Ok);
            assert_eq!(y, [1.0; 3]);
            assert_eq!(i.get_real(&[3], &mut y), Status::Error, "the resource model has 3 variables");
            // fmi2Reset keeps the model that was instantiated.
            assert_eq!(i.reset(), Status::Ok);
        }
        // The same folder still serves the built-in model to a GUID of that one.
        assert!(instantiate(&guid::<Toy>(&Toy::builtin()[0]), Some(&dir)).is_ok());
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_malformed_description_fails_instantiation_with_its_error_first() {
        let dir = resources("malformed", "n = three\n");
        let Err(InstantiateError(e)) = instantiate("{the described model}", Some(&dir)) else {
            panic!("instantiated")
        };
        let file = dir.join("toy.txt");
        assert!(e.starts_with(&format!("fmi2Instantiate: {}:1: n: expected", file.display())), "{e}");
        assert!(e.contains(&format!("toy {}", guid::<Toy>(&Toy::builtin()[0]))), "{e}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_guid_matching_nothing_lists_what_is_known() {
        let dir = resources("unknown", "n = 2\n");
        let described = guid::<Toy>(&Toy::from_resources(&dir).unwrap().unwrap());
        let builtin = guid::<Toy>(&Toy::builtin()[0]);
        let Err(InstantiateError(e)) = instantiate("{other}", Some(&dir)) else { panic!("instantiated") };
        assert!(e.contains("GUID {other} does not match"), "{e}");
        assert!(e.contains(&format!("toy_resources {described} (described by the resources)")), "{e}");
        assert!(e.contains(&format!("toy {builtin}")), "{e}");
        // Without resources (or with a folder that does not exist) only the built-in one is known.
        for dir in [None, Some(dir.join("missing"))] {
            let Err(InstantiateError(e)) = instantiate("{other}", dir.as_deref()) else { panic!() };
            assert!(e.contains(&format!("toy {builtin})")) && !e.contains("toy_resources"), "{e}");
        }
        let _ = std::fs::remove_dir_all(&dir);
    }

    fn logged(needle: &str) -> Vec<(u32, String)> {
        LOG.lock().unwrap().iter().filter(|(_, m)| m.contains(needle)).cloned().collect()
    }

    fn running(i: &mut Instance<Toy>) {
        assert_eq!(i.enter_initialization_mode(), Status::Ok);
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
    }

    #[test]
    #[cfg(all(target_arch = "x86_64", unix))]
    fn a_state_of_another_model_is_refused_and_changes_nothing() {
        let dir = resources("foreign-state", "n = 3\n");
        let described = guid::<Toy>(&Toy::from_resources(&dir).unwrap().unwrap());
        let Ok(mut other) = instantiate(&described, Some(&dir)) else { panic!("not instantiated") };
        running(&mut other);
        assert_eq!(other.do_step(0.0, 0.5), Status::Ok);
        let foreign = other.get_state().ok().unwrap();
        let mut i = instance();
        running(&mut i);
        assert_eq!(i.do_step(0.0, 0.25), Status::Ok);
        let mut before = [0.0];
        assert_eq!(i.get_real(&[0], &mut before), Status::Ok);
        assert_eq!(call(&mut i, |i| i.set_state(&foreign)), sys::fmi2Status_fmi2Error);
        let m = logged("fmi2SetFMUstate: the FMU state belongs to the model toy_resources");
        assert!(
            m.iter().any(|(_, m)| m.contains(&described) && m.contains("this instance's model toy (GUID")),
            "{m:?}"
        );
        let mut after = [0.0];
        assert_eq!(i.get_real(&[0], &mut after), Status::Ok);
        assert_eq!((i.mode(), i.last_successful_time(), after), (Mode::StepComplete, 0.25, before));
        // Nor can it be serialized under this model's GUID; its own model takes it back.
        assert!(i.serialize(&foreign).is_err());
        assert_eq!(other.set_state(&foreign), Status::Ok);
        // A state of another instance of the same model is this model's.
        let mut twin = instance();
        assert_eq!(twin.set_state(&i.get_state().ok().unwrap()), Status::Ok);
        assert_eq!(twin.last_successful_time(), 0.25);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    #[cfg(all(target_arch = "x86_64", unix))]
    fn a_step_past_the_stop_time_is_refused() {
        let mut i = instance();
        assert_eq!(i.setup_experiment(None, 0.0, Some(0.5)), Status::Ok);
        running(&mut i);
        assert_eq!(i.do_step(0.0, 0.25), Status::Ok);
        assert_eq!(call(&mut i, |i| i.do_step(0.25, 0.3)), sys::fmi2Status_fmi2Error);
        assert!(!logged("past the stopTime = 0.5").is_empty());
        assert_eq!((i.mode(), i.last_successful_time()), (Mode::StepComplete, 0.25), "nothing changed");
        // Up to the stop time, and round-off beyond it (1e-12 s), is allowed.
        assert_eq!(i.do_step(0.25, 0.25 + 1e-12), Status::Ok);
    }

    #[test]
    #[cfg(all(target_arch = "x86_64", unix))]
    fn after_a_failed_step_only_what_fmi_allows_in_the_error_state() {
        let mut i = instance();
        running(&mut i);
        let before_failure = i.get_state().ok().unwrap();
        assert_eq!(i.do_step(0.0, 1.0), Status::Ok);
        assert_eq!(i.do_step(1.0, 0.1), Status::Error);
        assert_eq!(i.mode(), Mode::Error);
        // Refused: terminate, another step, setting values, the status queries.
        assert_eq!(call(&mut i, |i| i.terminate()), sys::fmi2Status_fmi2Error);
        assert!(!logged("fmi2Terminate: illegal call sequence: not allowed in state Error").is_empty());
        assert_eq!(i.do_step(1.0, 0.1), Status::Error);
        assert_eq!(i.require_status_query("fmi2GetRealStatus"), Err(Status::Error));
        assert_eq!(i.mode(), Mode::Error);
        // Allowed: the getters, debug logging, the FMU-state functions, reset.
        let mut y = [0.0];
        assert_eq!(i.get_real(&[0], &mut y), Status::Ok);
        assert_eq!(i.set_debug_logging(true, &[]), Status::Ok);
        let failed = i.get_state().ok().unwrap();
        assert!(i.serialize(&failed).is_ok());
        assert_eq!(i.set_state(&before_failure), Status::Ok);
        assert_eq!((i.mode(), i.last_successful_time()), (Mode::StepComplete, 0.0));
        assert_eq!(i.set_state(&failed), Status::Ok);
        assert_eq!(i.mode(), Mode::Error);
        assert_eq!(i.reset(), Status::Ok);
        assert_eq!(i.mode(), Mode::Instantiated);
        // Terminate is for a run that completed its steps.
        running(&mut i);
        assert_eq!(i.terminate(), Status::Ok);
        assert_eq!(i.mode(), Mode::Terminated);
        assert_eq!(i.require_status_query("fmi2GetBooleanStatus"), Ok(()));
    }

    #[test]
    #[cfg(all(target_arch = "x86_64", unix))]
    fn no_non_finite_value_with_ok() {
        // After a step that overflows, fmi2GetReal is an error naming the variable and value.
        let mut i = instance();
        running(&mut i);
        assert_eq!(i.do_step(0.0, 0.125), Status::Ok);
        let mut y = [0.0];
        assert_eq!(call(&mut i, |i| i.get_real(&[0], &mut y)), sys::fmi2Status_fmi2Error);
        assert!(!logged("fmi2GetReal: x0 = inf is not finite at t = 0.125 s").is_empty());
        // Initialization that leaves a variable undefined is refused; the instance stays in
        // initialization mode and can be repaired (here: by the start time, after a reset).
        let mut i = instance();
        assert_eq!(i.setup_experiment(None, -1.0, None), Status::Ok);
        assert_eq!(i.enter_initialization_mode(), Status::Ok);
        assert_eq!(call(&mut i, |i| i.exit_initialization_mode()), sys::fmi2Status_fmi2Error);
        assert!(!logged("fmi2ExitInitializationMode: x0 = NaN is not finite").is_empty());
        assert_eq!(i.mode(), Mode::InitializationMode);
    }

    #[test]
    #[cfg(all(target_arch = "x86_64", unix))]
    fn a_serialized_state_with_a_non_finite_number_is_refused() {
        let mut i = instance();
        running(&mut i);
        assert_eq!(i.do_step(0.0, 0.25), Status::Ok);
        let state = i.get_state().ok().unwrap();
        let good = i.serialize(&state).unwrap();
        assert!(i.deserialize(&good).is_ok());
        // x = exp(-0.25) is in the payload as 8 little-endian bytes: put NaN, then infinity,
        // there and give the blob a correct checksum.
        let x = (-0.25f64).exp().to_le_bytes();
        let at = good.windows(8).position(|w| w == x).expect("x in the payload");
        for bad in [f64::NAN, f64::NEG_INFINITY] {
            let mut b = good.clone();
            b[at..at + 8].copy_from_slice(&bad.to_le_bytes());
            let n = b.len() - 4;
            let crc = crc32fast::hash(&b[..n]);
            b[n..].copy_from_slice(&crc.to_le_bytes());
            assert_eq!(call(&mut i, |i| i.deserialize(&b).err().unwrap()), sys::fmi2Status_fmi2Error);
        }
        assert!(!logged("the serialized FMU state holds a non-finite number (model.x = NaN)").is_empty());
        assert!(!logged("(model.x = -inf)").is_empty());
    }

    #[test]
    #[cfg(all(target_arch = "x86_64", unix))]
    fn the_log_calls_line_has_the_status_of_the_call() {
        let mut i = Box::new(
            Instance::<Toy>::new(
                "calls".into(),
                Kind::CoSimulation,
                guid::<Toy>(&Toy::builtin()[0]),
                None,
                logging_callbacks(),
                true,
            )
            .ok()
            .unwrap(),
        );
        let c = &mut *i as *mut Instance<Toy> as sys::fmi2Component;
        let s = unsafe { with_instance::<Toy>(c, "fmi2DoStep", || "wrong".into(), |i| i.do_step(0.0, 0.1)) };
        assert_eq!(s, sys::fmi2Status_fmi2Error);
        let line = logged("fmi2DoStep(wrong) -> Error");
        assert_eq!(line.len(), 1, "{line:?}");
        assert_eq!(line[0].0, sys::fmi2Status_fmi2Error, "the line's status is the call's");
        let s = unsafe { with_instance::<Toy>(c, "fmi2Reset", || "right".into(), |i| i.reset()) };
        assert_eq!(s, 0);
        assert_eq!(logged("fmi2Reset(right) -> Ok")[0].0, sys::fmi2Status_fmi2OK);
    }

    fn model_exchange_instance() -> Box<Instance<Toy>> {
        let guid = guid::<Toy>(&Toy::builtin()[0]);
        Box::new(
            Instance::<Toy>::new("me".into(), Kind::ModelExchange, guid, None, logging_callbacks(), false)
                .ok()
                .unwrap(),
        )
    }

    #[test]
    #[cfg(all(target_arch = "x86_64", unix))]
    fn the_model_exchange_call_sequence() {
        let err = sys::fmi2Status_fmi2Error;
        let mut i = model_exchange_instance();
        // Before initialization: only the nominals of the states (the toy has none).
        assert_eq!(i.get_nominals(&mut []), Status::Ok);
        assert_eq!(call(&mut i, |i| i.set_time(0.0)), err);
        assert_eq!(call(&mut i, |i| i.get_derivatives(&mut [])), err);
        running(&mut i);
        assert_eq!(i.mode(), Mode::EventMode, "initialization ends in event mode");
        // Co-Simulation's functions are refused, naming the interface.
        assert_eq!(call(&mut i, |i| i.do_step(0.0, 0.1)), err);
        assert!(!logged(
            "fmi2DoStep: a function of CoSimulation, but this instance was instantiated for ModelExchange"
        )
        .is_empty());
        assert_eq!(i.require_status_query("fmi2GetRealStatus"), Err(Status::Error));
        // States are set in continuous-time mode only; the array sizes must be the model's.
        assert_eq!(call(&mut i, |i| i.set_continuous_states(&[])), err);
        assert_eq!(i.new_discrete_states().ok().unwrap(), EventInfo::default());
        assert_eq!(i.enter_continuous_time_mode(), Status::Ok);
        assert_eq!(call(&mut i, |i| i.new_discrete_states().err().unwrap()), err);
        assert_eq!(i.set_continuous_states(&[]), Status::Ok);
        assert_eq!(call(&mut i, |i| i.set_continuous_states(&[1.0])), err);
        assert!(!logged("fmi2SetContinuousStates: nx = 1, but the model has 0").is_empty());
        assert_eq!(call(&mut i, |i| i.get_event_indicators(&mut [0.0])), err);
        assert_eq!(i.set_time(0.5), Status::Ok);
        assert_eq!(call(&mut i, |i| i.set_time(f64::NAN)), err);
        assert_eq!(i.completed_integrator_step(), Status::Ok);
        assert_eq!(i.enter_event_mode(), Status::Ok);
        assert_eq!(i.set_debug_logging(false, &[]), Status::Ok);
        let state = i.get_state().ok().unwrap();
        assert_eq!(i.enter_continuous_time_mode(), Status::Ok);
        // An FMU state of event mode is not one a Co-Simulation instance can be in...
        let mut cs = instance();
        assert_eq!(call(&mut cs, |i| i.set_state(&state)), err);
        assert!(!logged("was taken in EventMode, a state of the other interface").is_empty());
        let bytes = i.serialize(&state).unwrap();
        assert_eq!(call(&mut cs, |i| i.deserialize(&bytes).err().unwrap()), err);
        // ...nor is stepComplete one of Model Exchange; the ME instance takes its own back.
        running(&mut cs);
        let cs_state = cs.get_state().ok().unwrap();
        assert_eq!(call(&mut i, |i| i.set_state(&cs_state)), err);
        assert_eq!(i.set_state(&i.deserialize(&bytes).ok().unwrap()), Status::Ok);
        assert_eq!(i.mode(), Mode::EventMode);
        assert_eq!(i.terminate(), Status::Ok);
        assert_eq!(call(&mut i, |i| i.enter_event_mode()), err);
    }

    #[test]
    fn a_missing_description_is_named_with_where_it_was_looked_for() {
        let dir = resources("missing-description", "n = 2\n");
        let described = guid::<Toy>(&Toy::from_resources(&dir).unwrap().unwrap());
        std::fs::remove_file(dir.join("toy.txt")).unwrap();
        let Err(InstantiateError(e)) = instantiate(&described, Some(&dir)) else { panic!("instantiated") };
        assert!(e.contains(&format!("the resources folder {} holds no toy.txt", dir.display())), "{e}");
        assert!(!e.contains("toy_resources"), "{e}");
        let gone = dir.join("gone");
        let Err(InstantiateError(e)) = instantiate(&described, Some(&gone)) else { panic!("instantiated") };
        assert!(e.contains(&format!("the resources folder {} does not exist", gone.display())), "{e}");
        let Err(InstantiateError(e)) = instantiate(&described, None) else { panic!("instantiated") };
        assert!(e.contains("the importer gave no fmuResourceLocation"), "{e}");
        // Unreadable: a folder where the file should be.
        std::fs::create_dir(dir.join("toy.txt")).unwrap();
        let Err(InstantiateError(e)) = instantiate(&described, Some(&dir)) else { panic!("instantiated") };
        assert!(e.starts_with(&format!("fmi2Instantiate: {}", dir.join("toy.txt").display())), "{e}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
