use ode::{Control, DenseStep, DormandPrince54, Integrator, Rk4};
use std::hint::black_box;
const DIM: usize = 22;
fn cheap(_t: f64, y: &[f64; DIM], d: &mut [f64; DIM]) {
    for i in 0..DIM { d[i] = -y[i] * (1.0 + i as f64 * 0.01); }
}
fn main() {
    let which = std::env::args().nth(1).unwrap_or_default();
    let y0 = [1.0; DIM];
    let n = 2_000_000.0;
    if which == "rk4" {
        let st = Rk4::new(1e-6).unwrap().integrate(&cheap, 0.0, &y0, n * 1e-6, &mut |s: &DenseStep<'_, [f64; DIM]>| { black_box(s.y_new()[0]); Control::Continue }).unwrap();
        println!("{:?}", st);
    } else {
        let dp = DormandPrince54::new().with_h_max(1e-4).unwrap().with_rtol(1e3).unwrap().with_atol(1e3).unwrap();
        let st = dp.integrate(&cheap, 0.0, &y0, 1e-4 * n / 4.0, &mut |s: &DenseStep<'_, [f64; DIM]>| { black_box(s.y_new()[0]); Control::Continue }).unwrap();
        println!("{:?}", st);
    }
}
