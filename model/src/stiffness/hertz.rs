//! Hertzian contact stiffness of a tooth pair (MODEL.md §4.2 eq. (5)).

use super::Elastic;

/// k_h = π E b / (4 (1 − χ²)) [N/m], independent of the contact position.
///
/// This is also the form used by ROSS `GearElementTVMS.kh` (same modulus on both gears), so the `paper` and the
/// `sainsot` foundation conventions share it; for b = 20 mm, E = 206 GPa, χ = 0.3 it gives 3.5559e9 N/m
/// (MODEL.md §10).
pub fn hertz_stiffness(elastic: &Elastic, face_width: f64) -> f64 {
    std::f64::consts::PI * elastic.modulus * face_width
        / (4.0 * (1.0 - elastic.poisson * elastic.poisson))
}
