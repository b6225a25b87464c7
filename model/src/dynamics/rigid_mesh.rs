//! The `rigid_mesh` fidelity of the coupled modes (MODEL.md §14.9): every mesh at the cycle means of `mean_mesh`
//! and held at its quasi-static deflection, so that the train turns as one rigid chain at the kinematic ratios
//! between its two port shafts.
//!
//! The relative coordinates leave the dynamics: at every evaluation the mesh deflections are those under which no
//! relative coordinate accelerates at rest (ü = 0 at u̇ = 0, eqs (44)–(47) with the mean terms and the shaft torques
//! of the state), and the rigid rotation (eq. (24)), the shafts and the flanges move under the mesh forces of that
//! deflection. The train's inertia, the shafts, the mean friction of every mesh and of the carrier stay; the mesh
//! modes, the mesh damping's work and the backlash's motion go. The state keeps the 26 entries of
//! [`super::PortsModel`]; its u and u̇ are not integrated (their rates are zero) and stand for the quasi-static
//! deflection taken on at the last switch.
//!
//! The quasi-static deflection is statically indeterminate in the planets' shares (the four planets' forces enter
//! the equations through their sum and through each planet's own torque balance), so every planet takes the same
//! share, as the mean-mesh model's identical planets do at rest.

use nalgebra::{Matrix4, SVector, Vector4};

use super::coupling::accelerations;
use super::model::{FourPlanetModel, MeshTerms, ModelConstants, dead_zone};

const M: usize = FourPlanetModel::COORDS;
const N: usize = FourPlanetModel::PLANETS;

/// The force groups G(j) [kg] of every coordinate with u̇ = 0 in the quasi-static deflection of the mesh terms
/// `t` (its forcing holds the shaft torques): ü = 0 for the coordinates of stage I, stage II and the first planet's
/// two meshes, every planet's the same. `None` if the torque balance of the train is singular.
pub(crate) fn quasi_static_groups(c: &ModelConstants, t: &MeshTerms) -> Option<[f64; M]> {
    // The accelerations are affine in the groups: ü = P g + b, g of the four symmetric group patterns.
    let pattern = |k: usize| -> [f64; M] {
        std::array::from_fn(|i| {
            if FourPlanetModel::mesh_of(i) == k {
                1.0
            } else {
                0.0
            }
        })
    };
    let acc = |g: &[f64; M], with_forcing: bool| -> Vector4<f64> {
        let mut out = [0.0; M];
        let forcing = if with_forcing {
            t.forcing
        } else {
            Default::default()
        };
        accelerations(
            &c.inv,
            &t.friction,
            &forcing,
            c.consistent_carrier,
            g,
            &mut out,
        );
        Vector4::new(out[0], out[1], out[2], out[2 + N])
    };
    let b = acc(&[0.0; M], true);
    let mut p = Matrix4::zeros();
    for k in 0..4 {
        p.set_column(k, &acc(&pattern(k), false));
    }
    let g = p.lu().solve(&(-b))?;
    Some(std::array::from_fn(|i| g[FourPlanetModel::mesh_of(i)]))
}

/// The relative displacement u [-] whose elastic force group is `group` [kg] at stiffness `k` [N/m] and half
/// backlash `beta` [-]: the inverse of G = k f(u) / ω_e² (f the dead zone), on the side the force pushes; zero
/// force is the middle of the gap.
pub(crate) fn deflection(group: f64, k: f64, beta: f64, c: &ModelConstants) -> f64 {
    let d = group / (c.inv_omega_e_sq * k);
    let u = if d > 0.0 {
        d + beta
    } else if d < 0.0 {
        d - beta
    } else {
        0.0
    };
    debug_assert!((dead_zone(u, beta) - d).abs() <= 1e-9 * d.abs().max(1e-300));
    u
}

/// The state `y` with its relative coordinates at the quasi-static deflection of the mesh terms `t` and at rest
/// (u̇ = 0); the rigid rotation, shafts and flanges as they are. `y` itself if the balance is singular (then the
/// model's divergence guard sees the state as it is).
pub(crate) fn quasi_static_state(
    c: &ModelConstants,
    t: &MeshTerms,
    y: &SVector<f64, 26>,
) -> SVector<f64, 26> {
    let Some(g) = quasi_static_groups(c, t) else {
        return *y;
    };
    let mut out = *y;
    for i in 0..M {
        let j = FourPlanetModel::mesh_of(i);
        out[i] = deflection(g[i], t.k[j], c.beta[j], c);
        out[M + i] = 0.0;
    }
    out
}
