//! A speed-controlled electric drive seen from its shaft: a rotor of inertia J driven by the air-gap torque of a PI
//! speed controller with a torque limit and back-calculation anti-windup, following a set-point ramp (run-up,
//! steady, coast-down). The current is a proxy, i = τ_airgap / k_t (a field-oriented drive's torque-producing
//! current); the electrical dynamics are taken as much faster than the speed loop.
//!
//! ```text
//! ω_ref(t) = W · up(t) · down(t)                 up: 0 → 1 over the run-up, down: 1 → 0 over the coast-down
//! e        = ω_ref − ω
//! τ_cmd    = K_p e + x_I
//! τ_airgap = clamp(τ_cmd, −τ_max, τ_max)
//! J ω'     = τ_airgap − τ_load                   τ_load: the torque the driven machine takes at the shaft
//! φ'       = ω
//! x_I'     = K_i e + (τ_airgap − τ_cmd) / T_t    anti-windup: the integrator tracks the limit with time T_t
//! ```
//!
//! The load torque is held over each step (the co-simulation input). The right-hand side is continuous (the clamp
//! and the ramp have kinks only), so the fixed-step RK4 of [`crate::integrator`] converges at its order.

use crate::integrator::rk4;
use crate::ramp::InputSignal;
use crate::{finite, non_negative, positive};
use serde::{Deserialize, Serialize};

/// The speed set-point: W · up(t) · down(t), with linear ramps. A zero duration is a step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SpeedRamp {
    /// W, the steady set-point [rad/s].
    pub speed: f64,
    /// Start of the run-up [s].
    pub run_up_start: f64,
    /// Duration of the run-up from 0 to W [s], ≥ 0.
    pub run_up_duration: f64,
    /// Start of the coast-down [s].
    pub coast_down_start: f64,
    /// Duration of the coast-down from W to 0 [s], ≥ 0.
    pub coast_down_duration: f64,
}

/// A linear ramp from 0 (before `start`) to 1 (after `start + duration`); a zero duration switches at `start`.
fn ramp(t: f64, start: f64, duration: f64) -> f64 {
    if t < start {
        0.0
    } else if duration > 0.0 {
        ((t - start) / duration).min(1.0)
    } else {
        1.0
    }
}

impl SpeedRamp {
    /// ω_ref(t) [rad/s].
    pub fn at(&self, t: f64) -> f64 {
        let up = ramp(t, self.run_up_start, self.run_up_duration);
        let down = 1.0 - ramp(t, self.coast_down_start, self.coast_down_duration);
        self.speed * up * down
    }
}

/// The motor's parameters (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MotorParams {
    /// J, rotor inertia [kg m²], > 0.
    pub rotor_inertia: f64,
    /// k_t, torque constant [N m/A], > 0.
    pub torque_constant: f64,
    /// K_p, proportional gain [N m s/rad], ≥ 0.
    pub kp: f64,
    /// K_i, integral gain [N m/rad], ≥ 0.
    pub ki: f64,
    /// τ_max, air-gap torque limit [N m], > 0.
    pub torque_limit: f64,
    /// T_t, anti-windup tracking time [s], > 0.
    pub tracking_time: f64,
    pub setpoint: SpeedRamp,
    /// The largest internal integration step [s], > 0.
    pub max_step: f64,
}

impl MotorParams {
    /// Check every constraint; the message names the parameter (by its FMU variable name), value and range.
    pub fn validate(&self) -> Result<(), String> {
        positive("rotor.J", self.rotor_inertia, "kg.m2")?;
        positive("torque_constant", self.torque_constant, "N.m/A")?;
        non_negative("controller.kp", self.kp, "N.m.s/rad")?;
        non_negative("controller.ki", self.ki, "N.m/rad")?;
        positive("controller.torque_limit", self.torque_limit, "N.m")?;
        positive("controller.tracking_time", self.tracking_time, "s")?;
        finite("setpoint.speed", self.setpoint.speed, "rad/s")?;
        finite("setpoint.run_up_start", self.setpoint.run_up_start, "s")?;
        non_negative(
            "setpoint.run_up_duration",
            self.setpoint.run_up_duration,
            "s",
        )?;
        finite(
            "setpoint.coast_down_start",
            self.setpoint.coast_down_start,
            "s",
        )?;
        non_negative(
            "setpoint.coast_down_duration",
            self.setpoint.coast_down_duration,
            "s",
        )?;
        positive("solver.max_step", self.max_step, "s")
    }
}

/// The evolving state: time [s], shaft angle φ [rad], speed ω [rad/s], integrator x_I [N m].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MotorState {
    pub time: f64,
    pub angle: f64,
    pub speed: f64,
    pub integral: f64,
}

/// One motor: parameters, state, and the load torque over the current step (held, or ramped by its derivatives).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Motor {
    params: MotorParams,
    state: MotorState,
    load_torque: InputSignal,
}

impl Motor {
    /// A motor at `time` [s], turning at `initial_speed` [rad/s] with angle 0 and an empty integrator.
    pub fn new(
        params: MotorParams,
        time: f64,
        initial_speed: f64,
        load_torque: f64,
    ) -> Result<Self, String> {
        params.validate()?;
        finite("shaft.w_start", initial_speed, "rad/s")?;
        finite("shaft.tau", load_torque, "N.m")?;
        Ok(Motor {
            params,
            state: MotorState {
                time,
                angle: 0.0,
                speed: initial_speed,
                integral: 0.0,
            },
            load_torque: InputSignal::held(load_torque),
        })
    }

    pub fn params(&self) -> &MotorParams {
        &self.params
    }

    pub fn state(&self) -> &MotorState {
        &self.state
    }

    /// Replace the (tunable) parameters; a rejected set changes nothing.
    pub fn set_params(&mut self, params: MotorParams) -> Result<(), String> {
        params.validate()?;
        self.params = params;
        Ok(())
    }

    /// Hold `load_torque` [N m] from now on; a non-finite value is rejected and changes nothing.
    pub fn set_load_torque(&mut self, load_torque: f64) -> Result<(), String> {
        self.set_load_torque_signal(InputSignal::held(load_torque))
    }

    /// Let the load torque [N m] follow `signal` from now on; a non-finite coefficient is rejected and changes
    /// nothing.
    pub fn set_load_torque_signal(&mut self, signal: InputSignal) -> Result<(), String> {
        signal.check("shaft.tau", "N.m")?;
        self.load_torque = signal;
        Ok(())
    }

    /// dω/dt at the current state [rad/s²]: (τ_airgap − τ_load) / J.
    pub fn acceleration(&self) -> f64 {
        let s = &self.state;
        (self.airgap_torque() - self.load_torque.at(s.time)) / self.params.rotor_inertia
    }

    /// (τ_cmd, τ_airgap) [N m] at time `t`, speed `speed` and integrator `integral`.
    fn torques(&self, t: f64, speed: f64, integral: f64) -> (f64, f64) {
        let p = &self.params;
        let commanded = p.kp * (p.setpoint.at(t) - speed) + integral;
        (commanded, commanded.clamp(-p.torque_limit, p.torque_limit))
    }

    /// Integrate to `t` [s] with the load torque held or ramped. A non-finite result leaves the state unchanged and says so.
    pub fn advance_to(&mut self, t: f64) -> Result<(), String> {
        let p = self.params;
        let start = self.state;
        let mut y = [start.angle, start.speed, start.integral];
        rk4(
            |t, y| {
                let (commanded, airgap) = self.torques(t, y[1], y[2]);
                let error = p.setpoint.at(t) - y[1];
                [
                    y[1],
                    (airgap - self.load_torque.at(t)) / p.rotor_inertia,
                    p.ki * error + (airgap - commanded) / p.tracking_time,
                ]
            },
            start.time,
            &mut y,
            t - start.time,
            p.max_step,
        );
        if !y.iter().all(|x| x.is_finite()) {
            return Err(format!(
                "the motor state became non-finite between t = {} s and {t} s (solver.max_step = {} s)",
                start.time, p.max_step
            ));
        }
        self.state = MotorState {
            time: t,
            angle: y[0],
            speed: y[1],
            integral: y[2],
        };
        Ok(())
    }

    /// ω_ref at the current time [rad/s].
    pub fn speed_reference(&self) -> f64 {
        self.params.setpoint.at(self.state.time)
    }

    /// τ_airgap at the current time [N m].
    pub fn airgap_torque(&self) -> f64 {
        let s = &self.state;
        self.torques(s.time, s.speed, s.integral).1
    }

    /// The current proxy τ_airgap / k_t [A].
    pub fn current(&self) -> f64 {
        self.airgap_torque() / self.params.torque_constant
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> MotorParams {
        MotorParams {
            rotor_inertia: 0.01,
            torque_constant: 2.0,
            kp: 0.2,
            ki: 1.0,
            torque_limit: 100.0,
            tracking_time: 0.2,
            setpoint: SpeedRamp {
                speed: 10.0,
                run_up_start: 0.0,
                run_up_duration: 0.0,
                coast_down_start: 1e6,
                coast_down_duration: 0.0,
            },
            max_step: 1e-4,
        }
    }

    #[test]
    fn ramp_works() {
        let r = SpeedRamp {
            speed: 100.0,
            run_up_start: 1.0,
            run_up_duration: 2.0,
            coast_down_start: 5.0,
            coast_down_duration: 1.0,
        };
        assert_eq!(r.at(0.5), 0.0);
        assert_eq!(r.at(2.0), 50.0);
        assert_eq!(r.at(4.0), 100.0);
        assert_eq!(r.at(5.5), 50.0);
        assert_eq!(r.at(7.0), 0.0);
    }

    #[test]
    fn pi_step_response_matches_the_closed_form() {
        // J = 0.01, K_p = 0.2, K_i = 1: J s² + K_p s + K_i = 0.01 (s + 10)², a double pole at −10. For a set-point
        // step W from rest: ω(t)/W = 1 − e^{−10t} + 10 t e^{−10t} (partial fractions of (20 s + 100)/(s (s+10)²)).
        // Hand values: t = 0.05 → 1 − 0.5 e^{−0.5} = 0.696734670; t = 0.2 → 1 + e^{−2} = 1.135335283.
        let mut m = Motor::new(params(), 0.0, 0.0, 0.0).unwrap();
        m.advance_to(0.05).unwrap();
        assert!(
            (m.state().speed / 10.0 - 0.696734670).abs() < 1e-8,
            "{:?}",
            m.state()
        );
        m.advance_to(0.2).unwrap();
        assert!(
            (m.state().speed / 10.0 - 1.135335283).abs() < 1e-8,
            "{:?}",
            m.state()
        );
        assert_eq!(m.current(), m.airgap_torque() / 2.0);
    }

    #[test]
    fn torque_limit_gives_a_constant_acceleration() {
        // Saturated from the start: J ω' = τ_max − τ_load, so ω(t) = (τ_max − τ_load) t / J while the error stays
        // large: (2 − 0.5) · 0.1 / 0.01 = 15 rad/s at t = 0.1 s (set-point 1000 rad/s, never reached).
        let mut p = params();
        p.torque_limit = 2.0;
        p.setpoint.speed = 1000.0;
        let mut m = Motor::new(p, 0.0, 0.0, 0.5).unwrap();
        m.advance_to(0.1).unwrap();
        assert!((m.state().speed - 15.0).abs() < 1e-9, "{:?}", m.state());
        assert_eq!(m.airgap_torque(), 2.0);
        // Anti-windup: with K_i T_t = K_p (here 1 · 0.2 = 0.2) the error terms cancel in
        // x_I' = K_i e + (τ_max − K_p e − x_I)/T_t, so x_I' = (τ_max − x_I)/T_t and
        // x_I(0.1) = 2 (1 − e^{−0.5}) = 0.786938681 N m, where a plain integrator would hold K_i ∫e ≈ 99 N m.
        assert!(
            (m.state().integral - 0.786938681).abs() < 1e-8,
            "{:?}",
            m.state()
        );
    }

    #[test]
    fn bad_parameters_are_named() {
        let mut p = params();
        p.rotor_inertia = 0.0;
        assert_eq!(
            Motor::new(p, 0.0, 0.0, 0.0).unwrap_err(),
            "rotor.J = 0 kg.m2 is outside the allowed range (0, inf) kg.m2"
        );
        let mut m = Motor::new(params(), 0.0, 0.0, 0.0).unwrap();
        assert!(
            m.set_load_torque(f64::NAN)
                .unwrap_err()
                .contains("shaft.tau = NaN")
        );
    }
}
