//! Linearised modal analysis of the train (MODEL.md §12): constant mean mesh stiffnesses, no backlash, friction,
//! damping or transmission error, ring fixed.
//!
//! Built from the physical angles (θ_I1, θ_I2 = θ_II1, θ_II2 = θ_s, θ_c, θ_p1..N), with the mesh deflections
//! x = R θ of eqs (31)–(34): M θ̈ + Rᵀ K R θ = 0. The symmetric problem M^{-1/2} Rᵀ K R M^{-1/2} gives the
//! squared natural frequencies; the one zero eigenvalue (the rigid-body rotation) is dropped.

use nalgebra::{DMatrix, DVector, SymmetricEigen};
use serde::Serialize;

use crate::tables::Derived;

/// One elastic mode.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Mode {
    /// Natural angular frequency ω [rad/s].
    pub omega: f64,
    /// Natural frequency ω / 2π [Hz].
    pub hz: f64,
    /// ω / ω_e [-].
    pub omega_over_omega_e: f64,
    /// Mode shape in the physical angles (θ_I1, θ_I2, θ_s, θ_c, θ_p1..N), unit mass-weighted norm [rad].
    pub angles: Vec<f64>,
    /// The same shape as mesh deflections x = R θ (I, II, s–p_n, r–p_n), scaled to max |x| = 1 [-].
    pub deflections: Vec<f64>,
}

/// The elastic modes, ascending in frequency.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModalAnalysis {
    /// ω_e used for the dimensionless frequencies [rad/s].
    pub omega_e: f64,
    /// The mean stiffnesses used [N/m] (I, II, s–p, r–p).
    pub k_mean: [f64; 4],
    pub modes: Vec<Mode>,
}

/// The matrix R of eqs (31)–(34): x = R θ for (θ_I1, θ_I2, θ_s, θ_c, θ_p1..N) [m/rad]; rows I, II, s–p_n, r–p_n.
pub fn deflection_matrix(d: &Derived) -> DMatrix<f64> {
    let n = d.planets as usize;
    let r = &d.base_radius;
    let mut m = DMatrix::zeros(2 + 2 * n, 4 + n);
    m[(0, 0)] = r.i1;
    m[(0, 1)] = -r.i2;
    m[(1, 1)] = r.ii1;
    m[(1, 2)] = -r.ii2;
    for k in 0..n {
        m[(2 + k, 2)] = r.sun;
        m[(2 + k, 3)] = -r.carrier;
        m[(2 + k, 4 + k)] = -r.planet;
        m[(2 + n + k, 3)] = -r.carrier;
        m[(2 + n + k, 4 + k)] = r.planet;
    }
    m
}

/// Modal analysis with the inertias and radii of `d` and the mean stiffnesses `k_mean` [N/m]; ω_e is
/// √(k_mean,I / m_a1) (MODEL.md §4.10), which equals `d.omega_e` when `k_mean` are the tables' means.
pub fn modal_analysis(d: &Derived, k_mean: [f64; 4]) -> ModalAnalysis {
    let n = d.planets as usize;
    let omega_e = (k_mean[0] / d.m_a1).sqrt();
    let j = &d.inertia;
    let mut inertia = vec![j.i1, j.i2_ii1, j.ii2_sun, j.carrier];
    inertia.extend(std::iter::repeat_n(j.planet, n));
    let r = deflection_matrix(d);
    let k_diag = DVector::from_fn(2 + 2 * n, |i, _| match i {
        0 => k_mean[0],
        1 => k_mean[1],
        _ if i < 2 + n => k_mean[2],
        _ => k_mean[3],
    });
    let stiffness = r.transpose() * DMatrix::from_diagonal(&k_diag) * &r;
    let inv_sqrt = DVector::from_iterator(inertia.len(), inertia.iter().map(|m| 1.0 / m.sqrt()));
    let scaled = DMatrix::from_fn(stiffness.nrows(), stiffness.ncols(), |a, b| {
        stiffness[(a, b)] * inv_sqrt[a] * inv_sqrt[b]
    });
    let eigen = SymmetricEigen::new(scaled);
    let largest = eigen.eigenvalues.iter().cloned().fold(0.0, f64::max);
    let mut modes: Vec<Mode> = (0..eigen.eigenvalues.len())
        .filter(|&i| eigen.eigenvalues[i] > 1e-10 * largest)
        .map(|i| {
            let omega = eigen.eigenvalues[i].sqrt();
            let v = eigen.eigenvectors.column(i);
            let angles: Vec<f64> = (0..v.len()).map(|a| v[a] * inv_sqrt[a]).collect();
            let x = &r * DVector::from_column_slice(&angles);
            let scale = x
                .iter()
                .map(|v| v.abs())
                .fold(0.0, f64::max)
                .max(f64::MIN_POSITIVE);
            Mode {
                omega,
                hz: omega / std::f64::consts::TAU,
                omega_over_omega_e: omega / omega_e,
                angles,
                deflections: x.iter().map(|v| v / scale).collect(),
            }
        })
        .collect();
    modes.sort_by(|a, b| a.omega.total_cmp(&b.omega));
    ModalAnalysis {
        omega_e,
        k_mean,
        modes,
    }
}
