//! What the model crate's numerical studies share: the output rate and the signal error
//! against a reference (the studied model is `faults::outer_spall`).

/// Output sample rate of the studies, Hz.
pub const FS: f64 = 48_000.0;

/// Samples of the start-up transient left out of [`rel_rms_diff`] (40 ms at [`FS`]).
pub const SKIP: usize = (0.04 * FS) as usize;

/// `‖a − r‖ / ‖r‖` over the samples after the start-up transient ([`SKIP`]).
pub fn rel_rms_diff(a: &[f64], r: &[f64]) -> f64 {
    let (mut d2, mut r2) = (0.0, 0.0);
    for (x, y) in a[SKIP..].iter().zip(&r[SKIP..]) {
        d2 += (x - y) * (x - y);
        r2 += y * y;
    }
    (d2 / r2).sqrt()
}
