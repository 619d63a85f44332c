//! Isotropic hardening curves sigma_y(eps_p) for the J2 model.

use serde::{Deserialize, Serialize};

use super::MaterialError;

/// Uniaxial yield stress as a function of the equivalent plastic strain.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Hardening {
    /// Swift power law sigma_y = k·(eps0 + eps_p)^n (the report: 536·(0.0033 + eps_p)^0.21 MPa).
    PowerLaw { k: f64, eps0: f64, n: f64 },
    /// Piecewise-linear table (eps_p ascending from 0, sigma_y); the last slope continues beyond
    /// the table so that the tangent stays consistent.
    Tabulated { eps_p: Vec<f64>, sigma_y: Vec<f64> },
}

impl Default for Hardening {
    fn default() -> Self {
        Hardening::PowerLaw { k: 536.0, eps0: 0.0033, n: 0.21 }
    }
}

impl Hardening {
    pub fn validate(&self) -> Result<(), MaterialError> {
        match self {
            Hardening::PowerLaw { k, eps0, n } => {
                let ok = k.is_finite() && *k > 0.0 && eps0.is_finite() && *eps0 > 0.0 && n.is_finite() && *n >= 0.0 && *n < 1.0;
                if !ok {
                    return Err(MaterialError::InvalidParameter(format!(
                        "power-law hardening needs k > 0, eps0 > 0, 0 <= n < 1 (got k = {k}, eps0 = {eps0}, n = {n})"
                    )));
                }
            }
            Hardening::Tabulated { eps_p, sigma_y } => {
                let ok = eps_p.len() >= 2
                    && eps_p.len() == sigma_y.len()
                    && eps_p[0] == 0.0
                    && eps_p.windows(2).all(|w| w[1] > w[0])
                    && sigma_y.iter().all(|s| s.is_finite() && *s > 0.0)
                    && eps_p.iter().all(|e| e.is_finite());
                if !ok {
                    return Err(MaterialError::InvalidParameter(
                        "tabulated hardening needs >= 2 points, eps_p strictly ascending from 0, sigma_y > 0".into(),
                    ));
                }
            }
        }
        Ok(())
    }

    /// (sigma_y, d sigma_y / d eps_p) at `eps_p` >= 0.
    pub fn evaluate(&self, eps_p: f64) -> (f64, f64) {
        match self {
            Hardening::PowerLaw { k, eps0, n } => {
                let base = eps0 + eps_p;
                let s = k * base.powf(*n);
                (s, n * s / base)
            }
            Hardening::Tabulated { eps_p: e, sigma_y: s } => {
                let last = e.len() - 2;
                let i = match e.iter().position(|&x| x > eps_p) {
                    Some(0) => 0,
                    Some(j) => (j - 1).min(last),
                    None => last,
                };
                let slope = (s[i + 1] - s[i]) / (e[i + 1] - e[i]);
                (s[i] + slope * (eps_p - e[i]), slope)
            }
        }
    }

    pub fn initial_yield_stress(&self) -> f64 {
        self.evaluate(0.0).0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn report_power_law_initial_yield_is_about_161_mpa() {
        // docs/verification.md: 536·0.0033^0.21 ≈ 161 MPa.
        let s0 = Hardening::default().initial_yield_stress();
        assert!((s0 - 536.0 * 0.0033f64.powf(0.21)).abs() < 1e-12);
        assert!((s0 - 161.0).abs() < 1.0, "{s0}");
    }

    #[test]
    fn hardening_slopes_match_central_differences() {
        let curves = [
            Hardening::default(),
            Hardening::Tabulated { eps_p: vec![0.0, 0.1, 0.5], sigma_y: vec![200.0, 300.0, 350.0] },
        ];
        for h in &curves {
            // Central differences away from the table's kinks; h = 1e-7 keeps the error ~1e-8.
            for &e in &[1e-4, 0.03, 0.33, 0.8] {
                let d = 1e-7;
                let fd = (h.evaluate(e + d).0 - h.evaluate(e - d).0) / (2.0 * d);
                let (_, slope) = h.evaluate(e);
                assert!((fd - slope).abs() <= 1e-5 * slope.abs().max(1.0), "{h:?} at {e}: {fd} vs {slope}");
            }
        }
    }
}
