//! A driven machine with the torque law of a fan or a vehicle, T(ω) = T0 + c ω², on an inertia J, connected to the
//! driving flange by a compliant coupling (a stiff torsional spring k with a damper d).
//!
//! The flange is speed-driven (the co-simulation input ω_f), and the output is the coupling torque, so the FMU
//! needs a state for the flange angle φ_f (integrated from ω_f) and for the load inertia (θ, ω):
//!
//! ```text
//! φ_f'  = ω_f                                        ω_f held over the step
//! θ'    = ω
//! τ_c   = k (φ_f − θ) + d (ω_f − ω)                  coupling torque, the output at the flange
//! J ω'  = τ_c − T_L(ω)
//! T_L(ω) = T0 tanh(ω/ω_s) + c ω |ω|                  T0 + c ω² for ω ≫ ω_s, odd in ω (it always opposes motion)
//! ```
//!
//! τ_c depends directly on the input ω_f through the damper, so the model description lists `flange.w` in the
//! `dependencies` of `flange.tau`. In steady state (ω = ω_f = const) the damper carries nothing and
//! τ_c = T_L(ω_f) = T0 + c ω_f² (for ω_f ≫ ω_s): the power τ_c ω_f flows into the load at its flange.
//! tanh smooths the breakaway torque T0 through ω = 0 over ±ω_s, so the right-hand side stays Lipschitz.

use crate::integrator::rk4;
use crate::ramp::InputSignal;
use crate::{finite, non_negative, positive};
use serde::{Deserialize, Serialize};

/// The load's parameters (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LoadParams {
    /// J, load inertia [kg m²], > 0.
    pub inertia: f64,
    /// T0, speed-independent torque [N m], ≥ 0.
    pub torque_constant_part: f64,
    /// c, quadratic coefficient [N m s²/rad²], ≥ 0.
    pub quadratic_coefficient: f64,
    /// ω_s, speed over which T0 is smoothed through zero [rad/s], > 0.
    pub smoothing_speed: f64,
    /// k, coupling stiffness [N m/rad], > 0.
    pub coupling_stiffness: f64,
    /// d, coupling damping [N m s/rad], ≥ 0.
    pub coupling_damping: f64,
    /// The largest internal integration step [s], > 0.
    pub max_step: f64,
}

impl LoadParams {
    /// Check every constraint; the message names the parameter (by its FMU variable name), value and range.
    pub fn validate(&self) -> Result<(), String> {
        positive("load.J", self.inertia, "kg.m2")?;
        non_negative("load.T0", self.torque_constant_part, "N.m")?;
        non_negative("load.c", self.quadratic_coefficient, "N.m.s2/rad2")?;
        positive("load.smoothing_speed", self.smoothing_speed, "rad/s")?;
        positive("coupling.stiffness", self.coupling_stiffness, "N.m/rad")?;
        non_negative("coupling.damping", self.coupling_damping, "N.m.s/rad")?;
        positive("solver.max_step", self.max_step, "s")
    }

    /// T_L(ω) [N m].
    pub fn load_torque(&self, speed: f64) -> f64 {
        self.torque_constant_part * (speed / self.smoothing_speed).tanh()
            + self.quadratic_coefficient * speed * speed.abs()
    }
}

/// The evolving state: time [s], flange angle φ_f [rad], load angle θ [rad], load speed ω [rad/s].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LoadState {
    pub time: f64,
    pub flange_angle: f64,
    pub angle: f64,
    pub speed: f64,
}

/// One load: parameters, state, and the flange speed over the current step (held, or ramped by its derivatives).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Load {
    params: LoadParams,
    state: LoadState,
    flange_speed: InputSignal,
}

impl Load {
    /// A load at `time` [s] turning at `initial_speed` [rad/s], with an untwisted coupling (both angles 0).
    pub fn new(
        params: LoadParams,
        time: f64,
        initial_speed: f64,
        flange_speed: f64,
    ) -> Result<Self, String> {
        params.validate()?;
        finite("load.w_start", initial_speed, "rad/s")?;
        finite("flange.w", flange_speed, "rad/s")?;
        Ok(Load {
            params,
            state: LoadState {
                time,
                flange_angle: 0.0,
                angle: 0.0,
                speed: initial_speed,
            },
            flange_speed: InputSignal::held(flange_speed),
        })
    }

    pub fn params(&self) -> &LoadParams {
        &self.params
    }

    pub fn state(&self) -> &LoadState {
        &self.state
    }

    /// Replace the (tunable) parameters; a rejected set changes nothing.
    pub fn set_params(&mut self, params: LoadParams) -> Result<(), String> {
        params.validate()?;
        self.params = params;
        Ok(())
    }

    /// Hold the flange speed [rad/s] from now on; a non-finite value is rejected and changes nothing.
    pub fn set_flange_speed(&mut self, flange_speed: f64) -> Result<(), String> {
        self.set_flange_speed_signal(InputSignal::held(flange_speed))
    }

    /// Let the flange speed [rad/s] follow `signal` from now on; a non-finite coefficient is rejected and changes
    /// nothing.
    pub fn set_flange_speed_signal(&mut self, signal: InputSignal) -> Result<(), String> {
        signal.check("flange.w", "rad/s")?;
        self.flange_speed = signal;
        Ok(())
    }

    /// dτ_c/dt [N m/s] at the current state with the flange speed following `flange`: k (ω_f − ω) + d (ω̇_f − ω̇),
    /// ω̇ = (τ_c − T_L(ω)) / J.
    pub fn flange_torque_rate(&self, flange: &InputSignal) -> f64 {
        let (p, s) = (&self.params, &self.state);
        let w_f = flange.at(s.time);
        let acceleration = (self.flange_torque(w_f) - p.load_torque(s.speed)) / p.inertia;
        p.coupling_stiffness * (w_f - s.speed)
            + p.coupling_damping * (flange.slope(s.time) - acceleration)
    }

    /// τ_c [N m] for a flange angle and speed and the load's angle and speed.
    fn coupling_torque(&self, flange_angle: f64, flange_speed: f64, angle: f64, speed: f64) -> f64 {
        let p = &self.params;
        p.coupling_stiffness * (flange_angle - angle) + p.coupling_damping * (flange_speed - speed)
    }

    /// Integrate to `t` [s] with the flange speed held or ramped. A non-finite result leaves the state unchanged.
    pub fn advance_to(&mut self, t: f64) -> Result<(), String> {
        let p = self.params;
        let start = self.state;
        let mut y = [start.flange_angle, start.angle, start.speed];
        rk4(
            |t, y| {
                let w_f = self.flange_speed.at(t);
                let torque = self.coupling_torque(y[0], w_f, y[1], y[2]);
                [w_f, y[2], (torque - p.load_torque(y[2])) / p.inertia]
            },
            start.time,
            &mut y,
            t - start.time,
            p.max_step,
        );
        if !y.iter().all(|x| x.is_finite()) {
            return Err(format!(
                "the load state became non-finite between t = {} s and {t} s (solver.max_step = {} s)",
                start.time, p.max_step
            ));
        }
        self.state = LoadState {
            time: t,
            flange_angle: y[0],
            angle: y[1],
            speed: y[2],
        };
        Ok(())
    }

    /// τ_c [N m] at the current state with flange speed `flange_speed` (the input as set now, which acts at once
    /// through the damper).
    pub fn flange_torque(&self, flange_speed: f64) -> f64 {
        let s = &self.state;
        self.coupling_torque(s.flange_angle, flange_speed, s.angle, s.speed)
    }

    /// T_L at the current speed [N m].
    pub fn load_torque(&self) -> f64 {
        self.params.load_torque(self.state.speed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> LoadParams {
        LoadParams {
            inertia: 0.1,
            torque_constant_part: 2.0,
            quadratic_coefficient: 0.01,
            smoothing_speed: 0.01,
            coupling_stiffness: 1e4,
            coupling_damping: 20.0,
            max_step: 1e-5,
        }
    }

    #[test]
    fn steady_state_torque_is_t0_plus_c_omega_squared() {
        // ω_f = 50 rad/s held: τ_c → T0 + c ω² = 2 + 0.01 · 2500 = 27 N m. The coupling mode (ω_n = 316 rad/s,
        // ζ = 0.32) and the speed lag (time constant J/(2 c ω + d) ≈ 5 ms) have died out by t = 1 s.
        let mut load = Load::new(params(), 0.0, 0.0, 50.0).unwrap();
        load.advance_to(1.0).unwrap();
        assert!(
            (load.flange_torque(50.0) - 27.0).abs() < 1e-6,
            "{:?}",
            load.state()
        );
        assert!((load.state().speed - 50.0).abs() < 1e-6);
        assert!((load.load_torque() - 27.0).abs() < 1e-6);
    }

    #[test]
    fn load_torque_opposes_motion() {
        let p = params();
        assert_eq!(p.load_torque(0.0), 0.0);
        assert_eq!(p.load_torque(-50.0), -p.load_torque(50.0));
        assert!((p.load_torque(50.0) - 27.0).abs() < 1e-12);
    }

    #[test]
    fn the_damper_acts_at_once() {
        let load = Load::new(params(), 0.0, 0.0, 0.0).unwrap();
        assert_eq!(load.flange_torque(0.0), 0.0);
        assert_eq!(load.flange_torque(1.5), 30.0);
    }

    #[test]
    fn bad_parameters_are_named() {
        let mut p = params();
        p.coupling_stiffness = -1.0;
        assert_eq!(
            Load::new(p, 0.0, 0.0, 0.0).unwrap_err(),
            "coupling.stiffness = -1 N.m/rad is outside the allowed range (0, inf) N.m/rad"
        );
    }
}
