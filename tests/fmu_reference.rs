//! The FMU reference pages: the checked-in docs/fmus/<Id>.html must be what the variable table
//! generates (regenerate with `cargo run --bin package_fmu -- --write-model-descriptions`), and
//! each page must list every ScalarVariable of the modelDescription.xml with the same
//! causality, variability, unit and start (read back from both files with quick-xml's reader).

use std::collections::HashMap;

use quick_xml::events::Event;
use quick_xml::Reader;
use wearsim::cosim::{fmu_reference, model_description, FMUS};

fn root() -> &'static std::path::Path {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn attr(e: &quick_xml::events::BytesStart<'_>, name: &str) -> Option<String> {
    e.try_get_attribute(name).unwrap().map(|a| a.unescape_value().unwrap().into_owned())
}

/// name -> [causality, variability, unit, start] from modelDescription.xml.
fn model_variables(xml: &str) -> Vec<(String, [String; 4])> {
    let mut r = Reader::from_str(xml);
    let mut out = Vec::new();
    let mut current: Option<(String, String, String)> = None;
    loop {
        match r.read_event().unwrap() {
            Event::Start(e) if e.name().as_ref() == b"ScalarVariable" => {
                current = Some((attr(&e, "name").unwrap(), attr(&e, "causality").unwrap_or_default(), attr(&e, "variability").unwrap_or_default()));
            }
            Event::Empty(e) if current.is_some() && matches!(e.name().as_ref(), b"Real" | b"Integer" | b"Boolean") => {
                let (name, causality, variability) = current.take().unwrap();
                out.push((name, [causality, variability, attr(&e, "unit").unwrap_or_default(), attr(&e, "start").unwrap_or_default()]));
            }
            Event::Eof => break,
            _ => {}
        }
    }
    out
}

/// Row id -> cell texts of every `<tr id="var-...">` of the page.
fn page_rows(html: &str) -> HashMap<String, Vec<String>> {
    let mut r = Reader::from_str(html);
    let mut rows = HashMap::new();
    let mut row: Option<(String, Vec<String>)> = None;
    let mut in_cell = false;
    loop {
        match r.read_event().unwrap() {
            Event::Start(e) if e.name().as_ref() == b"tr" => row = attr(&e, "id").map(|id| (id, Vec::new())),
            Event::Start(e) if e.name().as_ref() == b"td" => {
                in_cell = true;
                if let Some((_, cells)) = &mut row {
                    cells.push(String::new());
                }
            }
            Event::Text(t) if in_cell => {
                if let Some((_, cells)) = &mut row {
                    cells.last_mut().unwrap().push_str(&t.unescape().unwrap());
                }
            }
            Event::End(e) if e.name().as_ref() == b"td" => in_cell = false,
            Event::End(e) if e.name().as_ref() == b"tr" => {
                if let Some((id, cells)) = row.take() {
                    rows.insert(id, cells);
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    rows
}

/// The FE rigs; the other FMUs are the press line's system models.
const RIGS: [&str; 4] = ["SlidingBlock", "BendingUnderTension", "DrawBead", "Cutting"];

#[test]
fn checked_in_fmu_references_are_not_stale() {
    for kind in FMUS {
        let json = std::fs::read_to_string(root().join("resources").join(kind.resource_file)).unwrap();
        let generated = fmu_reference(kind, &json).unwrap();
        let path = root().join("docs").join("fmus").join(format!("{}.html", kind.model_identifier));
        let checked_in = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(generated == checked_in, "{} is stale: run `cargo run --bin package_fmu -- --write-model-descriptions`", path.display());
    }
}

#[test]
fn every_variable_of_the_model_description_is_in_the_reference_with_its_causality_unit_and_start() {
    for kind in FMUS {
        let json = std::fs::read_to_string(root().join("resources").join(kind.resource_file)).unwrap();
        let vars = model_variables(&model_description(kind, &json).unwrap());
        let html = fmu_reference(kind, &json).unwrap();
        let rows = page_rows(&html);
        let rig = RIGS.contains(&kind.model_identifier);
        assert!(vars.len() > if rig { 30 } else { 5 }, "{}: {} variables", kind.model_identifier, vars.len());
        assert_eq!(rows.len(), vars.len(), "{}: one row per variable", kind.model_identifier);
        for (name, [causality, variability, unit, start]) in &vars {
            let cells = rows.get(&format!("var-{name}")).unwrap_or_else(|| panic!("{}: no row for {name}", kind.model_identifier));
            // Columns: name, valueReference, causality, variability, initial, type, unit, displayUnit, start, ...
            assert_eq!((&cells[0], &cells[2], &cells[3], &cells[6], &cells[8]), (name, causality, variability, unit, start), "{}", kind.model_identifier);
        }
        // A rig's page shows the rig, its load program and the stations; a system model's page
        // says what the model is.
        let needles: &[&str] = if rig { &["<svg", "id=\"load-program\"", "id=\"stations\"", "wear_depth[1]"] } else { &["id=\"model\""] };
        for needle in needles {
            assert!(html.contains(needle), "{}: {needle}", kind.model_identifier);
        }
    }
}
