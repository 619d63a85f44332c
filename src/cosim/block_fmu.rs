//! The FMU layer of a small system model without an FE model (the press line's crank press and
//! tool-life model): its variable table, getters and setters, a step that commits only when it
//! succeeds, and the FMU state as JSON in the state envelope. A model adds its variables, its
//! step and its state through `BlockModel`.

use serde::de::DeserializeOwned;
use serde::Serialize;

use super::serialization::{read_envelope, write_envelope};
use super::variables::{Causality, Decl, VarType, Variability, VariableTable};
use super::Slave;

/// A system model packaged as an FMU. The model value is its whole state: parameters, inputs,
/// outputs and whatever it carries from step to step.
pub trait BlockModel: Clone + PartialEq + std::fmt::Debug + Serialize + DeserializeOwned + Send + 'static {
    /// What a variable is bound to in the model.
    type Var: Copy + PartialEq + std::fmt::Debug + Send;
    const MODEL_IDENTIFIER: &'static str;
    const RESOURCE_FILE: &'static str;
    /// What the FMU reference says about the model (paragraphs separated by blank lines).
    const NOTES: &'static str;

    /// The model with the defaults of its resource file (JSON text).
    fn from_resource(json: &str) -> Result<Self, String>;
    /// Its variables in value-reference order, with `self`'s values as starts.
    fn variables(&self) -> Vec<Decl<Self::Var>>;
    fn get(&self, v: Self::Var) -> f64;
    /// Sets a parameter or an input; `Err` with the reason when the value is out of range.
    fn set(&mut self, v: Self::Var, value: f64) -> Result<(), String>;
    /// Checks the parameters together and computes the outputs at the start time.
    fn initialize(&mut self, start_time: f64) -> Result<(), String>;
    /// Advances from `t` by `h` (the adapter keeps the model as it was when this fails).
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String>;
}

/// A system model's variable: lengths in m display in mm, as in the rigs; no range.
#[allow(clippy::too_many_arguments)]
pub fn decl<B>(name: &str, ty: VarType, causality: Causality, variability: Variability, start: Option<f64>, unit: Option<&'static str>, description: &str, binding: B) -> Decl<B> {
    Decl { name: name.into(), ty, causality, variability, start, unit, display_unit: if unit == Some("m") { Some("mm") } else { None }, min: None, max: None, description: description.into(), binding }
}

pub struct BlockFmu<M: BlockModel> {
    defaults: M,
    model: M,
    table: VariableTable<M::Var>,
    time: f64,
}

impl<M: BlockModel> BlockFmu<M> {
    pub fn new(resource_json: &str) -> Result<Self, String> {
        let defaults = M::from_resource(resource_json)?;
        let mut table = VariableTable::default();
        for d in defaults.variables() {
            table.push(d);
        }
        Ok(BlockFmu { model: defaults.clone(), defaults, table, time: 0.0 })
    }

    pub fn table(&self) -> &VariableTable<M::Var> {
        &self.table
    }

    pub fn model(&self) -> &M {
        &self.model
    }
}

impl<M: BlockModel> Slave for BlockFmu<M> {
    fn model_identifier(&self) -> &'static str {
        M::MODEL_IDENTIFIER
    }

    fn guid(&self) -> String {
        self.table.guid(M::MODEL_IDENTIFIER)
    }

    fn variable(&self, vr: u32) -> Option<(VarType, Causality, Variability)> {
        self.table.get(vr).map(|v| (v.ty, v.causality, v.variability))
    }

    fn get(&self, vr: u32) -> f64 {
        self.table.get(vr).map_or(f64::NAN, |v| self.model.get(v.binding))
    }

    fn set(&mut self, vr: u32, value: f64) -> Result<(), String> {
        let Some(v) = self.table.get(vr) else { return Err("unknown value reference".into()) };
        if !value.is_finite() {
            return Err(format!("{} must be finite (got {value})", v.name));
        }
        if v.min.is_some_and(|m| value < m) || v.max.is_some_and(|m| value > m) {
            return Err(format!("{} = {value} is outside [{}, {}]", v.name, v.min.unwrap_or(f64::NEG_INFINITY), v.max.unwrap_or(f64::INFINITY)));
        }
        if v.ty == VarType::Integer && value.fract() != 0.0 {
            return Err(format!("{} must be an integer (got {value})", v.name));
        }
        self.model.set(v.binding, value)
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        let mut m = self.model.clone();
        m.initialize(start_time)?;
        self.model = m;
        self.time = start_time;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        let mut m = self.model.clone();
        m.do_step(t, h)?;
        self.model = m;
        self.time = t + h;
        Ok(())
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn serialize(&self) -> Vec<u8> {
        let payload = serde_json::to_vec(&(self.time, &self.model)).expect("a block model serializes");
        write_envelope(&self.guid(), &payload)
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), String> {
        let payload = read_envelope(&self.guid(), bytes)?;
        let (time, model): (f64, M) = serde_json::from_slice(payload).map_err(|e| format!("bad FMU state: {e}"))?;
        self.time = time;
        self.model = model;
        Ok(())
    }

    fn reset(&mut self) -> Result<(), String> {
        self.model = self.defaults.clone();
        self.time = 0.0;
        Ok(())
    }
}
