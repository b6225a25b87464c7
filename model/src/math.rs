//! The transcendental functions of the model, from one implementation on every platform.
//!
//! `f64::sin` and its kin call the platform's C math library (glibc on Linux, the C runtime on Windows), and those
//! differ in the last bit for some arguments. The chaotic regimes of the train amplify such a bit until two
//! platforms' trajectories part, so the model calls these wrappers over the pure-Rust `libm` crate instead, and the
//! linux64 and win64 FMU binaries give bit-identical outputs. `sqrt` is correctly rounded by IEEE 754 on every
//! platform and stays `f64::sqrt`; `powi` is the same repeated multiplication everywhere.

#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// `(sin x, cos x)`, as `f64::sin_cos`.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

#[inline]
pub fn tan(x: f64) -> f64 {
    libm::tan(x)
}

#[inline]
pub fn asin(x: f64) -> f64 {
    libm::asin(x)
}

#[inline]
pub fn acos(x: f64) -> f64 {
    libm::acos(x)
}

/// The angle of the point `(x, y)`, as `y.atan2(x)`.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// `√(x² + y²)` without overflow, as `x.hypot(y)`.
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}

#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}

/// The natural logarithm, as `f64::ln`.
#[inline]
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

#[inline]
pub fn log10(x: f64) -> f64 {
    libm::log10(x)
}

/// `x` to the real power `y`, as `x.powf(y)`.
#[inline]
pub fn powf(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The wrappers agree with the platform library to a few ulps (they differ only in the last bits).
    #[test]
    fn agree_with_std_to_a_few_ulps() {
        let close =
            |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * b.abs().max(f64::MIN_POSITIVE);
        for i in 1..200 {
            let x = i as f64 * 0.0137;
            assert!(close(sin(x), x.sin()), "sin {x}");
            assert!(close(cos(x), x.cos()), "cos {x}");
            assert!(close(tan(x), x.tan()), "tan {x}");
            assert_eq!(sin_cos(x), (sin(x), cos(x)), "sin_cos {x}");
            assert!(close(exp(x), x.exp()), "exp {x}");
            assert!(close(ln(x), x.ln()), "ln {x}");
            assert!(close(log10(x), x.log10()), "log10 {x}");
            assert!(close(powf(x, 0.2), x.powf(0.2)), "powf {x}");
            assert!(close(hypot(x, 1.5), x.hypot(1.5)), "hypot {x}");
            assert!(close(atan2(-x, 0.7), (-x).atan2(0.7)), "atan2 {x}");
            let y = x / 2.74;
            assert!(close(asin(y), y.asin()), "asin {y}");
            assert!(close(acos(y), y.acos()), "acos {y}");
        }
    }
}
