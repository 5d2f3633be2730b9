//! Mutated `.mat` files (bit flips, truncations, corrupted length fields of the fixtures
//! in `tests/data/`) give `Ok` or a typed error and never panic. A panic hook counts
//! every panic, so a panic caught anywhere (there is no `catch_unwind` in the reader)
//! still fails these tests, and the message a user would see on stderr is reported.

use bearing_io::{self as io, Error};
use proptest::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, Once};

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

/// The valid level-5 fixtures (their variables' tags are where lengths live).
const FIXTURES: [&str; 6] = [
    "plain.mat",
    "types.mat",
    "mfpt_struct.mat",
    "compressed.mat",
    "cwru_like.mat",
    "cwru_two_records.mat",
];

static PANICS: AtomicUsize = AtomicUsize::new(0);
static MESSAGES: Mutex<Vec<String>> = Mutex::new(Vec::new());

/// Installs (once) a panic hook that counts panics and keeps their messages.
fn count_panics() {
    static HOOK: Once = Once::new();
    HOOK.call_once(|| {
        let default = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            PANICS.fetch_add(1, Ordering::SeqCst);
            if let Ok(mut m) = MESSAGES.lock() {
                m.push(info.to_string());
            }
            default(info);
        }));
    });
}

/// Reads `bytes` as the fuzz target does: without a key, by suffix, by struct path.
fn read_all(bytes: &[u8]) {
    for key in [None, Some("DE"), Some("bearing.gs"), Some("x")] {
        match io::read_mat_bytes(bytes, key) {
            Ok(r) => assert!(!r.samples().is_empty()),
            Err(Error::Format(_)) => {}
            Err(other) => panic!("not a format error: {other:?}"),
        }
    }
}

/// The byte offsets of the 32-bit length words of the top-level elements' tags and of
/// the first sub-elements inside the uncompressed ones (where a corrupted length hurts).
fn length_fields(bytes: &[u8]) -> Vec<usize> {
    let word = |at: usize| {
        bytes
            .get(at..at + 4)
            .map(|w| u32::from_le_bytes([w[0], w[1], w[2], w[3]]) as usize)
    };
    let mut out = Vec::new();
    let mut pos = 128;
    while let (Some(ty), Some(size)) = (word(pos), word(pos + 4)) {
        out.push(pos + 4);
        if ty == 14 {
            // sub-elements: flags, dims, name, then the data
            let mut sub = pos + 8;
            while sub + 8 <= (pos + 8 + size).min(bytes.len()) {
                let (Some(t), Some(s)) = (word(sub), word(sub + 4)) else {
                    break;
                };
                if t >> 16 != 0 {
                    sub += 8;
                    continue;
                }
                out.push(sub + 4);
                sub += 8 + s.next_multiple_of(8);
            }
        }
        pos += 8 + size;
        if ty == 14 {
            pos = pos.next_multiple_of(8);
        }
    }
    out
}

/// A small deterministic generator (xorshift64*), so the experiment is the same on
/// every run.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// 450 mutated files (75 per fixture: 25 with 1 to 4 flipped bits, 25 truncated, 25
/// with a length field set to a random or an extreme value), read with every key: no
/// panic.
#[test]
fn four_hundred_fifty_mutated_files_never_panic() {
    count_panics();
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let mut panicked_files = 0;
    let mut files = 0;
    for name in FIXTURES {
        let valid = std::fs::read(data(name)).unwrap();
        let lengths = length_fields(&valid);
        assert!(!lengths.is_empty(), "{name}");
        for i in 0..75 {
            let mut b = valid.clone();
            match i % 3 {
                0 => {
                    for _ in 0..=rng.below(4) {
                        let p = rng.below(b.len());
                        b[p] ^= 1 << rng.below(8);
                    }
                }
                1 => b.truncate(rng.below(valid.len())),
                _ => {
                    let at = lengths[rng.below(lengths.len())];
                    let v: u32 = match rng.below(4) {
                        0 => u32::MAX,
                        1 => 0x8000_0000,
                        2 => 0,
                        _ => rng.next() as u32,
                    };
                    b[at..at + 4].copy_from_slice(&v.to_le_bytes());
                }
            }
            let before = PANICS.load(Ordering::SeqCst);
            let _ = std::panic::catch_unwind(|| read_all(&b));
            files += 1;
            if PANICS.load(Ordering::SeqCst) > before {
                panicked_files += 1;
            }
        }
    }
    let messages = MESSAGES.lock().map(|m| m.clone()).unwrap_or_default();
    eprintln!("{panicked_files} of {files} mutated files panicked");
    assert_eq!(
        panicked_files,
        0,
        "{:#?}",
        &messages[..messages.len().min(5)]
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]
    /// Bit flips, a truncation and a corrupted length field, together or alone, on any
    /// fixture: `Ok` or a typed error, and no panic (a panic fails the test; the hook
    /// also counts it).
    #[test]
    fn mutated_fixtures_give_ok_or_typed_errors(
        which in 0..FIXTURES.len(),
        flips in proptest::collection::vec((any::<usize>(), 0u8..8), 0..4),
        cut in proptest::option::of(any::<usize>()),
        length in proptest::option::of((any::<usize>(), prop_oneof![
            Just(u32::MAX), Just(0x7FFF_FFFF), Just(0), Just(1), Just(8), any::<u32>()
        ])),
    ) {
        count_panics();
        let before = PANICS.load(Ordering::SeqCst);
        let mut b = std::fs::read(data(FIXTURES[which])).unwrap();
        if let Some((i, v)) = length {
            let fields = length_fields(&b);
            let at = fields[i % fields.len()];
            b[at..at + 4].copy_from_slice(&v.to_le_bytes());
        }
        for (p, bit) in flips {
            let p = p % b.len();
            b[p] ^= 1 << bit;
        }
        if let Some(c) = cut {
            b.truncate(c % (b.len() + 1));
        }
        read_all(&b);
        prop_assert_eq!(PANICS.load(Ordering::SeqCst), before);
    }
}
