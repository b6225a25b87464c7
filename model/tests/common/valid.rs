//! The validated parameter set of a test's parameters (every test, bench and example that builds tables or a
//! model from a parameter set it knows to be valid).

use geartrain::params::GearTrainParams;
use geartrain::valid::ValidParams;

/// `params` validated; panics with the violation when they are not valid.
pub fn valid(params: &GearTrainParams) -> ValidParams {
    ValidParams::new(params.clone()).unwrap_or_else(|e| panic!("invalid parameters: {e}"))
}
