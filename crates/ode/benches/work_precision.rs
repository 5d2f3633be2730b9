//! Work-precision benchmark: error at `t_end` against wall time and
//! evaluations, for every adaptive method of `ode`, `ode_solvers`' Dopri5
//! and Dop853, and (through `work_precision.py`, in the same run) SciPy's
//! `RK45` and `DOP853`, on four non-stiff test problems at rtol = atol =
//! 1e-4 .. 1e-12:
//!
//! * the Arenstorf orbit over one period (HNW I Sec. II.0; reference: the
//!   exact end state `y0`, the orbit being periodic);
//! * the Pleiades, 7 bodies in the plane, 28 equations, `t` in `[0, 3]`
//!   (HNW I Sec. II.10, problem PLEI);
//! * the Lorenz system, σ = 10, ρ = 28, β = 8/3 from `(-8, 8, 27)` (HNW I
//!   Sec. II.10, problem LRNZ) over the short horizon `[0, 2]`;
//! * Van der Pol, μ = 1, from `(2, 0)` over `[0, 20]`.
//!
//! Reference for the last three: `ode`'s DOP853 at rtol = atol = 1e-14 (the
//! SciPy script prints its own DOP853 at 1e-14 against it). Error: max-norm
//! of `y(t_end) - reference`. Wall time: best of repeated runs (at least 3,
//! and until 0.1 s of runs; `--quick`: 1). Rejected steps for SciPy are
//! derived from its evaluation count (`nfev = 2 + s (accepted + rejected)`,
//! `s` = 6 for RK45 and 12 for DOP853).
//!
//! Writes `target/work-precision/work_precision.{csv,md,svg}` (or into
//! `$WORK_PRECISION_OUT`). Run: `cargo bench -p ode --bench work_precision`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use ode::{
    BogackiShampine32, CashKarp54, Control, DenseStep, DormandPrince54, DormandPrince853,
    Integrator, Rk4StepDoubling, Stats, Tsitouras54, Verner65,
};
use ode_solvers::dop_shared::OutputType;
use ode_solvers::SVector; // ode_solvers' own nalgebra
use plotters::prelude::*;

/// The test problems, shared with the tests.
#[path = "../tests/common/nonstiff.rs"]
mod nonstiff;

use nonstiff::{
    arenstorf, lorenz, pleiades, system, vdp, Rhs, T_ARENSTORF, Y0_ARENSTORF, Y0_PLEIADES,
};

/// A test problem with `N` equations.
struct Problem<const N: usize> {
    name: &'static str,
    f: Rhs,
    y0: [f64; N],
    t_end: f64,
    /// A published or exact end state, if any (else DOP853 at 1e-14).
    exact: Option<[f64; N]>,
}

/// One measured run.
#[derive(Clone)]
struct Row {
    problem: String,
    method: String,
    /// "ode", "ode_solvers" or "scipy".
    family: String,
    tol: f64,
    error: f64,
    evals: usize,
    accepted: usize,
    rejected: usize,
    wall_s: f64,
}

/// Best wall time of `run` over `reps` repetitions (at least one; more
/// until 0.1 s of runs, at most 200), and its last result.
fn best_of<T>(quick: bool, mut run: impl FnMut() -> T) -> (f64, T) {
    let mut best = f64::INFINITY;
    let (mut total, mut n) = (0.0, 0);
    loop {
        let t0 = Instant::now();
        let out = run();
        let dt = t0.elapsed().as_secs_f64();
        best = best.min(dt);
        total += dt;
        n += 1;
        if quick || (n >= 3 && total >= 0.1) || n >= 200 {
            return (best, out);
        }
    }
}

/// `y(t_end)` and the statistics of an `ode` run.
fn run_ode<const N: usize, I: Integrator>(m: &I, p: &Problem<N>) -> ([f64; N], Stats) {
    let sys = system::<[f64; N]>(p.f);
    let mut end = p.y0;
    let stats = m
        .integrate(&sys, 0.0, &p.y0, p.t_end, &mut |s: &DenseStep<
            '_,
            [f64; N],
        >| {
            if s.t_new() >= p.t_end {
                end = *s.y_new();
            }
            Control::Continue
        })
        .expect("ode run");
    (end, stats)
}

/// `ode_solvers`' view of a problem.
struct Peer(Rhs);

impl<const N: usize> ode_solvers::System<f64, SVector<f64, N>> for Peer {
    fn system(&self, t: f64, y: &SVector<f64, N>, dy: &mut SVector<f64, N>) {
        (self.0)(t, y.as_slice(), dy.as_mut_slice())
    }
}

/// `ode_solvers`' Dopri5 or Dop853 with its default parameters and sparse
/// output (the step ends; no dense-output stages).
fn run_peer<const N: usize>(dop853: bool, p: &Problem<N>, tol: f64) -> ([f64; N], Stats) {
    let y0 = SVector::<f64, N>::from(p.y0);
    // the two solvers share `from_param` (but no trait); their step-size
    // controls differ in `beta`, `fac_min` and `fac_max`
    macro_rules! peer_run {
        ($solver:ident, $beta:expr, $fac_min:expr, $fac_max:expr) => {{
            let mut s = ode_solvers::$solver::from_param(
                Peer(p.f),
                0.0,
                p.t_end,
                p.t_end,
                y0,
                tol,
                tol,
                0.9,
                $beta,
                $fac_min,
                $fac_max,
                p.t_end,
                0.0,
                u32::MAX,
                1000,
                OutputType::Sparse,
            );
            let st = s.integrate().expect(concat!(stringify!($solver), " run"));
            let end = *s.y_out().last().expect("output");
            (st.num_eval, st.accepted_steps, st.rejected_steps, end)
        }};
    }
    let (evals, acc, rej, end) = if dop853 {
        peer_run!(Dop853, 0.0, 0.333, 6.0)
    } else {
        peer_run!(Dopri5, 0.04, 0.2, 10.0)
    };
    let mut out = [0.0; N];
    out.copy_from_slice(end.as_slice());
    let stats = Stats {
        accepted: acc as usize,
        rejected: rej as usize,
        rhs_evals: evals as usize,
        ..Stats::default()
    };
    (out, stats)
}

fn max_err(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// The tolerances rtol = atol of the table.
fn tolerances() -> Vec<f64> {
    (4..=12).map(|k| 10f64.powi(-k)).collect()
}

/// The reference end state of `p`.
fn reference<const N: usize>(p: &Problem<N>) -> [f64; N] {
    p.exact.unwrap_or_else(|| {
        let m = DormandPrince853::new()
            .with_rtol(1e-14)
            .and_then(|m| m.with_atol(1e-14))
            .expect("settings");
        run_ode(&m, p).0
    })
}

/// Every method on `p` at every tolerance.
fn measure<const N: usize>(p: &Problem<N>, quick: bool, rows: &mut Vec<Row>) -> [f64; N] {
    let r = reference(p);
    for tol in tolerances() {
        let mut push = |method: &str, family: &str, wall_s: f64, (end, s): ([f64; N], Stats)| {
            rows.push(Row {
                problem: p.name.to_string(),
                method: method.to_string(),
                family: family.to_string(),
                tol,
                error: max_err(&end, &r),
                evals: s.rhs_evals,
                accepted: s.accepted,
                rejected: s.rejected,
                wall_s,
            })
        };
        macro_rules! ode_row {
            ($name:expr, $m:expr) => {{
                let m = $m
                    .with_rtol(tol)
                    .and_then(|m| m.with_atol(tol))
                    .expect("settings");
                let (w, out) = best_of(quick, || run_ode(&m, p));
                push($name, "ode", w, out);
            }};
        }
        ode_row!("ode DOP853", DormandPrince853::new());
        ode_row!("ode Vern6", Verner65::new());
        ode_row!("ode Tsit5", Tsitouras54::new());
        ode_row!("ode DP5", DormandPrince54::new());
        ode_row!("ode CashKarp", CashKarp54::new());
        ode_row!("ode BS3", BogackiShampine32::new());
        ode_row!("ode RK4 doubling", Rk4StepDoubling::new());
        let (w, out) = best_of(quick, || run_peer(true, p, tol));
        push("ode_solvers Dop853", "ode_solvers", w, out);
        let (w, out) = best_of(quick, || run_peer(false, p, tol));
        push("ode_solvers Dopri5", "ode_solvers", w, out);
    }
    r
}

/// Runs `work_precision.py` (SciPy) on the same problems and tolerances,
/// with the references written to `refs`; its rows, or why there are none.
fn scipy_rows(out_dir: &Path, refs: &str, quick: bool) -> Result<Vec<Row>, String> {
    let refs_path = out_dir.join("references.csv");
    std::fs::write(&refs_path, refs).map_err(|e| e.to_string())?;
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/work_precision.py");
    let csv_path = out_dir.join("scipy.csv");
    let mut cmd = Command::new("python3");
    cmd.arg(&script).arg(&refs_path).arg(&csv_path);
    if quick {
        cmd.arg("--quick");
    }
    // the OpenBLAS settings of this machine slow a current numpy down
    // (they do not matter for these scalar-sized problems, but keep the
    // comparison clean)
    cmd.env_remove("OPENBLAS_CORETYPE")
        .env_remove("OPENBLAS_L2_SIZE");
    let out = cmd
        .output()
        .map_err(|e| format!("python3 could not be started: {e}"))?;
    let stderr = String::from_utf8_lossy(&out.stderr);
    eprint!("{stderr}");
    if !out.status.success() {
        let last = stderr.lines().last().unwrap_or("no message");
        return Err(format!("work_precision.py failed: {last}"));
    }
    let text = std::fs::read_to_string(&csv_path).map_err(|e| e.to_string())?;
    let rows = text
        .lines()
        .skip(1)
        .filter_map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            Some(Row {
                problem: f.first()?.to_string(),
                method: f.get(1)?.to_string(),
                family: "scipy".to_string(),
                tol: f.get(2)?.parse().ok()?,
                error: f.get(3)?.parse().ok()?,
                evals: f.get(4)?.parse().ok()?,
                accepted: f.get(5)?.parse().ok()?,
                rejected: f.get(6)?.parse().ok()?,
                wall_s: f.get(7)?.parse().ok()?,
            })
        })
        .collect();
    Ok(rows)
}

fn csv(rows: &[Row]) -> String {
    let mut s = String::from("problem,method,family,tol,error,evals,accepted,rejected,wall_s\n");
    for r in rows {
        let _ = writeln!(
            s,
            "{},{},{},{:e},{:e},{},{},{},{:e}",
            r.problem,
            r.method,
            r.family,
            r.tol,
            r.error,
            r.evals,
            r.accepted,
            r.rejected,
            r.wall_s
        );
    }
    s
}

/// For each problem and tolerance from 1e-6 to 1e-12: the best peer's
/// error, the fastest `ode` method reaching it (and its time against the
/// fastest peer reaching it), and `ode` DOP853's evaluations against
/// SciPy's DOP853.
fn goal_table(rows: &[Row], problems: &[&str]) -> String {
    let mut s = String::from(
        "| problem | tol | best peer error (method) | fastest ode method at that error | its time | fastest peer at that error | time ratio ode/peer | ode DOP853 evals / SciPy DOP853 evals |\n|---|---|---|---|---|---|---|---|\n",
    );
    for p in problems {
        for tol in tolerances().into_iter().filter(|t| *t <= 1.01e-6) {
            let at: Vec<&Row> = rows
                .iter()
                .filter(|r| r.problem == *p && (r.tol / tol - 1.0).abs() < 1e-9)
                .collect();
            let peers: Vec<&&Row> = at.iter().filter(|r| r.family != "ode").collect();
            let Some(best_peer) = peers.iter().min_by(|a, b| a.error.total_cmp(&b.error)) else {
                continue;
            };
            let target = best_peer.error;
            // the fastest run (any tolerance) of each family at this error
            let fastest = |fam: &dyn Fn(&Row) -> bool| {
                rows.iter()
                    .filter(|r| r.problem == *p && fam(r) && r.error <= target)
                    .min_by(|a, b| a.wall_s.total_cmp(&b.wall_s))
            };
            let ours = fastest(&|r: &Row| r.family == "ode");
            let theirs = fastest(&|r: &Row| r.family != "ode");
            let evals = |m: &str| at.iter().find(|r| r.method == m).map(|r| r.evals);
            let ratio = match (evals("ode DOP853"), evals("scipy DOP853")) {
                (Some(a), Some(b)) => format!("{a} / {b} = {:.3}", a as f64 / b as f64),
                _ => "n/a".to_string(),
            };
            let show = |r: Option<&Row>| match r {
                Some(r) => (
                    format!("{} @ {:.0e}", r.method, r.tol),
                    format!("{:.3e} s", r.wall_s),
                ),
                None => ("none".to_string(), "-".to_string()),
            };
            let ((om, ot), (pm, pt)) = (show(ours), show(theirs));
            let tr = match (ours, theirs) {
                (Some(a), Some(b)) => format!("{:.2}", a.wall_s / b.wall_s),
                _ => "-".to_string(),
            };
            let _ = writeln!(
                s,
                "| {p} | {tol:.0e} | {:.2e} ({}) | {om} | {ot} | {pm} ({pt}) | {tr} | {ratio} |",
                target, best_peer.method
            );
        }
    }
    s
}

fn markdown(rows: &[Row], problems: &[&str], scipy_note: &str) -> String {
    let mut s =
        String::from("# Work-precision table (`cargo bench -p ode --bench work_precision`)\n\n");
    let _ = writeln!(
        s,
        "rtol = atol = tol; error: max-norm of y(t_end) - reference; wall: best of repeated runs.\n{scipy_note}\n"
    );
    s.push_str("## Goal check (tol 1e-6 .. 1e-12)\n\n");
    s.push_str(&goal_table(rows, problems));
    for p in problems {
        let _ = writeln!(
            s,
            "\n## {p}\n\n| method | tol | error | evals | accepted | rejected | wall (s) |\n|---|---|---|---|---|---|---|"
        );
        for r in rows.iter().filter(|r| r.problem == *p) {
            let _ = writeln!(
                s,
                "| {} | {:.0e} | {:.3e} | {} | {} | {} | {:.3e} |",
                r.method, r.tol, r.error, r.evals, r.accepted, r.rejected, r.wall_s
            );
        }
    }
    s
}

/// Error against wall time, one panel per problem, one line per method.
fn svg(rows: &[Row], problems: &[&str], path: &Path) -> Result<(), Box<dyn std::error::Error>> {
    let root = SVGBackend::new(path, (1400, 1100)).into_drawing_area();
    root.fill(&WHITE)?;
    let panels = root.split_evenly((2, 2));
    let mut methods: Vec<String> = rows.iter().map(|r| r.method.clone()).collect();
    methods.dedup();
    methods.sort();
    methods.dedup();
    for (area, p) in panels.iter().zip(problems) {
        let pr: Vec<&Row> = rows
            .iter()
            .filter(|r| r.problem == *p && r.error > 0.0 && r.wall_s > 0.0)
            .collect();
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for r in &pr {
            x0 = x0.min(r.error.max(1e-17));
            x1 = x1.max(r.error);
            y0 = y0.min(r.wall_s);
            y1 = y1.max(r.wall_s);
        }
        let mut chart = ChartBuilder::on(area)
            .caption(format!("{p}: wall time against error"), ("sans-serif", 20))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(
                (x0 / 2.0..x1 * 2.0).log_scale(),
                (y0 / 2.0..y1 * 2.0).log_scale(),
            )?;
        chart
            .configure_mesh()
            .x_desc("error at t_end (max norm)")
            .y_desc("wall time (s)")
            .x_label_formatter(&|v| format!("{v:.0e}"))
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .draw()?;
        for (i, m) in methods.iter().enumerate() {
            let pts: Vec<(f64, f64)> = pr
                .iter()
                .filter(|r| &r.method == m)
                .map(|r| (r.error.max(1e-17), r.wall_s))
                .collect();
            if pts.is_empty() {
                continue;
            }
            let color = Palette99::pick(i).to_rgba();
            chart
                .draw_series(LineSeries::new(pts.clone(), color.stroke_width(2)))?
                .label(m.as_str())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
            chart.draw_series(
                pts.iter()
                    .map(|&(x, y)| Circle::new((x, y), 3, color.filled())),
            )?;
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font(("sans-serif", 12))
            .draw()?;
    }
    root.present()?;
    Ok(())
}

fn out_dir() -> PathBuf {
    std::env::var_os("WORK_PRECISION_OUT")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/work-precision")
        })
}

fn refs_line(name: &str, r: &[f64]) -> String {
    let v: Vec<String> = r.iter().map(|x| format!("{x:e}")).collect();
    format!("{name},{}\n", v.join(","))
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let dir = out_dir();
    std::fs::create_dir_all(&dir).expect("output directory");
    let mut rows = Vec::new();
    let mut refs = String::new();
    let arenstorf_p = Problem {
        name: "arenstorf",
        f: arenstorf,
        y0: Y0_ARENSTORF,
        t_end: T_ARENSTORF,
        exact: Some(Y0_ARENSTORF),
    };
    let r = measure(&arenstorf_p, quick, &mut rows);
    refs += &refs_line("arenstorf", &r);
    let pleiades_p = Problem {
        name: "pleiades",
        f: pleiades,
        y0: Y0_PLEIADES,
        t_end: 3.0,
        exact: None,
    };
    let r = measure(&pleiades_p, quick, &mut rows);
    refs += &refs_line("pleiades", &r);
    let lorenz_p = Problem {
        name: "lorenz",
        f: lorenz,
        y0: [-8.0, 8.0, 27.0],
        t_end: 2.0,
        exact: None,
    };
    let r = measure(&lorenz_p, quick, &mut rows);
    refs += &refs_line("lorenz", &r);
    let vdp_p = Problem {
        name: "vdp",
        f: vdp,
        y0: [2.0, 0.0],
        t_end: 20.0,
        exact: None,
    };
    let r = measure(&vdp_p, quick, &mut rows);
    refs += &refs_line("vdp", &r);

    let scipy_note = match scipy_rows(&dir, &refs, quick) {
        Ok(sc) => {
            rows.extend(sc);
            "SciPy rows: `benches/work_precision.py`, run in this run.".to_string()
        }
        Err(why) => format!("**SciPy rows missing: {why}** (install scipy: `pip install scipy`)."),
    };
    println!("{scipy_note}");
    let problems = ["arenstorf", "pleiades", "lorenz", "vdp"];
    std::fs::write(dir.join("work_precision.csv"), csv(&rows)).expect("csv");
    let md = markdown(&rows, &problems, &scipy_note);
    std::fs::write(dir.join("work_precision.md"), &md).expect("md");
    if let Err(e) = svg(&rows, &problems, &dir.join("work_precision.svg")) {
        println!("SVG not written: {e}");
    }
    println!("{md}");
    println!("written to {}", dir.display());
}
