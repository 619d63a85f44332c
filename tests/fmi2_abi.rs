//! The C ABI entry points called directly (they are the exported `extern "C"` functions):
//! bad input of every kind gets a logged error and the status the standard asks for, and 2,000
//! random calls never crash and always return a legal status.

use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::Mutex;

use wearsim::cosim::FMUS;
use wearsim::fmi2::*;

const OK: i32 = 0;
const DISCARD: i32 = 2;
const ERROR: i32 = 3;

/// Messages the FMU logged, per test (the environment pointer is the Mutex).
type Log = Mutex<Vec<(i32, String)>>;

unsafe extern "C" fn logger(env: *mut c_void, _name: *const c_char, status: i32, _category: *const c_char, _fmt: *const c_char, message: *const c_char) {
    // The FMU always logs with the format "%s", so the message is the fourth string.
    let log = unsafe { &*(env as *const Log) };
    let text = unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned();
    log.lock().unwrap().push((status, text));
}

fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    // SAFETY: the FMU calls the logger with exactly (env, name, status, category, "%s", message);
    // the non-variadic function reads those six arguments (x86-64 SysV passes them alike).
    let logger_fn: fmi2CallbackLogger = unsafe { std::mem::transmute::<*const (), fmi2CallbackLogger>(logger as *const ()) };
    fmi2CallbackFunctions { logger: logger_fn, allocateMemory: None, freeMemory: None, stepFinished: None, componentEnvironment: log as *const Log as *mut c_void }
}

fn resources_uri() -> CString {
    CString::new(format!("file://{}/resources", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

fn guid() -> CString {
    let json = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/sliding_block.json")).unwrap();
    CString::new((FMUS[0].create)(&json).unwrap().guid()).unwrap()
}

fn instantiate(log: &Log, cb: &fmi2CallbackFunctions) -> fmi2Component {
    let name = CString::new("abi").unwrap();
    let _ = log;
    fmi2Instantiate(name.as_ptr(), 1, guid().as_ptr(), resources_uri().as_ptr(), cb, 0, 0)
}

/// An initialized sliding block whose steps may take 2 internal increments of at most 0.25 s.
fn limited_to_two_increments_of_a_quarter(log: &Log, cb: &fmi2CallbackFunctions) -> fmi2Component {
    let c = instantiate(log, cb);
    let (frac, limit) = (vr_of("max_increment"), vr_of("max_increments_per_step"));
    assert_eq!(fmi2SetReal(c, &frac, 1, &0.25), OK);
    assert_eq!(fmi2SetInteger(c, &limit, 1, &2), OK);
    assert_eq!(fmi2EnterInitializationMode(c), OK);
    assert_eq!(fmi2ExitInitializationMode(c), OK);
    c
}

fn vr_of(name: &str) -> u32 {
    let json = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/sliding_block.json")).unwrap();
    let fmu = wearsim::cosim::sliding_block_fmu::SlidingBlockFmu::new(&json).unwrap();
    let vr = fmu.table().iter().find(|v| v.name == name).unwrap().value_reference;
    vr
}

fn last_message(log: &Log) -> String {
    log.lock().unwrap().last().map(|m| m.1.clone()).unwrap_or_default()
}

fn get(c: fmi2Component, vr: u32) -> f64 {
    let mut v = 0.0;
    assert_eq!(fmi2GetReal(c, &vr, 1, &mut v), OK);
    v
}

#[test]
fn bad_input_is_refused_with_a_logged_error_and_no_state_change() {
    let log: Log = Mutex::new(Vec::new());
    let cb = callbacks(&log);
    let (u, f, mu0, nu, e) = (vr_of("tool_displacement"), vr_of("blank_holder_force"), vr_of("mu0"), vr_of("nu"), vr_of("E"));

    // Out-of-range parameters before initialization: fmi2Error, value unchanged.
    let c = instantiate(&log, &cb);
    for (vr, bad) in [(mu0, -0.1), (nu, 0.5), (e, 0.0), (e, -1.0), (mu0, f64::NAN)] {
        assert_eq!(fmi2SetReal(c, &vr, 1, &bad), ERROR, "vr {vr} = {bad}");
        assert!(last_message(&log).contains("must"), "{}", last_message(&log));
    }
    assert_eq!(fmi2EnterInitializationMode(c), OK);
    assert_eq!(get(c, mu0), 0.1);
    assert_eq!(fmi2ExitInitializationMode(c), OK);
    // A fixed parameter after initialization.
    assert_eq!(fmi2SetReal(c, &mu0, 1, &0.2), ERROR);
    assert!(last_message(&log).contains("cannot be set"));
    // NaN and infinite inputs; unknown value references; null pointers.
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(fmi2SetReal(c, &u, 1, &bad), ERROR);
    }
    assert_eq!(get(c, u), 0.0);
    assert_eq!(fmi2SetReal(c, &99_999, 1, &1.0), ERROR);
    assert!(last_message(&log).contains("unknown value reference"));
    let mut out = 0.0;
    assert_eq!(fmi2GetReal(c, &99_999, 1, &mut out), ERROR);
    assert_eq!(fmi2GetReal(c, std::ptr::null(), 1, &mut out), ERROR);
    assert_eq!(fmi2SetReal(c, &u, 1, std::ptr::null()), ERROR);
    assert_eq!(fmi2DoStep(std::ptr::null_mut(), 0.0, 0.1, 1), ERROR);
    // Zero, negative, NaN step; wrong communication point; wrong call order.
    for h in [0.0, -0.1, f64::NAN, f64::INFINITY] {
        assert_eq!(fmi2DoStep(c, 0.0, h, 1), ERROR, "h = {h}");
    }
    assert_eq!(fmi2DoStep(c, 0.5, 0.1, 1), ERROR);
    assert!(last_message(&log).contains("communication point"));
    assert_eq!(fmi2EnterInitializationMode(c), ERROR);
    assert!(last_message(&log).contains("not allowed"));
    // After all that the instance still steps normally.
    assert_eq!(fmi2SetReal(c, &f, 1, &100.0), OK);
    assert_eq!(fmi2DoStep(c, 0.0, 0.5, 1), OK);
    assert!((get(c, vr_of("normal_force")) - 100.0).abs() < 1e-6);
    fmi2FreeInstance(c);
}

#[test]
fn missing_or_broken_resources_fail_instantiation_with_the_path_in_the_log() {
    let log: Log = Mutex::new(Vec::new());
    let cb = callbacks(&log);
    let name = CString::new("r").unwrap();
    let missing = CString::new("file:///nonexistent/resources").unwrap();
    assert!(fmi2Instantiate(name.as_ptr(), 1, guid().as_ptr(), missing.as_ptr(), &cb, 0, 0).is_null());
    assert!(last_message(&log).contains("/nonexistent/resources/sliding_block.json"), "{}", last_message(&log));

    let dir = std::env::temp_dir().join(format!("wearsim broken {}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("sliding_block.json"), "{\n  \"block_width\": 10.0,\n  \"elements_x\": oops\n}\n").unwrap();
    let uri = CString::new(format!("file://{}", dir.display()).replace(' ', "%20")).unwrap();
    assert!(fmi2Instantiate(name.as_ptr(), 1, guid().as_ptr(), uri.as_ptr(), &cb, 0, 0).is_null());
    let msg = last_message(&log);
    assert!(msg.contains("line 3") && msg.contains("column"), "{msg}");
    // Wrong GUID and wrong FMU type.
    let wrong = CString::new("{not-the-guid}").unwrap();
    assert!(fmi2Instantiate(name.as_ptr(), 1, wrong.as_ptr(), resources_uri().as_ptr(), &cb, 0, 0).is_null());
    assert!(last_message(&log).contains("GUID"));
    assert!(fmi2Instantiate(name.as_ptr(), 0, guid().as_ptr(), resources_uri().as_ptr(), &cb, 0, 0).is_null());
    assert!(fmi2Instantiate(name.as_ptr(), 1, guid().as_ptr(), resources_uri().as_ptr(), std::ptr::null(), 0, 0).is_null());
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_same_step_discarded_twice_asks_the_master_to_terminate() {
    // FMI 2.0 §4.2.3: after fmi2Discard a master asks fmi2GetBooleanStatus(fmi2Terminated).
    // The slave is deterministic, so the same request (time, step, state and inputs) discarded
    // a second time cannot succeed: it answers true then, and a master that retries a step as
    // it was (fmpy's simulate) stops instead of retrying without end. A changed request (a
    // smaller step) is tried as any, and a success clears the answer.
    let log: Log = Mutex::new(Vec::new());
    let cb = callbacks(&log);
    let c = limited_to_two_increments_of_a_quarter(&log, &cb);
    let f = vr_of("blank_holder_force");
    assert_eq!(fmi2SetReal(c, &f, 1, &200.0), OK);
    let terminated = |c| {
        let mut v = fmi2False;
        assert_eq!(fmi2GetBooleanStatus(c, 3, &mut v), OK);
        v
    };
    assert_eq!(fmi2DoStep(c, 0.0, 1.0, 1), DISCARD);
    assert_eq!(terminated(c), fmi2False);
    assert_eq!(fmi2DoStep(c, 0.0, 0.75, 1), DISCARD);
    assert_eq!(terminated(c), fmi2False, "another step size is another request");
    assert_eq!(fmi2DoStep(c, 0.0, 0.75, 1), DISCARD);
    assert_eq!(terminated(c), fmi2True);
    assert!(last_message(&log).contains("asks to terminate"), "{}", last_message(&log));
    assert_eq!(fmi2DoStep(c, 0.0, 0.25, 1), OK);
    assert_eq!(terminated(c), fmi2False);
    fmi2FreeInstance(c);
}

#[test]
fn a_step_that_cannot_finish_is_discarded_and_a_smaller_step_succeeds() {
    // max_increments_per_step = 2 with internal increments of at most 0.25: a step of 1 needs
    // 4 increments and is discarded with the instance unchanged; a step of 0.25 passes.
    let log: Log = Mutex::new(Vec::new());
    let cb = callbacks(&log);
    let c = limited_to_two_increments_of_a_quarter(&log, &cb);
    let (f, pull_vr) = (vr_of("blank_holder_force"), vr_of("normal_force"));
    let mut before = vec![0u8; 0];
    let mut size = 0usize;
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(fmi2GetFMUstate(c, &mut state), OK);
    assert_eq!(fmi2SerializedFMUstateSize(c, state, &mut size), OK);
    before.resize(size, 0);
    assert_eq!(fmi2SerializeFMUstate(c, state, before.as_mut_ptr() as *mut c_char, size), OK);

    assert_eq!(fmi2SetReal(c, &f, 1, &200.0), OK);
    assert_eq!(fmi2DoStep(c, 0.0, 1.0, 1), DISCARD);
    assert!(last_message(&log).contains("increments"), "{}", last_message(&log));
    let mut t = 0.0;
    assert_eq!(fmi2GetRealStatus(c, 2, &mut t), OK);
    assert_eq!(t, 0.0);
    assert_eq!(get(c, pull_vr), 0.0);
    // Everything but the new input value is as before the step.
    assert_eq!(fmi2SetReal(c, &f, 1, &0.0), OK);
    let mut after_state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(fmi2GetFMUstate(c, &mut after_state), OK);
    let mut after = vec![0u8; size];
    assert_eq!(fmi2SerializedFMUstateSize(c, after_state, &mut size), OK);
    assert_eq!(after.len(), size);
    assert_eq!(fmi2SerializeFMUstate(c, after_state, after.as_mut_ptr() as *mut c_char, size), OK);
    assert_eq!(before, after, "a discarded step must leave the instance exactly as before");

    assert_eq!(fmi2SetReal(c, &f, 1, &50.0), OK);
    assert_eq!(fmi2DoStep(c, 0.0, 0.25, 1), OK);
    assert!((get(c, pull_vr) - 50.0).abs() < 1e-6);
    assert_eq!(fmi2FreeFMUstate(c, &mut state), OK);
    assert_eq!(fmi2FreeFMUstate(c, &mut after_state), OK);
    assert!(state.is_null());
    fmi2FreeInstance(c);
}

/// xorshift64*: a dependency-free generator, seeded so the sequence is reproducible.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn value(&mut self) -> f64 {
        match self.below(8) {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => -1e30,
            3 => 0.0,
            4 => -(self.below(1000) as f64) / 100.0,
            _ => self.below(100_000) as f64 / 1000.0,
        }
    }
}

#[test]
fn two_thousand_random_calls_never_crash_and_return_legal_statuses() {
    let log: Log = Mutex::new(Vec::new());
    let cb = callbacks(&log);
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut c = instantiate(&log, &cb);
    assert!(!c.is_null());
    let mut states: Vec<fmi2FMUstate> = Vec::new();
    let mut statuses = [0usize; 6];
    for _ in 0..2000 {
        let target = if rng.below(20) == 0 { std::ptr::null_mut() } else { c };
        let vr = rng.below(70) as u32;
        let status = match rng.below(22) {
            0 => fmi2SetupExperiment(target, 0, 0.0, rng.value(), rng.below(2) as i32, rng.value()),
            1 => fmi2EnterInitializationMode(target),
            2 => fmi2ExitInitializationMode(target),
            3 | 4 | 5 => {
                let v = rng.value();
                fmi2SetReal(target, &vr, 1, &v)
            }
            6 => {
                let v = rng.below(20) as i32 - 5;
                fmi2SetInteger(target, &vr, 1, &v)
            }
            7 => {
                let mut v = 0.0;
                fmi2GetReal(target, &vr, 1, &mut v)
            }
            8 => {
                let mut v = 0;
                fmi2GetInteger(target, &vr, 1, &mut v)
            }
            9 => {
                let mut v = 0;
                fmi2GetBoolean(target, &vr, 1, &mut v)
            }
            10 | 11 | 12 => {
                let mut t = 0.0;
                let _ = fmi2GetRealStatus(c, 2, &mut t);
                let h = if rng.below(4) == 0 { rng.value() } else { 0.01 + rng.below(20) as f64 * 0.01 };
                let t = if rng.below(5) == 0 { rng.value() } else { t };
                fmi2DoStep(target, t, h, 1)
            }
            13 => {
                let mut s: fmi2FMUstate = std::ptr::null_mut();
                let st = fmi2GetFMUstate(target, &mut s);
                if !s.is_null() {
                    states.push(s);
                }
                st
            }
            14 if !states.is_empty() => {
                let s = states[rng.below(states.len() as u64) as usize];
                fmi2SetFMUstate(target, s)
            }
            15 if !states.is_empty() => {
                let mut s = states.swap_remove(rng.below(states.len() as u64) as usize);
                fmi2FreeFMUstate(c, &mut s)
            }
            16 if !states.is_empty() => {
                let s = states[rng.below(states.len() as u64) as usize];
                let mut size = 0;
                let st = fmi2SerializedFMUstateSize(target, s, &mut size);
                if st == OK {
                    let mut buf = vec![0 as c_char; size];
                    if rng.below(3) == 0 && size > 20 {
                        buf.truncate(size - 5); // too small a buffer
                    }
                    let st2 = fmi2SerializeFMUstate(target, s, buf.as_mut_ptr(), buf.len());
                    if st2 == OK {
                        if rng.below(2) == 0 {
                            let k = rng.below(buf.len() as u64) as usize;
                            buf[k] ^= 0x5a; // corrupt a byte
                        }
                        let mut out: fmi2FMUstate = std::ptr::null_mut();
                        let st3 = fmi2DeSerializeFMUstate(target, buf.as_ptr(), buf.len(), &mut out);
                        if !out.is_null() {
                            states.push(out);
                        }
                        st3
                    } else {
                        st2
                    }
                } else {
                    st
                }
            }
            17 => fmi2Terminate(target),
            18 => fmi2Reset(target),
            19 => fmi2GetReal(target, std::ptr::null(), 1, std::ptr::null_mut()),
            20 => {
                let mut v: fmi2Boolean = 0;
                fmi2GetBooleanStatus(target, 3, &mut v)
            }
            _ => {
                if rng.below(50) == 0 {
                    // Free and instantiate anew now and then.
                    for mut s in states.drain(..) {
                        fmi2FreeFMUstate(c, &mut s);
                    }
                    fmi2FreeInstance(c);
                    c = instantiate(&log, &cb);
                    assert!(!c.is_null());
                    OK
                } else {
                    fmi2SetDebugLogging(target, rng.below(2) as i32, 0, std::ptr::null())
                }
            }
        };
        assert!((0..=3).contains(&status), "illegal or fatal status {status}: {:?}", log.lock().unwrap().last());
        statuses[status as usize] += 1;
    }
    for mut s in states.drain(..) {
        fmi2FreeFMUstate(c, &mut s);
    }
    fmi2FreeInstance(c);
    println!("statuses OK/Warning/Discard/Error: {:?}", &statuses[..4]);
    assert!(statuses[OK as usize] > 100 && statuses[ERROR as usize] > 100, "{statuses:?}");
}
