//! Analysis of time series from the model: pure functions, no I/O.
//!
//! * [`spectrum`]: amplitude spectra (Hann window, Hz and orders of f_I) and the lines of MODEL.md §5 step 5;
//! * [`poincare`]: sections at exact multiples of a section period from an interpolant;
//! * [`section_shape`]: the second labelling, what the Poincaré map looks like (dots, curves, scattered);
//! * [`classify`]: the motion classifier (periodic-n, quasi-periodic, 2T-quasi-periodic, chaotic);
//! * [`lyapunov`]: the largest Lyapunov exponent from a perturbed twin trajectory;
//! * [`sweep`]: parallel bifurcation sweeps with warm-start continuation, streamed to a sink;
//! * [`sweep_setting`]: continuation up, down, or every point from its static solution;
//! * [`intervals`]: regime intervals and their comparison with MODEL.md §7;
//! * [`crack_detection`]: the crack-detection study (healthy bands, crack sweeps, detection lengths per sensor);
//! * [`diagnostics`]: order tracking, time-synchronous averaging and the gear condition indicators (FM0, FM4, NA4 …);
//! * [`cases`]: the paper cases A, B, C as parameter sets;
//! * [`observations`]: the paper's single-point observations of Figs 7 and 12;
//! * [`operating_point`]: one Ω point of any forced system: section, locked test, Lyapunov, regime.

pub mod cases;
pub mod classify;
pub mod crack_detection;
pub mod diagnostics;
pub mod gear_point;
pub mod gear_sweep;
pub mod intervals;
pub mod lyapunov;
pub mod observations;
pub mod operating_point;
pub mod poincare;
pub mod section_shape;
pub mod spectrum;
pub mod sweep;
pub mod sweep_setting;
