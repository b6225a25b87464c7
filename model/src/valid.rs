//! The validated parameter set: one constructor checks a parameter set once — every field's range
//! ([`GearTrainParams::check_fields`]), then the crack against the tooth and the meshes on the geometry — and
//! keeps the geometry it built. The geometry, the stiffness, the tables, the dynamics and the co-simulation take a
//! [`ValidParams`] and check nothing again.

use crate::geometry::TrainGeometry;
use crate::params::{GearTrainParams, ParamError};
use std::ops::Deref;

/// A parameter set that passed every check, with its geometry. Read the parameters through `Deref`; to change
/// one, take them out ([`ValidParams::into_params`]) and validate again.
#[derive(Debug, Clone, PartialEq)]
pub struct ValidParams {
    params: GearTrainParams,
    geometry: TrainGeometry,
}

impl ValidParams {
    /// Checks `params` in file order and returns the first violation: the fields, the crack tip
    /// (h_c ≥ 0, MODEL.md §4.3), then the meshes (contact ratio, undercut, pointed teeth).
    pub fn new(params: GearTrainParams) -> Result<Self, ParamError> {
        params.check_fields()?;
        let geometry = TrainGeometry::build(&params);
        if let Some(crack) = params.crack {
            geometry.stage_i.driver.crack_tip_distance(crack)?;
        }
        geometry.check_meshes()?;
        Ok(ValidParams { params, geometry })
    }

    /// The parameters.
    pub fn params(&self) -> &GearTrainParams {
        &self.params
    }

    /// The geometry of the train.
    pub fn geometry(&self) -> &TrainGeometry {
        &self.geometry
    }

    /// The parameters, to change and validate again.
    pub fn into_params(self) -> GearTrainParams {
        self.params
    }
}

impl Deref for ValidParams {
    type Target = GearTrainParams;

    fn deref(&self) -> &GearTrainParams {
        &self.params
    }
}
