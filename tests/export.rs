//! The exporters: golden snapshots of XML, XTA and JSON for the STNU pair and a small
//! rover plan; every XML well formed with all references resolved; JSON read back.

mod builders;
#[path = "support/headed.rs"]
mod headed;

use builders::*;
use quick_xml::events::Event;
use std::collections::{HashMap, HashSet};
use tgac::export::{self, Format};
use tgac::ta::lower::{self, Options};
use tgac::ta::*;

fn networks() -> Vec<(&'static str, Network)> {
    let lower = |d: &tgac::ir::Domain, p: &tgac::ir::Plan| {
        let (net, diags) = lower::lower(Some(d), p, &Options::default());
        assert!(!tgac::diagnostic::has_errors(&diags), "{diags:#?}");
        net.expect("network")
    };
    vec![
        ("stnu_dc", lower(&stnu_domain(), &stnu_plan("dc", 2))),
        ("stnu_not_dc", lower(&stnu_domain(), &stnu_plan("not_dc", 1))),
        ("rover_1p1w", lower(&rover::rover_domain(), &rover::rover_plan(1, 1))),
    ]
}

#[test]
fn snapshots() {
    for (name, net) in networks() {
        insta::assert_snapshot!(format!("{name}.xml"), export::xml::write(&net));
        insta::assert_snapshot!(format!("{name}.xta"), export::xta::write(&net));
        insta::assert_snapshot!(format!("{name}.json"), export::json::write(&net));
        insta::assert_snapshot!(format!("{name}.q"), export::query::write(&net));
    }
}

/// Names declared in the `<declaration>` text.
fn declared(decl: &str) -> HashSet<String> {
    let mut names = HashSet::new();
    for line in decl.lines() {
        let line = line.trim().trim_end_matches(';');
        let body = line.split_once('=').map_or(line, |(l, _)| l);
        let mut words: Vec<&str> = body.split([' ', ',']).filter(|w| !w.is_empty()).collect();
        match words.first().copied() {
            Some("clock") | Some("chan") => names.extend(words.drain(1..).map(String::from)),
            Some("broadcast") => names.extend(words.drain(2..).map(String::from)),
            Some(_) => names.extend(words.last().map(|w| w.to_string())),
            None => {}
        }
    }
    names
}

fn identifiers(s: &str) -> impl Iterator<Item = &str> {
    s.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == '.'))
        .filter(|w| w.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_'))
}

/// Parses the XML with quick-xml and checks: every `<init>`, `<source>` and
/// `<target>` ref names a location of its template, `<init>` comes after the
/// locations, `<urgent/>`/`<committed/>` after name and labels, no strict invariant,
/// and every identifier in labels is declared (or is a template.location in queries).
fn check_xml(xml: &str) {
    assert!(xml.contains("<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.1//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_1.dtd'>"));
    let mut r = quick_xml::Reader::from_str(xml);
    let mut stack: Vec<String> = Vec::new();
    let mut text = String::new();
    let mut decl = HashSet::new();
    let mut templates: HashMap<String, HashSet<String>> = HashMap::new();
    let (mut ids, mut refs, mut labels, mut formulas) =
        (HashSet::new(), Vec::new(), Vec::new(), Vec::new());
    let mut template = String::new();
    let mut seen_init = false;
    let mut after_kind_in_location = false;
    let mut label_kind = String::new();
    loop {
        match r.read_event().expect("well-formed XML") {
            Event::Eof => break,
            ev @ (Event::Start(_) | Event::Empty(_)) => {
                let (Event::Start(e) | Event::Empty(e)) = &ev else { unreachable!() };
                let name = AsRef::<str>::as_ref(&e.name()).to_string();
                let attr = |k: &str| {
                    e.attributes().flatten().find(|a| AsRef::<str>::as_ref(&a.key) == k).map(|a| {
                        a.normalized_value(quick_xml::XmlVersion::Explicit1_0).unwrap().into_owned()
                    })
                };
                match name.as_str() {
                    "template" => {
                        template.clear();
                        seen_init = false;
                    }
                    "location" => {
                        assert!(!seen_init, "<location> after <init>");
                        ids.insert(attr("id").expect("id"));
                        after_kind_in_location = false;
                    }
                    "init" => {
                        seen_init = true;
                        refs.push(attr("ref").expect("ref"));
                    }
                    "source" | "target" => refs.push(attr("ref").expect("ref")),
                    "urgent" | "committed" => after_kind_in_location = true,
                    "label" | "name" => {
                        assert!(!after_kind_in_location, "<{name}> after <urgent/>/<committed/>");
                        label_kind = attr("kind").unwrap_or_default();
                    }
                    "transition" => {
                        if let Some(c) = attr("controllable") {
                            assert_eq!(c, "false");
                        }
                    }
                    _ => {}
                }
                if matches!(ev, Event::Start(_)) {
                    stack.push(name);
                    text.clear();
                }
            }
            Event::Text(t) => text.push_str(&t.xml10_content()),
            Event::GeneralRef(g) => text.push_str(match &*g {
                "lt" => "<",
                "gt" => ">",
                "amp" => "&",
                "quot" => "\"",
                "apos" => "'",
                other => panic!("unknown entity {other}"),
            }),
            Event::End(e) => {
                let name = AsRef::<str>::as_ref(&e.name()).to_string();
                let parent = stack.iter().rev().nth(1).cloned().unwrap_or_default();
                match (name.as_str(), parent.as_str()) {
                    ("declaration", "nta") => decl = declared(&text),
                    ("name", "template") => {
                        template = text.trim().to_string();
                        templates.entry(template.clone()).or_default();
                    }
                    ("name", "location") => {
                        templates
                            .get_mut(&template)
                            .expect("template")
                            .insert(text.trim().to_string());
                    }
                    ("label", _) => {
                        if label_kind == "invariant" {
                            assert!(
                                !text.contains('<') || text.contains("<="),
                                "strict invariant: {text}"
                            );
                        }
                        labels.push(text.clone());
                    }
                    ("formula", _) => formulas.push(text.clone()),
                    _ => {}
                }
                stack.pop();
            }
            _ => {}
        }
    }
    let _ = refs.iter().map(|r| assert!(ids.contains(r), "dangling ref {r}")).count();
    for l in &labels {
        for w in identifiers(l) {
            assert!(
                decl.contains(w) || w == "true" || w == "false",
                "`{w}` in `{l}` is not declared"
            );
        }
    }
    for f in &formulas {
        for w in identifiers(f.trim_start_matches("control:")) {
            if let Some((t, loc)) = w.split_once('.') {
                assert!(templates.get(t).is_some_and(|ls| ls.contains(loc)), "`{w}` in query");
            } else {
                assert!(
                    decl.contains(w) || ["A", "U", "W", "true", "false"].contains(&w),
                    "`{w}` in query"
                );
            }
        }
    }
}

#[test]
fn xml_is_well_formed_and_references_resolve() {
    for (name, net) in networks() {
        let xml = export::xml::write(&net);
        check_xml(&xml);
        assert!(xml.contains("controllable=\"false\""), "{name} has nature's edges");
        assert!(xml.contains("&lt;") || xml.contains("&gt;"), "{name}: comparisons escaped");
    }
}

#[test]
fn plan2tiga_xml_is_well_formed_too() {
    let opts = Options { encoding: lower::Encoding::Plan2tiga, ..Options::default() };
    for stem in ["nonDC", "observation", "simple-non-alloc"] {
        let (net, _) = lower::lower(None, &platinum_mirror(stem).unwrap(), &opts);
        check_xml(&export::xml::write(&net.unwrap()));
    }
}

#[test]
fn json_round_trips_and_is_checked() {
    for (_, net) in networks() {
        let back = export::read_json(&export::json::write(&net)).expect("reads back");
        assert_eq!(back, net);
    }
    let err = export::read_json("{ \"name\": 3 }").unwrap_err();
    assert_eq!(err.code, "E0511");
    let (_, mut net) = networks().remove(0);
    net.automata[0].edges[0].target = 99;
    net.automata[1].locations[0].invariant.push(UpperBound { clock: 42, minus: None, bound: 1 });
    let err = export::read_json(&export::json::write(&net)).unwrap_err();
    assert_eq!(err.code, "E0510");
    assert!(!err.notes.is_empty(), "both problems reported: {err:?}");
}

#[test]
fn every_format_writes_and_dot_marks_nature() {
    let (_, net) = networks().remove(0);
    for f in Format::ALL {
        assert!(!f.write(&net).is_empty());
        assert_eq!(Format::parse(f.extension()), Some(f));
    }
    let dot = export::dot::write(&net);
    assert!(
        dot.starts_with("digraph") && dot.contains("style=dashed") && dot.contains("doublecircle"),
        "{dot}"
    );
    assert_eq!(Format::parse("svg"), None);
}

#[test]
fn tgac_build_writes_every_format() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let out = std::env::temp_dir().join(format!("tgac-build-{}", std::process::id()));
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_tgac"))
        .current_dir(root)
        .args(["build", "examples/stnu/stnu.ddl", "examples/stnu/dc.plan", "-o"])
        .arg(&out)
        .args(["--emit", "xml,q,xta,dot,json", "--stats"])
        .output()
        .expect("runs");
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let stats = String::from_utf8_lossy(&run.stdout);
    assert!(stats.starts_with("automata ") && stats.contains(" xml_bytes "), "{stats}");
    for ext in ["xml", "q", "xta", "dot", "json"] {
        assert!(out.join(format!("dc.{ext}")).exists(), "dc.{ext}");
    }
    check_xml(&std::fs::read_to_string(out.join("dc.xml")).unwrap());
    let net = export::read_json(&std::fs::read_to_string(out.join("dc.json")).unwrap()).unwrap();
    let bytes = std::fs::metadata(out.join("dc.xml")).unwrap().len();
    assert!(stats.trim_end().ends_with(&format!("xml_bytes {bytes}")), "{stats}");
    assert_eq!(net.stats().clocks, 3);
    std::fs::remove_dir_all(&out).unwrap();
}

/// The resource observer's networks (docs/resources.md): every `tests/planner/*.tplan`
/// with a line `// zones: VERDICT`, written as UPPAAL-TIGA XML by `tgac build` in both
/// encodings, is well formed with its references resolved and declares its counters,
/// and `tgac solve` on the XML and its query gives the same verdict.
#[test]
fn resource_observer_xml_is_well_formed_and_solves_alike() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = root.join("tests/planner");
    let tgac = |args: &[&std::ffi::OsStr]| {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_tgac")).args(args).output().unwrap();
        (o.status.code(), String::from_utf8_lossy(&o.stdout).into_owned())
    };
    let mut n = 0;
    for file in headed::Headed::all(&dir) {
        let Some(verdict) = file.header("zones") else { continue };
        let (dom, path) = (file.domain(), &file.path);
        for encoding in ["paper", "plan2tiga"] {
            let out =
                std::env::temp_dir().join(format!("tgac-observer-{}-{}", std::process::id(), n));
            let (rc, _) = tgac(&[
                "build".as_ref(),
                dom.as_os_str(),
                path.as_os_str(),
                "-o".as_ref(),
                out.as_os_str(),
                "--emit".as_ref(),
                "xml,q".as_ref(),
                "--encoding".as_ref(),
                encoding.as_ref(),
                "-q".as_ref(),
            ]);
            let what = format!("{} ({encoding})", path.display());
            assert_eq!(rc, Some(0), "{what}");
            let xml_path = std::fs::read_dir(&out)
                .unwrap()
                .map(|e| e.unwrap().path())
                .find(|p| p.extension().is_some_and(|x| x == "xml"))
                .unwrap();
            let xml = std::fs::read_to_string(&xml_path).unwrap();
            check_xml(&xml);
            assert!(xml.contains("use_") || xml.contains("low_"), "{what}: counters");
            assert!(xml.contains("res_clock &gt; 0"), "{what}: the observer's check");
            let (_, said) = tgac(&["solve".as_ref(), xml_path.as_os_str()]);
            let satisfied = said.contains("Property is satisfied");
            assert_eq!(satisfied, verdict == "controllable", "{what}: {said}");
            std::fs::remove_dir_all(&out).ok();
            n += 1;
        }
    }
    assert!(n >= 14, "{n} models");
}
