//! Parameter sweeps run in parallel with rayon, deterministic whatever the thread count.
//!
//! Determinism comes from three rules: every sweep point is an independent pure function
//! of its input (no shared random-number generator, no shared mutable state); the results
//! are collected **in input order** (rayon's indexed `collect` keeps order); and each
//! point's computation is itself sequential, so its floating-point operations happen in the
//! same order on any thread. Running with 1 thread or 8 therefore gives bit-identical
//! results (tested).
//!
//! [`par_map`] is the engine; [`Axis`] + [`sweep`] vary one parameter of a
//! [`Scenario`] (defect angle, shaft speed or radial load) and return the
//! analysed result of every point. To bound the number of threads, run inside a local pool:
//!
//! ```
//! use bearing_simulation::sweep::par_map;
//! let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
//! let squares = pool.install(|| par_map(&[1.0, 2.0, 3.0], |x| x * x));
//! assert_eq!(squares, [1.0, 4.0, 9.0]);
//! ```

use rayon::prelude::*;

use ode::Integrator;

use crate::scenario::{Scenario, ScenarioResult};
use crate::Error;

/// Applies `f` to every input in parallel (on the current rayon pool) and returns the
/// outputs in input order.
pub fn par_map<P, R, F>(inputs: &[P], f: F) -> Vec<R>
where
    P: Sync,
    R: Send,
    F: Fn(&P) -> R + Sync + Send,
{
    inputs.par_iter().map(f).collect()
}

/// The parameter a [`sweep`] varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Axis {
    /// Angular position of every defect, degrees (paper convention: 0° = +x, 90° top,
    /// 270° bottom = load zone). With several defects, each is set to the value.
    DefectAngleDeg,
    /// Shaft speed, rpm.
    ShaftSpeedRpm,
    /// Radial load, N (acting towards 270°).
    RadialLoadN,
}

impl Axis {
    /// Returns a copy of `base` with this parameter set to `value`, through the
    /// scenario's validated setter.
    ///
    /// # Errors
    /// The setter's, for a value out of range.
    pub fn apply<I: Integrator + Clone>(
        self,
        base: &Scenario<I>,
        value: f64,
    ) -> Result<Scenario<I>, Error> {
        let s = base.clone();
        match self {
            Axis::DefectAngleDeg => s.with_defects_at_deg(value),
            Axis::ShaftSpeedRpm => s.with_shaft_rpm(value),
            Axis::RadialLoadN => s.with_load_n(value),
        }
    }
}

/// Runs `base` once per value of `axis`, in parallel, returning the results in the order of
/// `values`. Each point is simulated and analysed by [`Scenario::run`].
///
/// ```
/// use bearing_simulation::sweep::{sweep, Axis};
/// use bearing_simulation::{Bearing, EnvelopeAnalysis, Scenario};
/// # fn main() -> Result<(), bearing_simulation::Error> {
/// let base = Scenario::new(Bearing::PaperTableI)?
///     .with_paper_defect_deg(0.0)?
///     .with_duration_s(0.3)?
///     .with_analysis(EnvelopeAnalysis::new().with_band(430.0, 9000.0)?);
/// let results = sweep(&base, Axis::DefectAngleDeg, &[0.0, 90.0, 180.0, 270.0])?;
/// let peaks: Vec<f64> = results.iter().map(|r| r.analysis.indicators.peak).collect();
/// assert!(peaks[3] > peaks[0] && peaks[3] > peaks[1]); // load zone strongest
/// # Ok(())
/// # }
/// ```
///
/// # Errors
/// The first error (in input order) of any point.
pub fn sweep<I: Integrator + Clone + Sync>(
    base: &Scenario<I>,
    axis: Axis,
    values: &[f64],
) -> Result<Vec<ScenarioResult>, Error> {
    par_map(values, |&v| axis.apply(base, v)?.run())
        .into_iter()
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn par_map_keeps_order_for_any_thread_count() {
        let inputs: Vec<u64> = (0..500).collect();
        // A per-point computation whose result depends on summation order if reordered.
        let f = |&i: &u64| {
            (0..1000u64)
                .map(|k| ((i * 7919 + k) as f64).sqrt())
                .sum::<f64>()
        };
        let one = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap()
            .install(|| par_map(&inputs, f));
        let four = rayon::ThreadPoolBuilder::new()
            .num_threads(4)
            .build()
            .unwrap()
            .install(|| par_map(&inputs, f));
        let serial: Vec<f64> = inputs.iter().map(f).collect();
        assert_eq!(one, serial);
        assert_eq!(four, serial);
    }
}
