//! What every example's `main` does with its result: print the error (its `Display`,
//! which names the parameter or file and the value) on stderr and exit with status 1.
//! Flag errors never get here: clap prints them and exits with status 2.

use std::process::ExitCode;

/// `Ok` → success; `Err(e)` → `error: {e}` on stderr and exit status 1.
pub fn exit_code(result: Result<(), bearing_vibration::Error>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
