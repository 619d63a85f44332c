//! A mechanical crank press: the ram follows the slider-crank motion of a crank turning at a
//! constant speed, and its frame springs like a linear spring under the process force. Each
//! revolution is one stroke of the tool. What reaches the forming tool is the ram's travel past
//! the point where the tool meets the part, less the frame's deflection; on the way up the tool is
//! off the part and the displacement stays at its bottom value until the next stroke starts a new
//! part.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The press, SI units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PressParameters {
    /// Crank speed [1/min]: one stroke per revolution.
    pub strokes_per_minute: f64,
    /// Crank radius [m]: the ram's stroke is twice it.
    pub crank_radius: f64,
    /// Connecting rod length [m], longer than the crank.
    pub rod_length: f64,
    /// Ram travel from where the tool meets the part to bottom dead centre [m].
    pub draw_depth: f64,
    /// Frame stiffness [N/m] between the drive and the tool.
    pub frame_stiffness: f64,
    /// Die-cushion (blank holder) force [N], built up while the ram closes on the part.
    pub cushion_force: f64,
}

impl PressParameters {
    pub fn check(&self) -> Result<(), String> {
        let positive = [("strokes_per_minute", self.strokes_per_minute), ("crank_radius", self.crank_radius), ("rod_length", self.rod_length), ("draw_depth", self.draw_depth), ("frame_stiffness", self.frame_stiffness)];
        if let Some((name, v)) = positive.iter().find(|(_, v)| !(v.is_finite() && *v > 0.0)) {
            return Err(format!("{name} must be finite and > 0 (got {v})"));
        }
        if !(self.cushion_force.is_finite() && self.cushion_force >= 0.0) {
            return Err(format!("cushion_force must be finite and >= 0 (got {})", self.cushion_force));
        }
        if self.rod_length <= self.crank_radius {
            return Err(format!("rod_length {} m must exceed crank_radius {} m, or the crank cannot turn", self.rod_length, self.crank_radius));
        }
        if self.draw_depth > 2.0 * self.crank_radius {
            return Err(format!("draw_depth {} m exceeds the ram's stroke of {} m", self.draw_depth, 2.0 * self.crank_radius));
        }
        Ok(())
    }

    /// Ram position below top dead centre at crank angle `phi` [rad], exact slider-crank
    /// kinematics: r (1 - cos phi) + l - sqrt(l^2 - r^2 sin^2 phi).
    pub fn ram_position(&self, phi: f64) -> f64 {
        let (r, l) = (self.crank_radius, self.rod_length);
        r * (1.0 - phi.cos()) + l - (l * l - (r * phi.sin()).powi(2)).sqrt()
    }

    /// Ram position where the tool meets the part [m below top dead centre].
    pub fn contact_position(&self) -> f64 {
        2.0 * self.crank_radius - self.draw_depth
    }
}

/// What the press puts out at a communication point.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PressOutputs {
    /// Crank angle in the running revolution [rad], 0 at top dead centre.
    pub crank_angle: f64,
    /// Ram position below top dead centre [m].
    pub ram_position: f64,
    /// Displacement that reaches the tool [m]: ram travel past contact less the frame deflection.
    pub tool_displacement: f64,
    pub blank_holder_force: f64,
    /// Frame deflection under the process force while the tool is on the part [m].
    pub frame_deflection: f64,
    /// Revolutions completed: the number of the running stroke, from 0.
    pub stroke: i32,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CrankPress {
    pub parameters: PressParameters,
    /// Input: the process force on the tool [N] (the wear FMU's pulling reaction).
    pub process_force: f64,
    pub outputs: PressOutputs,
    /// The tool displacement at bottom dead centre of the running stroke, once the ram has
    /// passed it: the tool is off the part from there on.
    bottom: Option<f64>,
}

impl CrankPress {
    pub fn new(parameters: PressParameters) -> Self {
        CrankPress { parameters, process_force: 0.0, outputs: PressOutputs::default(), bottom: None }
    }

    /// Outputs at time `t` [s] with the process force as it is now. The force is that of the
    /// last communication point: the coupling with the tool is explicit (see docs).
    pub fn update(&mut self, t: f64) {
        let p = &self.parameters;
        let revolutions = t * p.strokes_per_minute / 60.0;
        // A communication point on a revolution's end belongs to the next stroke whatever the
        // round-off of the master's clock.
        let k = (revolutions + 1e-9).floor();
        let phi = (2.0 * PI * (revolutions - k)).max(0.0);
        let stroke = k as i32;
        if stroke != self.outputs.stroke {
            self.bottom = None;
        }
        let x = p.ram_position(phi);
        let x_c = p.contact_position();
        let sag = self.process_force / p.frame_stiffness;
        // Bottom dead centre counts as reached within 1e-9 rad, so that masters whose clocks
        // differ by round-off take the same bottom value.
        let (u, deflection, bhf) = if phi < PI - 1e-9 {
            let past_contact = (x - x_c).max(0.0);
            let deflection = if past_contact > 0.0 { sag } else { 0.0 };
            (((past_contact - deflection).max(0.0)), deflection, p.cushion_force * (x / x_c).min(1.0))
        } else {
            // The ram reached or passed bottom dead centre within this step: the tool got to the
            // full draw depth less the sag, and stays there while the ram goes up.
            let u = *self.bottom.get_or_insert((p.draw_depth - sag).max(0.0));
            (u, sag, p.cushion_force)
        };
        self.outputs = PressOutputs { crank_angle: phi, ram_position: x, tool_displacement: u, blank_holder_force: bhf, frame_deflection: deflection, stroke };
    }

    pub fn initialize(&mut self, t0: f64) -> Result<(), String> {
        self.parameters.check()?;
        self.bottom = None;
        self.outputs = PressOutputs::default();
        self.outputs.stroke = (t0 * self.parameters.strokes_per_minute / 60.0 + 1e-9).floor() as i32;
        self.update(t0);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn press() -> CrankPress {
        CrankPress::new(PressParameters { strokes_per_minute: 60.0, crank_radius: 0.025, rod_length: 0.1, draw_depth: 0.002, frame_stiffness: 1e7, cushion_force: 1500.0 })
    }

    #[test]
    fn slider_crank_ram_is_at_zero_and_twice_the_crank_radius_at_the_dead_centres_and_rod_geometry_at_90_degrees() {
        let p = press().parameters;
        assert_eq!(p.ram_position(0.0), 0.0);
        assert!((p.ram_position(PI) - 0.05).abs() < 1e-15);
        // At 90 degrees the rod spans the crank radius sideways: r + l - sqrt(l^2 - r^2).
        let expected = 0.025 + 0.1 - (0.1f64 * 0.1 - 0.025 * 0.025).sqrt();
        assert!((p.ram_position(PI / 2.0) - expected).abs() < 1e-15);
        // The velocity vanishes at bottom dead centre (central difference).
        let e = 1e-6;
        assert!(((p.ram_position(PI + e) - p.ram_position(PI - e)) / (2.0 * e)).abs() < 1e-12);
    }

    #[test]
    fn the_tool_sees_the_ram_past_contact_less_the_frame_sag_and_holds_its_bottom_value_on_the_way_up() {
        let mut m = press();
        m.initialize(0.0).unwrap();
        assert_eq!(m.outputs, PressOutputs::default());
        // Before contact: no displacement, the cushion builds up with the ram.
        m.update(0.25);
        assert_eq!(m.outputs.tool_displacement, 0.0);
        let x = m.parameters.ram_position(PI / 2.0);
        assert!((m.outputs.blank_holder_force - 1500.0 * x / 0.048).abs() < 1e-9);
        // At bottom dead centre with 200 N on a 1e7 N/m frame: 2 mm less 20 um.
        m.process_force = 200.0;
        m.update(0.5);
        assert!((m.outputs.tool_displacement - (0.002 - 2e-5)).abs() < 1e-15);
        assert!((m.outputs.frame_deflection - 2e-5).abs() < 1e-18);
        // On the way up the tool keeps its bottom value whatever the force does.
        m.process_force = 50.0;
        m.update(0.75);
        assert!((m.outputs.tool_displacement - (0.002 - 2e-5)).abs() < 1e-15);
        assert_eq!(m.outputs.stroke, 0);
        // The next revolution is the next stroke and starts from zero.
        m.update(1.0);
        assert_eq!((m.outputs.stroke, m.outputs.tool_displacement, m.outputs.blank_holder_force), (1, 0.0, 0.0));
    }

    #[test]
    fn a_step_across_bottom_dead_centre_reaches_the_full_draw_depth_less_the_sag() {
        let mut m = press();
        m.initialize(0.0).unwrap();
        m.process_force = 100.0;
        m.update(0.47);
        let before = m.outputs.tool_displacement;
        m.update(0.53);
        assert!(before < 0.002 - 1e-5 && (m.outputs.tool_displacement - (0.002 - 1e-5)).abs() < 1e-15);
    }

    #[test]
    fn nonsense_press_parameters_are_refused() {
        for change in [
            |p: &mut PressParameters| p.rod_length = 0.02,
            |p: &mut PressParameters| p.draw_depth = 0.06,
            |p: &mut PressParameters| p.frame_stiffness = 0.0,
            |p: &mut PressParameters| p.strokes_per_minute = f64::NAN,
            |p: &mut PressParameters| p.cushion_force = -1.0,
        ] {
            let mut m = press();
            change(&mut m.parameters);
            assert!(m.initialize(0.0).is_err(), "{:?}", m.parameters);
        }
    }
}
