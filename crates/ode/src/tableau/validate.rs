//! [`ButcherTableau::validate`]: the checks a tableau passes before the
//! engine runs it (see the parent module's docs for the list).

use super::{ButcherTableau, ExtraStages, Interpolant, MAX_STAGES, TABLEAU_TOL};
use crate::error::TableauError;

type Check = Result<(), TableauError>;

/// `found` has the length `expected`.
fn length(field: &'static str, row: Option<usize>, expected: usize, found: usize) -> Check {
    if found == expected {
        Ok(())
    } else {
        Err(TableauError::Length {
            field,
            row,
            expected,
            found,
        })
    }
}

/// Every entry of `v` is finite.
fn finite(field: &'static str, row: Option<usize>, v: &[f64]) -> Check {
    match v.iter().position(|x| !x.is_finite()) {
        None => Ok(()),
        Some(i) => Err(TableauError::NonFinite {
            field,
            row,
            index: Some(i),
            value: v[i],
        }),
    }
}

/// `|found - expected| <= TABLEAU_TOL`.
fn close(
    (field, row, index): (&'static str, Option<usize>, Option<usize>),
    found: f64,
    expected: f64,
    condition: &'static str,
) -> Check {
    if (found - expected).abs() <= TABLEAU_TOL {
        Ok(())
    } else {
        Err(TableauError::Condition {
            field,
            row,
            index,
            found,
            expected,
            condition,
        })
    }
}

impl ButcherTableau {
    /// Checks that the engine can run this tableau and that its
    /// coefficients are consistent, in this order: the stage count
    /// (`1..=`[`MAX_STAGES`]); the lengths of `a` (`s` rows, row `i` with `i`
    /// entries), `b`, `e` and the interpolant's `P` (`s` each); every
    /// coefficient finite; `c_i = Σ_j a_ij`, `Σ_i b_i = 1`, `Σ_i e_i = 0`
    /// and `e` not all zero; for an FSAL tableau `c_s = 1`, `b_s = 0` and
    /// the last row of `a` equal to `b`; for a polynomial interpolant
    /// `Σ_j P_ij = b_i` (it ends on `y_new`); for an extended one also at
    /// most [`MAX_STAGES`] stages with the extra ones, `m` nodes and rows
    /// (`"interpolant.c"`, `"interpolant.a"`; row `j` with `s + j` entries),
    /// `s + m` rows of `P`, `c_j = Σ_l a_jl` and `Σ_j P_ij = 0` for an extra
    /// stage; `order >= 1` and
    /// `1 <= error_order <= order`. Coefficient conditions hold to
    /// [`TABLEAU_TOL`] (absolute).
    ///
    /// # Errors
    /// The first failed check, as a [`TableauError`] naming the field.
    ///
    /// ```
    /// use ode::tableau::{ButcherTableau, Interpolant, DOPRI5};
    /// use ode::TableauError;
    /// assert_eq!(DOPRI5.validate(), Ok(()));
    /// let bad = ButcherTableau { b: &[0.5, 0.4], ..HEUN };
    /// assert!(matches!(bad.validate(), Err(TableauError::Condition { field: "b", .. })));
    /// # const HEUN: ButcherTableau = ButcherTableau {
    /// #     name: "Heun", source: "Heun 1900", c: &[0.0, 1.0], a: &[&[], &[1.0]],
    /// #     b: &[0.5, 0.5], e: None, order: 2, error_order: 2, fsal: false,
    /// #     interpolant: Interpolant::Hermite,
    /// # };
    /// ```
    pub fn validate(&self) -> Result<(), TableauError> {
        let s = self.stages();
        if s == 0 || s > MAX_STAGES {
            return Err(TableauError::Stages {
                stages: s,
                max: MAX_STAGES,
            });
        }
        let (p, extra) = match self.interpolant {
            Interpolant::Polynomial(p) => (p, None),
            Interpolant::Hermite => (&[][..], None),
            Interpolant::Extended(x) => (x.p, Some(x)),
        };
        if let Some(x) = extra {
            if s + x.c.len() > MAX_STAGES {
                return Err(TableauError::Stages {
                    stages: s + x.c.len(),
                    max: MAX_STAGES,
                });
            }
        }
        self.check_lengths(p, extra)?;
        self.check_finite(p, extra)?;
        self.check_sums(p, extra)?;
        self.check_fsal()?;
        self.check_orders()
    }

    fn check_lengths(&self, p: &[&[f64]], extra: Option<&ExtraStages>) -> Check {
        let s = self.stages();
        length("a", None, s, self.a.len())?;
        for (i, row) in self.a.iter().enumerate() {
            length("a", Some(i), i, row.len())?;
        }
        length("b", None, s, self.b.len())?;
        if let Some(e) = self.e {
            length("e", None, s, e.len())?;
        }
        match (self.interpolant, extra) {
            (Interpolant::Polynomial(_), _) => length("interpolant", None, s, p.len())?,
            (_, Some(x)) => {
                let m = x.c.len();
                length("interpolant.a", None, m, x.a.len())?;
                for (j, row) in x.a.iter().enumerate() {
                    length("interpolant.a", Some(j), s + j, row.len())?;
                }
                length("interpolant", None, s + m, p.len())?;
            }
            _ => {}
        }
        Ok(())
    }

    fn check_finite(&self, p: &[&[f64]], extra: Option<&ExtraStages>) -> Check {
        finite("c", None, self.c)?;
        for (i, row) in self.a.iter().enumerate() {
            finite("a", Some(i), row)?;
        }
        finite("b", None, self.b)?;
        finite("e", None, self.e.unwrap_or(&[]))?;
        for (i, row) in p.iter().enumerate() {
            finite("interpolant", Some(i), row)?;
        }
        if let Some(x) = extra {
            finite("interpolant.c", None, x.c)?;
            for (j, row) in x.a.iter().enumerate() {
                finite("interpolant.a", Some(j), row)?;
            }
        }
        Ok(())
    }

    fn check_sums(&self, p: &[&[f64]], extra: Option<&ExtraStages>) -> Check {
        let sum = |v: &[f64]| v.iter().sum::<f64>();
        for (i, (row, &ci)) in self.a.iter().zip(self.c).enumerate() {
            close(("c", None, Some(i)), ci, sum(row), "c_i = Σ_j a_ij")?;
        }
        close(("b", None, None), sum(self.b), 1.0, "Σ_i b_i = 1")?;
        if let Some(e) = self.e {
            close(("e", None, None), sum(e), 0.0, "Σ_i e_i = 0, e = b - b̂")?;
            if e.iter().all(|&x| x == 0.0) {
                return Err(TableauError::NoErrorEstimate {
                    reason: "all error weights are 0",
                });
            }
        }
        for (i, (row, &bi)) in p.iter().zip(self.b).enumerate() {
            let cond = "u(t_new) = y_new: Σ_j P_ij = b_i";
            close(("interpolant", Some(i), None), sum(row), bi, cond)?;
        }
        if let Some(x) = extra {
            for (j, (row, &cj)) in x.a.iter().zip(x.c).enumerate() {
                close(
                    ("interpolant.c", None, Some(j)),
                    cj,
                    sum(row),
                    "c_j = Σ_l a_jl",
                )?;
            }
            for (i, row) in p.iter().enumerate().skip(self.stages()) {
                let cond = "u(t_new) = y_new: Σ_j P_ij = 0 for an extra stage";
                close(("interpolant", Some(i), None), sum(row), 0.0, cond)?;
            }
        }
        Ok(())
    }

    fn check_fsal(&self) -> Check {
        if !self.fsal {
            return Ok(());
        }
        let last = self.stages() - 1;
        close(("c", None, Some(last)), self.c[last], 1.0, "FSAL: c_s = 1")?;
        close(("b", None, Some(last)), self.b[last], 0.0, "FSAL: b_s = 0")?;
        for (j, (&a, &b)) in self.a[last].iter().zip(self.b).enumerate() {
            close(("a", Some(last), Some(j)), a, b, "FSAL: last row of a = b")?;
        }
        Ok(())
    }

    fn check_orders(&self) -> Check {
        if self.order == 0 {
            return Err(TableauError::Order {
                field: "order",
                value: 0,
                reason: "must be >= 1",
            });
        }
        if self.error_order == 0 || self.error_order > self.order {
            return Err(TableauError::Order {
                field: "error_order",
                value: self.error_order,
                reason: "must be in 1..=order",
            });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::{BS32, CASH_KARP, DOP853, DOPRI5, RK4, TSIT5, VERN6};
    use super::*;

    #[test]
    fn the_crate_tableaux_are_valid() {
        for t in [&RK4, &DOPRI5, &TSIT5, &VERN6, &BS32, &CASH_KARP, &DOP853] {
            assert_eq!(t.validate(), Ok(()), "{}", t.name);
        }
    }

    /// One defect at a time in a valid tableau: each gives its typed error.
    #[test]
    fn each_defect_names_its_field() {
        let cases: [(ButcherTableau, TableauError); 8] = [
            (
                ButcherTableau { c: &[], ..RK4 },
                TableauError::Stages {
                    stages: 0,
                    max: MAX_STAGES,
                },
            ),
            (
                ButcherTableau {
                    a: &[&[], &[0.5], &[0.0, 0.5], &[0.0, 1.0]],
                    ..RK4
                },
                TableauError::Length {
                    field: "a",
                    row: Some(3),
                    expected: 3,
                    found: 2,
                },
            ),
            (
                ButcherTableau {
                    b: &[1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, f64::INFINITY],
                    ..RK4
                },
                TableauError::NonFinite {
                    field: "b",
                    row: None,
                    index: Some(3),
                    value: f64::INFINITY,
                },
            ),
            (
                ButcherTableau {
                    c: &[0.0, 0.5, 0.6, 1.0],
                    ..RK4
                },
                TableauError::Condition {
                    field: "c",
                    row: None,
                    index: Some(2),
                    found: 0.6,
                    expected: 0.5,
                    condition: "c_i = Σ_j a_ij",
                },
            ),
            (
                ButcherTableau {
                    e: Some(&[0.0; 7]),
                    ..DOPRI5
                },
                TableauError::NoErrorEstimate {
                    reason: "all error weights are 0",
                },
            ),
            (
                ButcherTableau {
                    b: &[0.25, 0.25, 0.25, 0.25],
                    fsal: true,
                    ..RK4
                },
                TableauError::Condition {
                    field: "b",
                    row: None,
                    index: Some(3),
                    found: 0.25,
                    expected: 0.0,
                    condition: "FSAL: b_s = 0",
                },
            ),
            (
                ButcherTableau {
                    interpolant: Interpolant::Polynomial(&[&[1.0]]),
                    ..RK4
                },
                TableauError::Length {
                    field: "interpolant",
                    row: None,
                    expected: 4,
                    found: 1,
                },
            ),
            (
                ButcherTableau {
                    error_order: 5,
                    ..RK4
                },
                TableauError::Order {
                    field: "error_order",
                    value: 5,
                    reason: "must be in 1..=order",
                },
            ),
        ];
        for (t, want) in cases {
            assert_eq!(t.validate(), Err(want));
        }
    }
}
