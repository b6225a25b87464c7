//! Gear and mesh geometry, contact kinematics along the line of action and the frequency ratios of the train
//! (MODEL.md §3). Lengths in [m], angles in [rad].
//!
//! Positions on the line of action are measured from the driver's tangency point N₁ (for the internal
//! planet–ring mesh: from the planet's tangency point N_p, i.e. s = ρ_p). The mesh phase φ is in mesh cycles;
//! at integer φ a new tooth pair enters contact at s_A (MODEL.md A14).

use crate::params::{GearParams, GearTrainParams, Gears, ParamError};

/// Involute function inv α = tan α − α.
pub fn involute(alpha: f64) -> f64 {
    alpha.tan() - alpha
}

/// External or internal toothing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GearKind {
    /// Teeth on the outside (pinions, wheels, sun, planet).
    External,
    /// Teeth on the inside (the ring).
    Internal,
}

/// Geometry of one gear (MODEL.md §3). Tian angles and root-segment data refer to external teeth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GearGeometry {
    /// External or internal.
    pub kind: GearKind,
    /// Tooth number z [-].
    pub teeth: u32,
    /// Module m [m].
    pub module: f64,
    /// Face width b_k [m].
    pub face_width: f64,
    /// Bore (shaft) radius r_int [m].
    pub bore_radius: f64,
    /// Pressure angle α₀ [rad].
    pub pressure_angle: f64,
    /// Pitch radius r = m z / 2 [m].
    pub pitch_radius: f64,
    /// Base radius r_b = r cos α₀ [m].
    pub base_radius: f64,
    /// Tip radius r_a [m]: r + h_a* m (external) or r − h_a* m (internal).
    pub tip_radius: f64,
    /// Root radius r_f [m]: r − (h_a* + c*) m (external) or r + (h_a* + c*) m (internal).
    pub root_radius: f64,
    /// Half tooth angle at the base circle α₂ = π/(2z) + inv α₀ [rad] (external).
    pub alpha_2: f64,
    /// Half tooth angle at the root circle α₃ [rad] (external; §3 root-segment rule).
    pub alpha_3: f64,
    /// Upper limit of the Tian integrals α_up [rad]: α₂ with a root segment, α₂ − tan α_rf without.
    pub alpha_up: f64,
    /// `true` when r_f < r_b: a straight parallel root segment joins the root and the base circle.
    pub has_root_segment: bool,
    /// Half tooth thickness at the base circle h_b = r_b sin α₂ [m] (also the crack's start, §4.3).
    pub base_half_thickness: f64,
    /// Distance of the root section from the gear centre x_f = r_f cos α₃ [m].
    pub x_root: f64,
    /// Distance of the base section from the gear centre x_b = r_b cos α₂ [m].
    pub x_base: f64,
    /// Tian load angle at the tip α₁,max = tan α_a − α₂ [rad] (external).
    pub alpha_1_max: f64,
    /// Half chordal tooth thickness at the tip h_r = r_b h̄(−α₁,max) [m] (external).
    pub tip_half_thickness: f64,
}

/// Dimensionless half thickness h̄(α) = sin α + (α₂ − α) cos α of the Tian parametrisation (MODEL.md §4.2).
pub fn half_thickness_ratio(alpha: f64, alpha_2: f64) -> f64 {
    alpha.sin() + (alpha_2 - alpha) * alpha.cos()
}

impl GearGeometry {
    /// Geometry of an external gear with the tooth-form data of `gears`.
    pub fn external(gear: &GearParams, gears: &Gears) -> Self {
        let alpha0 = gears.pressure_angle;
        let r = gear.pitch_radius();
        let r_b = r * alpha0.cos();
        let r_a = r + gears.addendum_coefficient * gear.module;
        let r_f = r - gears.dedendum_coefficient * gear.module;
        let z = f64::from(gear.teeth);
        let alpha_2 = std::f64::consts::PI / (2.0 * z) + involute(alpha0);
        let h_b = r_b * alpha_2.sin();
        let has_root_segment = r_f < r_b;
        let (alpha_3, alpha_up) = if has_root_segment {
            // Straight parallel root segment of half thickness h_b down to the root circle.
            ((h_b / r_f).asin(), alpha_2)
        } else {
            // The involute starts at the root circle; no beam piece below it.
            let alpha_rf = (r_b / r_f).acos();
            (alpha_2 - involute(alpha_rf), alpha_2 - alpha_rf.tan())
        };
        let alpha_a = (r_b / r_a).acos();
        let alpha_1_max = alpha_a.tan() - alpha_2;
        Self {
            kind: GearKind::External,
            teeth: gear.teeth,
            module: gear.module,
            face_width: gear.face_width,
            bore_radius: gear.bore_radius,
            pressure_angle: alpha0,
            pitch_radius: r,
            base_radius: r_b,
            tip_radius: r_a,
            root_radius: r_f,
            alpha_2,
            alpha_3,
            alpha_up,
            has_root_segment,
            base_half_thickness: h_b,
            x_root: r_f * alpha_3.cos(),
            x_base: r_b * alpha_2.cos(),
            alpha_1_max,
            tip_half_thickness: r_b * half_thickness_ratio(-alpha_1_max, alpha_2),
        }
    }

    /// Geometry of an internal gear (the ring). Its tooth is modelled as a rack-like beam (A17); the Tian
    /// fields hold the internal-involute half tooth angle at the base circle π/(2z) − inv α₀ and zeros.
    pub fn internal(gear: &GearParams, gears: &Gears) -> Self {
        let alpha0 = gears.pressure_angle;
        let r = gear.pitch_radius();
        let r_b = r * alpha0.cos();
        let z = f64::from(gear.teeth);
        let alpha_2 = std::f64::consts::PI / (2.0 * z) - involute(alpha0);
        Self {
            kind: GearKind::Internal,
            teeth: gear.teeth,
            module: gear.module,
            face_width: gear.face_width,
            bore_radius: gear.bore_radius,
            pressure_angle: alpha0,
            pitch_radius: r,
            base_radius: r_b,
            tip_radius: r - gears.addendum_coefficient * gear.module,
            root_radius: r + gears.dedendum_coefficient * gear.module,
            alpha_2,
            alpha_3: 0.0,
            alpha_up: 0.0,
            has_root_segment: false,
            base_half_thickness: r_b * alpha_2.sin(),
            x_root: 0.0,
            x_base: 0.0,
            alpha_1_max: 0.0,
            tip_half_thickness: 0.25 * std::f64::consts::PI * gear.module
                - gears.addendum_coefficient * gear.module * alpha0.tan(),
        }
    }

    /// Tian load angle α₁ = ρ / r_b − α₂ of a contact at radius of curvature ρ [rad] (external teeth).
    pub fn load_angle(&self, rho: f64) -> f64 {
        rho / self.base_radius - self.alpha_2
    }
}

/// External (two external gears) or internal (planet in the ring) mesh.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MeshKind {
    /// External mesh.
    External,
    /// Internal mesh, planet (driver in the carrier frame) in the ring.
    Internal,
}

/// One point of contact on the line of action.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPoint {
    /// Line-of-action position s from the driver tangency point [m] (= ρ of the driver).
    pub s: f64,
    /// Radii of curvature [ρ_driver, ρ_driven] [m].
    pub rho: [f64; 2],
    /// Contact radii r_g = √(r_bg² + ρ_g²) [m].
    pub radius: [f64; 2],
    /// Pressure angles at the contact radii α_g = arccos(r_bg / r_g) [rad].
    pub pressure_angle: [f64; 2],
    /// Tian load angles α₁ = ρ_g / r_bg − α₂ [rad]; for the ring tooth: its local pressure angle.
    pub load_angle: [f64; 2],
}

/// A tooth pair in contact at a mesh phase.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPair {
    /// Where the pair touches.
    pub point: ContactPoint,
    /// Mesh cycle in which this pair entered contact at s_A (floor of the phase minus the pairs ahead of it).
    /// The driver tooth of the pair is `entry_cycle mod z_driver`; tooth 0 enters at phase 0.
    pub entry_cycle: i64,
}

/// Geometry and kinematics of one mesh (MODEL.md §3 table).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshGeometry {
    /// External or internal.
    pub kind: MeshKind,
    /// Driving member (I1, II1, sun, or the planet of the p–r mesh).
    pub driver: GearGeometry,
    /// Driven member (I2, II2, planet, or the ring).
    pub driven: GearGeometry,
    /// Working pressure angle α [rad].
    pub pressure_angle: f64,
    /// Distance between the tangency points N₁N₂ = (r_b1 + r_b2) tan α, or N_pN_r = (r_br − r_bp) tan α [m].
    pub tangency_distance: f64,
    /// Start of contact s_A [m].
    pub s_start: f64,
    /// Pitch point s_P = r_b1 tan α [m].
    pub s_pitch: f64,
    /// End of contact s_E [m].
    pub s_end: f64,
    /// Base pitch p_b = π m cos α [m].
    pub base_pitch: f64,
    /// Contact ratio ε = (s_E − s_A) / p_b [-].
    pub contact_ratio: f64,
}

impl MeshGeometry {
    /// External mesh of `driver` on `driven` at the standard centre distance.
    pub fn external(driver: GearGeometry, driven: GearGeometry) -> Self {
        let alpha = driver.pressure_angle;
        let n1n2 = (driver.base_radius + driven.base_radius) * alpha.tan();
        let s_start = n1n2 - (driven.tip_radius.powi(2) - driven.base_radius.powi(2)).sqrt();
        let s_end = (driver.tip_radius.powi(2) - driver.base_radius.powi(2)).sqrt();
        Self::assemble(MeshKind::External, driver, driven, n1n2, s_start, s_end)
    }

    /// Internal mesh: `planet` drives `ring` (carrier frame).
    pub fn internal(planet: GearGeometry, ring: GearGeometry) -> Self {
        let alpha = planet.pressure_angle;
        let npnr = (ring.base_radius - planet.base_radius) * alpha.tan();
        let s_start = (ring.tip_radius.powi(2) - ring.base_radius.powi(2)).sqrt() - npnr;
        let s_end = (planet.tip_radius.powi(2) - planet.base_radius.powi(2)).sqrt();
        Self::assemble(MeshKind::Internal, planet, ring, npnr, s_start, s_end)
    }

    fn assemble(
        kind: MeshKind,
        driver: GearGeometry,
        driven: GearGeometry,
        tangency_distance: f64,
        s_start: f64,
        s_end: f64,
    ) -> Self {
        let alpha = driver.pressure_angle;
        let base_pitch = std::f64::consts::PI * driver.module * alpha.cos();
        Self {
            kind,
            driver,
            driven,
            pressure_angle: alpha,
            tangency_distance,
            s_start,
            s_pitch: driver.base_radius * alpha.tan(),
            s_end,
            base_pitch,
            contact_ratio: (s_end - s_start) / base_pitch,
        }
    }

    /// Radius of curvature of the driven flank at line-of-action position s [m].
    pub fn rho_driven(&self, s: f64) -> f64 {
        match self.kind {
            MeshKind::External => self.tangency_distance - s,
            MeshKind::Internal => s + self.tangency_distance,
        }
    }

    /// Contact point at line-of-action position s [m].
    pub fn contact_at(&self, s: f64) -> ContactPoint {
        let rho = [s, self.rho_driven(s)];
        let rb = [self.driver.base_radius, self.driven.base_radius];
        let radius = [rb[0].hypot(rho[0]), rb[1].hypot(rho[1])];
        let pressure_angle = [(rb[0] / radius[0]).acos(), (rb[1] / radius[1]).acos()];
        let load_driven = match self.kind {
            MeshKind::External => self.driven.load_angle(rho[1]),
            MeshKind::Internal => pressure_angle[1],
        };
        ContactPoint {
            s,
            rho,
            radius,
            pressure_angle,
            load_angle: [self.driver.load_angle(rho[0]), load_driven],
        }
    }

    /// Line-of-action position of the pair that entered at the start of the current cycle [m].
    pub fn newest_pair_position(&self, phase_cycles: f64) -> f64 {
        self.s_start + (phase_cycles - phase_cycles.floor()) * self.base_pitch
    }

    /// The tooth pairs in contact at mesh phase `phase_cycles` (any real number), newest pair first.
    /// A pair is in contact while s_A ≤ s ≤ s_E.
    pub fn pairs_at_phase(&self, phase_cycles: f64) -> impl Iterator<Item = ContactPair> + '_ {
        let cycle = phase_cycles.floor();
        let s0 = self.newest_pair_position(phase_cycles);
        // Tolerance of one part in 1e12 of the path so that s = s_E at the exact exit counts as in contact.
        let s_last = self.s_end + 1e-12 * (self.s_end - self.s_start);
        (0i64..)
            .map(move |k| (k, s0 + k as f64 * self.base_pitch))
            .take_while(move |&(_, s)| s <= s_last)
            .map(move |(k, s)| ContactPair {
                point: self.contact_at(s.min(self.s_end)),
                entry_cycle: cycle as i64 - k,
            })
    }

    /// Single-tooth contact zone [s_A + (ε − 1) p_b, s_A + p_b] [m] (for 1 ≤ ε < 2).
    pub fn single_zone(&self) -> (f64, f64) {
        (
            self.s_start + (self.contact_ratio - 1.0) * self.base_pitch,
            self.s_start + self.base_pitch,
        )
    }

    /// Phase within the cycle (in [0, 1)) at which the newest pair sits at position s.
    pub fn phase_of_position(&self, s: f64) -> f64 {
        let f = (s - self.s_start) / self.base_pitch;
        f - f.floor()
    }
}

/// An exact rational number (frequency and gear ratios).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ratio {
    /// Numerator.
    pub num: u64,
    /// Denominator.
    pub den: u64,
}

impl Ratio {
    /// num / den reduced to lowest terms.
    pub fn new(num: u64, den: u64) -> Self {
        let g = gcd(num, den).max(1);
        Self {
            num: num / g,
            den: den / g,
        }
    }

    /// The value as f64.
    pub fn value(&self) -> f64 {
        self.num as f64 / self.den as f64
    }
}

fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 { a } else { gcd(b, a % b) }
}

/// Geometry of the whole train: the seven gears and the four meshes.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainGeometry {
    /// High-speed stage I1 → I2.
    pub stage_i: MeshGeometry,
    /// Low-speed stage II1 → II2.
    pub stage_ii: MeshGeometry,
    /// Sun → planet (external, carrier frame).
    pub sun_planet: MeshGeometry,
    /// Planet → ring (internal, carrier frame).
    pub ring_planet: MeshGeometry,
    /// Carrier arm r_bc = r_bs + r_bp [m] (MODEL.md §4.7).
    pub carrier_base_radius: f64,
    /// Sun–planet centre distance r_c = r_bc / cos α₀ [m].
    pub carrier_radius: f64,
    /// Tooth numbers z of I1, I2, II1, II2, s, p, r.
    pub teeth: [u32; 7],
    /// Number of planets N.
    pub planets: u32,
}

impl TrainGeometry {
    /// Validates the parameters and builds the geometry.
    pub fn new(params: &GearTrainParams) -> Result<Self, ParamError> {
        params.validate()?;
        Ok(Self::build(params))
    }

    /// Builds the geometry without validation (values may be NaN for invalid input).
    fn build(params: &GearTrainParams) -> Self {
        let g = &params.gears;
        let ext = |p: &GearParams| GearGeometry::external(p, g);
        let planet = ext(&g.planet);
        let carrier_base_radius = g.carrier_base_radius();
        Self {
            stage_i: MeshGeometry::external(ext(&g.i1), ext(&g.i2)),
            stage_ii: MeshGeometry::external(ext(&g.ii1), ext(&g.ii2)),
            sun_planet: MeshGeometry::external(ext(&g.sun), planet),
            ring_planet: MeshGeometry::internal(planet, GearGeometry::internal(&g.ring, g)),
            carrier_base_radius,
            carrier_radius: carrier_base_radius / g.pressure_angle.cos(),
            teeth: [
                g.i1.teeth,
                g.i2.teeth,
                g.ii1.teeth,
                g.ii2.teeth,
                g.sun.teeth,
                g.planet.teeth,
                g.ring.teeth,
            ],
            planets: g.planets,
        }
    }

    /// The four meshes in the order I, II, s–p, r–p (the order of the per-mesh parameter arrays).
    pub fn meshes(&self) -> [&MeshGeometry; 4] {
        [
            &self.stage_i,
            &self.stage_ii,
            &self.sun_planet,
            &self.ring_planet,
        ]
    }

    /// Mesh-level checks used by `GearTrainParams::validate`: contact must start above the base circles,
    /// teeth must not be pointed, and 1 ≤ ε < 3.
    pub(crate) fn check_meshes(params: &GearTrainParams) -> Result<(), ParamError> {
        let geometry = Self::build(params);
        let names = crate::params::MESH_NAMES;
        for (name, mesh) in names.iter().zip(geometry.meshes()) {
            let err = |quantity: &str, value: f64, range: String| ParamError::MeshGeometry {
                mesh: name.to_string(),
                quantity: quantity.to_string(),
                value,
                range,
            };
            for (role, gear) in [("driver", &mesh.driver), ("driven", &mesh.driven)] {
                if gear.kind == GearKind::External && !(gear.tip_half_thickness > 0.0) {
                    return Err(err(
                        &format!("tip half-thickness of the {role} (pointed tooth) [m]"),
                        gear.tip_half_thickness,
                        "(0, ∞): use more teeth".into(),
                    ));
                }
            }
            if !(mesh.s_start > 0.0) {
                return Err(err(
                    "start of contact s_A [m] (interference below the driver base circle)",
                    mesh.s_start,
                    "(0, s_E)".into(),
                ));
            }
            if mesh.kind == MeshKind::External && !(mesh.s_end < mesh.tangency_distance) {
                return Err(err(
                    "end of contact s_E [m] (interference below the driven base circle)",
                    mesh.s_end,
                    format!("(s_A, N1N2 = {})", mesh.tangency_distance),
                ));
            }
            if !(mesh.contact_ratio >= 1.0 && mesh.contact_ratio < 3.0) {
                return Err(err("contact ratio ε", mesh.contact_ratio, "[1, 3)".into()));
            }
        }
        Ok(())
    }

    /// Mesh-frequency ratios ω_j / ω_I for j = I, II, s–p, r–p (exact: 1, 9/25, 7/80, 7/80 for Table 1).
    /// ω_I = z_I1 ω_I1, ω_II = z_II1 ω_I2, ω_sp = ω_rp = z_r ω_c with the ring fixed.
    pub fn mesh_frequency_ratios(&self) -> [Ratio; 4] {
        let [_, z_i2, z_ii1, z_ii2, z_s, _, z_r] = self.teeth.map(u64::from);
        let planetary = Ratio::new(z_r * z_s * z_ii1, (z_s + z_r) * z_ii2 * z_i2);
        [
            Ratio::new(1, 1),
            Ratio::new(z_ii1, z_i2),
            planetary,
            planetary,
        ]
    }

    /// Input-shaft order relative to the stage-I mesh frequency, 1 / z_I1 (one I1 revolution = z_I1 cycles).
    pub fn revolution_ratio(&self) -> Ratio {
        Ratio::new(1, u64::from(self.teeth[0]))
    }

    /// Mesh frequencies [Hz] of I, II, s–p, r–p for the input shaft turning at `motor_hz` [Hz].
    pub fn mesh_frequencies_hz(&self, motor_hz: f64) -> [f64; 4] {
        let f_i = f64::from(self.teeth[0]) * motor_hz;
        self.mesh_frequency_ratios().map(|r| r.value() * f_i)
    }

    /// Gear ratios i_I = z_I2/z_I1, i_II = z_II2/z_II1, i_pl = 1 + z_r/z_s and their product i_tot.
    pub fn gear_ratios(&self) -> GearRatios {
        let [z_i1, z_i2, z_ii1, z_ii2, z_s, _, z_r] = self.teeth.map(f64::from);
        let stage_i = z_i2 / z_i1;
        let stage_ii = z_ii2 / z_ii1;
        let planetary = 1.0 + z_r / z_s;
        GearRatios {
            stage_i,
            stage_ii,
            planetary,
            total: stage_i * stage_ii * planetary,
        }
    }
}

/// Speed-reduction ratios of the train [-].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GearRatios {
    /// z_I2 / z_I1.
    pub stage_i: f64,
    /// z_II2 / z_II1.
    pub stage_ii: f64,
    /// 1 + z_r / z_s (ring fixed, carrier output).
    pub planetary: f64,
    /// Product of the three.
    pub total: f64,
}
