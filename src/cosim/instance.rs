//! One FMU instance in safe Rust: the state machine around a scenario slave, argument checks,
//! logging and FMU-state snapshots. The C boundary (`fmi2`) only converts pointers.

use super::state_machine::{allowed, mask, FmiState};
use super::variables::{Causality, VarType, Variability};
use super::Status;

/// Log sink: (status, category, message).
pub type Logger = Box<dyn Fn(Status, &str, &str) + Send>;

/// The variable layer of a scenario FMU (values in SI units).
pub trait Slave: Send {
    fn model_identifier(&self) -> &'static str;
    fn guid(&self) -> String;
    /// (type, causality, variability) of a value reference, `None` if unknown.
    fn variable(&self, vr: u32) -> Option<(VarType, Causality, Variability)>;
    fn get(&self, vr: u32) -> f64;
    /// Sets a value; `Err` with a reason when it is out of range.
    fn set(&mut self, vr: u32, value: f64) -> Result<(), String>;
    /// Builds the model from the parameters (exit of initialization mode).
    fn initialize(&mut self, start_time: f64) -> Result<(), String>;
    /// Advances from `t` by `h`. `Err` when it cannot converge: the slave must then be exactly
    /// as before the call.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String>;
    fn time(&self) -> f64;
    /// The complete state as self-contained bytes (magic number, format version, GUID).
    fn serialize(&self) -> Vec<u8>;
    /// Restores a state from `serialize`; refuses bytes of another FMU or version and is then
    /// unchanged.
    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), String>;
    /// Back to the freshly instantiated slave (parameters at their defaults).
    fn reset(&mut self) -> Result<(), String>;
    /// A warning about the last successful step (the step's result stands, but the master
    /// should know, e.g. that the workpiece necks): logged and answered with fmi2Warning.
    fn take_warning(&mut self) -> Option<String> {
        None
    }
}

pub struct Instance {
    pub name: String,
    state: FmiState,
    slave: Box<dyn Slave>,
    logger: Logger,
    pub debug_logging: bool,
    start_time: f64,
    stop_time: Option<f64>,
    last_step_status: Status,
    /// The last discarded request: its communication point, its step and a hash of the slave's
    /// state, inputs included.
    discarded: Option<(f64, f64, u64)>,
    /// The same request was discarded twice in a row. The slave is deterministic, so it cannot
    /// succeed: fmi2GetBooleanStatus(fmi2Terminated) says so, and a master that retries a
    /// discarded step as it was (fmpy does) stops instead of retrying without end.
    terminate_requested: bool,
}

/// Saved FMU state (fmi2GetFMUstate): the state machine's state and the slave's bytes.
pub struct SavedState {
    state: FmiState,
    bytes: Vec<u8>,
}

impl Instance {
    pub fn new(name: &str, slave: Box<dyn Slave>, logger: Logger, debug_logging: bool) -> Self {
        Instance { name: name.into(), state: FmiState::Instantiated, slave, logger, debug_logging, start_time: 0.0, stop_time: None, last_step_status: Status::Ok, discarded: None, terminate_requested: false }
    }

    pub fn log(&self, status: Status, category: &str, message: &str) {
        if status != Status::Ok || self.debug_logging {
            (self.logger)(status, category, message);
        }
    }

    fn error(&self, message: &str) -> Status {
        self.log(Status::Error, "logStatusError", message);
        Status::Error
    }

    /// Checks the call against the state machine.
    pub fn check(&self, function: &str, mask: u32) -> Result<(), Status> {
        if allowed(self.state, mask) {
            Ok(())
        } else {
            Err(self.error(&format!("{function} is not allowed in state {:?}", self.state)))
        }
    }

    pub fn state(&self) -> FmiState {
        self.state
    }

    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Status {
        if let Err(s) = self.check("fmi2SetupExperiment", mask::SETUP_EXPERIMENT) {
            return s;
        }
        if !start_time.is_finite() || stop_time.is_some_and(|t| !t.is_finite() || t < start_time) {
            return self.error(&format!("fmi2SetupExperiment: invalid start time {start_time} or stop time {stop_time:?}"));
        }
        self.start_time = start_time;
        self.stop_time = stop_time;
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.check("fmi2EnterInitializationMode", mask::ENTER_INITIALIZATION_MODE) {
            return s;
        }
        self.state = FmiState::InitializationMode;
        Status::Ok
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.check("fmi2ExitInitializationMode", mask::EXIT_INITIALIZATION_MODE) {
            return s;
        }
        match self.slave.initialize(self.start_time) {
            Ok(()) => {
                self.state = FmiState::StepComplete;
                Status::Ok
            }
            Err(e) => self.error(&format!("fmi2ExitInitializationMode: {e}")),
        }
    }

    pub fn terminate(&mut self) -> Status {
        if let Err(s) = self.check("fmi2Terminate", mask::TERMINATE) {
            return s;
        }
        self.state = FmiState::Terminated;
        Status::Ok
    }

    pub fn reset(&mut self) -> Status {
        if let Err(s) = self.check("fmi2Reset", mask::RESET) {
            return s;
        }
        match self.slave.reset() {
            Ok(()) => {
                self.state = FmiState::Instantiated;
                self.start_time = 0.0;
                self.stop_time = None;
                (self.discarded, self.terminate_requested) = (None, false);
                Status::Ok
            }
            Err(e) => self.error(&format!("fmi2Reset: {e}")),
        }
    }

    /// Values by value reference; `ty` is the type of the calling function.
    pub fn get(&self, function: &str, ty: VarType, vrs: &[u32], out: &mut dyn FnMut(usize, f64)) -> Status {
        if let Err(s) = self.check(function, mask::GET_VALUES) {
            return s;
        }
        for (i, vr) in vrs.iter().enumerate() {
            match self.slave.variable(*vr) {
                Some((t, _, _)) if t == ty => out(i, self.slave.get(*vr)),
                Some((t, _, _)) => return self.error(&format!("{function}: value reference {vr} is a {t:?} variable")),
                None => return self.error(&format!("{function}: unknown value reference {vr}")),
            }
        }
        Status::Ok
    }

    /// Checks every value first, then sets them all, so a refused call changes nothing.
    pub fn set(&mut self, function: &str, ty: VarType, vrs: &[u32], values: &[f64]) -> Status {
        if let Err(s) = self.check(function, mask::SET_VALUES) {
            return s;
        }
        for vr in vrs {
            let Some((t, causality, variability)) = self.slave.variable(*vr) else {
                return self.error(&format!("{function}: unknown value reference {vr}"));
            };
            if t != ty {
                return self.error(&format!("{function}: value reference {vr} is a {t:?} variable"));
            }
            let settable = match (causality, variability) {
                (Causality::Input, _) => true,
                (Causality::Parameter, Variability::Fixed) => matches!(self.state, FmiState::Instantiated | FmiState::InitializationMode),
                _ => false,
            };
            if !settable {
                return self.error(&format!("{function}: value reference {vr} ({causality:?}, {variability:?}) cannot be set in state {:?}", self.state));
            }
        }
        let before = (vrs.len() > 1).then(|| self.slave.serialize());
        for (vr, v) in vrs.iter().zip(values) {
            if let Err(e) = self.slave.set(*vr, *v) {
                if let Some(b) = &before {
                    let _ = self.slave.deserialize(b);
                }
                return self.error(&format!("{function}: value reference {vr}: {e}"));
            }
        }
        Status::Ok
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        if let Err(s) = self.check("fmi2DoStep", mask::DO_STEP) {
            return s;
        }
        let now = self.slave.time();
        if !(h.is_finite() && h > 0.0) {
            return self.error(&format!("fmi2DoStep: communication step size must be finite and > 0 (got {h})"));
        }
        if !t.is_finite() || (t - now).abs() > 1e-9 * now.abs().max(1.0) {
            return self.error(&format!("fmi2DoStep: communication point {t} is not the current time {now}"));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop * (1.0 + 1e-12) + 1e-12 {
                return self.error(&format!("fmi2DoStep: step to {} beyond the stop time {stop}", t + h));
            }
        }
        let result = self.slave.do_step(now, h);
        if result.is_ok() {
            (self.discarded, self.terminate_requested) = (None, false);
        }
        match result {
            Ok(()) => match self.slave.take_warning() {
                Some(w) => {
                    self.log(Status::Warning, "logStatusWarning", &format!("fmi2DoStep from t = {now} with h = {h}: {w}"));
                    self.last_step_status = Status::Warning;
                    Status::Warning
                }
                None => {
                    self.last_step_status = Status::Ok;
                    Status::Ok
                }
            },
            Err(e) => {
                // The slave is exactly as before: the master may retry with a smaller step.
                self.log(Status::Discard, "logStatusDiscard", &format!("fmi2DoStep from t = {now} with h = {h}: {e}; state left as before the step"));
                self.last_step_status = Status::Discard;
                let request = (now, h, state_hash(&self.slave.serialize()));
                self.terminate_requested = self.discarded == Some(request);
                if self.terminate_requested {
                    self.log(Status::Discard, "logStatusDiscard", "fmi2DoStep: the same step failed twice with the same state and inputs; it cannot succeed, so the slave asks to terminate (fmi2Terminated)");
                }
                self.discarded = Some(request);
                Status::Discard
            }
        }
    }

    pub fn last_successful_time(&self) -> f64 {
        self.slave.time()
    }

    pub fn last_step_status(&self) -> Status {
        self.last_step_status
    }

    /// fmi2GetBooleanStatus(fmi2Terminated): whether the slave asks the master to stop.
    pub fn terminate_requested(&self) -> bool {
        self.terminate_requested
    }

    pub fn get_fmu_state(&self) -> Result<SavedState, Status> {
        self.check("fmi2GetFMUstate", mask::FMU_STATE)?;
        Ok(SavedState { state: self.state, bytes: self.slave.serialize() })
    }

    pub fn set_fmu_state(&mut self, saved: &SavedState) -> Status {
        if let Err(s) = self.check("fmi2SetFMUstate", mask::FMU_STATE) {
            return s;
        }
        match self.slave.deserialize(&saved.bytes) {
            Ok(()) => {
                self.state = saved.state;
                Status::Ok
            }
            Err(e) => self.error(&format!("fmi2SetFMUstate: {e}")),
        }
    }

    /// Serialized form of a saved state: one byte of state-machine state, then the slave's bytes.
    pub fn serialize(&self, saved: &SavedState) -> Result<Vec<u8>, Status> {
        self.check("fmi2SerializeFMUstate", mask::FMU_STATE)?;
        let mut bytes = Vec::with_capacity(1 + saved.bytes.len());
        bytes.push(state_code(saved.state));
        bytes.extend_from_slice(&saved.bytes);
        Ok(bytes)
    }

    pub fn deserialize(&mut self, bytes: &[u8]) -> Result<SavedState, Status> {
        self.check("fmi2DeSerializeFMUstate", mask::FMU_STATE)?;
        let Some((code, rest)) = bytes.split_first() else {
            return Err(self.error("fmi2DeSerializeFMUstate: empty buffer"));
        };
        let Some(state) = state_from_code(*code) else {
            return Err(self.error("fmi2DeSerializeFMUstate: not a wearsim FMU state"));
        };
        // Validate the bytes now (magic, version, GUID, content) without changing the instance.
        let current = self.slave.serialize();
        let checked = self.slave.deserialize(rest);
        let _ = self.slave.deserialize(&current);
        match checked {
            Ok(()) => Ok(SavedState { state, bytes: rest.to_vec() }),
            Err(e) => Err(self.error(&format!("fmi2DeSerializeFMUstate: {e}"))),
        }
    }
}

fn state_code(s: FmiState) -> u8 {
    s.bit().trailing_zeros() as u8
}

fn state_from_code(c: u8) -> Option<FmiState> {
    [FmiState::Instantiated, FmiState::InitializationMode, FmiState::StepComplete, FmiState::StepFailed, FmiState::StepCanceled, FmiState::Terminated, FmiState::Error]
        .into_iter()
        .find(|s| state_code(*s) == c)
}

/// A hash of a serialized slave state, to recognize a request that was discarded before.
fn state_hash(bytes: &[u8]) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    bytes.hash(&mut h);
    h.finish()
}
