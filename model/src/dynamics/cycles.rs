//! Fast floor and sin/cos of phases given in cycles, for the hot right-hand side.
//!
//! The x86-64 baseline has no rounding instruction, so `f64::floor` is a library call; and the library sin/cos
//! dominated the right-hand side. Phases here are reduced exactly (subtracting an integer is exact in binary
//! floating point for |x| < 2^52), so the polynomial only sees angles in [−π/4, π/4].

use std::f64::consts::TAU;

/// ⌊x⌋ for |x| < 2^62 (a truncating conversion and one correction).
#[inline(always)]
pub fn floor(x: f64) -> f64 {
    let t = x as i64 as f64;
    if t > x { t - 1.0 } else { t }
}

/// x − ⌊x⌋ ∈ [0, 1).
#[inline(always)]
pub fn fract(x: f64) -> f64 {
    x - floor(x)
}

/// (sin 2πx, cos 2πx) for a phase x in cycles. Absolute error below 1e-15 (Taylor polynomials to θ¹⁵ / θ¹⁶ on
/// |θ| ≤ π/4 after reduction to the nearest quarter cycle).
#[inline(always)]
pub fn sin_cos_cycles(x: f64) -> (f64, f64) {
    let quarters = floor(4.0 * x + 0.5);
    let theta = TAU * (x - 0.25 * quarters);
    let t2 = theta * theta;
    // Taylor coefficients (−1)^k / (2k+1)! and (−1)^k / (2k)!, Horner in θ² (multiplications only).
    const S: [f64; 8] = [
        1.0,
        -1.0 / 6.0,
        1.0 / 120.0,
        -1.0 / 5040.0,
        1.0 / 362880.0,
        -1.0 / 39916800.0,
        1.0 / 6227020800.0,
        -1.0 / 1307674368000.0,
    ];
    const C: [f64; 9] = [
        1.0,
        -1.0 / 2.0,
        1.0 / 24.0,
        -1.0 / 720.0,
        1.0 / 40320.0,
        -1.0 / 3628800.0,
        1.0 / 479001600.0,
        -1.0 / 87178291200.0,
        1.0 / 20922789888000.0,
    ];
    let mut sp = S[7];
    for k in (0..7).rev() {
        sp = sp * t2 + S[k];
    }
    let mut c = C[8];
    for k in (0..8).rev() {
        c = c * t2 + C[k];
    }
    let s = theta * sp;
    match (quarters as i64).rem_euclid(4) {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math;

    #[test]
    fn matches_the_library_functions() {
        let mut worst: f64 = 0.0;
        for k in 0..200_001 {
            let x = -3.0 + k as f64 * 3.7e-5 * 1.000_37;
            let (s, c) = sin_cos_cycles(x);
            let (s0, c0) = math::sin_cos(TAU * x);
            worst = worst.max((s - s0).abs()).max((c - c0).abs());
            assert_eq!(floor(x), x.floor());
        }
        // The library result carries the rounding of 2πx (up to ~3e-15 for |x| ≤ 4).
        assert!(worst < 5e-15, "worst error {worst:e}");
        for x in [0.0, -0.0, 1.0, -1.0, 1e6 + 0.25, 2.5e9 + 0.5] {
            assert_eq!(floor(x), x.floor(), "{x}");
        }
    }
}
