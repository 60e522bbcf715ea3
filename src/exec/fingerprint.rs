//! The fingerprint a controller file carries of the plan and domain it was solved
//! for: a 64-bit FNV-1a hash of their canonical content, the IR (`ir::Plan`, then
//! `ir::Domain`) serialised as JSON with sorted keys and without the `origin`
//! members (source spans and labels). Comments, layout and the order of the files
//! on the command line do not change it; any change of a token, bound, relation,
//! value, transition or synchronization does.
//!
//! In the files: a last line `// tgac fingerprint fnv1a64:0123456789abcdef plan P domain D`
//! in the text forms (so that the TIGA text still starts as verifytga's output does), a
//! `"fingerprint": {"hash", "plan", "domain"}` member in JSON.
//! A file whose fingerprint differs from the plan's is E1020; a file without one
//! (verifytga's own output, or one written before fingerprints) is read with W1020.

use crate::diagnostic::Diagnostic;
use crate::ir::{Domain, Plan};
use crate::source::{FileId, Span};
use serde_json::Value;

/// The fingerprint of a plan over its domain.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Fingerprint {
    /// `fnv1a64:` and 16 hex digits.
    pub hash: String,
    pub plan: String,
    pub domain: String,
}

const PREFIX: &str = "// tgac fingerprint ";

impl Fingerprint {
    /// The fingerprint of `plan` over `domain` (none for a plan alone).
    pub fn of(plan: &Plan, domain: Option<&Domain>) -> Fingerprint {
        let mut bytes = canonical(serde_json::to_value(plan).unwrap_or_default());
        bytes.push('\n');
        if let Some(d) = domain {
            bytes += &canonical(serde_json::to_value(d).unwrap_or_default());
        }
        Fingerprint {
            hash: format!("fnv1a64:{:016x}", fnv1a64(bytes.as_bytes())),
            plan: plan.name.clone(),
            domain: domain.map_or(String::new(), |d| d.name.clone()),
        }
    }

    /// The text forms' last line (with its newline).
    pub fn line(&self) -> String {
        format!("{PREFIX}{} plan {} domain {}\n", self.hash, self.plan, self.domain)
    }

    /// The JSON forms' `fingerprint` member.
    pub fn json(&self) -> Value {
        serde_json::json!({ "hash": self.hash, "plan": self.plan, "domain": self.domain })
    }

    /// `json` with the `fingerprint` member added (an object; anything else unchanged).
    pub fn stamp_json(&self, mut json: Value) -> Value {
        if let Some(m) = json.as_object_mut() {
            m.insert("fingerprint".into(), self.json());
        }
        json
    }

    /// Checks the fingerprint `text` carries against this one: `Ok(None)` when they
    /// agree, `Ok(Some(W1020))` when the file has none, E1020 when they differ.
    pub fn check(&self, file: FileId, text: &str) -> Result<Option<Diagnostic>, Diagnostic> {
        let Some((found, at)) = find(text) else {
            return Ok(Some(
                Diagnostic::warning(
                    "W1020",
                    "the controller file carries no fingerprint: it is not checked to belong to this plan and domain",
                )
                .at(Span::new(file, 0, 0), "no `// tgac fingerprint` line or `fingerprint` member")
                .help("files that `tgac solve --strategy FILE` writes carry one; solve again to get it"),
            ));
        };
        if found.hash == self.hash {
            return Ok(None);
        }
        Err(Diagnostic::error(
            "E1020",
            format!(
                "the controller file was written for plan `{}` (domain `{}`), fingerprint {}; the plan given is `{}` (domain `{}`), fingerprint {}",
                found.plan, found.domain, found.hash, self.plan, self.domain, self.hash
            ),
        )
        .at(Span::new(file, at.0, at.1), "this fingerprint")
        .help("the plan or its domain is not the one the file was solved for: solve this plan again (`tgac solve --strategy FILE`)"))
    }
}

/// The fingerprint `text` carries and its byte range: the `// tgac fingerprint` line
/// of a text form, the `fingerprint` member of a JSON form.
pub fn find(text: &str) -> Option<(Fingerprint, (usize, usize))> {
    if text.trim_start().starts_with('{') {
        let v: Value = serde_json::from_str(text).ok()?;
        let f = v.get("fingerprint")?;
        let s = |k: &str| f.get(k).and_then(Value::as_str).unwrap_or_default().to_string();
        let at = text.find("\"fingerprint\"").map_or((0, 0), |i| (i, i + 13));
        return Some((Fingerprint { hash: s("hash"), plan: s("plan"), domain: s("domain") }, at));
    }
    let start = if text.starts_with(PREFIX) { 0 } else { text.find(&format!("\n{PREFIX}"))? + 1 };
    let first = text[start..].lines().next()?;
    let rest = first.strip_prefix(PREFIX)?;
    let (hash, rest) = rest.split_once(' ').unwrap_or((rest, ""));
    let rest = rest.strip_prefix("plan ").unwrap_or(rest);
    let (plan, domain) = rest.split_once(" domain ").unwrap_or((rest, ""));
    let f = Fingerprint { hash: hash.into(), plan: plan.into(), domain: domain.trim().into() };
    Some((f, (start, start + first.len())))
}

/// The JSON text of `v` without its `origin` members (keys sorted: serde_json's
/// maps are ordered).
fn canonical(mut v: Value) -> String {
    strip_origins(&mut v);
    v.to_string()
}

fn strip_origins(v: &mut Value) {
    match v {
        Value::Object(m) => {
            m.remove("origin");
            m.values_mut().for_each(strip_origins);
        }
        Value::Array(a) => a.iter_mut().for_each(strip_origins),
        _ => {}
    }
}

/// Is `line` the text forms' fingerprint line?
pub fn is_line(line: &str) -> bool {
    line.starts_with(PREFIX)
}

/// FNV-1a, 64 bits.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv_known_values() {
        // The reference values of the FNV-1a 64-bit hash.
        for (input, hash) in [("", 0xcbf29ce484222325), ("a", 0xaf63dc4c8601ec8c)] {
            assert_eq!(fnv1a64(input.as_bytes()), hash, "{input:?}");
        }
    }

    #[test]
    fn lines_are_read_back() {
        let f = Fingerprint { hash: "fnv1a64:00ff".into(), plan: "p".into(), domain: "D".into() };
        assert_eq!(find(&f.line()).map(|x| x.0), Some(f.clone()));
        let text = format!("Strategy to win:\n{}", f.line());
        assert_eq!(find(&text), Some((f.clone(), (17, 17 + f.line().len() - 1))));
        let json = f.stamp_json(serde_json::json!({"player": "controller"})).to_string();
        assert_eq!(find(&json).map(|x| x.0), Some(f));
    }
}
