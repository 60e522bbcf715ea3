//! The CSTNU Tool's GraphML form of an STNU, read (one streaming pass of the scanner
//! of `stnu/xml.rs`) and written.
//!
//! Graph key `NetworkType` = `STNU`; node keys `x`, `y` (positions, kept out of the
//! network); edge keys `Type` (`requirement` | `contingent`) and `Value` (an
//! integer). A requirement X→Y with value w is `Y − X ≤ w`; a contingent link
//! `(A, l, u, C)` is two contingent edges, A→C with `u` and C→A with `−l`. A node
//! named `Z` is the origin (point 0); without one, `Z` is added, unconstrained.

use super::intern::{FastMap, Names};
use super::network::{Link, Network, Requirement, named};
use super::xml::{self, Scanner, Token};
use crate::diagnostic::Diagnostic;
use crate::source::{FileId, Span};
use std::borrow::Cow;

/// Does `text` look like GraphML?
pub fn is_graphml(text: &str) -> bool {
    // Every file of a run is asked this: the first 2,000 characters are looked at,
    // without copying them, only when the text starts like XML.
    if !text.trim_start().starts_with('<') {
        return false;
    }
    let end = text.char_indices().nth(2000).map_or(text.len(), |(i, _)| i);
    let head = &text[..end];
    head.trim_start().starts_with('<') && head.contains("<graphml")
}

/// The edge data the reader keeps, told by the key's `attr.name` (or its id).
#[derive(Clone, Copy, PartialEq, Eq)]
enum Field {
    Type,
    Value,
    LabeledValue,
    Other,
}

fn field_of(name: &str) -> Field {
    match name {
        "Type" => Field::Type,
        "Value" => Field::Value,
        "LabeledValue" => Field::LabeledValue,
        _ => Field::Other,
    }
}

/// An edge as written: its ends interned ([`Names`]), every string borrowed from the
/// text unless it held entity references.
struct RawEdge<'a> {
    id: Cow<'a, str>,
    from: u32,
    to: u32,
    ty: Option<Cow<'a, str>>,
    value: Option<Cow<'a, str>>,
    labeled: Option<Cow<'a, str>>,
    at: Span,
}

/// What the reader has seen so far.
struct Scan<'a> {
    /// Key ids and the field each names.
    keys: FastMap<Cow<'a, str>, Field>,
    name: Option<Cow<'a, str>>,
    /// Every node id met, as a node or as an edge's end (`Z` first).
    names: Names<'a>,
    /// The names declared by `<node>` elements, in order.
    nodes: Vec<u32>,
    edges: Vec<RawEdge<'a>>,
    /// The field of the `<data>` being read, inside an edge.
    data: Option<Field>,
    in_edge: bool,
}

impl<'a> Scan<'a> {
    /// Room for the nodes and edges a text of `bytes` bytes may hold (the CSTNU Tool
    /// writes about 120 bytes an edge, 70 a node), so that the vectors grow rarely.
    fn with_room(bytes: usize) -> Scan<'a> {
        let mut names = Names::with_capacity(bytes / 512 + 8);
        names.intern(Cow::Borrowed("Z"));
        Scan {
            keys: FastMap::default(),
            name: None,
            names,
            nodes: Vec::with_capacity(bytes / 512 + 8),
            edges: Vec::with_capacity(bytes / 128 + 8),
            data: None,
            in_edge: false,
        }
    }
}

/// Reads an STNU; errors are E0702 at the offending element. One streaming pass over
/// `text` ([`xml::Scanner`]): attribute values and data text are slices of `text`
/// (copied only when they hold entity references), node ids are interned as they
/// come, edges are resolved to points once every node is known (GraphML allows edges
/// before nodes).
pub fn read(file: FileId, text: &str) -> Result<Network, Diagnostic> {
    let mut scanner = Scanner::new(text);
    let mut scan = Scan::with_room(text.len());
    loop {
        let (token, start, end) = match scanner.next_token() {
            Ok(Some(t)) => t,
            Ok(None) => break,
            Err(e) => {
                let what = if e.in_attribute { "bad attribute" } else { "not well-formed XML" };
                let msg = format!("{what}: {}", e.message);
                return Err(bad(file, e.start as u32, e.end as u32, msg));
            }
        };
        let at = Span { file, start: start as u32, end: end as u32 };
        match token {
            Token::Start { name, .. } => scan.element(name, scanner.attributes(), at, true)?,
            Token::Empty { name, .. } => scan.element(name, scanner.attributes(), at, false)?,
            Token::Text(raw) | Token::CData(raw) if scan.in_edge && scan.data.is_some() => {
                let piece = match token {
                    Token::CData(_) => Cow::Borrowed(raw),
                    _ => xml::text_value(raw).map_err(|m| {
                        bad(file, at.start, at.end, format!("bad character data: {m}"))
                    })?,
                };
                scan.data_text(piece);
            }
            Token::End { name: "data" } => scan.data = None,
            Token::End { name: "edge" } => scan.in_edge = false,
            _ => {}
        }
    }
    build(file, scan)
}

/// The attributes of an element the reader looks at.
#[derive(Default)]
struct Picked<'a> {
    id: Option<Cow<'a, str>>,
    source: Option<Cow<'a, str>>,
    target: Option<Cow<'a, str>>,
    attr_name: Option<Cow<'a, str>>,
    key: Option<Cow<'a, str>>,
}

/// `id`, `source`, `target`, `attr.name` and `key` of a tag's attributes.
fn pick<'a>(attrs: &[(&'a str, &'a str)], at: Span) -> Result<Picked<'a>, Diagnostic> {
    let mut p = Picked::default();
    for &(key, raw) in attrs {
        let slot = match key {
            "id" => &mut p.id,
            "source" => &mut p.source,
            "target" => &mut p.target,
            "attr.name" => &mut p.attr_name,
            "key" => &mut p.key,
            _ => continue,
        };
        if slot.is_some() {
            let msg = format!("bad attribute: `{key}` is given twice");
            return Err(bad(at.file, at.start, at.end, msg));
        }
        let v = xml::attribute_value(raw)
            .map_err(|err| bad(at.file, at.start, at.end, format!("bad attribute value: {err}")))?;
        *slot = Some(v);
    }
    Ok(p)
}

impl<'a> Scan<'a> {
    fn element(
        &mut self,
        name: &str,
        attrs: &[(&'a str, &'a str)],
        at: Span,
        open: bool,
    ) -> Result<(), Diagnostic> {
        // Every element's attributes are read, so that a malformed one is told.
        let p = pick(attrs, at)?;
        let or_empty = |v: Option<Cow<'a, str>>| v.unwrap_or(Cow::Borrowed(""));
        match name {
            "key" => {
                let id = or_empty(p.id);
                let field = field_of(p.attr_name.as_deref().unwrap_or(&id));
                self.keys.insert(id, field);
            }
            "graph" if self.name.is_none() => {
                self.name = Some(or_empty(p.id)).filter(|n| !n.is_empty())
            }
            "node" => {
                let n = self.names.intern(or_empty(p.id));
                self.nodes.push(n);
            }
            "edge" => {
                let from = self.names.intern(or_empty(p.source));
                let to = self.names.intern(or_empty(p.target));
                self.edges.push(RawEdge {
                    id: or_empty(p.id),
                    from,
                    to,
                    ty: None,
                    value: None,
                    labeled: None,
                    at,
                });
                self.in_edge = open;
            }
            "data" => {
                let k = or_empty(p.key);
                let declared = self.keys.get(k.as_ref()).copied();
                self.data = Some(declared.unwrap_or_else(|| field_of(&k)));
            }
            _ => {}
        }
        Ok(())
    }

    /// A piece of a `<data>`'s text in an edge (comments split the text in pieces).
    fn data_text(&mut self, piece: Cow<'a, str>) {
        let (Some(field), Some(edge)) = (self.data, self.edges.last_mut()) else { return };
        let slot = match field {
            Field::Type => &mut edge.ty,
            Field::Value => &mut edge.value,
            Field::LabeledValue => &mut edge.labeled,
            Field::Other => return,
        };
        let piece = match piece {
            Cow::Borrowed(s) => Cow::Borrowed(s.trim()),
            Cow::Owned(s) => Cow::Owned(s.trim().to_string()),
        };
        match slot {
            None => *slot = Some(piece),
            Some(s) => s.to_mut().push_str(&piece),
        }
    }
}

fn bad(file: FileId, start: u32, end: u32, msg: String) -> Diagnostic {
    Diagnostic::error("E0702", msg).at(Span { file, start, end: end.max(start) }, "here")
}

/// A contingent edge as read: its `Value`, its case value (`LC(C):l` on `A→C`,
/// `UC(C):−u` on `C→A`, as the CSTNU Tool writes them), or both.
struct Half<'a> {
    value: Option<i64>,
    case: Option<Case<'a>>,
    at: Span,
    id: &'a str,
}

/// `LC(node):w` (`upper` false) or `UC(node):w`.
#[derive(Clone, Copy)]
struct Case<'a> {
    upper: bool,
    node: &'a str,
    weight: i64,
}

fn case_value(s: &str) -> Option<Case<'_>> {
    let upper = match s.get(..3)? {
        "LC(" => false,
        "UC(" => true,
        _ => return None,
    };
    let (node, w) = s[3..].split_once("):")?;
    Some(Case { upper, node: node.trim(), weight: w.trim().parse().ok()? })
}

fn build(file: FileId, scan: Scan) -> Result<Network, Diagnostic> {
    let mut net = Network::new(scan.name.map(Cow::into_owned).unwrap_or_default());
    // The point of each interned name: `Z` is point 0, the nodes follow in order.
    let mut point: Vec<Option<usize>> = vec![None; scan.names.names.len()];
    point[0] = Some(Network::ZERO);
    net.points.reserve(scan.nodes.len());
    for &n in &scan.nodes {
        if point[n as usize].is_none() {
            point[n as usize] = Some(net.add_point(scan.names.names[n as usize].as_ref()));
        }
    }
    net.requirements.reserve(scan.edges.len());
    let mut halves = Vec::new();
    for e in &scan.edges {
        let err = |msg: String| bad(file, e.at.start, e.at.end, msg);
        let point = |n: u32| {
            point[n as usize].ok_or_else(|| {
                let name = &scan.names.names[n as usize];
                err(format!("edge `{}` names no node `{name}`", e.id))
            })
        };
        let (from, to) = (point(e.from)?, point(e.to)?);
        let case = match e.labeled.as_deref() {
            None | Some("") => None,
            Some(s) => Some(case_value(s).ok_or_else(|| {
                err(format!(
                    "edge `{}` has LabeledValue `{s}`, not `LC(node):integer` or `UC(node):integer`",
                    e.id
                ))
            })?),
        };
        let value =
            match e.value.as_deref() {
                None if case.is_some() => None,
                v => {
                    let v = v.unwrap_or("");
                    Some(v.parse::<i64>().map_err(|_| {
                        err(format!("edge `{}` has Value `{v}`, not an integer", e.id))
                    })?)
                }
            };
        let ty = e.ty.as_deref().unwrap_or("requirement");
        if is(ty, &["requirement", "normal", "derived", "internal"]) {
            // An edge with a case value alone is a wait a check derived: implied.
            if let Some(weight) = value {
                let mut what = String::with_capacity(5 + e.id.len());
                what.push_str("edge ");
                what.push_str(&e.id);
                net.requirements.push(Requirement { from, to, weight, origin: named(what) });
            }
        } else if is(ty, &["contingent"]) {
            halves.push(((from, to), Half { value, case, at: e.at, id: &e.id }));
        } else {
            return Err(err(format!("edge `{}` has Type `{}`", e.id, ty.to_ascii_lowercase())));
        }
    }
    links(file, &halves, &mut net)?;
    net.validate().map_err(|m| Diagnostic::error("E0703", m))?;
    Ok(net)
}

fn is(ty: &str, names: &[&str]) -> bool {
    names.iter().any(|n| ty.eq_ignore_ascii_case(n))
}

/// Is `h` the `A→C` edge of its link: a non-negative Value, or a lower-case value alone?
fn forward(h: &Half) -> bool {
    match (h.value, h.case) {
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
fn links(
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
            let id = fwd.id;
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
        match h.case {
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

fn esc(s: &str) -> String {
    quick_xml::escape::escape(s).into_owned()
}

/// Writes `net` in the CSTNU Tool's GraphML (one requirement edge per ordered pair,
/// the tightest).
pub fn write(net: &Network) -> String {
    let mut out = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
         <graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\">\n\
         <key id=\"NetworkType\" for=\"graph\" attr.name=\"NetworkType\" attr.type=\"string\"><default>STNU</default></key>\n\
         <key id=\"nContingent\" for=\"graph\" attr.name=\"nContingent\" attr.type=\"int\"><default>0</default></key>\n\
         <key id=\"x\" for=\"node\" attr.name=\"x\" attr.type=\"double\"><default>0</default></key>\n\
         <key id=\"y\" for=\"node\" attr.name=\"y\" attr.type=\"double\"><default>0</default></key>\n\
         <key id=\"Type\" for=\"edge\" attr.name=\"Type\" attr.type=\"string\"><default>requirement</default></key>\n\
         <key id=\"Value\" for=\"edge\" attr.name=\"Value\" attr.type=\"int\"></key>\n",
    );
    let name = if net.name.is_empty() { "stnu" } else { &net.name };
    out += &format!("<graph edgedefault=\"directed\" id=\"{}\">\n", esc(name));
    out += "<data key=\"NetworkType\">STNU</data>\n";
    out += &format!("<data key=\"nContingent\">{}</data>\n", net.links.len());
    let ids: Vec<String> = node_ids(net);
    for (i, id) in ids.iter().enumerate() {
        out += &format!(
            "<node id=\"{}\"><data key=\"x\">{}</data><data key=\"y\">{}</data></node>\n",
            esc(id),
            100 * (i % 20),
            100 * (i / 20)
        );
    }
    let mut tight: std::collections::BTreeMap<(usize, usize), i64> = Default::default();
    for r in &net.requirements {
        let w = tight.entry((r.from, r.to)).or_insert(r.weight);
        *w = (*w).min(r.weight);
    }
    let edge = |out: &mut String, i: usize, f: usize, t: usize, ty: &str, w: i64| {
        *out += &format!(
            "<edge id=\"e{i}\" source=\"{}\" target=\"{}\"><data key=\"Type\">{ty}</data><data key=\"Value\">{w}</data></edge>\n",
            esc(&ids[f]),
            esc(&ids[t])
        );
    };
    let mut i = 0;
    for (&(f, t), &w) in &tight {
        if f != t {
            edge(&mut out, i, f, t, "requirement", w);
            i += 1;
        }
    }
    for l in &net.links {
        edge(&mut out, i, l.activation, l.contingent, "contingent", l.upper);
        edge(&mut out, i + 1, l.contingent, l.activation, "contingent", -l.lower);
        i += 2;
    }
    out + "</graph>\n</graphml>\n"
}

/// Unique node ids: `Z`, then the point names made identifier-like.
fn node_ids(net: &Network) -> Vec<String> {
    let mut seen = std::collections::HashSet::new();
    net.points
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let base: String = if i == 0 {
                "Z".into()
            } else {
                p.chars().map(|c| if c.is_alphanumeric() { c } else { '_' }).collect()
            };
            let mut id = base.clone();
            let mut k = 1;
            while !seen.insert(id.clone()) || (i > 0 && id == "Z") {
                k += 1;
                id = format!("{base}_{k}");
            }
            id
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEAD: &str = "<?xml version=\"1.0\"?><graphml><key id=\"t\" for=\"edge\" attr.name=\"Type\"/><key id=\"Value\" for=\"edge\"/><graph id=\"g\">";

    const E: &str = "<edge id=\"e\" source=\"A\" target=\"C\">";
    const F: &str = "<edge id=\"f\" source=\"C\" target=\"A\">";

    /// The link A→C as the CSTNU Tool writes it: case values (`LC(C):l` on A→C,
    /// `UC(C):−u` on C→A) and Values, each left out when empty.
    fn lv(lc: &str, fwd: &str, uc: &str, back: &str) -> String {
        let data = |k: &str, v: &str| {
            if v.is_empty() { String::new() } else { format!("<data key=\"{k}\">{v}</data>") }
        };
        let ty = "<data key=\"t\">contingent</data>";
        format!(
            "{E}{ty}{}{}</edge>{F}{ty}{}{}</edge>",
            data("LabeledValue", lc),
            data("Value", fwd),
            data("LabeledValue", uc),
            data("Value", back)
        )
    }

    fn doc(body: &str) -> String {
        format!("{HEAD}<node id=\"Z\"/><node id=\"A\"/><node id=\"C\"/>{body}</graph></graphml>")
    }

    /// Each refusal of the reader: its code, its message, and the text its label
    /// points at (empty: no label).
    #[test]
    fn every_refusal_keeps_its_code_message_and_place() {
        let cases: &[(&str, &str, &str, &str)] = &[
            (
                "<edge id=\"e\" source=\"A\" target=\"C\"><data key=\"Value\">x1</data></edge>",
                "E0702",
                "edge `e` has Value `x1`, not an integer",
                "<edge id=\"e\" source=\"A\" target=\"C\">",
            ),
            (
                "<edge id=\"e\" source=\"A\" target=\"C\"/>",
                "E0702",
                "edge `e` has Value ``, not an integer",
                "<edge id=\"e\" source=\"A\" target=\"C\"/>",
            ),
            (
                "<edge id=\"e\" source=\"A\" target=\"Q\"><data key=\"Value\">1</data></edge>",
                "E0702",
                "edge `e` names no node `Q`",
                "<edge id=\"e\" source=\"A\" target=\"Q\">",
            ),
            (
                "<edge id=\"e\" source=\"A\" target=\"C\"><data key=\"t\">odd</data><data key=\"Value\">1</data></edge>",
                "E0702",
                "edge `e` has Type `odd`",
                "<edge id=\"e\" source=\"A\" target=\"C\">",
            ),
            (
                "<edge id=\"e\" source=\"A\" target=\"C\"><data key=\"t\">contingent</data><data key=\"Value\">5</data></edge>",
                "E0702",
                "contingent edge `e` has no companion edge from its target back",
                "<edge id=\"e\" source=\"A\" target=\"C\">",
            ),
            (
                "<edge id=\"e\" source=\"A\" target=\"C\"><data key=\"t\">contingent</data><data key=\"Value\">-5</data></edge><edge id=\"f\" source=\"C\" target=\"A\"><data key=\"t\">contingent</data><data key=\"Value\">-1</data></edge>",
                "E0702",
                "a contingent edge has a negative value in both directions or no companion",
                "",
            ),
            (
                "<edge id=\"e\" source=\"A\" target=\"C\"><data key=\"t\">contingent</data><data key=\"Value\">1</data></edge><edge id=\"f\" source=\"C\" target=\"A\"><data key=\"t\">contingent</data><data key=\"Value\">-5</data></edge>",
                "E0703",
                "contingent link `contingent link e/f` has bounds [5, 1]: they need 0 ≤ l ≤ u",
                "",
            ),
            (
                "<edge id=\"e\" source=\"A\" target=\"C\" bad></edge>",
                "E0702",
                "bad attribute: attribute `bad` has no `=` and value",
                "<edge id=\"e\" source=\"A\" target=\"C\" bad>",
            ),
            (
                "<edge id=\"e&bogus;\" source=\"A\" target=\"C\"/>",
                "E0702",
                "bad attribute value: `&bogus;` is no known entity",
                "<edge id=\"e&bogus;\" source=\"A\" target=\"C\"/>",
            ),
            (
                "<edge id=\"e\" source=\"A\" target=\"C\"></node>",
                "E0702",
                "not well-formed XML: `</node>` closes `<edge>`",
                "</node>",
            ),
            (
                "<edge id=\"e\" source=\"A\" target=\"C\"><data key=\"Value\">1&bogus;</data></edge>",
                "E0702",
                "bad character data: `&bogus;` is no known entity",
                "1&bogus;",
            ),
            (
                "<graph id=\"h\" id=\"i\"/>",
                "E0702",
                "bad attribute: `id` is given twice",
                "<graph id=\"h\" id=\"i\"/>",
            ),
        ];
        let labeled = [
            (
                lv("LC(C):2", "", "UC(A):-5", ""),
                "contingent edge `f` has the case value UC(A): its link's is UC(C)",
                F,
            ),
            (
                lv("LC(C):2", "4", "UC(C):-5", ""),
                "contingent link `e/f` has two upper bounds, 4 and 5 (its Value and its case value)",
                E,
            ),
            (
                lv("LC(C):2", "", "", "-2"),
                "contingent link `e/f` has no upper bound: give a Value or a case value",
                E,
            ),
            (
                lv("LC(C)=2", "", "UC(C):-5", ""),
                "edge `e` has LabeledValue `LC(C)=2`, not `LC(node):integer` or `UC(node):integer`",
                E,
            ),
        ];
        let all = cases.iter().map(|&(b, c, m, a)| (b.to_string(), c, m, a));
        for (body, code, msg, at) in
            all.chain(labeled.into_iter().map(|(b, m, a)| (b, "E0702", m, a)))
        {
            let text = doc(&body);
            let d = read(FileId(0), &text).expect_err(&body);
            assert_eq!(d.code, code, "{body}: {}", d.message);
            assert!(d.message.starts_with(msg), "{body}: `{}`", d.message);
            let shown =
                d.labels.first().map_or("", |l| &text[l.span.start as usize..l.span.end as usize]);
            assert_eq!(shown, at, "{body}");
        }
    }

    /// What is read: keys by `attr.name` or id, Type case-insensitive and by default
    /// `requirement`, text split by comments joined, CDATA as text, entity references
    /// replaced, nodes named twice once, `Z` first.
    #[test]
    fn networks_read_as_written() {
        let text = doc(
            "<node id=\"A\"/><edge id=\"r\" source=\"A\" target=\"C\"><data key=\"Value\"> 1<!-- c -->2 </data></edge>\
             <edge id=\"n\" source=\"C\" target=\"Z\"><data key=\"t\">Normal</data><data key=\"Value\">-3</data></edge>\
             <edge id=\"k\" source=\"Z\" target=\"A\"><data key=\"t\">contingent</data><data key=\"Value\">4</data></edge>\
             <edge id=\"j\" source=\"A\" target=\"Z\"><data key=\"t\">CONTINGENT</data><data key=\"Value\">-2</data></edge>\
             <edge id=\"q&amp;\" source=\"Z\" target=\"C\"><data key=\"Value\"><![CDATA[7]]></data></edge>",
        );
        let net = read(FileId(0), &text).unwrap();
        assert_eq!(net.name, "g");
        assert_eq!(net.points, ["Z", "A", "C"]);
        let reqs: Vec<_> = net
            .requirements
            .iter()
            .map(|r| (r.from, r.to, r.weight, r.origin.what.as_str()))
            .collect();
        assert_eq!(reqs, [(1, 2, 12, "edge r"), (2, 0, -3, "edge n"), (0, 2, 7, "edge q&")]);
        let links: Vec<_> = net
            .links
            .iter()
            .map(|l| (l.activation, l.contingent, l.lower, l.upper, l.origin.what.as_str()))
            .collect();
        assert_eq!(links, [(0, 1, 2, 4, "contingent link k/j")]);
    }

    /// The CSTNU Tool's contingent links: case values alone, Values alone, both
    /// (equal), or mixed; a requirement edge with a case value alone (a wait a check
    /// derived) is left out.
    #[test]
    fn case_values_give_the_link_bounds() {
        let wait = "<edge id=\"w\" source=\"A\" target=\"Z\"><data key=\"LabeledValue\">UC(C):-3</data></edge>";
        let forms = [
            ("LC(C):2", "", "UC(C):-5", ""),
            ("", "5", "", "-2"),
            ("LC(C):2", "5", "UC(C):-5", "-2"),
            ("", "5", "UC(C):-5", "-2"),
        ];
        for (lc, fwd, uc, back) in forms {
            let text = doc(&format!("{}{wait}", lv(lc, fwd, uc, back)));
            let net = read(FileId(0), &text)
                .unwrap_or_else(|d| panic!("{lc} {fwd} {uc} {back}: {}", d.message));
            let links: Vec<_> =
                net.links.iter().map(|l| (l.activation, l.contingent, l.lower, l.upper)).collect();
            assert_eq!(links, [(1, 2, 2, 5)], "{lc} {fwd} {uc} {back}");
            assert!(net.requirements.is_empty(), "{lc} {fwd} {uc} {back}");
        }
    }
}
