//! The server's logic in process: names, completion contexts and solves, on texts
//! written here (the protocol over stdio is tested in tests/lsp.rs).

use super::analysis::{self, Analysis, Disk, Doc};
use super::index::Key;
use super::{Server, complete};
use lsp_server::{Message, Notification, Request};
use std::path::{Path, PathBuf};
use std::sync::atomic::Ordering;

struct Nothing;

impl Disk for Nothing {
    fn read(&self, _: &Path) -> Option<String> {
        None
    }
    fn ddl_files(&self, _: &Path) -> Vec<PathBuf> {
        Vec::new()
    }
}

const DOMAIN: &str = "DOMAIN D {
    TEMPORAL_MODULE tm = [0, 100], 100;
    PAR_TYPE NumericParameterType coord = [0, 10];
    RELATION NEAR(?d = [0, 5]) { REF.end -> TGT.start ?d; }
    COMP_TYPE SingletonStateVariable BaseType (At(coord), Going(coord)) {
        VALUE At(?x) [1, +INF] MEETS { Going(?y); }
        VALUE Going(?x) [5, 10] MEETS { At(?y); }
    }
    COMP_TYPE SingletonStateVariable CamType (Idle(), Shoot()) {
        VALUE Idle() [1, +INF] MEETS { Shoot(); }
        VALUE Shoot() [2, 3] MEETS { Idle(); }
    }
    COMPONENT Base {FLEXIBLE base(functional)} : BaseType;
    COMPONENT Cam {FLEXIBLE cam(functional)} : CamType;
    SYNCHRONIZE Cam.cam {
        VALUE Shoot() {
            b1 Base.base.At(?x);
            DURING [0, +INF] [0, +INF] b1;
            NEAR b1;
        }
    }
}
";

fn analyse(text: &str) -> Analysis {
    let doc = Doc { uri: "file:///t/d.ddl".parse().unwrap(), text: text.into() };
    analysis::analyse(&doc, &[], &Nothing)
}

/// The offset of the `nth` (0-based) occurrence of `needle`, plus `shift`.
fn at(text: &str, needle: &str, nth: usize, shift: usize) -> usize {
    text.match_indices(needle).nth(nth).unwrap_or_else(|| panic!("{needle} #{nth}")).0 + shift
}

#[test]
fn every_kind_of_name_goes_to_its_declaration() {
    let a = analyse(DOMAIN);
    assert!(!crate::diagnostic::has_errors(&a.diagnostics), "{:?}", a.diagnostics);
    // (a use, which occurrence, the declaration it reaches: needle and occurrence)
    let cases = [
        ("Going(?y)", 0, ("Going(coord)", 0)),
        ("At(?y)", 0, ("At(coord)", 0)),
        ("Shoot() {", 0, ("Shoot()", 0)),
        ("BaseType;", 0, ("BaseType (", 0)),
        ("Base.base.At", 0, ("Base {", 0)),
        ("base.At", 0, ("base(functional)", 0)),
        ("coord)", 0, ("coord =", 0)),
        ("b1;", 0, ("b1 Base", 0)),
        ("NEAR b1", 0, ("NEAR(", 0)),
    ];
    for (needle, nth, (decl, dn)) in cases {
        let occ = a.index.at(Analysis::DOC, at(DOMAIN, needle, nth, 1)).expect(needle);
        let found: Vec<u32> = a.index.declarations(&occ.key).map(|o| o.span.start).collect();
        assert_eq!(found, [at(DOMAIN, decl, dn, 0) as u32], "{needle} → {decl} ({:?})", occ.key);
    }
    // `Idle` of CamType is not a value of BaseType
    let idle = a.index.at(Analysis::DOC, at(DOMAIN, "Idle()", 0, 1)).unwrap();
    assert!(matches!(&idle.key, Key::Value { comp_type, .. } if comp_type == "CamType"));
}

#[test]
fn completion_offers_what_fits_the_place() {
    // (text before the cursor's word is cut at `|`, labels wanted, labels not wanted)
    let cases: [(&str, &[&str], &[&str]); 5] = [
        ("b1 Base.base.|At(?x);", &["At", "Going"], &["Idle", "DOMAIN"]),
        ("b1 Base.|base.At(?x);", &["base"], &["At"]),
        ("VALUE Idle() [1, +INF] MEETS { |Shoot(); }", &["Idle", "Shoot", "VALUE"], &["At"]),
        ("    COMPONENT Cam {", &["Base", "Cam", "COMP_TYPE"], &["At"]),
        ("            DURING [0, +INF] [0, +INF] |b1;", &["b1", "NEAR", "Base"], &["Going"]),
    ];
    for (marked, want, not) in cases {
        let plain = marked.replace('|', "");
        let offset = at(DOMAIN, &plain, 0, marked.find('|').unwrap_or(plain.len()));
        let labels: Vec<String> =
            complete::complete(&analyse(DOMAIN), offset).into_iter().map(|i| i.label).collect();
        for w in want {
            assert!(labels.iter().any(|l| l == w), "{marked}: {w} in {labels:?}");
        }
        for n in not {
            assert!(!labels.iter().any(|l| l == n), "{marked}: no {n} in {labels:?}");
        }
    }
}

#[test]
fn rename_takes_names_of_the_language_only() {
    let a = analyse(DOMAIN);
    let off = at(DOMAIN, "Going(?y)", 0, 1);
    let edit = super::actions::rename(&a, off, "Moving").unwrap();
    let edits = edit.changes.unwrap().into_values().next().unwrap();
    assert_eq!(edits.len(), 3, "the declaration, its transition and the successor");
    for bad in ["", "9lives", "a b", "?x"] {
        assert!(super::actions::rename(&a, off, bad).is_err(), "{bad:?}");
    }
}

fn note(method: &str, params: serde_json::Value) -> Message {
    Message::Notification(Notification::new(method.into(), params))
}

#[test]
fn a_change_during_a_solve_makes_it_moot_and_a_cancel_cancels_it() {
    let plan =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/stnu/not_dc.plan"))
            .unwrap();
    let domain =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/stnu/stnu.ddl"))
            .unwrap();
    let mut s = Server::new(Box::new(Nothing));
    for (uri, text) in [("file:///t/stnu.ddl", &domain), ("file:///t/p.plan", &plan)] {
        let doc =
            serde_json::json!({ "uri": uri, "languageId": "ddl", "version": 1, "text": text });
        s.handle(note("textDocument/didOpen", serde_json::json!({ "textDocument": doc })));
    }
    assert_eq!(s.flush().len(), 2);
    let params = serde_json::json!({ "command": "tgac.solve", "arguments": ["file:///t/p.plan"] });
    let req = Request::new(7.into(), "workspace/executeCommand".into(), params);
    assert!(s.handle(Message::Request(req)).is_empty(), "the answer comes later");
    assert!(s.is_solving());
    let flag = s.solving[0].cancel.clone();
    let change = serde_json::json!({
        "textDocument": { "uri": "file:///t/p.plan", "version": 2 },
        "contentChanges": [{ "text": plan.clone() + "\n" }],
    });
    let out = s.handle(note("textDocument/didChange", change));
    let [Message::Response(r)] = out.as_slice() else { panic!("{out:?}") };
    assert_eq!(
        r.error.as_ref().map(|e| e.code),
        Some(lsp_server::ErrorCode::ContentModified as i32)
    );
    assert!(!s.is_solving() && s.poll().is_empty());
    assert!(flag.load(Ordering::Relaxed), "the moot solve's thread is told to stop");
    // a solve the client cancels
    let params = serde_json::json!({ "command": "tgac.solve", "arguments": ["file:///t/p.plan"] });
    s.handle(Message::Request(Request::new(8.into(), "workspace/executeCommand".into(), params)));
    let flag = s.solving[0].cancel.clone();
    let out = s.handle(note("$/cancelRequest", serde_json::json!({ "id": 8 })));
    let [Message::Response(r)] = out.as_slice() else { panic!("{out:?}") };
    assert_eq!(
        r.error.as_ref().map(|e| e.code),
        Some(lsp_server::ErrorCode::RequestCanceled as i32)
    );
    assert!(!s.is_solving());
    assert!(flag.load(Ordering::Relaxed), "the cancelled solve's thread is told to stop");
}

/// A PLATINUm plan opened before its domain is read again, with it, once the domain
/// is opened: its timeline then goes to the domain's component.
#[test]
fn a_platinum_plan_finds_the_domain_opened_after_it() {
    let plan = "horizon = 20\nplan { timelines { Cam {\n  token 1 { Idle [1, 5] [1, 5] }\n  token 2 { Shoot [3, 8] [2, 3] }\n} } }\n";
    let mut s = Server::new(Box::new(Nothing));
    let open = |uri: &str, text: &str| {
        let doc =
            serde_json::json!({ "uri": uri, "languageId": "ddl", "version": 1, "text": text });
        note("textDocument/didOpen", serde_json::json!({ "textDocument": doc }))
    };
    let plan_uri: lsp_types::Url = "file:///t/p.plan".parse().unwrap();
    s.handle(open(plan_uri.as_str(), plan));
    s.flush();
    let a = s.analysis(&plan_uri).unwrap();
    assert!(a.hirs.is_empty() && a.index.at(Analysis::DOC, at(plan, "Cam", 0, 1)).is_none());
    s.handle(open("file:///t/d.ddl", DOMAIN));
    assert_eq!(s.flush().len(), 2, "the domain and the plan that fits it");
    let a = s.analysis(&plan_uri).unwrap();
    let occ = a.index.at(Analysis::DOC, at(plan, "Cam", 0, 1)).expect("the timeline is a use");
    assert_eq!(occ.key, Key::Component { domain: "D".into(), name: "Cam".into() });
    let value = a.index.at(Analysis::DOC, at(plan, "Shoot", 0, 1)).unwrap();
    let decl = a.index.declarations(&value.key).next().expect("declared in the domain");
    assert_eq!(decl.span.file, crate::source::FileId(1));
    assert!(!crate::diagnostic::has_errors(&a.diagnostics), "{:?}", a.diagnostics);
}

#[test]
fn a_platinum_plan_gets_the_resource_tokens_its_synchronizations_imply() {
    let domain = include_str!("../../tests/planner/two_arms.ddl");
    let dir = "file:///t/";
    let cases = [
        (include_str!("../../tests/planner/two_arms_overlap.plan"), &["N0334", "E0332"][..]),
        (include_str!("../../tests/planner/two_arms_ordered.plan"), &["N0334"][..]),
    ];
    for (plan, codes) in cases {
        let doc = Doc { uri: format!("{dir}p.plan").parse().unwrap(), text: plan.into() };
        let ddl = Doc { uri: format!("{dir}d.ddl").parse().unwrap(), text: domain.into() };
        let a = analysis::analyse(&doc, &[ddl], &Nothing);
        let found: Vec<&str> = a.diagnostics.iter().map(|d| d.code.as_str()).collect();
        assert_eq!(found, codes, "{:?}", a.diagnostics);
        assert_eq!(a.plans[0].plan.resources.len(), 1, "the derived timeline is the plan's");
    }
}
