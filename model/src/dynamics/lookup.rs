//! Piecewise-linear periodic lookup of tabulated mesh columns that keeps the jumps of the tabulated functions
//! sharp.
//!
//! The mesh tables are sampled at φ_i = i / points_per_cycle. Their columns jump where a tooth pair enters or
//! leaves (φ = 0 and the exit phase ε − ⌊ε⌋ of every cycle) and where the friction direction flips (the pitch
//! phase). A plain linear interpolation would turn each jump into a ramp one grid interval wide, which the
//! integrator sees as two kinks. Here every grid interval holds one linear piece, and an interval that contains
//! a jump holds two, each extrapolated from the neighbouring interval on its own side. The integrator ends its
//! steps exactly on these phases (step boundaries), so the right-hand side is smooth inside every step.

/// Number of columns held per row.
pub const COLUMNS: usize = 4;

/// One linear piece: value = a + b·t, t ∈ [0, 1) inside its grid interval (8 values: one cache line).
#[derive(Clone, Copy, Debug)]
#[repr(align(64))]
struct Piece {
    a: [f64; COLUMNS],
    b: [f64; COLUMNS],
}

/// The second piece of an interval that contains a jump, beyond `split` (t units).
#[derive(Clone, Copy, Debug)]
struct Split {
    split: f64,
    piece: Piece,
}

/// No split in this interval.
const NO_SPLIT: u32 = u32::MAX;

/// Which one-sided value to take exactly on a jump.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Limit {
    /// Ordinary evaluation (exactly on a jump, the value after it).
    Plain,
    /// The value just before the phase.
    Left,
    /// The value just after the phase.
    Right,
}

/// A periodic table of `COLUMNS` columns over `cycles` mesh cycles with jumps at fixed phases of every cycle.
#[derive(Clone, Debug)]
pub struct JumpTable {
    points_per_cycle: f64,
    rows: f64,
    /// 1 / rows (a multiplication in the hot lookup instead of a division).
    inv_rows: f64,
    /// The piece before any jump, one per grid interval.
    pieces: Vec<Piece>,
    /// Index into `splits` per interval, or `NO_SPLIT` (jumps are two or three per cycle: kept apart).
    split_index: Vec<u32>,
    splits: Vec<Split>,
    /// A jump sits on the interval's right node.
    jump_at_end: Vec<bool>,
    /// Phases within this distance [grid intervals] of a jump count as on it (see [`JumpTable::new`]).
    snap: f64,
}

/// Phases closer than this [grid intervals] to a grid node count as on the node.
const NODE_TOL: f64 = 1e-9;

impl JumpTable {
    /// Builds the table from `values[i]` at φ_i = i / `points_per_cycle` (i < cycles·points_per_cycle) and the
    /// jump phases `jumps` inside one cycle (in [0, 1)). A value tabulated exactly on a jump belongs to the side
    /// after it. Each piece beside a jump needs two rows on its side: jumps must be ≥ 2 grid intervals apart.
    ///
    /// For the one-sided limits a phase within `snap_cycles` of a jump counts as on it: the right-hand value is
    /// the one after it, the left-hand value the one before. An integrator that ends a step on a jump reaches it
    /// only up to the round-off of its accumulated phase, and the derivative it starts the next step with must be
    /// the one beyond the jump even if it landed a hair short. Plain evaluations keep the exact jump position.
    pub fn new(
        values: &[[f64; COLUMNS]],
        points_per_cycle: usize,
        jumps: &[f64],
        snap_cycles: f64,
    ) -> Self {
        let n = values.len();
        let ppc = points_per_cycle as f64;
        let cycles = n / points_per_cycle.max(1);
        // Jump positions in grid units over the whole table.
        let mut jump_pos: Vec<f64> = Vec::new();
        // One cycle beyond the end, so that the jump at the wrap (φ = cycles ≡ 0) is seen by the last interval.
        for c in 0..=cycles {
            for &j in jumps {
                jump_pos.push((c as f64 + j.rem_euclid(1.0)) * ppc);
            }
        }
        let v = |i: isize| values[i.rem_euclid(n as isize) as usize];
        let line_from = |i0: isize, i1: isize, origin: isize| {
            // Line through rows i0, i1, expressed in t = x − origin.
            let (y0, y1) = (v(i0), v(i1));
            let mut a = [0.0; COLUMNS];
            let mut b = [0.0; COLUMNS];
            for k in 0..COLUMNS {
                b[k] = y1[k] - y0[k];
                a[k] = y0[k] + b[k] * (origin - i0) as f64;
            }
            (a, b)
        };
        let mut pieces = Vec::with_capacity(n);
        let mut jump_at_end = Vec::with_capacity(n);
        let mut split_index = Vec::with_capacity(n);
        let mut splits = Vec::new();
        for i in 0..n as isize {
            let lo = i as f64;
            // A jump strictly inside (lo, lo + 1], in local units; on the right node counts as inside.
            let inside = jump_pos
                .iter()
                .map(|&p| p - lo)
                .find(|&d| d > NODE_TOL && d <= 1.0 + NODE_TOL);
            let (a, b) = match inside {
                None => line_from(i, i + 1, i),
                // The right node (or the part beyond the split) belongs to the next regime: extrapolate from
                // the left for the first piece.
                Some(_) => line_from(i - 1, i, i),
            };
            pieces.push(Piece { a, b });
            jump_at_end.push(inside.is_some_and(|d| d >= 1.0 - NODE_TOL));
            match inside {
                Some(d) if d < 1.0 - NODE_TOL => {
                    let (a, b) = line_from(i + 1, i + 2, i);
                    split_index.push(splits.len() as u32);
                    splits.push(Split {
                        split: d,
                        piece: Piece { a, b },
                    });
                }
                _ => split_index.push(NO_SPLIT),
            }
        }
        Self {
            points_per_cycle: ppc,
            rows: n as f64,
            inv_rows: 1.0 / n as f64,
            pieces,
            split_index,
            splits,
            jump_at_end,
            snap: (snap_cycles * ppc).max(NODE_TOL),
        }
    }

    /// The columns at phase `phase_cycles` (any finite real, periodic). O(1). Always inlined: the right-hand
    /// side makes four independent lookups, which then overlap.
    #[inline(always)]
    pub fn eval(&self, phase_cycles: f64, limit: Limit) -> [f64; COLUMNS] {
        let x = phase_cycles * self.points_per_cycle;
        let x = x - self.rows * super::cycles::floor(x * self.inv_rows);
        // round-off of the reduction can leave x a hair below 0: that is the end of the last interval
        let x = if x < 0.0 { x + self.rows } else { x };
        // through i64: for every finite phase (0 ≤ x ≤ rows) the same interval and t as `x as usize`, without the
        // extra steps of the unsigned conversions on the x86-64 baseline
        let whole = x as i64;
        let mut t = x - whole as f64;
        let mut i = whole as usize;
        if i >= self.pieces.len() {
            i = 0;
            t = 0.0;
        }
        let last = self.pieces.len() - 1;
        match limit {
            // On (or within the snap just past) a jump at the interval's left node: the previous interval's end.
            Limit::Left => {
                let previous = if i == 0 { last } else { i - 1 };
                if t <= self.snap && self.jump_at_end[previous] {
                    i = previous;
                    t = 1.0;
                }
            }
            // Within the snap short of a jump at the right node: the next interval's start.
            Limit::Right => {
                if t >= 1.0 - self.snap && self.jump_at_end[i] {
                    i = if i == last { 0 } else { i + 1 };
                    t = 0.0;
                }
            }
            Limit::Plain => {}
        }
        let mut piece = &self.pieces[i];
        let si = self.split_index[i];
        if si != NO_SPLIT {
            let sp = &self.splits[si as usize];
            let second = match limit {
                Limit::Left => t > sp.split + self.snap,
                Limit::Right => t >= sp.split - self.snap,
                Limit::Plain => t >= sp.split,
            };
            if second {
                piece = &sp.piece;
            }
        }
        let mut out = [0.0; COLUMNS];
        for k in 0..COLUMNS {
            out[k] = piece.a[k] + piece.b[k] * t;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A sawtooth φ − ⌊φ⌋ with a second jump of +1 at φ = 0.6 of every cycle: reproduced exactly.
    #[test]
    fn jumps_stay_sharp() {
        let ppc = 10;
        let f = |phi: f64| {
            let c = phi.rem_euclid(1.0);
            c + if c >= 0.6 { 1.0 } else { 0.0 } + 0.37
        };
        let rows: Vec<[f64; COLUMNS]> = (0..2 * ppc)
            .map(|i| [f(i as f64 / ppc as f64); COLUMNS])
            .collect();
        let table = JumpTable::new(&rows, ppc, &[0.0, 0.63], 0.0);
        let table_06 = JumpTable::new(&rows, ppc, &[0.0, 0.6], 0.0);
        for k in 0..1000 {
            let phi = -1.0 + k as f64 * 0.00371;
            let c = phi.rem_euclid(1.0);
            if (c - 0.6).abs() < 1e-9 || c < 1e-9 || c > 1.0 - 1e-9 {
                continue;
            }
            let got = table_06.eval(phi, Limit::Plain)[0];
            assert!(
                (got - f(phi)).abs() < 1e-12,
                "φ = {phi}: {got} vs {}",
                f(phi)
            );
        }
        assert!((table_06.eval(0.6, Limit::Left)[0] - (0.6 + 0.37)).abs() < 1e-9);
        assert!((table_06.eval(0.6, Limit::Right)[0] - (1.6 + 0.37)).abs() < 1e-9);
        assert!((table_06.eval(1.0, Limit::Left)[0] - (2.0 + 0.37)).abs() < 1e-9);
        assert!((table_06.eval(1.0, Limit::Right)[0] - 0.37).abs() < 1e-9);
        // A jump declared off the true position still gives a table that matches away from both.
        assert!((table.eval(0.3, Limit::Plain)[0] - f(0.3)).abs() < 1e-12);
    }

    /// For the one-sided limits a phase within the snap of a jump (a node jump and a split jump) counts as on it,
    /// on either side; a plain evaluation keeps the exact jump.
    #[test]
    fn phases_within_the_snap_sit_on_the_jump() {
        let ppc = 10;
        let f = |phi: f64| {
            let c = phi.rem_euclid(1.0);
            c + if c >= 0.63 { 1.0 } else { 0.0 } + 0.37
        };
        let rows: Vec<[f64; COLUMNS]> = (0..2 * ppc)
            .map(|i| [f(i as f64 / ppc as f64); COLUMNS])
            .collect();
        let snap = 1e-9;
        let table = JumpTable::new(&rows, ppc, &[0.0, 0.63], snap);
        for jump in [1.0, 0.63, 1.63] {
            let before = f(jump - 0.01) + 0.01;
            let after = f(jump + 0.01) - 0.01;
            for offset in [-0.5 * snap, 0.0, 0.5 * snap] {
                let phi = jump + offset;
                let got = table.eval(phi, Limit::Right)[0];
                assert!(
                    (got - after).abs() < 1e-6,
                    "Right at {phi}: {got} vs {after}"
                );
                let got = table.eval(phi, Limit::Left)[0];
                assert!(
                    (got - before).abs() < 1e-6,
                    "Left at {phi}: {got} vs {before}"
                );
            }
            assert!((table.eval(jump - 0.5 * snap, Limit::Plain)[0] - before).abs() < 1e-6);
            assert!((table.eval(jump + 0.5 * snap, Limit::Plain)[0] - after).abs() < 1e-6);
            // beyond the snap each side keeps its own value
            assert!((table.eval(jump - 3.0 * snap, Limit::Plain)[0] - before).abs() < 1e-6);
            assert!((table.eval(jump + 3.0 * snap, Limit::Left)[0] - after).abs() < 1e-6);
        }
    }
}
