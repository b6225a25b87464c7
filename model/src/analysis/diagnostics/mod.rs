//! Fault diagnosis on the model's signals: the processing chain a gear-monitoring system runs on a measured
//! vibration or speed signal, and the standard condition indicators (MODEL.md §15).
//!
//! signal + shaft angle → [`resample::resample_by_angle`] (order tracking, any speed profile) →
//! [`tsa::synchronous_average`] (whole revolutions of the chosen shaft) → [`gear_signals::gear_signals`]
//! (regular, residual, difference) → [`indicators::condition_indicators`] (FM0, FM4, NA4, NB4, M6A, M8A, ER, SL,
//! SLF, SER), with NA4 and NB4 against a [`baseline::HealthyBaseline`]; [`band`] turns healthy scatter into a band
//! and a crack sweep into a detection length; [`noise`] is the seeded measurement-noise source; [`speed_ripple`] turns an angular
//! acceleration into the speed fluctuation an encoder reads.

pub mod band;
pub mod baseline;
pub mod error;
pub mod gear_signals;
pub mod indicators;
pub mod moments;
pub mod noise;
pub mod order_spectrum;
pub mod resample;
pub mod speed_ripple;
pub mod tsa;

#[cfg(test)]
mod tests;

pub use band::{ScatterBand, detection_length, sustained_detection_length};
pub use baseline::HealthyBaseline;
pub use error::DiagnosticsError;
pub use gear_signals::{GearSignals, MeshOrders, gear_signals};
pub use indicators::{
    ConditionIndicators, INDICATOR_NAMES, IndicatorSettings, condition_indicators,
};
pub use noise::GaussianNoise;
pub use order_spectrum::OrderSpectrum;
pub use resample::{AngularSignal, resample_by_angle};
pub use speed_ripple::speed_ripple;
pub use tsa::{SynchronousAverage, synchronous_average};
