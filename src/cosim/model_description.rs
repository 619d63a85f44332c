//! modelDescription.xml (FMI 2.0 Co-Simulation) written from the variable table with quick-xml.

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;

use super::variables::{Causality, Initial, VarType, Variability, Variable, VariableTable};

pub struct DescriptionInfo<'a> {
    pub model_identifier: &'a str,
    pub model_name: &'a str,
    pub description: &'a str,
    pub guid: &'a str,
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

/// SI base-unit exponents (kg, m, s) and display units of the units the FMUs use.
fn unit_definition(name: &str) -> (&'static [(&'static str, &'static str)], Option<(&'static str, &'static str)>) {
    match name {
        "m" => (&[("m", "1")], Some(("mm", "1000"))),
        "N" => (&[("kg", "1"), ("m", "1"), ("s", "-2")], None),
        "Pa" => (&[("kg", "1"), ("m", "-1"), ("s", "-2")], Some(("MPa", "1e-06"))),
        "N/m" => (&[("kg", "1"), ("s", "-2")], None),
        "rad" => (&[("rad", "1")], None),
        "Pa/m" => (&[("kg", "1"), ("m", "-2"), ("s", "-2")], None),
        "1/Pa" => (&[("kg", "-1"), ("m", "1"), ("s", "2")], None),
        "J" => (&[("kg", "1"), ("m", "2"), ("s", "-2")], None),
        "s" => (&[("s", "1")], None),
        _ => (&[], None),
    }
}

/// Shortest text that reads back as the same double.
pub(crate) fn fmt(v: f64) -> String {
    format!("{v:?}")
}

/// What modelDescription.xml says about one variable, as the texts it writes: the FMU
/// reference (`fmu_reference`) prints the same texts, so the two cannot disagree.
pub struct VariableTexts {
    pub causality: &'static str,
    pub variability: &'static str,
    pub initial: Option<&'static str>,
    /// The type element: Real, Integer or Boolean.
    pub ty: &'static str,
    pub min: Option<String>,
    pub max: Option<String>,
    pub start: Option<String>,
}

pub fn variable_texts<B>(v: &Variable<B>) -> VariableTexts {
    let number = |x: f64| if v.ty == VarType::Integer { (x as i64).to_string() } else { fmt(x) };
    VariableTexts {
        causality: match v.causality {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        },
        variability: match v.variability {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Continuous => "continuous",
            Variability::Discrete => "discrete",
        },
        initial: v.initial.map(|i| match i {
            Initial::Exact => "exact",
            Initial::Calculated => "calculated",
        }),
        ty: match v.ty {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
        },
        min: v.min.map(number),
        max: v.max.map(number),
        start: v.start.map(|s| match v.ty {
            VarType::Real => fmt(s),
            VarType::Integer => (s as i64).to_string(),
            VarType::Boolean => (if s != 0.0 { "true" } else { "false" }).to_string(),
        }),
    }
}

pub fn model_description_xml<B: Clone>(info: &DescriptionInfo<'_>, vars: &VariableTable<B>) -> Result<String, quick_xml::Error> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let mut root = BytesStart::new("fmiModelDescription");
    for (k, v) in [
        ("fmiVersion", "2.0"),
        ("modelName", info.model_name),
        ("guid", info.guid),
        ("description", info.description),
        ("generationTool", concat!("wearsim ", env!("CARGO_PKG_VERSION"))),
        ("variableNamingConvention", "structured"),
        ("numberOfEventIndicators", "0"),
    ] {
        root.push_attribute((k, v));
    }
    w.write_event(Event::Start(root))?;

    let mut cs = BytesStart::new("CoSimulation");
    for (k, v) in [
        ("modelIdentifier", info.model_identifier),
        ("needsExecutionTool", "false"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canInterpolateInputs", "false"),
        ("maxOutputDerivativeOrder", "0"),
        ("canRunAsynchronuously", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("providesDirectionalDerivative", "false"),
    ] {
        cs.push_attribute((k, v));
    }
    w.write_event(Event::Empty(cs))?;

    let mut units: Vec<&str> = vars.iter().filter_map(|v| v.unit).collect();
    units.sort_unstable();
    units.dedup();
    w.write_event(Event::Start(BytesStart::new("UnitDefinitions")))?;
    for u in &units {
        let mut el = BytesStart::new("Unit");
        el.push_attribute(("name", *u));
        w.write_event(Event::Start(el))?;
        let (base, display) = unit_definition(u);
        let mut b = BytesStart::new("BaseUnit");
        for (k, v) in base {
            b.push_attribute((*k, *v));
        }
        w.write_event(Event::Empty(b))?;
        if let Some((name, factor)) = display {
            let mut d = BytesStart::new("DisplayUnit");
            d.push_attribute(("name", name));
            d.push_attribute(("factor", factor));
            w.write_event(Event::Empty(d))?;
        }
        w.write_event(Event::End(BytesEnd::new("Unit")))?;
    }
    w.write_event(Event::End(BytesEnd::new("UnitDefinitions")))?;

    let mut exp = BytesStart::new("DefaultExperiment");
    let (t0, t1, dt) = (fmt(info.start_time), fmt(info.stop_time), fmt(info.step_size));
    exp.push_attribute(("startTime", t0.as_str()));
    exp.push_attribute(("stopTime", t1.as_str()));
    exp.push_attribute(("stepSize", dt.as_str()));
    w.write_event(Event::Empty(exp))?;

    w.write_event(Event::Start(BytesStart::new("ModelVariables")))?;
    for v in vars.iter() {
        let t = variable_texts(v);
        let mut sv = BytesStart::new("ScalarVariable");
        let vr = v.value_reference.to_string();
        sv.push_attribute(("name", v.name.as_str()));
        sv.push_attribute(("valueReference", vr.as_str()));
        sv.push_attribute(("description", v.description.as_str()));
        sv.push_attribute(("causality", t.causality));
        sv.push_attribute(("variability", t.variability));
        if let Some(i) = t.initial {
            sv.push_attribute(("initial", i));
        }
        w.write_event(Event::Start(sv))?;
        let mut el = BytesStart::new(t.ty);
        if let Some(u) = v.unit {
            el.push_attribute(("unit", u));
        }
        if let Some(d) = v.display_unit {
            el.push_attribute(("displayUnit", d));
        }
        if let Some(m) = &t.min {
            el.push_attribute(("min", m.as_str()));
        }
        if let Some(m) = &t.max {
            el.push_attribute(("max", m.as_str()));
        }
        if let Some(s) = &t.start {
            el.push_attribute(("start", s.as_str()));
        }
        w.write_event(Event::Empty(el))?;
        w.write_event(Event::End(BytesEnd::new("ScalarVariable")))?;
    }
    w.write_event(Event::End(BytesEnd::new("ModelVariables")))?;

    // ModelStructure: every output, and the outputs computed at initialization (1-based index).
    w.write_event(Event::Start(BytesStart::new("ModelStructure")))?;
    let outputs: Vec<String> = vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).map(|(i, _)| (i + 1).to_string()).collect();
    let initial: Vec<String> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output && v.initial == Some(Initial::Calculated))
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    for (section, list) in [("Outputs", &outputs), ("InitialUnknowns", &initial)] {
        if list.is_empty() {
            continue;
        }
        w.write_event(Event::Start(BytesStart::new(section)))?;
        for idx in list {
            let mut u = BytesStart::new("Unknown");
            u.push_attribute(("index", idx.as_str()));
            w.write_event(Event::Empty(u))?;
        }
        w.write_event(Event::End(BytesEnd::new(section)))?;
    }
    w.write_event(Event::End(BytesEnd::new("ModelStructure")))?;
    w.write_event(Event::End(BytesEnd::new("fmiModelDescription")))?;
    let mut text = String::from_utf8(w.into_inner()).expect("UTF-8 XML");
    text.push('\n');
    Ok(text)
}
