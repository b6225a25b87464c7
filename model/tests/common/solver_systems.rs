//! Test systems shared by the solver tests: a dead-zone oscillator with its exact solution (events) and a
//! right-hand side that switches at a declared step boundary.

use std::f64::consts::PI;

use geartrain::solver::{Side, Stats, System};
use nalgebra::SVector;

type V2 = SVector<f64, 2>;

/// y'' = −f(y) with a dead zone |y| ≤ 0.5 (a backlash kink): event location on y = ±0.5 removes rejections.
pub struct DeadZone;

impl System<2> for DeadZone {
    fn rhs(&self, _t: f64, y: &V2, dy: &mut V2) {
        let f = if y[0] > 0.5 {
            y[0] - 0.5
        } else if y[0] < -0.5 {
            y[0] + 0.5
        } else {
            0.0
        };
        dy[0] = y[1];
        dy[1] = -100.0 * f;
    }
    fn n_events(&self) -> usize {
        2
    }
    fn events(&self, _t: f64, y: &V2, g: &mut [f64]) {
        g[0] = y[0] - 0.5;
        g[1] = y[0] + 0.5;
    }
}

/// Exact solution of [`DeadZone`] from y(0) = (1.5, 0): contact arcs of ω = 10 about ±0.5 (amplitude 1, a
/// quarter period π/20 from rest to the zone edge) and free flights across the zone at speed 10 (0.1 each).
pub fn dead_zone_exact(t: f64) -> V2 {
    let quarter = PI / 20.0;
    let period = 4.0 * quarter + 0.2;
    let s = t.rem_euclid(period);
    let arc = |tau: f64| (tau.sin(), tau.cos()); // phase of the contact oscillation
    if s < quarter {
        let (sn, cs) = arc(10.0 * s);
        V2::new(0.5 + cs, -10.0 * sn)
    } else if s < quarter + 0.1 {
        V2::new(0.5 - 10.0 * (s - quarter), -10.0)
    } else if s < 3.0 * quarter + 0.1 {
        let (sn, cs) = arc(10.0 * (s - quarter - 0.1));
        V2::new(-0.5 - sn, -10.0 * cs)
    } else if s < 3.0 * quarter + 0.2 {
        V2::new(-0.5 + 10.0 * (s - 3.0 * quarter - 0.1), 10.0)
    } else {
        let (sn, cs) = arc(10.0 * (s - 3.0 * quarter - 0.2));
        V2::new(0.5 + sn, 10.0 * cs)
    }
}

/// y' = +1 before t = 1 and −1 after: a discontinuous right-hand side with a declared step boundary at t = 1.
pub struct SwitchAtOne;

impl System<1> for SwitchAtOne {
    fn rhs(&self, t: f64, _y: &SVector<f64, 1>, dy: &mut SVector<f64, 1>) {
        dy[0] = if t < 1.0 { 1.0 } else { -1.0 };
    }
    fn rhs_on_boundary(&self, _t: f64, _y: &SVector<f64, 1>, dy: &mut SVector<f64, 1>, side: Side) {
        dy[0] = if side == Side::Before { 1.0 } else { -1.0 };
    }
    fn next_boundary(&self, t: f64, _y: &SVector<f64, 1>) -> Option<f64> {
        (t < 1.0).then_some(1.0)
    }
}

/// What integrating [`SwitchAtOne`] from y(0) = 0 to t = 2 must give: y(2) = 0 with one step ending on the
/// boundary and none rejected.
pub fn assert_switch_at_one(y_end: f64, stats: &Stats) {
    assert!(y_end.abs() < 1e-13, "y(2) = {y_end:e}");
    assert_eq!(stats.n_rejected, 0);
    assert_eq!(stats.n_boundaries, 1);
}
