//! Physical units beside the dimensionless ones on the figures: Ω_I as the stage-I mesh frequency [Hz] and the
//! motor speed [rpm], u as a deflection [µm], τ as time [s] (MODEL.md §4.10: τ = ω_e t, u = x / p).

use geartrain::analysis::gear_point::GearPoint;
use std::f64::consts::TAU;

/// The scales of one parameter set: ω_e [rad/s], the length scale p [m] and the pinion's tooth count z_I1.
#[derive(Debug, Clone, Copy)]
pub struct Scales {
    pub omega_e: f64,
    pub length_scale: f64,
    pub teeth_i1: u32,
}

impl Scales {
    /// The scales of `point`'s model with a pinion of `teeth_i1` teeth.
    pub fn of(point: &GearPoint, teeth_i1: u32) -> Self {
        let c = point.model().constants();
        Self {
            omega_e: c.omega_e,
            length_scale: c.length_scale,
            teeth_i1,
        }
    }

    /// Stage-I mesh frequency f_I [Hz] at Ω_I = `omega`.
    pub fn mesh_hz(&self, omega: f64) -> f64 {
        omega * self.omega_e / TAU
    }

    /// Motor (pinion shaft) speed [rpm] at Ω_I = `omega`.
    pub fn motor_rpm(&self, omega: f64) -> f64 {
        60.0 * self.mesh_hz(omega) / self.teeth_i1 as f64
    }

    /// "Omega_I = 1.08 (f_I = 642.3 Hz, motor 1329 rpm)".
    pub fn omega_text(&self, omega: f64) -> String {
        format!(
            "Omega_I = {omega} (f_I = {:.1} Hz, motor {:.0} rpm)",
            self.mesh_hz(omega),
            self.motor_rpm(omega)
        )
    }

    /// Axis label of Ω_I with its physical scale.
    pub fn omega_axis(&self) -> String {
        format!(
            "Omega_I  (Omega_I = 1: f_I = {:.1} Hz, motor {:.0} rpm)",
            self.mesh_hz(1.0),
            self.motor_rpm(1.0)
        )
    }

    /// Axis label of a dimensionless deflection `name` with its physical scale.
    pub fn deflection_axis(&self, name: &str) -> String {
        format!("{name}  (1 = {} µm)", self.length_scale * 1e6)
    }

    /// Axis label of a frequency in units of ω_e with its physical scale.
    pub fn frequency_axis(&self) -> String {
        format!("frequency / omega_e  (1 = {:.1} Hz)", self.omega_e / TAU)
    }

    /// Axis label of τ with the time scale.
    pub fn time_axis(&self) -> String {
        format!("tau  (1 = {:.3} ms)", 1e3 / self.omega_e)
    }
}
