//! Numerical quadrature for the potential-energy integrals: fixed-order Gauss–Legendre (the fast path used by
//! the stiffness code) and adaptive Gauss–Kronrod 7–15 (the reference that the convergence test compares with).
//! Integrands are vector valued (`[f64; N]`) so bending, shear and axial compliances share one pass.

use crate::math;
use std::sync::OnceLock;
use thiserror::Error;

/// Gauss–Legendre order used by the stiffness integrals. The convergence test shows that this order agrees with
/// the adaptive reference to better than 1e-9 relative over the whole contact path, healthy and cracked.
pub const STIFFNESS_ORDER: usize = 20;

/// Quadrature failures.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum QuadratureError {
    /// The adaptive scheme did not reach the tolerance within its subdivision budget.
    #[error(
        "adaptive Gauss–Kronrod did not converge on [{a}, {b}]: estimated relative error {error} > {tolerance}"
    )]
    NotConverged {
        a: f64,
        b: f64,
        error: f64,
        tolerance: f64,
    },
    /// The integrand returned NaN or infinity.
    #[error("integrand is not finite at x = {x}")]
    NotFinite { x: f64 },
}

/// Nodes and weights of an n-point Gauss–Legendre rule on [−1, 1].
#[derive(Debug, Clone)]
pub struct GaussLegendre {
    nodes: Vec<f64>,
    weights: Vec<f64>,
}

impl GaussLegendre {
    /// Computes the rule by Newton iteration on the Legendre polynomial P_n (n ≥ 1).
    pub fn new(n: usize) -> Self {
        let n = n.max(1);
        let mut nodes = vec![0.0; n];
        let mut weights = vec![0.0; n];
        for i in 0..n.div_ceil(2) {
            // Initial guess (Tricomi) and Newton steps on P_n.
            let mut x = math::cos(std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5));
            let mut dp = 1.0;
            for _ in 0..100 {
                let (p, d) = legendre_with_derivative(n, x);
                dp = d;
                let dx = p / d;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            let (_, d) = legendre_with_derivative(n, x);
            dp = if d.is_finite() { d } else { dp };
            let w = 2.0 / ((1.0 - x * x) * dp * dp);
            nodes[i] = -x;
            nodes[n - 1 - i] = x;
            weights[i] = w;
            weights[n - 1 - i] = w;
        }
        Self { nodes, weights }
    }

    /// The shared rule of order [`STIFFNESS_ORDER`].
    pub fn stiffness_rule() -> &'static GaussLegendre {
        static RULE: OnceLock<GaussLegendre> = OnceLock::new();
        RULE.get_or_init(|| GaussLegendre::new(STIFFNESS_ORDER))
    }

    /// Number of nodes.
    pub fn order(&self) -> usize {
        self.nodes.len()
    }

    /// ∫_a^b f(x) dx, component-wise.
    pub fn integrate<const N: usize>(
        &self,
        a: f64,
        b: f64,
        f: impl Fn(f64) -> [f64; N],
    ) -> [f64; N] {
        let half = 0.5 * (b - a);
        let mid = 0.5 * (b + a);
        let mut sum = [0.0; N];
        for (x, w) in self.nodes.iter().zip(&self.weights) {
            let v = f(mid + half * x);
            for (s, vi) in sum.iter_mut().zip(v) {
                *s += w * vi;
            }
        }
        sum.map(|s| s * half)
    }
}

/// P_n(x) and P_n'(x) by the three-term recurrence.
fn legendre_with_derivative(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    for k in 2..=n {
        let k = k as f64;
        let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
    }
    let p = if n == 0 { 1.0 } else { p1 };
    let d = n as f64 * (x * p - p0) / (x * x - 1.0);
    (p, d)
}

// Kronrod 15-point nodes (non-negative half) and weights, with the embedded 7-point Gauss weights.
const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_728_0,
];
// Gauss 7-point weights for the nodes XGK[1], XGK[3], XGK[5], XGK[7].
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// One G7–K15 panel: (Kronrod estimate, |Kronrod − Gauss|) per component.
fn kronrod_panel<const N: usize>(
    a: f64,
    b: f64,
    f: &impl Fn(f64) -> [f64; N],
) -> Result<([f64; N], [f64; N]), QuadratureError> {
    let half = 0.5 * (b - a);
    let mid = 0.5 * (a + b);
    let mut k = [0.0; N];
    let mut g = [0.0; N];
    let mut add = |x: f64, wk: f64, wg: f64| -> Result<(), QuadratureError> {
        let v = f(x);
        for i in 0..N {
            if !v[i].is_finite() {
                return Err(QuadratureError::NotFinite { x });
            }
            k[i] += wk * v[i];
            g[i] += wg * v[i];
        }
        Ok(())
    };
    for j in 0..7 {
        let wg = if j % 2 == 1 { WG[j / 2] } else { 0.0 };
        add(mid - half * XGK[j], WGK[j], wg)?;
        add(mid + half * XGK[j], WGK[j], wg)?;
    }
    add(mid, WGK[7], WG[3])?;
    let mut err = [0.0; N];
    for i in 0..N {
        k[i] *= half;
        g[i] *= half;
        err[i] = (k[i] - g[i]).abs();
    }
    Ok((k, err))
}

/// ∫_a^b f(x) dx by globally adaptive Gauss–Kronrod 7–15 bisection until every component's estimated error is
/// below `rel_tol` × |integral| (or 1e-300 absolute), with at most 2000 panels.
pub fn adaptive_gauss_kronrod<const N: usize>(
    a: f64,
    b: f64,
    rel_tol: f64,
    f: impl Fn(f64) -> [f64; N],
) -> Result<[f64; N], QuadratureError> {
    let mut panels = vec![(a, b, kronrod_panel(a, b, &f)?)];
    loop {
        let mut total = [0.0; N];
        let mut error = [0.0; N];
        for (_, _, (v, e)) in &panels {
            for i in 0..N {
                total[i] += v[i];
                error[i] += e[i];
            }
        }
        let worst = (0..N)
            .map(|i| error[i] / total[i].abs().max(1e-300))
            .fold(0.0, f64::max);
        if worst <= rel_tol {
            return Ok(total);
        }
        if panels.len() >= 2000 {
            return Err(QuadratureError::NotConverged {
                a,
                b,
                error: worst,
                tolerance: rel_tol,
            });
        }
        // Bisect the panel that contributes most to the relative error of the total.
        let share = |e: &[f64; N]| {
            (0..N)
                .map(|c| e[c] / total[c].abs().max(1e-300))
                .fold(0.0, f64::max)
        };
        let idx = (0..panels.len())
            .max_by(|&i, &j| share(&panels[i].2.1).total_cmp(&share(&panels[j].2.1)))
            .unwrap_or(0);
        let (pa, pb, _) = panels.swap_remove(idx);
        let pm = 0.5 * (pa + pb);
        panels.push((pa, pm, kronrod_panel(pa, pm, &f)?));
        panels.push((pm, pb, kronrod_panel(pm, pb, &f)?));
    }
}

/// The quadrature used by the stiffness integrals.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Quadrature {
    /// Fixed n-point Gauss–Legendre (default n = [`STIFFNESS_ORDER`]).
    GaussLegendre(usize),
    /// Adaptive Gauss–Kronrod 7–15 to the given relative tolerance (reference; NaN if it fails).
    Adaptive {
        /// Relative tolerance per component.
        rel_tol: f64,
    },
}

impl Default for Quadrature {
    fn default() -> Self {
        Quadrature::GaussLegendre(STIFFNESS_ORDER)
    }
}

impl Quadrature {
    /// ∫_a^b f(x) dx, component-wise.
    pub fn integrate<const N: usize>(
        &self,
        a: f64,
        b: f64,
        f: impl Fn(f64) -> [f64; N],
    ) -> [f64; N] {
        match *self {
            Quadrature::GaussLegendre(n) if n == STIFFNESS_ORDER => {
                GaussLegendre::stiffness_rule().integrate(a, b, f)
            }
            Quadrature::GaussLegendre(n) => GaussLegendre::new(n).integrate(a, b, f),
            Quadrature::Adaptive { rel_tol } => {
                adaptive_gauss_kronrod(a, b, rel_tol, f).unwrap_or([f64::NAN; N])
            }
        }
    }
}
