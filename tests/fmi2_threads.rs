//! No global state: 8 instances stepping at the same time on 8 threads give exactly the trajectories of the same 8
//! cases run one after the other.

#[path = "../fmi/testing/abi.rs"]
mod fmi2_support;
use geartrain_fmu::fmi2 as fmu_under_test;

use fmi2_support::{Fmu, trajectory, vr};
use geartrain_fmu::fmi2::sys::fmi2Status;

/// Case k: its own excitation frequency and load, so that a mix-up between instances would show.
fn run_case(k: usize) -> Vec<Vec<u64>> {
    let fmu = Fmu::new(&format!("case {k}"));
    assert_eq!(fmu.setup(None, 0.0, None), fmi2Status::fmi2OK);
    assert_eq!(fmu.enter(), fmi2Status::fmi2OK);
    assert_eq!(
        fmu.set_real(
            &[vr("Omega"), vr("T_in")],
            &[0.6 + 0.15 * k as f64, 5.0 + k as f64]
        ),
        fmi2Status::fmi2OK
    );
    assert_eq!(fmu.exit(), fmi2Status::fmi2OK, "{:?}", fmu.log());
    trajectory(&fmu, 0.0, 2e-4, 25)
}

#[test]
fn eight_instances_on_eight_threads_equal_a_serial_run() {
    let serial: Vec<_> = (0..8).map(run_case).collect();
    let parallel: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..8).map(|k| s.spawn(move || run_case(k))).collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("no panic"))
            .collect()
    });
    for k in 0..8 {
        assert_eq!(serial[k], parallel[k], "case {k}");
    }
    // The cases really differ from each other.
    assert_ne!(serial[0], serial[1]);
}

/// The crack length of case `k` at stage `j` [m]: twelve different cracks over the eight cases, more than the
/// process-wide table cache holds (8), so that tables are built, shared and evicted while other threads use them.
fn crack(k: usize, j: usize) -> f64 {
    1e-4 * (1 + (2 * k + j) % 12) as f64
}

/// Case k up to step `split`, with the crack of stage 0 set at step 5 (a table rebuild inside the run).
fn first_part(k: usize, split: usize) -> (Fmu, Vec<Vec<u64>>) {
    let fmu = Fmu::new(&format!("cracked case {k}"));
    assert_eq!(fmu.setup(None, 0.0, None), fmi2Status::fmi2OK);
    assert_eq!(fmu.enter(), fmi2Status::fmi2OK);
    assert_eq!(
        fmu.set_real(&[vr("Omega")], &[0.7 + 0.1 * k as f64]),
        fmi2Status::fmi2OK
    );
    assert_eq!(fmu.exit(), fmi2Status::fmi2OK, "{:?}", fmu.log());
    let mut rows = trajectory(&fmu, 0.0, H, 5);
    assert_eq!(
        fmu.set_real(&[vr("crack.length")], &[crack(k, 0)]),
        fmi2Status::fmi2OK
    );
    rows.extend(trajectory(&fmu, 5.0 * H, H, split - 5));
    (fmu, rows)
}

/// The rest of case k from step `split` on, with the crack of stage 1 set after 5 more steps.
fn second_part(fmu: &Fmu, k: usize, split: usize) -> Vec<Vec<u64>> {
    let t = split as f64 * H;
    let mut rows = trajectory(fmu, t, H, 5);
    assert_eq!(
        fmu.set_real(&[vr("crack.length")], &[crack(k, 1)]),
        fmi2Status::fmi2OK
    );
    rows.extend(trajectory(fmu, t + 5.0 * H, H, 5));
    rows
}

const H: f64 = 1e-4;
const SPLIT: usize = 10;

/// Eight threads start together (cold table cache for their cracks), each runs the first part of its case,
/// serializes the FMU state and hands the blob to the next thread, which continues that case in a fresh instance.
/// Every case must equal the same case run without interruption on one thread, bit for bit.
#[test]
fn state_handed_between_threads_continues_bit_identically_under_cache_contention() {
    use std::sync::{Barrier, mpsc};
    let n = 8;
    let barrier = Barrier::new(n);
    let (senders, receivers): (Vec<_>, Vec<_>) = (0..n).map(|_| mpsc::channel()).unzip();
    let mut receivers: Vec<Option<mpsc::Receiver<(usize, Vec<u8>)>>> =
        receivers.into_iter().map(Some).collect();
    let parallel: Vec<(usize, Vec<Vec<u64>>)> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..n)
            .map(|k| {
                let to_next = senders[(k + 1) % n].clone();
                let from_previous = receivers[k].take().unwrap();
                let barrier = &barrier;
                s.spawn(move || {
                    barrier.wait();
                    let (fmu, mut head) = first_part(k, SPLIT);
                    to_next.send((k, fmu.serialize_state())).unwrap();
                    drop(fmu);
                    let (j, blob) = from_previous.recv().unwrap();
                    let continued = Fmu::new(&format!("continued case {j} on thread {k}"));
                    assert_eq!(
                        continued.restore_serialized(&blob),
                        fmi2Status::fmi2OK,
                        "{:?}",
                        continued.log()
                    );
                    let tail = second_part(&continued, j, SPLIT);
                    // The head of case k (this thread) and the tail of case j (the previous thread's).
                    head.truncate(SPLIT);
                    ((k, head), (j, tail))
                })
            })
            .collect();
        let mut heads = vec![Vec::new(); n];
        let mut tails = vec![Vec::new(); n];
        for h in handles {
            let ((k, head), (j, tail)) = h.join().expect("no panic");
            heads[k] = head;
            tails[j] = tail;
        }
        (0..n)
            .map(|k| {
                let mut rows = std::mem::take(&mut heads[k]);
                rows.extend(std::mem::take(&mut tails[k]));
                (k, rows)
            })
            .collect()
    });
    for (k, rows) in parallel {
        let (fmu, mut serial) = first_part(k, SPLIT);
        serial.extend(second_part(&fmu, k, SPLIT));
        assert_eq!(rows.len(), 2 * SPLIT);
        assert_eq!(
            rows, serial,
            "case {k}: handed over between threads vs one uninterrupted run"
        );
    }
}
