//! Butcher tableaux of the explicit Runge-Kutta methods, as cited data.
//!
//! An explicit `s`-stage method advances `y' = f(t, y)` from `(t, y)` by `h`:
//!
//! ```text
//! k_i   = f(t + c_i h,  y + h * sum_{j<i} a_ij k_j),   i = 1..s
//! y_new = y + h * sum_i b_i k_i
//! err   = h * sum_i e_i k_i          (e = b - b_hat, embedded pairs only)
//! ```
//!
//! A tableau is *FSAL* (first same as last) when its last row of `a` equals
//! `b` and `c_s = 1`: the last stage is then `f(t + h, y_new)`, the first stage
//! of the next step, so an accepted step costs `s - 1` evaluations.
//!
//! Every method in this crate is one of these constants driven by the single
//! engine (`src/engine/`); the step-doubling method applies [`RK4`] three
//! times. A tableau of your own runs on the same engine through
//! [`FixedRk`](crate::FixedRk) and [`AdaptiveRk`](crate::AdaptiveRk), which
//! check it with [`ButcherTableau::validate`] first: consistent lengths,
//! finite coefficients, `c_i = Σ_j a_ij`, `Σ_i b_i = 1`, `Σ_i e_i = 0`, at
//! most [`MAX_STAGES`] stages, FSAL and interpolant consistent with `b`
//! (each to [`TABLEAU_TOL`]). The order conditions beyond the first are not
//! checked: `order` and `error_order` are taken as given.
//!
//! ```
//! use ode::tableau::{DOPRI5, RK4};
//! // row sums of `a` equal `c` (consistency), `b` sums to 1
//! for t in [&RK4, &DOPRI5] {
//!     for (row, c) in t.a.iter().zip(t.c) {
//!         assert!((row.iter().sum::<f64>() - c).abs() < 1e-14);
//!     }
//!     assert!((t.b.iter().sum::<f64>() - 1.0).abs() < 1e-14);
//! }
//! ```

mod dop853;
mod validate;

pub use dop853::{DOP853, DOP853_DENSE, DOP853_ESTIMATE};

/// Largest number of stages the engine runs: the `s` stages of a step plus
/// the extra stages of an [`Interpolant::Extended`] (DOP853: 13 + 3).
pub const MAX_STAGES: usize = 16;

/// Absolute tolerance of the coefficient conditions checked by
/// [`ButcherTableau::validate`].
pub const TABLEAU_TOL: f64 = 1e-12;

/// How a step's continuous (dense) output is built.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Interpolant {
    /// Cubic Hermite interpolation from the end values and slopes
    /// (Hairer, Nørsett & Wanner, *Solving ODEs I*, 2nd ed., eq. II.6.7).
    /// Its interpolation error is `O(h^4)`.
    Hermite,
    /// A continuous extension `y(t + θh) = y + h Σ_i k_i Σ_j P[i][j] θ^(j+1)`
    /// with the given coefficient rows `P[i]` (one per stage; at `θ = 1`
    /// each row sums to `b_i`, so that `u(t_new) = y_new`).
    Polynomial(&'static [&'static [f64]]),
    /// A continuous extension that needs extra stages: the polynomial form
    /// of [`Interpolant::Polynomial`] over the `s` stages of the step and the
    /// `m` extra ones. The extra stages are evaluated once per step, when the
    /// step's dense output is first used (`m` more evaluations, counted in
    /// [`Stats::rhs_evals`](crate::Stats::rhs_evals)); a run that uses no
    /// dense output does not pay for them.
    Extended(&'static ExtraStages),
}

/// The extra stages of an [`Interpolant::Extended`] and its polynomial.
///
/// With the step's stages `k_0..k_{s-1}` (for an FSAL tableau `k_{s-1} =
/// f(t + h, y_new)`), extra stage `j` (`j = 0..m`) is
///
/// ```text
/// k_{s+j} = f(t + c[j] h,  y + h Σ_{l < s+j} a[j][l] k_l)
/// u(t + θh) = y + h Σ_{i < s+m} k_i Σ_j p[i][j] θ^(j+1)
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExtraStages {
    /// Nodes of the extra stages (length `m`).
    pub c: &'static [f64],
    /// Row `j` holds the `s + j` weights of the step's stages and of the
    /// extra stages before `j`.
    pub a: &'static [&'static [f64]],
    /// The coefficient rows `P_i`, one per stage (`s + m` rows; at `θ = 1`
    /// row `i < s` sums to `b_i`, an extra stage's row to 0).
    pub p: &'static [&'static [f64]],
}

/// An error estimate that combines two embedded estimates, as Hairer's
/// DOP853 does: with `E_x = Σ_i (Σ_j e_x,j k_j,i / sc_i)^2` (`sc_i` the
/// scale of the error norm, `e_hi` the tableau's `e`, `e_lo` the weights
/// below),
///
/// ```text
/// err = |h| E_hi / sqrt(n (E_hi + weight E_lo))
/// ```
///
/// (`dop853.f`; SciPy's `DOP853._estimate_error_norm`). With `q_hi` and
/// `q_lo` the orders of the two embedded formulas `err` behaves like
/// `h^(2 q_hi - q_lo + 1)` (DOP853: `h^8`), so the controller's exponent is
/// `1/(2 q_hi - q_lo + 1)`; where the low-order estimate is small it is the
/// high-order one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CombinedEstimate {
    /// Weights `e_lo = b - b̂_lo` of the low-order estimate (length `s`).
    pub e_lo: &'static [f64],
    /// Order `q_lo` of `b̂_lo` (below the tableau's `error_order`).
    pub low_order: u32,
    /// Weight of `E_lo` (DOP853: 0.01).
    pub weight: f64,
}

impl CombinedEstimate {
    /// The order `q` the controller sees for a tableau whose own `e` is of
    /// order `q_hi = error_order`: `2 q_hi - q_lo` (exponent `1/(q + 1)`).
    pub fn effective_order(&self, tableau: &ButcherTableau) -> u32 {
        (2 * tableau.error_order).saturating_sub(self.low_order)
    }
}

/// An explicit Runge-Kutta method as Butcher-tableau data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ButcherTableau {
    /// Name of the method.
    pub name: &'static str,
    /// Where the coefficients come from.
    pub source: &'static str,
    /// Nodes `c_i` (length `s`).
    pub c: &'static [f64],
    /// Strictly lower triangular coefficients: row `i` holds `a_i0..a_i(i-1)`
    /// (row 0 is empty).
    pub a: &'static [&'static [f64]],
    /// Weights `b_i` of the propagated solution (length `s`).
    pub b: &'static [f64],
    /// Error weights `e_i = b_i - b̂_i` of an embedded pair (length `s`; the
    /// sign of the whole vector does not matter, the error norm squares the
    /// estimate `h Σ_i e_i k_i`), or `None` for a method without an
    /// embedded estimate.
    pub e: Option<&'static [f64]>,
    /// Order of the propagated solution.
    pub order: u32,
    /// Order `q` of the lower-order member of the pair; the controller uses
    /// the exponent `1/(q+1)`. Equal to `order` for a method without pair.
    pub error_order: u32,
    /// First same as last: the last stage is `f(t + h, y_new)` (the last row
    /// of `a` equals `b`, `b_s = 0`, `c_s = 1`), and it is reused as the
    /// first stage of the next step.
    pub fsal: bool,
    /// Continuous output.
    pub interpolant: Interpolant,
}

impl ButcherTableau {
    /// Number of stages `s`.
    pub const fn stages(&self) -> usize {
        self.c.len()
    }
}

/// Classic fourth-order Runge-Kutta method ("the" RK4).
///
/// Source: W. Kutta, *Beitrag zur näherungsweisen Integration totaler
/// Differentialgleichungen*, Z. Math. Phys. 46 (1901) 435-453; tableau as in
/// J. C. Butcher, *Numerical Methods for ODEs*, 3rd ed. (2016), Sec. 23.
/// Dense output: cubic Hermite (order 4 in the global sense, see crate docs).
pub const RK4: ButcherTableau = ButcherTableau {
    name: "classic RK4",
    source: "Kutta 1901; Butcher 2016 Sec. 23",
    c: &[0.0, 0.5, 0.5, 1.0],
    a: &[&[], &[0.5], &[0.0, 0.5], &[0.0, 0.0, 1.0]],
    b: &[1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0],
    e: None,
    order: 4,
    error_order: 4,
    fsal: false,
    interpolant: Interpolant::Hermite,
};

/// [`DOPRI5`]'s 5th-order weights, also its last row of `a` (FSAL).
const DOPRI5_B: [f64; 7] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
    0.0,
];

/// Dormand-Prince 5(4), FSAL, propagating the 5th-order solution, with its
/// 4th-order continuous extension.
///
/// Source: J. R. Dormand, P. J. Prince, *A family of embedded Runge-Kutta
/// formulae*, J. Comput. Appl. Math. 6 (1980) 19-26 (`c`, `a`, `b`, `b̂`);
/// dense-output coefficients from L. F. Shampine, *Some practical Runge-Kutta
/// formulas*, Math. Comp. 46 (1986) 135-150, in the form used by SciPy's
/// `RK45` (`scipy/integrate/_ivp/rk.py`, arrays `E` and `P`) and by MATLAB's
/// `ode45`.
pub const DOPRI5: ButcherTableau = ButcherTableau {
    name: "Dormand-Prince 5(4)",
    source: "Dormand & Prince 1980; dense output Shampine 1986 as in SciPy RK45",
    c: &[0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0],
    a: &[
        &[],
        &[1.0 / 5.0],
        &[3.0 / 40.0, 9.0 / 40.0],
        &[44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0],
        &[
            19372.0 / 6561.0,
            -25360.0 / 2187.0,
            64448.0 / 6561.0,
            -212.0 / 729.0,
        ],
        &[
            9017.0 / 3168.0,
            -355.0 / 33.0,
            46732.0 / 5247.0,
            49.0 / 176.0,
            -5103.0 / 18656.0,
        ],
        DOPRI5_B.split_at(6).0,
    ],
    b: &DOPRI5_B,
    // SciPy's E (= b̂ - b; the sign does not matter for the norm)
    e: Some(&[
        -71.0 / 57600.0,
        0.0,
        71.0 / 16695.0,
        -71.0 / 1920.0,
        17253.0 / 339200.0,
        -22.0 / 525.0,
        1.0 / 40.0,
    ]),
    order: 5,
    error_order: 4,
    fsal: true,
    interpolant: Interpolant::Polynomial(&[
        &[
            1.0,
            -8048581381.0 / 2820520608.0,
            8663915743.0 / 2820520608.0,
            -12715105075.0 / 11282082432.0,
        ],
        &[0.0, 0.0, 0.0, 0.0],
        &[
            0.0,
            131558114200.0 / 32700410799.0,
            -68118460800.0 / 10900136933.0,
            87487479700.0 / 32700410799.0,
        ],
        &[
            0.0,
            -1754552775.0 / 470086768.0,
            14199869525.0 / 1410260304.0,
            -10690763975.0 / 1880347072.0,
        ],
        &[
            0.0,
            127303824393.0 / 49829197408.0,
            -318862633887.0 / 49829197408.0,
            701980252875.0 / 199316789632.0,
        ],
        &[
            0.0,
            -282668133.0 / 205662961.0,
            2019193451.0 / 616988883.0,
            -1453857185.0 / 822651844.0,
        ],
        &[
            0.0,
            40617522.0 / 29380423.0,
            -110615467.0 / 29380423.0,
            69997945.0 / 29380423.0,
        ],
    ]),
};

/// [`TSIT5`]'s 5th-order weights, also its last row of `a` (FSAL).
const TSIT5_B: [f64; 7] = [
    0.096_460_766_818_065_23,
    0.01,
    0.479_889_650_414_499_6,
    1.379_008_574_103_742,
    -3.290_069_515_436_081,
    2.324_710_524_099_774,
    0.0,
];

/// Tsitouras 5(4), FSAL, propagating the 5th-order solution, with its
/// 4th-order continuous extension. The pair satisfies only the first-column
/// simplifying assumption, which leaves the freedom to make the 5th-order
/// error coefficients smaller than Dormand-Prince's at the same cost
/// (7 stages, 6 evaluations per step).
///
/// Source: Ch. Tsitouras, *Runge-Kutta pairs of order 5(4) satisfying only
/// the first column simplifying assumption*, Comput. Math. Appl. 62 (2011)
/// 770-775, Table 1 (`c`, `a`, `b`, `b̂`; the coefficients to 16 digits as
/// printed there and in OrdinaryDiffEq.jl's `Tsit5`) and the dense-output
/// polynomials `b_i(θ)` of its Section 3, expanded in powers of `θ`.
pub const TSIT5: ButcherTableau = ButcherTableau {
    name: "Tsitouras 5(4)",
    source: "Tsitouras 2011, Comput. Math. Appl. 62:770, Table 1 and Sec. 3",
    c: &[0.0, 0.161, 0.327, 0.9, 0.980_025_540_904_509_7, 1.0, 1.0],
    a: &[
        &[],
        &[0.161],
        &[-0.008_480_655_492_356_989, 0.335_480_655_492_357],
        &[
            2.897_153_057_105_493_5,
            -6.359_448_489_975_075,
            4.362_295_432_869_581_5,
        ],
        &[
            5.325_864_828_439_257,
            -11.748_883_564_062_828,
            7.495_539_342_889_836_5,
            -0.092_495_066_361_755_25,
        ],
        &[
            5.861_455_442_946_42,
            -12.920_969_317_847_11,
            8.159_367_898_576_159,
            -0.071_584_973_281_401,
            -0.028_269_050_394_068_383,
        ],
        TSIT5_B.split_at(6).0,
    ],
    b: &TSIT5_B,
    // b̂ - b (b̂ the 4th-order weights of Table 1; the sign does not matter)
    e: Some(&[
        -0.001_780_011_052_225_771_4,
        -0.000_816_434_459_656_746_9,
        0.007_880_878_010_261_996,
        -0.144_711_007_173_262_9,
        0.582_357_165_452_555_2,
        -0.458_082_105_929_186_95,
        1.0 / 66.0,
    ]),
    order: 5,
    error_order: 4,
    fsal: true,
    interpolant: Interpolant::Polynomial(&[
        &[
            1.0,
            -2.763_706_197_274_826,
            2.913_255_461_821_912_6,
            -1.053_088_497_729_021_6,
        ],
        &[0.0, 0.1317, -0.2234, 0.1017],
        &[
            0.0,
            3.930_296_236_894_751_6,
            -5.941_033_872_131_505,
            2.490_627_285_651_253,
        ],
        &[
            0.0,
            -12.411_077_166_933_676,
            30.338_188_630_282_32,
            -16.548_102_889_244_902,
        ],
        &[
            0.0,
            37.509_313_416_511_04,
            -88.178_904_894_766_4,
            47.379_521_962_819_28,
        ],
        &[
            0.0,
            -27.896_526_289_197_286,
            65.091_894_674_793_66,
            -34.870_657_861_496_61,
        ],
        &[0.0, 1.5, -4.0, 2.5],
    ]),
};

/// [`VERN6`]'s 6th-order weights, also its last row of `a` (FSAL).
const VERN6_B: [f64; 9] = [
    0.034_389_578_683_570_36,
    0.0,
    0.0,
    0.258_262_455_563_350_3,
    0.420_937_118_967_353_7,
    4.405_396_469_669_31,
    -176.483_119_024_298_65,
    172.364_133_401_415_07,
    0.0,
];

/// Verner's "most efficient" 6(5) pair, FSAL (9 stages, 8 evaluations per
/// step), propagating the 6th-order solution, with cubic Hermite dense
/// output.
///
/// Source: J. H. Verner, *Numerically optimal Runge-Kutta pairs with
/// interpolants*, Numer. Algorithms 53 (2010) 383-396; the coefficients of
/// the pair as rational numbers from Verner's own list, as transcribed in
/// OrdinaryDiffEq.jl (`lib/OrdinaryDiffEqVerner/src/verner_tableaus.jl`,
/// `Vern6Tableau(T, T2)`, its exact-rational branch), rounded here to the
/// nearest `f64` (`c`, `a`; `b` is the last row of `a`, the 6th-order
/// weights; `e` is OrdinaryDiffEq's `btilde` = `b̂ - b` with `b̂` the
/// 5th-order weights, which use the FSAL stage).
///
/// Dense output: Verner's interpolants of order 5 and 6 need one and three
/// extra stages per step, which the engine's dense output (a function of
/// the step's own stages) does not evaluate; this method uses the cubic
/// Hermite interpolant from the end values and slopes instead (local order
/// 3, as for Cash-Karp).
pub const VERN6: ButcherTableau = ButcherTableau {
    name: "Verner 6(5) efficient",
    source:
        "Verner 2010, Numer. Algorithms 53:383; rational coefficients as in OrdinaryDiffEq.jl Vern6",
    c: &[
        0.0,
        0.06,
        0.095_933_333_333_333_33,
        0.1439,
        0.4973,
        0.9725,
        0.9995,
        1.0,
        1.0,
    ],
    a: &[
        &[],
        &[0.06],
        &[0.019_239_962_962_962_962, 0.076_693_370_370_370_37],
        &[0.035_975, 0.0, 0.107_925],
        &[
            1.318_683_415_233_148_4,
            0.0,
            -5.042_058_063_628_562,
            4.220_674_648_395_414,
        ],
        &[
            -41.872_591_664_327_516,
            0.0,
            159.432_562_163_137_5,
            -122.119_213_565_010_03,
            5.531_743_066_200_054,
        ],
        &[
            -54.430_156_935_316_504,
            0.0,
            207.067_251_365_018_48,
            -158.610_813_784_59,
            6.991_816_585_950_242,
            -0.018_597_231_062_203_234,
        ],
        &[
            -54.663_741_787_281_98,
            0.0,
            207.952_806_255_389_36,
            -159.288_957_474_499_5,
            7.018_743_740_796_944,
            -0.018_338_785_905_045_722,
            -0.000_511_948_499_788_209_9,
        ],
        VERN6_B.split_at(8).0,
    ],
    b: &VERN6_B,
    // OrdinaryDiffEq's btilde = b̂ - b (b̂ the 5th-order weights; the sign
    // does not matter)
    e: Some(&[
        0.008_623_404_282_200_852,
        0.0,
        0.0,
        -0.019_434_029_953_152_708,
        0.028_450_072_588_037_983,
        -2.109_711_061_065_291,
        103.458_542_899_963_99,
        -101.399_804_619_149_11,
        1.0 / 30.0,
    ]),
    order: 6,
    error_order: 5,
    fsal: true,
    interpolant: Interpolant::Hermite,
};

/// [`BS32`]'s 3rd-order weights, also its last row of `a` (FSAL).
const BS32_B: [f64; 4] = [2.0 / 9.0, 1.0 / 3.0, 4.0 / 9.0, 0.0];

/// Bogacki-Shampine 3(2), FSAL, propagating the 3rd-order solution, with its
/// cubic Hermite continuous extension written as stage weights.
///
/// Source: P. Bogacki, L. F. Shampine, *A 3(2) pair of Runge-Kutta formulas*,
/// Appl. Math. Lett. 2 (1989) 321-325; `E` and `P` as in SciPy's `RK23`
/// (`scipy/integrate/_ivp/rk.py`). Used by MATLAB's `ode23`.
pub const BS32: ButcherTableau = ButcherTableau {
    name: "Bogacki-Shampine 3(2)",
    source: "Bogacki & Shampine 1989; E and P as in SciPy RK23",
    c: &[0.0, 0.5, 0.75, 1.0],
    a: &[&[], &[0.5], &[0.0, 0.75], BS32_B.split_at(3).0],
    b: &BS32_B,
    e: Some(&[5.0 / 72.0, -1.0 / 12.0, -1.0 / 9.0, 1.0 / 8.0]),
    order: 3,
    error_order: 2,
    fsal: true,
    interpolant: Interpolant::Polynomial(&[
        &[1.0, -4.0 / 3.0, 5.0 / 9.0],
        &[0.0, 1.0, -2.0 / 3.0],
        &[0.0, 4.0 / 3.0, -8.0 / 9.0],
        &[0.0, -1.0, 1.0],
    ]),
};

/// Cash-Karp 5(4), propagating the 5th-order solution (local extrapolation),
/// with cubic Hermite dense output.
///
/// Source: J. R. Cash, A. H. Karp, *A variable order Runge-Kutta method for
/// initial value problems with rapidly varying right-hand sides*, ACM Trans.
/// Math. Softw. 16 (1990) 201-222, Table 1 (as reproduced in *Numerical
/// Recipes*, 3rd ed., Sec. 17.2).
pub const CASH_KARP: ButcherTableau = ButcherTableau {
    name: "Cash-Karp 5(4)",
    source: "Cash & Karp 1990, Table 1",
    c: &[0.0, 1.0 / 5.0, 3.0 / 10.0, 3.0 / 5.0, 1.0, 7.0 / 8.0],
    a: &[
        &[],
        &[1.0 / 5.0],
        &[3.0 / 40.0, 9.0 / 40.0],
        &[3.0 / 10.0, -9.0 / 10.0, 6.0 / 5.0],
        &[-11.0 / 54.0, 5.0 / 2.0, -70.0 / 27.0, 35.0 / 27.0],
        &[
            1631.0 / 55296.0,
            175.0 / 512.0,
            575.0 / 13824.0,
            44275.0 / 110592.0,
            253.0 / 4096.0,
        ],
    ],
    b: &[
        37.0 / 378.0,
        0.0,
        250.0 / 621.0,
        125.0 / 594.0,
        0.0,
        512.0 / 1771.0,
    ],
    // b (5th order) - b̂ (4th order: 2825/27648, 0, 18575/48384, 13525/55296, 277/14336, 1/4)
    e: Some(&[
        37.0 / 378.0 - 2825.0 / 27648.0,
        0.0,
        250.0 / 621.0 - 18575.0 / 48384.0,
        125.0 / 594.0 - 13525.0 / 55296.0,
        -277.0 / 14336.0,
        512.0 / 1771.0 - 1.0 / 4.0,
    ]),
    order: 5,
    error_order: 4,
    fsal: false,
    interpolant: Interpolant::Hermite,
};

#[cfg(test)]
mod tests {
    use super::*;

    /// Order conditions up to order 4 (Butcher 2016, Table 312(I)); they are
    /// independent of our engine, so a typo in a coefficient fails here.
    #[test]
    fn order_conditions() {
        for t in [&RK4, &DOPRI5, &TSIT5, &BS32, &CASH_KARP, &DOP853] {
            let s = t.stages();
            let a = |i: usize, j: usize| if j < i { t.a[i][j] } else { 0.0 };
            let b = t.b;
            let c = t.c;
            assert_eq!(t.a.len(), s);
            assert_eq!(b.len(), s);
            for (i, (row, ci)) in t.a.iter().zip(c).enumerate() {
                assert_eq!(row.len(), i, "{} row {i}", t.name);
                assert!(
                    (row.iter().sum::<f64>() - ci).abs() < 1e-14,
                    "{} c[{i}]",
                    t.name
                );
            }
            let sum = |f: &dyn Fn(usize) -> f64| (0..s).map(f).sum::<f64>();
            let conds: Vec<(f64, f64)> = vec![
                (sum(&|i| b[i]), 1.0),
                (sum(&|i| b[i] * c[i]), 0.5),
                (sum(&|i| b[i] * c[i] * c[i]), 1.0 / 3.0),
                (sum(&|i| b[i] * sum(&|j| a(i, j) * c[j])), 1.0 / 6.0),
                (sum(&|i| b[i] * c[i].powi(3)), 0.25),
                (sum(&|i| b[i] * c[i] * sum(&|j| a(i, j) * c[j])), 0.125),
                (sum(&|i| b[i] * sum(&|j| a(i, j) * c[j] * c[j])), 1.0 / 12.0),
                (
                    sum(&|i| b[i] * sum(&|j| a(i, j) * sum(&|k| a(j, k) * c[k]))),
                    1.0 / 24.0,
                ),
            ];
            let n = match t.order {
                3 => 4,
                _ => 8,
            };
            for (k, (got, want)) in conds.iter().take(n).enumerate() {
                assert!((got - want).abs() < 1e-13, "{} condition {k}", t.name);
            }
            if t.order >= 5 {
                // the nine conditions of order 5 (Butcher 2016, Table 312(I))
                let ac = |i: usize| sum(&|j| a(i, j) * c[j]);
                let ac2 = |i: usize| sum(&|j| a(i, j) * c[j] * c[j]);
                let aac = |i: usize| sum(&|j| a(i, j) * ac(j));
                let five: Vec<(f64, f64)> = vec![
                    (sum(&|i| b[i] * c[i].powi(4)), 1.0 / 5.0),
                    (sum(&|i| b[i] * c[i] * c[i] * ac(i)), 1.0 / 10.0),
                    (sum(&|i| b[i] * c[i] * ac2(i)), 1.0 / 15.0),
                    (sum(&|i| b[i] * c[i] * aac(i)), 1.0 / 30.0),
                    (sum(&|i| b[i] * ac(i) * ac(i)), 1.0 / 20.0),
                    (
                        sum(&|i| b[i] * sum(&|j| a(i, j) * c[j].powi(3))),
                        1.0 / 20.0,
                    ),
                    (
                        sum(&|i| b[i] * sum(&|j| a(i, j) * c[j] * ac(j))),
                        1.0 / 40.0,
                    ),
                    (sum(&|i| b[i] * sum(&|j| a(i, j) * ac2(j))), 1.0 / 60.0),
                    (sum(&|i| b[i] * sum(&|j| a(i, j) * aac(j))), 1.0 / 120.0),
                ];
                for (k, (got, want)) in five.iter().enumerate() {
                    assert!(
                        (got - want).abs() < 1e-13,
                        "{} order-5 condition {k}",
                        t.name
                    );
                }
            }
            if let Some(e) = t.e {
                // b̂ = b - e must be consistent of order >= 1 (weights sum to 1)
                assert!(e.iter().sum::<f64>().abs() < 1e-14, "{} e", t.name);
            }
            if let Interpolant::Polynomial(p) = t.interpolant {
                // at θ = 1 the continuous extension reproduces b
                for (i, row) in p.iter().enumerate() {
                    assert!(
                        (row.iter().sum::<f64>() - b[i]).abs() < 1e-12,
                        "{} P",
                        t.name
                    );
                }
            }
        }
    }

    /// The rooted trees up to order `n_max` (Butcher 2016, Sec. 30–31): each
    /// tree is the multiset of its children, stored as indices of earlier
    /// (smaller) trees in non-increasing order, so every tree appears once.
    /// Returns `(children, order)` per tree; 1, 1, 2, 4, 9, 20, 48 trees of
    /// orders 1 to 7.
    fn rooted_trees(n_max: usize) -> Vec<(Vec<usize>, usize)> {
        fn forests(
            trees: &[(Vec<usize>, usize)],
            remaining: usize,
            max_index: usize,
            prefix: &mut Vec<usize>,
            out: &mut Vec<Vec<usize>>,
        ) {
            if remaining == 0 {
                out.push(prefix.clone());
                return;
            }
            for i in (0..=max_index.min(trees.len() - 1)).rev() {
                if trees[i].1 <= remaining {
                    prefix.push(i);
                    forests(trees, remaining - trees[i].1, i, prefix, out);
                    prefix.pop();
                }
            }
        }
        let mut trees: Vec<(Vec<usize>, usize)> = vec![(vec![], 1)];
        for n in 2..=n_max {
            let mut new = Vec::new();
            forests(&trees, n - 1, trees.len() - 1, &mut Vec::new(), &mut new);
            trees.extend(new.into_iter().map(|ch| (ch, n)));
        }
        trees
    }

    /// Largest residual `|Σ_i w_i Φ_i(τ) − θ^n/γ(τ)|` over the trees `τ` of
    /// order `n` (Butcher 2016, Sec. 31: elementary weights `Φ_i(τ) =
    /// Π_{children u} Σ_j a_ij Φ_j(u)`, density `γ(τ) = |τ| Π γ(u)`), for the
    /// strictly lower triangular `a` given by its rows; `θ = 1` for the
    /// weights of a step, `θ` in `(0, 1)` for those of a continuous
    /// extension at `t + θh` (HNW I Sec. II.6: `Σ_i b_i(θ) Φ_i(τ) =
    /// θ^|τ|/γ(τ)`).
    fn residual_in(a: &[&[f64]], w: &[f64], n: usize, theta: f64) -> f64 {
        let s = a.len();
        let trees = rooted_trees(n);
        let mut phi: Vec<Vec<f64>> = Vec::with_capacity(trees.len());
        let mut gamma: Vec<f64> = Vec::with_capacity(trees.len());
        let mut worst = 0.0f64;
        for (children, order) in &trees {
            let mut p = vec![1.0; s];
            let mut g = *order as f64;
            for &u in children {
                for (i, pi) in p.iter_mut().enumerate() {
                    *pi *= (0..i).map(|j| a[i][j] * phi[u][j]).sum::<f64>();
                }
                g *= gamma[u];
            }
            if *order == n {
                let r = w.iter().zip(&p).map(|(wi, pi)| wi * pi).sum::<f64>()
                    - theta.powi(n as i32) / g;
                worst = worst.max(r.abs());
            }
            phi.push(p);
            gamma.push(g);
        }
        worst
    }

    /// [`residual_in`] for the weights `w` of the step of `t`.
    fn worst_residual(t: &ButcherTableau, w: &[f64], n: usize) -> f64 {
        residual_in(t.a, w, n, 1.0)
    }

    /// Every order condition from the rooted trees, for the propagated
    /// weights `b` up to `order` and the embedded weights `b̂ = b ∓ e` up to
    /// `error_order`; and that neither meets all conditions of the next
    /// order (so `order` and `error_order` are the orders, not lower
    /// bounds). Tolerance: the coefficients are `f64` roundings of exact
    /// rationals (which meet the conditions exactly), and each level of a
    /// tree multiplies their rounding errors by the coefficients' size:
    /// `n · 1e-15 · Σ_i |b_i| · max_i Σ_j |a_ij|` at order `n` (for VERN6,
    /// `|b_7|, |b_8| ≈ 175` and rows of `Σ|a| ≈ 430`, 1.5e-10 n; observed
    /// 6.5e-12 (n - 1); for DOPRI5 4e-14 n, observed 4e-16).
    #[test]
    fn order_conditions_from_rooted_trees() {
        let counts: Vec<usize> = (1..=7)
            .map(|n| rooted_trees(7).iter().filter(|(_, o)| *o == n).count())
            .collect();
        assert_eq!(counts, [1, 1, 2, 4, 9, 20, 48]);
        for t in [&RK4, &DOPRI5, &TSIT5, &VERN6, &BS32, &CASH_KARP, &DOP853] {
            let row_abs = |i: usize| t.a[i].iter().map(|x| x.abs()).sum::<f64>();
            let a_max = (0..t.stages()).map(row_abs).fold(1.0, f64::max);
            let b_abs: f64 = t.b.iter().map(|x| x.abs()).sum();
            let tol = |n: usize| n as f64 * 1e-15 * b_abs * a_max;
            let p = t.order as usize;
            for n in 1..=p {
                let r = worst_residual(t, t.b, n);
                assert!(r < tol(n), "{} b, order {n}: residual {r:e}", t.name);
            }
            let r = worst_residual(t, t.b, p + 1);
            assert!(r > 1e-9, "{} b meets order {}: {r:e}", t.name, p + 1);
            let Some(e) = t.e else { continue };
            let q = t.error_order as usize;
            // `e` is b - b̂ or b̂ - b: one of the two signs gives b̂
            let hats: Vec<Vec<f64>> = [1.0, -1.0]
                .iter()
                .map(|sg| t.b.iter().zip(e).map(|(b, e)| b + sg * e).collect())
                .collect();
            let ok = hats.iter().any(|bh| {
                (1..=q).all(|n| worst_residual(t, bh, n) < tol(n))
                    && worst_residual(t, bh, q + 1) > 1e-9
            });
            assert!(ok, "{} b̂ is not of order exactly {q}", t.name);
        }
    }

    /// DOP853's pair, estimate and dense output.
    mod dop853 {
        use super::*;

        /// Tolerance of the order conditions of DOP853, as in
        /// `order_conditions_from_rooted_trees`: `n · 1e-15 · Σ|w| · max_i Σ_j
        /// |a_ij|` (for DOP853 `Σ|b| = 13`, rows up to `Σ|a| = 96`: 1.3e-12 n).
        fn tol(a: &[&[f64]], w: &[f64], n: usize) -> f64 {
            let a_max = a
                .iter()
                .map(|r| r.iter().map(|x| x.abs()).sum::<f64>())
                .fold(1.0, f64::max);
            n as f64 * 1e-15 * w.iter().map(|x| x.abs()).sum::<f64>() * a_max
        }

        /// The pair of HNW I Chap. II / `dop853.f` is "8(5,3)": `b` of order 8
        /// (all 286 conditions of order 9 are not met), `b̂_5 = b ∓ e` of order
        /// exactly 5 and `b̂_3 = b - e_3` of order exactly 3 (both signs of `e`
        /// tried, as for the other pairs).
        #[test]
        fn dop853_is_an_8_5_3_pair() {
            let t = &DOP853;
            for n in 1..=8 {
                let r = residual_in(t.a, t.b, n, 1.0);
                assert!(r < tol(t.a, t.b, n), "b order {n}: {r:e}");
            }
            assert!(residual_in(t.a, t.b, 9, 1.0) > 1e-9, "b meets order 9");
            let e5 = t.e.unwrap();
            let hat = |e: &[f64], sg: f64| -> Vec<f64> {
                t.b.iter().zip(e).map(|(b, e)| b + sg * e).collect()
            };
            let exactly = |w: &[f64], q: usize| {
                (1..=q).all(|n| residual_in(t.a, w, n, 1.0) < tol(t.a, w, n))
                    && residual_in(t.a, w, q + 1, 1.0) > 1e-9
            };
            assert!(
                exactly(&hat(e5, 1.0), 5) || exactly(&hat(e5, -1.0), 5),
                "b̂_5 is not of order exactly 5"
            );
            assert!(
                exactly(&hat(DOP853_ESTIMATE.e_lo, -1.0), 3),
                "b - e_3 is not of order exactly 3"
            );
            assert_eq!(DOP853_ESTIMATE.effective_order(t), 7);
        }

        /// The continuous extension over the 16 stages (13 of the step, 3
        /// extra) meets every order condition up to order 7 at each `θ`,
        /// `Σ_i b_i(θ) Φ_i(τ) = θ^|τ|/γ(τ)` (HNW I Sec. II.6), and not all of
        /// order 8 (so its order is 7, the order `dop853.f` states).
        #[test]
        fn dop853_dense_output_is_of_order_7() {
            let Interpolant::Extended(x) = DOP853.interpolant else {
                panic!("DOP853 has no extended interpolant");
            };
            let mut a: Vec<&[f64]> = DOP853.a.to_vec();
            a.extend_from_slice(x.a);
            assert_eq!(a.len(), 16);
            for (j, (row, c)) in x.a.iter().zip(x.c).enumerate() {
                assert!((row.iter().sum::<f64>() - c).abs() < 1e-14, "extra c[{j}]");
            }
            for theta in [0.1, 0.3, 0.5, 0.77, 0.9, 1.0] {
                // b_i(θ) = θ Σ_j P_ij θ^j
                let w: Vec<f64> =
                    x.p.iter()
                        .map(|row| theta * row.iter().rev().fold(0.0, |acc, &c| acc * theta + c))
                        .collect();
                let big = tol(&a, &w, 1) * 10.0;
                for n in 1..=7 {
                    let r = residual_in(&a, &w, n, theta);
                    assert!(r < big * n as f64, "θ = {theta}, order {n}: {r:e}");
                }
                if theta < 1.0 {
                    let r = residual_in(&a, &w, 8, theta);
                    assert!(r > 1e-9, "θ = {theta} meets order 8: {r:e}");
                }
            }
        }
    }
}
