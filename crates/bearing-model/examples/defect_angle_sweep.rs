//! Defect-angle curve: peak vertical acceleration of the inner race and the envelope
//! spectrum's BPFO line for the paper's Table I spall on the outer race at 0°, 10°, …,
//! 350°, for the `cwru_6205` preset (default) or the paper's Table I bearing (`paper`).
//! The first 0.04 s (start-up from the static state) are discarded.
//!
//! `cargo run --release -p bearing-model --example defect_angle_sweep [-- paper] [duration_s]`
#[path = "common/envelope.rs"]
mod envelope;

use bearing_model::{presets, simulate, SimulationSettings};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let paper = args.iter().any(|a| a == "paper");
    let duration: f64 = args
        .iter()
        .filter_map(|a| a.parse().ok())
        .next()
        .unwrap_or(0.5);
    let (builder, ball_radius) = if paper {
        (presets::paper_table_i_builder().unwrap(), 7.83e-3 / 2.0)
    } else {
        (presets::cwru_6205_builder().unwrap(), 7.94e-3 / 2.0)
    };
    let fs = 48_000.0;
    let skip = (0.04 * fs) as usize;
    let healthy = simulate(
        &builder.clone().build().unwrap(),
        &SimulationSettings::new(duration, fs).unwrap(),
    )
    .unwrap();
    let h_ay = &healthy.ay[skip..];
    println!(
        "# {} preset, {duration} s at {fs} Hz",
        if paper { "paper_table_i" } else { "cwru_6205" }
    );
    println!(
        "# healthy: peak |ay| {:.4e} m/s2, peak |ax| {:.4e}",
        envelope::peak(h_ay),
        envelope::peak(&healthy.ax[skip..])
    );
    println!("angle_deg  peak_|ay|_m/s2  peak_|ax|_m/s2  rms_ay  env_BPFO_line_m/s2");
    for k in 0..36 {
        let angle = 10.0 * k as f64;
        let model = builder
            .clone()
            .defect(presets::paper_defect(angle.to_radians(), ball_radius).unwrap())
            .build()
            .unwrap();
        let out = simulate(&model, &SimulationSettings::new(duration, fs).unwrap()).unwrap();
        let ay = &out.ay[skip..];
        println!(
            "{angle:6.0}  {:12.4e}  {:12.4e}  {:10.4e}  {:12.4e}",
            envelope::peak(ay),
            envelope::peak(&out.ax[skip..]),
            envelope::rms(ay),
            envelope::envelope_line(ay, fs, model.bpfo())
        );
    }
}
