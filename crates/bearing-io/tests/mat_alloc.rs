//! Length fields that claim gigabytes give typed errors without allocating: the reads
//! run once here and once more in a child process whose address space is limited to
//! 1 GiB (`ulimit -v`), where an allocation driven by such a field would abort.

use bearing_io::{self as io, Error, FormatError, MatArrayError, MatError};
use std::io::Write;
use std::path::Path;

fn plain() -> Vec<u8> {
    std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/plain.mat")).unwrap()
}

fn set(b: &mut [u8], at: usize, v: u32) {
    b[at..at + 4].copy_from_slice(&v.to_le_bytes());
}

/// A file of `plain.mat`'s header and one compressed variable: `plain.mat`'s array
/// whose inflated tag claims `claimed` bytes.
fn compressed_claiming(claimed: u32) -> Vec<u8> {
    let p = plain();
    let mut inner = p[128..].to_vec();
    set(&mut inner, 4, claimed);
    let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::default());
    z.write_all(&inner).unwrap();
    let stream = z.finish().unwrap();
    let mut file = p[..128].to_vec();
    file.extend_from_slice(&15u32.to_le_bytes());
    file.extend_from_slice(&(stream.len() as u32).to_le_bytes());
    file.extend_from_slice(&stream);
    file
}

fn mat_error(bytes: &[u8]) -> MatError {
    match io::read_mat_bytes(bytes, Some("x")) {
        Err(Error::Format(FormatError::Mat(e))) => e,
        other => panic!("expected a MatError, got {other:?}"),
    }
}

/// `plain.mat`: the variable's tag at 128, its real part's tag at 176 (`miDOUBLE`, 32
/// bytes), its dimensions at 160.
#[test]
fn huge_length_fields_are_typed_errors() {
    let p = plain();
    assert_eq!(p[176..184], [9, 0, 0, 0, 32, 0, 0, 0], "plain.mat's layout");
    assert_eq!(
        io::read_mat_bytes(&p, Some("x")).unwrap().samples().len(),
        4
    );

    // The variable claims 4 GiB.
    let mut b = p.clone();
    set(&mut b, 132, 0xFFFF_FFF0);
    assert!(matches!(
        mat_error(&b),
        MatError::Truncated {
            what: "variable",
            offset: 128,
            needed: 0xFFFF_FFF8,
            ..
        }
    ));
    // Its real part claims 4 GiB.
    let mut b = p.clone();
    set(&mut b, 180, 0xFFFF_FFF0);
    assert!(matches!(
        mat_error(&b),
        MatError::Malformed {
            offset: 128,
            problem: MatArrayError::Truncated {
                part: "real part",
                offset: 48,
                ..
            }
        }
    ));
    // Its dimensions claim 2^31 × 2^31 elements.
    let mut b = p.clone();
    set(&mut b, 160, 0x7FFF_FFFF);
    set(&mut b, 164, 0x7FFF_FFFF);
    assert!(matches!(
        mat_error(&b),
        MatError::Malformed {
            problem: MatArrayError::Count {
                found: 4,
                expected: 0x3FFF_FFFF_0000_0001,
                ..
            },
            ..
        }
    ));
    // A compressed variable claims 4 GiB inflated: over the limit, not inflated.
    assert!(matches!(
        mat_error(&compressed_claiming(0xFFFF_FFF0)),
        MatError::TooLarge {
            offset: 128,
            claimed: 0xFFFF_FFF8,
            ..
        }
    ));
    // ... or just under the limit, and holds 88 bytes: inflated as far as it goes.
    assert!(matches!(
        mat_error(&compressed_claiming(0x3FFF_FF00)),
        MatError::Malformed {
            offset: 128,
            problem: MatArrayError::Truncated {
                part: "compressed array",
                ..
            }
        }
    ));
}

/// The same reads in a process that cannot allocate 1 GiB.
#[test]
fn huge_length_fields_do_not_allocate() {
    if std::env::var_os("BEARING_IO_MAT_ALLOC_CHILD").is_some() || !cfg!(target_os = "linux") {
        return;
    }
    let exe = std::env::current_exe().unwrap();
    let out = std::process::Command::new("sh")
        .arg("-c")
        .arg("ulimit -v 1048576 && exec \"$0\" \"$@\"")
        .arg(&exe)
        .args([
            "--exact",
            "huge_length_fields_are_typed_errors",
            "--test-threads=1",
        ])
        .env("BEARING_IO_MAT_ALLOC_CHILD", "1")
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && stdout.contains("1 passed"),
        "{:?}\n{stdout}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
}
