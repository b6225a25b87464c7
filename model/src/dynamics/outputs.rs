//! Outputs of the model at one state, dimensionless and in SI units (MODEL.md §9).

use nalgebra::SVector;
use serde::Serialize;

use super::model::{GearTrainModel, Inputs, dead_zone};

/// Contact state of a mesh from the backlash dead zone, eq. (37).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Contact {
    /// u > β: the drive flanks are in contact.
    Drive,
    /// |u| ≤ β: the teeth are separated.
    Separated,
    /// u < −β: back-side contact.
    Back,
}

/// One mesh (one coordinate: I, II, each s–p_n, each r–p_n).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct MeshOutput {
    /// u_j [-], u̇_j [-], ü_j [-].
    pub u: f64,
    pub u_dot: f64,
    pub u_ddot: f64,
    /// x_j = p u_j [m].
    pub x: f64,
    /// ẋ_j = p ω_e u̇_j [m/s].
    pub x_dot: f64,
    /// ẍ_j = p ω_e² ü_j [m/s²].
    pub x_ddot: f64,
    /// Dynamic mesh force F_j = c_j ẋ_j + k_sum,j f(x_j) [N].
    pub force: f64,
    /// Friction force λ_j μ_j F_j [N] (with `friction_arm = load_shared` λ = +1 and the sign sits in the arms).
    pub friction_force: f64,
    /// k_sum,j as used by the equations (first harmonic or table) [N/m].
    pub k_sum: f64,
    /// Friction coefficient μ_j [-] and direction λ_j [-] of the tables.
    pub mu: f64,
    pub lambda: f64,
    /// Flash temperature T_F,j [°C] and contact temperature T_C,j [°C] of the tables.
    pub t_flash: f64,
    pub t_contact: f64,
    /// Contact state.
    pub contact: Contact,
}

/// Angular accelerations of the bodies from eqs (24)–(29) [rad/s²]. With T_out ≠ T_in i_tot they contain the
/// uniform deceleration of the whole train (MODEL.md §12).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BodyAccelerations {
    /// θ̈_I1.
    pub i1: f64,
    /// θ̈_I2 = θ̈_II1.
    pub i2: f64,
    /// θ̈_II2 = θ̈_s.
    pub sun: f64,
    /// θ̈_c.
    pub carrier: f64,
    /// θ̈_pn (absolute, positive opposite to the sun).
    pub planets: Vec<f64>,
}

/// Everything observable at one state.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Outputs {
    /// Dimensionless time τ [-] and time t = τ / ω_e [s].
    pub tau: f64,
    pub time: f64,
    /// Stage-I mesh phase φ_I [cycles].
    pub phase: f64,
    /// Ω_I [-] and ω_e [rad/s].
    pub omega: f64,
    pub omega_e: f64,
    /// One entry per coordinate: I, II, s–p_1..N, r–p_1..N.
    pub meshes: Vec<MeshOutput>,
    /// Body angular accelerations.
    pub angular_acceleration: BodyAccelerations,
}

impl<const S: usize> GearTrainModel<S> {
    /// The outputs at time `tau` and state `y`.
    pub fn outputs(&self, tau: f64, y: &SVector<f64, S>) -> Outputs {
        self.outputs_with(tau, y, self.inputs())
    }

    /// The outputs at explicit inputs (Ω and the torques on I1 and the carrier; the ports model passes its
    /// integrated speed and its shaft torques, MODEL.md §14.2).
    pub fn outputs_with(&self, tau: f64, y: &SVector<f64, S>, inputs: &Inputs) -> Outputs {
        let c = self.constants();
        let m = Self::COORDS;
        let n = Self::PLANETS;
        let p = c.length_scale;
        let we = c.omega_e;
        let phi = y[Self::PHASE];
        let k = self.stiffness_at(phi);
        let (g, acc) = self.groups_and_accelerations_with(y, inputs);
        let tables = self.tables();
        let phases = self.mesh_phases(phi);
        let samples: [crate::tables::MeshSample; 4] =
            std::array::from_fn(|j| tables.meshes[j].sample(phases[j]));
        let meshes: Vec<MeshOutput> = (0..m)
            .map(|i| {
                let j = Self::mesh_of(i);
                let s = &samples[j];
                let force = p * we * we * g[i];
                let u = y[i];
                let beta = c.beta[j];
                MeshOutput {
                    u,
                    u_dot: y[m + i],
                    u_ddot: acc[i],
                    x: p * u,
                    x_dot: p * we * y[m + i],
                    x_ddot: p * we * we * acc[i],
                    force,
                    friction_force: s.lambda * s.mu * force,
                    k_sum: k[j],
                    mu: s.mu,
                    lambda: s.lambda,
                    t_flash: s.t_flash,
                    t_contact: s.t_contact,
                    contact: match dead_zone(u, beta) {
                        f if f > 0.0 => Contact::Drive,
                        f if f < 0.0 => Contact::Back,
                        _ => Contact::Separated,
                    },
                }
            })
            .collect();
        // Eqs (24)–(29) with F_f L = λ μ F L from the tables.
        let d = &tables.derived;
        let (r, jn) = (&d.base_radius, &d.inertia);
        let lm = |j: usize| samples[j].lambda * samples[j].mu;
        let (f_i, f_ii) = (meshes[0].force, meshes[1].force);
        let i1 = (inputs.input_torque - r.i1 * f_i + samples[0].arm_driver * lm(0) * f_i) / jn.i1;
        let i2 = (r.i2 * f_i - samples[0].arm_driven * lm(0) * f_i - r.ii1 * f_ii
            + samples[1].arm_driver * lm(1) * f_ii)
            / jn.i2_ii1;
        let mut sun_torque = r.ii2 * f_ii - samples[1].arm_driven * lm(1) * f_ii;
        let mut carrier_torque = -inputs.output_torque;
        let mut planets = Vec::with_capacity(n);
        for kp in 0..n {
            let (f_sp, f_rp) = (meshes[2 + kp].force, meshes[2 + n + kp].force);
            sun_torque -= r.sun * f_sp - samples[2].arm_driver * lm(2) * f_sp;
            planets.push(
                (r.planet * f_sp - samples[2].arm_driven * lm(2) * f_sp - r.planet * f_rp
                    + samples[3].arm_driver * lm(3) * f_rp)
                    / jn.planet,
            );
            carrier_torque += r.carrier * (f_sp + f_rp);
            if c.consistent_carrier {
                carrier_torque -= r.carrier * c.tan_alpha * (lm(2) * f_sp + lm(3) * f_rp);
            }
        }
        Outputs {
            tau,
            time: tau / we,
            phase: phi,
            omega: inputs.omega,
            omega_e: we,
            meshes,
            angular_acceleration: BodyAccelerations {
                i1,
                i2,
                sun: sun_torque / jn.ii2_sun,
                carrier: carrier_torque / jn.carrier,
                planets,
            },
        }
    }
}
