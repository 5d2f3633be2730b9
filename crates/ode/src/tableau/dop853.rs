//! Hairer's DOP853: the Dormand-Prince 8(5,3) pair, its error estimate and
//! its 7th-order dense output, as data for the engine.
//!
//! Source: E. Hairer, S. P. Nørsett, G. Wanner, *Solving Ordinary
//! Differential Equations I*, 2nd ed., Springer 1993, Chap. II (the
//! method of J. R. Dormand and P. J. Prince, order 8 with embedded
//! formulas of orders 5 and 3, its error estimate and its dense output of
//! order 7 with three extra stages), and Hairer's code `dop853.f`, which
//! that book describes (Université de Genève), whose coefficients are printed below digit for
//! digit as in that code (and in SciPy's transcription,
//! `scipy/integrate/_ivp/dop853_coefficients.py`): `c`, `a` (`A`,
//! `A_EXTRA` for the stages 14 to 16), `b` (the 13th row of `a`, FSAL),
//! `ER*` (here `E5`), `BHH*` (here `BHH`) and `D4*` to `D7*` (here `D`).
//! Their `f64` values are the compiler's roundings of those decimals.
//!
//! The power-basis rows of the continuous extension are computed from
//! `dop853.f`'s form at compile time (see [`dense_rows`]); the order
//! conditions of the pair, of both embedded formulas and of the continuous
//! extension are checked against the rooted trees in the tests of
//! `tableau.rs`.

// the digits as printed in dop853.f, beyond what an f64 holds, so that the
// transcription can be checked against the source digit for digit
#![allow(clippy::excessive_precision)]

use super::{ButcherTableau, CombinedEstimate, ExtraStages, Interpolant};

const C: [f64; 13] = [
    0.0,
    0.526001519587677318785587544488e-01,
    0.789002279381515978178381316732e-01,
    0.118350341907227396726757197510,
    0.281649658092772603273242802490,
    0.333333333333333333333333333333,
    0.25,
    0.307692307692307692307692307692,
    0.651282051282051282051282051282,
    0.6,
    0.857142857142857142857142857142,
    1.0,
    1.0,
];
const C_EXTRA: [f64; 3] = [0.1, 0.2, 0.777777777777777777777777777778];
const A: [&[f64]; 13] = [
    &[],
    &[5.26001519587677318785587544488e-2],
    &[
        1.97250569845378994544595329183e-2,
        5.91751709536136983633785987549e-2,
    ],
    &[
        2.95875854768068491816892993775e-2,
        0.0,
        8.87627564304205475450678981324e-2,
    ],
    &[
        2.41365134159266685502369798665e-1,
        0.0,
        -8.84549479328286085344864962717e-1,
        9.24834003261792003115737966543e-1,
    ],
    &[
        3.7037037037037037037037037037e-2,
        0.0,
        0.0,
        1.70828608729473871279604482173e-1,
        1.25467687566822425016691814123e-1,
    ],
    &[
        3.7109375e-2,
        0.0,
        0.0,
        1.70252211019544039314978060272e-1,
        6.02165389804559606850219397283e-2,
        -1.7578125e-2,
    ],
    &[
        3.70920001185047927108779319836e-2,
        0.0,
        0.0,
        1.70383925712239993810214054705e-1,
        1.07262030446373284651809199168e-1,
        -1.53194377486244017527936158236e-2,
        8.27378916381402288758473766002e-3,
    ],
    &[
        6.24110958716075717114429577812e-1,
        0.0,
        0.0,
        -3.36089262944694129406857109825,
        -8.68219346841726006818189891453e-1,
        2.75920996994467083049415600797e1,
        2.01540675504778934086186788979e1,
        -4.34898841810699588477366255144e1,
    ],
    &[
        4.77662536438264365890433908527e-1,
        0.0,
        0.0,
        -2.48811461997166764192642586468,
        -5.90290826836842996371446475743e-1,
        2.12300514481811942347288949897e1,
        1.52792336328824235832596922938e1,
        -3.32882109689848629194453265587e1,
        -2.03312017085086261358222928593e-2,
    ],
    &[
        -9.3714243008598732571704021658e-1,
        0.0,
        0.0,
        5.18637242884406370830023853209,
        1.09143734899672957818500254654,
        -8.14978701074692612513997267357,
        -1.85200656599969598641566180701e1,
        2.27394870993505042818970056734e1,
        2.49360555267965238987089396762,
        -3.0467644718982195003823669022,
    ],
    &[
        2.27331014751653820792359768449,
        0.0,
        0.0,
        -1.05344954667372501984066689879e1,
        -2.00087205822486249909675718444,
        -1.79589318631187989172765950534e1,
        2.79488845294199600508499808837e1,
        -2.85899827713502369474065508674,
        -8.87285693353062954433549289258,
        1.23605671757943030647266201528e1,
        6.43392746015763530355970484046e-1,
    ],
    &[
        5.42937341165687622380535766363e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        4.45031289275240888144113950566,
        1.89151789931450038304281599044,
        -5.8012039600105847814672114227,
        3.1116436695781989440891606237e-1,
        -1.52160949662516078556178806805e-1,
        2.01365400804030348374776537501e-1,
        4.47106157277725905176885569043e-2,
    ],
];
const A_EXTRA: [&[f64]; 3] = [
    &[
        5.61675022830479523392909219681e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        2.53500210216624811088794765333e-1,
        -2.46239037470802489917441475441e-1,
        -1.24191423263816360469010140626e-1,
        1.5329179827876569731206322685e-1,
        8.20105229563468988491666602057e-3,
        7.56789766054569976138603589584e-3,
        -8.298e-3,
    ],
    &[
        3.18346481635021405060768473261e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        2.83009096723667755288322961402e-2,
        5.35419883074385676223797384372e-2,
        -5.49237485713909884646569340306e-2,
        0.0,
        0.0,
        -1.08347328697249322858509316994e-4,
        3.82571090835658412954920192323e-4,
        -3.40465008687404560802977114492e-4,
        1.41312443674632500278074618366e-1,
    ],
    &[
        -4.28896301583791923408573538692e-1,
        0.0,
        0.0,
        0.0,
        0.0,
        -4.69762141536116384314449447206,
        7.68342119606259904184240953878,
        4.06898981839711007970213554331,
        3.56727187455281109270669543021e-1,
        0.0,
        0.0,
        0.0,
        -1.39902416515901462129418009734e-3,
        2.9475147891527723389556272149,
        -9.15095847217987001081870187138,
    ],
];
const E5: [f64; 13] = [
    0.1312004499419488073250102996e-1,
    0.0,
    0.0,
    0.0,
    0.0,
    -0.1225156446376204440720569753e+1,
    -0.4957589496572501915214079952,
    0.1664377182454986536961530415e+1,
    -0.3503288487499736816886487290,
    0.3341791187130174790297318841,
    0.8192320648511571246570742613e-1,
    -0.2235530786388629525884427845e-1,
    0.0,
];
const BHH: [(usize, f64); 3] = [
    (0, 0.244094488188976377952755905512),
    (8, 0.733846688281611857341361741547),
    (11, 0.220588235294117647058823529412e-1),
];
const D: [[f64; 16]; 4] = [
    [
        -0.84289382761090128651353491142e+1,
        0.0,
        0.0,
        0.0,
        0.0,
        0.56671495351937776962531783590,
        -0.30689499459498916912797304727e+1,
        0.23846676565120698287728149680e+1,
        0.21170345824450282767155149946e+1,
        -0.87139158377797299206789907490,
        0.22404374302607882758541771650e+1,
        0.63157877876946881815570249290,
        -0.88990336451333310820698117400e-1,
        0.18148505520854727256656404962e+2,
        -0.91946323924783554000451984436e+1,
        -0.44360363875948939664310572000e+1,
    ],
    [
        0.10427508642579134603413151009e+2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.24228349177525818288430175319e+3,
        0.16520045171727028198505394887e+3,
        -0.37454675472269020279518312152e+3,
        -0.22113666853125306036270938578e+2,
        0.77334326684722638389603898808e+1,
        -0.30674084731089398182061213626e+2,
        -0.93321305264302278729567221706e+1,
        0.15697238121770843886131091075e+2,
        -0.31139403219565177677282850411e+2,
        -0.93529243588444783865713862664e+1,
        0.35816841486394083752465898540e+2,
    ],
    [
        0.19985053242002433820987653617e+2,
        0.0,
        0.0,
        0.0,
        0.0,
        -0.38703730874935176555105901742e+3,
        -0.18917813819516756882830838328e+3,
        0.52780815920542364900561016686e+3,
        -0.11573902539959630126141871134e+2,
        0.68812326946963000169666922661e+1,
        -0.10006050966910838403183860980e+1,
        0.77771377980534432092869265740,
        -0.27782057523535084065932004339e+1,
        -0.60196695231264120758267380846e+2,
        0.84320405506677161018159903784e+2,
        0.11992291136182789328035130030e+2,
    ],
    [
        -0.25693933462703749003312586129e+2,
        0.0,
        0.0,
        0.0,
        0.0,
        -0.15418974869023643374053993627e+3,
        -0.23152937917604549567536039109e+3,
        0.35763911791061412378285349910e+3,
        0.93405324183624310003907691704e+2,
        -0.37458323136451633156875139351e+2,
        0.10409964950896230045147246184e+3,
        0.29840293426660503123344363579e+2,
        -0.43533456590011143754432175058e+2,
        0.96324553959188282948394950600e+2,
        -0.39177261675615439165231486172e+2,
        -0.14972683625798562581422125276e+3,
    ],
];

/// `b`: the 13th row of `a` (the FSAL stage), and `b_13 = 0`.
const B: [f64; 13] = {
    let mut b = [0.0; 13];
    let mut j = 0;
    while j < 12 {
        b[j] = A[12][j];
        j += 1;
    }
    b
};

/// `e_3 = b - b̂_3`: `b̂_3` has the weights `BHH` on the stages 1, 9 and 12.
const E3: [f64; 13] = {
    let mut e = B;
    let mut l = 0;
    while l < BHH.len() {
        e[BHH[l].0] -= BHH[l].1;
        l += 1;
    }
    e
};

/// Coefficients of `θ^0..θ^7` in `θ^p (1 - θ)^q` (`p + q <= 7`).
const fn basis(p: usize, q: usize) -> [f64; 8] {
    let mut out = [0.0; 8];
    let (mut m, mut binom, mut sign) = (0, 1.0, 1.0);
    while m <= q {
        out[p + m] = sign * binom;
        binom = binom * (q - m) as f64 / (m + 1) as f64;
        sign = -sign;
        m += 1;
    }
    out
}

/// The continuous extension of `dop853.f` (subroutine `CONTD8` and the
/// preparation of `CONT` in `DP86CO`) in the engine's power basis,
/// `u(t + θh) = y + h Σ_i k_i Σ_{j=1..7} P_ij θ^j` over the 16 stages
/// (`k_13 = f(t + h, y_new)`, `k_14..k_16` the extra stages). `dop853.f`
/// writes, with `Δy = y_new - y = h Σ b_i k_i`, `s = θ`, `s1 = 1 - θ`,
///
/// ```text
/// u = y + s (r2 + s1 (r3 + s (r4 + s1 (r5 + s (r6 + s1 (r7 + s r8))))))
/// r2 = Δy,  r3 = h k_1 - Δy,  r4 = 2 Δy - h (k_1 + k_13),  r5..r8 = h Σ_i D[0..4][i] k_i
/// ```
///
/// so that `r2 .. r8` multiply `θ, θ s1, θ² s1, θ² s1², θ³ s1², θ³ s1³,
/// θ⁴ s1³`; stage `i` enters `r2, r3, r4` with `b_i`, `δ_i1 - b_i`,
/// `2 b_i - δ_i1 - δ_i13`.
const fn dense_rows() -> [[f64; 7]; 16] {
    let basis = [
        basis(1, 0),
        basis(1, 1),
        basis(2, 1),
        basis(2, 2),
        basis(3, 2),
        basis(3, 3),
        basis(4, 3),
    ];
    let mut rows = [[0.0; 7]; 16];
    let mut i = 0;
    while i < 16 {
        let b = if i < 13 { B[i] } else { 0.0 };
        let first = if i == 0 { 1.0 } else { 0.0 };
        let fsal = if i == 12 { 1.0 } else { 0.0 };
        let w = [
            b,
            first - b,
            2.0 * b - first - fsal,
            D[0][i],
            D[1][i],
            D[2][i],
            D[3][i],
        ];
        let mut r = 0;
        while r < 7 {
            let mut j = 1;
            while j < 8 {
                rows[i][j - 1] += w[r] * basis[r][j];
                j += 1;
            }
            r += 1;
        }
        i += 1;
    }
    rows
}

/// The rows `P_i` of [`dense_rows`].
const P: [[f64; 7]; 16] = dense_rows();

/// [`P`] as the slices of [`ExtraStages::p`].
const P_ROWS: [&[f64]; 16] = [
    &P[0], &P[1], &P[2], &P[3], &P[4], &P[5], &P[6], &P[7], &P[8], &P[9], &P[10], &P[11], &P[12],
    &P[13], &P[14], &P[15],
];

/// DOP853's dense output: the three extra stages of `dop853.f` (nodes
/// `c_14 = 0.1`, `c_15 = 0.2`, `c_16 = 7/9`, evaluated once per step when
/// the dense output is first used) and the continuous extension of order 7
/// over the 16 stages (HNW I Chap. II; `dop853.f`).
pub const DOP853_DENSE: ExtraStages = ExtraStages {
    c: &C_EXTRA,
    a: &A_EXTRA,
    p: &P_ROWS,
};

/// Dormand-Prince 8(5,3), FSAL (13 stages, 12 evaluations per step),
/// propagating the 8th-order solution; `e` holds the weights of the
/// 5th-order estimate (`ER*` of `dop853.f`), `error_order` is 5. Its dense
/// output of order 7 needs three more evaluations per step
/// ([`DOP853_DENSE`]), made only when a step's dense output is used.
///
/// As an embedded pair on its own (for example through
/// [`AdaptiveRk`](crate::AdaptiveRk)) the step size follows the 5th-order
/// estimate alone; the method [`DormandPrince853`](crate::DormandPrince853)
/// combines it with the 3rd-order one as Hairer's code does
/// ([`DOP853_ESTIMATE`]).
///
/// Source: HNW I Chap. II and Hairer's `dop853.f` (module docs).
pub const DOP853: ButcherTableau = ButcherTableau {
    name: "Dormand-Prince 8(5,3)",
    source: "Hairer, Nørsett & Wanner I Chap. II; coefficients of Hairer's dop853.f",
    c: &C,
    a: &A,
    b: &B,
    e: Some(&E5),
    order: 8,
    error_order: 5,
    fsal: true,
    interpolant: Interpolant::Extended(&DOP853_DENSE),
};

/// DOP853's error estimate (`dop853.f`, HNW I Chap. II): the 5th-order
/// estimate `e_5` ([`DOP853`]'s `e`) and the 3rd-order one `e_3 = b - b̂_3`
/// (`b̂_3` from `BHH1..3` on the stages 1, 9 and 12), combined with weight
/// 0.01 into an estimate that behaves like `h^8`.
pub const DOP853_ESTIMATE: CombinedEstimate = CombinedEstimate {
    e_lo: &E3,
    low_order: 3,
    weight: 0.01,
};
