//! Reading inputs and writing outputs atomically (temporary file, then rename),
//! never over an input; each file written is said on stderr (`wrote FILE`) unless
//! the run is quiet (`-q`).

use super::session::Session;
use crate::diagnostic::Diagnostic;
use crate::source::{Decoded, Encoding, FileId, SourceMap, Span};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};

/// Whether [`write_atomic`] keeps quiet about the files it writes (`-q`).
static QUIET: AtomicBool = AtomicBool::new(false);

/// Inputs the run read that no argument names (a domain found beside its plan):
/// [`write_atomic`] refuses to write over them too.
static FOUND_INPUTS: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Silences (or not) the `wrote FILE` line of every later [`write_atomic`].
pub fn set_quiet(quiet: bool) {
    QUIET.store(quiet, Ordering::Relaxed);
}

/// Counts `path` among the inputs of the run, whatever the command's arguments say.
pub fn add_input(path: &Path) {
    if let Ok(mut found) = FOUND_INPUTS.lock() {
        found.push(path.to_path_buf());
    }
}

/// The first `limit` bytes of a file as text (lossy), for telling what a file is
/// without reading all of it; `None` when it cannot be read.
pub fn head(path: &Path, limit: u64) -> Option<String> {
    use std::io::Read;
    let mut bytes = Vec::new();
    std::fs::File::open(path).ok()?.take(limit).read_to_end(&mut bytes).ok()?;
    Some(String::from_utf8_lossy(&bytes).into_owned())
}

/// How much of a file [`head`] reads to recognise it (a model's `<nta>` or a
/// problem's `PROBLEM` come after at most a header and a few comments).
pub const SNIFF_BYTES: u64 = 64 * 1024;

/// Reads a file into the session's source map, named by its path as given. Bytes that
/// are not UTF-8 are read as Latin-1 or Mac Roman, whichever they look like
/// ([`crate::source::decode`]), with W0001 at the first one naming the encoding; a file that cannot be read at all is E0001. Diagnostics are reported.
pub fn read_source(session: &mut Session, path: &Path) -> Option<FileId> {
    let bytes = match std::fs::read(path) {
        Ok(b) => b,
        Err(e) => {
            let d = Diagnostic::error("E0001", format!("cannot read `{}`: {e}", path.display()));
            session.report([d]);
            return None;
        }
    };
    // The common case, a UTF-8 file: its bytes become the text, validated, not copied.
    let bytes = match String::from_utf8(bytes) {
        Ok(text) => return Some(session.sources.add(path.display().to_string(), text)),
        Err(e) => e.into_bytes(),
    };
    let mut decoded = crate::source::decode(&bytes);
    let text = std::mem::take(&mut decoded.text);
    let id = session.sources.add(path.display().to_string(), text);
    if let Some(at) = decoded.first_bad {
        session.report([not_utf8(&session.sources, id, at, &bytes, &decoded)]);
    }
    Some(id)
}

/// W0001 at the character the first non-UTF-8 byte became, naming the encoding assumed.
fn not_utf8(sources: &SourceMap, id: FileId, at: usize, bytes: &[u8], d: &Decoded) -> Diagnostic {
    let file = sources.get(id);
    let ch = file.text[at..].chars().next().unwrap_or(' ');
    let (line, col) = file.line_col(at);
    let byte = first_invalid(bytes);
    let enc = d.encoding.name();
    let shown = if ch == '\u{A0}' { "no-break space".to_string() } else { format!("`{ch}`") };
    let why = match d.encoding {
        Encoding::Latin1 => "each is read as the Latin-1 character of its value",
        Encoding::MacRoman => {
            "they look like Mac Roman (a byte in 0x80-0x9F, or 0xCA, its no-break space, between \
             tokens), so each is read as its Mac Roman character; a no-break space is white space"
        }
    };
    Diagnostic::warning(
        "W0001",
        format!(
            "`{}` is not UTF-8: read as {enc}; byte 0x{byte:02X} at {line}:{col} is {shown}",
            file.name
        ),
    )
    .at(Span::new(id, at, at + ch.len_utf8()), format!("byte 0x{byte:02X}, {enc} {shown}"))
    .note(format!("{} byte(s) of the file are not UTF-8; {why}", d.bad))
    .help("save the file as UTF-8 to silence this warning")
}

/// The first byte of `bytes` that is not part of valid UTF-8.
fn first_invalid(bytes: &[u8]) -> u8 {
    bytes.utf8_chunks().find_map(|c| c.invalid().first().copied()).unwrap_or(0)
}

/// Writes `bytes` to `path` through a temporary file in the same directory and a
/// rename, so that `path` is either untouched or complete. Refuses to write over
/// any of `inputs` (nor over an input found by the run, [`add_input`]). Then says
/// `wrote PATH` on stderr, unless quiet ([`set_quiet`]).
pub fn write_atomic(path: &Path, bytes: &[u8], inputs: &[PathBuf]) -> Result<(), Diagnostic> {
    if is_input(path, inputs) {
        return Err(Diagnostic::error(
            "E0003",
            format!("refusing to overwrite the input `{}`", path.display()),
        ));
    }
    replace_atomically(path, bytes, None)
}

/// Rewrites the input `path` in place with `bytes`, atomically (temporary file in the
/// same directory, then a rename) and keeping the file's permissions. This is the one
/// deliberate exception to "never over an input": `tgac fmt --write`, whose whole point
/// is to replace a file by its formatted text. The caller must have checked that the
/// new text parses back to the same tree; the old text is either kept whole or
/// replaced whole, never truncated.
pub fn rewrite_in_place(path: &Path, bytes: &[u8]) -> Result<(), Diagnostic> {
    let permissions = std::fs::metadata(path).map(|m| m.permissions()).ok();
    replace_atomically(path, bytes, permissions)
}

fn replace_atomically(
    path: &Path,
    bytes: &[u8],
    permissions: Option<std::fs::Permissions>,
) -> Result<(), Diagnostic> {
    let fail = |e: std::io::Error| {
        Diagnostic::error("E0002", format!("cannot write `{}`: {e}", path.display()))
    };
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = dir.join(format!(".{name}.tgac-{}.tmp", std::process::id()));
    std::fs::write(&tmp, bytes).map_err(fail)?;
    if let Some(p) = permissions
        && let Err(e) = std::fs::set_permissions(&tmp, p)
    {
        let _ = std::fs::remove_file(&tmp);
        return Err(fail(e));
    }
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        fail(e)
    })?;
    if !QUIET.load(Ordering::Relaxed) {
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}

fn is_input(path: &Path, inputs: &[PathBuf]) -> bool {
    let target = std::fs::canonicalize(path).ok();
    let found = FOUND_INPUTS.lock().map(|f| f.clone()).unwrap_or_default();
    inputs
        .iter()
        .chain(&found)
        .any(|i| i == path || (target.is_some() && std::fs::canonicalize(i).ok() == target))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn atomic_write_refuses_inputs_and_replaces_outputs() {
        let dir = std::env::temp_dir().join(format!("tgac-io-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let input = dir.join("in.ddl");
        std::fs::write(&input, "x").unwrap();
        let err = write_atomic(&input, b"y", std::slice::from_ref(&input)).unwrap_err();
        assert_eq!(err.code, "E0003");
        assert_eq!(std::fs::read_to_string(&input).unwrap(), "x");
        let out = dir.join("out.txt");
        write_atomic(&out, b"1", std::slice::from_ref(&input)).unwrap();
        write_atomic(&out, b"2", &[input]).unwrap();
        assert_eq!(std::fs::read_to_string(&out).unwrap(), "2");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
