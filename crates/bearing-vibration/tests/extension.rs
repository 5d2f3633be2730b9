//! Extension from outside the crates: a Butcher tableau and a defect profile defined
//! here, in a user's crate, run through the facade's `Scenario` with no facade change.
//!
//! References: Merson's 4(3) tableau (R. H. Merson, *An operational method for the study
//! of integration processes*, Proc. Symp. Data Processing, Weapons Research Establishment,
//! Salisbury, 1957; reproduced in Hairer, Nørsett & Wanner, *Solving ODEs I*, 2nd ed.,
//! Sec. II.4); the kinematic ball-pass
//! frequency of the outer race `BPFO = z/2 (1 − D cos α / d_m) f_r` (Harris & Kotzalas,
//! *Rolling Bearing Analysis*, ch. 8): a defect fixed on the outer race is struck once per
//! ball pass, so the envelope spectrum shows BPFO and its harmonics whatever the defect's
//! shape and whatever (accurate) integrator is used.

use bearing_vibration::bearing_kinematics::ParameterError;
use bearing_vibration::bearing_model::{DefectProfile, Race};
use bearing_vibration::diagnostics::frequencies::{Line, LineKey};
use bearing_vibration::ode::tableau::{ButcherTableau, Interpolant};
use bearing_vibration::ode::AdaptiveRk;
use bearing_vibration::{Bearing, EnvelopeAnalysis, Error, Scenario};

/// Merson's 4(3) pair ("Kutta-Merson"), propagating the 4th-order solution, with the
/// embedded 3rd-order weights `b̂ = (1/10, 0, 3/10, 2/5, 1/5)` and `e = b − b̂` (see the
/// module docs for the source).
static MERSON_43: ButcherTableau = ButcherTableau {
    name: "Merson 4(3), user-defined",
    source: "Merson 1957; HNW I Sec. II.4",
    c: &[0.0, 1.0 / 3.0, 1.0 / 3.0, 0.5, 1.0],
    a: &[
        &[],
        &[1.0 / 3.0],
        &[1.0 / 6.0, 1.0 / 6.0],
        &[0.125, 0.0, 0.375],
        &[0.5, 0.0, -1.5, 2.0],
    ],
    b: &[1.0 / 6.0, 0.0, 0.0, 2.0 / 3.0, 1.0 / 6.0],
    e: Some(&[1.0 / 6.0 - 0.1, 0.0, -0.3, 2.0 / 3.0 - 0.4, 1.0 / 6.0 - 0.2]),
    order: 4,
    error_order: 3,
    fsal: false,
    interpolant: Interpolant::Hermite,
};

/// A V-shaped notch: the ball centre drops linearly to `depth_m` at the centre,
/// `h(s) = d (1 − |s| / (a/2))` for `|s| < a/2`, limited by the ball's chord sag over the
/// opening. It refuses balls too small to bridge half the opening.
#[derive(Debug, Clone, Copy)]
struct VNotch {
    length_m: f64,
    depth_m: f64,
}

impl DefectProfile for VNotch {
    fn half_length_m(&self) -> f64 {
        0.5 * self.length_m
    }

    fn ball_centre_drop(&self, s_m: f64, ball_radius_m: f64) -> (f64, f64) {
        let half = 0.5 * self.length_m;
        let u = half - s_m.abs();
        if u <= 0.0 {
            return (0.0, 0.0);
        }
        let sag = ball_radius_m - (ball_radius_m * ball_radius_m - half * half).sqrt();
        let h = self.depth_m * u / half;
        if h >= sag {
            (sag, 0.0)
        } else {
            (h, -s_m.signum() * self.depth_m / half)
        }
    }

    fn check_ball_radius(&self, ball_radius_m: f64) -> Result<(), ParameterError> {
        if 0.5 * self.length_m < ball_radius_m {
            Ok(())
        } else {
            Err(ParameterError::new(
                "notch_length_m",
                self.length_m,
                "half the notch must be shorter than the ball radius",
            ))
        }
    }
}

/// The paper preset with `defect` at 270°, 0.3 s at 20 kHz, fixed band `[4 BPFO, 9 kHz]`.
fn scenario(notch: VNotch) -> Result<Scenario, Error> {
    let s = Scenario::new(Bearing::PaperTableI)?
        .with_defect(Race::Outer, 270.0, notch)?
        .with_duration_s(0.3)?;
    let bpfo = s.frequencies()?.bpfo;
    Ok(s.with_analysis(EnvelopeAnalysis::new().with_band(4.0 * bpfo, 9000.0)?))
}

/// Asserts the outer-race signature: BPFO and 2×, 3× BPFO within one bin (the 1/0.2 s
/// resolution, 5 Hz) of the kinematic frequency and 10 dB over their background.
fn assert_outer_race_signature(r: &bearing_vibration::ScenarioResult, what: &str) {
    let df = r.analysis.spectrum.frequency_step_hz;
    for h in 1..=3 {
        let key = LineKey::new(Line::Bpfo, h).unwrap();
        let e = r.analysis.line(key).unwrap();
        let expected = h as f64 * r.frequencies.bpfo;
        assert!(
            (e.detected_hz - expected).abs() <= df,
            "{what}: {key} at {} Hz, kinematic {expected} Hz",
            e.detected_hz
        );
        assert!(e.level_db > 10.0, "{what}: {key} only {} dB", e.level_db);
    }
}

#[test]
fn user_tableau_and_user_profile_run_through_the_facade() {
    let notch = VNotch {
        length_m: 3e-3,
        depth_m: 50e-6,
    };
    let user_integrator = AdaptiveRk::new(&MERSON_43)
        .unwrap()
        .with_rtol(1e-6)
        .unwrap()
        .with_atol(1e-12)
        .unwrap();
    let s = scenario(notch).unwrap();
    let default_run = s.run().unwrap();
    let user_run = s.with_integrator(user_integrator).run().unwrap();
    assert_outer_race_signature(&default_run, "user profile, Dormand-Prince");
    assert_outer_race_signature(&user_run, "user profile, user tableau");
    assert!(user_run.signal.stats.accepted > 0 && user_run.signal.ay.iter().all(|a| a.is_finite()));
}

#[test]
fn a_user_profile_can_reject_the_models_balls() {
    // The paper's balls have a radius of 3.915 mm; a notch 10 mm long cannot be bridged.
    let wide = VNotch {
        length_m: 10e-3,
        depth_m: 50e-6,
    };
    let err = scenario(wide).and_then(|s| Ok(s.run()?)).unwrap_err();
    let msg = err.to_string();
    assert!(
        msg.contains("notch_length_m") && msg.contains("0.01"),
        "{msg}"
    );
}
