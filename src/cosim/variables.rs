//! The FMI variable table: every variable of an FMU declared once (name, value reference,
//! causality, variability, initial, start, unit, description). modelDescription.xml, the GUID,
//! getters and setters all derive from it.

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Continuous,
    Discrete,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

/// A declared variable with the value reference and `initial` the table gives it.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable<B> {
    pub value_reference: u32,
    pub initial: Option<Initial>,
    pub decl: Decl<B>,
}

impl<B> std::ops::Deref for Variable<B> {
    type Target = Decl<B>;

    fn deref(&self) -> &Decl<B> {
        &self.decl
    }
}

/// Variables in declaration order; the value reference of entry k is k (so lookup is indexing).
#[derive(Clone, Debug)]
pub struct VariableTable<B> {
    vars: Vec<Variable<B>>,
}

/// What a variable is: name, type, causality, variability, start (SI units; booleans and
/// integers as f64), unit, display unit, range, description, and its binding in the slave
/// (getter/setter dispatch).
#[derive(Clone, Debug, PartialEq)]
pub struct Decl<B> {
    pub name: String,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub start: Option<f64>,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: String,
    pub binding: B,
}

impl<B> Default for VariableTable<B> {
    fn default() -> Self {
        VariableTable { vars: Vec::new() }
    }
}

impl<B: Clone> VariableTable<B> {
    /// Adds a variable; `initial` follows from causality (FMI 2.0 table: parameters and
    /// constants exact, outputs calculated, inputs none).
    pub fn push(&mut self, d: Decl<B>) -> u32 {
        let vr = self.vars.len() as u32;
        let initial = match (d.causality, d.variability) {
            (Causality::Parameter, _) => Some(Initial::Exact),
            (Causality::Output, Variability::Constant) => Some(Initial::Exact),
            (Causality::Output, _) => Some(Initial::Calculated),
            (Causality::Input, _) => None,
        };
        let start = if initial == Some(Initial::Calculated) { None } else { d.start };
        self.vars.push(Variable { value_reference: vr, initial, decl: Decl { start, ..d } });
        vr
    }

    pub fn get(&self, vr: u32) -> Option<&Variable<B>> {
        self.vars.get(vr as usize)
    }

    pub fn iter(&self) -> impl Iterator<Item = &Variable<B>> {
        self.vars.iter()
    }

    pub fn len(&self) -> usize {
        self.vars.len()
    }

    pub fn is_empty(&self) -> bool {
        self.vars.is_empty()
    }

    /// A stable 128-bit digest of everything the model description says about the variables,
    /// written as a GUID: two FNV-1a passes with different offsets.
    pub fn guid(&self, model_identifier: &str) -> String {
        let mut text = String::from(model_identifier);
        for v in &self.vars {
            text.push_str(&format!("|{}:{}:{:?}:{:?}:{:?}:{:?}:{:?}:{:?}", v.name, v.value_reference, v.ty, v.causality, v.variability, v.initial, v.start, v.unit));
        }
        let fnv = |offset: u64| text.bytes().fold(offset, |h, b| (h ^ b as u64).wrapping_mul(0x100_0000_01b3));
        let (a, b) = (fnv(0xcbf2_9ce4_8422_2325), fnv(0x6c62_272e_07bb_0142));
        format!("{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}", a >> 32, (a >> 16) & 0xffff, a & 0xffff, b >> 48, b & 0xffff_ffff_ffff)
    }
}
