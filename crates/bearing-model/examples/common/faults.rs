//! The fault types of the speed figures (`rhs_timing`, the `model_rhs` bench,
//! `docs/numerics.md` §1.13), with the defects of `tests/faults.rs`: outer = the Table I
//! spall at 270°; inner = a 2 mm, 0.1 mm deep spall (0.2 mm edge radius) on the inner
//! race, on the load line at t = 0; ball = a 1 mm, 50 µm deep pit (0.1 mm edge radius) on
//! ball 0, facing the outer race at t = 0; and all three at once. Also the housing case of
//! `docs/model.md` §14 (`profile_run`, `rhs_timing`, the `model_rhs` bench).
#![allow(dead_code)]
use bearing_model::{presets, BearingModel, Defect, EdgeRadius, Housing, Resonance};

/// `(name, defects)` of every fault type.
pub fn fault_types() -> Vec<(&'static str, Vec<Defect>)> {
    let outer = || presets::paper_defect(270f64.to_radians()).unwrap();
    let inner = || {
        let spall = EdgeRadius::new(2e-3, 0.1e-3, 0.2e-3).unwrap();
        Defect::inner(270f64.to_radians(), spall).unwrap()
    };
    let ball = || Defect::ball(0, 0.0, EdgeRadius::new(1e-3, 50e-6, 0.1e-3).unwrap()).unwrap();
    vec![
        ("outer", vec![outer()]),
        ("inner", vec![inner()]),
        ("ball", vec![ball()]),
        ("outer+inner+ball", vec![outer(), inner(), ball()]),
    ]
}

/// `cwru_6205` with `defects`.
pub fn cwru_with_defects(defects: &[Defect]) -> BearingModel {
    let mut b = presets::cwru_6205_builder().unwrap();
    for d in defects {
        b = b.with_defect(d.clone()).unwrap();
    }
    b.build().unwrap()
}

/// `m` in a moving housing (5 kg on 2e8 N/m, 2e3 N·s/m, ≈ 1 kHz, ζ ≈ 3 %) with the first
/// `n_resonances` of a 3 kHz (0.05 kg, ζ 3 %) and an 8 kHz (0.01 kg, ζ 5 %) resonance, the
/// sensor on the last body.
pub fn in_housing(m: &BearingModel, n_resonances: usize) -> BearingModel {
    let mut h = Housing::new(5.0, 2e8, 2e3).unwrap();
    for (mass, f, zeta) in [(0.05, 3000.0, 0.03), (0.01, 8000.0, 0.05)]
        .into_iter()
        .take(n_resonances)
    {
        h = h
            .with_resonance(Resonance::new(mass, f, zeta).unwrap())
            .unwrap();
    }
    m.to_builder().with_housing(h).unwrap().build().unwrap()
}
