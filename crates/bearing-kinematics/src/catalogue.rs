//! Bearings by designation.
//!
//! | designation (aliases) | rolling elements | z | D | d_m | α | source |
//! |---|---|---|---|---|---|---|
//! | `6205-2RS JEM` (`6205`, `SKF 6205-2RS JEM`, `cwru_6205`) | balls | 9 | 7.940 mm (0.3126 in) | 39.04 mm (1.537 in) | 0 (not stated) | CWRU Bearing Data Center, drive end |
//! | `6203-2RS JEM` (`6203`, `SKF 6203-2RS JEM`, `cwru_6203`) | balls | 8 | 6.746 mm (0.2656 in) | 28.50 mm (1.122 in) | 0 (not stated) | CWRU Bearing Data Center, fan end |
//! | `NSK 6205 DDU` (`6205 DDU`, `kaist_6205`) | balls | 9 | 7.90 mm | 38.5 mm | 0° | Jung et al. 2023 (KAIST), test bed |
//! | `FAG 6203` (`paderborn_6203`, `kat_6203`) | balls | 8 | 6.75 mm | 28.55 mm | 0° | Lessmeier et al. 2016 (Paderborn KAt), Table 1 |
//! | `6204` (`uos_6204`) | balls | 8 | 7.94 mm | 34.57 mm | 0° | Lee, Kim & Kim 2024 (UOS), Table 2 |
//! | `LDK UER204` (`UER204`, `xjtu_uer204`) | balls | 8 | 7.92 mm | 34.55 mm | 0° | Wang et al. 2020 (XJTU-SY) |
//! | `N204` (`uos_n204`) | cylindrical rollers | 11 | 7.50 mm | 34.0 mm | 0° | Lee, Kim & Kim 2024 (UOS), Table 2 |
//! | `NJ204` (`uos_nj204`) | cylindrical rollers | 11 | 7.50 mm | 34.0 mm | 0° | Lee, Kim & Kim 2024 (UOS), Table 2 |
//!
//! Sources (each entry's [`Entry::source`] says the same):
//!
//! * CWRU: Case Western Reserve University Bearing Data Center, "Bearing information"
//!   (<https://engineering.case.edu/bearingdatacenter/bearing-information>): SKF
//!   6205-2RS JEM (drive end) and 6203-2RS JEM (fan end), ball and pitch diameters in
//!   inches, and the fault frequencies as multiples of the shaft speed (tested).
//! * KAIST: W. Jung, S.-H. Kim, S.-H. Yun, J. Bae, Y.-H. Park, "Vibration, acoustic,
//!   temperature, and motor current dataset of rotating machine under varying operating
//!   conditions for fault diagnosis", *Data in Brief* 48 (2023) 109049,
//!   doi:10.1016/j.dib.2023.109049, test-bed section: NSK 6205 DDU, 9 balls of 7.90 mm
//!   on 38.5 mm, 0°, and the fault frequencies at 3,010 rpm (tested).
//! * Paderborn: C. Lessmeier, J. K. Kimotho, D. Zimmer, W. Sextro, "Condition monitoring
//!   of bearing damage in electromechanical drive systems by using motor current signals
//!   of electric motors: a benchmark data set for data-driven classification", PHM
//!   Society European Conference 2016, Table 1
//!   (<https://mb.uni-paderborn.de/fileadmin/kat/PDF/Veroeffentlichungen/20160703_PHME16_CM_bearing.pdf>):
//!   type 6203, 8 balls of 6.75 mm, pitch circle 28.55 mm, nominal pressure angle 0. The
//!   KAt bearing fact sheets give 28.55 mm for the FAG bearings of the set and 29.05 mm
//!   for the IBU and MTK ones, so the entry is the FAG design only.
//! * UOS: S. Lee, T. Kim, T. Kim, "Multi-domain vibration dataset with various bearing
//!   types under compound machine fault scenarios", *Data in Brief* 57 (2024) 110940,
//!   doi:10.1016/j.dib.2024.110940, Table 2: deep-groove ball bearing 6204 (8 balls of
//!   7.94 mm on 34.57 mm, 0°) and cylindrical roller bearings N204 and NJ204 (11 rollers
//!   of 7.50 mm on 34.0 mm, 0°); the maker is not named.
//! * XJTU-SY: B. Wang, Y. Lei, N. Li, N. Li, "A hybrid prognostics approach for
//!   estimating remaining useful life of rolling element bearings", *IEEE Trans.
//!   Reliability* 69(1) (2020), doi:10.1109/TR.2018.2882682, and the dataset page
//!   (<https://biaowang.tech/xjtu-sy-bearing-datasets/>): LDK UER204, 8 balls of 7.92 mm,
//!   pitch (mean) diameter 34.55 mm, 0°.
//!
//! The KAIST, Paderborn, UOS and XJTU-SY figures were read from the cited tables as
//! quoted, with their citation, in others' public code (independent quotations agree
//! for Paderborn, UOS and XJTU-SY; KAIST's geometry reproduces KAIST's own printed
//! frequencies, tested); no figure here is estimated or derived from boundary
//! dimensions.
//!
//! **A designation names one design.** Makers build the same boundary dimensions with
//! different ball sets (the CWRU SKF 6203 and the Paderborn FAG 6203 differ in pitch
//! diameter; the SKF and NSK 6205 in both diameters), so an entry is the design its
//! source describes, and a bare number names the entry that has it as an alias: the
//! CWRU SKF designs for `6205` and `6203`, the UOS design for `6204`. For any other
//! bearing give the geometry itself
//! ([`Geometry::new`], or the CLIs' `--balls`, `--ball-diameter`, `--pitch-diameter`
//! and `--contact-angle`).
//!
//! **Rolling elements.** [`Geometry`] describes a ball bearing; a cylindrical roller
//! entry ([`RollingElement::CylindricalRoller`]) carries the roller diameter in its
//! `ball_diameter_m`. Its fault frequencies are exact (the kinematics of a cylindrical
//! roller bearing with α = 0 are the same formulas with the roller diameter), but the
//! dynamic model's contacts are a ball's (Hertz point contacts in grooves): a
//! simulation with a roller entry's geometry is not a roller bearing's.
//!
//! The sealed `-2RS JEM` variants share the internal geometry of the open SKF bearings,
//! so `6205` and `6203` name the CWRU entries. The CWRU diameters are CWRU's inch
//! figures converted and rounded to the precision they are printed with (1.537 in =
//! 39.0398 mm ± 0.013 mm); the mm values are the ones the model's presets have always
//! used, stored in metres as written (`7.94e-3`, not `7.94 × 1e-3`, which differs in the
//! last bit) so that a catalogue geometry is bit-identical to the presets' earlier
//! literals; the other entries are stored the same way. Contact angle 0 (CWRU does not
//! state one; the other sources give 0°); groove factors 0.52 (the [`Geometry`]
//! default; no source gives the groove radii).
//!
//! **Diametral clearance.** Not manufacturer data: every entry uses the catalogue's
//! 10 µm, which lies within ISO 5753 group N (normal) radial internal clearance of
//! deep-groove ball bearings for each ball entry's bore (3–18 µm for 17 mm, 5–20 µm for
//! 20 and 25 mm). For the roller entries it is the same value kept for uniformity, not
//! a cylindrical roller bearing's group N; pass the actual value with
//! [`Geometry::with_diametral_clearance_m`] where it matters.
//!
//! ```
//! use bearing_kinematics::catalogue::{self, RollingElement};
//! let g = catalogue::lookup("6203-2RS JEM").unwrap();
//! assert_eq!(g.n_balls(), 8);
//! let e = catalogue::entry("NJ204").unwrap();
//! assert_eq!((e.n_balls, e.rolling_element), (11, RollingElement::CylindricalRoller));
//! assert!(catalogue::lookup("6309").is_err());
//! ```

use crate::geometry::Geometry;

/// The kind of rolling element of an [`Entry`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RollingElement {
    /// Balls (deep-groove ball bearings): the geometry the rest of the workspace models.
    Ball,
    /// Cylindrical rollers: the [`Geometry`] carries the roller diameter as its ball
    /// diameter, which gives the exact fault frequencies (α = 0) but a ball's contacts in
    /// the dynamic model (module docs).
    CylindricalRoller,
}

/// One catalogue entry: designation, aliases and dimensions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Entry {
    /// Full designation.
    pub designation: &'static str,
    /// Other names accepted by [`lookup`].
    pub aliases: &'static [&'static str],
    /// Kind of rolling element.
    pub rolling_element: RollingElement,
    /// Number of rolling elements (balls or rollers), `z`.
    pub n_balls: usize,
    /// Rolling-element (ball or roller) diameter `D`, m.
    pub ball_diameter_m: f64,
    /// Pitch diameter `d_m`, m.
    pub pitch_diameter_m: f64,
    /// Contact angle `α`, degrees.
    pub contact_angle_deg: f64,
    /// Diametral clearance `P_d`, m (the catalogue's convention, not the source's: module
    /// docs).
    pub diametral_clearance_m: f64,
    /// Where the figures come from.
    pub source: &'static str,
}

impl Entry {
    /// The entry's validated geometry.
    pub fn geometry(&self) -> Geometry {
        Geometry::new(self.n_balls, self.ball_diameter_m, self.pitch_diameter_m)
            .and_then(|g| g.with_contact_angle_deg(self.contact_angle_deg))
            .and_then(|g| g.with_diametral_clearance_m(self.diametral_clearance_m))
            .expect("catalogue entries are valid geometries (tested)")
    }

    fn answers_to(&self, name: &str) -> bool {
        let n = normalised(name);
        normalised(self.designation) == n || self.aliases.iter().any(|a| normalised(a) == n)
    }
}

/// A name as [`lookup`] compares it: trimmed, upper case, `_` and spaces as `-`.
fn normalised(name: &str) -> String {
    name.trim().to_ascii_uppercase().replace(['_', ' '], "-")
}

/// The catalogue's diametral clearance, m (module docs).
const P_D: f64 = 10e-6;

/// The UOS N204, and the NJ204's dimensions (the same rollers, the same source).
const N204: Entry = Entry {
    designation: "N204",
    aliases: &["uos_n204"],
    rolling_element: RollingElement::CylindricalRoller,
    n_balls: 11,
    ball_diameter_m: 7.50e-3,
    pitch_diameter_m: 34.0e-3,
    contact_angle_deg: 0.0,
    diametral_clearance_m: P_D,
    source: "Lee, Kim & Kim, Data in Brief 57 (2024) 110940 (UOS), Table 2: \
             11 rollers, 7.50 mm, pitch 34.0 mm, 0 deg",
};

/// Every entry, in this order: 6205-2RS JEM, 6203-2RS JEM, NSK 6205 DDU, FAG 6203, 6204,
/// LDK UER204, N204, NJ204.
pub const ENTRIES: [Entry; 8] = [
    Entry {
        designation: "6205-2RS JEM",
        aliases: &["6205", "SKF 6205-2RS JEM", "cwru_6205"],
        rolling_element: RollingElement::Ball,
        n_balls: 9,
        ball_diameter_m: 7.94e-3,
        pitch_diameter_m: 39.04e-3,
        contact_angle_deg: 0.0,
        diametral_clearance_m: P_D,
        source: "CWRU Bearing Data Center, drive-end bearing specifications",
    },
    Entry {
        designation: "6203-2RS JEM",
        aliases: &["6203", "SKF 6203-2RS JEM", "cwru_6203"],
        rolling_element: RollingElement::Ball,
        n_balls: 8,
        ball_diameter_m: 6.746e-3,
        pitch_diameter_m: 28.50e-3,
        contact_angle_deg: 0.0,
        diametral_clearance_m: P_D,
        source: "CWRU Bearing Data Center, fan-end bearing specifications",
    },
    Entry {
        designation: "NSK 6205 DDU",
        aliases: &["6205 DDU", "kaist_6205"],
        rolling_element: RollingElement::Ball,
        n_balls: 9,
        ball_diameter_m: 7.90e-3,
        pitch_diameter_m: 38.5e-3,
        contact_angle_deg: 0.0,
        diametral_clearance_m: P_D,
        source: "Jung et al., Data in Brief 48 (2023) 109049 (KAIST), test bed: \
                 9 balls, 7.90 mm, pitch 38.5 mm, 0 deg",
    },
    Entry {
        designation: "FAG 6203",
        aliases: &["paderborn_6203", "kat_6203"],
        rolling_element: RollingElement::Ball,
        n_balls: 8,
        ball_diameter_m: 6.75e-3,
        pitch_diameter_m: 28.55e-3,
        contact_angle_deg: 0.0,
        diametral_clearance_m: P_D,
        source: "Lessmeier et al., PHM Society European Conference 2016 (Paderborn KAt), \
                 Table 1: 8 balls, 6.75 mm, pitch circle 28.55 mm, 0 deg; FAG per the KAt \
                 fact sheets",
    },
    Entry {
        designation: "6204",
        aliases: &["uos_6204"],
        rolling_element: RollingElement::Ball,
        n_balls: 8,
        ball_diameter_m: 7.94e-3,
        pitch_diameter_m: 34.57e-3,
        contact_angle_deg: 0.0,
        diametral_clearance_m: P_D,
        source: "Lee, Kim & Kim, Data in Brief 57 (2024) 110940 (UOS), Table 2: \
                 8 balls, 7.94 mm, pitch 34.57 mm, 0 deg",
    },
    Entry {
        designation: "LDK UER204",
        aliases: &["UER204", "xjtu_uer204"],
        rolling_element: RollingElement::Ball,
        n_balls: 8,
        ball_diameter_m: 7.92e-3,
        pitch_diameter_m: 34.55e-3,
        contact_angle_deg: 0.0,
        diametral_clearance_m: P_D,
        source: "Wang et al., IEEE Trans. Reliability 69 (2020) (XJTU-SY), and the \
                 XJTU-SY dataset page: 8 balls, 7.92 mm, pitch 34.55 mm, 0 deg",
    },
    N204,
    // the same rollers on the same pitch as the N204 (the source's one row for both)
    Entry {
        designation: "NJ204",
        aliases: &["uos_nj204"],
        ..N204
    },
];

/// The designations [`lookup`] knows, for messages (every entry's designation, and the
/// bare numbers that are aliases; tested against [`ENTRIES`]).
pub const KNOWN: &str = "6205, 6205-2RS JEM, 6203, 6203-2RS JEM, NSK 6205 DDU, FAG 6203, \
                         6204, LDK UER204, UER204, N204, NJ204";

/// An unknown designation.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown bearing designation `{designation}` (known: {known})")]
pub struct UnknownBearing {
    /// The designation asked for.
    pub designation: String,
    /// The known designations.
    pub known: &'static str,
}

/// The entry of a designation (case, spaces and `_`/`-` are not significant).
///
/// # Errors
/// [`UnknownBearing`] if the catalogue has no such bearing.
pub fn entry(designation: &str) -> Result<&'static Entry, UnknownBearing> {
    ENTRIES
        .iter()
        .find(|e| e.answers_to(designation))
        .ok_or_else(|| UnknownBearing {
            designation: designation.to_string(),
            known: KNOWN,
        })
}

/// The geometry of a designation.
///
/// # Errors
/// [`UnknownBearing`] if the catalogue has no such bearing.
pub fn lookup(designation: &str) -> Result<Geometry, UnknownBearing> {
    entry(designation).map(Entry::geometry)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(got: f64, want: f64, tol: f64) {
        assert!((got - want).abs() <= tol, "{got} vs {want}");
    }

    /// CWRU Bearing Data Center's published multiples of the shaft speed
    /// ("bearing information" page): 6205-2RS JEM and 6203-2RS JEM.
    #[test]
    fn cwru_published_multiples() {
        let m = lookup("6205-2RS JEM").unwrap().fault_multiples();
        close(m.bpfi, 5.4152, 1e-4);
        close(m.bpfo, 3.5848, 1e-4);
        close(m.ftf, 0.39828, 5e-5);
        close(m.bsf, 2.3570, 5e-4); // CWRU's BSF uses rounded diameters
        let m = lookup("6203").unwrap().fault_multiples();
        close(m.bpfi, 4.9469, 1e-3);
        close(m.bpfo, 3.0530, 1e-3);
        close(m.ftf, 0.3817, 1e-3);
        close(m.bsf, 1.9940, 1e-3);
    }

    /// The mm entries agree with CWRU's inch figures to the precision those are printed.
    #[test]
    fn entries_match_the_inch_figures() {
        for (name, d_in, dm_in) in [("6205", 0.3126, 1.537), ("6203", 0.2656, 1.122)] {
            let g = lookup(name).unwrap();
            let i = Geometry::from_inches(g.n_balls(), d_in, dm_in).unwrap();
            close(g.ball_diameter_m(), i.ball_diameter_m(), 0.00005 * 0.0254);
            close(g.pitch_diameter_m(), i.pitch_diameter_m(), 0.0005 * 0.0254);
        }
    }

    /// The 6205 is the one the model's `cwru_6205` preset has always used: D = 7.94e-3 m,
    /// d_m = 39.04e-3 m, P_d = 10 µm, f = 0.52, to the last bit (a conversion from mm,
    /// `7.94 * 1e-3`, would differ in the last bit of D).
    #[test]
    fn cwru_6205_is_the_presets_geometry_bit_for_bit() {
        let g = lookup("6205-2RS JEM").unwrap();
        assert_eq!(g.ball_diameter_m().to_bits(), 7.94e-3f64.to_bits());
        assert_eq!(g.pitch_diameter_m().to_bits(), 39.04e-3f64.to_bits());
        assert_eq!(g.diametral_clearance_m().to_bits(), 10e-6f64.to_bits());
        assert_eq!(
            (g.inner_groove_factor(), g.outer_groove_factor()),
            (0.52, 0.52)
        );
        assert_eq!((g.n_balls(), g.contact_angle_rad()), (9, 0.0));
        assert_ne!((7.94f64 * 1e-3).to_bits(), 7.94e-3f64.to_bits());
    }

    /// KAIST's published frequencies (Jung et al., *Data in Brief* 48 (2023) 109049,
    /// test-bed section) of its NSK 6205 DDU at 3,010 rpm: BPFO 179.43 Hz, BPFI 272.07 Hz,
    /// FTF 19.94 Hz and "BSF" 234.19 Hz, which is twice the ball spin (CWRU's "rolling
    /// element" convention). Printed to 0.01 Hz.
    #[test]
    fn kaist_published_frequencies() {
        let f = lookup("NSK 6205 DDU")
            .unwrap()
            .fault_frequencies_hz(3010.0 / 60.0)
            .unwrap();
        close(f.bpfo, 179.43, 0.005);
        close(f.bpfi, 272.07, 0.005);
        close(f.ftf, 19.94, 0.005);
        close(f.two_bsf, 234.19, 0.005);
        assert_eq!(lookup("kaist_6205").unwrap(), lookup("6205 ddu").unwrap());
    }

    /// Each entry's geometry carries its fields unchanged, and the roller entries are the
    /// cylindrical roller bearings (with α = 0, the case their kinematics are exact for).
    #[test]
    fn geometries_carry_the_fields() {
        for e in &ENTRIES {
            let g = e.geometry();
            assert_eq!(g.n_balls(), e.n_balls, "{}", e.designation);
            assert_eq!(g.ball_diameter_m(), e.ball_diameter_m);
            assert_eq!(g.pitch_diameter_m(), e.pitch_diameter_m);
            assert_eq!(g.contact_angle_rad(), e.contact_angle_deg.to_radians());
            assert_eq!(g.diametral_clearance_m(), e.diametral_clearance_m);
            if e.rolling_element == RollingElement::CylindricalRoller {
                assert_eq!(e.contact_angle_deg, 0.0, "{}", e.designation);
            }
        }
        let rollers: Vec<_> = ENTRIES
            .iter()
            .filter(|e| e.rolling_element == RollingElement::CylindricalRoller)
            .map(|e| e.designation)
            .collect();
        assert_eq!(rollers, ["N204", "NJ204"]);
    }

    /// No name answers for two entries, and `KNOWN` names every entry and nothing that
    /// does not resolve.
    #[test]
    fn names_are_unique_and_known_lists_every_entry() {
        let mut names: Vec<String> = ENTRIES
            .iter()
            .flat_map(|e| std::iter::once(e.designation).chain(e.aliases.iter().copied()))
            .map(normalised)
            .collect();
        let n = names.len();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), n, "a name answers for two entries");
        let known: Vec<&str> = KNOWN.split(", ").collect();
        for e in &ENTRIES {
            assert!(
                known.contains(&e.designation),
                "{} not in KNOWN",
                e.designation
            );
        }
        for k in known {
            assert!(entry(k).is_ok(), "KNOWN lists {k}, which does not resolve");
        }
    }

    /// The module's table has one row per entry, in the order of `ENTRIES`, and the doc
    /// of `ENTRIES` lists every designation in that order.
    #[test]
    fn docs_list_every_entry() {
        let src = include_str!("catalogue.rs");
        let rows: Vec<&str> = src
            .lines()
            .filter(|l| l.starts_with("//! | `"))
            .map(|l| l["//! | `".len()..].split('`').next().unwrap())
            .collect();
        let designations: Vec<&str> = ENTRIES.iter().map(|e| e.designation).collect();
        assert_eq!(rows, designations);
        let doc = src
            .split("/// Every entry, in this order: ")
            .nth(1)
            .and_then(|s| s.split("pub const ENTRIES").next())
            .unwrap()
            .replace("\n///", "");
        let listed: Vec<&str> = doc.trim().trim_end_matches('.').split(", ").collect();
        assert_eq!(listed, designations);
    }

    #[test]
    fn aliases_and_unknowns() {
        assert_eq!(lookup("6205").unwrap(), lookup("skf 6205-2rs jem").unwrap());
        assert_eq!(
            lookup("cwru-6205").unwrap(),
            lookup("6205_2RS_JEM").unwrap()
        );
        let e = lookup("6309").unwrap_err();
        assert!(e.to_string().contains("6309") && e.to_string().contains("6205"));
        for e in ENTRIES {
            assert!(e.geometry().n_balls() == e.n_balls);
        }
    }
}
