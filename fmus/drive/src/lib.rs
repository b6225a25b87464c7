//! The drive around the gearbox, as plain physics (no FMI types): a speed-controlled electric motor
//! ([`motor::Motor`]) and a load with T = T0 + c ω² behind a compliant coupling ([`load::Load`]), each integrated by
//! its own fixed-step Runge–Kutta ([`integrator::rk4`]). The FMU crates `fmus/motor` and `fmus/load` wrap them.
//!
//! Sign convention of every flange: the speed ω [rad/s] and the angle φ [rad] are positive in the same direction of
//! rotation for all components of a drive train; a torque τ [N.m] at a flange is positive when the power τ·ω flows
//! from the motor side into the load side across that flange.

pub mod integrator;
pub mod load;
pub mod motor;
pub mod ramp;

/// A value outside its range: the message names the parameter, the value and the allowed range.
pub fn out_of_range(name: &str, value: f64, unit: &str, range: &str) -> String {
    format!("{name} = {value} {unit} is outside the allowed range {range} {unit}")
}

/// `Ok` when `value` is finite and > 0.
pub fn positive(name: &str, value: f64, unit: &str) -> Result<(), String> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(out_of_range(name, value, unit, "(0, inf)"))
    }
}

/// `Ok` when `value` is finite and ≥ 0.
pub fn non_negative(name: &str, value: f64, unit: &str) -> Result<(), String> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(out_of_range(name, value, unit, "[0, inf)"))
    }
}

/// `Ok` when `value` is finite.
pub fn finite(name: &str, value: f64, unit: &str) -> Result<(), String> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(out_of_range(name, value, unit, "(-inf, inf)"))
    }
}
