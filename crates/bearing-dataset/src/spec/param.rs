//! One numeric parameter of a group as the spec file writes it, and its serde form.
//!
//! A parameter is a number (every record), an array (a grid axis), or a one-key table
//! naming a distribution: `uniform = [low, high]`, `log_uniform = [low, high]`,
//! `normal = [mean, std]`, `choice = [values]`. Read from TOML or JSON and written back
//! to the manifest in the same shapes. Its checks are in `validate`, its values per
//! record in `draw`.

use serde::de::{self, MapAccess, SeqAccess, Visitor};
use serde::ser::SerializeMap;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// One numeric parameter of a group (module docs).
#[derive(Debug, Clone, PartialEq)]
pub enum Param {
    /// The same value for every record.
    Fixed(f64),
    /// A grid axis.
    Grid(Vec<f64>),
    /// Uniform in `[low, high)`.
    Uniform {
        /// Lower bound.
        low: f64,
        /// Upper bound.
        high: f64,
    },
    /// Log-uniform in `[low, high)`, `0 < low < high`.
    LogUniform {
        /// Lower bound.
        low: f64,
        /// Upper bound.
        high: f64,
    },
    /// Normal with `mean` and standard deviation `std`.
    Normal {
        /// Mean.
        mean: f64,
        /// Standard deviation (≥ 0).
        std: f64,
    },
    /// One of the values, each with the same probability.
    Choice(Vec<f64>),
}

impl Serialize for Param {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let pair = |s: S, key: &str, a: f64, b: f64| {
            let mut m = s.serialize_map(Some(1))?;
            m.serialize_entry(key, &[a, b])?;
            m.end()
        };
        match self {
            Param::Fixed(v) => s.serialize_f64(*v),
            Param::Grid(v) => v.serialize(s),
            Param::Uniform { low, high } => pair(s, "uniform", *low, *high),
            Param::LogUniform { low, high } => pair(s, "log_uniform", *low, *high),
            Param::Normal { mean, std } => pair(s, "normal", *mean, *std),
            Param::Choice(v) => {
                let mut m = s.serialize_map(Some(1))?;
                m.serialize_entry("choice", v)?;
                m.end()
            }
        }
    }
}

impl<'de> Deserialize<'de> for Param {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(ParamVisitor)
    }
}

struct ParamVisitor;

impl<'de> Visitor<'de> for ParamVisitor {
    type Value = Param;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(
            "a number, an array of numbers (a grid axis), or a table with one of \
             `uniform = [low, high]`, `log_uniform = [low, high]`, `normal = [mean, std]`, \
             `choice = [values]`",
        )
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Param, E> {
        Ok(Param::Fixed(v))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Param, E> {
        Ok(Param::Fixed(v as f64))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Param, E> {
        Ok(Param::Fixed(v as f64))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Param, A::Error> {
        let mut v = Vec::new();
        while let Some(x) = seq.next_element::<f64>()? {
            v.push(x);
        }
        Ok(Param::Grid(v))
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Param, A::Error> {
        const KINDS: &[&str] = &["uniform", "log_uniform", "normal", "choice"];
        let key: String = map
            .next_key()?
            .ok_or_else(|| de::Error::invalid_length(0, &self))?;
        let values: Vec<f64> = map.next_value()?;
        if map.next_key::<String>()?.is_some() {
            return Err(de::Error::custom(
                "a distribution table has exactly one key (uniform, log_uniform, normal or choice)",
            ));
        }
        let two = |values: &[f64]| match values {
            [a, b] => Ok((*a, *b)),
            _ => Err(de::Error::invalid_length(values.len(), &"two numbers")),
        };
        match key.as_str() {
            "uniform" => two(&values).map(|(low, high)| Param::Uniform { low, high }),
            "log_uniform" => two(&values).map(|(low, high)| Param::LogUniform { low, high }),
            "normal" => two(&values).map(|(mean, std)| Param::Normal { mean, std }),
            "choice" => Ok(Param::Choice(values)),
            other => Err(de::Error::unknown_variant(other, KINDS)),
        }
    }
}
