//! Non-stiff test problems of Hairer, Nørsett & Wanner, *Solving ODEs I*,
//! 2nd ed. (HNW I), as right-hand sides on slices: the Arenstorf orbit, the
//! Pleiades, the Lorenz system and Van der Pol. One home for the tests
//! (through `common`) and the work-precision bench (`#[path]`).

use ode::State;

/// A right-hand side on slices (for `ode` through [`system`], and for
/// `ode_solvers`).
pub type Rhs = fn(f64, &[f64], &mut [f64]);

/// `f` as an `ode` system on any state type.
pub fn system<S: State>(f: Rhs) -> impl Fn(f64, &S, &mut S) + Copy {
    move |t: f64, y: &S, d: &mut S| f(t, y.as_slice(), d.as_mut_slice())
}

/// The Arenstorf orbit's mass ratio (HNW I eq. II.0.1).
pub const MU: f64 = 0.012277471;
/// One period (HNW I eq. II.0.1: 17.0652165601579625588917206249, rounded to f64).
pub const T_ARENSTORF: f64 = 17.065_216_560_157_964;
/// The initial state, also the exact end state after one period.
pub const Y0_ARENSTORF: [f64; 4] = [0.994, 0.0, 0.0, -2.001_585_106_379_082_4];

/// Arenstorf orbit (HNW I Sec. II.0, eq. 0.1).
pub fn arenstorf(_t: f64, y: &[f64], d: &mut [f64]) {
    const MUP: f64 = 1.0 - MU;
    let (x, yy, vx, vy) = (y[0], y[1], y[2], y[3]);
    let d1 = ((x + MU).powi(2) + yy * yy).powf(1.5);
    let d2 = ((x - MUP).powi(2) + yy * yy).powf(1.5);
    d[0] = vx;
    d[1] = vy;
    d[2] = x + 2.0 * vy - MUP * (x + MU) / d1 - MU * (x - MUP) / d2;
    d[3] = yy - 2.0 * vx - MUP * yy / d1 - MU * yy / d2;
}

/// Pleiades (HNW I Sec. II.10, problem PLEI):
/// `x_i'' = Σ_{j≠i} m_j (x_j - x_i) / r_ij^3`, `m_i = i`; state
/// `(x_1..7, y_1..7, x'_1..7, y'_1..7)`.
pub fn pleiades(_t: f64, y: &[f64], d: &mut [f64]) {
    let (x, yy) = (&y[0..7], &y[7..14]);
    d[..14].copy_from_slice(&y[14..28]);
    for i in 0..7 {
        let (mut ax, mut ay) = (0.0, 0.0);
        for j in 0..7 {
            if j != i {
                let (dx, dy) = (x[j] - x[i], yy[j] - yy[i]);
                let r2 = dx * dx + dy * dy;
                let w = (j + 1) as f64 / (r2 * r2.sqrt());
                ax += w * dx;
                ay += w * dy;
            }
        }
        d[14 + i] = ax;
        d[21 + i] = ay;
    }
}

/// The Pleiades' initial state.
pub const Y0_PLEIADES: [f64; 28] = [
    3.0, 3.0, -1.0, -3.0, 2.0, -2.0, 2.0, // x
    3.0, -3.0, 2.0, 0.0, 0.0, -4.0, 4.0, // y
    0.0, 0.0, 0.0, 0.0, 0.0, 1.75, -1.5, // x'
    0.0, 0.0, 0.0, -1.25, 1.0, 0.0, 0.0, // y'
];

/// Lorenz system, σ = 10, ρ = 28, β = 8/3 (HNW I Sec. II.10, problem LRNZ).
pub fn lorenz(_t: f64, y: &[f64], d: &mut [f64]) {
    d[0] = 10.0 * (y[1] - y[0]);
    d[1] = y[0] * (28.0 - y[2]) - y[1];
    d[2] = y[0] * y[1] - 8.0 / 3.0 * y[2];
}

/// Van der Pol, μ = 1.
pub fn vdp(_t: f64, y: &[f64], d: &mut [f64]) {
    d[0] = y[1];
    d[1] = (1.0 - y[0] * y[0]) * y[1] - y[0];
}
