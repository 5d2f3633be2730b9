//! The fault types of the speed figures (`rhs_timing`, the `model_rhs` bench,
//! `docs/numerics.md` §1.13), with the defects of `tests/faults.rs`: outer = the Table I
//! spall at 270°; inner = a 2 mm, 0.1 mm deep spall (0.2 mm edge radius) on the inner
//! race, on the load line at t = 0; ball = a 1 mm, 50 µm deep pit (0.1 mm edge radius) on
//! ball 0, facing the outer race at t = 0; and all three at once. Also the housing case of
//! `docs/model.md` §14 (`profile_run`, `rhs_timing`, the `model_rhs` bench).
#![allow(dead_code)]
use bearing_model::{presets, BearingModel, Defect, EdgeRadius};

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

/// `cwru_6205` with the Table I spall at 270° (the outer fault type, the studied model of
/// the integrator comparisons).
pub fn outer_spall() -> BearingModel {
    cwru_with_defects(&[presets::paper_defect(270f64.to_radians()).unwrap()])
}

/// `m` in the housing of [`presets::example_housing`] with `n_resonances` resonances.
pub fn in_housing(m: &BearingModel, n_resonances: usize) -> BearingModel {
    let h = presets::example_housing(n_resonances).unwrap();
    m.to_builder().with_housing(h).unwrap().build().unwrap()
}
