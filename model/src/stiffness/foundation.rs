//! Fillet-foundation (gear body) compliance after Sainsot, Velex & Duverger 2004 (MODEL.md §4.2 eq. (6)),
//! with the two lever-arm conventions of §10.

use super::Elastic;
use crate::geometry::GearGeometry;
use crate::math;
use crate::params::FoundationConvention;

/// Sainsot's polynomial coefficients L*, M*, P*, Q* [-] for h_f = r_f / r_int and θ_f.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SainsotCoefficients {
    /// L*.
    pub l: f64,
    /// M*.
    pub m: f64,
    /// P*.
    pub p: f64,
    /// Q*.
    pub q: f64,
}

/// Rows A_i, B_i, C_i, D_i, E_i, F_i for L*, M*, P*, Q* (MODEL.md §4.2 table).
const ROWS: [[f64; 6]; 4] = [
    [-5.574e-5, -1.9986e-3, -2.3015e-4, 4.7702e-3, 0.0271, 6.8045],
    [60.111e-5, 28.100e-3, -83.431e-4, -9.9256e-3, 0.1624, 0.9086],
    [-50.952e-5, 185.50e-3, 0.0538e-4, 53.300e-3, 0.2895, 0.9236],
    [
        -6.2042e-5, 9.0889e-3, -4.0964e-4, 7.8297e-3, -0.1472, 0.6904,
    ],
];

/// Range of P* over which Sainsot's fit was derived (outside it the formula is extrapolated, A16).
pub const SAINSOT_P_RANGE: (f64, f64) = (2.56, 13.47);

impl SainsotCoefficients {
    /// X* = A/θ_f² + B h_f² + C h_f/θ_f + D/θ_f + E h_f + F.
    pub fn new(h_f: f64, theta_f: f64) -> Self {
        let x = |r: &[f64; 6]| {
            r[0] / (theta_f * theta_f)
                + r[1] * h_f * h_f
                + r[2] * h_f / theta_f
                + r[3] / theta_f
                + r[4] * h_f
                + r[5]
        };
        Self {
            l: x(&ROWS[0]),
            m: x(&ROWS[1]),
            p: x(&ROWS[2]),
            q: x(&ROWS[3]),
        }
    }

    /// Coefficients of an external gear for a convention: h_f = r_f / r_int and θ_f = α₃ for `paper`
    /// (MODEL.md §4.2), θ_f = the fillet junction angle at the root circle for `sainsot` (§10).
    pub fn for_gear(gear: &GearGeometry, convention: FoundationConvention) -> Self {
        Self::new(
            gear.root_radius / gear.bore_radius,
            root_angle(gear, convention),
        )
    }
}

impl SainsotCoefficients {
    /// Whether P* lies inside the range of Sainsot's fit (I2 of Table 1 does not: P* ≈ 14.3, A16).
    pub fn in_fitted_range(&self) -> bool {
        (SAINSOT_P_RANGE.0..=SAINSOT_P_RANGE.1).contains(&self.p)
    }
}

/// Half angle θ_f of the tooth at the root circle used by the foundation formula [rad]: the involute-based α₃
/// (`paper`), or the angle where the rack-generated fillet meets the root circle (`sainsot`, Sainsot's own
/// definition of θ_f and S_F = 2 r_f θ_f on the real tooth).
pub fn root_angle(gear: &GearGeometry, convention: FoundationConvention) -> f64 {
    match convention {
        FoundationConvention::Paper => gear.alpha_3,
        FoundationConvention::Sainsot => gear.fillet_root_angle,
    }
}

/// Lever arm u_F and root thickness S_F [m] of the load at Tian angle `alpha_1` for the chosen convention.
pub fn lever_arm(
    gear: &GearGeometry,
    alpha_1: f64,
    convention: FoundationConvention,
) -> (f64, f64) {
    let (s1, c1) = math::sin_cos(alpha_1);
    let k = alpha_1 + gear.alpha_2;
    let x_k = gear.base_radius * (k * s1 + c1);
    match convention {
        // The paper: at the base circle when the tooth has a root segment, else at the root circle.
        FoundationConvention::Paper if gear.has_root_segment => (
            x_k - gear.x_base,
            2.0 * gear.base_radius * math::sin(gear.alpha_2),
        ),
        FoundationConvention::Paper => (
            x_k - gear.x_root,
            2.0 * gear.root_radius * math::sin(gear.alpha_3),
        ),
        // Sainsot: from the root circle to where the load line crosses the tooth centre line; S_F the root arc.
        FoundationConvention::Sainsot => {
            let h_k = gear.base_radius * (k * c1 - s1);
            (
                x_k - h_k * math::tan(alpha_1) - gear.root_radius,
                2.0 * gear.root_radius * gear.fillet_root_angle,
            )
        }
    }
}

/// 1/k_f = cos²α₁ /(E b) {L* (u_F/S_F)² + M* u_F/S_F + P* (1 + Q* tan²α₁)} [m/N] (eq. (6)).
pub fn foundation_compliance(
    gear: &GearGeometry,
    coefficients: &SainsotCoefficients,
    alpha_1: f64,
    elastic: &Elastic,
    convention: FoundationConvention,
) -> f64 {
    let (u, s) = lever_arm(gear, alpha_1, convention);
    let ratio = u / s;
    let c = coefficients;
    let t = math::tan(alpha_1);
    math::cos(alpha_1).powi(2) / (elastic.modulus * gear.face_width)
        * (c.l * ratio * ratio + c.m * ratio + c.p * (1.0 + c.q * t * t))
}
