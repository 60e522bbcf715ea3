//! The CSTNU Tool's GraphML form of an STNU, read (one streaming pass of the scanner
//! of `stnu/xml.rs`) and written.
//!
//! Graph key `NetworkType` = `STNU`; node keys `x`, `y` (positions, kept out of the
//! network); edge keys `Type` (`requirement` | `contingent`) and `Value` (an
//! integer). A requirement X→Y with value w is `Y − X ≤ w`; a contingent link
//! `(A, l, u, C)` is two contingent edges, A→C with `u` and C→A with `−l`. A node
//! named `Z` is the origin (point 0); without one, `Z` is added, unconstrained.

use super::graphml_links::{Case, Half, bad, case_of, links};
use super::intern::{FastMap, Names};
use super::network::{Network, Requirement, named};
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

/// The edge being read: its start tag's attributes and the data met so far inside it,
/// every string borrowed from the text unless it held entity references. It is made
/// into a requirement (or a half of a contingent link) at its end tag, so that no
/// edge is kept as written.
struct Pending<'a> {
    /// Its number among the file's edges, for the order of the errors.
    ordinal: usize,
    id: Cow<'a, str>,
    from: u32,
    to: u32,
    ty: Option<Cow<'a, str>>,
    value: Option<Cow<'a, str>>,
    labeled: Option<Cow<'a, str>>,
    at: Span,
}

/// An edge one of whose ends no `<node>` had declared when it was read (GraphML
/// allows edges before nodes): resolved at the end of the file.
struct Unresolved<'a> {
    ordinal: usize,
    id: Cow<'a, str>,
    from: u32,
    to: u32,
    at: Span,
    /// The requirement made of it, whose points are filled in then.
    requirement: Option<usize>,
}

/// What the reader has seen so far: the network, built as the elements come.
struct Scan<'a> {
    file: FileId,
    /// Key ids and the field each names.
    keys: FastMap<Cow<'a, str>, Field>,
    name: Option<Cow<'a, str>>,
    /// Every node id met, as a node or as an edge's end (`Z` first).
    names: Names<'a>,
    /// The point of each interned name, once a `<node>` declared it (`Z`: point 0).
    point: Vec<Option<usize>>,
    net: Network,
    /// The edge being read, and how many edges were met.
    edge: Option<Pending<'a>>,
    edges: usize,
    unresolved: Vec<Unresolved<'a>>,
    /// The contingent edges, their ends as interned names.
    halves: Vec<((u32, u32), Half<'a>)>,
    /// The first edge that cannot be read, and why (told once the file is read
    /// through, unless an earlier edge names no node).
    failed: Option<(usize, Diagnostic)>,
    /// The field of the `<data>` being read, inside an edge.
    data: Option<Field>,
    in_edge: bool,
}

impl<'a> Scan<'a> {
    /// Room for the nodes and edges a text of `bytes` bytes may hold (the CSTNU Tool
    /// writes about 120 bytes an edge, 70 a node), so that the vectors grow rarely.
    fn with_room(file: FileId, bytes: usize) -> Scan<'a> {
        let nodes = bytes / 512 + 8;
        let mut names = Names::with_capacity(nodes);
        names.intern(Cow::Borrowed("Z"));
        let mut point = Vec::with_capacity(nodes);
        point.push(Some(Network::ZERO));
        let mut net = Network::new("");
        net.points.reserve(nodes);
        net.requirements.reserve(bytes / 128 + 8);
        Scan {
            file,
            keys: FastMap::default(),
            name: None,
            names,
            point,
            net,
            edge: None,
            edges: 0,
            unresolved: Vec::new(),
            halves: Vec::new(),
            failed: None,
            data: None,
            in_edge: false,
        }
    }
}

/// Reads an STNU; errors are E0702 at the offending element. One streaming pass over
/// `text` ([`xml::Scanner`]): attribute values and data text are slices of `text`
/// (copied only when they hold entity references), node ids are interned as they
/// come, and each edge becomes a requirement of the network at its end tag; an edge
/// whose end is declared later (GraphML allows edges before nodes) is resolved to
/// its points at the end.
pub fn read(file: FileId, text: &str) -> Result<Network, Diagnostic> {
    let mut scanner = Scanner::new(text);
    let mut scan = Scan::with_room(file, text.len());
    loop {
        // White space between tags is looked at only inside an edge's data.
        scanner.skip_blank = !(scan.in_edge && scan.data.is_some());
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
            Token::End { name: "edge" } => {
                scan.in_edge = false;
                scan.end_edge();
            }
            _ => {}
        }
    }
    scan.build()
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
                let n = self.intern(or_empty(p.id)) as usize;
                if self.point[n].is_none() {
                    self.point[n] = Some(self.net.add_point(self.names.names[n].as_ref()));
                }
            }
            "edge" => {
                self.end_edge();
                let from = self.intern(or_empty(p.source));
                let to = self.intern(or_empty(p.target));
                let id = or_empty(p.id);
                let ordinal = self.edges;
                self.edges += 1;
                let (ty, value, labeled) = (None, None, None);
                self.edge = Some(Pending { ordinal, id, from, to, ty, value, labeled, at });
                self.in_edge = open;
                if !open {
                    self.end_edge();
                }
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

    /// The number of `name`, with room for its point.
    fn intern(&mut self, name: Cow<'a, str>) -> u32 {
        let n = self.names.intern(name);
        if n as usize == self.point.len() {
            self.point.push(None);
        }
        n
    }

    /// A piece of a `<data>`'s text in an edge (comments split the text in pieces).
    fn data_text(&mut self, piece: Cow<'a, str>) {
        let (Some(field), Some(edge)) = (self.data, self.edge.as_mut()) else { return };
        let slot = match field {
            Field::Type => &mut edge.ty,
            Field::Value => &mut edge.value,
            Field::LabeledValue => &mut edge.labeled,
            Field::Other => return,
        };
        let piece = match piece {
            Cow::Borrowed(s) => Cow::Borrowed(trim(s)),
            Cow::Owned(s) => Cow::Owned(trim(&s).to_string()),
        };
        match slot {
            None => *slot = Some(piece),
            Some(s) => s.to_mut().push_str(&piece),
        }
    }

    /// The edge being read, made into a requirement or a half of a link (nothing
    /// once an edge could not be read: a later one cannot tell an earlier error).
    fn end_edge(&mut self) {
        let Some(e) = self.edge.take() else { return };
        if self.failed.is_some() {
            return;
        }
        let ends = self.point[e.from as usize].zip(self.point[e.to as usize]);
        let class = classify(&e);
        let mut requirement = None;
        match class {
            Err(msg) => {
                let d = bad(self.file, e.at.start, e.at.end, msg);
                self.failed = Some((e.ordinal, d));
            }
            Ok(Class::Requirement(weight)) => {
                let mut what = String::with_capacity(5 + e.id.len());
                what.push_str("edge ");
                what.push_str(&e.id);
                let (from, to) = ends.unwrap_or((Network::ZERO, Network::ZERO));
                requirement = Some(self.net.requirements.len());
                let origin = named(what);
                self.net.requirements.push(Requirement { from, to, weight, origin });
            }
            // An edge with a case value alone is a wait a check derived: implied.
            Ok(Class::Wait) => {}
            Ok(Class::Contingent(value, case)) => {
                let half = Half { value, case, at: e.at, id: e.id.clone() };
                self.halves.push(((e.from, e.to), half));
            }
        }
        if ends.is_none() {
            let Pending { ordinal, id, from, to, at, .. } = e;
            self.unresolved.push(Unresolved { ordinal, id, from, to, at, requirement });
        }
    }

    /// The network, once the file is read through: the edges whose ends came later
    /// resolved, the first edge that could not be read told, the links paired.
    fn build(mut self) -> Result<Network, Diagnostic> {
        self.end_edge();
        let file = self.file;
        let last = self.failed.as_ref().map_or(usize::MAX, |(ordinal, _)| *ordinal);
        for u in self.unresolved.iter().take_while(|u| u.ordinal <= last) {
            let point = |n: u32| {
                self.point[n as usize].ok_or_else(|| {
                    let name = &self.names.names[n as usize];
                    let msg = format!("edge `{}` names no node `{name}`", u.id);
                    bad(file, u.at.start, u.at.end, msg)
                })
            };
            let (from, to) = (point(u.from)?, point(u.to)?);
            if let Some(r) = u.requirement {
                (self.net.requirements[r].from, self.net.requirements[r].to) = (from, to);
            }
        }
        if let Some((_, d)) = self.failed {
            return Err(d);
        }
        let mut net = self.net;
        net.name = self.name.map(Cow::into_owned).unwrap_or_default();
        let point = &self.point;
        let halves: Vec<((usize, usize), Half)> = self
            .halves
            .into_iter()
            .filter_map(|((f, t), h)| Some(((point[f as usize]?, point[t as usize]?), h)))
            .collect();
        links(file, &halves, &mut net)?;
        net.validate().map_err(|m| Diagnostic::error("E0703", m))?;
        Ok(net)
    }
}

/// `s` without white space around it (most data text has none: then it is not
/// searched).
fn trim(s: &str) -> &str {
    match (s.as_bytes().first(), s.as_bytes().last()) {
        (Some(a), Some(b)) if a.is_ascii_graphic() && b.is_ascii_graphic() => s,
        _ => s.trim(),
    }
}

/// What an edge is, once read.
enum Class<'a> {
    /// A requirement edge with its Value.
    Requirement(i64),
    /// A requirement edge with a case value alone.
    Wait,
    /// A contingent edge: its Value, its case value, or both.
    Contingent(Option<i64>, Option<Case<'a>>),
}

/// The class of edge `e`, or why it is none (its LabeledValue, then its Value, then
/// its Type).
fn classify<'a>(e: &Pending<'a>) -> Result<Class<'a>, String> {
    let case = match &e.labeled {
        None => None,
        Some(s) if s.is_empty() => None,
        Some(s) => Some(case_of(s).ok_or_else(|| {
            format!(
                "edge `{}` has LabeledValue `{s}`, not `LC(node):integer` or `UC(node):integer`",
                e.id
            )
        })?),
    };
    let value = match e.value.as_deref() {
        None if case.is_some() => None,
        v => {
            let v = v.unwrap_or("");
            Some(
                v.parse::<i64>()
                    .map_err(|_| format!("edge `{}` has Value `{v}`, not an integer", e.id))?,
            )
        }
    };
    let ty = e.ty.as_deref().unwrap_or("requirement");
    if is(ty, &["requirement", "normal", "derived", "internal"]) {
        Ok(value.map_or(Class::Wait, Class::Requirement))
    } else if is(ty, &["contingent"]) {
        Ok(Class::Contingent(value, case))
    } else {
        Err(format!("edge `{}` has Type `{}`", e.id, ty.to_ascii_lowercase()))
    }
}

fn is(ty: &str, names: &[&str]) -> bool {
    // As written, most often; else in another case.
    names.contains(&ty) || names.iter().any(|n| ty.eq_ignore_ascii_case(n))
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
                "<edge id=\"a\" source=\"A\" target=\"Q\"><data key=\"Value\">1</data></edge><edge id=\"b\" source=\"A\" target=\"C\"><data key=\"Value\">x</data></edge>",
                "E0702",
                "edge `a` names no node `Q`",
                "<edge id=\"a\" source=\"A\" target=\"Q\">",
            ),
            (
                "<edge id=\"b\" source=\"A\" target=\"C\"><data key=\"Value\">x</data></edge><edge id=\"a\" source=\"A\" target=\"Q\"><data key=\"Value\">1</data></edge>",
                "E0702",
                "edge `b` has Value `x`, not an integer",
                "<edge id=\"b\" source=\"A\" target=\"C\">",
            ),
            (
                "<edge id=\"b\" source=\"A\" target=\"Q\"><data key=\"Value\">x</data></edge>",
                "E0702",
                "edge `b` names no node `Q`",
                "<edge id=\"b\" source=\"A\" target=\"Q\">",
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

    /// GraphML allows edges before the nodes they join: they are resolved at the end,
    /// in the file's order among the others.
    #[test]
    fn edges_may_come_before_their_nodes() {
        let text = format!(
            "{HEAD}<node id=\"A\"/><edge id=\"r\" source=\"A\" target=\"D\"><data key=\"Value\">5</data></edge>\
             <edge id=\"s\" source=\"Z\" target=\"A\"><data key=\"Value\">1</data></edge>\
             <edge id=\"k\" source=\"D\" target=\"C\"><data key=\"t\">contingent</data><data key=\"LabeledValue\">LC(C&#x29;:2</data></edge>\
             <edge id=\"j\" source=\"C\" target=\"D\"><data key=\"t\">contingent</data><data key=\"Value\">-2</data><data key=\"LabeledValue\">UC(C):-4</data></edge>\
             <node id=\"C\"/><node id=\"D\"/></graph></graphml>"
        );
        let net = read(FileId(0), &text).unwrap_or_else(|d| panic!("{}", d.message));
        assert_eq!(net.points, ["Z", "A", "C", "D"]);
        let reqs: Vec<_> = net.requirements.iter().map(|r| (r.from, r.to, r.weight)).collect();
        assert_eq!(reqs, [(1, 3, 5), (0, 1, 1)]);
        let links: Vec<_> =
            net.links.iter().map(|l| (l.activation, l.contingent, l.lower, l.upper)).collect();
        assert_eq!(links, [(3, 2, 2, 4)]);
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
