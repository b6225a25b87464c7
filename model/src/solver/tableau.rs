//! Butcher tableau of the Dormand–Prince 5(4) pair and its continuous extension.
//!
//! Source of the coefficients: J. R. Dormand, P. J. Prince, "A family of embedded Runge–Kutta formulae",
//! J. Comput. Appl. Math. 6 (1980) 19–26, as tabulated in E. Hairer, S. P. Nørsett, G. Wanner, *Solving Ordinary
//! Differential Equations I*, 2nd ed., Springer 1993, Table II.5.2 (p. 178). The dense-output coefficients `D` are
//! those of Hairer's `dopri5.f` (subroutine `CONTD5`, after L. F. Shampine, Math. Comp. 46 (1986) 135–150): a
//! continuous extension of order 4.
//!
//! The pair is "first same as last" (FSAL): the 7th stage is evaluated at the accepted solution and is the first
//! stage of the next step.

/// Number of stages (the 7th is FSAL).
pub const STAGES: usize = 7;

/// Nodes c_i.
pub const C: [f64; STAGES] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];

/// Coupling coefficients a_ij (row i, j < i).
pub const A: [[f64; 6]; STAGES] = [
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];

/// Weights of the 5th-order solution: the last row of `A` (FSAL), with b_7 = 0.
pub const B: [f64; STAGES] = [A[6][0], A[6][1], A[6][2], A[6][3], A[6][4], A[6][5], 0.0];

/// Weights of the embedded 4th-order solution.
pub const B_HAT: [f64; STAGES] = [
    5179.0 / 57600.0,
    0.0,
    7571.0 / 16695.0,
    393.0 / 640.0,
    -92097.0 / 339200.0,
    187.0 / 2100.0,
    1.0 / 40.0,
];

/// Error weights E = B − B_HAT, so that the local error estimate is h Σ E_i k_i.
pub const E: [f64; STAGES] = [
    B[0] - B_HAT[0],
    B[1] - B_HAT[1],
    B[2] - B_HAT[2],
    B[3] - B_HAT[3],
    B[4] - B_HAT[4],
    B[5] - B_HAT[5],
    B[6] - B_HAT[6],
];

/// Dense-output coefficients d_i of `CONTD5` (Hairer's `dopri5.f`).
pub const D: [f64; STAGES] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

/// Classical order of the propagated (5th-order) solution.
pub const ORDER: usize = 5;
/// Order of the embedded solution used for the error estimate.
pub const EMBEDDED_ORDER: usize = 4;
