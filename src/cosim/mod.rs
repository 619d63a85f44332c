//! FMI 2.0 Co-Simulation semantics in safe Rust: the variable table (declared once per FMU),
//! modelDescription.xml, the state machine, doStep with internal increments and rollback,
//! FMU-state serialization, resource loading. Nothing here is `unsafe`; `fmi2` converts the C
//! calls into calls on `Instance`.

pub mod bending_under_tension_fmu;
pub mod block_fmu;
pub mod crank_press_fmu;
pub mod cutting_fmu;
pub mod draw_bead_fmu;
pub mod fmu_reference;
pub mod instance;
pub mod model_description;
pub mod resources;
pub mod serialization;
pub mod scenario_fmu;
pub mod sliding_block_fmu;
pub mod state_machine;
pub mod tool_life_fmu;
pub mod variables;

pub use instance::{Instance, Logger, SavedState, Slave};

/// fmi2Status.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

/// The FMUs this library implements: model identifier, resource file, constructor, and the
/// generators of its modelDescription.xml and reference page.
pub struct FmuKind {
    pub model_identifier: &'static str,
    pub model_name: &'static str,
    pub description: &'static str,
    pub resource_file: &'static str,
    pub create: fn(&str) -> Result<Box<dyn Slave>, String>,
    /// (start, stop, step) of the DefaultExperiment.
    pub default_experiment: (f64, f64, f64),
    /// modelDescription.xml from the defaults in the resource file (JSON text).
    pub model_description: fn(&FmuKind, &str) -> Result<String, String>,
    /// The FMU reference page (documentation/index.html, docs/fmus/<Id>.html).
    pub reference: fn(&FmuKind, &str) -> Result<String, String>,
}

/// A rig FMU: an FE scenario behind `ScenarioFmu`.
const fn rig<S: scenario_fmu::FmuScenario>(model_name: &'static str, description: &'static str, default_experiment: (f64, f64, f64)) -> FmuKind {
    FmuKind {
        model_identifier: S::MODEL_IDENTIFIER,
        model_name,
        description,
        resource_file: S::RESOURCE_FILE,
        create: |json| scenario_fmu::ScenarioFmu::<S>::new(json).map(|s| Box::new(s) as Box<dyn Slave>),
        default_experiment,
        model_description: scenario_description::<S>,
        reference: scenario_reference::<S>,
    }
}

/// A system-model FMU (press, tool life) behind `BlockFmu`.
const fn block<M: block_fmu::BlockModel>(model_name: &'static str, description: &'static str, default_experiment: (f64, f64, f64)) -> FmuKind {
    FmuKind {
        model_identifier: M::MODEL_IDENTIFIER,
        model_name,
        description,
        resource_file: M::RESOURCE_FILE,
        create: |json| block_fmu::BlockFmu::<M>::new(json).map(|s| Box::new(s) as Box<dyn Slave>),
        default_experiment,
        model_description: block_description::<M>,
        reference: block_reference::<M>,
    }
}

pub const FMUS: &[FmuKind] = &[
    rig::<sliding_block_fmu::SlidingBlockScenario>(
        "wearsim sliding block",
        "Report 3.1: a deformable block pressed on a rigid plane and pulled along it, with mu(alpha) friction and Archard wear",
        (0.0, 2.0, 0.1),
    ),
    // The report's load program: blank holder force on [0, 0.05] s, 30 mm pull on
    // [0.05, 1.05] s in 300 steps.
    rig::<bending_under_tension_fmu::BendingUnderTensionScenario>(
        "wearsim bending under tension",
        "Report 3.2: a strip pressed by a deformable blank holder on a rigid die and pulled over its corner radius, with mu(alpha) friction and Archard wear on die and blank holder",
        (0.0, 1.05, 1.0 / 300.0),
    ),
    // The report's load program: 6.35 mm of bead on [0, 0.1] s in 20 steps, 20 mm of draw
    // on [0.1, 1.1] s in 200.
    rig::<draw_bead_fmu::DrawBeadScenario>(
        "wearsim draw bead simulator",
        "Report 3.3: a strip bent by three fixed rigid rollers and drawn through them, with mu(alpha) friction and Archard wear on the rollers",
        (0.0, 1.1, 0.005),
    ),
    // The report's program: 0.1 mm of punch travel on [0, 1] s in 100 steps.
    rig::<cutting_fmu::CuttingScenario>(
        "wearsim cutting test",
        "Report 3.4: a sheet sheared between a fixed die and a punch moving down, both rigid with sharp edges 0.05 mm apart, with mu(alpha) friction and Archard wear on both tools",
        (0.0, 1.0, 0.01),
    ),
    // Six revolutions at 60 strokes per minute, 128 communication steps each (the press line's
    // step: a power of two, exact in every master's clock).
    block::<crate::press_line::CrankPress>(
        "wearsim crank press",
        "A crank press for the press line: the ram follows the slider-crank motion, the frame springs under the process force, and each revolution is one stroke of the forming tool",
        (0.0, 6.0, 0.0078125),
    ),
    block::<crate::press_line::ToolLife>(
        "wearsim tool life",
        "A tool-life model for the press line: the wear of each finished stroke, the strokes left to a wear limit and when to regrind",
        (0.0, 6.0, 0.0078125),
    ),
];

/// modelDescription.xml of an FMU, from the defaults in its resource file.
pub fn model_description(kind: &FmuKind, resource_json: &str) -> Result<String, String> {
    (kind.model_description)(kind, resource_json)
}

/// The FMU reference page (documentation/index.html, docs/fmus/<Id>.html) of an FMU, from the
/// same variable table as its modelDescription.xml.
pub fn fmu_reference(kind: &FmuKind, resource_json: &str) -> Result<String, String> {
    (kind.reference)(kind, resource_json)
}

fn description_xml<B: Clone>(kind: &FmuKind, table: &variables::VariableTable<B>) -> Result<String, String> {
    let guid = table.guid(kind.model_identifier);
    let (start_time, stop_time, step_size) = kind.default_experiment;
    let info = model_description::DescriptionInfo { model_identifier: kind.model_identifier, model_name: kind.model_name, description: kind.description, guid: &guid, start_time, stop_time, step_size };
    model_description::model_description_xml(&info, table).map_err(|e| e.to_string())
}

fn page_info<'a>(kind: &'a FmuKind, guid: &'a str) -> fmu_reference::PageInfo<'a> {
    fmu_reference::PageInfo {
        model_identifier: kind.model_identifier,
        model_name: kind.model_name,
        description: kind.description,
        guid,
        resource_file: kind.resource_file,
        default_experiment: kind.default_experiment,
    }
}

fn scenario_description<S: scenario_fmu::FmuScenario>(kind: &FmuKind, resource_json: &str) -> Result<String, String> {
    description_xml(kind, scenario_fmu::ScenarioFmu::<S>::new(resource_json)?.table())
}

/// The rig's page also shows the rig drawn from the model its resource file builds.
fn scenario_reference<S: scenario_fmu::FmuScenario>(kind: &FmuKind, resource_json: &str) -> Result<String, String> {
    let fmu = scenario_fmu::ScenarioFmu::<S>::new(resource_json)?;
    let guid = fmu.table().guid(kind.model_identifier);
    let config = S::parse(resource_json)?;
    let sim = S::build(&config)?;
    let info = fmu_reference::ReferenceInfo {
        page: page_info(kind, &guid),
        notes: S::NOTES,
        evaluations_per_increment: S::EVALUATIONS_PER_INCREMENT,
        max_cutbacks_in_row: S::MAX_CUTBACKS_IN_ROW,
        k_over_h: scenario_fmu::Parameters::from_config::<S>(&config).k_over_h,
        strokes: S::STROKES,
        process_window: S::PROCESS_WINDOW,
    };
    fmu_reference::fmu_reference_html(&info, fmu.table(), S::model(&sim)).map_err(|e| e.to_string())
}

fn block_description<M: block_fmu::BlockModel>(kind: &FmuKind, resource_json: &str) -> Result<String, String> {
    description_xml(kind, block_fmu::BlockFmu::<M>::new(resource_json)?.table())
}

fn block_reference<M: block_fmu::BlockModel>(kind: &FmuKind, resource_json: &str) -> Result<String, String> {
    let fmu = block_fmu::BlockFmu::<M>::new(resource_json)?;
    let guid = fmu.table().guid(kind.model_identifier);
    fmu_reference::block_reference_html(&page_info(kind, &guid), M::NOTES, fmu.table()).map_err(|e| e.to_string())
}

/// Creates the slave whose GUID is `guid` from its resource folder.
pub fn instantiate_slave(guid: &str, resource_uri: Option<&str>) -> Result<Box<dyn Slave>, String> {
    let uri = resource_uri.ok_or("no fmuResourceLocation given")?;
    let mut errors = Vec::new();
    // Each FMU ships only its own resource file: the one found (and whose GUID fits) decides.
    for kind in FMUS {
        let json = match resources::read_resource(uri, kind.resource_file) {
            Ok(j) => j,
            Err(e) => {
                errors.push(e);
                continue;
            }
        };
        match (kind.create)(&json) {
            Ok(slave) if slave.guid() == guid => return Ok(slave),
            Ok(slave) => errors.push(format!("{}: GUID {} does not match {guid}", kind.model_identifier, slave.guid())),
            Err(e) => errors.push(e),
        }
    }
    Err(errors.join("; "))
}
