//! Potential-energy time-varying mesh stiffness (MODEL.md §4.2–§4.3): per-tooth compliances, the pair stiffness
//! k_t of eq. (7) at a line-of-action position, and the mesh stiffness of eq. (8)/(13)/(14) at a mesh phase,
//! healthy or with one cracked I1 tooth.
//!
//! ```text
//! TrainStiffness::new(&params)            four MeshStiffness (I, II, s–p, r–p); stage I carries the crack
//! MeshStiffness::pair(s, driver_cracked)  PairCompliance: every component of one tooth pair at position s [m]
//! MeshStiffness::pair_stiffness(s, c)     k_t of one pair [N/m]
//! MeshStiffness::at_phase(φ)              the pairs in contact at mesh phase φ [cycles] with their k_t
//! MeshStiffness::mesh_stiffness(φ)        Σ k_t [N/m]; periodic in 1 cycle (healthy) or z_I1 cycles (cracked)
//! MeshStiffness::sample_period(n)         the whole period at n points per cycle
//! ```

pub mod crack;
pub mod foundation;
pub mod hertz;
pub mod quadrature;
pub mod ring;
pub mod tooth;

use crate::geometry::{ContactPair, GearGeometry, GearKind, MeshGeometry};
use crate::params::{FoundationConvention, Material, ParamError};
use crate::valid::ValidParams;
use crack::CrackedTooth;
use foundation::SainsotCoefficients;
use quadrature::Quadrature;
use tooth::ToothCompliance;

/// Elastic constants [Pa], [-].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Elastic {
    /// Young's modulus E [Pa].
    pub modulus: f64,
    /// Poisson's ratio χ [-].
    pub poisson: f64,
}

impl From<&Material> for Elastic {
    fn from(m: &Material) -> Self {
        Self {
            modulus: m.elastic_modulus,
            poisson: m.poisson_ratio,
        }
    }
}

/// All compliances of one tooth pair at one contact position [m/N].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairCompliance {
    /// Hertzian 1/k_h.
    pub hertz: f64,
    /// Bending, shear, axial of the driver tooth.
    pub driver: ToothCompliance,
    /// Foundation 1/k_f of the driver.
    pub driver_foundation: f64,
    /// Bending, shear, axial of the driven tooth.
    pub driven: ToothCompliance,
    /// Foundation 1/k_f of the driven gear (0 for the ring, A17).
    pub driven_foundation: f64,
}

impl PairCompliance {
    /// Pair stiffness k_t = 1 / Σ compliances [N/m] (eq. (7)).
    pub fn stiffness(&self) -> f64 {
        1.0 / (self.hertz
            + self.driver.total()
            + self.driver_foundation
            + self.driven.total()
            + self.driven_foundation)
    }
}

/// One pair in contact at a mesh phase.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairState {
    /// Position and tooth bookkeeping of the pair.
    pub pair: ContactPair,
    /// Whether the driver tooth of this pair is the cracked one.
    pub cracked: bool,
    /// Pair stiffness k_t,y [N/m].
    pub stiffness: f64,
}

/// The pairs in contact at one phase (at most 3 for ε < 3), newest first.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshState {
    /// Number of pairs in contact.
    pub count: usize,
    /// The first `count` entries are valid.
    pub pairs: [Option<PairState>; 3],
}

impl MeshState {
    /// Mesh stiffness Σ_y k_t,y [N/m].
    pub fn total(&self) -> f64 {
        self.pairs.iter().flatten().map(|p| p.stiffness).sum()
    }

    /// Iterator over the pairs in contact.
    pub fn iter(&self) -> impl Iterator<Item = &PairState> {
        self.pairs.iter().flatten()
    }
}

/// Stiffness model of one mesh: geometry, material, foundation data and (for stage I) the crack.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshStiffness {
    /// The mesh geometry.
    pub mesh: MeshGeometry,
    /// Elastic constants.
    pub elastic: Elastic,
    /// Foundation convention (§10).
    pub convention: FoundationConvention,
    /// Hertzian stiffness k_h [N/m] (eq. (5), face width = the smaller of the pair).
    pub hertz: f64,
    /// The cracked driver tooth (tooth 0 of the driver, entering at phase 0), if any.
    pub crack: Option<CrackedTooth>,
    /// Quadrature of the beam integrals.
    pub quadrature: Quadrature,
    driver_coefficients: SainsotCoefficients,
    driven_coefficients: Option<SainsotCoefficients>,
}

impl MeshStiffness {
    /// Stiffness model of `mesh`; `crack` applies to the driver tooth 0.
    pub fn new(
        mesh: MeshGeometry,
        elastic: Elastic,
        convention: FoundationConvention,
        crack: Option<CrackedTooth>,
    ) -> Self {
        let width = mesh.driver.face_width.min(mesh.driven.face_width);
        Self {
            hertz: hertz::hertz_stiffness(&elastic, width),
            driver_coefficients: SainsotCoefficients::for_gear(&mesh.driver, convention),
            driven_coefficients: (mesh.driven.kind == GearKind::External)
                .then(|| SainsotCoefficients::for_gear(&mesh.driven, convention)),
            mesh,
            elastic,
            convention,
            crack,
            quadrature: Quadrature::default(),
        }
    }

    /// Foundation coefficients of the driver and (external meshes) the driven gear.
    pub fn foundation_coefficients(&self) -> (SainsotCoefficients, Option<SainsotCoefficients>) {
        (self.driver_coefficients, self.driven_coefficients)
    }

    /// The same mesh without the crack.
    pub fn healthy(&self) -> Self {
        Self {
            crack: None,
            ..self.clone()
        }
    }

    /// Compliances of one external tooth at Tian load angle α₁.
    fn external_tooth(
        &self,
        gear: &GearGeometry,
        coefficients: &SainsotCoefficients,
        alpha_1: f64,
        crack: Option<&CrackedTooth>,
    ) -> (ToothCompliance, f64) {
        let beam = tooth::tooth_compliance(gear, alpha_1, &self.elastic, crack, &self.quadrature);
        let foundation = foundation::foundation_compliance(
            gear,
            coefficients,
            alpha_1,
            &self.elastic,
            self.convention,
        );
        (beam, foundation)
    }

    /// Every compliance of the pair at line-of-action position `s` [m]; `driver_cracked` selects the cracked
    /// driver tooth (ignored when the mesh has no crack).
    pub fn pair(&self, s: f64, driver_cracked: bool) -> PairCompliance {
        let point = self.mesh.contact_at(s);
        let crack = if driver_cracked {
            self.crack.as_ref()
        } else {
            None
        };
        let (driver, driver_foundation) = self.external_tooth(
            &self.mesh.driver,
            &self.driver_coefficients,
            point.load_angle[0],
            crack,
        );
        let (driven, driven_foundation) = match &self.driven_coefficients {
            Some(c) => self.external_tooth(&self.mesh.driven, c, point.load_angle[1], None),
            None => (
                ring::ring_tooth_compliance(
                    &self.mesh.driven,
                    point.radius[1],
                    point.load_angle[1],
                    &self.elastic,
                    &self.quadrature,
                ),
                0.0,
            ),
        };
        PairCompliance {
            hertz: 1.0 / self.hertz,
            driver,
            driver_foundation,
            driven,
            driven_foundation,
        }
    }

    /// Pair stiffness k_t [N/m] at position `s` [m] (eq. (7), or (13) with the cracked driver tooth).
    pub fn pair_stiffness(&self, s: f64, driver_cracked: bool) -> f64 {
        self.pair(s, driver_cracked).stiffness()
    }

    /// Whether the driver tooth of `pair` is the cracked tooth (tooth 0, entering at phase 0 mod z_driver).
    pub fn is_cracked(&self, pair: &ContactPair) -> bool {
        self.crack.is_some()
            && pair
                .entry_cycle
                .rem_euclid(i64::from(self.mesh.driver.teeth))
                == 0
    }

    /// Mesh period in cycles: 1 healthy, z_driver with a crack (one driver revolution).
    pub fn period_cycles(&self) -> usize {
        if self.crack.is_some() {
            self.mesh.driver.teeth as usize
        } else {
            1
        }
    }

    /// The pairs in contact at mesh phase `phase_cycles` and their stiffnesses.
    pub fn at_phase(&self, phase_cycles: f64) -> MeshState {
        let mut state = MeshState {
            count: 0,
            pairs: [None; 3],
        };
        for pair in self.mesh.pairs_at_phase(phase_cycles).take(3) {
            let cracked = self.is_cracked(&pair);
            state.pairs[state.count] = Some(PairState {
                pair,
                cracked,
                stiffness: self.pair_stiffness(pair.point.s, cracked),
            });
            state.count += 1;
        }
        state
    }

    /// Mesh stiffness k_t(φ) = Σ_y k_t,y [N/m] at mesh phase φ [cycles] (eqs (7), (8), (13), (14)).
    pub fn mesh_stiffness(&self, phase_cycles: f64) -> f64 {
        self.at_phase(phase_cycles).total()
    }

    /// The mesh stiffness over one period (`period_cycles()` cycles) at `points_per_cycle` equally spaced
    /// phases φ_i = i / points_per_cycle [N/m]. Healthy pair stiffnesses are computed once per position and
    /// reused in every cycle; only the cracked tooth's pairs are recomputed.
    pub fn sample_period(&self, points_per_cycle: usize) -> Vec<f64> {
        let n = points_per_cycle.max(1);
        let healthy_mesh = self.healthy();
        let healthy: Vec<MeshState> = (0..n)
            .map(|i| healthy_mesh.at_phase(i as f64 / n as f64))
            .collect();
        let cycles = self.period_cycles();
        let mut out = Vec::with_capacity(n * cycles);
        for c in 0..cycles {
            for state in &healthy {
                let mut total = 0.0;
                for p in state.iter() {
                    // Entry cycle of this pair when the current cycle is c.
                    let pair = ContactPair {
                        entry_cycle: p.pair.entry_cycle + c as i64,
                        ..p.pair
                    };
                    total += if self.is_cracked(&pair) {
                        self.pair_stiffness(pair.point.s, true)
                    } else {
                        p.stiffness
                    };
                }
                out.push(total);
            }
        }
        out
    }
}

/// Stiffness models of the four meshes of the train.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainStiffness {
    /// Stage I (carries the crack of `params.crack`).
    pub stage_i: MeshStiffness,
    /// Stage II.
    pub stage_ii: MeshStiffness,
    /// Sun–planet.
    pub sun_planet: MeshStiffness,
    /// Planet–ring (internal).
    pub ring_planet: MeshStiffness,
}

impl TrainStiffness {
    /// The four mesh stiffness models of `params`.
    pub fn new(params: &ValidParams) -> Result<Self, ParamError> {
        let geometry = params.geometry();
        let elastic = Elastic::from(&params.material);
        let convention = params.options.foundation;
        let crack = params
            .crack
            .map(|c| CrackedTooth::new(&geometry.stage_i.driver, c))
            .transpose()?;
        let make =
            |mesh: &MeshGeometry, crack| MeshStiffness::new(*mesh, elastic, convention, crack);
        Ok(Self {
            stage_i: make(&geometry.stage_i, crack),
            stage_ii: make(&geometry.stage_ii, None),
            sun_planet: make(&geometry.sun_planet, None),
            ring_planet: make(&geometry.ring_planet, None),
        })
    }

    /// The four meshes in the order I, II, s–p, r–p.
    pub fn meshes(&self) -> [&MeshStiffness; 4] {
        [
            &self.stage_i,
            &self.stage_ii,
            &self.sun_planet,
            &self.ring_planet,
        ]
    }
}
