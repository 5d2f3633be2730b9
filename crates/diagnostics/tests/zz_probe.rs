mod common;
use diagnostics::filter::{butter, sosfiltfilt, BandType};
use diagnostics::spectrum::{SpectrumPlanner, Window};
use std::time::Instant;
fn best<F: FnMut()>(mut f: F) -> f64 { let mut b = f64::INFINITY; for _ in 0..30 { let t = Instant::now(); f(); b = b.min(t.elapsed().as_secs_f64()*1e3); } b }
#[test]
fn probe() {
    let dir = common::cwru_dir().unwrap();
    let x = common::read_npz(&dir.join("1797_OR_at6_7_DE12.npz"), "DE");
    let sos = butter(4, BandType::Bandpass(2000.0, 4000.0), 12000.0).unwrap();
    let mut sp = SpectrumPlanner::new();
    let y = sosfiltfilt(&sos, &x).unwrap();
    let mut env = vec![0.0; x.len()];
    println!("filt {:.3}", best(|| { std::hint::black_box(sosfiltfilt(&sos, &x).unwrap()); }));
    println!("env {:.3}", best(|| { sp.envelope_planner().envelope_into(&y, &mut env).unwrap(); }));
    println!("amp {:.3}", best(|| { std::hint::black_box(sp.amplitude_spectrum(&env, 12000.0, Window::Rectangular).unwrap()); }));
    println!("envspec {:.3}", best(|| { std::hint::black_box(sp.envelope_spectrum(&y, 12000.0, Window::Rectangular).unwrap()); }));
    let mut sp2 = SpectrumPlanner::new();
    println!("envspec fresh planner {:.3}", best(|| { std::hint::black_box(sp2.envelope_spectrum(&y, 12000.0, Window::Rectangular).unwrap()); }));
    println!("pipeline {:.3}", best(|| { let y = sosfiltfilt(&sos, &x).unwrap(); std::hint::black_box(sp.envelope_spectrum(&y, 12000.0, Window::Rectangular).unwrap()); }));
}
