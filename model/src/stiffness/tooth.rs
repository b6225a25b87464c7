//! Bending, shear and axial-compression compliances of one external tooth by the potential-energy method
//! (MODEL.md §4.2 eqs (2)–(4), Tian's parametrisation), with the straight root segment of §3 when r_f < r_b,
//! and the cracked sections of §4.3 eqs (9)–(12) when the tooth carries a crack.

use super::Elastic;
use super::crack::CrackedTooth;
use super::quadrature::Quadrature;
use crate::geometry::GearGeometry;
use crate::math;

/// Compliances of one tooth along the line of action [m/N].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ToothCompliance {
    /// Bending 1/k_b [m/N].
    pub bending: f64,
    /// Shear 1/k_s [m/N].
    pub shear: f64,
    /// Axial compression 1/k_a [m/N].
    pub axial: f64,
}

impl ToothCompliance {
    /// 1/k_b + 1/k_s + 1/k_a [m/N].
    pub fn total(&self) -> f64 {
        self.bending + self.shear + self.axial
    }
}

/// Beam compliances of an external tooth loaded at Tian load angle `alpha_1` [rad] (α₁ = ρ/r_b − α₂).
///
/// A section of the involute part at Tian angle α has the dimensionless thickness t = 2 h̄(α) when intact and
/// t = h_c/r_b + h̄(α) when it lies below the crack tip (MODEL.md §4.3); the root segment has the thickness
/// 2 h_b or h_b + h_c. With t the integrands are 12 Φ² w /(E b t³), 2.4 (1+χ) cos²α₁ w /(E b t) and
/// sin²α₁ w /(E b t), w = (α₂ − α) cos α, which reduce to eqs (2)–(4) for t = 2 h̄ and to (9)–(12) otherwise.
pub fn tooth_compliance(
    gear: &GearGeometry,
    alpha_1: f64,
    elastic: &Elastic,
    crack: Option<&CrackedTooth>,
    quadrature: &Quadrature,
) -> ToothCompliance {
    let r_b = gear.base_radius;
    let alpha_2 = gear.alpha_2;
    let eb = elastic.modulus * gear.face_width;
    let shear_factor = 2.4 * (1.0 + elastic.poisson);
    let (s1, c1) = math::sin_cos(alpha_1);
    let h_c_ratio = crack.map(|c| c.h_c / r_b);
    let integrand = |alpha: f64, cracked: bool| -> [f64; 3] {
        let (s, c) = math::sin_cos(alpha);
        let h_bar = s + (alpha_2 - alpha) * c;
        let phi = 1.0 + c1 * ((alpha_2 - alpha) * s - c);
        let t = match (cracked, h_c_ratio) {
            (true, Some(h)) => h + h_bar,
            _ => 2.0 * h_bar,
        };
        let w = (alpha_2 - alpha) * c;
        [
            12.0 * phi * phi * w / (eb * t * t * t),
            shear_factor * c1 * c1 * w / (eb * t),
            s1 * s1 * w / (eb * t),
        ]
    };
    // Tian angle from which the sections are cracked (the whole beam in case 2).
    let crack_start = crack.map(|c| c.cracked_from(alpha_1));
    let [mut bending, mut shear, mut axial] = match crack_start {
        None => quadrature.integrate(-alpha_1, gear.alpha_up, |a| integrand(a, false)),
        Some(start) => {
            let start = start.clamp(-alpha_1, gear.alpha_up);
            let intact = quadrature.integrate(-alpha_1, start, |a| integrand(a, false));
            let cracked = quadrature.integrate(start, gear.alpha_up, |a| integrand(a, true));
            [
                intact[0] + cracked[0],
                intact[1] + cracked[1],
                intact[2] + cracked[2],
            ]
        }
    };
    if gear.has_root_segment {
        // Straight parallel segment between x_f and x_b: closed forms of the same beam integrals.
        let h_b = gear.base_half_thickness;
        let thickness = match crack {
            Some(c) => h_b + c.h_c,
            None => 2.0 * h_b,
        };
        let k = alpha_1 + alpha_2;
        let x_k = r_b * (k * s1 + c1);
        let h_k = r_b * (k * c1 - s1);
        let a_f = c1 * (x_k - gear.x_root) - h_k * s1;
        let a_b = c1 * (x_k - gear.x_base) - h_k * s1;
        let length = gear.x_base - gear.x_root;
        bending += 4.0 * (a_f.powi(3) - a_b.powi(3)) / (eb * thickness.powi(3) * c1);
        shear += shear_factor * c1 * c1 * length / (eb * thickness);
        axial += s1 * s1 * length / (eb * thickness);
    }
    ToothCompliance {
        bending,
        shear,
        axial,
    }
}
