//! Settings of the adaptive methods: tolerances, step-size controller,
//! step bounds, automatic initial step.
//!
//! ## Error norm (Hairer, Nørsett & Wanner I, eq. II.4.11)
//!
//! With `e` the embedded error estimate of a step from `y` to `y_new`,
//!
//! ```text
//! sc_i = atol_i + rtol_i * max(|y_i|, |y_new_i|)
//! err  = sqrt( (1/n) Σ_i (e_i / sc_i)^2 )
//! ```
//!
//! and a step is acceptable when `err <= 1` (`< 1` for [`Controller::ScipyRk45`]).
//! `rtol`/`atol` are dimensionless/in the units of the state; each may be a
//! scalar or one value per component.
//!
//! ## Controllers
//!
//! With `q` the order of the lower-order member of the pair:
//!
//! * [`Controller::HairerPi`] (default; Hairer & Wanner's `DOPRI5` code,
//!   HNW I Sec. II.4 and IV.2): `fac = err^(1/(q+1) - 0.75 β) / err_prev^β`,
//!   `h_new = h / clamp(fac/safety, 1/facmax, 1/facmin)`; after a rejection
//!   the step may not grow. `β = 0` gives the classic I controller.
//! * [`Controller::ScipyRk45`]: the logic of SciPy's `RK45`/`RK23`
//!   (`scipy/integrate/_ivp/rk.py`): `factor = min(10, 0.9 err^(-1/(q+1)))`
//!   on acceptance (at most 1 right after a rejection), `max(0.2, 0.9
//!   err^(-1/(q+1)))` on rejection, accept iff `err < 1`, the last step
//!   clipped to `t_end`. With the same tolerances and first step it takes the
//!   same steps as `solve_ivp(method="RK45")` (with `DormandPrince54`) and
//!   `method="RK23"` (with `BogackiShampine32`); verified in `tests/scipy.rs`.
//!
//! ## Automatic initial step (HNW I Sec. II.4, "starting step size")
//!
//! With the RMS norm `‖v‖ = sqrt(mean((v_i / sc_i)^2))`, `sc_i = atol_i +
//! rtol_i |y0_i|`: `d0 = ‖y0‖`, `d1 = ‖f0‖`, `h0 = 0.01 d0/d1` (or `1e-6` if
//! either is below `1e-5`), one explicit Euler step gives `d2 = ‖f(t0+h0,
//! y0+h0 f0) - f0‖ / h0`, `h1 = (0.01 / max(d1, d2))^(1/(q+1))` (or
//! `max(1e-6, 1e-3 h0)` if both are below `1e-15`), and
//! `h = min(100 h0, h1, t_end - t0, h_max)`. This is exactly SciPy's
//! `select_initial_step`; it costs one right-hand-side evaluation.

use crate::error::{non_negative, positive, OdeError};

/// Step-size controller of the adaptive methods.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Controller {
    /// Hairer's PI controller (the default, with [`Controller::HAIRER_DEFAULT`]).
    HairerPi {
        /// Safety factor in `(0, 1]` (default 0.9).
        safety: f64,
        /// Smallest step-size ratio, in `(0, 1]` (default 0.2).
        facmin: f64,
        /// Largest step-size ratio, `>= 1` (default 10).
        facmax: f64,
        /// PI (Lund) stabilisation exponent `β` in `[0, 0.2]` (default 0.04).
        beta: f64,
    },
    /// SciPy's `RK45` step-size logic (safety 0.9, factors 0.2..10, no PI term).
    ScipyRk45,
}

impl Controller {
    /// Hairer's defaults: safety 0.9, facmin 0.2, facmax 10, beta 0.04.
    pub const HAIRER_DEFAULT: Controller = Controller::HairerPi {
        safety: 0.9,
        facmin: 0.2,
        facmax: 10.0,
        beta: 0.04,
    };

    /// The controller of Hairer's `dop853.f` (its defaults `SAFE = 0.9`,
    /// `FAC1 = 0.333`, `FAC2 = 6`, `BETA = 0`): safety 0.9, facmin 0.333,
    /// facmax 6, beta 0, the default of
    /// [`DormandPrince853`](crate::DormandPrince853). (With `beta > 0`,
    /// `dop853.f` uses `err^(1/8 - 0.2 β)` where this controller uses
    /// `err^(1/8 - 0.75 β)`; at its default `β = 0` the two are the same.)
    pub const HAIRER_DOP853: Controller = Controller::HairerPi {
        safety: 0.9,
        facmin: 0.333,
        facmax: 6.0,
        beta: 0.0,
    };

    fn validate(self) -> Result<Self, OdeError> {
        if let Controller::HairerPi {
            safety,
            facmin,
            facmax,
            beta,
        } = self
        {
            let bad = |name, value, reason| {
                Err(OdeError::InvalidSetting {
                    name,
                    value,
                    reason,
                })
            };
            if !(safety > 0.0 && safety <= 1.0) {
                return bad("safety", safety, "must be in (0, 1]");
            }
            if !(facmin > 0.0 && facmin <= 1.0) {
                return bad("facmin", facmin, "must be in (0, 1]");
            }
            if !(facmax >= 1.0 && facmax.is_finite()) {
                return bad("facmax", facmax, "must be finite and >= 1");
            }
            if !(0.0..=0.2).contains(&beta) {
                return bad("beta", beta, "must be in [0, 0.2]");
            }
        }
        Ok(self)
    }
}

impl Default for Controller {
    fn default() -> Self {
        Controller::HAIRER_DEFAULT
    }
}

/// A tolerance: one value for all components or one per component.
#[derive(Debug, Clone, PartialEq)]
pub enum Tolerance {
    /// The same value for every component.
    Scalar(f64),
    /// One value per component (length must equal the state dimension).
    PerComponent(Vec<f64>),
}

impl Tolerance {
    /// Expands into one value per component of an `n`-dimensional state.
    pub(crate) fn expand(&self, name: &'static str, n: usize) -> Result<Vec<f64>, OdeError> {
        match self {
            Tolerance::Scalar(v) => Ok(vec![*v; n]),
            Tolerance::PerComponent(v) if v.len() == n => Ok(v.clone()),
            Tolerance::PerComponent(v) => Err(OdeError::DimensionMismatch {
                name,
                expected: n,
                found: v.len(),
            }),
        }
    }
}

/// Default relative tolerance of the adaptive methods.
pub const DEFAULT_RTOL: f64 = 1e-6;
/// Default absolute tolerance of the adaptive methods.
pub const DEFAULT_ATOL: f64 = 1e-9;
/// Default limit on attempted steps per run.
pub const DEFAULT_MAX_STEPS: usize = 10_000_000;

/// The settings shared by every adaptive method; built through the
/// methods' `with_*` functions, read back with their `settings()`.
#[derive(Debug, Clone, PartialEq)]
pub struct AdaptiveSettings {
    /// Relative tolerance (default [`DEFAULT_RTOL`] = 1e-6).
    pub rtol: Tolerance,
    /// Absolute tolerance (default [`DEFAULT_ATOL`] = 1e-9).
    pub atol: Tolerance,
    /// First step; `None` = automatic (see module docs).
    pub h_init: Option<f64>,
    /// Smallest allowed step (default 0: only the `10 ulp(t)` floor applies).
    pub h_min: f64,
    /// Largest allowed step (default `+inf`).
    pub h_max: f64,
    /// Limit on attempted (accepted + rejected) steps (default [`DEFAULT_MAX_STEPS`]).
    pub max_steps: usize,
    /// Step-size controller (default [`Controller::HAIRER_DEFAULT`]).
    pub controller: Controller,
    /// Step onto the switches of the system's switching functions
    /// ([`crate::System::switches`]) instead of rejecting into them
    /// (default `false`; `docs/numerics.md` §1.14).
    pub locate_switches: bool,
}

impl Default for AdaptiveSettings {
    fn default() -> Self {
        AdaptiveSettings {
            rtol: Tolerance::Scalar(DEFAULT_RTOL),
            atol: Tolerance::Scalar(DEFAULT_ATOL),
            h_init: None,
            h_min: 0.0,
            h_max: f64::INFINITY,
            max_steps: DEFAULT_MAX_STEPS,
            controller: Controller::HAIRER_DEFAULT,
            locate_switches: false,
        }
    }
}

fn check_vec(name: &'static str, v: &[f64]) -> Result<(), OdeError> {
    for &x in v {
        non_negative(name, x)?;
    }
    Ok(())
}

impl AdaptiveSettings {
    pub(crate) fn set_rtol(&mut self, v: f64) -> Result<(), OdeError> {
        self.rtol = Tolerance::Scalar(non_negative("rtol", v)?);
        Ok(())
    }
    pub(crate) fn set_atol(&mut self, v: f64) -> Result<(), OdeError> {
        self.atol = Tolerance::Scalar(non_negative("atol", v)?);
        Ok(())
    }
    pub(crate) fn set_rtol_vec(&mut self, v: Vec<f64>) -> Result<(), OdeError> {
        check_vec("rtol", &v)?;
        self.rtol = Tolerance::PerComponent(v);
        Ok(())
    }
    pub(crate) fn set_atol_vec(&mut self, v: Vec<f64>) -> Result<(), OdeError> {
        check_vec("atol", &v)?;
        self.atol = Tolerance::PerComponent(v);
        Ok(())
    }
    pub(crate) fn set_h_init(&mut self, v: f64) -> Result<(), OdeError> {
        self.h_init = Some(positive("h_init", v)?);
        Ok(())
    }
    pub(crate) fn set_h_min(&mut self, v: f64) -> Result<(), OdeError> {
        self.h_min = non_negative("h_min", v)?;
        Ok(())
    }
    pub(crate) fn set_h_max(&mut self, v: f64) -> Result<(), OdeError> {
        if v.is_nan() || v <= 0.0 {
            return Err(OdeError::InvalidSetting {
                name: "h_max",
                value: v,
                reason: "must be > 0 (+inf allowed)",
            });
        }
        self.h_max = v;
        Ok(())
    }
    pub(crate) fn set_max_steps(&mut self, v: usize) -> Result<(), OdeError> {
        if v == 0 {
            return Err(OdeError::InvalidSetting {
                name: "max_steps",
                value: 0.0,
                reason: "must be >= 1",
            });
        }
        self.max_steps = v;
        Ok(())
    }
    pub(crate) fn set_controller(&mut self, c: Controller) -> Result<(), OdeError> {
        self.controller = c.validate()?;
        Ok(())
    }

    /// Per-run checks that need the state dimension; returns expanded
    /// `(rtol, atol)`.
    pub(crate) fn resolve(&self, n: usize) -> Result<(Vec<f64>, Vec<f64>), OdeError> {
        let rtol = self.rtol.expand("rtol", n)?;
        let atol = self.atol.expand("atol", n)?;
        for (r, a) in rtol.iter().zip(&atol) {
            if *r + *a <= 0.0 {
                return Err(OdeError::InvalidSetting {
                    name: "atol",
                    value: *a,
                    reason: "rtol and atol are both 0 for a component",
                });
            }
        }
        if self.h_min > self.h_max {
            return Err(OdeError::InvalidSetting {
                name: "h_min",
                value: self.h_min,
                reason: "must not exceed h_max",
            });
        }
        Ok((rtol, atol))
    }
}

/// Generates the documented `with_*` builder methods of an adaptive method
/// struct holding `settings: AdaptiveSettings`.
macro_rules! adaptive_builders {
    ($ty:ident) => {
        impl $ty {
            /// Relative tolerance for every component (finite, `>= 0`).
            ///
            /// # Errors
            /// [`OdeError::InvalidSetting`] for a negative or non-finite value.
            pub fn with_rtol(mut self, rtol: f64) -> Result<Self, OdeError> {
                self.settings.set_rtol(rtol)?;
                Ok(self)
            }
            /// Absolute tolerance for every component (finite, `>= 0`, state units).
            ///
            /// # Errors
            /// [`OdeError::InvalidSetting`] for a negative or non-finite value.
            pub fn with_atol(mut self, atol: f64) -> Result<Self, OdeError> {
                self.settings.set_atol(atol)?;
                Ok(self)
            }
            /// One relative tolerance per component; the length is checked
            /// against the state when a run starts.
            ///
            /// # Errors
            /// [`OdeError::InvalidSetting`] for a negative or non-finite entry.
            pub fn with_rtol_vec(mut self, rtol: Vec<f64>) -> Result<Self, OdeError> {
                self.settings.set_rtol_vec(rtol)?;
                Ok(self)
            }
            /// One absolute tolerance per component; the length is checked
            /// against the state when a run starts.
            ///
            /// # Errors
            /// [`OdeError::InvalidSetting`] for a negative or non-finite entry.
            pub fn with_atol_vec(mut self, atol: Vec<f64>) -> Result<Self, OdeError> {
                self.settings.set_atol_vec(atol)?;
                Ok(self)
            }
            /// First step size (else chosen automatically, see [`crate::settings`]).
            ///
            /// # Errors
            /// [`OdeError::InvalidSetting`] unless finite and `> 0`.
            pub fn with_h_init(mut self, h: f64) -> Result<Self, OdeError> {
                self.settings.set_h_init(h)?;
                Ok(self)
            }
            /// Smallest allowed step; a smaller required step ends the run
            /// with [`OdeError::StepSizeUnderflow`].
            ///
            /// # Errors
            /// [`OdeError::InvalidSetting`] unless finite and `>= 0`.
            pub fn with_h_min(mut self, h: f64) -> Result<Self, OdeError> {
                self.settings.set_h_min(h)?;
                Ok(self)
            }
            /// Largest allowed step (`+inf` = no limit).
            ///
            /// # Errors
            /// [`OdeError::InvalidSetting`] unless `> 0`.
            pub fn with_h_max(mut self, h: f64) -> Result<Self, OdeError> {
                self.settings.set_h_max(h)?;
                Ok(self)
            }
            /// Limit on attempted steps per run.
            ///
            /// # Errors
            /// [`OdeError::InvalidSetting`] for 0.
            pub fn with_max_steps(mut self, n: usize) -> Result<Self, OdeError> {
                self.settings.set_max_steps(n)?;
                Ok(self)
            }
            /// Step-size controller.
            ///
            /// # Errors
            /// [`OdeError::InvalidSetting`] for parameters outside their
            /// documented ranges.
            pub fn with_controller(mut self, c: Controller) -> Result<Self, OdeError> {
                self.settings.set_controller(c)?;
                Ok(self)
            }
            /// Locate the switches of the system's switching functions
            /// ([`System::switches`](crate::System::switches)): a rejected
            /// trial step across a sign change of some `g_i` is not shrunk by
            /// the controller; the first switch is found on the trial's dense
            /// output, an approach step ends just before it, a short crossing
            /// step crosses it, and the step after it starts again at the
            /// size tried before it (`docs/numerics.md` §1.14). Without
            /// switching functions, or `false` (the default), nothing changes.
            ///
            /// # Errors
            /// None; the `Result` keeps every `with_*` setter alike.
            pub fn with_switch_location(mut self, on: bool) -> Result<Self, OdeError> {
                self.settings.locate_switches = on;
                Ok(self)
            }
            /// The current settings.
            pub fn settings(&self) -> &AdaptiveSettings {
                &self.settings
            }
        }
    };
}
pub(crate) use adaptive_builders;
