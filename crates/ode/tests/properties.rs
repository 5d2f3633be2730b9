//! Property tests (proptest): robustness to arbitrary settings, energy
//! behaviour of the undamped oscillator as predicted by the methods'
//! stability polynomials, monotone time ending exactly at `t_end`.

mod common;

use ode::{
    BogackiShampine32, CashKarp54, Controller, DormandPrince54, Integrator, IntegratorExt,
    OdeError, Rk4, Rk4StepDoubling,
};
use proptest::prelude::*;

fn osc(_t: f64, y: &[f64; 2], d: &mut [f64; 2]) {
    d[0] = y[1];
    d[1] = -4.0 * y[0];
}

/// Any f64, with the awkward values over-represented.
fn any_value() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.0),
        Just(-0.0),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(f64::MIN_POSITIVE),
        Just(1e-300),
        -1e3..1e3f64,
        1e-12..1.0f64,
        any::<f64>(),
    ]
}

/// Ok or a typed error; a panic fails the property.
fn checked<I: Integrator>(m: Result<I, OdeError>, t0: f64, t_end: f64) {
    if let Ok(m) = m {
        let r = m.solve_steps(&osc, t0, &[1.0, 0.0], t_end);
        if let Ok(sol) = r {
            assert_eq!(*sol.t.last().unwrap(), t_end);
            assert!(sol.y.iter().all(|y| y.iter().all(|v| v.is_finite())));
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    /// Arbitrary settings and spans never panic and never return a
    /// non-finite state; runs are bounded by max_steps <= 2000.
    #[test]
    fn any_settings_give_ok_or_typed_error(
        rtol in any_value(), atol in any_value(), h_init in any_value(),
        h_min in any_value(), h_max in any_value(), max_steps in 0usize..2000,
        safety in any_value(), facmin in any_value(), facmax in any_value(), beta in any_value(),
        scipy in any::<bool>(), t0 in any_value(), span in any_value(), h in any_value(),
    ) {
        let t_end = t0 + span;
        let controller = if scipy {
            Controller::ScipyRk45
        } else {
            Controller::HairerPi { safety, facmin, facmax, beta }
        };
        let dp = DormandPrince54::new()
            .with_rtol(rtol)
            .and_then(|m| m.with_atol(atol))
            .and_then(|m| m.with_h_init(h_init))
            .and_then(|m| m.with_h_min(h_min))
            .and_then(|m| m.with_h_max(h_max))
            .and_then(|m| m.with_max_steps(max_steps))
            .and_then(|m| m.with_controller(controller));
        checked(dp, t0, t_end);
        let sd = Rk4StepDoubling::new().with_rtol(rtol).and_then(|m| m.with_max_steps(max_steps));
        checked(sd, t0, t_end);
        // fixed step: only run when the step count is bounded
        if let Ok(m) = Rk4::new(h) {
            if (t_end - t0).abs() / h < 1e4 {
                checked(Ok(m), t0, t_end);
            }
        } else {
            prop_assert!(!(h > 0.0 && h.is_finite()));
        }
        // uniform sampling with an arbitrary rate (collected only when small)
        if ((t_end - t0) * h).abs() < 1e5 {
            let _ = DormandPrince54::new().solve_uniform(&osc, t0, &[1.0, 0.0], t_end, h);
        }
        if h.is_nan() || h <= 0.0 || h > 1e16 {
            // invalid rates, or more than 2^53 samples in 1 s: typed error
            let r = DormandPrince54::new().sample_uniform(&osc, 0.0, &[1.0, 0.0], 1.0, h, |_, _| {});
            prop_assert!(
                matches!(r, Err(OdeError::InvalidSetting { name: "sample_rate_hz", .. })),
                "{:?}", r
            );
        }
    }

    /// Undamped oscillator x'' = -w^2 x at constant step h: for a linear
    /// problem one RK step multiplies the energy (v^2 + w^2 x^2)/2 by
    /// |R(i w h)|^2, R the stability polynomial (HNW I Sec. IV.2):
    /// RK4 R(z) = sum_{k<=4} z^k/k!; DP5 R(z) = sum_{k<=5} z^k/k! + z^6/600.
    /// We check the measured energy ratio against |R|^(2n) and the drift
    /// against its leading term.
    #[test]
    fn oscillator_energy_drift_matches_order(w in 0.5..5.0f64, wh in 0.01..0.5f64, n in 1usize..3000) {
        let h = wh / w;
        let t_end = n as f64 * h;
        let sys = move |_t: f64, y: &[f64; 2], d: &mut [f64; 2]| { d[0] = y[1]; d[1] = -w * w * y[0]; };
        let energy = |y: &[f64; 2]| 0.5 * (y[1] * y[1] + w * w * y[0] * y[0]);
        let stability = |coef: &[f64]| {
            // |R(i y)|^2 for real coefficients, y = w h
            let (mut re, mut im, mut pow) = (0.0, 0.0, 1.0);
            for (k, c) in coef.iter().enumerate() {
                match k % 4 { 0 => re += c * pow, 1 => im += c * pow, 2 => re -= c * pow, _ => im -= c * pow }
                pow *= wh;
            }
            re * re + im * im
        };
        let rk4 = [1.0, 1.0, 0.5, 1.0 / 6.0, 1.0 / 24.0];
        let dp5 = [1.0, 1.0, 0.5, 1.0 / 6.0, 1.0 / 24.0, 1.0 / 120.0, 1.0 / 600.0];
        for (name, coef, sol) in [
            ("RK4", &rk4[..], Rk4::new(h).unwrap().solve_steps(&sys, 0.0, &[1.0, 0.0], t_end)),
            ("DP5", &dp5[..], common_fixed_dp(h).solve_steps(&sys, 0.0, &[1.0, 0.0], t_end)),
        ] {
            let sol = sol.unwrap();
            prop_assert_eq!(sol.stats.accepted, n);
            let ratio = energy(sol.y.last().unwrap()) / energy(&[1.0, 0.0]);
            let predicted = stability(coef).powi(n as i32);
            prop_assert!((ratio - predicted).abs() < 1e-12 * n as f64 + 1e-13,
                "{}: ratio {} vs predicted {}", name, ratio, predicted);
            // bounded by the leading term: |R(iy)|^2 = 1 - y^6/72 + O(y^8) for
            // RK4 and 1 - y^6/1800 + O(y^8) for DP5 (from R - e^z = O(z^(p+1))),
            // i.e. a drift O(T w^6 h^5) over the run
            let lead = if name == "RK4" { wh.powi(6) / 72.0 } else { wh.powi(6) / 1800.0 };
            prop_assert!(1.0 - ratio <= 1.05 * n as f64 * lead + 1e-11 * n as f64);
        }
    }

    /// Time strictly increases and every run ends exactly at t_end, for
    /// every method and arbitrary spans.
    #[test]
    fn time_is_monotone_and_ends_at_t_end(t0 in -1e3..1e3f64, span in 1e-9..30.0f64, method in 0usize..5, fs in 1.0..500.0f64) {
        let t_end = t0 + span;
        let y0 = [1.0, 0.0];
        let sol = match method {
            0 => Rk4::new(0.05).unwrap().solve_steps(&osc, t0, &y0, t_end),
            1 => DormandPrince54::new().solve_steps(&osc, t0, &y0, t_end),
            2 => BogackiShampine32::new().solve_steps(&osc, t0, &y0, t_end),
            3 => CashKarp54::new().with_controller(Controller::ScipyRk45).unwrap().solve_steps(&osc, t0, &y0, t_end),
            _ => Rk4StepDoubling::new().solve_steps(&osc, t0, &y0, t_end),
        }.unwrap();
        prop_assert!(sol.t.windows(2).all(|w| w[0] < w[1]));
        prop_assert_eq!(*sol.t.last().unwrap(), t_end);
        prop_assert_eq!(sol.stats.t_final, t_end);
        let u = DormandPrince54::new().solve_uniform(&osc, t0, &y0, t_end, fs).unwrap();
        prop_assert!(u.t.windows(2).all(|w| w[0] < w[1]));
        prop_assert_eq!(u.t[0], t0);
        prop_assert!(*u.t.last().unwrap() <= t_end);
        prop_assert!(t_end - *u.t.last().unwrap() < 1.0 / fs + 1e-9);
    }
}

fn common_fixed_dp(h: f64) -> DormandPrince54 {
    at_fixed_step!(DormandPrince54::new(), h)
}
