//! scratch
use bearing_model::{presets, simulate, SimulationSettings};
use std::time::Instant;
fn main() {
    for (defect, c, cs, atol) in [(false, 50.0, 300.0, 1e-12), (true, 50.0, 300.0, 1e-12), (true, 50.0, 300.0, 1e-9), (true, 200.0, 300.0, 1e-12), (true, 500.0, 300.0, 1e-12)] {
        let mut b = presets::cwru_6205_builder().unwrap().contact_damping(c).support_damping(cs);
        if defect {
            b = b.defect(presets::paper_defect(270f64.to_radians(), 7.94e-3 / 2.0).unwrap());
        }
        let m = b.build().unwrap();
        let t0 = Instant::now();
        let out = simulate(&m, &SimulationSettings::new(0.2, 48000.0).unwrap().with_atol(atol).unwrap()).unwrap();
        let w = t0.elapsed().as_secs_f64();
        let peak = out.ay[2000..].iter().fold(0.0f64, |a, b| a.max(b.abs()));
        println!("defect {defect} c {c} atol {atol}: {} acc {} rej {} evals, {:.3} s wall, {:.2} s/s, peak {peak:.1}", out.stats.accepted, out.stats.rejected, out.stats.rhs_evals, w, 0.2 / w);
    }
}
