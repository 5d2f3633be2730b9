use num_complex::Complex64;
use rustfft::algorithm::{BluesteinsAlgorithm, GoodThomasAlgorithm};
use rustfft::{Fft, FftPlanner};
use std::sync::Arc;
use std::time::Instant;
#[test]
fn probe() {
    let mut p = FftPlanner::<f64>::new();
    let mut plans: Vec<(String, Arc<dyn Fft<f64>>)> = vec![("planner".into(), p.plan_fft_forward(121_991))];
    for inner in [5832usize, 6144, 6561, 8192] {
        let b: Arc<dyn Fft<f64>> = Arc::new(BluesteinsAlgorithm::new(2837, p.plan_fft_forward(inner)));
        plans.push((format!("gt/{inner}"), Arc::new(GoodThomasAlgorithm::new(p.plan_fft_forward(43), b))));
    }
    let mut best = vec![f64::INFINITY; plans.len()];
    let mut buf = vec![Complex64::new(1.0, 0.5); 121_991];
    let mut scratch = vec![Complex64::default(); plans.iter().map(|p| p.1.get_inplace_scratch_len()).max().unwrap()];
    for _ in 0..40 {
        for (i, (_, f)) in plans.iter().enumerate() {
            let t = Instant::now();
            f.process_with_scratch(&mut buf, &mut scratch[..f.get_inplace_scratch_len()]);
            best[i] = best[i].min(t.elapsed().as_secs_f64() * 1e3);
        }
    }
    for (i, (n, _)) in plans.iter().enumerate() { println!("{n}: {:.3} ms", best[i]); }
}
