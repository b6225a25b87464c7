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
    let ([s], [c]) = sin_cos_cycles_lanes([x]);
    (s, c)
}

/// [`sin_cos_cycles`] of `L` phases at once: every step runs over the lanes innermost, so that the compiler packs
/// them into vector registers and the lanes' Horner chains overlap; each lane does exactly the scalar operations.
#[inline(always)]
pub fn sin_cos_cycles_lanes<const L: usize>(x: [f64; L]) -> ([f64; L], [f64; L]) {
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
    let quarters = x.map(|x| floor(4.0 * x + 0.5));
    let mut theta = [0.0; L];
    let mut t2 = [0.0; L];
    for l in 0..L {
        theta[l] = TAU * (x[l] - 0.25 * quarters[l]);
        t2[l] = theta[l] * theta[l];
    }
    let mut sp = [S[7]; L];
    let mut c = [C[8]; L];
    for k in (0..8).rev() {
        for l in 0..L {
            if k < 7 {
                sp[l] = sp[l] * t2[l] + S[k];
            }
            c[l] = c[l] * t2[l] + C[k];
        }
    }
    let mut sin = [0.0; L];
    let mut cos = [0.0; L];
    for l in 0..L {
        let s = theta[l] * sp[l];
        (sin[l], cos[l]) = match (quarters[l] as i64).rem_euclid(4) {
            0 => (s, c[l]),
            1 => (c[l], -s),
            2 => (-s, -c[l]),
            _ => (-c[l], s),
        };
    }
    (sin, cos)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Side by side, every lane gives the bits of the phase taken alone.
    #[test]
    fn lanes_give_the_bits_of_single_phases() {
        for k in 0..10_000 {
            let x = -2.0 + k as f64 * 4.1e-4;
            let phases = [x, 1.7 * x, 0.61 * x + 0.25, 0.61 * x + 0.25];
            let (sin, cos) = sin_cos_cycles_lanes(phases);
            for l in 0..4 {
                let ([s], [c]) = sin_cos_cycles_lanes([phases[l]]);
                assert_eq!(
                    (sin[l].to_bits(), cos[l].to_bits()),
                    (s.to_bits(), c.to_bits())
                );
            }
        }
    }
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
