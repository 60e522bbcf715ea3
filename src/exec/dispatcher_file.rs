//! The STNU dispatcher's controller read back from the files `tgac solve --strategy
//! FILE` writes on the STNU path ([`crate::stnu::controller_json`] and
//! [`crate::stnu::controller_text`]), so that `simulate --strategy FILE` and
//! `execute --strategy FILE` run the stored dispatcher without solving again.
//!
//! JSON (`"kind": "stnu-dispatcher"`): the `dispatchable` member is the network as
//! [`Dispatchable`] serialises it, `points` its point names. The text form lists the
//! points in order (`NAME: the controller's` with its `not before`/`not after`/`wait
//! for` lines, `NAME: nature's, L to U after A (...)`, `Z: time 0`); the edges it shows
//! are every edge that touches a point of the controller's, which are all the
//! dispatcher reads (the edges between nature's points and `Z` bound nothing it
//! decides). A malformed file is E1012 at the line; nature's negative cycle (the plan
//! was not controllable) is E1015.

use crate::diagnostic::Diagnostic;
use crate::source::{FileId, Span};
use crate::stnu::{Dispatchable, Wait};
use serde_json::Value;

/// Does `text` look like a dispatcher's file (either form), or nature's cycle?
pub fn is_dispatcher(text: &str) -> bool {
    let body = text;
    body.starts_with("STNU controller")
        || body.starts_with("nature wins")
        || (body.trim_start().starts_with('{')
            && serde_json::from_str::<Value>(text).ok().is_some_and(|v| {
                v.get("kind").and_then(Value::as_str).is_some_and(|k| k.starts_with("stnu-"))
            }))
}

/// The dispatchable network of the file and its point names.
pub fn read(file: FileId, text: &str) -> Result<(Dispatchable, Vec<String>), Diagnostic> {
    let err = |at: (usize, usize), msg: String| {
        Diagnostic::error("E1012", msg).at(Span::new(file, at.0, at.1), "here")
    };
    if text.starts_with("nature wins") || text.contains("\"stnu-negative-cycle\"") {
        return Err(Diagnostic::error(
            "E1015",
            "the controller file holds nature's negative cycle: the plan was not dynamically controllable when it was solved",
        )
        .at(Span::new(file, 0, 0), "a counter-play")
        .help("there is no controller to run; `tgac solve --explain` prints the cycle"));
    }
    if text.trim_start().starts_with('{') {
        return read_json(text).map_err(|m| err((0, 1), m));
    }
    read_text(text).map_err(|(at, m)| err(at, m))
}

fn read_json(text: &str) -> Result<(Dispatchable, Vec<String>), String> {
    let v: Value = serde_json::from_str(text).map_err(|e| format!("not JSON: {e}"))?;
    let d = v.get("dispatchable").cloned().ok_or("no `dispatchable` member")?;
    let d: Dispatchable =
        serde_json::from_value(d).map_err(|e| format!("a malformed `dispatchable`: {e}"))?;
    let names: Vec<String> = v
        .get("points")
        .cloned()
        .and_then(|p| serde_json::from_value(p).ok())
        .ok_or("no `points` member (the point names)")?;
    check(&d).map(|()| (d, names))
}

/// The indices of the network a text form shows are fine: every edge and wait
/// names points and links that exist.
fn check(d: &Dispatchable) -> Result<(), String> {
    let n = d.points;
    let bad_edge = d.edges.iter().any(|e| e.0 >= n || e.1 >= n);
    let bad_link = d.links.iter().any(|l| l.0 >= n || l.1 >= n || l.2 > l.3);
    let bad_wait = d.waits.iter().any(|w| w.point >= n || w.link >= d.links.len());
    match bad_edge || bad_link || bad_wait {
        true => Err("an edge, link or wait names a point or link that does not exist".into()),
        false => Ok(()),
    }
}

/// One line of the text form, parsed.
enum Line<'a> {
    Point(&'a str, PointKind<'a>),
    /// `not before NAME ± w`: this point is at least `NAME + w`.
    NotBefore(&'a str, i64),
    /// `not after NAME ± w`: this point is at most `NAME + w`.
    NotAfter(&'a str, i64),
    /// `wait for C or until A ± d`.
    Wait(&'a str, &'a str, i64),
}

enum PointKind<'a> {
    Zero,
    Controller,
    Nature { lower: i64, upper: i64, after: &'a str },
}

type TextError = ((usize, usize), String);

fn read_text(body: &str) -> Result<(Dispatchable, Vec<String>), TextError> {
    let mut lines = Vec::new();
    let mut offset = 0;
    for (k, raw) in body.split_inclusive('\n').enumerate() {
        let at = (offset, offset + raw.trim_end().len());
        offset += raw.len();
        let l = raw.trim_end();
        if k == 0 {
            if !l.starts_with("STNU controller") {
                return Err((at, "expected `STNU controller ...`".into()));
            }
            continue;
        }
        if k == 1 || l.is_empty() || super::fingerprint::is_line(l) {
            continue;
        }
        lines.push((at, parse_line(l).ok_or_else(|| (at, format!("unexpected line `{l}`")))?));
    }
    assemble(&lines)
}

fn parse_line(l: &str) -> Option<Line<'_>> {
    if let Some(r) = l.strip_prefix("  not before ") {
        let (name, w) = name_offset(r)?;
        return Some(Line::NotBefore(name, w));
    }
    if let Some(r) = l.strip_prefix("  not after ") {
        let (name, w) = name_offset(r)?;
        return Some(Line::NotAfter(name, w));
    }
    if let Some(r) = l.strip_prefix("  wait for ") {
        let (c, rest) = r.split_once(" or until ")?;
        let (a, d) = name_offset(rest)?;
        return Some(Line::Wait(c, a, d));
    }
    let (name, what) = l.rsplit_once(": ").filter(|_| !l.starts_with(' '))?;
    let kind = match what {
        "time 0" => PointKind::Zero,
        "the controller's" => PointKind::Controller,
        _ => return nature_line(l),
    };
    Some(Line::Point(name, kind))
}

/// `NAME: nature's, L to U after A (ORIGIN)`.
fn nature_line(l: &str) -> Option<Line<'_>> {
    let (name, rest) = l.split_once(": nature's, ")?;
    let (lower, rest) = rest.split_once(" to ")?;
    let (upper, rest) = rest.split_once(" after ")?;
    let after = rest.split_once(" (").map_or(rest, |x| x.0);
    let kind = PointKind::Nature { lower: lower.parse().ok()?, upper: upper.parse().ok()?, after };
    Some(Line::Point(name, kind))
}

/// `NAME`, `NAME + 3` or `NAME − 2` (the minus sign U+2212, or `-`).
fn name_offset(s: &str) -> Option<(&str, i64)> {
    for (sep, sign) in [(" + ", 1), (" − ", -1), (" - ", -1)] {
        if let Some((name, w)) = s.rsplit_once(sep)
            && let Ok(w) = w.trim().parse::<i64>()
        {
            return Some((name, sign * w));
        }
    }
    Some((s, 0))
}

fn assemble(lines: &[((usize, usize), Line)]) -> Result<(Dispatchable, Vec<String>), TextError> {
    let names: Vec<String> = lines
        .iter()
        .filter_map(|(_, l)| match l {
            Line::Point(n, _) => Some(n.to_string()),
            _ => None,
        })
        .collect();
    let point = |at, name: &str| {
        names.iter().position(|n| n == name).ok_or_else(|| (at, format!("no point `{name}`")))
    };
    let mut d = Dispatchable { points: names.len(), links: vec![], edges: vec![], waits: vec![] };
    let mut link_of_contingent = Vec::new();
    for (at, l) in lines {
        if let Line::Point(name, PointKind::Nature { lower, upper, after }) = l {
            let c = point(*at, name)?;
            d.links.push((point(*at, after)?, c, *lower, *upper));
            link_of_contingent.push(c);
        }
    }
    let mut current = None;
    for (at, l) in lines {
        let here = || current.ok_or_else(|| (*at, "a constraint before any point".to_string()));
        match l {
            Line::Point(name, _) => current = Some(point(*at, name)?),
            Line::NotBefore(other, w) => d.edges.push((here()?, point(*at, other)?, -w)),
            Line::NotAfter(other, w) => d.edges.push((point(*at, other)?, here()?, *w)),
            Line::Wait(c, a, delay) => {
                let (c, a) = (point(*at, c)?, point(*at, a)?);
                let link = link_of_contingent
                    .iter()
                    .position(|&x| x == c)
                    .filter(|&k| d.links[k].0 == a)
                    .ok_or_else(|| (*at, "a wait that is not on a contingent link".to_string()))?;
                d.waits.push(Wait { point: here()?, link, delay: *delay });
            }
        }
    }
    d.edges.sort_unstable();
    d.edges.dedup();
    if names.first().map(String::as_str) != Some("Z") {
        return Err(((0, 0), "the first point is not `Z: time 0`".into()));
    }
    Ok((d, names))
}

/// Does the dispatcher `d` fit `net`, the plan's STNU: the same points and contingent
/// links, and an edge at least as tight as every requirement that touches a point
/// of the controller's other than `Z` (the edges the text form shows)? `Err` says
/// what does not fit (E1013 to the caller).
pub fn fits(d: &Dispatchable, net: &crate::stnu::Network) -> Result<(), String> {
    if d.points != net.points.len() {
        return Err(format!("{} points, the plan's STNU has {}", d.points, net.points.len()));
    }
    let mut links: Vec<_> =
        net.links.iter().map(|l| (l.activation, l.contingent, l.lower, l.upper)).collect();
    let mut theirs = d.links.clone();
    links.sort_unstable();
    theirs.sort_unstable();
    if links != theirs {
        return Err("its contingent links are not the plan's (activation, point or bounds)".into());
    }
    let nature = net.link_of();
    let controller = |p: usize| p != crate::stnu::Network::ZERO && nature[p].is_none();
    for r in net.requirements.iter().filter(|r| controller(r.from) || controller(r.to)) {
        let kept = d.edges.iter().any(|&(f, t, w)| f == r.from && t == r.to && w <= r.weight);
        if !kept && r.from != r.to {
            return Err(format!(
                "it does not enforce the requirement {} − {} ≤ {} ({})",
                net.points[r.to], net.points[r.from], r.weight, r.origin.what
            ));
        }
    }
    Ok(())
}
