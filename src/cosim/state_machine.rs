//! The FMI 2.0 Co-Simulation state machine: one state bit each, one allowed-state mask per
//! function (FMI 2.0 standard, §4.2.4, table of the calling sequence).

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum FmiState {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    StepComplete = 1 << 2,
    StepFailed = 1 << 3,
    StepCanceled = 1 << 4,
    Terminated = 1 << 5,
    Error = 1 << 6,
}

impl FmiState {
    pub fn bit(self) -> u32 {
        self as u32
    }
}

/// Allowed-state masks.
pub mod mask {
    use super::FmiState::*;
    const I: u32 = Instantiated as u32;
    const INIT: u32 = InitializationMode as u32;
    const OK: u32 = StepComplete as u32;
    const FAILED: u32 = StepFailed as u32;
    const CANCELED: u32 = StepCanceled as u32;
    const TERM: u32 = Terminated as u32;
    const ERR: u32 = Error as u32;

    pub const SET_DEBUG_LOGGING: u32 = I | INIT | OK | FAILED | CANCELED | TERM | ERR;
    pub const FREE_INSTANCE: u32 = SET_DEBUG_LOGGING;
    pub const SETUP_EXPERIMENT: u32 = I;
    pub const ENTER_INITIALIZATION_MODE: u32 = I;
    pub const EXIT_INITIALIZATION_MODE: u32 = INIT;
    pub const TERMINATE: u32 = OK | FAILED;
    pub const RESET: u32 = SET_DEBUG_LOGGING;
    pub const GET_VALUES: u32 = INIT | OK | FAILED | CANCELED | TERM | ERR;
    pub const SET_VALUES: u32 = I | INIT | OK;
    pub const FMU_STATE: u32 = SET_DEBUG_LOGGING;
    pub const DIRECTIONAL_DERIVATIVE: u32 = GET_VALUES;
    pub const SET_INPUT_DERIVATIVES: u32 = I | INIT | OK;
    pub const GET_OUTPUT_DERIVATIVES: u32 = OK | FAILED | CANCELED | TERM | ERR;
    pub const DO_STEP: u32 = OK;
    pub const CANCEL_STEP: u32 = 0;
    pub const GET_STATUS: u32 = OK | FAILED | CANCELED | TERM;
}

pub fn allowed(state: FmiState, mask: u32) -> bool {
    state.bit() & mask != 0
}
