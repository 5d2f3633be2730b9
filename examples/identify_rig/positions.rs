//! Step 8 of `docs/identification.md`: the operating clearance (`--clearance`) and the
//! housing's coupling (`--coupling`) from the pit at 6:00, 3:00 and 12:00
//! (`bearing_vibration::rig::positions`).

use bearing_vibration::rig::positions::{
    clearance_at_ratio, coupling_misfit, simulate_positions, twelve_over_six, PositionFigures,
};
use bearing_vibration::rig::{CwruRig, RigDynamics};
use bearing_vibration::Error;

/// The measured figures of the three position records (6:00, 3:00, 12:00: the first
/// `samples` of each, g, at `fs`), their RMS with `healthy_rms` removed.
pub fn measured(
    records: [&[f64]; 3],
    samples: usize,
    fs: f64,
    rpm: f64,
    healthy_rms: f64,
) -> Result<[PositionFigures; 3], Error> {
    let f = |x: &[f64]| PositionFigures::of(&x[..samples.min(x.len())], fs, rpm, healthy_rms);
    Ok([f(records[0])?, f(records[1])?, f(records[2])?])
}

/// The rig of the scans: the preset, `duration_s` long.
fn rig(duration_s: f64) -> Result<CwruRig, Error> {
    Ok(CwruRig::new().with_duration_s(duration_s)?)
}

fn print_figures(label: &str, f: &[PositionFigures; 3]) {
    println!(
        "{label:<28} line 6:00 {:.4} g, 3:00/6:00 {:.3}, 12:00/6:00 {:.3}; rms 6:00 {:.3} g, 3:00 {:.3} g, 12:00 {:.3} g",
        f[0].line_g,
        f[1].line_g / f[0].line_g,
        twelve_over_six(f),
        f[0].rms_g,
        f[1].rms_g,
        f[2].rms_g
    );
}

/// `--clearance`: the 12:00/6:00 line ratio of rigs at each clearance of
/// `clearances_um` (loosest first), their links the preset's or with the frequency ratio
/// `links_ratio` (1: isotropic, the first pass), and the clearance where it meets the
/// measured ratio.
pub fn clearance(
    measured: &[PositionFigures; 3],
    clearances_um: &[f64],
    links_ratio: Option<f64>,
    duration_s: f64,
) -> Result<serde_json::Value, Error> {
    print_figures("\nstep 8a: measured", measured);
    let mut links = RigDynamics::drive_end();
    if let Some(r) = links_ratio {
        links = links.with_resonance_frequency_ratio(r)?;
    }
    let (ratio, axis) = (
        links.resonance_frequency_ratio(),
        links.resonance_axis_deg(),
    );
    let mut scan = Vec::new();
    for &pd in clearances_um {
        let r = rig(duration_s)?
            .with_dynamics(links.clone())
            .with_diametral_clearance_um(pd)?;
        let f = simulate_positions(&r)?;
        print_figures(&format!("P_d {pd:+.2} um, rho {ratio}, phi {axis}"), &f);
        scan.push((pd, twelve_over_six(&f)));
    }
    let target = twelve_over_six(measured);
    let pd = clearance_at_ratio(&scan, target);
    match pd {
        Some(pd) => {
            println!("step 8a: the 12:00/6:00 ratio {target:.3} is met at P_d = {pd:+.3} um")
        }
        None => println!("step 8a: no scanned clearance brackets the ratio {target:.3}"),
    }
    Ok(serde_json::json!({"measured": measured, "scan": scan, "clearance_um": pd}))
}

/// `--coupling`: the misfit of rigs at the preset's clearance (or `clearance_um`) with
/// links of every `ratios` × `axes_deg`, and the least.
pub fn coupling(
    measured: &[PositionFigures; 3],
    clearance_um: Option<f64>,
    ratios: &[f64],
    axes_deg: &[f64],
    duration_s: f64,
) -> Result<serde_json::Value, Error> {
    print_figures("\nstep 8b: measured", measured);
    let mut base = rig(duration_s)?;
    if let Some(pd) = clearance_um {
        base = base.with_diametral_clearance_um(pd)?;
    }
    let mut rows = Vec::new();
    let mut best: Option<(f64, f64, f64)> = None;
    for &ratio in ratios {
        for &axis in axes_deg {
            let d = RigDynamics::drive_end()
                .with_resonance_frequency_ratio(ratio)?
                .with_resonance_axis_deg(axis)?;
            let f = simulate_positions(&base.clone().with_dynamics(d))?;
            let misfit = coupling_misfit(&f, measured);
            print_figures(
                &format!("rho {ratio:.2}, phi {axis:5.1} deg: {misfit:.4}"),
                &f,
            );
            if best.is_none_or(|b| misfit < b.2) {
                best = Some((ratio, axis, misfit));
            }
            rows.push(serde_json::json!({"ratio": ratio, "axis_deg": axis, "figures": f, "misfit": misfit}));
        }
    }
    if let Some((ratio, axis, misfit)) = best {
        println!("step 8b: least misfit {misfit:.4} at rho = {ratio}, phi = {axis} deg");
    }
    Ok(
        serde_json::json!({"measured": measured, "clearance_um": base.diametral_clearance_um(), "grid": rows, "best": best}),
    )
}
