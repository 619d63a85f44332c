//! A tool-life model: it reads the tool's largest wear depth and the strokes done from the wear
//! FMU, takes the wear of the strokes finished since the last record as the wear per stroke, and
//! extrapolates linearly to a wear limit: how many strokes are left and at which stroke to regrind.

use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ToolLifeOutputs {
    /// Wear per stroke of the strokes finished last [m]; 0 until a stroke has finished.
    pub wear_per_stroke: f64,
    /// Strokes left until the wear limit at that rate; 0 until a stroke has finished.
    pub remaining_strokes: f64,
    /// The stroke at which the tool reaches the wear limit (strokes done + remaining): when to
    /// regrind; 0 until a stroke has finished.
    pub predicted_tool_life: f64,
    /// The wear has reached the limit.
    pub regrind_due: bool,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ToolLife {
    /// Parameter: the wear depth at which the tool is reground [m].
    pub wear_limit: f64,
    /// Inputs: the tool's largest wear depth [m] and the strokes finished on it.
    pub wear_depth: f64,
    pub strokes_done: i32,
    pub outputs: ToolLifeOutputs,
    /// Strokes done and wear at the last stroke change seen.
    recorded: (i32, f64),
}

impl ToolLife {
    pub fn new(wear_limit: f64) -> Self {
        ToolLife { wear_limit, wear_depth: 0.0, strokes_done: 0, outputs: ToolLifeOutputs::default(), recorded: (0, 0.0) }
    }

    pub fn initialize(&mut self) -> Result<(), String> {
        if !(self.wear_limit.is_finite() && self.wear_limit > 0.0) {
            return Err(format!("wear_limit must be finite and > 0 (got {})", self.wear_limit));
        }
        self.recorded = (self.strokes_done, self.wear_depth);
        self.outputs = ToolLifeOutputs::default();
        self.update();
        Ok(())
    }

    /// Outputs from the inputs as they are now.
    pub fn update(&mut self) {
        let (n0, w0) = self.recorded;
        let (n, w) = (self.strokes_done, self.wear_depth);
        if n > n0 {
            self.outputs.wear_per_stroke = (w - w0) / (n - n0) as f64;
            self.recorded = (n, w);
        } else if n < n0 {
            // Fewer strokes than before: a new tool (the wear FMU was reset or its tool
            // reground). Start over.
            self.recorded = (n, w);
            self.outputs.wear_per_stroke = 0.0;
        }
        let (n_rec, w_rec) = self.recorded;
        let rate = self.outputs.wear_per_stroke;
        self.outputs.remaining_strokes = if rate > 0.0 { ((self.wear_limit - w_rec) / rate).max(0.0) } else { 0.0 };
        self.outputs.predicted_tool_life = if rate > 0.0 { n_rec as f64 + self.outputs.remaining_strokes } else { 0.0 };
        self.outputs.regrind_due = w >= self.wear_limit;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_wear_per_stroke_extrapolates_to_the_limit_over_that_rate() {
        let mut m = ToolLife::new(1e-5);
        m.initialize().unwrap();
        assert_eq!(m.outputs, ToolLifeOutputs::default());
        // Within the first stroke nothing is known yet.
        m.wear_depth = 4e-8;
        m.update();
        assert_eq!(m.outputs.predicted_tool_life, 0.0);
        // 1e-7 m per stroke: 10 um after 100 strokes.
        for k in 1..=3 {
            m.strokes_done = k;
            m.wear_depth = 1e-7 * k as f64;
            m.update();
            assert!((m.outputs.wear_per_stroke - 1e-7).abs() < 1e-20);
            assert!((m.outputs.predicted_tool_life - 100.0).abs() < 1e-9, "{:?}", m.outputs);
            assert!((m.outputs.remaining_strokes - (100.0 - k as f64)).abs() < 1e-9);
        }
        // A jump of strokes (strokes_per_simulated_stroke) divides the wear by the strokes.
        m.strokes_done = 13;
        m.wear_depth = 3e-7 + 10.0 * 2e-7;
        m.update();
        assert!((m.outputs.wear_per_stroke - 2e-7).abs() < 1e-20);
        assert!(!m.outputs.regrind_due);
        m.wear_depth = 1e-5;
        m.update();
        assert!(m.outputs.regrind_due);
    }

    #[test]
    fn fewer_strokes_than_before_start_a_new_tool() {
        let mut m = ToolLife::new(1e-5);
        m.initialize().unwrap();
        m.strokes_done = 5;
        m.wear_depth = 5e-7;
        m.update();
        m.strokes_done = 0;
        m.wear_depth = 0.0;
        m.update();
        assert_eq!(m.outputs, ToolLifeOutputs::default());
        assert!(ToolLife::new(-1.0).initialize().is_err());
    }
}
