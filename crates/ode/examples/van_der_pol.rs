//! Van der Pol oscillator `x'' - mu (1 - x^2) x' + x = 0`, mu = 1, integrated
//! with adaptive Dormand-Prince 5(4) and sampled uniformly at 10 Hz from the
//! dense output; prints `t x v` rows and the run statistics.
//!
//! Run: `cargo run --release -p ode --example van_der_pol`

use ode::{DormandPrince54, IntegratorExt, OdeError};

fn main() -> Result<(), OdeError> {
    let mu = 1.0;
    let vdp = move |_t: f64, y: &[f64; 2], dy: &mut [f64; 2]| {
        dy[0] = y[1];
        dy[1] = mu * (1.0 - y[0] * y[0]) * y[1] - y[0];
    };
    let solver = DormandPrince54::new().with_rtol(1e-8)?.with_atol(1e-10)?;
    println!("# t x v");
    let stats = solver.sample_uniform(&vdp, 0.0, &[2.0, 0.0], 20.0, 10.0, |t, y| {
        println!("{t:6.2} {:+.9} {:+.9}", y[0], y[1]);
    })?;
    println!(
        "# accepted steps {}, rejected {}, rhs evaluations {}, step sizes {:.3e}..{:.3e}",
        stats.accepted, stats.rejected, stats.rhs_evals, stats.h_min_taken, stats.h_max_taken
    );
    Ok(())
}
