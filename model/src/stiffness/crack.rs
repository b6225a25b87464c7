//! Geometry of the cracked tooth (MODEL.md §4.3): a straight crack of length q at angle ν to the tooth centre
//! line, starting at the root end of the profile. The compliances themselves are computed by
//! [`super::tooth::tooth_compliance`] with the cracked sections of eqs (9)–(12).

use crate::geometry::{GearGeometry, half_thickness_ratio};
use crate::params::{Crack, ParamError};

/// The two cases of the paper's eqs (9)–(12).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CrackCase {
    /// h_c ≥ h_r and α₁ > α_c: the sections between the load point and K are intact (eqs (9), (10)).
    One,
    /// h_c < h_r, or α₁ ≤ α_c: every section from the load point to the root is cracked (eqs (11), (12)).
    Two,
}

/// Derived geometry of one cracked tooth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CrackedTooth {
    /// The crack (length q [m], angle ν [rad]).
    pub crack: Crack,
    /// Distance of the crack tip from the tooth centre line h_c = r_b sin α₂ − q sin ν [m] (≥ 0).
    pub h_c: f64,
    /// Half chordal tooth thickness at the tip h_r [m].
    pub h_r: f64,
    /// Transition angle α_c [rad] with r_b h̄(−α_c) = h_c, when h_c ≥ h_r (else `None`).
    pub alpha_c: Option<f64>,
}

impl CrackedTooth {
    /// Checks h_c ≥ 0 and solves for α_c.
    pub fn new(gear: &GearGeometry, crack: Crack) -> Result<Self, ParamError> {
        let h_c = gear.crack_tip_distance(crack)?;
        let h_r = gear.tip_half_thickness;
        let alpha_c = (h_c >= h_r).then(|| solve_alpha_c(gear, h_c));
        Ok(Self {
            crack,
            h_c,
            h_r,
            alpha_c,
        })
    }

    /// Which of the paper's cases applies at load angle α₁.
    pub fn case_at(&self, alpha_1: f64) -> CrackCase {
        match self.alpha_c {
            Some(alpha_c) if alpha_1 > alpha_c => CrackCase::One,
            _ => CrackCase::Two,
        }
    }

    /// Tian angle from which the sections are cracked: −α_c in case 1, −α₁ (the load point) in case 2.
    pub fn cracked_from(&self, alpha_1: f64) -> f64 {
        match (self.case_at(alpha_1), self.alpha_c) {
            (CrackCase::One, Some(alpha_c)) => -alpha_c,
            _ => -alpha_1,
        }
    }
}

/// Root of r_b h̄(−α) = h_c on (0, α₁,max] by bisection; h̄(−α) decreases strictly with α > 0.
fn solve_alpha_c(gear: &GearGeometry, h_c: f64) -> f64 {
    let f = |a: f64| gear.base_radius * half_thickness_ratio(-a, gear.alpha_2) - h_c;
    let (mut lo, mut hi) = (0.0, gear.alpha_1_max);
    if f(hi) >= 0.0 {
        return hi;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo < 1e-15 {
            break;
        }
    }
    0.5 * (lo + hi)
}
