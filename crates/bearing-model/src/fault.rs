//! A fault as plain data: the one description of a defect that the command line, the
//! Python API, the dataset spec and the rig presets share.
//!
//! A [`Fault`] is a [`Race`] (outer, inner, or one ball by its index), an angular position
//! in degrees and a built-in depth [`Profile`] with its sizes in metres. It is plain data:
//! [`Fault::defect`] turns it into the model's [`Defect`] (the position converted to
//! radians), whose conventions it keeps: 0° = +x, 90° = top, 270° = bottom (the load
//! zone); on the outer race the fixed centre, on the inner race the centre at `t = 0`
//! (it turns with the shaft), on a ball the direction the defect faces at `t = 0`
//! relative to the ball's radial direction (0° faces the outer race, 180° the inner race).
//! A profile of one's own (any [`DefectProfile`]) goes to [`Defect::new`] directly.
//!
//! With the `serde` feature a fault reads and writes as the flat record that the file
//! formats use, the missing sizes being the paper's Table I spall
//! ([`crate::presets::paper_spall`]) and the missing shape `edge_radius`:
//!
//! ```json
//! {"race": "outer", "defect_deg": 270, "shape": "rectangular",
//!  "defect_length_m": 1.778e-4, "defect_depth_m": 2.794e-4}
//! {"race": "ball", "ball": 3, "defect_deg": 0}
//! ```

use std::sync::Arc;

use crate::defect::{Defect, DefectProfile, EdgeRadius, HalfSine, Race, Rectangular};
use crate::error::ModelError;
use bearing_kinematics::check;

/// The name of a built-in depth profile, as the file formats and the `--shape` flag
/// spell it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "snake_case")
)]
pub enum Shape {
    /// The paper's spall with rounded edges (length, depth, edge radius): [`EdgeRadius`].
    #[default]
    EdgeRadius,
    /// A flat-bottomed pit (length, depth): [`Rectangular`].
    Rectangular,
    /// A half-sine depth profile (length, maximum depth): [`HalfSine`].
    HalfSine,
}

impl Shape {
    /// Every shape, in the order of [`Shape::NAMES`].
    pub const ALL: [Shape; 3] = [Shape::EdgeRadius, Shape::Rectangular, Shape::HalfSine];
    /// The shapes' names (`edge_radius`, `rectangular`, `half_sine`).
    pub const NAMES: [&'static str; 3] = ["edge_radius", "rectangular", "half_sine"];

    /// The name written to the metadata table and read from the flags.
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }

    /// The shape of name `name` (one of [`Shape::NAMES`]).
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }
}

/// A built-in depth profile with its sizes (see [`crate::defect`] for each shape's
/// equations).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Profile {
    /// The paper's rounded-edge spall.
    EdgeRadius(EdgeRadius),
    /// A flat-bottomed pit.
    Rectangular(Rectangular),
    /// A half-sine depth profile.
    HalfSine(HalfSine),
}

impl Profile {
    /// The profile `shape` of length `length_m` and depth `depth_m` (m); `edge_radius_m`
    /// (m) is the edge radius of [`Shape::EdgeRadius`] and unused by the other shapes.
    ///
    /// # Errors
    /// [`ModelError::Parameter`] (`defect_length_m`, `defect_depth_m`,
    /// `defect_edge_radius_m`) as the shape's constructor.
    pub fn new(
        shape: Shape,
        length_m: f64,
        depth_m: f64,
        edge_radius_m: f64,
    ) -> Result<Self, ModelError> {
        Ok(match shape {
            Shape::EdgeRadius => {
                Self::EdgeRadius(EdgeRadius::new(length_m, depth_m, edge_radius_m)?)
            }
            Shape::Rectangular => Self::Rectangular(Rectangular::new(length_m, depth_m)?),
            Shape::HalfSine => Self::HalfSine(HalfSine::new(length_m, depth_m)?),
        })
    }

    /// The shape's name.
    pub fn shape(&self) -> Shape {
        match self {
            Self::EdgeRadius(_) => Shape::EdgeRadius,
            Self::Rectangular(_) => Shape::Rectangular,
            Self::HalfSine(_) => Shape::HalfSine,
        }
    }

    /// Length along the surface, m.
    pub fn length_m(&self) -> f64 {
        2.0 * self.as_dyn().half_length_m()
    }

    /// Depth, m.
    pub fn depth_m(&self) -> f64 {
        match self {
            Self::EdgeRadius(p) => p.depth_m(),
            Self::Rectangular(p) => p.depth_m(),
            Self::HalfSine(p) => p.depth_m(),
        }
    }

    /// Edge radius, m, of [`Shape::EdgeRadius`]; `None` for the other shapes.
    pub fn edge_radius_m(&self) -> Option<f64> {
        match self {
            Self::EdgeRadius(p) => Some(p.edge_radius_m()),
            _ => None,
        }
    }

    /// The profile as the model takes it.
    pub fn shared(&self) -> Arc<dyn DefectProfile> {
        match *self {
            Self::EdgeRadius(p) => Arc::new(p),
            Self::Rectangular(p) => Arc::new(p),
            Self::HalfSine(p) => Arc::new(p),
        }
    }

    fn as_dyn(&self) -> &dyn DefectProfile {
        match self {
            Self::EdgeRadius(p) => p,
            Self::Rectangular(p) => p,
            Self::HalfSine(p) => p,
        }
    }
}

impl From<EdgeRadius> for Profile {
    fn from(p: EdgeRadius) -> Self {
        Self::EdgeRadius(p)
    }
}
impl From<Rectangular> for Profile {
    fn from(p: Rectangular) -> Self {
        Self::Rectangular(p)
    }
}
impl From<HalfSine> for Profile {
    fn from(p: HalfSine) -> Self {
        Self::HalfSine(p)
    }
}

/// One defect as plain data: race, angular position (degrees) and profile (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "record::FaultRecord", into = "record::FaultRecord")
)]
pub struct Fault {
    race: Race,
    position_deg: f64,
    profile: Profile,
}

impl Fault {
    /// The defect `profile` on `race` at `position_deg` (degrees, module docs).
    ///
    /// # Errors
    /// [`ModelError::Parameter`] (`defect_deg`) for a position that is not finite.
    pub fn new(
        race: Race,
        position_deg: f64,
        profile: impl Into<Profile>,
    ) -> Result<Self, ModelError> {
        Ok(Self {
            race,
            position_deg: check::finite("defect_deg", position_deg)?,
            profile: profile.into(),
        })
    }

    /// The paper's Table I spall ([`crate::presets::paper_spall`]) on `race` at
    /// `position_deg`.
    ///
    /// # Errors
    /// As [`Fault::new`].
    pub fn paper(race: Race, position_deg: f64) -> Result<Self, ModelError> {
        Self::new(race, position_deg, crate::presets::paper_spall()?)
    }

    /// The race (and the ball's index for a ball defect).
    pub fn race(&self) -> Race {
        self.race
    }

    /// Angular position, degrees.
    pub fn position_deg(&self) -> f64 {
        self.position_deg
    }

    /// The depth profile.
    pub fn profile(&self) -> &Profile {
        &self.profile
    }

    /// This fault with the depth profile replaced (race and position kept).
    pub fn with_profile(self, profile: impl Into<Profile>) -> Self {
        Self {
            profile: profile.into(),
            ..self
        }
    }

    /// The model's defect: this race, the position in radians, the profile.
    ///
    /// # Errors
    /// None in practice (the position is finite).
    pub fn defect(&self) -> Result<Defect, ModelError> {
        Defect::new(
            self.race,
            self.position_deg.to_radians(),
            self.profile.shared(),
        )
    }
}

#[cfg(feature = "serde")]
mod record {
    //! The flat record of the file formats (module docs of [`super`]).
    use super::{Fault, Profile, Race, Shape};
    use crate::presets::{PAPER_SPALL_DEPTH_M, PAPER_SPALL_EDGE_RADIUS_M, PAPER_SPALL_LENGTH_M};
    use crate::ModelError;
    use bearing_kinematics::ParameterError;

    fn paper_length() -> f64 {
        PAPER_SPALL_LENGTH_M
    }
    fn paper_depth() -> f64 {
        PAPER_SPALL_DEPTH_M
    }

    #[derive(serde::Serialize, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    pub(super) struct FaultRecord {
        race: RaceName,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        ball: Option<usize>,
        defect_deg: f64,
        #[serde(default)]
        shape: Shape,
        #[serde(default = "paper_length")]
        defect_length_m: f64,
        #[serde(default = "paper_depth")]
        defect_depth_m: f64,
        /// The edge radius of `edge_radius` (default the paper's); absent for the other
        /// shapes.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        edge_radius_m: Option<f64>,
    }

    /// [`Race`]'s labels as the record spells them (the ball's index is its own field).
    #[derive(serde::Serialize, serde::Deserialize)]
    #[serde(rename_all = "snake_case")]
    enum RaceName {
        Outer,
        Inner,
        Ball,
    }

    impl TryFrom<FaultRecord> for Fault {
        type Error = ModelError;
        fn try_from(r: FaultRecord) -> Result<Self, ModelError> {
            let race = match (r.race, r.ball) {
                (RaceName::Outer, None) => Race::Outer,
                (RaceName::Inner, None) => Race::Inner,
                (RaceName::Ball, ball) => Race::Ball {
                    ball: ball.unwrap_or(0),
                },
                (_, Some(b)) => {
                    return Err(ParameterError::new(
                        "ball",
                        b as f64,
                        "a ball index belongs to a ball defect, not to a race defect",
                    )
                    .into())
                }
            };
            let edge = r.edge_radius_m.unwrap_or(PAPER_SPALL_EDGE_RADIUS_M);
            let profile = Profile::new(r.shape, r.defect_length_m, r.defect_depth_m, edge)?;
            Fault::new(race, r.defect_deg, profile)
        }
    }

    impl From<Fault> for FaultRecord {
        fn from(f: Fault) -> Self {
            let (race, ball) = match f.race {
                Race::Outer => (RaceName::Outer, None),
                Race::Inner => (RaceName::Inner, None),
                Race::Ball { ball } => (RaceName::Ball, Some(ball)),
            };
            Self {
                race,
                ball,
                defect_deg: f.position_deg,
                shape: f.profile.shape(),
                defect_length_m: f.profile.length_m(),
                defect_depth_m: f.profile.depth_m(),
                edge_radius_m: f.profile.edge_radius_m(),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shapes_are_named_both_ways() {
        for s in Shape::ALL {
            assert_eq!(Shape::from_name(s.name()), Some(s));
        }
        assert_eq!(Shape::from_name("square"), None);
    }

    #[test]
    fn a_profile_keeps_its_sizes_and_a_fault_its_position() {
        let p = Profile::new(Shape::Rectangular, 1.778e-4, 2.794e-4, 9.0).unwrap();
        assert_eq!(
            (p.length_m(), p.depth_m(), p.edge_radius_m()),
            (1.778e-4, 2.794e-4, None)
        );
        let f = Fault::new(Race::Inner, 270.0, p).unwrap();
        let d = f.defect().unwrap();
        assert_eq!(d.race(), Race::Inner);
        assert_eq!(d.position_rad(), 270f64.to_radians());
        assert_eq!(d.profile().half_length_m(), 1.778e-4 / 2.0);
        let e = Fault::new(Race::Outer, f64::NAN, p).unwrap_err();
        assert!(
            matches!(e, ModelError::Parameter(ref p) if p.name == "defect_deg"),
            "{e}"
        );
        let e = Profile::new(Shape::HalfSine, 1e-3, -1.0, 0.0).unwrap_err();
        assert!(
            matches!(e, ModelError::Parameter(ref p) if p.name == "defect_depth_m"),
            "{e}"
        );
    }
}

#[cfg(all(test, feature = "serde"))]
mod record_tests {
    use super::*;

    #[test]
    fn the_record_reads_with_the_papers_defaults_and_writes_back() {
        let f: Fault =
            serde_json::from_str(r#"{"race": "ball", "ball": 3, "defect_deg": 0}"#).unwrap();
        assert_eq!(f, Fault::paper(Race::Ball { ball: 3 }, 0.0).unwrap());
        let g: Fault = serde_json::from_str(&serde_json::to_string(&f).unwrap()).unwrap();
        assert_eq!(g, f);
        let r: Fault = serde_json::from_str(
            r#"{"race": "outer", "defect_deg": 270, "shape": "rectangular",
                "defect_length_m": 1.778e-4, "defect_depth_m": 2.794e-4}"#,
        )
        .unwrap();
        assert_eq!(r.profile().shape(), Shape::Rectangular);
        assert_eq!(r.profile().length_m(), 1.778e-4);
    }

    #[test]
    fn a_bad_record_names_the_field() {
        let err = |s: &str| serde_json::from_str::<Fault>(s).unwrap_err().to_string();
        assert!(err(r#"{"race": "inner", "ball": 2, "defect_deg": 0}"#).contains("`ball` = 2"));
        assert!(
            err(r#"{"race": "outer", "defect_deg": 0, "defect_depth_m": -1}"#)
                .contains("`defect_depth_m` = -1")
        );
        assert!(err(r#"{"race": "cage", "defect_deg": 0}"#).contains("unknown variant `cage`"));
        assert!(err(r#"{"race": "outer", "defect_deg": 0, "size": 1}"#).contains("unknown field"));
    }
}
