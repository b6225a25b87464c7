//! Tribology of one tooth contact: surface velocities, sliding and entraining velocity, mixed-lubrication friction
//! coefficient, Hertz half-width and Blok flash temperature (MODEL.md §4.4, eqs (15)–(20)).
//!
//! Pure functions with explicit arguments in SI units, except where a formula is defined in other units (the
//! Benedict–Kelley lubricant viscosity in cP and roughness in µin); the viscosity conversion happens here, the roughness
//! one in [`roughness_in_unit`].

use crate::math;
use crate::params::{RoughnessUnit, roughness_in_unit};

/// Benedict–Kelley constant 29.66 for f_e [N/m], η [cP], v [m/s] (MODEL.md §4.4, derived from B&K's imperial
/// 3.17×10⁸ for lb/in, cP, in/s).
pub const BENEDICT_KELLEY_CONSTANT: f64 = 29.66;
/// Benedict–Kelley base coefficient 0.0127.
pub const BENEDICT_KELLEY_BASE: f64 = 0.0127;
/// Benedict–Kelley reference roughness 50 (in the unit of [`RoughnessUnit`]).
pub const BENEDICT_KELLEY_REFERENCE_ROUGHNESS: f64 = 50.0;

/// Benedict–Kelley mixed-lubrication friction law, eq. (16), with the clamps of MODEL.md §2.3.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BenedictKelley {
    /// Lubricant dynamic viscosity η_M [Pa s] (converted to cP inside the formula).
    pub viscosity: f64,
    /// Average surface roughness S_a [m].
    pub roughness: f64,
    /// Unit of S_a inside 50/(50 − S_a).
    pub roughness_unit: RoughnessUnit,
    /// Upper clamp μ_max [-]; the result lies in [0, μ_max].
    pub mu_max: f64,
    /// Lower bound of the sliding velocity inside the logarithm [m/s]; keeps μ finite at the pitch point.
    pub sliding_velocity_min: f64,
}

impl BenedictKelley {
    /// Roughness factor C_R = 50/(50 − S_a) [-].
    pub fn roughness_factor(&self) -> f64 {
        let sa = roughness_in_unit(self.roughness, self.roughness_unit);
        BENEDICT_KELLEY_REFERENCE_ROUGHNESS / (BENEDICT_KELLEY_REFERENCE_ROUGHNESS - sa)
    }

    /// Friction coefficient μ [-] of eq. (16):
    /// μ = 0.0127 · 50/(50 − S_a) · log₁₀[29.66 f_e / (η v_s v_c²)], clamped to [0, μ_max],
    /// with v_s replaced by max(v_s, v_s,min) inside the logarithm.
    ///
    /// `load_per_width` f_e [N/m], `sliding` v_s [m/s], `entraining` v_c [m/s]. A zero load gives 0; a zero
    /// entraining velocity (standstill) gives μ_max, the limit of the logarithm.
    pub fn coefficient(&self, load_per_width: f64, sliding: f64, entraining: f64) -> f64 {
        if load_per_width.is_nan() || load_per_width <= 0.0 {
            return 0.0;
        }
        let viscosity_cp = self.viscosity * 1.0e3;
        let vs = sliding.abs().max(self.sliding_velocity_min);
        let vc = entraining.abs();
        let denominator = viscosity_cp * vs * vc * vc;
        if denominator.is_nan() || denominator <= 0.0 {
            return self.mu_max;
        }
        let argument = BENEDICT_KELLEY_CONSTANT * load_per_width / denominator;
        let mu = BENEDICT_KELLEY_BASE * self.roughness_factor() * math::log10(argument);
        clamp_friction(mu, self.mu_max)
    }
}

/// Clamps a friction coefficient to [0, μ_max]; NaN maps to 0.
pub fn clamp_friction(mu: f64, mu_max: f64) -> f64 {
    if mu.is_nan() {
        0.0
    } else {
        mu.clamp(0.0, mu_max)
    }
}

/// Friction law of a mesh (MODEL.md §9 `friction_model`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FrictionLaw {
    /// Benedict–Kelley, eq. (16).
    BenedictKelley(BenedictKelley),
    /// A constant coefficient [-].
    Constant(f64),
    /// No friction (μ = 0).
    Off,
}

impl FrictionLaw {
    /// Friction coefficient μ [-] for load per width f_e [N/m], sliding v_s and entraining v_c velocity [m/s].
    pub fn coefficient(&self, load_per_width: f64, sliding: f64, entraining: f64) -> f64 {
        match self {
            FrictionLaw::BenedictKelley(bk) => bk.coefficient(load_per_width, sliding, entraining),
            FrictionLaw::Constant(mu) => *mu,
            FrictionLaw::Off => 0.0,
        }
    }
}

/// Tangential (rolling) surface velocity of a flank, eq. (17): v_g = ω_g √(r_g² − r_b,g²) = ω_g ρ_g [m/s].
/// `omega` [rad/s] is the gear's speed in the frame where its axis is fixed (the carrier frame for the
/// planetary stage, MODEL.md §12 item 4); `radius_of_curvature` ρ_g [m].
pub fn surface_velocity(omega: f64, radius_of_curvature: f64) -> f64 {
    omega * radius_of_curvature
}

/// Contact radius of a flank, eqs (18)–(19): r_g = √(r_b,g² + ρ_g²) [m].
pub fn contact_radius(base_radius: f64, radius_of_curvature: f64) -> f64 {
    math::hypot(base_radius, radius_of_curvature)
}

/// The two flank surface velocities of one contact [m/s] (driver 1, driven 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceVelocities {
    /// Driver flank velocity v_1 [m/s].
    pub driver: f64,
    /// Driven flank velocity v_2 [m/s].
    pub driven: f64,
}

impl SurfaceVelocities {
    /// Sliding velocity v_s = |v_1 − v_2| [m/s].
    pub fn sliding(&self) -> f64 {
        (self.driver - self.driven).abs()
    }

    /// Entraining velocity v_c = ½|v_1 + v_2| [m/s] (MODEL.md eq. (16)).
    pub fn entraining(&self) -> f64 {
        0.5 * (self.driver + self.driven).abs()
    }
}

/// Rotational speeds of the meshing members at one operating point, each in the frame where the mesh's axes are
/// fixed [rad/s]: the ground for stages I and II, the carrier for the planetary stage (MODEL.md §12 item 4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrainSpeeds {
    /// I1 [rad/s].
    pub i1: f64,
    /// I2 = II1 (one shaft) [rad/s].
    pub i2: f64,
    /// II2 = sun (one shaft), absolute [rad/s].
    pub ii2: f64,
    /// Carrier, absolute [rad/s].
    pub carrier: f64,
    /// Sun relative to the carrier, ω_s − ω_c [rad/s].
    pub sun_relative: f64,
    /// Planet spin relative to the carrier [rad/s] (magnitude; opposite to the sun).
    pub planet_relative: f64,
    /// Ring relative to the carrier [rad/s] (magnitude; the ring is fixed, so this equals ω_c).
    pub ring_relative: f64,
}

impl TrainSpeeds {
    /// Speeds of every member for an input speed ω_I1 [rad/s] with the ring fixed and the carrier as output;
    /// `teeth` are z of I1, I2, II1, II2, sun, planet, ring (the order of `TrainGeometry::teeth`).
    pub fn from_input(omega_i1: f64, teeth: [u32; 7]) -> Self {
        let [z_i1, z_i2, z_ii1, z_ii2, z_s, z_p, z_r] = teeth.map(f64::from);
        let i2 = omega_i1 * z_i1 / z_i2;
        let ii2 = i2 * z_ii1 / z_ii2;
        let carrier = ii2 * z_s / (z_s + z_r);
        let sun_relative = ii2 - carrier;
        let planet_relative = sun_relative * z_s / z_p;
        let ring_relative = planet_relative * z_p / z_r;
        TrainSpeeds {
            i1: omega_i1,
            i2,
            ii2,
            carrier,
            sun_relative,
            planet_relative,
            ring_relative,
        }
    }
}

/// Combined elastic compliance of the two bodies, (1 − χ₁²)/E₁ + (1 − χ₂²)/E₂ [1/Pa].
pub fn contact_compliance(modulus_1: f64, poisson_1: f64, modulus_2: f64, poisson_2: f64) -> f64 {
    (1.0 - poisson_1 * poisson_1) / modulus_1 + (1.0 - poisson_2 * poisson_2) / modulus_2
}

/// Effective radius of curvature of the contact [m]: R₁R₂/(R₁+R₂) for two convex flanks (external mesh) and
/// R_pR_r/(R_r − R_p) for a convex planet flank on the concave ring flank (internal mesh, `internal = true`,
/// R₂ the ring's radius).
pub fn effective_radius(radius_1: f64, radius_2: f64, internal: bool) -> f64 {
    if internal {
        radius_1 * radius_2 / (radius_2 - radius_1)
    } else {
        radius_1 * radius_2 / (radius_1 + radius_2)
    }
}

/// Hertz half-width of the contact band, eq. (20) [m]:
/// B = ψ √(f_e · R_eff · [(1 − χ₁²)/E₁ + (1 − χ₂²)/E₂]), with ψ = 1.128 = 2/√π.
/// `load_per_width` f_e = f_n/b [N/m], `effective_radius` R_eff [m], `compliance` [1/Pa].
pub fn hertz_half_width(
    psi: f64,
    load_per_width: f64,
    effective_radius: f64,
    compliance: f64,
) -> f64 {
    psi * (load_per_width.max(0.0) * effective_radius * compliance).sqrt()
}

/// Thermal properties of one flank surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceHeat {
    /// Thermal conductivity y [J/(m s °C)].
    pub conductivity: f64,
    /// Density ρ [kg/m³].
    pub density: f64,
    /// Specific heat σ [J/(kg °C)].
    pub specific_heat: f64,
}

impl SurfaceHeat {
    /// y ρ σ [J²/(m⁴ s °C²)], the square of the thermal effusivity.
    pub fn effusivity_squared(&self) -> f64 {
        self.conductivity * self.density * self.specific_heat
    }
}

/// Blok flash temperature, eq. (15) [°C]:
/// T_F = ϖ μ f_e |v₁ − v₂| / ((√(y₁ρ₁σ₁ v₁) + √(y₂ρ₂σ₂ v₂)) √B).
///
/// `coefficient` ϖ [-] (0.83), `mu` [-], `load_per_width` f_e [N/m], `velocities` [m/s], `heat` of driver and
/// driven, `half_width` B [m]. Zero when there is no sliding, no load or no friction.
pub fn flash_temperature(
    coefficient: f64,
    mu: f64,
    load_per_width: f64,
    velocities: SurfaceVelocities,
    heat: [SurfaceHeat; 2],
    half_width: f64,
) -> f64 {
    let heat_flux = coefficient * mu * load_per_width.max(0.0) * velocities.sliding();
    if heat_flux.is_nan() || heat_flux <= 0.0 {
        return 0.0;
    }
    let conduction = (heat[0].effusivity_squared() * velocities.driver.abs()).sqrt()
        + (heat[1].effusivity_squared() * velocities.driven.abs()).sqrt();
    let denominator = conduction * half_width.max(0.0).sqrt();
    if denominator.is_nan() || denominator <= 0.0 {
        return 0.0;
    }
    heat_flux / denominator
}

/// Contact temperature T_C = T_F + T_B [°C] (MODEL.md §4.4).
pub fn contact_temperature(flash: f64, bulk: f64) -> f64 {
    flash + bulk
}

/// Friction direction λ of eq. (39): +1 in approach (contact before the pitch point), −1 in recess, 0 exactly at
/// the pitch point. `position` and `pitch` are the driver's radius of curvature ρ₁ of the contact and of the pitch
/// point [m].
pub fn friction_direction(position: f64, pitch: f64) -> f64 {
    if position < pitch {
        1.0
    } else if position > pitch {
        -1.0
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pitch_point_sliding_is_zero() {
        let v = SurfaceVelocities {
            driver: 1.5,
            driven: 1.5,
        };
        assert_eq!(v.sliding(), 0.0);
        assert_eq!(v.entraining(), 1.5);
    }
}
