//! Points and vectors of the plane as pairs of scalars, plain or dual (`crate::dual::Scalar`):
//! the few operations that node to segment and mortar share.

use crate::dual::Scalar;

/// The 2D cross product a × b.
#[inline(always)]
pub(crate) fn cross<T: Scalar>(a: (T, T), b: (T, T)) -> T {
    a.0 * b.1 - a.1 * b.0
}

/// Unit outward normal (t_y, −t_x)/|t| of a segment along t with its body on the left.
#[inline(always)]
pub(crate) fn outward<T: Scalar>(t: (T, T)) -> (T, T) {
    let l = (t.0 * t.0 + t.1 * t.1).sqrt();
    (t.1 / l, -t.0 / l)
}

/// The unit vector along a + b: the averaged normal of two adjacent segments at their node.
#[inline(always)]
pub(crate) fn average<T: Scalar>(a: (T, T), b: (T, T)) -> (T, T) {
    let (x, y) = (a.0 + b.0, a.1 + b.1);
    let l = (x * x + y * y).sqrt();
    (x / l, y / l)
}

/// The real parts of a point.
#[inline(always)]
pub(crate) fn re<T: Scalar>(p: (T, T)) -> (f64, f64) {
    (p.0.re(), p.1.re())
}
