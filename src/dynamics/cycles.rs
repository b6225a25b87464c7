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
    // sin θ = θ (1 − θ²/3! + θ⁴/5! − …), cos θ = 1 − θ²/2! + θ⁴/4! − …  (Horner, alternating factorials).
    let s = theta
        * (1.0
            - t2 / 6.0
                * (1.0
                    - t2 / 20.0
                        * (1.0
                            - t2 / 42.0
                                * (1.0
                                    - t2 / 72.0
                                        * (1.0
                                            - t2 / 110.0
                                                * (1.0 - t2 / 156.0 * (1.0 - t2 / 210.0)))))));
    let c = 1.0
        - t2 / 2.0
            * (1.0
                - t2 / 12.0
                    * (1.0
                        - t2 / 30.0
                            * (1.0
                                - t2 / 56.0
                                    * (1.0
                                        - t2 / 90.0
                                            * (1.0
                                                - t2 / 132.0
                                                    * (1.0 - t2 / 182.0 * (1.0 - t2 / 240.0)))))));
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

    #[test]
    fn matches_the_library_functions() {
        let mut worst: f64 = 0.0;
        for k in 0..200_001 {
            let x = -3.0 + k as f64 * 3.7e-5 * 1.000_37;
            let (s, c) = sin_cos_cycles(x);
            let (s0, c0) = (TAU * x).sin_cos();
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
