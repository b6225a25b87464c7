//! The static solution of the relative coordinates (MODEL.md §12, §5 step 4): constant u with u̇ = ü = 0 at the
//! mean stiffnesses, without friction, transmission error or damping, all planets equal.
//!
//! With the paper's T_out = 265 N m the physical train has no equilibrium (it decelerates uniformly), but the
//! relative coordinates have a unique constant solution, whose mesh forces are 2.8–3.5 % above the T_in-based
//! loads (MODEL.md §12). It is the integrations' initial state.

use nalgebra::{Matrix4, SVector, Vector4};

use super::coupling::{Forcing, FrictionProducts, accelerations};
use super::error::DynamicsError;
use super::model::GearTrainModel;

/// Static mesh forces and the state that carries them.
#[derive(Clone, Debug, PartialEq)]
pub struct StaticSolution<const S: usize> {
    /// Mesh forces F_I, F_II, F_sp (each planet), F_rp (each planet) [N].
    pub forces: [f64; 4],
    /// Relative displacements u_j = ±β_j + F_j / (k_mean,j p) of the four meshes [-].
    pub displacements: [f64; 4],
    /// The full state (velocities 0, φ_I = 0).
    pub state: SVector<f64, S>,
}

impl<const S: usize> GearTrainModel<S> {
    /// Solves eqs (44)–(47) for constant u at the mean stiffnesses and the current torques.
    pub fn static_solution(&self) -> Result<StaticSolution<S>, DynamicsError> {
        let c = self.constants();
        let n = Self::PLANETS;
        let m = Self::COORDS;
        let inputs = self.inputs();
        let forcing = Forcing {
            input: c.input_per_torque * inputs.input_torque,
            output: c.output_per_torque * inputs.output_torque,
            te: [0.0; 4],
        };
        let fr = FrictionProducts::default();
        // ü of the coordinates I, II, sp1, rp1 for force groups G = (G_I, G_II, G_sp, G_rp) on all planets.
        let reduced = |g4: [f64; 4], forcing: &Forcing| -> Vector4<f64> {
            let mut g = [0.0; S];
            g[0] = g4[0];
            g[1] = g4[1];
            for k in 0..n {
                g[2 + k] = g4[2];
                g[2 + n + k] = g4[3];
            }
            let mut acc = [0.0; S];
            accelerations(
                &c.inv,
                &fr,
                forcing,
                c.consistent_carrier,
                &g[..m],
                &mut acc[..m],
            );
            Vector4::new(acc[0], acc[1], acc[2], acc[2 + n])
        };
        let b = reduced([0.0; 4], &forcing);
        let zero = Forcing::default();
        let mut a = Matrix4::zeros();
        for col in 0..4 {
            let mut e = [0.0; 4];
            e[col] = 1.0;
            a.set_column(col, &reduced(e, &zero));
        }
        let g = a.lu().solve(&(-b)).ok_or(DynamicsError::NoStaticSolution {
            reason: "singular coupling matrix",
        })?;
        let p = c.length_scale;
        let we2 = c.omega_e * c.omega_e;
        let forces = [g[0], g[1], g[2], g[3]].map(|gj| p * we2 * gj);
        let displacements: [f64; 4] = std::array::from_fn(|j| {
            let elastic = forces[j] / (c.k_mean[j] * p);
            c.beta[j].copysign(forces[j]) + elastic
        });
        let mut state = SVector::<f64, S>::zeros();
        for i in 0..m {
            state[i] = displacements[Self::mesh_of(i)];
        }
        Ok(StaticSolution {
            forces,
            displacements,
            state,
        })
    }
}
