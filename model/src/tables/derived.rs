//! Quantities derived from the mesh tables: ω_e, the damping coefficients of eq. (36), the dimensionless groups
//! of MODEL.md §4.10 and the static mesh forces.

use crate::geometry::TrainGeometry;
use crate::params::{DampingMass, GearTrainParams};

/// Moments of inertia of the rigid bodies of the torsional model [kg m²].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Inertias {
    /// J_I1.
    pub i1: f64,
    /// J' = J_I2 + J_II1 (one shaft).
    pub i2_ii1: f64,
    /// J_II2 alone (the seed's groups m_a3, q_4 print it without J_s, A12).
    pub ii2: f64,
    /// J'' = J_II2 + J_s (one shaft).
    pub ii2_sun: f64,
    /// J_p of one planet.
    pub planet: f64,
    /// J_c.
    pub carrier: f64,
}

/// Base radii used by the equations of motion [m].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BaseRadii {
    /// r_b of I1, I2, II1, II2, sun, planet, ring.
    pub i1: f64,
    pub i2: f64,
    pub ii1: f64,
    pub ii2: f64,
    pub sun: f64,
    pub planet: f64,
    pub ring: f64,
    /// Carrier arm r_bc = r_bs + r_bp.
    pub carrier: f64,
}

/// Everything the dynamics needs besides the stiffness tables. Per-mesh arrays are ordered I, II, s–p, r–p.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Derived {
    /// Reference frequency ω_e = √(k_avg,I / m_a1) [rad/s] of the case (MODEL.md §4.10, A18).
    pub omega_e: f64,
    /// Nominal length p = b_I [m].
    pub length_scale: f64,
    /// m_a1 = J_I1 J' / (J_I1 r_bI2² + J' r_bI1²) [kg].
    pub m_a1: f64,
    /// m_a2 = J' / (r_bI2 r_bII1) [kg] (derivation, A12).
    pub m_a2: f64,
    /// m_a3 = J' J'' / (J' r_bII2² + J'' r_bII1²) [kg] (J'' consistently, A12).
    pub m_a3: f64,
    /// m_a4 = J'' / (r_bII2 r_bs) [kg].
    pub m_a4: f64,
    /// m_s = J'' / r_bs² [kg].
    pub m_s: f64,
    /// m_c = J_c / r_bc² [kg].
    pub m_c: f64,
    /// m_pn = J_p / r_bp² [kg].
    pub m_p: f64,
    /// Torsional equivalent mass of each mesh, 1 / (B M⁻¹ Bᵀ)_jj [kg] (A11 `equivalent`).
    pub equivalent_mass: [f64; 4],
    /// Gear-mass equivalent m₁m₂/(m₁+m₂) of each mesh (m_p for the fixed ring) [kg] (A11 `gear`).
    pub gear_mass: [f64; 4],
    /// Damping coefficients c_j of eq. (36) with the equivalent masses [N s/m].
    pub damping_equivalent: [f64; 4],
    /// Damping coefficients c_j of eq. (36) with the gear masses [N s/m].
    pub damping_gear: [f64; 4],
    /// The damping coefficients selected by `options.damping_mass` [N s/m].
    pub damping: [f64; 4],
    /// Forcing of eq. (44): r_bI1 T_in / (J_I1 p ω_e²) [-].
    pub forcing_input: f64,
    /// Forcing of eqs (46)–(47): T_out / (m_c r_bc p ω_e²) [-].
    pub forcing_output: f64,
    /// Dimensionless half backlash β_j = b_j / p [-].
    pub beta: [f64; 4],
    /// Dimensionless transmission-error amplitude e_amp,j / p [-].
    pub te_over_p: [f64; 4],
    /// Quasi-static mesh forces from T_in by transmission [N] (A3): T_in/r_bI1, then by the stage ratios,
    /// F_sp = F_rp per planet.
    pub static_force: [f64; 4],
    /// Mesh-frequency ratios Ω_j / Ω_I [-] (1, 9/25, 7/80, 7/80 for Table 1).
    pub frequency_ratio: [f64; 4],
    /// Mean stiffness k_avg,j of each mesh table [N/m].
    pub k_avg: [f64; 4],
    /// Inertias [kg m²].
    pub inertia: Inertias,
    /// Base radii [m].
    pub base_radius: BaseRadii,
    /// Input torque T_in [N m].
    pub input_torque: f64,
    /// Output torque applied T_out [N m] (the paper's 265, or T_in i_tot with `tout_consistent`).
    pub output_torque: f64,
    /// Number of planets N.
    pub planets: u32,
}

/// Quasi-static mesh forces from the input torque by transmission [N] (MODEL.md §4.4 end, §12).
pub fn static_forces(params: &GearTrainParams, geometry: &TrainGeometry) -> [f64; 4] {
    let r = radii(geometry);
    let f_i = params.operating.input_torque / r.i1;
    let f_ii = f_i * r.i2 / r.ii1;
    let f_sp = f_ii * r.ii2 / (f64::from(geometry.planets) * r.sun);
    [f_i, f_ii, f_sp, f_sp]
}

fn radii(geometry: &TrainGeometry) -> BaseRadii {
    BaseRadii {
        i1: geometry.stage_i.driver.base_radius,
        i2: geometry.stage_i.driven.base_radius,
        ii1: geometry.stage_ii.driver.base_radius,
        ii2: geometry.stage_ii.driven.base_radius,
        sun: geometry.sun_planet.driver.base_radius,
        planet: geometry.sun_planet.driven.base_radius,
        ring: geometry.ring_planet.driven.base_radius,
        carrier: geometry.carrier_base_radius,
    }
}

fn inertias(params: &GearTrainParams) -> Inertias {
    let g = &params.gears;
    let alpha = g.pressure_angle;
    let ii2 = g.ii2.inertia_or_disc(alpha);
    Inertias {
        i1: g.i1.inertia_or_disc(alpha),
        i2_ii1: g.i2.inertia_or_disc(alpha) + g.ii1.inertia_or_disc(alpha),
        ii2,
        ii2_sun: ii2 + g.sun_inertia(),
        planet: g.planet_inertia(),
        carrier: g.carrier_inertia(),
    }
}

/// Reduced mass m₁m₂/(m₁+m₂) [kg].
fn reduced(m1: f64, m2: f64) -> f64 {
    m1 * m2 / (m1 + m2)
}

/// Damping coefficient of eq. (36): c = 2 ξ √(k_avg m) [N s/m].
fn damping(ratio: f64, k_avg: f64, mass: f64) -> f64 {
    2.0 * ratio * (k_avg * mass).sqrt()
}

/// All derived quantities for mean stiffnesses `k_avg` [N/m] (ordered I, II, s–p, r–p).
pub fn derive(params: &GearTrainParams, geometry: &TrainGeometry, k_avg: [f64; 4]) -> Derived {
    let r = radii(geometry);
    let j = inertias(params);
    let g = &params.gears;
    let op = &params.operating;
    // Diagonal of B M⁻¹ Bᵀ per mesh, from eqs (31)–(34) with the ring fixed (MODEL.md A11).
    let equivalent_mass = [
        1.0 / (r.i1.powi(2) / j.i1 + r.i2.powi(2) / j.i2_ii1),
        1.0 / (r.ii1.powi(2) / j.i2_ii1 + r.ii2.powi(2) / j.ii2_sun),
        1.0 / (r.sun.powi(2) / j.ii2_sun
            + r.planet.powi(2) / j.planet
            + r.carrier.powi(2) / j.carrier),
        1.0 / (r.planet.powi(2) / j.planet + r.carrier.powi(2) / j.carrier),
    ];
    // Eq. (36) with the gear masses; the fixed ring has m_r → ∞, so m_eq = m_p (A11).
    let gear_mass = [
        reduced(g.i1.mass, g.i2.mass),
        reduced(g.ii1.mass, g.ii2.mass),
        reduced(g.sun.mass, g.planet.mass),
        g.planet.mass,
    ];
    let xi = op.damping_ratio;
    let damping_equivalent: [f64; 4] =
        std::array::from_fn(|i| damping(xi, k_avg[i], equivalent_mass[i]));
    let damping_gear: [f64; 4] = std::array::from_fn(|i| damping(xi, k_avg[i], gear_mass[i]));
    let m_a1 = j.i1 * j.i2_ii1 / (j.i1 * r.i2.powi(2) + j.i2_ii1 * r.i1.powi(2));
    let m_c = j.carrier / r.carrier.powi(2);
    let omega_e = (k_avg[0] / m_a1).sqrt();
    let p = op.half_backlash[0];
    let output_torque = params.effective_output_torque();
    let ratios = geometry.mesh_frequency_ratios();
    Derived {
        omega_e,
        length_scale: p,
        m_a1,
        m_a2: j.i2_ii1 / (r.i2 * r.ii1),
        m_a3: j.i2_ii1 * j.ii2_sun / (j.i2_ii1 * r.ii2.powi(2) + j.ii2_sun * r.ii1.powi(2)),
        m_a4: j.ii2_sun / (r.ii2 * r.sun),
        m_s: j.ii2_sun / r.sun.powi(2),
        m_c,
        m_p: j.planet / r.planet.powi(2),
        equivalent_mass,
        gear_mass,
        damping_equivalent,
        damping_gear,
        damping: match params.options.damping_mass {
            DampingMass::Equivalent => damping_equivalent,
            DampingMass::Gear => damping_gear,
        },
        forcing_input: r.i1 * op.input_torque / (j.i1 * p * omega_e.powi(2)),
        forcing_output: output_torque / (m_c * r.carrier * p * omega_e.powi(2)),
        beta: op.half_backlash.map(|b| b / p),
        te_over_p: op.te_amplitude.map(|e| e / p),
        static_force: static_forces(params, geometry),
        frequency_ratio: ratios.map(|q| q.value()),
        k_avg,
        inertia: j,
        base_radius: r,
        input_torque: op.input_torque,
        output_torque,
        planets: geometry.planets,
    }
}
