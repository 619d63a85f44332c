//! Helpers shared by the integration tests: the rigs' resource files and variables through the
//! slave layer, and the built FMUs loaded with the `fmi` crate as importer.
#![allow(dead_code)]

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{Common, InstanceCS};
use fmi::traits::FmiImport;
use wearsim::cosim::scenario_fmu::{FmuScenario, ScenarioFmu};

/// The text of resources/<file> (a rig's `RESOURCE_FILE`).
pub fn resource(file: &str) -> String {
    std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources").join(file)).unwrap()
}

/// The value reference of a rig slave's variable `name`.
pub fn vr<S: FmuScenario>(fmu: &ScenarioFmu<S>, name: &str) -> u32 {
    fmu.table().iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}")).value_reference
}

/// dist/<id>.fmu, which ./build_fmu.sh writes (the test command runs it first).
pub fn dist_fmu(id: &str) -> std::path::PathBuf {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("dist/{id}.fmu"));
    assert!(p.exists(), "{} is missing: run ./build_fmu.sh (the test command does)", p.display());
    p
}

pub fn import(id: &str) -> Fmi2Import {
    fmi::import::from_path(dist_fmu(id)).unwrap()
}

/// The value reference of the imported FMU's variable `name`, from its modelDescription.xml.
pub fn import_vr(import: &Fmi2Import, name: &str) -> u32 {
    import.model_description().model_variables.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}")).value_reference
}

/// A co-simulation instance set up at t = 0 and initialized.
pub fn start(import: &Fmi2Import, name: &str) -> InstanceCS {
    let mut inst = import.instantiate_cs(name, false, true).expect("instantiate");
    Common::setup_experiment(&mut inst, None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    inst
}
