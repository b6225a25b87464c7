//! The tribology and thermal state of one tooth pair at one line-of-action position and load
//! (MODEL.md §4.4–§4.6): friction, Hertz band, flash and contact temperature, thermal deformation, flash stiffness.

use crate::geometry::{ContactPoint, GearGeometry, MeshGeometry, MeshKind};
use crate::params::{CombinationLaw, FrictionModel, GearTrainParams, ThermalMode};
use crate::thermal::{
    self, BaseCircleSign, FlankThermal, base_circle_deformation, flash_stiffness,
    profile_deformation, tooth_thickness_at_radius,
};
use crate::tribology::{
    BenedictKelley, FrictionLaw, SurfaceHeat, SurfaceVelocities, contact_compliance,
    effective_radius, flash_temperature, hertz_half_width,
};

/// Everything needed to evaluate one contact of one mesh at the nominal operating point (A18).
#[derive(Debug, Clone)]
pub struct ContactModel {
    /// The mesh geometry (positions, radii, pressure angles).
    pub mesh: MeshGeometry,
    /// Driver and driven speeds in the frame where the mesh's axes are fixed [rad/s].
    pub omega: [f64; 2],
    /// Face width carrying the load [m].
    pub face_width: f64,
    /// Friction law with its lubricant data.
    pub friction: FrictionLaw,
    /// Temperature-rise coefficient ϖ of eq. (15) [-].
    pub flash_coefficient: f64,
    /// Hertz half-width coefficient ψ of eq. (20) [-].
    pub half_width_coefficient: f64,
    /// (1 − χ₁²)/E₁ + (1 − χ₂²)/E₂ [1/Pa].
    pub compliance: f64,
    /// Thermal properties of the two flanks.
    pub heat: [SurfaceHeat; 2],
    /// Linear expansion coefficient λ_g [1/°C].
    pub expansion: f64,
    /// Thermal deformation mode of eq. (21).
    pub thermal_mode: ThermalMode,
    /// Calibration factor κ_th [-].
    pub kappa: f64,
    /// Bulk temperature T_B [°C].
    pub bulk_temperature: f64,
    /// Initial surface temperature T_0 [°C].
    pub initial_temperature: f64,
    /// Base-circle deformations o_g of driver and driven [m] (used by mode M3).
    pub base_deformation: [f64; 2],
    /// k_t / k_flash combination law.
    pub combination: CombinationLaw,
}

/// State of one tooth pair in contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairContact {
    /// Normal load f_n of the pair [N].
    pub load: f64,
    /// Driver and driven surface velocities [m/s].
    pub velocities: SurfaceVelocities,
    /// Friction coefficient μ [-].
    pub mu: f64,
    /// Friction direction λ: +1 approach, −1 recess [-].
    pub lambda: f64,
    /// Hertz half-width B [m].
    pub half_width: f64,
    /// Blok flash temperature T_F [°C].
    pub flash_temperature: f64,
    /// Contact temperature T_C = T_F + T_B [°C].
    pub contact_temperature: f64,
    /// Thermal profile deformations ε₁, ε₂ along the line of action [m].
    pub deformation: [f64; 2],
    /// Flash-temperature stiffness k_flash [N/m] (infinite without thermal deformation).
    pub k_flash: f64,
    /// Resultant pair stiffness k_sum [N/m].
    pub k_sum: f64,
}

/// Friction law of the parameter set.
pub fn friction_law(params: &GearTrainParams) -> FrictionLaw {
    let lub = &params.lubricant;
    match params.options.friction {
        FrictionModel::BenedictKelley => FrictionLaw::BenedictKelley(BenedictKelley {
            viscosity: lub.viscosity,
            roughness: lub.roughness,
            roughness_unit: lub.roughness_unit,
            mu_max: lub.mu_max,
            sliding_velocity_min: lub.sliding_speed_min,
        }),
        FrictionModel::Constant(mu) => FrictionLaw::Constant(mu),
        FrictionModel::Off => FrictionLaw::Off,
    }
}

/// Base-circle deformation o_g of one gear at the Table 1 temperatures ("−" reading, A6) [m].
pub fn gear_base_deformation(params: &GearTrainParams, gear: &GearGeometry) -> f64 {
    let op = &params.operating;
    base_circle_deformation(
        params.material.expansion_coefficient,
        gear.base_radius,
        gear.bore_radius,
        params.material.poisson_ratio,
        [op.shaft_temperature, op.base_circle_temperature],
        BaseCircleSign::Minus,
    )
}

impl ContactModel {
    /// The contact model of `mesh` at driver / driven speeds `omega` [rad/s].
    pub fn new(params: &GearTrainParams, mesh: &MeshGeometry, omega: [f64; 2]) -> Self {
        let m = &params.material;
        let heat = SurfaceHeat {
            conductivity: m.thermal_conductivity,
            density: m.density,
            specific_heat: m.specific_heat,
        };
        ContactModel {
            mesh: *mesh,
            omega,
            face_width: mesh.driver.face_width.min(mesh.driven.face_width),
            friction: friction_law(params),
            flash_coefficient: params.lubricant.flash_coefficient,
            half_width_coefficient: params.lubricant.half_width_coefficient,
            compliance: contact_compliance(
                m.elastic_modulus,
                m.poisson_ratio,
                m.elastic_modulus,
                m.poisson_ratio,
            ),
            heat: [heat, heat],
            expansion: m.expansion_coefficient,
            thermal_mode: params.options.thermal_mode,
            kappa: params.options.kappa_th,
            bulk_temperature: params.operating.bulk_temperature,
            initial_temperature: params.operating.initial_surface_temperature,
            base_deformation: [
                gear_base_deformation(params, &mesh.driver),
                gear_base_deformation(params, &mesh.driven),
            ],
            combination: params.options.combination,
        }
    }

    /// `true` for the planet–ring mesh (concave ring flank, "+" tooth-thickness bracket).
    fn internal(&self) -> bool {
        self.mesh.kind == MeshKind::Internal
    }

    /// Thermal deformation ε_g of flank `g` (0 driver, 1 driven) at `point` for contact temperature rise
    /// data `flash` [°C], eq. (21).
    fn flank_deformation(&self, point: &ContactPoint, g: usize, flash: f64) -> f64 {
        let (temperature_rise, base) = match self.thermal_mode {
            ThermalMode::Off => return 0.0,
            ThermalMode::M1 => (flash, 0.0),
            ThermalMode::M2 => (
                self.bulk_temperature + flash - self.initial_temperature,
                0.0,
            ),
            ThermalMode::M3 => (
                self.bulk_temperature + flash - self.initial_temperature,
                self.base_deformation[g],
            ),
        };
        let gear = if g == 0 {
            &self.mesh.driver
        } else {
            &self.mesh.driven
        };
        let internal = g == 1 && self.internal();
        let thickness = tooth_thickness_at_radius(
            std::f64::consts::PI * gear.module / 2.0,
            gear.pitch_radius,
            gear.base_radius,
            point.radius[g],
            gear.pressure_angle,
            internal,
        );
        let flank = FlankThermal {
            expansion: self.expansion,
            temperature_rise,
            thickness,
            pressure_angle: point.pressure_angle[g],
            base_deformation: base,
        };
        profile_deformation(self.kappa, &flank)
    }

    /// State of a pair at `point` carrying `load` f_n [N] with potential-energy stiffness `k_t` [N/m].
    pub fn evaluate(&self, point: &ContactPoint, load: f64, k_t: f64) -> PairContact {
        let load_per_width = load / self.face_width;
        let velocities = SurfaceVelocities {
            driver: self.omega[0] * point.rho[0],
            driven: self.omega[1] * point.rho[1],
        };
        let mu = self.friction.coefficient(
            load_per_width,
            velocities.sliding(),
            velocities.entraining(),
        );
        let radius = effective_radius(point.rho[0], point.rho[1], self.internal());
        let half_width = hertz_half_width(
            self.half_width_coefficient,
            load_per_width,
            radius,
            self.compliance,
        );
        let t_flash = flash_temperature(
            self.flash_coefficient,
            mu,
            load_per_width,
            velocities,
            self.heat,
            half_width,
        );
        let deformation = [
            self.flank_deformation(point, 0, t_flash),
            self.flank_deformation(point, 1, t_flash),
        ];
        let k_flash = flash_stiffness(load, deformation);
        PairContact {
            load,
            velocities,
            mu,
            lambda: crate::tribology::friction_direction(point.s, self.mesh.s_pitch),
            half_width,
            flash_temperature: t_flash,
            contact_temperature: t_flash + self.bulk_temperature,
            deformation,
            k_flash,
            k_sum: thermal::combine_pair_stiffness(self.combination, k_t, k_flash),
        }
    }
}
