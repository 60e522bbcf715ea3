//! Plans: PLATINUm plan text read and written, the checks, the temporal network.
//!
//! - every `tests/plans/*.plan` is read and checked; its expected diagnostics are
//!   written in it as `# error: E0306` / `# warning: W0324` comments on the offending
//!   line (several codes separated by commas); a `# domain: NAME` line picks one of the
//!   hand-made domains below (else the plan is checked without a domain);
//! - every plan of the corpus (`TGAC_CORPUS`) is read, round-tripped and checked;
//! - snapshots of rendered diagnostics and of the PLAN unit writer.

mod support;

use std::path::{Path, PathBuf};
use tgac::diagnostic::{Diagnostic, render_terminal};
use tgac::ir::stn::Stn;
use tgac::ir::{
    DefBound, DefPoint, Domain, End, Interval, Plan, Primitive, RelationDef, RelationLibrary, Side,
    StateVar, Value,
};
use tgac::plan;
use tgac::source::FileId;
use tgac::source::{Origin, SourceMap};

// ---------------------------------------------------------------- helpers

/// A small DDL-style relation library, as the front end's standard library will give.
fn library() -> RelationLibrary {
    use DefBound::{Fixed, Param};
    let rs = DefPoint::Point(Side::Reference, End::Start);
    let re = DefPoint::Point(Side::Reference, End::End);
    let ts = DefPoint::Point(Side::Target, End::Start);
    let te = DefPoint::Point(Side::Target, End::End);
    let p = |from, to, bound| Primitive { from, to, bound };
    let d = |name: &str, params: usize, with_time: bool, primitives: Vec<Primitive>| RelationDef {
        name: name.into(),
        params,
        defaults: vec![if with_time { Interval::exactly(0) } else { Interval::ANY_NONNEG }; params],
        with_time,
        primitives,
        origin: Origin::generated("test library"),
    };
    let mut lib = RelationLibrary::default();
    for def in [
        d("MEETS", 0, false, vec![p(re, ts, Fixed(Interval::exactly(0)))]),
        d("BEFORE", 1, false, vec![p(re, ts, Param(0))]),
        d("CONTAINS", 2, false, vec![p(rs, ts, Param(0)), p(te, re, Param(1))]),
        d("DURING", 2, false, vec![p(ts, rs, Param(0)), p(re, te, Param(1))]),
        d("START-START", 1, false, vec![p(rs, ts, Param(0))]),
        d("END-END", 1, false, vec![p(re, te, Param(0))]),
        d("STARTS-AT", 1, true, vec![p(DefPoint::Zero, rs, Param(0))]),
    ] {
        lib.define(def);
    }
    lib
}

fn value(name: &str, params: usize, duration: (i64, Option<i64>), controllable: bool) -> Value {
    Value {
        name: name.into(),
        params: vec!["p".into(); params],
        duration: Interval::new(duration.0, duration.1),
        controllable,
        successors: Vec::new(),
        origin: Origin::generated(name),
    }
}

/// A state variable; `next` lists each value's successors by name.
fn sv(
    component: &str,
    timeline: &str,
    external: bool,
    values: Vec<Value>,
    next: &[(&str, &[&str])],
) -> StateVar {
    let mut values = values;
    for (from, tos) in next {
        let succ: Vec<usize> =
            tos.iter().map(|t| values.iter().position(|v| v.name == *t).unwrap()).collect();
        values.iter_mut().find(|v| v.name == *from).unwrap().successors = succ;
    }
    StateVar {
        component: component.into(),
        timeline: timeline.into(),
        type_name: format!("{component}Type"),
        external,
        values,
        origin: Origin::generated(component),
    }
}

/// The GOAC domain of `GOAC-Domain-PM3-controll2_{flex}flex.ddl`, by hand (no
/// front end yet). `uncontrollable` marks the values whose ends the paper gives to
/// nature (GoingTo, MovingTo, TakingPicture, Communicating).
fn goac(flex: i64, uncontrollable: bool) -> Domain {
    let c = !uncontrollable;
    let act = (10, Some(10 + flex));
    let inf = (1, None);
    Domain {
        name: "GOAC_Domain".into(),
        origin_time: 0,
        horizon: 250,
        state_vars: vec![
            sv(
                "RobotBase",
                "robot_base",
                false,
                vec![value("GoingTo", 2, act, c), value("At", 2, inf, true)],
                &[("At", &["GoingTo"]), ("GoingTo", &["At"])],
            ),
            sv(
                "Platine",
                "platine",
                false,
                vec![value("MovingTo", 2, act, c), value("PointingAt", 2, inf, true)],
                &[("MovingTo", &["PointingAt"]), ("PointingAt", &["MovingTo"])],
            ),
            sv(
                "Camera",
                "camera",
                false,
                vec![value("CamIdle", 0, inf, true), value("TakingPicture", 5, (10, Some(10)), c)],
                &[("CamIdle", &["TakingPicture"]), ("TakingPicture", &["CamIdle"])],
            ),
            sv(
                "Communication",
                "communication",
                false,
                vec![value("CommIdle", 0, inf, true), value("Communicating", 1, act, c)],
                &[("CommIdle", &["Communicating"]), ("Communicating", &["CommIdle"])],
            ),
            sv(
                "CommunicationVW",
                "communication_windows",
                true,
                vec![value("None", 0, inf, false), value("Visible", 0, inf, false)],
                &[("None", &["Visible"]), ("Visible", &["None"])],
            ),
            sv(
                "MissionTimeline",
                "mission_timeline",
                false,
                vec![
                    value("Idle", 0, inf, true),
                    value("TakingPicture", 5, inf, true),
                    value("Communicating", 1, inf, true),
                    value("At", 2, inf, true),
                ],
                &[
                    ("Idle", &["TakingPicture", "Communicating", "At"]),
                    ("TakingPicture", &["Idle"]),
                    ("Communicating", &["Idle"]),
                    ("At", &["Idle"]),
                ],
            ),
        ],
        syncs: Vec::new(),
        par_types: Vec::new(),
        resources: Vec::new(),
        origin: Origin::generated("GOAC"),
    }
}

/// The examples' satellite-like domain: `pm` (earth, slewing, science, comm,
/// maintenance, qualcosa) and the visibility `gv`.
fn satellite() -> Domain {
    let any = (0, None);
    Domain {
        name: "satellite".into(),
        origin_time: 0,
        horizon: 1000,
        state_vars: vec![
            sv(
                "pm",
                "pm",
                false,
                vec![
                    value("earth", 2, any, true),
                    value("slewing", 0, (20, Some(40)), true),
                    value("science", 0, (30, Some(60)), true),
                    value("comm", 0, (30, Some(50)), false),
                    value("maintenance", 0, (90, Some(90)), true),
                ],
                &[
                    ("earth", &["slewing", "maintenance", "comm", "earth"]),
                    ("slewing", &["science", "earth"]),
                    ("science", &["slewing", "comm"]),
                    ("comm", &["earth"]),
                    ("maintenance", &["earth"]),
                ],
            ),
            sv(
                "gv",
                "gv",
                true,
                vec![value("visible", 0, any, false), value("not_visible", 0, any, false)],
                &[("visible", &["not_visible"]), ("not_visible", &["visible"])],
            ),
        ],
        syncs: Vec::new(),
        par_types: Vec::new(),
        resources: Vec::new(),
        origin: Origin::generated("satellite"),
    }
}

fn domain_named(name: &str) -> Domain {
    match name {
        "goac0" => goac(0, false),
        "goac20" => goac(20, false),
        "goac20u" => goac(20, true),
        "satellite" => satellite(),
        other => panic!("no test domain `{other}`"),
    }
}

/// Reads and checks a plan text; returns the sources and every diagnostic.
fn run(
    name: &str,
    text: &str,
    domain: Option<&Domain>,
) -> (SourceMap, Option<Plan>, Vec<Diagnostic>) {
    let mut sources = SourceMap::new();
    let file = sources.add(name, text);
    let (plan, mut diags) = plan::read_platinum(file, text, &library());
    if let Some(p) = &plan {
        diags.extend(match domain {
            Some(d) => plan::check(p, d),
            None => plan::check_alone(p),
        });
    }
    (sources, plan, diags)
}

/// (line, code) of every diagnostic's primary label.
fn found(sources: &SourceMap, diags: &[Diagnostic]) -> Vec<(usize, String)> {
    let mut v: Vec<(usize, String)> = diags
        .iter()
        .map(|d| {
            let line =
                d.primary_span().map_or(0, |s| sources.get(s.file).line_col(s.start as usize).0);
            (line, d.code.clone())
        })
        .collect();
    v.sort();
    v
}

/// (line, code) from `# error: CODE` / `# warning: CODE` comments.
fn expected(text: &str) -> Vec<(usize, String)> {
    let mut v = Vec::new();
    for (i, line) in text.lines().enumerate() {
        for marker in ["# error:", "# warning:"] {
            if let Some(pos) = line.find(marker) {
                for code in line[pos + marker.len()..].split(',') {
                    v.push((i + 1, code.trim().to_string()));
                }
            }
        }
    }
    v.sort();
    v
}

fn directive<'a>(text: &'a str, key: &str) -> Option<&'a str> {
    text.lines().find_map(|l| l.trim().strip_prefix(&format!("# {key}:")).map(str::trim))
}

fn plan_files(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "plan"))
        .collect();
    files.sort();
    files
}

/// The plan with every span removed, for comparisons across texts.
fn without_spans(mut plan: Plan) -> Plan {
    plan.origin.span = None;
    for tl in &mut plan.timelines {
        tl.origin.span = None;
        for t in &mut tl.tokens {
            t.origin.span = None;
        }
    }
    for r in &mut plan.relations {
        r.origin.span = None;
    }
    plan
}

// ---------------------------------------------------------------- data-driven

#[test]
fn plan_files_give_their_expected_diagnostics() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/plans");
    let mut failures = Vec::new();
    for path in plan_files(&dir) {
        let text = std::fs::read_to_string(&path).unwrap();
        let domain = directive(&text, "domain").map(domain_named);
        let (sources, _, diags) = run(&path.display().to_string(), &text, domain.as_ref());
        let (want, got) = (expected(&text), found(&sources, &diags));
        if want != got {
            failures.push(format!(
                "{}: expected {want:?}, found {got:?}\n{}",
                path.display(),
                render_terminal(&diags, &sources, true)
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn every_code_of_plans_and_stn_is_tested() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/plans");
    let all: String =
        plan_files(&dir).iter().map(|p| std::fs::read_to_string(p).unwrap()).collect();
    // E0332, E0333, W0332, N0334, W0334 (plans with resources) by tests/planner.rs
    // and src/plan/derive.rs
    let tested_elsewhere = ["E0314", "E0330", "E0332", "E0333", "W0332", "N0334", "W0334"];
    for c in plan::CODES.iter().chain(tgac::ir::stn::CODES) {
        assert!(
            all.contains(c.code) || tested_elsewhere.contains(&c.code),
            "{} has no test file",
            c.code
        );
    }
}

// ---------------------------------------------------------------- corpus

fn corpus() -> Option<PathBuf> {
    support::corpus("the corpus plans").map(|c| c.join("platinum/plans"))
}

fn corpus_plans(root: &Path) -> Vec<PathBuf> {
    let mut v = Vec::new();
    for sub in ["examples", "goac"] {
        for entry in std::fs::read_dir(root.join(sub)).unwrap() {
            let p = entry.unwrap().path();
            if plan::is_platinum(&std::fs::read_to_string(&p).unwrap_or_default()) {
                v.push(p);
            }
        }
    }
    v.sort();
    v
}

#[test]
fn corpus_plans_are_recognised_by_content() {
    let Some(root) = corpus() else { return };
    let mut recognised: Vec<String> = corpus_plans(&root)
        .iter()
        .map(|p| p.strip_prefix(&root).unwrap().display().to_string())
        .collect();
    recognised.sort();
    let mut with_suffix: Vec<String> = ["examples", "goac"]
        .iter()
        .flat_map(|sub| plan_files(&root.join(sub)))
        .map(|p| p.strip_prefix(&root).unwrap().display().to_string())
        .collect();
    with_suffix.sort();
    assert_eq!(recognised, with_suffix, "exactly the .plan files are PLATINUm plans");
}

#[test]
fn corpus_plans_read_round_trip_and_check() {
    let Some(root) = corpus() else { return };
    let mut report = Vec::new();
    for path in corpus_plans(&root) {
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let text = std::fs::read_to_string(&path).unwrap();
        let (sources, plan, diags) = run(&name, &text, None);
        let codes: Vec<String> = diags.iter().map(|d| d.code.clone()).collect();
        report.push(format!("{name}: {codes:?}"));
        eprintln!("{name}: {}", render_terminal(&diags, &sources, true));
        // Errore names token pm 10, which does not exist; every other plan reads and,
        // checked on its own, is consistent except four of the GOAC plans, whose
        // RobotBase token 0 lies outside the MEETS chain that orders the timeline
        // (W0331) and must overlap it (E0331; see below).
        let expected: &[&str] = match name.as_str() {
            "Errore.plan" => &["E0306"],
            n if n.starts_with("2016") && !n.contains("180149") => &["W0331", "E0331"],
            _ => &[],
        };
        assert_eq!(codes, expected, "{name}");
        assert_eq!(plan.is_some(), name != "Errore.plan", "{name}");
        let Some(plan) = plan else { continue };
        let written = plan::write_platinum(&plan);
        let (again, d2) = plan::read_platinum(tgac::source::FileId(0), &written, &library());
        assert!(d2.is_empty(), "{name}: written text has diagnostics {d2:?}\n{written}");
        assert_eq!(
            without_spans(again.unwrap()),
            without_spans(plan),
            "{name}: round trip\n{written}"
        );
    }
    eprintln!("{}", report.join("\n"));
}

// ---------------------------------------------------------------- snapshots

fn rendered(file: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/plans").join(file);
    let text = std::fs::read_to_string(&path).unwrap();
    let domain = directive(&text, "domain").map(domain_named);
    let (sources, _, diags) = run(file, &text, domain.as_ref());
    render_terminal(&diags, &sources, true)
}

#[test]
fn diagnostics_render_on_their_source() {
    for file in [
        "syntax_errors.plan",
        "relations_bad.plan",
        "goac_values.plan",
        "inconsistent_relation.plan",
    ] {
        insta::assert_snapshot!(file.replace(".plan", "_diagnostics"), rendered(file));
    }
}

fn read_test_plan(file: &str) -> Plan {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/plans").join(file);
    let text = std::fs::read_to_string(&path).unwrap();
    let (plan, diags) = plan::read_platinum(FileId(0), &text, &library());
    assert!(diags.is_empty(), "{diags:?}");
    plan.unwrap()
}

#[test]
fn plan_units_are_written_in_ddl_style() {
    let mut small = read_test_plan("ok_small.plan");
    small.name = "ok_small".into();
    insta::assert_snapshot!("ok_small_unit", plan::write_unit(&small));
    let mut goac = read_test_plan("goac_ok.plan");
    goac.name = "goac_ok".into();
    goac.domain = "GOAC_Domain".into();
    insta::assert_snapshot!("goac_ok_unit", plan::write_unit(&goac));
}

#[test]
fn platinum_text_round_trips() {
    for path in plan_files(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/plans")) {
        let text = std::fs::read_to_string(&path).unwrap();
        let (Some(plan), _) = plan::read_platinum(FileId(0), &text, &library()) else { continue };
        let written = plan::write_platinum(&plan);
        let (again, diags) = plan::read_platinum(FileId(0), &written, &library());
        assert!(diags.is_empty(), "{}: {diags:?}\n{written}", path.display());
        assert_eq!(
            without_spans(again.unwrap()),
            without_spans(plan),
            "{}\n{written}",
            path.display()
        );
    }
}

#[test]
fn ids_survive_the_unit_and_come_back_as_numbers() {
    let plan = read_test_plan("ok_small.plan");
    let unit_ids = plan::unit_ids(&plan);
    assert_eq!(unit_ids[0], "pm_1");
    let mut renamed = plan.clone();
    for (tl, timeline) in renamed.timelines.iter_mut().enumerate() {
        for (k, t) in timeline.tokens.iter_mut().enumerate() {
            t.id = unit_ids[plan.token_index(tl, k)].clone();
        }
    }
    let numbers: Vec<String> = plan.tokens().map(|(_, t)| t.id.clone()).collect();
    assert_eq!(plan::platinum_ids(&renamed), numbers);
}

/// The GOAC plans against the 2-goal GOAC domains (built by hand until the front end
/// reads the DDL): with 20 s of flexibility (the one they were made for) only
/// 20160524_180149 is a sound plan; the other four list RobotBase token 0 (the initial
/// `At`, which must last at least 111) between tokens 16 and 22 that MEETS joins,
/// so their temporal network has a negative cycle. With no flexibility, GoingTo
/// [10, 30] does not fit GoingTo's [10, 10].
#[test]
fn corpus_goac_plans_against_the_goac_domain() {
    let Some(root) = corpus() else { return };
    for entry in std::fs::read_dir(root.join("goac")).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let text = std::fs::read_to_string(&path).unwrap();
        let errors = |d: &Domain| -> Vec<String> {
            let (_, _, diags) = run(&name, &text, Some(d));
            let mut v: Vec<String> =
                diags.iter().filter(|d| d.is_error()).map(|d| d.code.clone()).collect();
            v.dedup();
            v
        };
        let sound = name.contains("180149");
        // Two same values in a row: PointingAt on Platine in the sound one, At (16, 0)
        // on RobotBase in the others.
        let (_, _, all) = run(&name, &text, Some(&goac(20, true)));
        let warned: Vec<&str> =
            all.iter().filter(|d| !d.is_error()).map(|d| d.message.as_str()).collect();
        if sound {
            // Platine 20 (a `PointingAt` outside the chain 1, 22, 21) is read before the
            // chain, an unallocated interval between: no value follows itself
            assert!(warned.is_empty(), "{name}: {warned:?}");
        } else {
            // read in the order of the MEETS chain, token 0 (a second `At`) last
            assert!(
                warned.len() == 1 && warned[0].contains("MEETS chains: 16, 22,"),
                "{name}: {warned:?}"
            );
        }
        assert_eq!(
            errors(&goac(20, true)),
            if sound { vec![] } else { vec!["E0331".to_string()] },
            "{name}"
        );
        assert_eq!(errors(&goac(0, true)), vec!["E0325".to_string()], "{name}");
        let p = plan::read_platinum(FileId(0), &text, &library()).0.unwrap();
        let (resolved, _) = plan::resolve(&p, &goac(20, true));
        let resolved = resolved.expect("the GOAC plans resolve on the GOAC domain");
        let d = goac(20, true);
        let stn = Stn::from_plan(&p, Some(&resolved), Some(&d));
        // GoingTo, MovingTo, TakingPicture and Communicating are nature's on their own
        // timelines (the mission timeline's values are controllable), and so are the
        // observed visibility tokens.
        let nature = p
            .tokens()
            .filter(|(tl, t)| {
                let tl = &p.timelines[*tl].name;
                tl == "CommunicationVW"
                    || (tl != "MissionTimeline"
                        && ["GoingTo", "MovingTo", "TakingPicture", "Communicating"]
                            .contains(&t.value.as_str()))
            })
            .count();
        assert_eq!(stn.contingent_links().count(), nature, "{name}");
        assert_eq!(resolved.controllable.iter().filter(|c| !**c).count(), nature, "{name}");
        if sound {
            let tight = stn.propagate().unwrap();
            for (i, (_, t)) in p.tokens().enumerate() {
                assert!(
                    tight.end[i].within(&t.end),
                    "{name}: token {} end {} within {}",
                    t.id,
                    tight.end[i],
                    t.end
                );
            }
        }
    }
}

// ---------------------------------------------------------------- temporal network

fn read_text(text: &str) -> Plan {
    let (plan, diags) = plan::read_platinum(FileId(0), text, &library());
    assert!(diags.is_empty(), "{diags:?}");
    plan.unwrap()
}

#[test]
fn propagation_tightens_starts_ends_and_durations() {
    let p = read_text(
        "horizon = 100 plan { timelines { pm {
            token 1 { a [10, 20] [10, 20] }
            token 2 { b [0, 100] [5, 5] }
            token 3 { c [60, 100] [0, infty] } } }
          relations { pm 1 end_end [0, 75] pm 3 } }",
    );
    let t = Stn::from_plan(&p, None, None).propagate().unwrap();
    assert_eq!(t.start[1], Interval::new(10, Some(20)));
    assert_eq!(t.end[1], Interval::new(15, Some(25)), "pm 2 lasts exactly 5");
    assert_eq!(t.end[2], Interval::new(60, Some(95)), "at most 75 after pm 1 ends");
    // end 3 − end 2 = (end 3 − end 1) − 5 ≤ 70: tighter than the 95 − 15 of the point bounds.
    assert_eq!(t.duration[2], Interval::new(35, Some(70)));
}

#[test]
fn uncontrollable_tokens_are_contingent_links_with_the_domain_bound() {
    let p = read_text(
        "horizon = 100 plan { timelines { RobotBase {
            token 0 { At [1, 40] [1, 40] }
            token 1 { GoingTo [11, 70] [10, 20] }
            token 2 { At [100, 100] [1, 100] } } } }",
    );
    let d = goac(20, true);
    let (resolved, diags) = plan::resolve(&p, &d);
    assert!(diags.is_empty(), "{diags:?}");
    let resolved = resolved.unwrap();
    assert_eq!(resolved.controllable, vec![true, false, true]);
    let stn = Stn::from_plan(&p, Some(&resolved), Some(&d));
    let links: Vec<_> = stn.contingent_links().collect();
    assert_eq!(links.len(), 1);
    assert_eq!(links[0].bounds, Interval::new(10, Some(30)), "nature's bound is the domain's");
    assert_eq!((links[0].from, links[0].to), (stn.start(1), stn.end(1)));
    let tighter: Vec<_> = stn
        .constraints
        .iter()
        .filter(|c| c.token == Some(1) && c.kind == tgac::ir::stn::ConstraintKind::Requirement)
        .collect();
    assert_eq!(tighter.len(), 1, "the plan's tighter bound is also a requirement");
    assert_eq!(tighter[0].bounds, Interval::new(10, Some(20)));
    // Without the domain, the plan's own bound is nature's.
    let alone = Stn::from_plan(&p, None, None);
    assert_eq!(alone.contingent_links().count(), 0, "no tag, no domain: controllable");
}

#[test]
fn structure_check_reports_relations_to_missing_tokens() {
    let mut p = read_text(
        "horizon = 10 plan { timelines { pm { token 1 { a [10, 10] [10, 10] } } } relations { pm 1 starts_at 0 } }",
    );
    p.relations[0].reference = 7;
    let codes: Vec<String> = plan::check_structure(&p).into_iter().map(|d| d.code).collect();
    assert_eq!(codes, vec!["E0314"]);
}

#[test]
fn content_decides_what_is_a_platinum_plan() {
    assert!(plan::is_platinum("# comment\n/* x */ horizon = 5"));
    assert!(!plan::is_platinum("DOMAIN d {}"));
    assert!(!plan::is_platinum("PLAN p (DOMAIN d) { HORIZON 5; }"));
    assert!(!plan::is_platinum(""));
}

// ---------------------------------------------------------------- tgac convert

fn tgac(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_tgac")).args(args).output().unwrap()
}

#[test]
fn convert_writes_either_syntax_and_refuses_units_for_now() {
    let dir = std::env::temp_dir().join(format!("tgac-convert-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let input = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/plans/goac_ok.plan");
    let unit = dir.join("goac_ok.tgac");
    let s = |p: &Path| p.display().to_string();
    let out = tgac(&["convert", &s(&input), "-o", &s(&unit), "--domain", "GOAC_Domain"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let mut plan = read_test_plan("goac_ok.plan");
    plan.name = "goac_ok".into();
    plan.domain = "GOAC_Domain".into();
    assert_eq!(std::fs::read_to_string(&unit).unwrap(), plan::write_unit(&plan));

    let back = dir.join("back.plan");
    let out = tgac(&["convert", &s(&input), "-o", &s(&back), "--to", "platinum"]);
    assert!(out.status.success());
    let again = read_text(&std::fs::read_to_string(&back).unwrap());
    assert_eq!(without_spans(again), without_spans(read_test_plan("goac_ok.plan")));

    // The unit reads back (front end) and converts to the same PLATINUm plan.
    let x = dir.join("x.plan");
    let out = tgac(&["convert", &s(&unit), "-o", &s(&x)]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let again = read_text(&std::fs::read_to_string(&x).unwrap());
    assert_eq!(plan::write_platinum(&again), plan::write_platinum(&read_test_plan("goac_ok.plan")));

    // Two PLAN units in one file: E0330, nothing written.
    let two = dir.join("two.tgac");
    let text = std::fs::read_to_string(&unit).unwrap();
    std::fs::write(&two, format!("{text}\n{}", text.replace("PLAN goac_ok", "PLAN other")))
        .unwrap();
    let out = tgac(&["convert", &s(&two), "-o", &s(&dir.join("z.plan")), "--error-format", "json"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("\"E0330\""));
    assert!(!dir.join("z.plan").exists());

    let bad = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/plans/relations_bad.plan");
    let out = tgac(&["convert", &s(&bad), "-o", &s(&dir.join("y.tgac"))]);
    assert_eq!(out.status.code(), Some(1), "a plan with errors is not converted");
    assert!(!dir.join("y.tgac").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

// ---------------------------------------------------------------- property: round trip

mod round_trip {
    use super::*;
    use proptest::prelude::*;
    use tgac::ir::{PlanTimeline, Relation, Token};

    fn interval() -> impl Strategy<Value = Interval> {
        (0i64..200, prop::option::of(0i64..100))
            .prop_map(|(lb, d)| Interval::new(lb, d.map(|d| lb + d)))
    }

    fn token(id: usize) -> impl Strategy<Value = Token> {
        let params =
            prop::collection::vec(prop::sample::select(vec!["0", "3.5", "-2", "pippo"]), 0..3);
        (
            any::<bool>(),
            prop::sample::select(vec!["earth", "At", "not_visible", "Go-To"]),
            params,
            interval(),
            interval(),
            prop::option::of(any::<bool>()),
        )
            .prop_map(move |(gap, value, params, end, duration, controllable)| Token {
                id: id.to_string(),
                value: if gap { String::new() } else { value.to_string() },
                params: if gap {
                    Vec::new()
                } else {
                    params.iter().map(|p| p.to_string()).collect()
                },
                end,
                duration,
                controllable: if gap { None } else { controllable },
                unallocated: gap,
                joined: true,
                origin: Origin::generated("token"),
            })
    }

    fn timeline(i: usize) -> impl Strategy<Value = PlanTimeline> {
        (any::<bool>(), 1usize..4).prop_flat_map(move |(external, n)| {
            (0..n).map(token).collect::<Vec<_>>().prop_map(move |tokens| PlanTimeline {
                name: format!("tl{i}"),
                external,
                tokens,
                origin: Origin::generated("timeline"),
            })
        })
    }

    fn relation(
        n_tokens: usize,
    ) -> impl Strategy<Value = (String, usize, usize, Vec<Interval>, i64)> {
        let names = vec![
            "before",
            "CONTAINS",
            "meets",
            "start_before_start",
            "END-END",
            "starts_at",
            "starts_before",
            "DURING",
        ];
        (
            prop::sample::select(names),
            0..n_tokens,
            0..n_tokens,
            prop::collection::vec(interval(), 2),
            0i64..50,
        )
            .prop_map(|(n, a, b, bounds, t)| (n.to_string(), a, b, bounds, t))
    }

    /// A plan as the reader would build it (observed timelines last, relations expanded).
    fn plan() -> impl Strategy<Value = Plan> {
        (1usize..4)
            .prop_flat_map(|n| (0..n).map(timeline).collect::<Vec<_>>())
            .prop_flat_map(|mut tls| {
                tls.sort_by_key(|t| t.external);
                let n_tokens: usize = tls.iter().map(|t| t.tokens.len()).sum();
                (Just(tls), prop::collection::vec(relation(n_tokens), 0..5), 0i64..500)
            })
            .prop_map(|(timelines, raw, horizon)| {
                let mut p = Plan { horizon, timelines, ..Plan::default() };
                let lib = plan::platinum_relations();
                for (name, a, b, bounds, t) in raw {
                    let def = lib.get(&plan::ddl_name(&name)).unwrap().clone();
                    let bounds: Vec<Interval> =
                        if def.params == 0 { Vec::new() } else { bounds[..def.params].to_vec() };
                    let bounds = if def.with_time { vec![Interval::exactly(t)] } else { bounds };
                    let target = (!def.with_time).then_some(b);
                    let constraints = lib.expand(&def, a, target, &bounds).unwrap();
                    p.relations.push(Relation {
                        name,
                        reference: a,
                        target,
                        bounds,
                        constraints,
                        origin: Origin::generated("r"),
                    });
                }
                // Relations among observed tokens only are written in `observation`, after the others.
                let mut rels = std::mem::take(&mut p.relations);
                let observed =
                    |i: usize| p.token_at(i).is_some_and(|(tl, _)| p.timelines[tl].external);
                rels.sort_by_key(|r| observed(r.reference) && r.target.is_none_or(observed));
                p.relations = rels;
                // the plan as the reader leaves it: timelines read (order, joins)
                let _ = plan::read_timelines(&mut p);
                p
            })
    }

    proptest! {
        #[test]
        fn written_platinum_text_reads_back_the_same_plan(p in plan()) {
            let text = plan::write_platinum(&p);
            let (again, diags) = plan::read_platinum(FileId(0), &text, &RelationLibrary::default());
            prop_assert!(diags.is_empty(), "{:?}\n{}", diags, text);
            let mut expected = without_spans(p.clone());
            expected.origin = Origin::default();
            let mut got = without_spans(again.unwrap());
            got.origin = Origin::default();
            for (tl, t) in got.timelines.iter_mut().zip(&expected.timelines) {
                tl.origin = t.origin.clone();
                for (a, b) in tl.tokens.iter_mut().zip(&t.tokens) { a.origin = b.origin.clone(); }
            }
            for (a, b) in got.relations.iter_mut().zip(&expected.relations) { a.origin = b.origin.clone(); }
            prop_assert_eq!(got, expected, "{}", text);
        }
    }
}

#[test]
fn dash_parameters_of_platinum_values_are_resolved() {
    let p = read_text(
        "horizon = 200 plan { timelines { RobotBase {
            token 0 { At-0-0 [1, 40] [1, 40] }
            token 1 uncontrollable { GoingTo--3-5 [11, 70] [10, 30] }
            token 2 { At--3-5 [200, 200] [1, 9223372036854775807] } } } }",
    );
    let d = goac(20, false);
    let (resolved, diags) = plan::resolve(&p, &d);
    assert!(diags.is_empty(), "{diags:?}");
    let r = resolved.unwrap();
    assert_eq!(r.value_of_token, vec![Some(1), Some(0), Some(1)]);
    assert_eq!(r.params_of_token, vec![vec!["0", "0"], vec!["-3", "5"], vec!["-3", "5"]]);
    assert_eq!(r.controllable, vec![true, false, true], "the plan's tag decides");
    let t = Stn::from_plan(&p, Some(&r), Some(&d)).propagate().unwrap();
    assert_eq!(t.duration[2].ub, Some(189), "a huge bound is unbounded, then tightened");
}

// ---------------------------------------------------------------- property: no panics

mod robustness {
    use super::*;
    use proptest::prelude::*;

    const WORDS: &[&str] = &[
        "horizon",
        "=",
        "plan",
        "observation",
        "timelines",
        "relations",
        "token",
        "unallocated",
        "uncontrollable",
        "{",
        "}",
        "[",
        "]",
        "(",
        ")",
        ",",
        "+",
        "infty",
        "INF",
        "0",
        "5",
        "-3",
        "2.5",
        "pm",
        "gv",
        "earth",
        "before",
        "meets",
        "starts_at",
        "contains",
        "#c\n",
        "/*",
        "*/",
        "\n",
        "$",
    ];

    proptest! {
        #[test]
        fn any_token_soup_reads_without_panic(words in prop::collection::vec(prop::sample::select(WORDS), 0..60)) {
            let text = words.join(" ");
            let (plan, diags) = plan::read_platinum(FileId(0), &text, &library());
            prop_assert!(plan.is_some() || diags.iter().any(|d| d.is_error()));
            if let Some(p) = plan {
                let _ = plan::check_alone(&p);
                let _ = plan::write_unit(&p);
            }
        }

        #[test]
        fn a_cut_plan_reads_without_panic(from in 0usize..900, len in 0usize..80) {
            let text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/plans/ok_small.plan")).unwrap();
            let from = from.min(text.len());
            let to = (from + len).min(text.len());
            let cut = format!("{}{}", &text[..from], &text[to..]);
            let (plan, diags) = plan::read_platinum(FileId(0), &cut, &library());
            prop_assert!(plan.is_some() || diags.iter().any(|d| d.is_error()));
            if let Some(p) = plan {
                let _ = plan::check(&p, &goac(20, true));
            }
        }
    }
}

// ---------------------------------------------------------- a plan without its domain

/// `tgac build PLAN` and `tgac solve PLAN` lower a PLATINUm plan alone: with the
/// plan2tiga encoding as the plan2tiga translator does, and with the paper's (the
/// default) over the domain the plan implies. A domain that is given must serve the
/// plan (E0006: two domains for a PLATINUm plan, which names none).
#[test]
fn a_plan_alone_builds_and_solves_with_plan2tiga() {
    let dir = std::env::temp_dir().join(format!("tgac-alone-{}", std::process::id()));
    let plan = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/plans/ok_small.plan");
    let (p, d) = (plan.display().to_string(), dir.display().to_string());
    let out = tgac(&["build", &p, "--encoding", "plan2tiga", "--emit", "xta,q", "-o", &d]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let xta = std::fs::read_to_string(dir.join("ok_small.xta")).unwrap();
    assert!(xta.contains("process pm()") && xta.contains("system"), "{xta}");
    let out = tgac(&["solve", &p, "--encoding", "plan2tiga", "--format", "json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["verdict"], "controllable", "{v}");
    // The paper's encoding of the plan alone. By hand: comm (nature's, 20 to 40) must
    // end in [70, 90] and start in the window `gv 2`, which opens when nature ends
    // `gv 1` (30 to 50); the controller ends the unallocated interval at 50, after the
    // window opened, and comm ends in [70, 90]: controllable.
    let out = tgac(&["build", &p, "--emit", "xml", "-o", &d]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let out = tgac(&["solve", &p, "--format", "json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["verdict"], "controllable", "{v}");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let domain = root.join("examples/rover/rover.ddl").display().to_string();
    let other = root.join("examples/stnu/stnu.ddl").display().to_string();
    let refused: [(&[&str], &str); 2] = [
        (&["dump", "--stage", "ta", &domain, &other, &p], "E0006"),
        (&["solve", &domain], "E0005"),
    ];
    for (args, code) in refused {
        let out = tgac(&[&["--error-format", "json"], args].concat());
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains(&format!("\"{code}\"")), "{args:?}: {stderr}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

// ---------------------------------------------------------- files that are not UTF-8

/// A plan whose comment is Latin-1 (`é` as the byte 0xE9, as in PLATINUm's domains) is
/// read, with W0001 at the first such byte (line 1, column 10), and checks clean.
#[test]
fn latin1_files_are_read_with_a_warning() {
    let dir = std::env::temp_dir().join(format!("tgac-latin1-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("latin1.plan");
    let mut bytes = b"# la donn\xe9e s\xfbre\nhorizon = 10\n".to_vec();
    bytes.extend_from_slice(b"plan { timelines { pm { token 1 { earth [10, 10] [10, 10] } } } }\n");
    std::fs::write(&path, &bytes).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_tgac"))
        .args(["--error-format", "json", "check"])
        .arg(&path)
        .output()
        .unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    let lines: Vec<serde_json::Value> =
        stderr.lines().map(|l| serde_json::from_str(l).expect("json")).collect();
    assert_eq!(lines.len(), 1, "{stderr}");
    assert_eq!(lines[0]["code"], "W0001", "{stderr}");
    let message = lines[0]["message"].as_str().unwrap();
    assert!(
        message.contains("0xE9") && message.contains("1:10") && message.contains('é'),
        "{message}"
    );
}

/// `tgac --error-format json check FILE`: the exit code and the diagnostics.
fn check_json(path: &Path) -> (Option<i32>, Vec<serde_json::Value>) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_tgac"))
        .args(["--error-format", "json", "check"])
        .arg(path)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    (out.status.code(), stderr.lines().map(|l| serde_json::from_str(l).expect("json")).collect())
}

/// A plan saved in Mac Roman: `é` is 0x8E in its comment (a control character in
/// Latin-1) and 0xCA, Mac Roman's no-break space, sits between tokens. It is read as
/// Mac Roman (W0001 says so), the no-break spaces are white space, and it checks clean.
#[test]
fn mac_roman_files_are_read_with_a_warning() {
    let dir = std::env::temp_dir().join(format!("tgac-macroman-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("macroman.plan");
    let mut bytes = b"# la donn\x8ee\nhorizon\xca=\xca10\n".to_vec();
    bytes.extend_from_slice(
        b"plan { timelines { pm { token 1 { earth\xca[10, 10] [10, 10] } } } }\n",
    );
    std::fs::write(&path, &bytes).unwrap();
    let (code, lines) = check_json(&path);
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(code, Some(0), "{lines:?}");
    assert_eq!(lines.len(), 1, "{lines:?}");
    assert_eq!(lines[0]["code"], "W0001");
    let message = lines[0]["message"].as_str().unwrap();
    assert!(
        message.contains("Mac Roman") && message.contains("0x8E") && message.contains('é'),
        "{message}"
    );
}

/// PLATINUm's two Mac Roman domains of the corpus: read as Mac Roman, no E0101 on their
/// no-break spaces; `GECKO.ddl` checks clean, `RACE_ServeCoffee_..._v1.ddl` has a typo
/// of its own (`?guest1` in a transition, which PLATINUm ignores too: W0206).
#[test]
fn the_corpus_mac_roman_domains_are_read() {
    let Some(plans) = corpus() else { return };
    let dir = plans.parent().unwrap().join("families/other/TESTING");
    let cases = [
        ("GECKO.ddl", 0, &[][..]),
        ("RACE_ServeCoffee_TrixiDeliberative_v1.ddl", 0, &["W0206"][..]),
    ];
    for (name, exit, errors) in cases {
        let (code, lines) = check_json(&dir.join(name));
        assert_eq!(code, Some(exit), "{name}: {lines:?}");
        assert_eq!(lines[0]["code"], "W0001", "{name}");
        assert!(lines[0]["message"].as_str().unwrap().contains("read as Mac Roman"), "{name}");
        let rest: Vec<&str> = lines[1..].iter().map(|l| l["code"].as_str().unwrap()).collect();
        assert_eq!(rest, errors, "{name}");
    }
}
