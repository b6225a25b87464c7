//! Step boundaries that follow a phase integrated in the state (the mesh kinks of the gear train): the solver
//! must end its steps where the integrated phase has its kink, not at a boundary time computed many steps
//! before, which the round-off of the phase and of t has moved since.

use geartrain::analysis::cases::case_params;
use geartrain::analysis::classify::Regime;
use geartrain::analysis::gear_point::{GearPoint, STATE};
use geartrain::analysis::intervals::ReferenceCase;
use geartrain::params::GearTrainParams;
use geartrain::solver::{DormandPrince, NoObserver, Side, SolverParams, System};
use nalgebra::SVector;
#[path = "common/valid.rs"]
mod valid_params;
use valid_params::valid;

type V3 = SVector<f64, 3>;

/// A forced, damped oscillator u'' + 0.05 u' + u = F(φ) whose force jumps between 1 and 10 every half cycle of
/// a phase φ' = rate carried in the state (y = [φ, u, u']), like a mesh stiffness at a contact change.
struct HalfCycleForce {
    rate: f64,
}

/// Phase distance [half cycles] within which a one-sided limit takes the side it names (as the model's lookup
/// tolerance does).
const SIDE_TOL: f64 = 2.9e-11;
/// Kinks nearer than this [cycles] ahead count as the current position (as the model's KINK_TOL).
const KINK_TOL: f64 = 1e-9;

impl HalfCycleForce {
    fn force(&self, phi: f64, side: Option<Side>) -> f64 {
        let half_cycles = 2.0 * (phi - phi.floor());
        let nearest_kink = half_cycles.round();
        let x = match side {
            Some(Side::Before) if (half_cycles - nearest_kink).abs() < SIDE_TOL => {
                nearest_kink - 0.5
            }
            Some(Side::After) if (half_cycles - nearest_kink).abs() < SIDE_TOL => {
                nearest_kink + 0.5
            }
            _ => half_cycles,
        };
        if x.rem_euclid(2.0) < 1.0 { 1.0 } else { 10.0 }
    }

    fn eval(&self, y: &V3, dy: &mut V3, side: Option<Side>) {
        dy[0] = self.rate;
        dy[1] = y[2];
        dy[2] = -y[1] - 0.05 * y[2] + self.force(y[0], side);
    }
}

impl System<3> for HalfCycleForce {
    fn rhs(&self, _t: f64, y: &V3, dy: &mut V3) {
        self.eval(y, dy, None)
    }
    fn rhs_on_boundary(&self, _t: f64, y: &V3, dy: &mut V3, side: Side) {
        self.eval(y, dy, Some(side))
    }
    /// The next half-cycle kink of the integrated phase, converted to a time (the gear model's recipe).
    fn next_boundary(&self, t: f64, y: &V3) -> Option<f64> {
        let frac = y[0] - y[0].floor();
        let next = [0.5, 1.0, 1.5].into_iter().find(|k| *k > frac + KINK_TOL)?;
        Some(t + (next - frac) / self.rate)
    }
}

/// At τ ≈ 2e4 with a phase of ≈ 1.4e4 cycles and the gear train's step cap, the phase and t drift apart by
/// ~1e-9 between two boundaries. Ending steps on a boundary time computed at the previous kink put them past the
/// phase's kink: 783 rejected steps over these 114 kinks (the steps onto each kink failed until plain steps had
/// crept over it). Asked again before each step onto it, every kink is met exactly: no step is rejected.
#[test]
fn steps_end_on_the_kink_of_the_integrated_phase() {
    let system = HalfCycleForce {
        rate: 0.18 / std::f64::consts::TAU,
    };
    let params = SolverParams {
        h_max: Some(0.0405),
        ..SolverParams::default()
    };
    let (t0, span) = (2.0e4, 2.0e3);
    let mut solver = DormandPrince::new(params, t0, V3::new(14000.0, 0.0, 0.0)).unwrap();
    solver
        .advance_to(&system, t0 + span, &mut NoObserver)
        .unwrap();
    let stats = solver.stats();
    // 2000 τ · rate / (1/2 cycle) = 114.6 half cycles
    assert_eq!(stats.n_boundaries, 114);
    assert_eq!(
        stats.n_rejected, 0,
        "steps onto the kinks were rejected: {stats:?}"
    );
}

/// The start state of Ω_I = 0.18 in the case-B sweep Ω_I = 0.01, 0.02, … (the final state of Ω_I = 0.17 after
/// warm-started runs from the static solution at 0.01): 10 displacements, 10 velocities, the stage-I phase.
const CASE_B_START_0_18: [f64; STATE] = [
    1.2198590134494027,
    1.5389273385697066,
    1.1469462918798328,
    1.1469462918798328,
    1.1469462918798328,
    1.1469462918798328,
    0.8491201838520881,
    0.8491201838520881,
    0.8491201838520881,
    0.8491201838520881,
    -0.01606585160522562,
    -0.02375567165663744,
    -0.0028395698703119923,
    -0.0028395698703119923,
    -0.0028395698703119923,
    -0.0028395698703119923,
    -0.0007582383842841625,
    -0.0007582383842841625,
    -0.0007582383842841625,
    -0.0007582383842841625,
    13600.000000057587,
];

/// The sweep point that stopped with "step size underflow at t = 2.194128202271607e4: h = 1.455e-11": the
/// cached s–p / r–p kink time lay 4 ulps ahead of t after the integrated phase had already passed the kink.
/// Its neighbours are periodic-1, and so is this point now. (The jump tables' one-sided limits, which snap onto
/// a jump within the kink tolerance, also keep this trajectory clear of the stale time; the test above is the
/// one that needs the solver's fresh boundary.)
#[test]
fn case_b_point_0_18_runs_through() {
    let params = case_params(&GearTrainParams::default(), ReferenceCase::B);
    let point = GearPoint::new(&valid(&params)).unwrap();
    // the sweep's value: 0.01 + 17 · 0.01
    let omega = 0.01 + 17.0 * 0.01;
    let start = SVector::<f64, STATE>::from_column_slice(&CASE_B_START_0_18);
    let run = point
        .run(omega, &start, &GearPoint::paper_settings(omega))
        .unwrap();
    assert!(run.divergence.is_none(), "{:?}", run.divergence);
    assert_eq!(run.regime, Regime::Periodic(1));
}
