//! Bifurcation sweeps over a parameter (Ω or any other) with warm-start continuation, up or down, parallel over
//! contiguous segments (rayon), streaming every finished point to a sink so memory stays flat.
//!
//! Generic over the point computation: `point(value, start_state)` returns a result and the state the next point
//! starts from (`None`: cold restart, e.g. after the divergence guard stopped a run). Under
//! [`SweepSetting::FixedState`] every point starts cold and the returned state is not used.

use super::sweep_setting::SweepSetting;
use rayon::prelude::*;
use std::sync::mpsc;
use thiserror::Error;

/// Why a sweep could not be set up.
#[derive(Debug, Error, PartialEq)]
pub enum SweepError {
    #[error("range {name} = {start}:{stop}:{step}: step must be finite and > 0")]
    BadStep {
        name: String,
        start: f64,
        stop: f64,
        step: f64,
    },
    #[error(
        "range {name} = {start}:{stop}:{step}: start and stop must be finite with start <= stop"
    )]
    BadBounds {
        name: String,
        start: f64,
        stop: f64,
        step: f64,
    },
    #[error("range {name} = {start}:{stop}:{step} has {count} points, more than the limit {limit}")]
    TooManyPoints {
        name: String,
        start: f64,
        stop: f64,
        step: f64,
        count: usize,
        limit: usize,
    },
    #[error("cannot parse range {text:?} for {name}: expected START:STOP:STEP, e.g. 0.01:2.5:0.01")]
    Unparsable { name: String, text: String },
}

/// Largest number of points a range may expand to.
pub const MAX_RANGE_POINTS: usize = 10_000_000;

/// An inclusive parameter range START:STOP:STEP.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParameterRange {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
}

impl ParameterRange {
    /// Parses `START:STOP:STEP` for the parameter `name` (named in the error).
    pub fn parse(name: &str, text: &str) -> Result<Self, SweepError> {
        let parts: Vec<&str> = text.split(':').collect();
        let unparsable = || SweepError::Unparsable {
            name: name.to_string(),
            text: text.to_string(),
        };
        if parts.len() != 3 {
            return Err(unparsable());
        }
        let mut v = [0.0; 3];
        for (slot, part) in v.iter_mut().zip(&parts) {
            *slot = part.trim().parse().map_err(|_| unparsable())?;
        }
        let range = Self {
            start: v[0],
            stop: v[1],
            step: v[2],
        };
        range.values(name)?;
        Ok(range)
    }

    /// The values start, start + step, …, ≤ stop (each as start + i·step; the end is kept if within step/1000).
    pub fn values(&self, name: &str) -> Result<Vec<f64>, SweepError> {
        let (start, stop, step) = (self.start, self.stop, self.step);
        let name = name.to_string();
        if !(step.is_finite() && step > 0.0) {
            return Err(SweepError::BadStep {
                name,
                start,
                stop,
                step,
            });
        }
        if !(start.is_finite() && stop.is_finite() && start <= stop) {
            return Err(SweepError::BadBounds {
                name,
                start,
                stop,
                step,
            });
        }
        let count_f = ((stop - start) / step + 1e-3).floor() + 1.0;
        if count_f > MAX_RANGE_POINTS as f64 {
            let count = count_f.min(usize::MAX as f64) as usize;
            return Err(SweepError::TooManyPoints {
                name,
                start,
                stop,
                step,
                count,
                limit: MAX_RANGE_POINTS,
            });
        }
        Ok((0..count_f as usize)
            .map(|i| start + i as f64 * step)
            .collect())
    }
}

/// The order a sweep visits its values in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    /// Increasing parameter.
    Up,
    /// Decreasing parameter.
    Down,
}

/// How the sweep is run.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepParams {
    /// Continuation up or down, or every point from its cold start.
    pub setting: SweepSetting,
    /// Number of contiguous segments run in parallel (each starts cold); 1 gives one continuous continuation.
    pub segments: usize,
    /// Points run before each segment's first point (except the first segment) to settle onto the branch the
    /// continuation from the previous segment would have reached; their results are dropped. Not run under
    /// [`SweepSetting::FixedState`], where no point depends on another.
    pub overlap: usize,
    /// Show the progress on stderr as plain lines (every tenth of the points, with the elapsed time), readable in a
    /// log file too. A front end that draws its own progress (a terminal bar) leaves this off and counts the points
    /// its sink receives.
    pub progress: bool,
}

impl Default for SweepParams {
    fn default() -> Self {
        Self {
            setting: SweepSetting::default(),
            segments: rayon::current_num_threads(),
            overlap: 3,
            progress: false,
        }
    }
}

/// One finished point, as handed to the sink.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPoint<R> {
    /// Index of the point in sweep order (0 = first value swept).
    pub order: usize,
    /// Index of the segment that computed it.
    pub segment: usize,
    /// The parameter value.
    pub value: f64,
    pub result: R,
}

/// What `point` returns: its result and the state the next point starts from (`None`: cold restart).
pub struct PointOutcome<R, S> {
    pub result: R,
    pub next_start: Option<S>,
}

/// Progress as plain stderr lines.
struct PlainProgress {
    enabled: bool,
    total: usize,
    every: usize,
    started: std::time::Instant,
}

impl PlainProgress {
    fn new(progress: bool, total: usize) -> Self {
        Self {
            enabled: progress,
            total,
            every: total.div_ceil(10).max(1),
            started: std::time::Instant::now(),
        }
    }

    /// After the `done`-th point: a line every tenth of the points and at the last one.
    fn point_done(&self, done: usize) {
        if self.enabled && (done % self.every == 0 || done == self.total) {
            eprintln!(
                "  {done}/{} points, {:.1} s",
                self.total,
                self.started.elapsed().as_secs_f64()
            );
        }
    }
}

/// Splits `n` ordered points into at most `segments` contiguous runs of about equal total `cost`.
pub fn balanced_segments(costs: &[f64], segments: usize) -> Vec<std::ops::Range<usize>> {
    let n = costs.len();
    let segments = segments.clamp(1, n.max(1));
    let total: f64 = costs.iter().sum();
    let mut ranges = Vec::with_capacity(segments);
    let mut start = 0;
    let mut acc = 0.0;
    for (i, c) in costs.iter().enumerate() {
        acc += c;
        let done = ranges.len() + 1;
        let target = total * done as f64 / segments as f64;
        let remaining_points = n - (i + 1);
        let remaining_segments = segments - done;
        if done < segments
            && (acc >= target || remaining_points == remaining_segments)
            && i + 1 > start
        {
            ranges.push(start..i + 1);
            start = i + 1;
        }
    }
    if start < n {
        ranges.push(start..n);
    }
    ranges
}

/// Runs `point` over `values` in the setting's direction with warm-start continuation inside each segment (or,
/// under [`SweepSetting::FixedState`], every point from `cold_start`) and hands
/// every finished point to `sink` as soon as it is done (in completion order; `SweepPoint::order` gives the sweep
/// order). `cold_start(value)` gives the state a segment starts from; `cost(value)` the expected relative cost of
/// a point, used to balance the segments. Returns the number of points delivered.
pub fn run_sweep<R, S>(
    values: &[f64],
    params: &SweepParams,
    cold_start: impl Fn(f64) -> S + Sync,
    cost: impl Fn(f64) -> f64 + Sync,
    point: impl Fn(f64, &S) -> PointOutcome<R, S> + Sync,
    mut sink: impl FnMut(SweepPoint<R>),
) -> usize
where
    R: Send,
    S: Send,
{
    let mut ordered: Vec<f64> = values.to_vec();
    if params.setting.direction() == Direction::Down {
        ordered.reverse();
    }
    let costs: Vec<f64> = ordered.iter().map(|&v| cost(v).max(0.0)).collect();
    let ranges = balanced_segments(&costs, params.segments);
    let plain = PlainProgress::new(params.progress, ordered.len());
    let (tx, rx) = mpsc::channel::<SweepPoint<R>>();
    let mut delivered = 0;
    let continues = params.setting.continues();
    std::thread::scope(|scope| {
        let ordered = &ordered;
        let (cold_start, point) = (&cold_start, &point);
        scope.spawn(move || {
            ranges
                .into_par_iter()
                .enumerate()
                .for_each_with(tx, |tx, (segment, range)| {
                    let warm_from = if segment == 0 || !continues {
                        range.start
                    } else {
                        range.start.saturating_sub(params.overlap)
                    };
                    let mut state = cold_start(ordered[warm_from]);
                    for order in warm_from..range.end {
                        let value = ordered[order];
                        if !continues && order > warm_from {
                            state = cold_start(value);
                        }
                        let outcome = point(value, &state);
                        if continues {
                            state = outcome.next_start.unwrap_or_else(|| cold_start(value));
                        }
                        if order >= range.start
                            && tx
                                .send(SweepPoint {
                                    order,
                                    segment,
                                    value,
                                    result: outcome.result,
                                })
                                .is_err()
                        {
                            return;
                        }
                    }
                });
        });
        for finished in rx {
            sink(finished);
            delivered += 1;
            plain.point_done(delivered);
        }
    });
    delivered
}
