//! The workspace's seeded random streams (the dataset engine's determinism rule, the
//! measurement chain's noise, the slip's jitter) and their hash functions: SplitMix64 (Steele, Lea & Flood 2014; Vigna's
//! reference `splitmix64.c`) and 64-bit FNV-1a.
//!
//! * Record `i`'s seed is output `i` (from 0) of SplitMix64 started at the master seed,
//!   shifted right by one bit (so that it fits a signed 64-bit integer in the table):
//!   `seed(i) = mix(master + (i + 1) · γ) >> 1`, γ = `0x9E3779B97F4A7C15`. Random access,
//!   no state: any record, in any order, on any machine.
//! * Each random parameter draws from its own SplitMix64 stream started at
//!   `seed(i) XOR fnv1a64(name)` (`name` the spec field, e.g. `rpm`), so adding a random
//!   parameter to a spec does not change the draws of the others. A uniform variate is
//!   the top 53 bits of an output times 2⁻⁵³, in `[0, 1)`.

const GAMMA: u64 = 0x9E37_79B9_7F4A_7C15;

/// SplitMix64's output function.
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Output `k` (from 0) of SplitMix64 started at `state`.
pub fn splitmix64(state: u64, k: u64) -> u64 {
    mix(state.wrapping_add(GAMMA.wrapping_mul(k.wrapping_add(1))))
}

/// 64-bit FNV-1a of `s`'s bytes.
pub fn fnv1a64(s: &str) -> u64 {
    s.bytes().fold(0xCBF2_9CE4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01B3)
    })
}

/// The seed of record `id` (63 bits).
pub fn record_seed(master_seed: u64, id: u64) -> u64 {
    splitmix64(master_seed, id) >> 1
}

/// The stream of draws of one parameter of one record.
#[derive(Debug, Clone)]
pub struct Draws {
    state: u64,
    k: u64,
}

impl Draws {
    /// The stream of parameter `name` of the record with seed `seed`.
    pub fn new(seed: u64, name: &str) -> Self {
        Self {
            state: seed ^ fnv1a64(name),
            k: 0,
        }
    }

    /// The next uniform variate in `[0, 1)`.
    pub fn uniform(&mut self) -> f64 {
        let z = splitmix64(self.state, self.k);
        self.k += 1;
        (z >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A standard normal variate (Box-Muller, the cosine branch).
    pub fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.uniform(); // (0, 1]
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Vigna's splitmix64.c started at x = 0 (its first three outputs, widely tabulated).
    #[test]
    fn splitmix64_reference_outputs() {
        assert_eq!(splitmix64(0, 0), 0xE220_A839_7B1D_CDAF);
        assert_eq!(splitmix64(0, 1), 0x6E78_9E6A_A1B9_65F4);
        assert_eq!(splitmix64(0, 2), 0x06C4_5D18_8009_454F);
    }

    /// FNV-1a test vectors of Fowler, Noll and Vo's reference (`test_fnv.c`).
    #[test]
    fn fnv1a64_reference_vectors() {
        assert_eq!(fnv1a64(""), 0xCBF2_9CE4_8422_2325);
        assert_eq!(fnv1a64("a"), 0xAF63_DC4C_8601_EC8C);
        assert_eq!(fnv1a64("foobar"), 0x8594_4171_F739_67E8);
    }

    #[test]
    fn uniform_variates_lie_in_the_unit_interval_and_streams_differ() {
        let mut a = Draws::new(42, "rpm");
        let mut b = Draws::new(42, "load_n");
        let (xa, xb): (Vec<f64>, Vec<f64>) = (0..1000).map(|_| (a.uniform(), b.uniform())).unzip();
        assert!(xa.iter().chain(&xb).all(|u| (0.0..1.0).contains(u)));
        assert_ne!(xa, xb);
        let mean = xa.iter().sum::<f64>() / 1000.0;
        assert!((mean - 0.5).abs() < 0.05, "{mean}");
    }
}
