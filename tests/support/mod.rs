//! What the integration tests share: the shared corpus's folder, and saying so when a
//! test skips what needs it.

use std::io::Write;
use std::path::PathBuf;

/// `$TGAC_CORPUS`, the folder of the shared corpus. When it is unset, says on the
/// terminal which test skips `what`: straight to stderr, past the test harness's
/// capture of `eprintln!`, so that `cargo test` shows it beside the passing test (the
/// harness names each test's thread after the test).
pub fn corpus(what: &str) -> Option<PathBuf> {
    let dir = std::env::var_os("TGAC_CORPUS").map(PathBuf::from);
    if dir.is_none() {
        let thread = std::thread::current();
        let test = thread.name().filter(|n| *n != "main").map(|n| format!(" in {n}"));
        let test = test.unwrap_or_default();
        let _ = writeln!(std::io::stderr(), "skipped{test} ({what}): TGAC_CORPUS is unset");
    }
    dir
}
