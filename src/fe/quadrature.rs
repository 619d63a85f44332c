//! Gauss quadrature and bilinear (Q4) shape functions on the reference square [-1, 1]².

use nalgebra::{Matrix2, Vector2};

/// 2x2 Gauss points (weights 1), ordered counter-clockwise like the element nodes.
pub const GAUSS_2X2: [[f64; 2]; 4] = {
    const G: f64 = 0.577_350_269_189_625_8; // 1/sqrt(3)
    [[-G, -G], [G, -G], [G, G], [-G, G]]
};

/// Natural coordinates of the Q4 nodes, counter-clockwise.
pub const Q4_NODES: [[f64; 2]; 4] = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];

/// Shape function values at (xi, eta).
pub fn q4_shape(xi: f64, eta: f64) -> [f64; 4] {
    Q4_NODES.map(|[a, b]| 0.25 * (1.0 + a * xi) * (1.0 + b * eta))
}

/// Shape function derivatives with respect to (xi, eta).
pub fn q4_shape_derivatives(xi: f64, eta: f64) -> [Vector2<f64>; 4] {
    Q4_NODES.map(|[a, b]| Vector2::new(0.25 * a * (1.0 + b * eta), 0.25 * b * (1.0 + a * xi)))
}

/// Reference-configuration data of one Q4 element at its 2x2 Gauss points: dN/dX and the
/// integration weight times det(dX/dxi). Computed once; the reference mesh never changes.
#[derive(Clone, Debug)]
pub struct Q4Geometry {
    pub grad_n: [[Vector2<f64>; 4]; 4],
    pub dvol: [f64; 4],
}

impl Q4Geometry {
    /// `None` when the element is inverted or degenerate at a Gauss point.
    pub fn new(x: &[Vector2<f64>; 4]) -> Option<Self> {
        let mut grad_n = [[Vector2::zeros(); 4]; 4];
        let mut dvol = [0.0; 4];
        for (g, [xi, eta]) in GAUSS_2X2.iter().enumerate() {
            let dn = q4_shape_derivatives(*xi, *eta);
            let mut jac = Matrix2::zeros();
            for a in 0..4 {
                jac += x[a] * dn[a].transpose();
            }
            let det = jac.determinant();
            if !(det > 0.0) {
                return None;
            }
            let jinv_t = jac.try_inverse()?.transpose();
            for a in 0..4 {
                grad_n[g][a] = jinv_t * dn[a];
            }
            dvol[g] = det;
        }
        Some(Q4Geometry { grad_n, dvol })
    }

    pub fn volume(&self) -> f64 {
        self.dvol.iter().sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shape_functions_partition_unity_and_reproduce_linear_fields() {
        let x = [Vector2::new(0.0, 0.0), Vector2::new(2.0, 0.1), Vector2::new(2.2, 1.5), Vector2::new(-0.1, 1.0)];
        let geo = Q4Geometry::new(&x).unwrap();
        for g in 0..4 {
            let sum: Vector2<f64> = geo.grad_n[g].iter().sum();
            assert!(sum.norm() < 1e-14);
            // grad of the field X itself is the identity.
            let mut grad = Matrix2::zeros();
            for a in 0..4 {
                grad += x[a] * geo.grad_n[g][a].transpose();
            }
            assert!((grad - Matrix2::identity()).norm() < 1e-14);
        }
        // Area of the quadrilateral by the shoelace formula.
        let area = 0.5 * (0..4).map(|i| x[i].perp(&x[(i + 1) % 4])).sum::<f64>();
        assert!((geo.volume() - area).abs() < 1e-14);
        assert!((q4_shape(0.3, -0.2).iter().sum::<f64>() - 1.0).abs() < 1e-15);
    }
}
