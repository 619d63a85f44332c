//! The checked-in modelDescription/<Id>.xml must be what the variable table generates
//! (regenerate with `cargo run --bin package_fmu -- --write-model-descriptions`).

use wearsim::cosim::{model_description, FMUS};

#[test]
fn checked_in_model_descriptions_are_not_stale() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    for kind in FMUS {
        let json = std::fs::read_to_string(root.join("resources").join(kind.resource_file)).unwrap();
        let generated = model_description(kind, &json).unwrap();
        let path = root.join("modelDescription").join(format!("{}.xml", kind.model_identifier));
        let checked_in = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(generated == checked_in, "{} is stale: run `cargo run --bin package_fmu -- --write-model-descriptions`", path.display());
        assert!(generated.contains(&format!("modelIdentifier=\"{}\"", kind.model_identifier)));
    }
}
