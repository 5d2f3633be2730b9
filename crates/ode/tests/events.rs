//! Event location (references: closed forms of free fall and of the
//! harmonic oscillator).

use ode::{
    BogackiShampine32, Direction, DormandPrince54, Event, IntegratorExt, Rk4, Rk4StepDoubling,
};

const G: f64 = 9.81;

fn ball(_t: f64, y: &[f64; 2], d: &mut [f64; 2]) {
    d[0] = y[1];
    d[1] = -G;
}

/// Ground contact of a ball dropped from h: t = sqrt(2h/g) (free fall).
#[test]
fn falling_ball_contact_time_to_1e_10() {
    for h in [1.0, 10.0, 123.4] {
        let t_hit = (2.0 * h / G).sqrt();
        let mut ground = [Event::new(|_t, y: &[f64]| y[0])
            .direction(Direction::Falling)
            .terminal(true)];
        let sol = DormandPrince54::new()
            .solve_events(&ball, 0.0, &[h, 0.0], 100.0, &mut ground)
            .unwrap();
        assert_eq!(sol.events.len(), 1);
        let hit = &sol.events[0];
        assert!(
            (hit.t - t_hit).abs() < 1e-10,
            "h = {h}: {} vs {t_hit}",
            hit.t
        );
        assert!(hit.y[0].abs() < 1e-9);
        assert!((hit.y[1] + G * t_hit).abs() < 1e-9);
        assert_eq!(hit.direction, Direction::Falling);
        assert!(sol.terminated);
        assert_eq!(sol.t, hit.t);
        // fixed-step RK4 with Hermite dense output is exact for this quadratic too
        let mut ground = [Event::new(|_t, y: &[f64]| y[0]).terminal(true)];
        let sol = Rk4::new(0.01)
            .unwrap()
            .solve_events(&ball, 0.0, &[h, 0.0], 100.0, &mut ground)
            .unwrap();
        assert!((sol.events[0].t - t_hit).abs() < 1e-10);
    }
}

fn osc(_t: f64, y: &[f64; 2], d: &mut [f64; 2]) {
    d[0] = y[1];
    d[1] = -y[0];
}

/// x = cos t crosses 0 at t = pi/2 + k pi, falling for even k; the event
/// times are as accurate as the dense output (tolerance 1e-10 at rtol 1e-12).
#[test]
fn oscillator_zero_crossings_with_direction_filter() {
    let solver = DormandPrince54::new()
        .with_rtol(1e-12)
        .unwrap()
        .with_atol(1e-12)
        .unwrap();
    let mut evs = [
        Event::new(|_t, y: &[f64]| y[0]),
        Event::new(|_t, y: &[f64]| y[0]).direction(Direction::Rising),
    ];
    let sol = solver
        .solve_events(&osc, 0.0, &[1.0, 0.0], 20.0, &mut evs)
        .unwrap();
    let both: Vec<_> = sol.events.iter().filter(|e| e.event == 0).collect();
    let rising: Vec<_> = sol.events.iter().filter(|e| e.event == 1).collect();
    assert_eq!(both.len(), 6); // pi/2 + k pi < 20 for k = 0..5
    assert_eq!(rising.len(), 3);
    for (k, e) in both.iter().enumerate() {
        let exact = std::f64::consts::FRAC_PI_2 + k as f64 * std::f64::consts::PI;
        assert!((e.t - exact).abs() < 1e-10, "k = {k}: {} vs {exact}", e.t);
        let want = if k % 2 == 0 {
            Direction::Falling
        } else {
            Direction::Rising
        };
        assert_eq!(e.direction, want);
    }
    for e in &rising {
        assert_eq!(e.direction, Direction::Rising);
    }
    assert!(!sol.terminated);
    assert_eq!(sol.t, 20.0);
    assert!((sol.y[0] - 20f64.cos()).abs() < 1e-9);
    // time order
    assert!(sol.events.windows(2).all(|w| w[0].t <= w[1].t));
}

/// A terminal event stops the run; events later in the same step are dropped.
#[test]
fn terminal_event_stops_and_drops_later_crossings() {
    for (name, sol) in [
        (
            "bs32",
            BogackiShampine32::new()
                .with_h_max(10.0)
                .unwrap()
                .solve_events(
                    &osc,
                    0.0,
                    &[1.0, 0.0],
                    20.0,
                    &mut [
                        Event::new(|t, _y: &[f64]| t - 1.0).terminal(true),
                        Event::new(|t, _y: &[f64]| t - 1.5),
                    ],
                ),
        ),
        (
            "doubling",
            Rk4StepDoubling::new().solve_events(
                &osc,
                0.0,
                &[1.0, 0.0],
                20.0,
                &mut [
                    Event::new(|t, _y: &[f64]| t - 1.5),
                    Event::new(|t, _y: &[f64]| t - 1.0).terminal(true),
                ],
            ),
        ),
    ] {
        let sol = sol.unwrap();
        assert!(sol.terminated, "{name}");
        assert!((sol.t - 1.0).abs() < 1e-12, "{name}: {}", sol.t);
        assert!(sol.events.iter().all(|e| e.t <= 1.0 + 1e-12), "{name}");
        assert!((sol.y[0] - 1f64.cos()).abs() < 1e-5, "{name}");
    }
}
