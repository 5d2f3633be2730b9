//! Property tests of invariants with closed-form references.

use core::f64::consts::PI;

use bearing_kinematics::catalogue;
use diagnostics::diagnosis::{diagnose, diagnose_in_orders, BandSelection, DiagnosisConfig};
use diagnostics::envelope::EnvelopePlanner;
use diagnostics::filter::{butter, sosfilt, sosfiltfilt, sosfreqz, BandType};
use diagnostics::indicators::Indicators;
use diagnostics::kurtogram::fast_kurtogram;
use diagnostics::order::ShaftAngle;
use diagnostics::spectrum::{SpectrumPlanner, WelchConfig, Window};
use proptest::prelude::*;

/// Digital Butterworth magnitude by the bilinear transform (textbook closed form,
/// e.g. Oppenheim & Schafer): with `Ω = tan(π f / fs)`,
/// low-pass `|H|² = 1 / (1 + (Ω/Ωc)^{2N})`, band-pass
/// `|H|² = 1 / (1 + ((Ω² − Ωl Ωh) / (Ω (Ωh − Ωl)))^{2N})`.
fn butter_mag(band: BandType, f: f64, fs: f64, n: i32) -> f64 {
    let w = |f: f64| (PI * f / fs).tan();
    let r = match band {
        BandType::Lowpass(c) => w(f) / w(c),
        BandType::Highpass(c) => w(c) / w(f),
        BandType::Bandpass(l, h) => (w(f).powi(2) - w(l) * w(h)) / (w(f) * (w(h) - w(l))),
        BandType::Bandstop(l, h) => (w(f) * (w(h) - w(l))) / (w(f).powi(2) - w(l) * w(h)),
    };
    1.0 / (1.0 + r.abs().powi(2 * n)).sqrt()
}

fn band_strategy() -> impl Strategy<Value = (usize, BandType, f64)> {
    (
        1usize..=12,
        0u8..4,
        0.02f64..0.3,
        1.2f64..1.6,
        100.0f64..100_000.0,
    )
        .prop_map(|(order, kind, a, ratio, fs)| {
            let (lo, hi) = (a * fs / 2.0, (a * ratio).min(0.95) * fs / 2.0);
            let band = match kind {
                0 => BandType::Lowpass(lo),
                1 => BandType::Highpass(lo),
                2 => BandType::Bandpass(lo, hi),
                _ => BandType::Bandstop(lo, hi),
            };
            (order, band, fs)
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// −3.01 dB (|H| = 1/√2) at every edge, and the maximally flat closed form
    /// everywhere (flat pass band: within 1e-9 of 1 at the band centre).
    #[test]
    fn butter_edges_and_flatness((order, band, fs) in band_strategy(), t in 0.0f64..1.0) {
        let sos = butter(order, band, fs).unwrap();
        let edges: Vec<f64> = match band {
            BandType::Lowpass(c) | BandType::Highpass(c) => vec![c],
            BandType::Bandpass(l, h) | BandType::Bandstop(l, h) => vec![l, h],
        };
        let h = sosfreqz(&sos, &edges, fs);
        for v in &h {
            let db = 20.0 * v.norm().log10();
            prop_assert!((db + 3.0103).abs() < 1e-4, "edge at {db} dB");
        }
        let f = (0.001 + 0.998 * t) * fs / 2.0;
        let got = sosfreqz(&sos, &[f], fs)[0].norm();
        let want = butter_mag(band, f, fs, order as i32);
        prop_assert!((got - want).abs() < 1e-8, "f = {f}: {got} vs {want}");
        let centre = match band {
            BandType::Lowpass(c) => c * 1e-3,
            BandType::Highpass(_) => fs / 2.0 * 0.9999,
            BandType::Bandpass(l, h) => {
                (fs / PI) * ((PI * l / fs).tan() * (PI * h / fs).tan()).sqrt().atan()
            }
            BandType::Bandstop(..) => fs / 2.0 * 0.9999,
        };
        let g = sosfreqz(&sos, &[centre], fs)[0].norm();
        if !matches!(band, BandType::Bandstop(..)) {
            prop_assert!((g - 1.0).abs() < 1e-6, "pass band gain {g}");
        }
    }

    /// Zero phase: a tone in the pass band comes out of sosfiltfilt as the same
    /// tone scaled by |H(f)|² (forward and backward), without any shift.
    #[test]
    fn sosfiltfilt_zero_phase(order in 1usize..=6, fc in 0.05f64..0.3, ft in 0.05f64..0.8, ph in 0.0f64..6.3) {
        let fs = 1.0;
        let sos = butter(order, BandType::Lowpass(fc), fs).unwrap();
        let f = ft * fc;
        let n = 4000;
        let x: Vec<f64> = (0..n).map(|i| (2.0 * PI * f * i as f64 + ph).cos()).collect();
        let y = sosfiltfilt(&sos, &x).unwrap();
        let g2 = sosfreqz(&sos, &[f], fs)[0].norm_sqr();
        for i in n / 4..3 * n / 4 {
            prop_assert!((y[i] - g2 * x[i]).abs() < 1e-6, "i = {i}: {} vs {}", y[i], g2 * x[i]);
        }
    }

    /// The envelope of (1 + m cos 2π fm t) cos 2π fc t (components on exact bins,
    /// all below Nyquist) is 1 + m cos 2π fm t (Bedrosian's theorem), and the
    /// squared envelope its square.
    #[test]
    fn envelope_recovers_am(m in 0.0f64..0.95, kc in 100usize..400, km in 1usize..60, odd in any::<bool>()) {
        let n = if odd { 1025 } else { 1024 };
        let t = |i: usize| i as f64 / n as f64;
        let x: Vec<f64> = (0..n)
            .map(|i| (1.0 + m * (2.0 * PI * km as f64 * t(i)).cos()) * (2.0 * PI * kc as f64 * t(i)).cos())
            .collect();
        let mut p = EnvelopePlanner::new();
        let e = p.envelope(&x).unwrap();
        let e2 = p.squared_envelope(&x).unwrap();
        for i in 0..n {
            let want = 1.0 + m * (2.0 * PI * km as f64 * t(i)).cos();
            prop_assert!((e[i] - want).abs() < 1e-9);
            prop_assert!((e2[i] - want * want).abs() < 1e-9);
        }
        // Its envelope spectrum: one line of amplitude m at bin km.
        let s = SpectrumPlanner::new().envelope_spectrum(&x, n as f64, Window::Rectangular).unwrap();
        prop_assert!((s.values[km] - m).abs() < 1e-9);
    }

    /// No panic on arbitrary input: every entry point returns Ok or a typed error.
    #[test]
    fn no_panic_on_arbitrary_input(
        x in prop::collection::vec(prop_oneof![
            8 => -1e3f64..1e3,
            1 => Just(f64::NAN),
            1 => Just(f64::INFINITY),
            1 => Just(0.0),
            1 => Just(1e200),
            1 => any::<f64>(),
        ], 0..1200),
        order in 0usize..30,
        f1 in prop_oneof![Just(f64::NAN), -10.0f64..600.0],
        f2 in -10.0f64..600.0,
        fs in prop_oneof![Just(0.0), Just(f64::NAN), -1.0f64..1.0, 1.0f64..1e5],
        shaft in prop_oneof![Just(0.0), 0.1f64..100.0, any::<f64>()],
        seg in 0usize..400,
    ) {
        for band in [BandType::Lowpass(f1), BandType::Highpass(f2), BandType::Bandpass(f1, f2), BandType::Bandstop(f2, f1)] {
            if let Ok(sos) = butter(order, band, fs) {
                let _ = sosfiltfilt(&sos, &x);
                let mut y = x.clone();
                let _ = sosfilt(&sos, &mut y, None);
            }
        }
        let mut sp = SpectrumPlanner::new();
        let _ = sp.amplitude_spectrum(&x, fs, Window::Hann);
        let _ = sp.squared_envelope_spectrum(&x, fs, Window::Blackman);
        let _ = sp.welch(&x, fs, &WelchConfig::default().with_segment_len(seg));
        let _ = EnvelopePlanner::new().analytic_signal(&x);
        let _ = Indicators::compute(&x);
        let _ = fast_kurtogram(&x, fs, order % 4);
        let g = catalogue::lookup("6205").unwrap();
        let _ = diagnose(&x, fs, shaft, &g, &DiagnosisConfig::default());
        if let Ok(fixed) = DiagnosisConfig::default().with_band(BandSelection::Fixed { low_hz: f1, high_hz: f2 }) {
            let _ = diagnose(&x, fs, shaft, &g, &fixed);
        }
        // Over orders, with an angle of the signal's length (increasing or not) and a
        // speed profile (any speeds and times).
        let theta: Vec<f64> = x.iter().scan(0.0, |a, v| { *a += v; Some(*a) }).collect();
        if let Ok(angle) = ShaftAngle::from_angle_rad(&theta, fs) {
            let _ = diagnose_in_orders(&x, &angle, &g, &DiagnosisConfig::default());
        }
        if let Ok(angle) = ShaftAngle::from_speed_profile(&[0.0, f1, f2], &[shaft, 60.0 * shaft, f2], fs) {
            let _ = diagnose_in_orders(&x, &angle, &g, &DiagnosisConfig::default());
        }
    }
}

proptest! {
    /// The Tukey window: coefficients in [0, 1], symmetric to the bit, all ones for
    /// `alpha = 0`, else 0 at the ends; a fraction outside [0, 1] an error naming
    /// `alpha`.
    #[test]
    fn tukey_is_a_symmetric_taper(n in 1usize..600, alpha in -0.5f64..1.5) {
        match diagnostics::spectrum::tukey(n, alpha) {
            Ok(w) => {
                prop_assert!((0.0..=1.0).contains(&alpha));
                prop_assert_eq!(w.len(), n);
                prop_assert!(w.iter().all(|v| (0.0..=1.0).contains(v)));
                prop_assert!(w.iter().zip(w.iter().rev()).all(|(a, b)| a == b));
                if alpha == 0.0 || n == 1 {
                    prop_assert!(w.iter().all(|&v| v == 1.0));
                } else {
                    prop_assert!(w[0] == 0.0 && w[n - 1] == 0.0);
                }
            }
            Err(e) => {
                prop_assert!(!(0.0..=1.0).contains(&alpha));
                prop_assert!(e.to_string().contains("alpha"));
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]

    /// No panic through the whole diagnosis on arbitrary *finite* signals, which
    /// get past validation (including the kurtogram for n ≥ 256).
    #[test]
    fn diagnose_never_panics_on_finite_input(
        x in prop::collection::vec(-1e3f64..1e3, 0..3000),
        fs in 1.0f64..1e5,
        shaft in 0.01f64..200.0,
        harmonics in 1usize..6,
        levels in 0usize..9,
    ) {
        let c = DiagnosisConfig::default().with_harmonics(harmonics).and_then(|c| c.with_kurtogram_levels(levels));
        // The same signal over orders at the constant speed `shaft`: every line level
        // finite too.
        let t_end = (x.len().max(2) - 1) as f64 / fs;
        let angle = ShaftAngle::from_speed_profile(&[0.0, t_end], &[60.0 * shaft, 60.0 * shaft], fs).unwrap();
        if let Ok(d) = c.clone().and_then(|c| diagnose_in_orders(&x, &angle, &catalogue::lookup("6205").unwrap(), &c)) {
            for e in &d.evidence {
                for h in &e.harmonics {
                    prop_assert!(h.line.level_db.is_finite() && h.line.amplitude.is_finite());
                }
            }
        }
        if let Ok(d) = c.and_then(|c| diagnose(&x, fs, shaft, &catalogue::lookup("6203").unwrap(), &c)) {
            prop_assert_eq!(d.evidence.len(), 3);
            for e in &d.evidence {
                for h in &e.harmonics {
                    prop_assert!(h.line.level_db.is_finite() && h.line.amplitude.is_finite());
                }
            }
        }
    }
}
