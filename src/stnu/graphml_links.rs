//! The contingent links of a GraphML STNU: its contingent edges (each with its
//! `Value`, its case value `LC(C):l` or `UC(C):−u`, or both, as the CSTNU Tool
//! writes them) paired into links `(A, l, u, C)`, with E0702 for an edge without its
//! companion or with bounds that disagree.

use super::intern::FastMap;
use super::network::{Link, Network, named};
use crate::diagnostic::Diagnostic;
use crate::source::{FileId, Span};
use std::borrow::Cow;

/// E0702 at `start..end` of `file`.
pub(super) fn bad(file: FileId, start: u32, end: u32, msg: String) -> Diagnostic {
    Diagnostic::error("E0702", msg).at(Span { file, start, end: end.max(start) }, "here")
}

/// A contingent edge as read: its `Value`, its case value (`LC(C):l` on `A→C`,
/// `UC(C):−u` on `C→A`, as the CSTNU Tool writes them), or both.
pub(super) struct Half<'a> {
    pub(super) value: Option<i64>,
    pub(super) case: Option<Case<'a>>,
    pub(super) at: Span,
    pub(super) id: Cow<'a, str>,
}

/// `LC(node):w` (`upper` false) or `UC(node):w`.
#[derive(Clone)]
pub(super) struct Case<'a> {
    pub(super) upper: bool,
    pub(super) node: Cow<'a, str>,
    pub(super) weight: i64,
}

fn case_value(s: &str) -> Option<Case<'_>> {
    let upper = match s.get(..3)? {
        "LC(" => false,
        "UC(" => true,
        _ => return None,
    };
    let (node, w) = s[3..].split_once("):")?;
    Some(Case { upper, node: Cow::Borrowed(node.trim()), weight: w.trim().parse().ok()? })
}

/// [`case_value`] of a value borrowed from the text, or of one copied.
pub(super) fn case_of<'a>(s: &Cow<'a, str>) -> Option<Case<'a>> {
    match s {
        Cow::Borrowed(b) => case_value(b),
        Cow::Owned(o) => case_value(o).map(|c| Case { node: Cow::Owned(c.node.into_owned()), ..c }),
    }
}

/// Is `h` the `A→C` edge of its link: a non-negative Value, or a lower-case value alone?
fn forward(h: &Half) -> bool {
    match (h.value, &h.case) {
        (Some(w), _) => w >= 0,
        (None, Some(c)) => !c.upper,
        (None, None) => false,
    }
}

/// The contingent links: each `A→C` edge with its companion `C→A` (of two contingent
/// edges between the same points in the same direction, the later counts), in the
/// order of the file; the upper bound is the Value of `A→C` or minus the `UC(C)`
/// value of `C→A`, the lower bound minus the Value of `C→A` or the `LC(C)` value of
/// `A→C` (equal when both are given).
pub(super) fn links(
    file: FileId,
    halves: &[((usize, usize), Half)],
    net: &mut Network,
) -> Result<(), Diagnostic> {
    let mut last: FastMap<(usize, usize), usize> = FastMap::default();
    for (i, (ends, _)) in halves.iter().enumerate() {
        last.insert(*ends, i);
    }
    for (i, &((a, c), ref fwd)) in halves.iter().enumerate() {
        if last[&(a, c)] != i || !forward(fwd) {
            continue;
        }
        let err = |at: Span, msg: String| bad(file, at.start, at.end, msg);
        let Some(back) = last.get(&(c, a)).map(|&j| &halves[j].1) else {
            let id = &fwd.id;
            return Err(err(
                fwd.at,
                format!("contingent edge `{id}` has no companion edge from its target back"),
            ));
        };
        let (upper, lower) = bounds(fwd, back, &net.points[c]).map_err(|(at, m)| err(at, m))?;
        net.links.push(Link {
            activation: a,
            contingent: c,
            lower,
            upper,
            origin: named(format!("contingent link {}/{}", fwd.id, back.id)),
        });
    }
    if last.len() != 2 * net.links.len() {
        return Err(Diagnostic::error(
            "E0702",
            "a contingent edge has a negative value in both directions or no companion",
        ));
    }
    Ok(())
}

/// `(upper, lower)` of the link `fwd` (`A→C`) and `back` (`C→A`) write, `c` naming C.
fn bounds(fwd: &Half, back: &Half, c: &str) -> Result<(i64, i64), (Span, String)> {
    let case = |h: &Half, upper: bool| -> Result<Option<i64>, (Span, String)> {
        match &h.case {
            None => Ok(None),
            Some(k) if k.upper == upper && k.node == c => Ok(Some(k.weight)),
            Some(k) => {
                let want = if upper { "UC" } else { "LC" };
                let got = if k.upper { "UC" } else { "LC" };
                Err((
                    h.at,
                    format!(
                        "contingent edge `{}` has the case value {got}({}): its link's is {want}({c})",
                        h.id, k.node
                    ),
                ))
            }
        }
    };
    let one = |a: Option<i64>, b: Option<i64>, what: &str| match (a, b) {
        (Some(x), Some(y)) if x != y => Err((
            fwd.at,
            format!(
                "contingent link `{}/{}` has two {what} bounds, {x} and {y} (its Value and its case value)",
                fwd.id, back.id
            ),
        )),
        (Some(x), _) | (None, Some(x)) => Ok(x),
        (None, None) => Err((
            fwd.at,
            format!(
                "contingent link `{}/{}` has no {what} bound: give a Value or a case value",
                fwd.id, back.id
            ),
        )),
    };
    let upper = one(fwd.value, case(back, true)?.map(|w| -w), "upper")?;
    let lower = one(back.value.map(|w| -w), case(fwd, false)?, "lower")?;
    Ok((upper, lower))
}
