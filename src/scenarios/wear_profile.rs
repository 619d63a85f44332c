//! A wear profile along a tool surface, and the measures its mesh convergence is judged by:
//! the largest wear and where it sits, the total (the integral along the surface), the
//! roughness (how much a node departs from the mean of its neighbours) and the L1 distance of
//! two profiles.

/// Wear `wear[i]` at surface coordinate `s[i]` (increasing).
#[derive(Clone, Debug, PartialEq)]
pub struct WearProfile {
    pub s: Vec<f64>,
    pub wear: Vec<f64>,
}

impl WearProfile {
    pub fn new(s: Vec<f64>, wear: Vec<f64>) -> Self {
        assert_eq!(s.len(), wear.len());
        WearProfile { s, wear }
    }

    /// (largest wear, its surface coordinate).
    pub fn peak(&self) -> (f64, f64) {
        self.wear.iter().zip(&self.s).fold((0.0, f64::NAN), |(w, s), (wi, si)| if *wi > w { (*wi, *si) } else { (w, s) })
    }

    /// ∫ wear ds over [a, b] (the piecewise-linear profile, exact).
    pub fn integral(&self, a: f64, b: f64) -> f64 {
        let mut pts = vec![a];
        pts.extend(self.s.iter().copied().filter(|s| *s > a && *s < b));
        pts.push(b);
        pts.windows(2).map(|w| 0.5 * (self.at(w[0]) + self.at(w[1])) * (w[1] - w[0])).sum()
    }

    /// The largest mean wear over a window of `width` along the surface, and the window's
    /// centre: what a stylus of that width would read, a measure of the peak that does not
    /// hinge on one node. Windows are centred on the nodes and midway between them.
    pub fn windowed_peak(&self, width: f64) -> (f64, f64) {
        let (lo, hi) = (self.s[0] + 0.5 * width, self.s[self.s.len() - 1] - 0.5 * width);
        let centres = self.s.iter().copied().chain(self.s.windows(2).map(|w| 0.5 * (w[0] + w[1]))).filter(|c| *c >= lo && *c <= hi);
        centres.map(|c| (self.integral(c - 0.5 * width, c + 0.5 * width) / width, c)).fold((0.0, f64::NAN), |best, x| if x.0 > best.0 { x } else { best })
    }

    /// ∫ wear ds over the whole profile.
    pub fn total(&self) -> f64 {
        self.integral(self.s[0], self.s[self.s.len() - 1])
    }

    /// Linear interpolation at `s` (clamped at the ends).
    pub fn at(&self, s: f64) -> f64 {
        crate::cosim::scenario_fmu::interpolate(&self.s, &self.wear, s)
    }

    /// mean |w_i − (w_{i−1} + w_{i+1})/2| / mean w over the interior nodes with s in `range`:
    /// 0 for a linear profile, about 1 for a sawtooth of full amplitude.
    pub fn roughness(&self, range: std::ops::Range<f64>) -> f64 {
        let (mut dev, mut sum, mut n) = (0.0, 0.0, 0usize);
        for i in 1..self.s.len().saturating_sub(1) {
            if range.contains(&self.s[i]) {
                dev += (self.wear[i] - 0.5 * (self.wear[i - 1] + self.wear[i + 1])).abs();
                sum += self.wear[i];
                n += 1;
            }
        }
        if n == 0 || sum == 0.0 {
            0.0
        } else {
            dev / sum
        }
    }

    /// ∫|w − w_other| ds / ∫|w| ds over this profile's nodes (the other interpolated there).
    pub fn l1_distance(&self, other: &WearProfile) -> f64 {
        let diff = WearProfile::new(self.s.clone(), self.s.iter().zip(&self.wear).map(|(s, w)| (w - other.at(*s)).abs()).collect());
        let abs = WearProfile::new(self.s.clone(), self.wear.iter().map(|w| w.abs()).collect());
        diff.total() / abs.total()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn measures_of_a_tent_and_a_sawtooth() {
        // Tent w = 1 − |s − 1| on [0, 2] at 0.25 spacing: peak 1 at s = 1, total exactly 1
        // (piecewise linear), roughness only at the apex: |1 − 0.75| / Σw.
        let s: Vec<f64> = (0..=8).map(|i| 0.25 * i as f64).collect();
        let tent = WearProfile::new(s.clone(), s.iter().map(|s| 1.0 - (s - 1.0).abs()).collect());
        assert_eq!(tent.peak(), (1.0, 1.0));
        assert!((tent.total() - 1.0).abs() < 1e-15);
        let interior: f64 = tent.wear[1..8].iter().sum();
        assert!((tent.roughness(0.0..2.0) - 0.25 / interior).abs() < 1e-15);
        // A sawtooth 1, 0, 1, 0, ...: every interior node departs by 1 from its neighbours' mean.
        let saw = WearProfile::new(s.clone(), (0..=8).map(|i| (i % 2) as f64).collect());
        let expected = 7.0 / saw.wear[1..8].iter().sum::<f64>();
        assert!((saw.roughness(0.0..2.0) - expected).abs() < 1e-15);
        // A window of 0.5 around the apex of the tent: mean of 1 − |s − 1| over [0.75, 1.25].
        let (peak, at) = tent.windowed_peak(0.5);
        assert!((peak - 0.875).abs() < 1e-15 && at == 1.0, "{peak} at {at}");
        assert!((tent.integral(0.1, 1.9) - (1.0 - 0.01)).abs() < 1e-14);
        // L1 distance of a profile from twice itself is 1.
        let twice = WearProfile::new(s, tent.wear.iter().map(|w| 2.0 * w).collect());
        assert!((tent.l1_distance(&twice) - 1.0).abs() < 1e-14);
    }
}
