//! The hot kernels compiled once more for the CPU's vector extensions, chosen at run time.
//!
//! An FMU's binary must run on any x86-64 its users have, so the crate is built for the
//! baseline (SSE2). `vectorized` runs a kernel inside a copy of itself compiled for AVX2 and
//! FMA where the CPU has them: pulp (which faer's LU already uses for the same purpose) detects
//! the extensions once and calls the kernel through a function with those target features. The
//! mortar segment's second-order duals fill the wider registers: 1.25 to 1.4x on the BUT's segment
//! kernels, 0.89 of a BUT run's time (docs/verification.md, "The mortar kernels in AVX2").
//!
//! Only the code inlined into the kernel's closure gets the features: the kernel is
//! `#[inline(always)]` for that reason, and pass an `#[inline(always)]` closure. Forcing the
//! kernel's helpers inline as well and wrapping the whole segment routine with its seven
//! seedings gained nothing on the BUT run (0.99 of the time before, paired) and made the
//! build of the library and the benchmark 6.7 instead of 4.7 minutes. The results are the same
//! bits on every path: Rust contracts no `a*b + c` into a fused multiply-add and reorders no
//! sums, so the wider registers only do the same operations side by side (tested below).

/// Runs `kernel` compiled for AVX2 and FMA if the CPU has them, else for the baseline.
#[inline(always)]
pub fn vectorized<R>(kernel: impl FnOnce() -> R) -> R {
    pulp::Arch::new().dispatch(kernel)
}

/// The vector extensions `vectorized` runs the kernels with on this CPU (for the benchmark's
/// and the tests' reports).
pub fn extensions() -> &'static str {
    #[cfg(target_arch = "x86_64")]
    {
        match pulp::Arch::new() {
            pulp::Arch::V3(_) => "AVX2 and FMA",
            _ => "the x86-64 baseline (SSE2)",
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        "the target's baseline"
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::mortar::{mortar_segment, mortar_segment_fixed_slave, Topology, MORTAR_COORDS};
    use crate::dual::Dual2;

    fn bits(v: impl IntoIterator<Item = f64>) -> Vec<u64> {
        v.into_iter().map(f64::to_bits).collect()
    }

    // The copies for the CPU's extensions must do the same operations as the baseline: the same
    // bits (on a CPU without AVX2 both run the baseline and these compare it with itself).

    #[test]
    fn the_vectorized_mortar_kernel_gives_the_baselines_bits() {
        println!("extensions: {}", extensions());
        // A curved slave over a bent, smoothed master with its neighbours (every branch of the
        // kinematics: both projections, the Hermite meet), all 16 coordinates seeded, then the
        // master's 8 as for the BUT die.
        let x = [-1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 2.0, 0.1, 0.8, -0.05, -0.3, -0.02, 1.9, -0.15, -1.4, -0.1];
        let u = [0.01, -0.02, 0.003, 0.001, -0.002, 0.004, 0.0, 0.01, 0.02, 0.01, -0.01, 0.0, 0.003, -0.002, 0.001, 0.004];
        let un = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.03, 0.0, -0.05, 0.01, -0.02, 0.0, -0.04, 0.0];
        let exact = Some([[-0.06, -1.0f64], [0.04, -1.0]].map(|[x, y]| [x / x.hypot(y), y / x.hypot(y)]));
        for (smooth_master, slave_normals) in [(false, None), (true, None), (true, exact)] {
            let topology = Topology { slave_neighbours: [true, true], master_neighbours: [true, true], smooth_master, slave_normals, ..Default::default() };
            let seeded: [Dual2<16, 136>; MORTAR_COORDS] = std::array::from_fn(|i| Dual2::variable(u[i], i));
            let base = mortar_segment(&x, &seeded, &un, &topology).unwrap();
            let wide = vectorized(#[inline(always)] || mortar_segment(&x, &seeded, &un, &topology)).unwrap();
            for (p, q) in base.gap.iter().chain(&base.slip).zip(wide.gap.iter().chain(&wide.slip)) {
                let all = |d: &Dual2<16, 136>| bits([d.re].into_iter().chain(d.grad).chain((0..16).flat_map(|i| (i..16).map(move |j| (i, j))).map(|(i, j)| d.hessian(i, j))));
                assert_eq!(all(p), all(q), "smooth master {smooth_master}, exact normals {}", slave_normals.is_some());
            }
            // The BUT die's kind: only the master's 8 coordinates seeded (the others constant),
            // through the kernel for a fixed slave that the die takes (with exact normals its own
            // path, otherwise the general one).
            let master: [Dual2<8, 36>; MORTAR_COORDS] = std::array::from_fn(|i| if i >= 8 { Dual2::variable(u[i], i - 8) } else { crate::dual::Scalar::from(u[i]) });
            let base = mortar_segment_fixed_slave(&x, &master, &un, &topology).unwrap();
            let wide = vectorized(#[inline(always)] || mortar_segment_fixed_slave(&x, &master, &un, &topology)).unwrap();
            for (p, q) in base.gap.iter().chain(&base.slip).zip(wide.gap.iter().chain(&wide.slip)) {
                let all = |d: &Dual2<8, 36>| bits([d.re].into_iter().chain(d.grad).chain((0..8).flat_map(|i| (i..8).map(move |j| (i, j))).map(|(i, j)| d.hessian(i, j))));
                assert_eq!(all(p), all(q), "8 seeds, smooth master {smooth_master}, exact normals {}", slave_normals.is_some());
            }
        }
    }
}
