//! Piecewise-polynomial periodic lookup of tabulated mesh columns that keeps the jumps of the tabulated functions
//! sharp.
//!
//! The mesh tables are sampled at φ_i = i / points_per_cycle. Their columns jump where a tooth pair enters or
//! leaves (φ = 0 and the exit phase ε − ⌊ε⌋ of every cycle) and where the friction direction flips (the pitch
//! phase). A plain interpolation would turn each jump into a ramp one grid interval wide, which the integrator
//! sees as two kinks. Here every grid interval holds one piece, and an interval that contains a jump holds two,
//! each extrapolated from the neighbouring interval on its own side. The pieces are lines through two rows
//! ([`Interpolation::Linear`], a kink at every row) or the not-a-knot cubic spline through the rows of each
//! smooth segment between two jumps ([`Interpolation::Cubic`], C² at every row). The integrator ends its steps
//! exactly on the jump phases (step boundaries), so the right-hand side is smooth inside every step up to the
//! rows' kinks of the linear pieces.

/// Number of columns held per row.
pub const COLUMNS: usize = 4;

/// How the rows are joined between two jumps.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interpolation {
    /// One line per grid interval: continuous, with a kink at every row.
    Linear,
    /// The not-a-knot cubic spline through the rows of each smooth segment: C² at every row, exact for cubics.
    Cubic,
}

/// The polynomial of one interval: value = a + t(b + t(c + t d)), t ∈ [0, 1) inside its grid interval (c = d = 0
/// when linear); stored as its [`Line`] and, for the cubic, its [`Curve`].
#[derive(Clone, Copy, Debug, Default)]
struct Polynomial {
    a: [f64; COLUMNS],
    b: [f64; COLUMNS],
    c: [f64; COLUMNS],
    d: [f64; COLUMNS],
}

impl Polynomial {
    /// The same polynomial in t' = t − `shift`.
    fn shifted(&self, shift: f64) -> Polynomial {
        let mut p = Polynomial::default();
        for k in 0..COLUMNS {
            let (a, b, c, d) = (self.a[k], self.b[k], self.c[k], self.d[k]);
            let s = shift;
            p.a[k] = a + s * (b + s * (c + s * d));
            p.b[k] = b + s * (2.0 * c + 3.0 * s * d);
            p.c[k] = c + 3.0 * s * d;
            p.d[k] = d;
        }
        p
    }

    fn line(&self) -> Line {
        Line {
            a: self.a,
            b: self.b,
        }
    }

    fn curve(&self) -> Curve {
        Curve {
            c: self.c,
            d: self.d,
        }
    }
}

/// The linear part a + b·t of a piece (8 values: one cache line; all a linear table reads).
#[derive(Clone, Copy, Debug)]
#[repr(align(64))]
struct Line {
    a: [f64; COLUMNS],
    b: [f64; COLUMNS],
}

/// The cubic part t²(c + d·t) of a piece (one more cache line, read by a cubic table only).
#[derive(Clone, Copy, Debug)]
#[repr(align(64))]
struct Curve {
    c: [f64; COLUMNS],
    d: [f64; COLUMNS],
}

/// The second piece of an interval that contains a jump, beyond `split` (t units).
#[derive(Clone, Copy, Debug)]
struct Split {
    split: f64,
    line: Line,
    curve: Option<Curve>,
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
    /// The piece before any jump, one per grid interval: its line, and its curve if cubic (else empty).
    lines: Vec<Line>,
    curves: Vec<Curve>,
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
        interpolation: Interpolation,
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
        let curvature = match interpolation {
            Interpolation::Linear => vec![[0.0; COLUMNS]; n],
            Interpolation::Cubic => spline_curvatures(values, &jump_pos),
        };
        let m = |i: isize| curvature[i.rem_euclid(n as isize) as usize];
        // The piece of the smooth interval from row i to row i + 1, in t = x − i.
        let interval = |i: isize| {
            let (y0, y1, m0, m1) = (v(i), v(i + 1), m(i), m(i + 1));
            let mut p = Polynomial::default();
            for k in 0..COLUMNS {
                p.a[k] = y0[k];
                p.b[k] = y1[k] - y0[k] - (2.0 * m0[k] + m1[k]) / 6.0;
                p.c[k] = 0.5 * m0[k];
                p.d[k] = (m1[k] - m0[k]) / 6.0;
            }
            p
        };
        let cubic = interpolation == Interpolation::Cubic;
        let mut lines = Vec::with_capacity(n);
        let mut curves = Vec::with_capacity(if cubic { n } else { 0 });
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
            let piece = match inside {
                None => interval(i),
                // The right node (or the part beyond the split) belongs to the next regime: extrapolate from
                // the left for the first piece.
                Some(_) => interval(i - 1).shifted(1.0),
            };
            lines.push(piece.line());
            if cubic {
                curves.push(piece.curve());
            }
            jump_at_end.push(inside.is_some_and(|d| d >= 1.0 - NODE_TOL));
            match inside {
                Some(d) if d < 1.0 - NODE_TOL => {
                    split_index.push(splits.len() as u32);
                    let piece = interval(i + 1).shifted(-1.0);
                    splits.push(Split {
                        split: d,
                        line: piece.line(),
                        curve: cubic.then(|| piece.curve()),
                    });
                }
                _ => split_index.push(NO_SPLIT),
            }
        }
        Self {
            points_per_cycle: ppc,
            rows: n as f64,
            inv_rows: 1.0 / n as f64,
            lines,
            curves,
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
        if i >= self.lines.len() {
            i = 0;
            t = 0.0;
        }
        let last = self.lines.len() - 1;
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
        let mut line = &self.lines[i];
        let mut curve = self.curves.get(i);
        let si = self.split_index[i];
        if si != NO_SPLIT {
            let sp = &self.splits[si as usize];
            let second = match limit {
                Limit::Left => t > sp.split + self.snap,
                Limit::Right => t >= sp.split - self.snap,
                Limit::Plain => t >= sp.split,
            };
            if second {
                line = &sp.line;
                curve = sp.curve.as_ref();
            }
        }
        let mut out = [0.0; COLUMNS];
        match curve {
            None => {
                for k in 0..COLUMNS {
                    out[k] = line.a[k] + line.b[k] * t;
                }
            }
            Some(curve) => {
                for k in 0..COLUMNS {
                    out[k] = line.a[k] + t * (line.b[k] + t * (curve.c[k] + t * curve.d[k]));
                }
            }
        }
        out
    }
}

/// Second derivatives [per grid interval²] at every row of the not-a-knot cubic splines through the rows of
/// each smooth segment, a segment being the rows from one jump (a row on it included) to the next (`jump_pos` in
/// grid units, ascending). Without jumps the table is one periodic segment.
fn spline_curvatures(values: &[[f64; COLUMNS]], jump_pos: &[f64]) -> Vec<[f64; COLUMNS]> {
    let n = values.len();
    let y = |i: isize| values[i.rem_euclid(n as isize) as usize];
    // The first row of each segment: the row on the jump, else the next one.
    let mut starts: Vec<usize> = jump_pos
        .iter()
        .map(|&p| {
            let node = p.round();
            let first = if (p - node).abs() <= NODE_TOL {
                node
            } else {
                p.ceil()
            };
            (first as usize) % n
        })
        .collect();
    starts.sort_unstable();
    starts.dedup();
    let mut out = vec![[0.0; COLUMNS]; n];
    if starts.is_empty() {
        // Periodic: a segment padded on both sides, whose end effects decay by 2 − √3 per row.
        let pad = 40_isize;
        let rows: Vec<_> = (-pad..n as isize + pad).map(y).collect();
        let m = not_a_knot(&rows);
        out.copy_from_slice(&m[pad as usize..pad as usize + n]);
        return out;
    }
    for (s, &first) in starts.iter().enumerate() {
        let next = starts.get(s + 1).copied().unwrap_or(starts[0] + n);
        let rows: Vec<_> = (first..next).map(|i| y(i as isize)).collect();
        for (r, m) in not_a_knot(&rows).into_iter().enumerate() {
            out[(first + r) % n] = m;
        }
    }
    out
}

/// Second derivatives of the not-a-knot cubic spline through rows at unit spacing (lower order below four
/// rows: the parabola through three, a line through two).
fn not_a_knot(rows: &[[f64; COLUMNS]]) -> Vec<[f64; COLUMNS]> {
    let len = rows.len();
    let mut m = vec![[0.0; COLUMNS]; len];
    if len < 3 {
        return m;
    }
    let second = |i: usize| -> [f64; COLUMNS] {
        std::array::from_fn(|k| rows[i - 1][k] - 2.0 * rows[i][k] + rows[i + 1][k])
    };
    let last = len - 1;
    if len == 3 {
        m.fill(second(1));
        return m;
    }
    // Not-a-knot at rows 1 and last − 1 makes M_1 = Δ²y_1 and M_{last−1} = Δ²y_{last−1}; the rows between solve
    // M_{i−1} + 4 M_i + M_{i+1} = 6 Δ²y_i (Thomas algorithm).
    m[1] = second(1);
    m[last - 1] = second(last - 1);
    let (lo, hi) = (2, last - 2);
    if lo <= hi {
        let mut diag = vec![0.0; len];
        let mut rhs = vec![[0.0; COLUMNS]; len];
        for i in lo..=hi {
            let d = second(i);
            let mut r: [f64; COLUMNS] = std::array::from_fn(|k| 6.0 * d[k]);
            if i == lo {
                for k in 0..COLUMNS {
                    r[k] -= m[1][k];
                }
            }
            if i == hi {
                for k in 0..COLUMNS {
                    r[k] -= m[last - 1][k];
                }
            }
            diag[i] = 4.0;
            if i > lo {
                let w = 1.0 / diag[i - 1];
                diag[i] -= w;
                for k in 0..COLUMNS {
                    r[k] -= w * rhs[i - 1][k];
                }
            }
            rhs[i] = r;
        }
        for i in (lo..=hi).rev() {
            for k in 0..COLUMNS {
                let above = if i < hi { m[i + 1][k] } else { 0.0 };
                m[i][k] = (rhs[i][k] - above) / diag[i];
            }
        }
    }
    for k in 0..COLUMNS {
        m[0][k] = 2.0 * m[1][k] - m[2][k];
        m[last][k] = 2.0 * m[last - 1][k] - m[last - 2][k];
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A sawtooth φ − ⌊φ⌋ with a second jump of +1 at φ = 0.6 of every cycle: reproduced exactly by either
    /// interpolant.
    #[test]
    fn jumps_stay_sharp() {
        for interpolation in [Interpolation::Linear, Interpolation::Cubic] {
            jumps_stay_sharp_with(interpolation);
        }
    }

    fn jumps_stay_sharp_with(interpolation: Interpolation) {
        let ppc = 10;
        let f = |phi: f64| {
            let c = phi.rem_euclid(1.0);
            c + if c >= 0.6 { 1.0 } else { 0.0 } + 0.37
        };
        let rows: Vec<[f64; COLUMNS]> = (0..2 * ppc)
            .map(|i| [f(i as f64 / ppc as f64); COLUMNS])
            .collect();
        let table = JumpTable::new(&rows, ppc, &[0.0, 0.63], 0.0, interpolation);
        let table_06 = JumpTable::new(&rows, ppc, &[0.0, 0.6], 0.0, interpolation);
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
        // A jump declared off the true position still gives a linear table that matches away from both (the
        // spline through the undeclared jump rings, decaying by 2 − √3 per row).
        let tol = match interpolation {
            Interpolation::Linear => 1e-12,
            Interpolation::Cubic => 0.05,
        };
        assert!((table.eval(0.3, Limit::Plain)[0] - f(0.3)).abs() < tol);
    }

    /// For the one-sided limits a phase within the snap of a jump (a node jump and a split jump) counts as on it,
    /// on either side; a plain evaluation keeps the exact jump.
    #[test]
    fn phases_within_the_snap_sit_on_the_jump() {
        for interpolation in [Interpolation::Linear, Interpolation::Cubic] {
            phases_within_the_snap_with(interpolation);
        }
    }

    fn phases_within_the_snap_with(interpolation: Interpolation) {
        let ppc = 10;
        let f = |phi: f64| {
            let c = phi.rem_euclid(1.0);
            c + if c >= 0.63 { 1.0 } else { 0.0 } + 0.37
        };
        let rows: Vec<[f64; COLUMNS]> = (0..2 * ppc)
            .map(|i| [f(i as f64 / ppc as f64); COLUMNS])
            .collect();
        let snap = 1e-9;
        let table = JumpTable::new(&rows, ppc, &[0.0, 0.63], snap, interpolation);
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

    /// A different cubic on each side of two jumps per cycle (one on a row, one between rows): the cubic
    /// interpolant reproduces each exactly up to the jump, and the one-sided limits are the two cubics' values.
    #[test]
    fn cubic_reproduces_cubics_between_jumps() {
        let ppc = 20;
        let jump = 0.63;
        let cubic = |phi: f64| {
            let c = phi.rem_euclid(1.0);
            if c < jump {
                0.3 + c * (1.1 - c * (2.0 - 4.0 * c))
            } else {
                -1.0 + c * (0.5 + c * (1.5 - 3.0 * c))
            }
        };
        let rows: Vec<[f64; COLUMNS]> = (0..2 * ppc)
            .map(|i| {
                let y = cubic(i as f64 / ppc as f64);
                [y, 2.0 * y, -y, 0.0]
            })
            .collect();
        let table = JumpTable::new(&rows, ppc, &[0.0, jump], 0.0, Interpolation::Cubic);
        for k in 0..1000 {
            let phi = -1.0 + k as f64 * 0.00371;
            let c = phi.rem_euclid(1.0);
            if (c - jump).abs() < 1e-9 || c < 1e-9 || c > 1.0 - 1e-9 {
                continue;
            }
            let got = table.eval(phi, Limit::Plain);
            let y = cubic(phi);
            for (g, want) in got.iter().zip([y, 2.0 * y, -y, 0.0]) {
                assert!((g - want).abs() < 1e-11, "φ = {phi}: {g} vs {want}");
            }
        }
        let before = |c: f64| 0.3 + c * (1.1 - c * (2.0 - 4.0 * c));
        let after = |c: f64| -1.0 + c * (0.5 + c * (1.5 - 3.0 * c));
        assert!((table.eval(jump, Limit::Left)[0] - before(jump)).abs() < 1e-11);
        assert!((table.eval(jump, Limit::Right)[0] - after(jump)).abs() < 1e-11);
        assert!((table.eval(1.0, Limit::Left)[0] - after(1.0)).abs() < 1e-11);
        assert!((table.eval(1.0, Limit::Right)[0] - before(0.0)).abs() < 1e-11);
    }

    /// Value, first and second derivative [per grid interval] of the first piece of interval `i` at t.
    fn derivatives(table: &JumpTable, i: usize, t: f64) -> [[f64; 3]; COLUMNS] {
        let line = &table.lines[i];
        let (c, d) = table
            .curves
            .get(i)
            .map_or(([0.0; COLUMNS], [0.0; COLUMNS]), |q| (q.c, q.d));
        std::array::from_fn(|k| {
            let (b, c, d) = (line.b[k], c[k], d[k]);
            [
                line.a[k] + t * (b + t * (c + t * d)),
                b + t * (2.0 * c + 3.0 * t * d),
                2.0 * c + 6.0 * t * d,
            ]
        })
    }

    /// The table of columns [f, −f, 2f, f + 1] of `f` over two cycles at `ppc` rows per cycle.
    fn two_cycles_of(
        f: impl Fn(f64) -> f64,
        ppc: usize,
        jumps: &[f64],
        interpolation: Interpolation,
    ) -> JumpTable {
        let rows: Vec<[f64; COLUMNS]> = (0..2 * ppc)
            .map(|i| {
                let y = f(i as f64 / ppc as f64);
                [y, -y, 2.0 * y, y + 1.0]
            })
            .collect();
        JumpTable::new(&rows, ppc, jumps, 0.0, interpolation)
    }

    /// The largest jumps of value, slope and curvature from one piece to the next at the rows that are no jump
    /// (both pieces are ordinary ones), over a smooth periodic function with two declared jumps and without.
    fn row_continuity(interpolation: Interpolation, jumps: &[f64]) -> [f64; 3] {
        let ppc = 40;
        let f = |phi: f64| {
            crate::math::sin(std::f64::consts::TAU * phi)
                + 0.3 * crate::math::cos(2.0 * std::f64::consts::TAU * phi)
        };
        let table = two_cycles_of(f, ppc, jumps, interpolation);
        let n = table.lines.len();
        let mut worst = [0.0_f64; 3];
        for i in 0..n {
            let previous = (i + n - 1) % n;
            let ordinary = |j: usize| table.split_index[j] == NO_SPLIT && !table.jump_at_end[j];
            if !(ordinary(previous) && ordinary(i)) {
                continue;
            }
            let left = derivatives(&table, previous, 1.0);
            let right = derivatives(&table, i, 0.0);
            for k in 0..COLUMNS {
                for o in 0..3 {
                    worst[o] = worst[o].max((left[k][o] - right[k][o]).abs());
                }
            }
        }
        worst
    }

    /// The cubic pieces join with continuous value, slope and curvature at every row that is no jump, with jumps
    /// and without (periodic); the linear ones only in value, their slope jumps by about h² f''.
    #[test]
    fn cubic_is_c2_at_the_rows() {
        for jumps in [&[0.0, 0.63][..], &[][..]] {
            let [value, slope, curvature] = row_continuity(Interpolation::Cubic, jumps);
            assert!(
                value < 1e-13 && slope < 1e-12 && curvature < 1e-11,
                "jumps {jumps:?}: {value:e} {slope:e} {curvature:e}"
            );
            let [value, slope, _] = row_continuity(Interpolation::Linear, jumps);
            assert!(
                value < 1e-13 && slope > 1e-3,
                "linear, jumps {jumps:?}: {value:e} {slope:e}"
            );
        }
    }

    /// Either interpolant is continuous in value at every row and split phase that is no declared jump: the
    /// rows beside a jump, where the extrapolated piece meets the next interval, the split pieces, and the
    /// periodic wrap (a jump on it, or none). Two cycles of a smooth function plus steps at the jumps (on
    /// rows and between them).
    #[test]
    fn continuous_in_value_away_from_the_jumps() {
        let ppc = 20;
        let delta = 1e-9;
        // (jumps, the step at each, a ramp per cycle that makes a step at the wrap)
        let cases: [(&[f64], &[f64], f64); 3] = [
            (&[0.0, 0.5, 0.63], &[0.0, 0.5, -0.5], 0.25),
            (&[0.3, 0.63], &[0.5, -0.5], 0.0),
            (&[], &[], 0.0),
        ];
        for interpolation in [Interpolation::Linear, Interpolation::Cubic] {
            for (jumps, steps, ramp) in cases {
                let f = |phi: f64| {
                    let c = phi.rem_euclid(1.0);
                    let stepped: f64 = jumps
                        .iter()
                        .zip(steps)
                        .filter(|(j, _)| c >= **j)
                        .map(|(_, s)| s)
                        .sum();
                    crate::math::sin(std::f64::consts::TAU * phi) + ramp * c + stepped
                };
                let table = two_cycles_of(f, ppc, jumps, interpolation);
                let on_a_jump = |phi: f64| {
                    jumps.iter().any(|&j| {
                        let d = (phi - j).rem_euclid(1.0);
                        d.min(1.0 - d) < 1e-6 / ppc as f64
                    })
                };
                let splits = [0.0, 1.0].map(|c| jumps.iter().map(move |j| c + j));
                let phases = (0..=2 * ppc).map(|i| i as f64 / ppc as f64);
                for phi in phases.chain(splits.into_iter().flatten()) {
                    if on_a_jump(phi) {
                        continue;
                    }
                    let left = table.eval(phi - delta, Limit::Plain);
                    let right = table.eval(phi + delta, Limit::Plain);
                    for k in 0..COLUMNS {
                        // the change over 2δ is the slope's: |f'| < 2π + 0.25, the columns ≤ 2 f
                        assert!(
                            (right[k] - left[k]).abs() < 30.0 * delta,
                            "{interpolation:?}, jumps {jumps:?}: φ = {phi}, column {k}: {} | {}",
                            left[k],
                            right[k]
                        );
                    }
                }
            }
        }
    }

    /// Between the rows the cubic is O(h⁴) close to a smooth function, the linear O(h²): at 40 rows per cycle of
    /// sin 2πφ the mid-row errors are about (2π/40)⁴/384 ≈ 1.6e-6 and (2π/40)²/8 ≈ 3e-3 (three rows or more from
    /// a declared jump, where the spline's not-a-knot end and the extrapolated piece are less accurate).
    #[test]
    fn cubic_is_fourth_order_between_rows() {
        let ppc = 40;
        let f = |phi: f64| crate::math::sin(std::f64::consts::TAU * phi);
        let rows: Vec<[f64; COLUMNS]> = (0..ppc)
            .map(|i| [f(i as f64 / ppc as f64); COLUMNS])
            .collect();
        for (interpolation, bound) in [
            (Interpolation::Cubic, 2e-6),
            (Interpolation::Linear, 3.2e-3),
        ] {
            let table = JumpTable::new(&rows, ppc, &[0.0, 0.5], 0.0, interpolation);
            let worst = (3..ppc / 2 - 3)
                .chain(ppc / 2 + 3..ppc - 3)
                .map(|i| {
                    let phi = (i as f64 + 0.5) / ppc as f64;
                    (table.eval(phi, Limit::Plain)[0] - f(phi)).abs()
                })
                .fold(0.0, f64::max);
            assert!(
                worst < bound && worst > 0.2 * bound,
                "{interpolation:?}: {worst:e}"
            );
        }
    }
}
