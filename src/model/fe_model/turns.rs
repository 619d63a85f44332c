//! The turns of free rollers, solved from their zero moment before a Newton evaluation (when
//! `NewtonSettings::local_solve` asks for it: by default in a second attempt at a failed increment).
//!
//! A roller that turns freely has one equation of its own: the moment of its contact forces
//! about its axis is zero. While all of its contact nodes slip, that moment does not change
//! with the turn (the slip tractions are mu·t_N whatever the turn), so the turn's row of the
//! tangent is singular: Newton's correction of the turn is then arbitrary, and the step cap it
//! triggers stalls the whole iteration (the report's draw bead with free rollers stopped at
//! 5.4 mm of bead, its upper roller's nodes flipping between stick and slip). With the strip
//! held, the moment is a continuous function of the turn that rises from the sum of the slip
//! moments one way to the sum the other way (nondecreasing, up to the slight softening of
//! mu(alpha)), so it has a zero: a one-dimensional solve finds it, and Newton goes on with the
//! turn's row satisfied, which is Newton on the strip's equations with the turns condensed out.

use super::{FreeCoordinate, Model, NodeRef, ProblemError, FREE_COORDINATE_STIFFNESS};

/// Relative size of the moment residual (against the contact forces of the roller) at which
/// the local solve stops: far below Newton's tolerance (1e-6 .. 1e-8 of the force scale).
const MOMENT_TOLERANCE: f64 = 1e-12;
/// First step of the search for a bracket [mm of turn, arc length on the roller's radius],
/// doubled until the moment changes sign; the turns of one increment are 1e-3 .. 1 mm.
const FIRST_BRACKET_STEP: f64 = 1e-3;
const MAX_LOCAL_ITERATIONS: usize = 80;

impl Model {
    /// The global dofs of the free rotations, which `solve_local` sets.
    pub(super) fn rotation_dofs(&self) -> Vec<usize> {
        self.rigid_tools.iter().enumerate().flat_map(|(t, tool)| {
            let start = self.tool_dof_start[t];
            tool.free.iter().enumerate().filter(|(_, c)| matches!(c, FreeCoordinate::Rotation { .. })).map(move |(k, _)| start + k)
        }).collect()
    }

    /// Sets every free rotation in `x` to the turn at which its moment vanishes (to 1e-12 of the
    /// roller's contact forces), the rest of `x` held.
    pub(super) fn balance_turns(&mut self, x: &mut [f64]) -> Result<(), ProblemError> {
        if self.rotation_dofs.is_empty() {
            return Ok(());
        }
        self.trial_u.copy_from_slice(x);
        for i in 0..self.rotation_dofs.len() {
            let dof = self.rotation_dofs[i];
            let tool = self.tool_dof_start.partition_point(|s| *s <= dof) - 1;
            x[dof] = self.balance_turn(tool, dof)?;
            self.trial_u[dof] = x[dof];
        }
        Ok(())
    }

    /// The turn of `tool`'s rotation `dof` that zeroes its residual, `trial_u` holding the
    /// other unknowns and Newton's turn, the start.
    fn balance_turn(&mut self, tool: usize, dof: usize) -> Result<f64, ProblemError> {
        let committed = self.committed.displacement[dof];
        // The model refuses a turn of over 1 mm in one increment: a start beyond it is a
        // correction from a singular row, and the committed turn starts instead.
        let (min, max) = (committed - 1.0, committed + 1.0);
        let start = self.trial_u[dof];
        let mut theta = if start.is_finite() && (min..=max).contains(&start) { start } else { committed };
        let (mut r, mut dr, scale) = self.turn_residual(tool, dof, theta)?;
        let tolerance = MOMENT_TOLERANCE * scale;
        // Bracket: the largest turn with r < 0 and the smallest with r > 0 met so far.
        let (mut below, mut above): (Option<f64>, Option<f64>) = (None, None);
        let mut reach = FIRST_BRACKET_STEP;
        let mut best = (theta, r);
        for _ in 0..MAX_LOCAL_ITERATIONS {
            if r.abs() <= tolerance {
                return Ok(theta);
            }
            if r < 0.0 {
                below = Some(theta);
            } else {
                above = Some(theta);
            }
            let newton = (dr > 0.0).then(|| theta - r / dr).filter(|t| t.is_finite());
            let next = match (below, above) {
                (Some(lo), Some(hi)) => {
                    // A jump across zero (a node opening or closing at this turn): the best
                    // side is the answer; Newton sees what is left.
                    if hi - lo <= 4.0 * f64::EPSILON * (1.0 + lo.abs().max(hi.abs())) {
                        break;
                    }
                    // Newton where it stays strictly inside the bracket, else its middle.
                    newton.filter(|t| *t > lo && *t < hi).unwrap_or(0.5 * (lo + hi))
                }
                // No sign change yet: on toward the root, by Newton or by a doubling reach,
                // up to 1 mm of turn, where the search stops.
                (Some(_), None) if theta < max => {
                    let t = newton.filter(|t| *t - theta <= reach).unwrap_or(theta + reach);
                    reach *= 2.0;
                    t.min(max)
                }
                (None, Some(_)) if theta > min => {
                    let t = newton.filter(|t| theta - *t <= reach).unwrap_or(theta - reach);
                    reach *= 2.0;
                    t.max(min)
                }
                _ => break,
            };
            theta = next;
            (r, dr, _) = self.turn_residual(tool, dof, theta)?;
            if r.abs() < best.1.abs() {
                best = (theta, r);
            }
        }
        // A jump, a 1 mm turn or the iteration limit: the best turn met; Newton
        // sees what is left.
        Ok(best.0)
    }

    /// The residual of `tool`'s rotation `dof` at the turn `theta` (the rest of `trial_u`
    /// held), its derivative, and the size of the roller's contact forces.
    fn turn_residual(&mut self, tool: usize, dof: usize, theta: f64) -> Result<(f64, f64, f64), ProblemError> {
        self.trial_u[dof] = theta;
        let spring = FREE_COORDINATE_STIFFNESS * self.constraint_stiffness;
        let travel = theta - self.committed.displacement[dof];
        let (mut r, mut dr, mut scale) = (spring * travel, spring, spring);
        let mut buffer = std::mem::take(&mut self.turn_buffer);
        let mut scratch = std::mem::take(&mut self.free_scratch);
        let mut contacts = std::mem::take(&mut self.contacts);
        let mut result = Ok(());
        for pair in contacts.iter_mut() {
            let touches = |n: &NodeRef| matches!(n, NodeRef::Rigid { tool: t, .. } if *t == tool);
            if !(pair.slaves.iter().any(|s| touches(&s.node)) || pair.master.segments.iter().flatten().any(touches)) {
                continue;
            }
            buffer.clear();
            if let Err(e) = pair.evaluate(|n| self.trial_position(n), true, self.threads, &mut buffer) {
                result = Err(ProblemError::Other(format!("contact pair '{}': {e}", pair.name)));
                break;
            }
            for c in buffer.iter_mut() {
                self.append_free_coordinates(c, &mut scratch);
                let Some(a) = c.generalized.iter().position(|d| *d == dof) else { continue };
                let (i, n) = (2 * c.nodes.len() + a, c.coordinates());
                // The residual is minus the contact's generalized force (`evaluate`).
                r -= c.forces[i];
                dr -= c.jacobian[i * n + i];
                scale += c.forces[..2 * c.nodes.len()].iter().map(|f| f.abs()).sum::<f64>();
            }
        }
        self.contacts = contacts;
        self.free_scratch = scratch;
        self.turn_buffer = buffer;
        result?;
        Ok((r, dr, scale))
    }
}
