//! The viscosity–temperature law of the oil: ASTM D341 (Walther), log10 log10(ν + 0.7) = A − B log10 T with ν the
//! kinematic viscosity [mm²/s] and T the absolute temperature [K], through two reference points. The dynamic
//! viscosity of the parameter set (`lubricant.viscosity`, given at `operating.bulk_temperature`) is scaled by
//! ν(T) / ν(T_set), the density taken as constant, so that the parameter set's temperature gives exactly its
//! viscosity.

use crate::math;
use serde::{Deserialize, Serialize};

/// Two points (T [K], ν [m²/s]) of the Walther line of the oil.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WaltherLaw {
    pub temperature_1: f64,
    pub viscosity_1: f64,
    pub temperature_2: f64,
    pub viscosity_2: f64,
}

impl Default for WaltherLaw {
    /// An ISO VG 100 mineral gear oil (viscosity index ≈ 95): 100 mm²/s at 40 °C, 11.1 mm²/s at 100 °C; with a
    /// density of 0.86 g/cm³ its 100 °C dynamic viscosity is 9.5 mPa s, near the paper's 10 mPa s.
    fn default() -> Self {
        WaltherLaw {
            temperature_1: 313.15,
            viscosity_1: 100e-6,
            temperature_2: 373.15,
            viscosity_2: 11.1e-6,
        }
    }
}

/// log10 log10(ν + 0.7), ν in mm²/s.
fn walther(viscosity: f64) -> f64 {
    math::log10(math::log10(viscosity * 1e6 + 0.7))
}

impl WaltherLaw {
    /// Both temperatures finite, > 0 and distinct, both viscosities finite and > 0, the viscosity falling with
    /// temperature. The message names the parameter (`oil.*`), the value and the allowed range.
    pub fn validate(&self) -> Result<(), String> {
        for (name, value) in [
            ("oil.T_1", self.temperature_1),
            ("oil.nu_1", self.viscosity_1),
            ("oil.T_2", self.temperature_2),
            ("oil.nu_2", self.viscosity_2),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(format!(
                    "{name} = {value} is outside the allowed range (0, inf)"
                ));
            }
        }
        let falls =
            (self.temperature_2 - self.temperature_1) * (self.viscosity_2 - self.viscosity_1) < 0.0;
        if !falls {
            return Err(format!(
                "oil.nu_2 = {} m2/s at oil.T_2 = {} K must lie below oil.nu_1 = {} m2/s at oil.T_1 = {} K when \
                 oil.T_2 > oil.T_1 (an oil thins when it warms)",
                self.viscosity_2, self.temperature_2, self.viscosity_1, self.temperature_1
            ));
        }
        Ok(())
    }

    /// The kinematic viscosity at `temperature` [K] [m²/s].
    pub fn viscosity(&self, temperature: f64) -> f64 {
        let (x1, x2) = (
            math::log10(self.temperature_1),
            math::log10(self.temperature_2),
        );
        let (w1, w2) = (walther(self.viscosity_1), walther(self.viscosity_2));
        let b = (w1 - w2) / (x2 - x1);
        let w = w1 - b * (math::log10(temperature) - x1);
        (math::powf(10.0, math::powf(10.0, w)) - 0.7) * 1e-6
    }

    /// ν(T) / ν(T_set): the factor on a viscosity given at `set_temperature` [K].
    pub fn ratio(&self, temperature: f64, set_temperature: f64) -> f64 {
        if temperature == set_temperature {
            return 1.0;
        }
        self.viscosity(temperature) / self.viscosity(set_temperature)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_line_passes_through_both_points_and_falls_with_temperature() {
        let law = WaltherLaw::default();
        for (t, nu) in [
            (law.temperature_1, law.viscosity_1),
            (law.temperature_2, law.viscosity_2),
        ] {
            assert!(
                (law.viscosity(t) / nu - 1.0).abs() < 1e-12,
                "{t} K: {}",
                law.viscosity(t)
            );
        }
        let (cold, warm) = (law.viscosity(333.15), law.viscosity(353.15));
        assert!(law.viscosity_1 > cold && cold > warm && warm > law.viscosity_2);
        // ISO VG 100 at 60 °C: about 40 mm²/s by the Walther chart.
        assert!((cold * 1e6 - 40.0).abs() < 3.0, "{}", cold * 1e6);
        assert_eq!(law.ratio(373.15, 373.15), 1.0);
        assert!(law.ratio(393.15, 373.15) < 1.0);
    }

    #[test]
    fn bad_reference_points_are_named() {
        let law = WaltherLaw {
            viscosity_2: 2e-4,
            ..WaltherLaw::default()
        };
        assert!(law.validate().unwrap_err().contains("oil.nu_2"));
        let law = WaltherLaw {
            temperature_1: -1.0,
            ..WaltherLaw::default()
        };
        assert!(law.validate().unwrap_err().contains("oil.T_1 = -1"));
    }
}
