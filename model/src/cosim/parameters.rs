//! The parameter set of a co-simulation: the base set (the paper case or a file) with the configuration's overrides
//! applied, and the values in use as a getter reports them.

use super::CoSimError;
use super::values::{Configuration, DEFAULT_MU_CONSTANT, ParameterValues};
use crate::params::{CarrierFriction, Coupling, GearTrainParams, ThermalMode};

/// The parameter set a configuration describes, before the crack input is applied.
pub(super) fn base_parameters(
    configuration: &Configuration,
) -> Result<GearTrainParams, CoSimError> {
    let mut p = match &configuration.params_file {
        Some(path) => GearTrainParams::load(path)?,
        None => GearTrainParams::default(),
    };
    let o = &configuration.overrides;
    let base = p.options.clone();
    let flash = o.flash.unwrap_or(base.thermal_mode != ThermalMode::Off);
    p.options.thermal_mode = o
        .thermal_mode
        .unwrap_or(base.thermal_mode)
        .with_flash(flash);
    let base_mu = base.friction.constant_mu().unwrap_or(DEFAULT_MU_CONSTANT);
    let law = o.friction.unwrap_or(base.friction.kind());
    p.options.friction = law.with_mu(o.mu_constant.unwrap_or(base_mu));
    if let Some(xi) = o.damping_ratio {
        p.operating.damping_ratio = xi;
    }
    // A drivetrain component must not create energy: without the carrier term the planetary friction produces
    // ≈ 9 W at the rig's operating point, an efficiency of 1.005 (MODEL.md §12 item 1, §14.6).
    if configuration.ports.coupling != Coupling::Prescribed {
        p.options.carrier_friction = CarrierFriction::Consistent;
    }
    for j in 0..4 {
        if let Some(b) = o.half_backlash[j] {
            p.operating.half_backlash[j] = b;
        }
        if let Some(e) = o.te_amplitude[j] {
            p.operating.te_amplitude[j] = e;
        }
    }
    Ok(p)
}

/// The values of `p` as a getter reports them.
pub(super) fn parameter_values(p: &GearTrainParams) -> ParameterValues {
    let mode = p.options.thermal_mode;
    let friction = p.options.friction;
    ParameterValues {
        flash: mode != ThermalMode::Off,
        thermal_mode: mode.with_flash(true),
        friction: friction.kind(),
        mu_constant: friction.constant_mu().unwrap_or(DEFAULT_MU_CONSTANT),
        damping_ratio: p.operating.damping_ratio,
        half_backlash: p.operating.half_backlash,
        te_amplitude: p.operating.te_amplitude,
    }
}
