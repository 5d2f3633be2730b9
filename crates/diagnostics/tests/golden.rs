//! Agreement with SciPy 1.17 (golden vectors from `tests/data/make_golden.py`,
//! committed in `tests/data/golden.txt`).

mod common;

use common::{assert_close, golden, max_abs};
use diagnostics::envelope::EnvelopePlanner;
use diagnostics::filter::{
    butter, sosfilt, sosfilt_zi, sosfiltfilt, sosfiltfilt_with_padlen, BandType, Sos,
};
use diagnostics::spectrum::{SpectrumPlanner, WelchConfig};

fn sos_from(v: &[f64]) -> Sos {
    Sos::new(v.chunks(6).map(|c| c.try_into().unwrap()).collect()).unwrap()
}

/// scipy.signal.butter(order, Wn, btype, fs=fs, output='sos') for orders 1..=12 and
/// the four types: every coefficient within 1e-12 of SciPy's, relative to the
/// largest coefficient of its numerator (resp. denominator) in the same section.
#[test]
fn butter_matches_scipy() {
    let g = golden();
    let mut cases = 0;
    for (key, params) in g.iter().filter(|(k, _)| k.ends_with("/params")) {
        let case = key.trim_end_matches("/params");
        let want = &g[&format!("{case}/sos")];
        let (order, code, f1, f2, fs) = (
            params[0] as usize,
            params[1],
            params[2],
            params[3],
            params[4],
        );
        let band = match code as u8 {
            0 => BandType::Lowpass(f1),
            1 => BandType::Highpass(f1),
            2 => BandType::Bandpass(f1, f2),
            _ => BandType::Bandstop(f1, f2),
        };
        let sos = butter(order, band, fs).unwrap();
        assert_eq!(sos.len() * 6, want.len(), "{case}: number of sections");
        for (s, (got, w)) in sos.sections().iter().zip(want.chunks(6)).enumerate() {
            for part in [0..3, 3..6] {
                let scale = max_abs(&w[part.clone()]);
                assert_close(
                    &format!("{case} section {s}"),
                    &got[part.clone()],
                    &w[part],
                    1e-12,
                    scale,
                );
            }
        }
        cases += 1;
    }
    assert_eq!(cases, 49);
}

const FILTERS: [&str; 5] = ["bp4", "lp3", "hp5", "bs2", "lp1"];

/// scipy.signal.sosfilt_zi, to 1e-10 relative to the largest state.
#[test]
fn sosfilt_zi_matches_scipy() {
    let g = golden();
    for name in FILTERS {
        let sos = sos_from(&g[&format!("filt/{name}/sos")]);
        let want = &g[&format!("filt/{name}/zi")];
        let got: Vec<f64> = sosfilt_zi(&sos).into_iter().flatten().collect();
        assert_close(name, &got, want, 1e-10, max_abs(want));
    }
}

/// scipy.signal.sosfilt(sos, x, zi=sosfilt_zi(sos)*x[0]) and
/// scipy.signal.sosfiltfilt(sos, x) (default odd padding; and padlen=10), to 1e-10
/// relative to max |y|, on 301- and 64-sample inputs.
#[test]
fn sosfilt_and_sosfiltfilt_match_scipy() {
    let g = golden();
    for name in FILTERS {
        let sos = sos_from(&g[&format!("filt/{name}/sos")]);
        for n in [301, 64] {
            let x = &g[&format!("filt/{name}/x{n}")];
            let case = format!("{name} n={n}");
            let mut y = x.clone();
            let mut zi: Vec<[f64; 2]> = sosfilt_zi(&sos)
                .into_iter()
                .map(|z| [z[0] * x[0], z[1] * x[0]])
                .collect();
            sosfilt(&sos, &mut y, Some(&mut zi)).unwrap();
            let want = &g[&format!("filt/{name}/sosfilt_zi_x{n}")];
            assert_close(&format!("sosfilt {case}"), &y, want, 1e-10, max_abs(want));
            let want = &g[&format!("filt/{name}/sosfiltfilt_x{n}")];
            let y = sosfiltfilt(&sos, x).unwrap();
            assert_close(
                &format!("sosfiltfilt {case}"),
                &y,
                want,
                1e-10,
                max_abs(want),
            );
        }
        let x = &g[&format!("filt/{name}/xpad")];
        let want = &g[&format!("filt/{name}/sosfiltfilt_pad10")];
        let y = sosfiltfilt_with_padlen(&sos, x, 10).unwrap();
        assert_close(&format!("padlen=10 {name}"), &y, want, 1e-10, max_abs(want));
    }
}

/// scipy.signal.hilbert for lengths 1, 2, 3, 255, 256, 400, 401 (even and odd),
/// to 1e-10 relative to max |a|; one planner reused across lengths.
#[test]
fn hilbert_matches_scipy() {
    let g = golden();
    let mut planner = EnvelopePlanner::new();
    for n in [1, 2, 3, 255, 256, 400, 401] {
        let x = &g[&format!("hilbert/n{n}/x")];
        let re = &g[&format!("hilbert/n{n}/re")];
        let im = &g[&format!("hilbert/n{n}/im")];
        let a = planner.analytic_signal(x).unwrap();
        let scale = max_abs(re).max(max_abs(im));
        let (gre, gim): (Vec<f64>, Vec<f64>) = a.iter().map(|c| (c.re, c.im)).unzip();
        assert_close(&format!("hilbert re n={n}"), &gre, re, 1e-10, scale);
        assert_close(&format!("hilbert im n={n}"), &gim, im, 1e-10, scale);
        let env = planner.envelope(x).unwrap();
        let want: Vec<f64> = re.iter().zip(im).map(|(r, i)| r.hypot(*i)).collect();
        assert_close(&format!("envelope n={n}"), &env, &want, 1e-10, scale);
    }
}

/// scipy.signal.hilbert of x[i] = sin(0.37 i) + 0.3 sin(0.011 i²) for n = 2026 and
/// 3027 (a prime factor above 1000: the Good–Thomas + Bluestein plans), to 1e-10
/// relative to max |a|.
#[test]
fn hilbert_bluestein_lengths_match_scipy() {
    let g = golden();
    let mut planner = EnvelopePlanner::new();
    for n in [2026usize, 3027] {
        let x: Vec<f64> = (0..n)
            .map(|i| {
                let i = i as f64;
                (0.37 * i).sin() + 0.3 * (0.011 * i * i).sin()
            })
            .collect();
        let im = &g[&format!("hilbert/formula_n{n}/im")];
        let a = planner.analytic_signal(&x).unwrap();
        let gim: Vec<f64> = a.iter().map(|c| c.im).collect();
        let gre: Vec<f64> = a.iter().map(|c| c.re).collect();
        let scale = max_abs(&x).max(max_abs(im));
        assert_close(&format!("hilbert im n={n}"), &gim, im, 1e-10, scale);
        assert_close(&format!("hilbert re n={n}"), &gre, &x, 1e-10, scale);
    }
}

/// scipy.signal.welch(x, fs=500, nperseg=...) with its other defaults, to 1e-10
/// relative to the largest PSD value (including a signal shorter than nperseg).
#[test]
fn welch_matches_scipy() {
    let g = golden();
    let mut planner = SpectrumPlanner::new();
    for (n, seg) in [(3000, 256), (1000, 100), (200, 256)] {
        let case = format!("welch/n{n}_seg{seg}");
        let x = &g[&format!("{case}/x")];
        let want = &g[&format!("{case}/psd")];
        let p = planner
            .welch(x, 500.0, &WelchConfig::default().with_segment_len(seg))
            .unwrap();
        assert_close(&case, &p.values, want, 1e-10, max_abs(want));
        assert!((p.frequency_step_hz - g[&format!("{case}/df")][0]).abs() < 1e-12);
    }
}

/// The fast kurtogram against a line-by-line Python transcription of Antoni's
/// `Fast_kurtogram.m` (2014 revision: recursive `K_wpQ_local`, `DBFB`, `TBFB`,
/// `kurt(.., 'kurt2')`, with `scipy.signal.lfilter` and `firwin` for MATLAB's
/// `filter` and `fir1`), for 3 and 5 levels on 4096 samples of noise with
/// impulses: the whole matrix (Antoni's layout) to 1e-10 absolute.
#[test]
fn kurtogram_matches_antoni_reference() {
    let g = golden();
    let x = &g["kurtogram/x"];
    for nlevel in [3usize, 5] {
        let want = &g[&format!("kurtogram/nlevel{nlevel}")];
        let k = diagnostics::kurtogram::fast_kurtogram(x, 1.0, nlevel).unwrap();
        let got: Vec<f64> = k.matrix().into_iter().flatten().collect();
        assert_close(
            &format!("kurtogram nlevel={nlevel}"),
            &got,
            want,
            1e-10,
            1.0,
        );
    }
}

/// `scipy.signal.sosfiltfilt(butter(16, 0.8/q, output='sos'), x)[::q]` (SciPy's
/// `decimate` algorithm with that filter in SOS form) for q = 2, 5, 8: every sample
/// within 1e-12 of the largest.
#[test]
fn decimate_matches_scipy() {
    let g = golden();
    for q in [2usize, 5, 8] {
        let x = &g[&format!("decimate/q{q}/x")];
        let want = &g[&format!("decimate/q{q}/y")];
        let got = diagnostics::resample::decimate(x, q).unwrap();
        assert_close(&format!("decimate q{q}"), &got, want, 1e-12, max_abs(want));
    }
}

/// `scipy.signal.windows.tukey(n, alpha)` (symmetric) for lengths 1 to 257 and
/// taper fractions 0 (rectangular) to 1 (Hann): every coefficient within 1e-14
/// (SciPy forms the right-hand taper by its own expression, this crate mirrors the
/// left one: the two differ by rounding, 2e-15 at most);
/// a fraction outside [0, 1] and an empty window are errors naming the parameter.
#[test]
fn tukey_matches_scipy() {
    let g = golden();
    for (n, alpha) in [
        (1usize, 0.5),
        (2, 0.5),
        (11, 0.0),
        (11, 0.3),
        (64, 0.1),
        (101, 0.1),
        (100, 1.0),
        (257, 0.77),
    ] {
        let want = &g[&format!("tukey/n{n}_a{alpha:?}")];
        let got = diagnostics::spectrum::tukey(n, alpha).unwrap();
        assert_close(&format!("tukey n{n} a{alpha}"), &got, want, 1e-14, 1.0);
    }
    let e = diagnostics::spectrum::tukey(10, 1.5)
        .unwrap_err()
        .to_string();
    assert!(e.contains("alpha") && e.contains("1.5"), "{e}");
    assert!(diagnostics::spectrum::tukey(0, 0.1).is_err());
}
