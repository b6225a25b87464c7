//! The `mean_mesh` fidelity of the coupled modes (MODEL.md §14.9): the ports model with every mesh at the cycle
//! means of its tabulated terms and no transmission error.
//!
//! What stays: the 26 states of [`super::PortsModel`] (relative mesh coordinates, rigid rotation, both port shafts
//! and flanges), the inertias, the mesh damping, the backlash dead zone, the shaft dynamics and the friction of
//! every mesh and the carrier. What goes: the mesh-stiffness ripple, the jumps of the friction products along the
//! path of contact, the transmission error, and with them the mesh-frequency excitation and the mesh-phase kinks
//! the integrator would stop at.
//!
//! The friction enters the equations through products λ μ L of the tracked pair (the q groups of MODEL.md §4.10
//! and the I1 arm of eq. (24)), so the means are taken of those products, not of μ, λ and the arms one by one:
//! with a constant mesh force the mean friction torque on every body, and so the mean loss, is that of the mesh
//! model. What the product of the force ripple and the friction ripple adds in the mesh model is gone.
//!
//! The state is the same vector in every fidelity. [`map_state`] moves the transmission error between the
//! relative coordinates and the body motion (u = x / p − e / p in the mesh model, x / p here), so that every body
//! angle and speed is continuous across a switch; the mesh forces then jump by the ripple.

use nalgebra::SVector;

use super::coupling::{Forcing, FrictionProducts};
use super::lookup::COLUMNS;
use super::lookup::Limit;
use super::model::{FourPlanetModel, Inputs, MeshProperties, MeshTerms};
use super::ports::PortsModel;
use crate::params::{Coupling, Fidelity, Ports};
use crate::solver::Method;

/// Samples per table row of the midpoint rule over the cycle (the columns are linear between rows, with jumps at
/// rows: the rule's error is below 1 / (4 rows) of a jump).
const SAMPLES_PER_ROW: usize = 4;

/// The cycle means of the phase-dependent terms of the four meshes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeanMesh {
    /// Mean stiffness k_j [N/m] of I, II, s–p, r–p (the first harmonic averages to zero).
    pub k: [f64; 4],
    /// Mean friction products (forward rotation).
    pub friction: FrictionProducts,
    /// Mean λ_I μ_I L_I1 / r_bI1 [-].
    pub arm_i1: f64,
    /// The reported μ, λ, T_F, T_C of every mesh: their cycle means (λ's mean is the share of the cycle before
    /// the pitch point minus the share after it).
    pub(crate) properties: [MeshProperties; 4],
}

impl MeanMesh {
    /// The means over the whole span of every mesh's table (one cycle, or the 29 cycles of one I1 revolution
    /// with a cracked stage I).
    pub fn of(train: &FourPlanetModel) -> Self {
        let c = train.constants();
        let tables = train.tables();
        let mut mean = [[0.0; COLUMNS]; 4];
        let mut reported = [[0.0; 4]; 4];
        for j in 0..4 {
            let table = &tables.meshes[j];
            let span = table.cycles as f64;
            let n = table.cycles * table.points_per_cycle * SAMPLES_PER_ROW;
            for i in 0..n {
                let phase = span * (i as f64 + 0.5) / n as f64;
                for (m, v) in mean[j].iter_mut().zip(train.table_columns(j, phase)) {
                    *m += v / n as f64;
                }
                for (m, v) in reported[j].iter_mut().zip(train.property_columns(j, phase)) {
                    *m += v / n as f64;
                }
            }
        }
        MeanMesh {
            k: std::array::from_fn(|j| c.k_avg[j] + mean[j][0]),
            // The column layout of `GearTrainModel::mesh_terms`.
            friction: FrictionProducts {
                q1: mean[0][1],
                q2: mean[0][2],
                q3: mean[1][1],
                q4: mean[1][2],
                q6: mean[1][3],
                q5: mean[2][1],
                q7: mean[2][2],
                tan_sp: mean[2][3],
                q8: mean[3][1],
                tan_rp: mean[3][2],
            },
            arm_i1: mean[0][3],
            properties: reported.map(|[mu, lambda, t_flash, t_contact]| MeshProperties {
                mu,
                lambda,
                t_flash,
                t_contact,
            }),
        }
    }

    /// The mesh terms of the right-hand side: the means, no transmission error, the forcing of the torques of
    /// `inputs` on `train`.
    pub(crate) fn terms(&self, train: &FourPlanetModel, inputs: &Inputs) -> MeshTerms {
        let c = train.constants();
        MeshTerms {
            k: self.k,
            friction: self.friction,
            forcing: Forcing {
                input: c.input_per_torque * inputs.input_torque,
                output: c.output_per_torque * inputs.output_torque,
                te: [0.0; 4],
            },
            arm_i1: self.arm_i1,
            te_sin: [0.0; 4],
            te_cos: [0.0; 4],
        }
    }
}

/// The integrator of the dynamics behind `ports`: ROS34PW2 in `mean_mesh` and `rigid_mesh` (without the mesh
/// excitation the steps are long, and the planet modes at about 61 ω_e of `mean_mesh`, the input flange mode at
/// 12 ω_e of `torque_torque` would hold an explicit method to its stability limit), else `configured`
/// (`solver.method`).
pub fn integrator_method(ports: &Ports, configured: Method) -> Method {
    match (ports.coupling, ports.fidelity) {
        (
            Coupling::SpeedTorque | Coupling::TorqueTorque,
            Fidelity::MeanMesh | Fidelity::RigidMesh,
        ) => Method::Rosenbrock,
        _ => configured,
    }
}

/// The state `y` at time `tau` of `model` (its fidelity the one the state belongs to) mapped to fidelity `to`.
/// * mesh ↔ mean_mesh: u and u' gain (mesh → mean) or lose (mean → mesh) the transmission error e_j / p and its
///   rate at the state's phase and speed, so that the body angles and speeds (eqs (31)–(34)) do not change.
/// * from rigid_mesh: u takes the quasi-static deflection under the shaft torques ([`PortsModel::resolved`]) and
///   u' = 0, then as from mean_mesh: every body angle and speed and the mesh forces are continuous.
/// * to rigid_mesh: u' = 0 (the mesh vibration's velocity is dropped; the rigid rotation Ω_I, the shafts and the
///   flanges are kept, so the body speeds other than I1's lose their vibratory part).
///
/// Every other entry is kept.
pub fn map_state(
    model: &PortsModel,
    tau: f64,
    y: &SVector<f64, 26>,
    to: Fidelity,
) -> SVector<f64, 26> {
    let from = model.ports().fidelity;
    if from == to {
        return *y;
    }
    let train = model.train();
    // The state without the transmission error in its relative coordinates (the mean-mesh convention).
    let mean = match from {
        Fidelity::Mesh => shift_te(train, y, 1.0),
        Fidelity::MeanMesh => *y,
        Fidelity::RigidMesh => model.resolved(y, model.inputs_at(tau).input_speed),
    };
    match to {
        Fidelity::Mesh => shift_te(train, &mean, -1.0),
        Fidelity::MeanMesh => mean,
        Fidelity::RigidMesh => {
            let mut out = mean;
            out.fixed_rows_mut::<{ FourPlanetModel::COORDS }>(FourPlanetModel::COORDS)
                .fill(0.0);
            out
        }
    }
}

/// `y` with `sign` × the transmission error e_j / p and its rate added to u and u' at the state's phase and speed.
fn shift_te(train: &FourPlanetModel, y: &SVector<f64, 26>, sign: f64) -> SVector<f64, 26> {
    let m = FourPlanetModel::COORDS;
    let (phase, omega) = (y[FourPlanetModel::PHASE], y[FourPlanetModel::PHASE + 1]);
    let at = Inputs {
        omega,
        input_torque: 0.0,
        output_torque: 0.0,
    };
    let t = train.mesh_terms(phase, &at, Limit::Plain);
    let c = train.constants();
    let mut out = *y;
    for i in 0..m {
        let j = FourPlanetModel::mesh_of(i);
        out[i] += sign * c.te[j] * t.te_sin[j];
        out[m + i] += sign * c.te[j] * c.ratio[j] * omega * t.te_cos[j];
    }
    out
}
