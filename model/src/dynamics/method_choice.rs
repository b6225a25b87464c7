//! The automatic integration method of a running simulation ([`crate::solver::Method::Auto`] in a
//! [`super::Simulation`]): chosen again at every `advance_*` call from the current stage-I mesh speed |Ω_I|, with a
//! hysteresis band so that a speed hovering near the switch does not alternate the method at every call
//! (MODEL.md §11).
//!
//! Below the band the steps of Dormand–Prince sit at its explicit stability limit (the planet modes near 61 ω_e)
//! and about one step in six is rejected there; the classical Runge–Kutta method, at four evaluations per step
//! instead of six and a longer limit, integrates the same interval with fewer evaluations. Above it the steps are
//! accuracy-bound and Dormand–Prince's fifth order wins.

use crate::solver::Method;

/// Below this |Ω_I| the automatic choice moves to [`Method::Rk43`].
pub const RK43_BELOW: f64 = 0.04;
/// Above this |Ω_I| the automatic choice moves back to [`Method::DormandPrince`]; between the two it keeps the
/// method it runs.
pub const DOPRI5_ABOVE: f64 = 0.05;

/// The method to continue with, running `current` at mesh speed `omega`.
pub fn auto_method(current: Method, omega: f64) -> Method {
    let speed = omega.abs();
    if speed < RK43_BELOW {
        Method::Rk43
    } else if speed > DOPRI5_ABOVE || current != Method::Rk43 {
        Method::DormandPrince
    } else {
        Method::Rk43
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_band_keeps_the_running_method() {
        let inside = 0.5 * (RK43_BELOW + DOPRI5_ABOVE);
        assert_eq!(auto_method(Method::Rk43, inside), Method::Rk43);
        assert_eq!(
            auto_method(Method::DormandPrince, inside),
            Method::DormandPrince
        );
    }

    #[test]
    fn outside_the_band_the_speed_decides() {
        for current in [Method::Rk43, Method::DormandPrince, Method::Dop853] {
            assert_eq!(auto_method(current, 0.5 * RK43_BELOW), Method::Rk43);
            assert_eq!(auto_method(current, -0.5 * RK43_BELOW), Method::Rk43);
            assert_eq!(
                auto_method(current, 2.0 * DOPRI5_ABOVE),
                Method::DormandPrince
            );
            assert_eq!(auto_method(current, 0.62), Method::DormandPrince);
        }
    }

    #[test]
    fn standstill_and_nan_choose_a_method() {
        assert_eq!(auto_method(Method::DormandPrince, 0.0), Method::Rk43);
        // a NaN speed is no evidence of either regime: the running method stays unless it is another scheme
        assert_eq!(auto_method(Method::Rk43, f64::NAN), Method::Rk43);
    }
}
