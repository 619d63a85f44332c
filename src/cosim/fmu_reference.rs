//! The FMU reference: one HTML page per FMU, shipped as its `documentation/index.html` and
//! checked in as `docs/fmus/<Id>.html`. It lists every variable of the variable table with the
//! texts modelDescription.xml writes for it (`model_description::variable_texts`), so the two
//! cannot disagree; a test fails when the checked-in page is stale. Besides the variables it
//! shows the rig drawn from the FMU's default mesh, the default load program and what the wear
//! stations are. Written with quick-xml, which escapes every text and attribute.

use quick_xml::events::{BytesEnd, BytesStart, BytesText, Event};
use quick_xml::Writer;

use super::model_description::{fmt, variable_texts};
use super::variables::{Causality, VariableTable};
use crate::contact::NodeRef;
use crate::model::Model;

/// A load arrow of the rig picture [mm, model coordinates], labelled at its tail.
pub struct Arrow {
    pub from: [f64; 2],
    pub to: [f64; 2],
    pub label: &'static str,
}

/// What the variable table does not say about a rig: written once per FMU, next to its
/// adapter (`<rig>_fmu.rs`).
pub struct RigNotes {
    /// What the rig is (paragraphs separated by blank lines).
    pub rig: &'static str,
    /// How the default load program drives the inputs.
    pub load_program: &'static str,
    /// The load program as the example CSV (`time`, then the inputs).
    pub load_program_csv: &'static str,
    /// What the wear stations are.
    pub stations: &'static str,
    /// Part of the rig shown in the picture: [x_min, x_max, y_min, y_max] in mm.
    pub window: [f64; 4],
    pub arrows: &'static [Arrow],
}

/// Everything the page says besides the variables and the picture.
pub struct ReferenceInfo<'a> {
    pub page: PageInfo<'a>,
    pub notes: &'a RigNotes,
    /// The rig's bound on a step's work (`FmuScenario::EVALUATIONS_PER_INCREMENT`).
    pub evaluations_per_increment: usize,
    /// Failed attempts in a row before a step gives up (`FmuScenario::MAX_CUTBACKS_IN_ROW`).
    pub max_cutbacks_in_row: usize,
    /// Default K_over_H [1/Pa] (from the resource file).
    pub k_over_h: f64,
    /// The rig runs strokes on worn tools (`FmuScenario::STROKES`).
    pub strokes: bool,
    /// It has the process window's outputs and necking warning (`FmuScenario::PROCESS_WINDOW`).
    pub process_window: bool,
}

const STYLE: &str = "
body { font-family: sans-serif; max-width: 72em; margin: 1em auto; padding: 0 1em; line-height: 1.4; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em 0; }
th, td { border: 1px solid #bbb; padding: 0.15em 0.5em; text-align: left; vertical-align: top; }
th { background: #eee; }
td.num { font-family: monospace; }
code, td.name { font-family: monospace; }
figure { margin: 1em 0; }
svg { border: 1px solid #ccc; background: #fff; }
";

type Result<T> = std::result::Result<T, quick_xml::Error>;

/// A thin layer over quick-xml's writer for HTML elements.
struct Html {
    w: Writer<Vec<u8>>,
}

impl Html {
    fn tag<'a>(tag: &'a str, attrs: &[(&str, &str)]) -> BytesStart<'a> {
        let mut el = BytesStart::new(tag);
        for a in attrs {
            el.push_attribute(*a);
        }
        el
    }
    fn start(&mut self, tag: &str, attrs: &[(&str, &str)]) -> Result<()> {
        self.w.write_event(Event::Start(Self::tag(tag, attrs)))?;
        Ok(())
    }
    fn end(&mut self, tag: &str) -> Result<()> {
        self.w.write_event(Event::End(BytesEnd::new(tag)))?;
        Ok(())
    }
    fn empty(&mut self, tag: &str, attrs: &[(&str, &str)]) -> Result<()> {
        self.w.write_event(Event::Empty(Self::tag(tag, attrs)))?;
        Ok(())
    }
    fn text(&mut self, text: &str) -> Result<()> {
        self.w.write_event(Event::Text(BytesText::new(text)))?;
        Ok(())
    }
    /// `<tag attrs>text</tag>`.
    fn el(&mut self, tag: &str, attrs: &[(&str, &str)], text: &str) -> Result<()> {
        self.start(tag, attrs)?;
        self.text(text)?;
        self.end(tag)
    }
    /// One `<p>` per paragraph of `text` (blank-line separated), lines joined by spaces.
    fn paragraphs(&mut self, text: &str) -> Result<()> {
        for p in text.split("\n\n").map(|p| p.split_whitespace().collect::<Vec<_>>().join(" ")).filter(|p| !p.is_empty()) {
            self.el("p", &[], &p)?;
        }
        Ok(())
    }
}

/// Model coordinates [mm] as SVG text (y down), to 1 µm.
fn coord(v: f64) -> String {
    let r = (v * 1000.0).round() / 1000.0;
    // No "-0".
    fmt(if r == 0.0 { 0.0 } else { r })
}

fn point(p: [f64; 2]) -> String {
    format!("{},{}", coord(p[0]), coord(-p[1]))
}

/// The rig in its reference configuration: the elements of the deformable bodies, the rigid
/// tools, the slave nodes of every contact pair (the wear stations of the default mesh) and the
/// load arrows, clipped to `notes.window`.
fn rig_svg(h: &mut Html, model: &Model, notes: &RigNotes) -> Result<()> {
    let [x0, x1, y0, y1] = notes.window;
    let (w, ht) = (x1 - x0, y1 - y0);
    let px_width = 900.0;
    let px_height = (px_width * ht / w).round();
    let view = format!("{} {} {} {}", coord(x0), coord(-y1), coord(w), coord(ht));
    let (pw, ph) = (format!("{px_width:.0}"), format!("{px_height:.0}"));
    let line = w / 900.0;
    let font = w / 45.0;
    let inside = |p: nalgebra::Vector2<f64>| p.x >= x0 - 1.0 && p.x <= x1 + 1.0 && p.y >= y0 - 1.0 && p.y <= y1 + 1.0;
    h.start("svg", &[("xmlns", "http://www.w3.org/2000/svg"), ("viewBox", &view), ("width", &pw), ("height", &ph), ("role", "img")])?;
    h.el("title", &[], "the rig drawn from the FMU's default mesh")?;
    // Arrow head marker.
    h.start("defs", &[])?;
    h.start("marker", &[("id", "head"), ("viewBox", "0 0 10 10"), ("refX", "10"), ("refY", "5"), ("markerWidth", "6"), ("markerHeight", "6"), ("orient", "auto-start-reverse")])?;
    h.empty("path", &[("d", "M 0 0 L 10 5 L 0 10 z"), ("fill", "#0a5")])?;
    h.end("marker")?;
    h.end("defs")?;
    // Elements, one path.
    let mut d = String::new();
    for e in 0..model.mesh.elements.len() {
        let c = model.mesh.element_coordinates(e);
        if !c.iter().any(|p| inside(*p)) {
            continue;
        }
        for (k, p) in c.iter().enumerate() {
            d.push_str(if k == 0 { "M" } else { " L" });
            d.push_str(&format!(" {}", point([p.x, p.y])));
        }
        d.push_str(" Z ");
    }
    let thin = fmt((line * 1000.0).round() / 1000.0);
    h.empty("path", &[("d", d.trim_end()), ("fill", "#dde3ee"), ("stroke", "#556"), ("stroke-width", &thin)])?;
    // Rigid tools.
    let thick = fmt((4.0 * line * 1000.0).round() / 1000.0);
    for tool in &model.rigid_tools {
        let pts: Vec<String> = tool.nodes.iter().map(|p| point([p.x, p.y])).collect();
        h.empty("polyline", &[("points", &pts.join(" ")), ("fill", "none"), ("stroke", "#000"), ("stroke-width", &thick)])?;
    }
    // Wear stations: the slave nodes.
    let r = coord(2.5 * line);
    for pair in model.contacts() {
        for s in &pair.slaves {
            let p = model.node_position(s.node);
            if inside(p) {
                let (cx, cy) = (coord(p.x), coord(-p.y));
                let fill = if matches!(s.node, NodeRef::Rigid { .. }) { "#d22" } else { "#e80" };
                h.empty("circle", &[("cx", &cx), ("cy", &cy), ("r", &r), ("fill", fill)])?;
            }
        }
    }
    // Loads.
    let size = coord(font);
    for a in notes.arrows {
        let (fx, fy, tx, ty) = (coord(a.from[0]), coord(-a.from[1]), coord(a.to[0]), coord(-a.to[1]));
        h.empty("line", &[("x1", &fx), ("y1", &fy), ("x2", &tx), ("y2", &ty), ("stroke", "#0a5"), ("stroke-width", &thick), ("marker-end", "url(#head)")])?;
        let (lx, ly) = (coord(a.from[0] + 0.5 * font), coord(-a.from[1] - 0.3 * font));
        h.el("text", &[("x", &lx), ("y", &ly), ("font-size", &size), ("fill", "#063")], a.label)?;
    }
    h.end("svg")
}

/// Names grouped into vectors: `wear_depth[1]..wear_depth[N]` becomes ("wear_depth", N).
fn vectors<B: Clone>(vars: &VariableTable<B>) -> Vec<(String, usize)> {
    let mut out: Vec<(String, usize)> = Vec::new();
    for v in vars.iter() {
        if let Some((base, _)) = v.name.split_once('[') {
            match out.iter_mut().find(|(b, _)| b == base) {
                Some((_, n)) => *n += 1,
                None => out.push((base.to_string(), 1)),
            }
        }
    }
    out
}

/// What the head of every reference page says: the FMU, its GUID and its default experiment.
pub struct PageInfo<'a> {
    pub model_identifier: &'a str,
    pub model_name: &'a str,
    pub description: &'a str,
    pub guid: &'a str,
    pub resource_file: &'a str,
    pub default_experiment: (f64, f64, f64),
}

/// Opens the page: head, title, what the FMU is and the table of contents.
fn page_start(h: &mut Html, info: &PageInfo<'_>, contents: &[(&str, &str)]) -> Result<()> {
    let id = info.model_identifier;
    h.w.write_event(Event::DocType(BytesText::from_escaped("html")))?;
    h.start("html", &[("lang", "en")])?;
    h.start("head", &[])?;
    h.empty("meta", &[("charset", "utf-8")])?;
    h.el("title", &[], &format!("{id}: wearsim FMU reference"))?;
    h.el("style", &[], STYLE)?;
    h.end("head")?;
    h.start("body", &[])?;
    h.el("h1", &[], &format!("{id} ({})", info.model_name))?;
    h.el("p", &[], info.description)?;
    let (t0, t1, dt) = info.default_experiment;
    h.el(
        "p",
        &[],
        &format!(
            "FMI 2.0 Co-Simulation FMU made by wearsim {} (binaries/linux64/{id}.so, defaults in resources/{}). GUID {}. Default experiment: start {} s, stop {} s, communication step {} s. This page is generated from the variable table that also writes modelDescription.xml (package_fmu --write-model-descriptions); a test fails when the copy in the repository (docs/fmus/{id}.html) is stale.",
            env!("CARGO_PKG_VERSION"),
            info.resource_file,
            info.guid,
            fmt(t0),
            fmt(t1),
            fmt(dt)
        ),
    )?;
    h.start("ul", &[])?;
    for (anchor, title) in contents.iter().chain(&[("variables", "Variables")]) {
        h.start("li", &[])?;
        h.el("a", &[("href", &format!("#{anchor}"))], title)?;
        h.end("li")?;
    }
    h.end("ul")
}

/// Closes the page with the table of every variable, by causality.
fn page_end<B: Clone>(mut h: Html, vars: &VariableTable<B>) -> Result<String> {
    h.el("h2", &[("id", "variables")], "Variables")?;
    h.el("p", &[], "Every variable of modelDescription.xml, in its order (value reference = row). Values are SI; start is the text modelDescription.xml gives (outputs that are calculated have none).")?;
    for (causality, title) in [(Causality::Input, "Inputs"), (Causality::Output, "Outputs"), (Causality::Parameter, "Parameters")] {
        if !vars.iter().any(|v| v.causality == causality) {
            continue;
        }
        h.el("h3", &[], title)?;
        h.start("table", &[("class", "variables")])?;
        h.start("tr", &[])?;
        for c in ["name", "valueReference", "causality", "variability", "initial", "type", "unit", "displayUnit", "start", "min", "max", "description"] {
            h.el("th", &[], c)?;
        }
        h.end("tr")?;
        for v in vars.iter().filter(|v| v.causality == causality) {
            let t = variable_texts(v);
            h.start("tr", &[("id", &format!("var-{}", v.name))])?;
            h.el("td", &[("class", "name")], &v.name)?;
            h.el("td", &[("class", "num")], &v.value_reference.to_string())?;
            h.el("td", &[], t.causality)?;
            h.el("td", &[], t.variability)?;
            h.el("td", &[], t.initial.unwrap_or(""))?;
            h.el("td", &[], t.ty)?;
            h.el("td", &[], v.unit.unwrap_or(""))?;
            h.el("td", &[], v.display_unit.unwrap_or(""))?;
            h.el("td", &[("class", "num")], t.start.as_deref().unwrap_or(""))?;
            h.el("td", &[("class", "num")], t.min.as_deref().unwrap_or(""))?;
            h.el("td", &[("class", "num")], t.max.as_deref().unwrap_or(""))?;
            h.el("td", &[], &v.description)?;
            h.end("tr")?;
        }
        h.end("table")?;
    }
    h.end("body")?;
    h.end("html")?;
    let mut text = String::from_utf8(h.w.into_inner()).expect("UTF-8 HTML");
    text.push('\n');
    Ok(text)
}

/// The reference page of a system-model FMU (press, tool life): what the model is and does in
/// a step (`notes`, paragraphs separated by blank lines), then its variables.
pub fn block_reference_html<B: Clone>(info: &PageInfo<'_>, notes: &str, vars: &VariableTable<B>) -> Result<String> {
    let mut h = Html { w: Writer::new_with_indent(Vec::new(), b' ', 1) };
    page_start(&mut h, info, &[("model", "The model")])?;
    h.el("h2", &[("id", "model")], "The model")?;
    h.paragraphs(notes)?;
    page_end(h, vars)
}

/// The reference page of one rig FMU.
pub fn fmu_reference_html<B: Clone>(info: &ReferenceInfo<'_>, vars: &VariableTable<B>, model: &Model) -> Result<String> {
    let notes = info.notes;
    let mut h = Html { w: Writer::new_with_indent(Vec::new(), b' ', 1) };
    page_start(&mut h, &info.page, &[("rig", "The rig"), ("load-program", "Load program"), ("stations", "Wear stations"), ("stepping", "What a step does")])?;

    h.el("h2", &[("id", "rig")], "The rig")?;
    h.start("figure", &[])?;
    rig_svg(&mut h, model, notes)?;
    let [x0, x1, y0, y1] = notes.window;
    h.el(
        "figcaption",
        &[],
        &format!(
            "The default mesh in its reference configuration (x from {} to {} mm, y from {} to {} mm shown): deformable bodies (blue-grey elements), rigid tools (black), wear stations with mesh_refinement = 1, i.e. the slave nodes of the contact pairs (red on rigid tools, orange on deformable ones), loads (green).",
            fmt(x0),
            fmt(x1),
            fmt(y0),
            fmt(y1)
        ),
    )?;
    h.end("figure")?;
    h.paragraphs(notes.rig)?;

    h.el("h2", &[("id", "load-program")], "Load program")?;
    h.paragraphs(notes.load_program)?;
    h.start("table", &[])?;
    let mut rows = notes.load_program_csv.lines().filter(|l| !l.trim().is_empty());
    if let Some(header) = rows.next() {
        h.start("tr", &[])?;
        for c in header.split(',') {
            h.el("th", &[], c.trim().trim_matches('"'))?;
        }
        h.end("tr")?;
    }
    for row in rows {
        h.start("tr", &[])?;
        for c in row.split(',') {
            h.el("td", &[("class", "num")], c.trim())?;
        }
        h.end("tr")?;
    }
    h.end("table")?;

    h.el("h2", &[("id", "stations")], "Wear stations")?;
    h.paragraphs(notes.stations)?;
    let vecs = vectors(vars);
    if !vecs.is_empty() {
        h.el("p", &[], "Vector variables of this FMU (the station lists can be long: each station is one scalar variable, so the table below has one row per station):")?;
        h.start("ul", &[])?;
        for (base, n) in &vecs {
            h.start("li", &[])?;
            h.el("code", &[], &format!("{base}[1]..{base}[{n}]"))?;
            h.text(&format!(": {n} variables"))?;
            h.end("li")?;
        }
        h.end("ul")?;
    }

    h.paragraphs(&wear(info.k_over_h))?;
    if info.strokes {
        h.el("h2", &[("id", "strokes")], "Strokes on worn tools")?;
        h.paragraphs(STROKES)?;
    }
    if info.process_window {
        h.el("h2", &[("id", "process-window")], "Process window")?;
        h.paragraphs(PROCESS_WINDOW)?;
    }

    h.el("h2", &[("id", "stepping")], "What a step does")?;
    h.paragraphs(&common(info.evaluations_per_increment, info.max_cutbacks_in_row))?;

    page_end(h, vars)
}

/// What the wear outputs are and where the default K/H comes from (docs/conventions.md).
fn wear(k_over_h: f64) -> String {
    format!("
The wear depth is (K/H) sum t_N dgamma, where dgamma is the frictional slip of each increment's return mapping, and
wear_measure is the report's unscaled measure sum t_N dgamma in N/m (Pa m). The default K_over_H = {k_over_h:.3e} 1/Pa is
Archard's wear constant of hardened tool steel, K = 1.3e-4, over its hardness of 850 HV = 8.34 GPa (Archard 1953, unlubricated):
an upper end for a die. Lubricated forming wears less; K down to 1e-6 (K/H = 1.2e-16 1/Pa) is the mild, lubricated end of the
range. Set K_over_H to your tool's value.")
}

/// The workpiece's outputs (`model::thinning`) and the necking warning.
const PROCESS_WINDOW: &str = "
max_thinning is the largest thinning of the workpiece, 1 - l/l0 over the material lines that cross the layered strip from its
bottom to its top surface in the mesh (l their current length), and max_plastic_strain its largest equivalent plastic strain.
A step after which the thinning first passes 1 - exp(-hardening_n), where a plane-strain sheet starts to neck (19 % for the
report's steel), returns fmi2Warning and logs the numbers: the step stands, but from there on the forces are those of a part
that fails. It warns once per stroke.";

/// How the `stroke` input works (`ScenarioFmu::do_step`).
const STROKES: &str = "
Raising the Integer input stroke starts a new workpiece at the next step: the sheet is built afresh in its initial, stress-free
state, and the tools keep their history, which is their wear (wear_depth and wear_measure), the frictional work density alpha
(so mu(alpha) goes on softening where it left off), the accumulated slip and the turn of free rollers. The other inputs then
start again from zero: that step drives them from zero to the values set for it. strokes_done counts the finished strokes and
wear_depth_last_stroke[i] is what the last finished one added at station i. strokes_per_simulated_stroke = N lets each
simulated stroke stand for N strokes of the press: its wear (depth and measure) is multiplied by N and strokes_done grows by N,
while alpha, and so mu, evolves as in one stroke. stroke cannot go down. A step that fails leaves the finished workpiece in
place, so the master may retry it.

With update_tool_geometry = true, each rigid tool node in contact moves into its tool by its accumulated wear depth along the
tool's normal when a stroke starts, so that the next stroke runs on the worn surface. The update is explicit: keep the wear of
one simulated stroke well below a micrometre (docs/conventions.md), or the worn nodes shed their load onto their neighbours
and the wear map oscillates.";

/// What every wearsim FMU does in a step (the scenario FMU layer, `scenario_fmu`).
fn common(evaluations_per_increment: usize, max_cutbacks_in_row: usize) -> String {
    let smallest = 1u64 << (max_cutbacks_in_row - 1);
    format!("
Units at the FMU boundary are SI (m, N, Pa, J, s); lengths display in mm. Inside, the solver works in mm, N and MPa per unit
out-of-plane thickness, and the parameter width (default 1 mm) turns those forces into newtons, so with the default the forces
equal the report's N/mm.

Each fmi2DoStep interpolates every input linearly across the step, from the values applied at the end of the previous step to the
values set before this call (a master such as fmpy sets inputs at the start of a step, so the response lags the input table by one
communication step). The step is solved by Newton's method over adaptive internal increments (at most max_increment of time each,
and within max_travel_increment of every displacement input's change where that is set, so that communication steps coarser than
that give the answers of steps of that size; halved on failure). A step that cannot be completed returns fmi2Discard, logs why, and leaves the instance exactly as before the
step, so the master may retry with a smaller step. It gives up after a bounded amount of work: when one increment fails {max_cutbacks_in_row} times
in a row (the last attempt at 1/{smallest} of its size), when it has spent {evaluations_per_increment} residual evaluations (each an assembly of the model, the line search's trials included)
per largest internal increment it spans, failed attempts included, or when it would need more than max_increments_per_step increments. newton_iterations, increments and
converged report on the last step.

Parameters are fixed: set them before fmi2ExitInitializationMode. The model is built from resources/ and the parameters at
initialization. FMU states can be got, set and serialized; restoring one continues bit for bit.
")
}
