//! A fault of one record as plain data: what a spec file, the Python API and the
//! metadata table say about a defect, and how it is added to a [`Scenario`]. Its race and
//! shape are names of the file formats; [`Fault::add_to`] turns them into the model's
//! [`bearing_model::Race`] and [`bearing_model::DefectProfile`] (a user's own profile is used through
//! [`Scenario::with_defect`] directly: a spec file can only name the built-in ones).

use std::sync::Arc;

use bearing_model::{DefectProfile, EdgeRadius, HalfSine, Rectangular};
use ode::Integrator;
use serde::{Deserialize, Serialize};

use bearing_kinematics::ParameterError;
use bearing_simulation::{Error, Scenario};

/// The paper's Table I spall (the defaults of a [`Fault`] and of `simulate`'s flags):
/// length 4 mm, depth 0.4 mm, edge radius 0.5 mm.
const PAPER_LENGTH_M: f64 = 4e-3;
const PAPER_DEPTH_M: f64 = 0.4e-3;
const PAPER_EDGE_RADIUS_M: f64 = 0.5e-3;

/// The race a defect sits on, as the file formats name it (`outer`, `inner`, `ball`); the
/// ball's index is a separate field of a [`Fault`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Race {
    /// A defect fixed on the outer race.
    Outer,
    /// A defect on the inner race, turning with the shaft.
    Inner,
    /// A defect on the surface of one rolling element.
    Ball,
}

impl Race {
    /// The label written to the metadata table (`outer`, `inner`, `ball`).
    pub fn name(self) -> &'static str {
        match self {
            Race::Outer => "outer",
            Race::Inner => "inner",
            Race::Ball => "ball",
        }
    }

    /// The model's race; `ball` is the ball's index (used for [`Race::Ball`] only).
    pub fn model(self, ball: usize) -> bearing_model::Race {
        match self {
            Race::Outer => bearing_model::Race::Outer,
            Race::Inner => bearing_model::Race::Inner,
            Race::Ball => bearing_model::Race::Ball { ball },
        }
    }
}

/// The depth profile of a defect (see `bearing_model::defect`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Shape {
    /// The paper's spall with rounded edges (length, depth, edge radius).
    #[default]
    EdgeRadius,
    /// A flat-bottomed pit (length, depth).
    Rectangular,
    /// A half-sine depth profile (length, maximum depth).
    HalfSine,
}

impl Shape {
    /// The label written to the metadata table (`edge_radius`, `rectangular`, `half_sine`).
    pub fn name(self) -> &'static str {
        match self {
            Shape::EdgeRadius => "edge_radius",
            Shape::Rectangular => "rectangular",
            Shape::HalfSine => "half_sine",
        }
    }
}

fn paper_length() -> f64 {
    PAPER_LENGTH_M
}
fn paper_depth() -> f64 {
    PAPER_DEPTH_M
}
fn paper_edge_radius() -> f64 {
    PAPER_EDGE_RADIUS_M
}

/// One defect: race (and the ball's index for a ball defect, default 0), angular position,
/// shape and size (SI units). Missing size fields default to the paper's Table I spall,
/// the shape to `edge_radius`. The position `defect_deg` means, per race (0° = +x, 90° =
/// top, 270° = bottom, the load zone): the fixed centre on the outer race; the centre at
/// `t = 0` on the inner race, which turns with the shaft; on a ball, the direction the
/// defect faces at `t = 0` relative to the ball's radial direction (0° faces the outer
/// race, 180° the inner race), see [`bearing_model::Defect::new`].
///
/// As JSON (the Python API's `faults=[...]` entries):
/// `{"race": "outer", "defect_deg": 270, "shape": "rectangular", "defect_length_m": 1.778e-4,
/// "defect_depth_m": 2.794e-4}`, `{"race": "ball", "ball": 3, "defect_deg": 0}`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fault {
    race: Race,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    ball: Option<usize>,
    defect_deg: f64,
    #[serde(default)]
    shape: Shape,
    #[serde(default = "paper_length")]
    defect_length_m: f64,
    #[serde(default = "paper_depth")]
    defect_depth_m: f64,
    #[serde(default = "paper_edge_radius")]
    edge_radius_m: f64,
}

impl Fault {
    /// The paper's Table I spall on the outer race at `defect_deg` (0° = +x, 90° = top,
    /// 270° = bottom, the load zone).
    pub fn outer(defect_deg: f64) -> Self {
        Self::paper(Race::Outer, defect_deg)
    }

    /// The paper's Table I spall (sizes as [`Fault::outer`]) on `race` at `defect_deg`
    /// (on ball 0 for [`Race::Ball`]).
    pub fn paper(race: Race, defect_deg: f64) -> Self {
        Self {
            race,
            ball: None,
            defect_deg,
            shape: Shape::EdgeRadius,
            defect_length_m: PAPER_LENGTH_M,
            defect_depth_m: PAPER_DEPTH_M,
            edge_radius_m: PAPER_EDGE_RADIUS_M,
        }
    }

    /// A fault from its resolved values (the dataset engine's records); validated by
    /// [`Fault::add_to`].
    pub(crate) fn new(
        race: Race,
        defect_deg: f64,
        shape: Shape,
        defect_length_m: f64,
        defect_depth_m: f64,
        edge_radius_m: f64,
    ) -> Self {
        Self {
            race,
            ball: None,
            defect_deg,
            shape,
            defect_length_m,
            defect_depth_m,
            edge_radius_m,
        }
    }

    /// The race.
    pub fn race(&self) -> Race {
        self.race
    }

    /// The ball's index for a ball defect (0 unless set); `None` for the races.
    pub fn ball(&self) -> Option<usize> {
        (self.race == Race::Ball).then_some(self.ball.unwrap_or(0))
    }

    /// Angular position, degrees.
    pub fn defect_deg(&self) -> f64 {
        self.defect_deg
    }

    /// Depth profile.
    pub fn shape(&self) -> Shape {
        self.shape
    }

    /// Length along the race, m.
    pub fn defect_length_m(&self) -> f64 {
        self.defect_length_m
    }

    /// Depth, m.
    pub fn defect_depth_m(&self) -> f64 {
        self.defect_depth_m
    }

    /// Edge radius, m, for [`Shape::EdgeRadius`]; `None` for the other shapes.
    pub fn edge_radius_m(&self) -> Option<f64> {
        (self.shape == Shape::EdgeRadius).then_some(self.edge_radius_m)
    }

    /// `scenario` with this defect added.
    ///
    /// # Errors
    /// [`Error::Model`] for an invalid size (non-positive length or depth, ...),
    /// [`Error::Parameter`] for a non-finite position, [`Error::Parameter`]
    /// (`ball`) for a ball index given with a race defect (a ball index beyond the
    /// bearing's balls is reported when the model is built).
    pub fn add_to<I: Integrator>(&self, scenario: Scenario<I>) -> Result<Scenario<I>, Error> {
        let race = self.model_race()?;
        let deg = self.defect_deg;
        let (length, depth) = (self.defect_length_m, self.defect_depth_m);
        match self.shape {
            Shape::EdgeRadius => scenario.with_defect(
                race,
                deg,
                EdgeRadius::new(length, depth, self.edge_radius_m)?,
            ),
            Shape::Rectangular => scenario.with_defect(race, deg, Rectangular::new(length, depth)?),
            Shape::HalfSine => scenario.with_defect(race, deg, HalfSine::new(length, depth)?),
        }
    }

    /// `scenario` with this defect's race and position but the depth profile `profile`
    /// (this fault's shape and size fields unused): e.g. the `cwru_rig` preset's EDM pit.
    ///
    /// # Errors
    /// As [`Fault::add_to`] for the race and position.
    pub fn add_with_profile<I: Integrator>(
        &self,
        scenario: Scenario<I>,
        profile: Arc<dyn DefectProfile>,
    ) -> Result<Scenario<I>, Error> {
        scenario.with_shared_defect(self.model_race()?, self.defect_deg, profile)
    }

    /// The model's race; a ball index given with a race defect is an error.
    fn model_race(&self) -> Result<bearing_model::Race, Error> {
        if let Some(b) = self.ball.filter(|_| self.race != Race::Ball) {
            return Err(ParameterError::new(
                "ball",
                b as f64,
                "a ball index belongs to a ball defect, not to a race defect",
            )
            .into());
        }
        Ok(self.race.model(self.ball.unwrap_or(0)))
    }
}
