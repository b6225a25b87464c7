//! Thermal tooth-profile deformation and flash-temperature stiffness (MODEL.md §4.5–§4.6, eqs (21)–(23)) and
//! the combination law of eq. (1) that yields the resultant stiffness k_sum of a tooth pair (MODEL.md §4.1, A1).
//!
//! Pure functions with explicit arguments in SI units (temperatures in °C).

use crate::geometry::involute;
use crate::math;
use crate::params::CombinationLaw;

/// Tooth thickness ι_g at the contact radius (MODEL.md §4.5) [m]:
/// ι_g = l_g r_g / r_d,g ∓ 2 r_g [inv(arccos(r_b,g/r_g)) − inv α₀],
/// with "−" for an external tooth and "+" for the internal ring (`internal = true`, A26).
///
/// `reference_thickness` l_g [m] (πm/2 by default), `pitch_radius` r_d,g [m], `base_radius` r_b,g [m],
/// `contact_radius` r_g ≥ r_b,g [m], `pressure_angle` α₀ [rad].
pub fn tooth_thickness_at_radius(
    reference_thickness: f64,
    pitch_radius: f64,
    base_radius: f64,
    contact_radius: f64,
    pressure_angle: f64,
    internal: bool,
) -> f64 {
    let alpha_contact = math::acos((base_radius / contact_radius).min(1.0));
    let bracket = involute(alpha_contact) - involute(pressure_angle);
    let sign = if internal { 1.0 } else { -1.0 };
    reference_thickness * contact_radius / pitch_radius + sign * 2.0 * contact_radius * bracket
}

/// Which reading of the stripped operator inside the base-circle deformation o_g is used (MODEL.md A6).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseCircleSign {
    /// [r_b²(1 − 2χ) − r_z²]: the stripping rule's reading (17.5 / 63.4 µm for I1 / I2).
    Minus,
    /// [r_b²(1 − 2χ) + r_z²] (22.0 / 68.4 µm for I1 / I2).
    Plus,
}

/// Thermal deformation of the base circle o_g (MODEL.md §4.5) [m]:
/// o_g = λ r_b t(r_z) + λ r_b (1 + χ)[r_b²(1 − 2χ) ∓ r_z²][t(r_b) − t(r_z)] / ((1 − χ)(r_b² − r_z²)).
///
/// `expansion` λ_g [1/°C], `base_radius` r_b [m], `shaft_radius` r_z < r_b [m], `poisson` χ [-],
/// `shaft_temperature` t(r_z) and `base_temperature` t(r_b) [°C].
pub fn base_circle_deformation(
    expansion: f64,
    base_radius: f64,
    shaft_radius: f64,
    poisson: f64,
    temperatures: [f64; 2],
    sign: BaseCircleSign,
) -> f64 {
    let [shaft_temperature, base_temperature] = temperatures;
    let rb2 = base_radius * base_radius;
    let rz2 = shaft_radius * shaft_radius;
    let bracket = match sign {
        BaseCircleSign::Minus => rb2 * (1.0 - 2.0 * poisson) - rz2,
        BaseCircleSign::Plus => rb2 * (1.0 - 2.0 * poisson) + rz2,
    };
    let uniform = expansion * base_radius * shaft_temperature;
    let gradient = expansion
        * base_radius
        * (1.0 + poisson)
        * bracket
        * (base_temperature - shaft_temperature)
        / ((1.0 - poisson) * (rb2 - rz2));
    uniform + gradient
}

/// Inputs of eq. (21) for one flank at one contact position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlankThermal {
    /// Linear expansion coefficient λ_g [1/°C].
    pub expansion: f64,
    /// Temperature rise ΔT_g driving the expansion [°C] (T_F in mode M1, T_C − T_0 in M2 and M3).
    pub temperature_rise: f64,
    /// Tooth thickness at the contact radius ι_g [m].
    pub thickness: f64,
    /// Pressure angle at the contact point α_g = arccos(r_b,g/r_g) [rad].
    pub pressure_angle: f64,
    /// Base-circle term δ_base o_g [m] (zero except in mode M3).
    pub base_deformation: f64,
}

/// Thermal profile deformation of one flank along the line of action, eq. (21) [m]:
/// ε_g = κ_th {λ_g ΔT_g (ι_g/2) cos α_g + δ_base o_g sin α_g}.
pub fn profile_deformation(kappa: f64, flank: &FlankThermal) -> f64 {
    let half_thickness = 0.5 * flank.thickness;
    kappa
        * (flank.expansion
            * flank.temperature_rise
            * half_thickness
            * math::cos(flank.pressure_angle)
            + flank.base_deformation * math::sin(flank.pressure_angle))
}

/// Flash-temperature stiffness of one tooth pair, eqs (22)–(23) [N/m]:
/// k_flash = f_n / (ε₁ + ε₂), the two flank stiffnesses f_n/ε_g in series. Infinite (no reduction) when the total
/// deformation is zero or negative, or the load is zero.
pub fn flash_stiffness(pair_load: f64, deformations: [f64; 2]) -> f64 {
    let total = deformations[0] + deformations[1];
    if total > 0.0 && pair_load > 0.0 {
        pair_load / total
    } else {
        f64::INFINITY
    }
}

/// Resultant stiffness of one tooth pair k_sum,y [N/m] from k_t,y and k_flash,y [N/m] (eq. (1)).
pub fn combine_pair_stiffness(law: CombinationLaw, k_t: f64, k_flash: f64) -> f64 {
    if !k_flash.is_finite() {
        return k_t;
    }
    match law {
        CombinationLaw::Series => k_t * k_flash / (k_t + k_flash),
        CombinationLaw::Additive => k_t + k_flash,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pitch_thickness_is_reference_thickness() {
        // At the pitch radius the involute bracket vanishes and ι = l_g.
        let m = 1.5e-3;
        let r = 29.0 * m / 2.0;
        let alpha = 20f64.to_radians();
        let rb = r * math::cos(alpha);
        let l = std::f64::consts::PI * m / 2.0;
        let iota = tooth_thickness_at_radius(l, r, rb, r, alpha, false);
        assert!((iota - l).abs() < 1e-15);
    }

    #[test]
    fn series_never_raises_stiffness() {
        let k = combine_pair_stiffness(CombinationLaw::Series, 2e8, 5e8);
        assert!(k < 2e8 && k > 0.0);
        assert_eq!(
            combine_pair_stiffness(CombinationLaw::Series, 2e8, f64::INFINITY),
            2e8
        );
    }
}
