//! The coupling of the mesh forces in the dimensionless equations (44)–(47) (MODEL.md §4.10): the accelerations
//! of the relative coordinates from the force groups G(j), the friction factors (1 − q λ μ) and the forcing.
//!
//! Coordinates (the paper's ten for N = 4): index 0 = u_I, 1 = u_II, 2 .. 2+N = u_sp,n, 2+N .. 2+2N = u_rp,n.

/// The friction products λ_j μ_j q of one phase, one per q group of MODEL.md §4.10 (all planets mesh in phase,
/// A14, so one set serves every planet). `tan_*` are λ μ tan α of the consistent carrier torque (§12 item 1).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrictionProducts {
    pub q1: f64,
    pub q2: f64,
    pub q3: f64,
    pub q4: f64,
    pub q5: f64,
    pub q6: f64,
    pub q7: f64,
    pub q8: f64,
    pub tan_sp: f64,
    pub tan_rp: f64,
}

/// Inverse mass groups [1/kg] of MODEL.md §4.10.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct InverseMasses {
    pub a1: f64,
    pub a2: f64,
    pub a3: f64,
    pub a4: f64,
    pub s: f64,
    pub c: f64,
    pub p: f64,
}

/// The right-hand sides' forcing: constant torques and the transmission-error accelerations (e_j/p) Ω_j² sin(·).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Forcing {
    /// r_bI1 T_in / (J_I1 p ω_e²) [-].
    pub input: f64,
    /// T_out / (m_c r_bc p ω_e²) [-].
    pub output: f64,
    /// TE terms of I, II, s–p, r–p [-].
    pub te: [f64; 4],
}

/// ü of all coordinates from the force groups `g` [kg] (length 2 + 2N), written into `out`.
/// `consistent_carrier`: the carrier sum uses Γ^(tan α) in place of G (MODEL.md §12 item 1).
/// Always inlined: at the call in the right-hand side the length is a constant, so the planet loops unroll.
#[inline(always)]
pub fn accelerations(
    inv: &InverseMasses,
    fr: &FrictionProducts,
    forcing: &Forcing,
    consistent_carrier: bool,
    g: &[f64],
    out: &mut [f64],
) {
    let m = g.len();
    let n = (m - 2) / 2;
    let (g_i, g_ii) = (g[0], g[1]);
    let (g_sp, g_rp) = g[2..].split_at(n);
    let mut sum_sp_q5 = 0.0;
    let mut carrier = 0.0;
    for k in 0..n {
        sum_sp_q5 += g_sp[k];
        carrier += if consistent_carrier {
            (1.0 - fr.tan_sp) * g_sp[k] + (1.0 - fr.tan_rp) * g_rp[k]
        } else {
            g_sp[k] + g_rp[k]
        };
    }
    sum_sp_q5 *= 1.0 - fr.q5;
    let carrier = carrier * inv.c;
    out[0] = -(1.0 - fr.q1) * g_i * inv.a1
        + (1.0 - fr.q3) * g_ii * inv.a2
        + forcing.input
        + forcing.te[0];
    out[1] = -(1.0 - fr.q4) * g_ii * inv.a3
        + (1.0 - fr.q2) * g_i * inv.a2
        + sum_sp_q5 * inv.a4
        + forcing.te[1];
    let sun = -sum_sp_q5 * inv.s + (1.0 - fr.q6) * g_ii * inv.a4;
    for k in 0..n {
        let planet = ((1.0 - fr.q7) * g_sp[k] - (1.0 - fr.q8) * g_rp[k]) * inv.p;
        out[2 + k] = sun - planet - carrier + forcing.output + forcing.te[2];
        out[2 + n + k] = planet - carrier + forcing.output + forcing.te[3];
    }
}
