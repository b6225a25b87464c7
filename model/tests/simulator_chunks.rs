//! `Simulator::advance_to` in many short calls, as the FMU makes them (end times t_k = k·Δt of the master at
//! Δt = 1e-4 s, τ = ω_e t), against one long call over the same interval.

use geartrain::dynamics::{Inputs, Simulator, default_solver_params};
use geartrain::params::GearTrainParams;
#[path = "common/valid.rs"]
mod valid_params;
use valid_params::valid;

/// Communication step of the FMU runs [s].
const DT: f64 = 1e-4;

/// The paper case at Ω_I = `omega` from the static solution at τ = 0.
fn paper_case(omega: f64) -> Simulator<21> {
    let params = GearTrainParams::default();
    let mut sim = Simulator::<21>::new(&valid(&params), omega, default_solver_params()).unwrap();
    sim.set_inputs(Inputs {
        omega,
        input_torque: 6.5,
        output_torque: 265.0,
    })
    .unwrap();
    let start = sim.static_solution().unwrap();
    sim.reset(0.0, start.state).unwrap();
    sim
}

/// RMS of u_I over the samples taken after `from` τ.
fn rms(samples: &[(f64, f64)], from: f64) -> f64 {
    let tail: Vec<f64> = samples.iter().filter(|s| s.0 > from).map(|s| s.1).collect();
    (tail.iter().map(|u| u * u).sum::<f64>() / tail.len() as f64).sqrt()
}

#[test]
fn chunked_run_at_omega_1_5_completes_and_matches_one_call() {
    // Ω_I = 1.5, 1 s in 10 000 calls: this sequence of end times once stopped with a step-size underflow at
    // τ ≈ 3016 (t ≈ 0.82 s): a step redone onto a backlash root estimated from a failed trial ended 6e-12 short
    // of the accurate root, and the next step tried to end on that root, a step below the round-off of τ.
    let omega = 1.5;
    let mut chunked = paper_case(omega);
    let omega_e = chunked.model().constants().omega_e;
    let steps = 10_000;
    let check = 100; // t = 0.01 s
    let mut early = None;
    let mut chunked_samples = Vec::with_capacity(steps);
    for k in 1..=steps {
        let tau_end = omega_e * (k as f64 * DT);
        if let Err(e) = chunked.advance_to(tau_end) {
            panic!("call {k} to tau = {tau_end}: {e}");
        }
        assert_eq!(chunked.tau(), tau_end, "call {k} lands exactly on its end");
        chunked_samples.push((tau_end, chunked.state()[0]));
        if k == check {
            early = Some(*chunked.state());
        }
    }
    let tau_end = omega_e * (steps as f64 * DT);
    assert!(
        tau_end > 3016.5,
        "the run covers the interval that failed (tau = {tau_end})"
    );

    let mut one_call = paper_case(omega);
    one_call.advance_to(omega_e * (check as f64 * DT)).unwrap();
    // Over a short horizon the two step sequences (rtol 1e-6) give the same trajectory; the backlash impacts
    // amplify the differences (≈ 1e-4 of |u| at 10 ms, O(1) after 50 ms), so beyond that only statistics agree.
    let (a, b) = (early.unwrap(), *one_call.state());
    let diff = (a - b).rows(0, 10).amax();
    let scale = b.rows(0, 10).amax();
    assert!(
        diff <= 1e-3 * scale,
        "t = 10 ms: |du| = {diff:e} vs |u| = {scale:e}"
    );

    let mut one_call_samples = Vec::with_capacity(steps);
    one_call
        .advance_sampled(tau_end, 0.0, omega_e * DT, |tau, y| {
            one_call_samples.push((tau, y[0]))
        })
        .unwrap();
    assert_eq!(one_call.tau(), tau_end);
    assert!(
        (chunked.state()[20] - one_call.state()[20]).abs() < 1e-9,
        "mesh phase at the end"
    );
    // The second half (MODEL.md §5: the first half is the transient): RMS of u_I agrees within 5 %.
    let from = 0.5 * tau_end;
    let (r_chunked, r_one) = (rms(&chunked_samples, from), rms(&one_call_samples, from));
    assert!(
        (r_chunked - r_one).abs() <= 0.05 * r_one,
        "RMS u_I over the second half: chunked {r_chunked}, one call {r_one}"
    );
}

#[test]
fn chunked_runs_at_other_omegas_complete() {
    // The neighbours of Ω = 1.5 in the FMU runs: 1 s in 10 000 calls each.
    for omega in [1.0, 1.2, 1.8] {
        let mut sim = paper_case(omega);
        let omega_e = sim.model().constants().omega_e;
        for k in 1..=10_000 {
            let tau_end = omega_e * (k as f64 * DT);
            if let Err(e) = sim.advance_to(tau_end) {
                panic!("Omega = {omega}, call {k} to tau = {tau_end}: {e}");
            }
        }
    }
}
