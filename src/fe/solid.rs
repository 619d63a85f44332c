//! Plane-strain Q4 solid element: a plain function of the element's reference geometry, nodal
//! displacements and committed history (Ferrite-style), returning residual, tangent and the
//! trial stress updates at its Gauss points.
//!
//! `MixedQ1P0` is the Simo–Taylor–Pister u–θ–p element with discontinuous constant θ and p
//! condensed at element level. For the condensed problem θ = v/V (the mean dilatation) and the
//! element is the total-Lagrangian functional ∫ P(F̄) : δF̄ dV with F̄ = (θ/J)^{1/2}·F in plane
//! strain (the in-plane area change equals the volume change because F33 = 1). The isochoric
//! plastic flow then constrains one θ per element instead of one J per Gauss point: no locking.
//! `Standard` is the displacement Q4 (F̄ = F), kept to show what locking looks like.

use nalgebra::{Matrix2, SMatrix, SVector};
use serde::{Deserialize, Serialize};

use super::quadrature::Q4Geometry;
use crate::material::{J2Plasticity, MaterialError, PlasticState};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Formulation {
    /// Plain displacement Q4 with 2x2 Gauss points (locks when nearly incompressible).
    Standard,
    /// Mixed u–θ–p Q1/P0 (mean dilatation).
    #[default]
    MixedQ1P0,
}

pub type Vector8 = SVector<f64, 8>;
pub type Matrix8 = SMatrix<f64, 8, 8>;

#[derive(Clone, Debug)]
pub struct SolidElementOutput {
    /// Internal force vector ∂Π/∂u (per unit thickness), dof order [u1x, u1y, u2x, ...].
    pub residual: Vector8,
    /// d residual / d u (zero when not requested).
    pub tangent: Matrix8,
    pub points: [GaussPointOutput; 4],
}

/// What the model keeps of a Gauss point's stress update (not its tangent, which the element
/// has used: returning the four full updates was a 1 KB copy per element and evaluation).
#[derive(Clone, Copy, Debug, Default)]
pub struct GaussPointOutput {
    /// The trial history, committed if the increment converges.
    pub state: PlasticState,
    pub plastic: bool,
    /// Cauchy stress [σxx, σyy, σzz, σxy].
    pub cauchy: [f64; 4],
}

fn deformation_gradient(geo: &Q4Geometry, g: usize, u: &Vector8) -> Matrix2<f64> {
    let mut f = Matrix2::identity();
    for a in 0..4 {
        let ga = geo.grad_n[g][a];
        for i in 0..2 {
            f[(i, 0)] += u[2 * a + i] * ga.x;
            f[(i, 1)] += u[2 * a + i] * ga.y;
        }
    }
    f
}

/// dJ/du_m for m = 2a + k: cof(F)_kJ · dN_a/dX_J.
fn jacobian_gradient(f: &Matrix2<f64>, geo: &Q4Geometry, g: usize) -> Vector8 {
    let cof = Matrix2::new(f[(1, 1)], -f[(1, 0)], -f[(0, 1)], f[(0, 0)]);
    let mut dj = Vector8::zeros();
    for a in 0..4 {
        let ga = geo.grad_n[g][a];
        for k in 0..2 {
            dj[2 * a + k] = cof[(k, 0)] * ga.x + cof[(k, 1)] * ga.y;
        }
    }
    dj
}

/// Adds Σ_g c_g · d²J_g/du² to `tangent`. J is bilinear in F, so d²J_g/du_m du_n is constant:
/// ±(∇N_a × ∇N_b) at the Gauss point g for (k, l) = (x, y) / (y, x), m = 2a + k, n = 2b + l.
fn add_jacobian_hessians(geo: &Q4Geometry, c: &[f64; 4], tangent: &mut Matrix8) {
    for a in 0..4 {
        for b in 0..4 {
            let cross: f64 = (0..4).map(|g| {
                let (ga, gb) = (geo.grad_n[g][a], geo.grad_n[g][b]);
                c[g] * (ga.x * gb.y - ga.y * gb.x)
            }).sum();
            tangent[(2 * a, 2 * b + 1)] += cross;
            tangent[(2 * a + 1, 2 * b)] -= cross;
        }
    }
}

/// Residual (and tangent if `with_tangent`) of one element from the committed `history`.
pub fn solid_q4(
    formulation: Formulation,
    material: &J2Plasticity,
    geo: &Q4Geometry,
    u: &Vector8,
    history: &[PlasticState; 4],
    with_tangent: bool,
) -> Result<SolidElementOutput, MaterialError> {
    let f: [Matrix2<f64>; 4] = std::array::from_fn(|g| deformation_gradient(geo, g, u));
    let jac: [f64; 4] = f.map(|fg| fg.determinant());
    if let Some(bad) = jac.iter().find(|j| !(**j > 0.0)) {
        return Err(MaterialError::NonPositiveJacobian(*bad));
    }
    let dj: [Vector8; 4] = std::array::from_fn(|g| jacobian_gradient(&f[g], geo, g));

    // Element dilatation θ = v/V and its gradient (mixed only).
    let mixed = formulation == Formulation::MixedQ1P0;
    let vol0 = geo.volume();
    let (mut theta, mut dtheta) = (1.0, Vector8::zeros());
    if mixed {
        theta = (0..4).map(|g| jac[g] * geo.dvol[g]).sum::<f64>() / vol0;
        for g in 0..4 {
            dtheta += dj[g] * (geo.dvol[g] / vol0);
        }
    }

    let mut residual = Vector8::zeros();
    let mut tangent = Matrix8::zeros();
    // Weights of d²J_g/du² in the tangent, and θ's part of d²s/du² (the same at every Gauss
    // point: its weight is summed over the points and its terms added once).
    let mut hessian_weight = [0.0; 4];
    let mut theta_weight = 0.0;
    let mut points = [GaussPointOutput::default(); 4];
    for g in 0..4 {
        // F̄ = s·F with s = (θ/J)^{1/2}; ds/du = ½ s (dθ/θ − dJ/J).
        let (s, w) = if mixed {
            let s = (theta / jac[g]).sqrt();
            (s, dtheta / theta - dj[g] / jac[g])
        } else {
            (1.0, Vector8::zeros())
        };
        let ds = w * (0.5 * s);
        let fbar = f[g] * s;
        let update = material.update_with(&fbar, &history[g], with_tangent)?;
        let p = update.first_piola;
        let dvol = geo.dvol[g];

        // dF̄/du = s·G + vec(F) ⊗ ds, with G = dF/du (rows (i, J) -> 2i + J, column m = 2a + k
        // holding ∇N_a in rows 2k, 2k + 1) and vec(F) row-major. P̄ : dF/du_m = (G^T P̄)_m.
        let ga = geo.grad_n[g];
        let mut p_df = Vector8::zeros();
        for a in 0..4 {
            for k in 0..2 {
                p_df[2 * a + k] = p[(k, 0)] * ga[a].x + p[(k, 1)] * ga[a].y;
            }
        }
        let p_f = p.component_mul(&f[g]).sum();
        residual += (p_df * s + ds * p_f) * dvol;

        if with_tangent {
            // dF̄ᵀ·D·dF̄ = s² GᵀDG + s (GᵀD·F) ⊗ ds + s ds ⊗ (GᵀDᵀ·F) + (F·D·F) ds ⊗ ds, with
            // G's two entries per column used as such: DG is 4 x 8 from two columns of D each.
            let d = update.tangent * dvol;
            let mut dg = SMatrix::<f64, 4, 8>::zeros();
            for b in 0..4 {
                for l in 0..2 {
                    let col = d.column(2 * l) * ga[b].x + d.column(2 * l + 1) * ga[b].y;
                    dg.set_column(2 * b + l, &col);
                }
            }
            let s2 = s * s;
            for a in 0..4 {
                for k in 0..2 {
                    let row = (dg.row(2 * k) * ga[a].x + dg.row(2 * k + 1) * ga[a].y) * s2;
                    let mut t = tangent.row_mut(2 * a + k);
                    t += row;
                }
            }
            if mixed {
                let fv = nalgebra::Vector4::new(f[g][(0, 0)], f[g][(0, 1)], f[g][(1, 0)], f[g][(1, 1)]);
                let dfv = d * fv;
                let mut gt_dfv = Vector8::zeros();
                for a in 0..4 {
                    for k in 0..2 {
                        gt_dfv[2 * a + k] = dfv[2 * k] * ga[a].x + dfv[2 * k + 1] * ga[a].y;
                    }
                }
                let gt_dtfv = dg.tr_mul(&fv);
                let f_d_f = fv.dot(&dfv);
                // P̄ : d²F̄ = ds_n P̄:F_m + ds_m P̄:F_n + d²s_mn P̄:F, with
                // d²s = ½ (ds ⊗ w + s (d²θ/θ − dθ ⊗ dθ/θ² − d²J/J + dJ ⊗ dJ/J²)), as rank-one
                // updates and the constant d²J (d²θ = Σ d²J_g dV_g / V) added after the loop;
                // the material part's rank-one terms join them.
                let (j, djg) = (jac[g], &dj[g]);
                let (c, cs) = (p_f * dvol * 0.5, p_f * dvol * 0.5 * s);
                theta_weight += cs;
                hessian_weight[g] -= cs / j;
                let pd = p_df * dvol;
                tangent.ger(1.0, &(pd + gt_dfv * s), &ds, 1.0);
                tangent.ger(1.0, &ds, &(pd + w * c + gt_dtfv * s + ds * f_d_f), 1.0);
                tangent.ger(cs / (j * j), djg, djg, 1.0);
            }
        }
        points[g] = GaussPointOutput { state: update.state, plastic: update.plastic, cauchy: update.cauchy() };
    }
    if mixed && with_tangent {
        tangent.ger(-theta_weight / (theta * theta), &dtheta, &dtheta, 1.0);
        for g in 0..4 {
            hessian_weight[g] += theta_weight * geo.dvol[g] / (vol0 * theta);
        }
        add_jacobian_hessians(geo, &hessian_weight, &mut tangent);
    }
    Ok(SolidElementOutput { residual, tangent, points })
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    fn element() -> Q4Geometry {
        Q4Geometry::new(&[Vector2::new(0.0, 0.0), Vector2::new(1.2, 0.1), Vector2::new(1.0, 0.9), Vector2::new(-0.1, 1.1)]).unwrap()
    }

    /// Relative error of the element tangent against central differences of the residual.
    fn tangent_error(form: Formulation, u: &Vector8, hist: &[PlasticState; 4], expect_plastic: bool) -> f64 {
        let m = J2Plasticity::default();
        let geo = element();
        let out = solid_q4(form, &m, &geo, u, hist, true).unwrap();
        assert_eq!(out.points.iter().any(|p| p.plastic), expect_plastic);
        let h = 1e-8;
        let mut fd = Matrix8::zeros();
        for n in 0..8 {
            let mut du = Vector8::zeros();
            du[n] = h;
            let rp = solid_q4(form, &m, &geo, &(u + du), hist, false).unwrap().residual;
            let rm = solid_q4(form, &m, &geo, &(u - du), hist, false).unwrap().residual;
            fd.set_column(n, &((rp - rm) / (2.0 * h)));
        }
        (out.tangent - fd).norm() / out.tangent.norm()
    }

    // Tolerance 1e-6 relative (the acceptance); h = 1e-8 mm on a 1 mm element gives
    // truncation ~1e-12 and round-off ~1e-16·|r|/h relative, both well below it.
    #[test]
    fn element_tangent_matches_central_difference_elastic() {
        let u = Vector8::from_row_slice(&[0.0, 0.0, 1e-4, 2e-5, 5e-5, -1e-4, -2e-5, -3e-5]);
        for form in [Formulation::MixedQ1P0, Formulation::Standard] {
            let e = tangent_error(form, &u, &[PlasticState::default(); 4], false);
            assert!(e < 1e-6, "{form:?}: {e}");
        }
    }

    #[test]
    fn element_tangent_matches_central_difference_plastic_large_strain() {
        let m = J2Plasticity::default();
        let geo = element();
        let target = Vector8::from_row_slice(&[0.0, 0.0, 0.45, 0.05, 0.5, -0.25, 0.05, -0.3]);
        for form in [Formulation::MixedQ1P0, Formulation::Standard] {
            // Build a plastic history in a few steps, then check the tangent beyond it.
            let mut hist = [PlasticState::default(); 4];
            for i in 1..=4 {
                let out = solid_q4(form, &m, &geo, &(target * (i as f64 / 5.0)), &hist, false).unwrap();
                hist = out.points.map(|p| p.state);
            }
            let e = tangent_error(form, &target, &hist, true);
            assert!(e < 1e-6, "{form:?}: {e}");
        }
    }

    #[test]
    fn rigid_rotation_gives_zero_residual() {
        let geo = element();
        let x = [Vector2::new(0.0, 0.0), Vector2::new(1.2, 0.1), Vector2::new(1.0, 0.9), Vector2::new(-0.1, 1.1)];
        let rot = nalgebra::Rotation2::new(0.7);
        let mut u = Vector8::zeros();
        for a in 0..4 {
            let d = rot * x[a] - x[a];
            u[2 * a] = d.x;
            u[2 * a + 1] = d.y;
        }
        let out = solid_q4(Formulation::MixedQ1P0, &J2Plasticity::default(), &geo, &u, &[PlasticState::default(); 4], false).unwrap();
        assert!(out.residual.norm() < 1e-9, "{}", out.residual.norm());
    }
}
