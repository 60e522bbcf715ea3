//! `tgac plan` end to end: every `tests/planner/*.pdl` problem (over
//! `examples/rover/rover.ddl`) says on its first line what planning it must give
//! (`// expect: CODE GOAL`: a coded diagnostic naming the goal; `// domain: FILE`
//! another domain of `tests/planner/`); the rover example
//! problem is planned, checked and read back in both plan syntaxes; a problem whose first
//! line is `// plans: TOKEN; ...` must plan (within N partial plans, with a line `// max-nodes:
//! N`), its plan hold those tokens and read back as an
//! STNU that the STNU path solves (the zone solver, with a line `// solve: auto`); `--timeout`
//! ends cleanly with E0613.

#[path = "support/headed.rs"]
mod headed;
mod support;

use headed::Headed;
use std::path::{Path, PathBuf};
use std::process::Command;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn tgac(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_tgac")).args(args).output().unwrap();
    let s = |b: Vec<u8>| String::from_utf8_lossy(&b).into_owned();
    (out.status.code().unwrap_or(-1), s(out.stdout), s(out.stderr))
}

fn domain() -> String {
    format!("{ROOT}/examples/rover/rover.ddl")
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tgac-planner-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn unsolvable_problems_end_with_a_code_naming_the_goal() {
    let dir = Path::new(ROOT).join("tests/planner");
    let mut n = 0;
    for e in std::fs::read_dir(&dir).unwrap() {
        let path = e.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        let Some(expect) = text.lines().next().and_then(|l| l.strip_prefix("// expect: ")) else {
            continue;
        };
        let (code, goal) = expect.split_once(' ').unwrap();
        let dom = text
            .lines()
            .find_map(|l| l.strip_prefix("// domain: "))
            .map_or_else(domain, |d| dir.join(d).display().to_string());
        let out = tmp("never.plan");
        let (rc, _, err) = tgac(&[
            "plan",
            &dom,
            path.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--error-format",
            "json",
        ]);
        assert_eq!(rc, 1, "{}: {err}", path.display());
        assert!(
            err.contains(code) && err.contains(&format!("`{goal}`")),
            "{}: {err}",
            path.display()
        );
        assert!(!out.exists());
        n += 1;
    }
    assert!(n >= 2);
}

#[test]
fn problems_that_plan_give_the_tokens_they_expect() {
    let dir = Path::new(ROOT).join("tests/planner");
    let mut n = 0;
    for e in std::fs::read_dir(&dir).unwrap() {
        let path = e.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        let Some(expect) = text.lines().next().and_then(|l| l.strip_prefix("// plans: ")) else {
            continue;
        };
        let dom = text
            .lines()
            .find_map(|l| l.strip_prefix("// domain: "))
            .map_or_else(domain, |d| dir.join(d).display().to_string());
        let out = tmp(&format!("{}.plan", path.file_stem().unwrap().to_string_lossy()));
        let mut args = vec!["plan", &dom, path.to_str().unwrap(), "-o", out.to_str().unwrap()];
        // `// max-nodes: N`: it must plan within N partial plans (the search's heuristics)
        if let Some(n) = text.lines().find_map(|l| l.strip_prefix("// max-nodes: ")) {
            args.extend(["--max-nodes", n]);
        }
        let (rc, _, err) = tgac(&args);
        assert_eq!(rc, 0, "{}: {err}", path.display());
        let plan = std::fs::read_to_string(&out).unwrap();
        for token in expect.split("; ") {
            assert!(
                plan.contains(&format!(" {token}")),
                "{}: no {token} in\n{plan}",
                path.display()
            );
        }
        let (rc, _, err) = tgac(&["check", &dom, out.to_str().unwrap()]);
        assert_eq!(rc, 0, "{}: {err}", path.display());
        // the written plan reads back as the STNU the planner checked (or, with
        // `// solve: auto`, as the plan the zone solver decided)
        let algorithm = if text.contains("\n// solve: auto\n") { "auto" } else { "stnu" };
        let (rc, verdict, err) =
            tgac(&["solve", &dom, out.to_str().unwrap(), "--algorithm", algorithm]);
        assert_eq!(rc, 0, "{}: {err}", path.display());
        assert!(verdict.starts_with("controllable"), "{}: {verdict}", path.display());
        n += 1;
    }
    assert!(n >= 1);
}

/// Plans with resources (docs/resources.md): every `tests/planner/*.tplan` whose first
/// line is `// check: CODE` gives that code under `tgac check` (an error: exit 1).
#[test]
fn resource_profiles_are_checked() {
    let mut n = 0;
    for file in Headed::all(&Path::new(ROOT).join("tests/planner")) {
        let Some(code) = file.text.lines().next().and_then(|l| l.strip_prefix("// check: ")) else {
            continue;
        };
        let (dom, path) = (file.domain().display().to_string(), &file.path);
        let (rc, _, err) = tgac(&["check", &dom, path.to_str().unwrap(), "--error-format", "json"]);
        assert_eq!(rc, if code.starts_with('E') { 1 } else { 0 }, "{}: {err}", path.display());
        assert!(err.contains(&format!("\"{code}\"")), "{}: {err}", path.display());
        n += 1;
    }
    assert!(n >= 3);
}

/// The resource observer (docs/resources.md): every `tests/planner/*.tplan` with a line
/// `// zones: VERDICT` gets that verdict from `tgac solve --algorithm zones`, and with
/// `// auto: PATH` is solved by `--algorithm auto` on that path (`zones` or `stnu`), with
/// the same verdict and the note N0706 that says why; the controller of a controllable
/// one runs under `tgac simulate`; `--encoding plan2tiga`, with its own resource
/// observer, gives the same verdict. The `arms_during*` plans' requirements equal no
/// state variable's token: each gets a token automaton of its own.
#[test]
fn resource_plans_are_decided_by_the_resource_observer() {
    let mut n = 0;
    for file in Headed::all(&Path::new(ROOT).join("tests/planner")) {
        let Some(verdict) = file.header("zones") else { continue };
        let dom = file.domain().display().to_string();
        let plan = file.path.to_str().unwrap();
        let (rc, out, err) = tgac(&["solve", &dom, plan, "--algorithm", "zones", "--explain"]);
        assert_eq!(rc, 0, "{plan}: {err}");
        assert_eq!(out.lines().next(), Some(verdict), "{plan}: {out}");
        assert!(out.contains("use_") || out.contains("low_"), "{plan}: the counters shown: {out}");
        let (rc, out, err) =
            tgac(&["solve", &dom, plan, "--algorithm", "zones", "--encoding", "plan2tiga"]);
        assert_eq!(rc, 0, "{plan}: {err}");
        assert_eq!(out.lines().next(), Some(verdict), "{plan} under plan2tiga: {out}");
        if verdict == "controllable" {
            for nature in ["random", "adversarial", "latest"] {
                let (rc, out, err) =
                    tgac(&["simulate", &dom, plan, "--runs", "5", "--nature", nature]);
                assert_eq!(rc, 0, "{plan}: {err}");
                assert!(out.contains("5 runs, every constraint met"), "{plan}: {out}");
            }
        }
        let Some(path) = file.header("auto") else { continue };
        let (_, out, err) = tgac(&["solve", &dom, plan, "--error-format", "json"]);
        assert_eq!(out.lines().next(), Some(verdict), "{plan}: {out}");
        let why = if path == "stnu" { "on the STNU path" } else { "solved with zones" };
        assert!(err.contains("N0706") && err.contains(why), "{plan}: {err}");
        n += 1;
    }
    assert!(n >= 7, "{n} plans");
}

/// A plan with a resource timeline, as `tgac plan` writes it, reads back and writes the
/// same text; the zone solver finds the planner's ordered plan controllable (its
/// precedence moved onto the welds, the resource observer counting the welds) and
/// refuses a plan with no resource timeline where none can be derived (E0526); PLATINUm's
/// text keeps the precedence between the welds.
#[test]
fn a_plan_with_resources_round_trips_and_the_zones_agree() {
    let dir = Path::new(ROOT).join("tests/planner");
    let dom = dir.join("two_arms.ddl").display().to_string();
    let problem = dir.join("two_arms.pdl").display().to_string();
    let (planned, back) = (tmp("arms.plan"), tmp("arms_back.plan"));
    let (rc, _, err) = tgac(&["plan", &dom, &problem, "-o", planned.to_str().unwrap()]);
    assert_eq!(rc, 0, "{err}");
    let (rc, _, err) =
        tgac(&["convert", planned.to_str().unwrap(), "-o", back.to_str().unwrap(), "--to", "tgac"]);
    assert_eq!(rc, 0, "{err}");
    let (a, b) =
        (std::fs::read_to_string(&planned).unwrap(), std::fs::read_to_string(&back).unwrap());
    assert!(a.contains("TIMELINE Power.energy {") && a.contains("REQUIREMENT(7)"), "{a}");
    assert_eq!(a, b);
    let zones =
        |plan: &str| tgac(&["solve", &dom, plan, "--algorithm", "zones", "--error-format", "json"]);
    let (rc, out, err) = zones(planned.to_str().unwrap());
    assert_eq!(rc, 0, "{err}");
    assert!(out.starts_with("controllable"), "{out}");
    // what the automata cannot model: no resource timeline, and none derived (W0334), in
    // either encoding
    for (domain, file, encoding) in [
        ("two_arms_choice.ddl", "two_arms_choice.plan", "paper"),
        ("two_arms_choice.ddl", "two_arms_choice.plan", "plan2tiga"),
    ] {
        let (dom, plan) = (dir.join(domain), dir.join(file));
        let (dom, plan) = (dom.to_str().unwrap(), plan.to_str().unwrap());
        let (rc, _, err) =
            tgac(&["solve", dom, plan, "--algorithm", "zones", "--encoding", encoding]);
        assert_ne!(rc, 0, "{file}: {err}");
        assert!(err.contains("E0526"), "{file}: {err}");
    }
    let platinum = tmp("arms.platinum");
    let (rc, _, err) =
        tgac(&["plan", &dom, &problem, "-o", platinum.to_str().unwrap(), "--to", "platinum"]);
    assert_eq!(rc, 0, "{err}");
    let text = std::fs::read_to_string(&platinum).unwrap();
    assert!(text.contains("Left.arm 6 BEFORE [0, infty] Right.arm 7"), "{text}");
}

/// PLATINUm's plan text has no resource timelines (docs/resources.md, *Resources in
/// PLATINUm's plans*): every `tests/planner/*.plan` with a line `// unit: FILE` is the plan
/// of that unit file without its resource timeline. Its resource tokens are derived from
/// the synchronizations (N0334), and then `tgac check` finds the same profile errors as on
/// the unit plan, and `tgac solve` (zones, auto) gives the same verdict.
#[test]
fn platinum_plans_with_derived_resources_decide_as_their_unit_plans() {
    let mut n = 0;
    for file in Headed::all(&Path::new(ROOT).join("tests/planner")) {
        let Some(unit) = file.header("unit") else { continue };
        let dom = file.domain().display().to_string();
        let (plan, unit) = (file.path.display().to_string(), file.path.with_file_name(unit));
        let unit = unit.display().to_string();
        let codes = |p: &str| {
            let (_, _, err) = tgac(&["check", &dom, p, "--error-format", "json"]);
            let v: Vec<&str> = ["E0332", "E0333", "N0334", "W0332"]
                .into_iter()
                .filter(|c| err.contains(&format!("\"{c}\"")))
                .collect();
            (v, err)
        };
        let ((mine, err), (theirs, _)) = (codes(&plan), codes(&unit));
        assert!(mine.contains(&"N0334") && !mine.contains(&"W0332"), "{plan}: {err}");
        let mine: Vec<&str> = mine.into_iter().filter(|c| *c != "N0334").collect();
        assert_eq!(mine, theirs, "{plan}: the profile's errors as on {unit}");
        for algorithm in ["zones", "auto"] {
            let (rc, a, err) = tgac(&["solve", &dom, &plan, "--algorithm", algorithm]);
            let (_, b, _) = tgac(&["solve", &dom, &unit, "--algorithm", algorithm]);
            assert_eq!(rc, 0, "{plan}: {err}");
            assert_eq!(a.lines().next(), b.lines().next(), "{plan} ({algorithm}) vs {unit}");
        }
        n += 1;
    }
    assert!(n >= 6, "{n} plans");
}

/// The GECKO concurrency problems of PLATINUm's families (`$TGAC_CORPUS`; skipped when
/// unset), whose channels' requirements come from several timelines: the plan `tgac plan`
/// writes in PLATINUm's text (no resource timeline) gets as many requirements derived as
/// its unit plan holds, checks safe and decides as the unit plan; without the precedences
/// between channels that the planner posted, the derived profile is overloaded (E0332).
#[test]
fn gecko_plans_in_platinum_text_derive_their_requirements() {
    let Some(corpus) = support::corpus("PLATINUm's families") else {
        return;
    };
    let families = corpus.join("platinum/families");
    // (folder, problem, whether the planner orders channels apart)
    let cases = [
        ("gecko/domains/aixia15/full_concurrency", "GECKO_g1.pdl", false),
        ("gecko/domains/aixia15/full_concurrency", "GECKO_g4.pdl", true),
        ("ips15/dom/GECKO/CONCURRENCY_FULL", "GECKO_g4.pdl", true),
    ];
    for (folder, problem, ordered) in cases {
        let dir = families.join(folder);
        let dom = dir.join("GECKO_flex10.ddl").display().to_string();
        let problem = dir.join(problem).display().to_string();
        let name = format!("{folder}/{problem}");
        let (platinum, unit) = (tmp("gecko.plan"), tmp("gecko.tplan"));
        for (out, to) in [(&platinum, "platinum"), (&unit, "tgac")] {
            let out = out.to_str().unwrap();
            let (rc, _, err) =
                tgac(&["plan", &dom, &problem, "-o", out, "--to", to, "--timeout", "30"]);
            assert_eq!(rc, 0, "{name}: {err}");
        }
        let requirements = std::fs::read_to_string(&unit).unwrap().matches("REQUIREMENT(").count();
        let (p, u) = (platinum.to_str().unwrap(), unit.to_str().unwrap());
        let (rc, _, err) = tgac(&["check", &dom, p, "--error-format", "json"]);
        assert_eq!(rc, 0, "{name}: {err}");
        let derived = format!("{requirements} resource token");
        assert!(err.contains("\"N0334\"") && err.contains(&derived), "{name}: {err}");
        assert!(!err.contains("W0332") && !err.contains("E0332"), "{name}: {err}");
        let (_, a, err) = tgac(&["solve", &dom, p]);
        let (_, b, _) = tgac(&["solve", &dom, u]);
        assert!(a.starts_with("controllable"), "{name}: {a} {err}");
        assert_eq!(a.lines().next(), b.lines().next(), "{name}");
        let text = std::fs::read_to_string(&platinum).unwrap();
        let unordered: String = text
            .lines()
            .filter(|l| !(l.contains("BEFORE [0, infty]") && l.matches("TM_Channel").count() == 2))
            .map(|l| format!("{l}\n"))
            .collect();
        assert_eq!(unordered != text, ordered, "{name}: the planner's precedences");
        let bare = tmp("gecko_unordered.plan");
        std::fs::write(&bare, unordered).unwrap();
        let (rc, _, err) = tgac(&["check", &dom, bare.to_str().unwrap(), "--error-format", "json"]);
        assert_eq!(rc, i32::from(ordered), "{name}: {err}");
        assert_eq!(err.contains("\"E0332\""), ordered, "{name}: {err}");
    }
}

#[test]
fn timeout_ends_cleanly_with_its_own_message() {
    let problem = format!("{ROOT}/examples/rover/rover_1p1w.pdl");
    let (rc, _, err) =
        tgac(&["plan", &domain(), &problem, "--timeout", "0", "--error-format", "json"]);
    assert_eq!(rc, 3, "{err}");
    assert!(err.contains("E0613") && err.contains("time limit"), "{err}");
}

#[test]
fn the_rover_plan_checks_and_reads_back_the_same_in_both_syntaxes() {
    let problem = format!("{ROOT}/examples/rover/rover_1p1w.pdl");
    let unit = tmp("rover.plan");
    let platinum = tmp("rover.platinum");
    for (path, to) in [(&unit, "tgac"), (&platinum, "platinum")] {
        let (rc, _, err) =
            tgac(&["plan", &domain(), &problem, "-o", path.to_str().unwrap(), "--to", to]);
        assert_eq!(rc, 0, "{err}");
        let (rc, _, err) = tgac(&["check", &domain(), path.to_str().unwrap()]);
        assert_eq!(rc, 0, "{to}: {err}");
        assert!(!err.contains("error"), "{to}: {err}");
    }
    let back = tmp("rover_back.plan");
    let (rc, _, err) = tgac(&[
        "convert",
        platinum.to_str().unwrap(),
        "-o",
        back.to_str().unwrap(),
        "--to",
        "tgac",
        "--domain",
        "Rover",
    ]);
    assert_eq!(rc, 0, "{err}");
    // the tokens without their ids: value, parameters, end and duration bounds
    let tokens = |p: &PathBuf| -> Vec<String> {
        std::fs::read_to_string(p)
            .unwrap()
            .lines()
            .filter_map(|l| l.trim().strip_prefix("TOKEN "))
            .map(|l| l.split_once(' ').unwrap().1.to_string())
            .collect()
    };
    let (a, b) = (tokens(&unit), tokens(&back));
    assert!(!a.is_empty() && a == b, "{a:?} vs {b:?}");
    let (rc, out, err) = tgac(&["solve", &domain(), unit.to_str().unwrap(), "--algorithm", "stnu"]);
    assert_eq!(rc, 0, "{err}");
    assert!(out.starts_with("controllable"), "{out}");
}

/// The GOAC grid (`$TGAC_CORPUS/platinum/goac/`): every cell of
/// `tests/planner/grid.txt` (`CELL EXPECT NODES [SLACK]  // why`) is planned with the
/// paper's nature and a node limit (so the test stays fast in the debug build), and ends
/// as expected: `planned` (a dynamically controllable plan that reads back and checks
/// with no error, and leaves nature the slack the table says) or the code it is refused
/// with.
#[test]
fn every_goac_cell_plans_or_is_refused_with_its_reason() {
    let Some(corpus) = support::corpus("the GOAC grid") else { return };
    let goac = Path::new(&corpus).join("platinum/goac");
    let table = std::fs::read_to_string(Path::new(ROOT).join("tests/planner/grid.txt")).unwrap();
    let limits = tgac::bench::Limits::default();
    let mut failures = Vec::new();
    let mut n = 0;
    for line in table.lines().filter(|l| !l.trim().is_empty() && !l.starts_with('#')) {
        let line = line.split("//").next().unwrap();
        let mut words = line.split_whitespace();
        let (Some(spec), Some(expect), Some(limit)) = (words.next(), words.next(), words.next())
        else {
            panic!("a line is `CELL EXPECT NODES [SLACK]`: {line}");
        };
        let slack: Option<i64> = words.next().map(|w| w.parse().unwrap());
        let cells = tgac::bench::parse_cells(spec).unwrap();
        assert_eq!(cells.len(), 1, "{spec}");
        let cell = cells[0];
        let read = |p: PathBuf| (p.display().to_string(), std::fs::read_to_string(&p).unwrap());
        let d = read(goac.join("dom").join(cell.domain_file()));
        let p = read(goac.join("prob").join(cell.problem_file()));
        let prepared = tgac::bench::run::prepare((&d.0, &d.1), (&p.0, &p.1)).unwrap();
        let mut opts = tgac::planner::Options {
            uncontrollable: limits.uncontrollable.clone(),
            max_nodes: Some(limit.parse().unwrap()),
            name: "plan".into(),
            ..Default::default()
        };
        let outcome = tgac::planner::plan(&prepared.model, &mut opts);
        let got = match &outcome.plan {
            Some(planned) => {
                assert_eq!(planned.executable, tgac::planner::Executable::Controllable, "{spec}");
                // no move to where the robot already is, no pointing it already has
                assert_eq!(outcome.stats.detours, 0, "{spec}");
                let back = tgac::bench::run::reread(&planned.plan, (&d.0, &d.1));
                assert!(back.is_ok(), "{spec}: {:?}", back.err());
                if let Some(slack) = slack
                    && slack != outcome.stats.slack
                {
                    failures.push(format!("{spec}: slack {} for {slack}", outcome.stats.slack));
                }
                "planned".to_string()
            }
            None => outcome
                .diagnostics
                .iter()
                .find(|d| d.severity == tgac::diagnostic::Severity::Error)
                .map_or_else(|| "none".into(), |d| d.code.clone()),
        };
        if got != expect {
            failures.push(format!(
                "{spec}: expected {expect}, got {got} ({} nodes)",
                outcome.stats.nodes
            ));
        }
        n += 1;
    }
    assert_eq!(n, 72, "every cell of the grid has a line");
    assert!(failures.is_empty(), "{failures:#?}");
}

/// The cheap lower bound between two tokens of a timeline (`At` … `At`: one `GoingTo`):
/// the minimum durations of the values between them, and in the copy of the network
/// with nature at its maximum, nature's longest (the rover's `<u> GoingTo` [10, 30]).
#[test]
fn the_gap_bound_counts_natures_longest_durations_where_nature_is_at_its_maximum() {
    let read = |p: &str| {
        let path = format!("{ROOT}/{p}");
        let text = std::fs::read_to_string(&path).unwrap();
        (path, text)
    };
    let (d, p) = (read("examples/rover/rover.ddl"), read("examples/rover/rover_1p1w.pdl"));
    let mut m = tgac::bench::run::prepare((&d.0, &d.1), (&p.0, &p.1)).unwrap().model;
    let sv = m.domain.find_sv("RobotBase.robot_base").unwrap();
    let s = &m.domain.state_vars[sv];
    let (at, going) = (s.find_value("At").unwrap(), s.find_value("GoingTo").unwrap());
    let dur = s.values[going].duration;
    assert_eq!((dur.lb, dur.ub), (10, Some(30)));
    // consistency only: nature has no maximum to take
    assert_eq!(m.gap_lower_bound_at_max(sv, at, at), Some(10));
    m.set_nature(&[]);
    assert_eq!(m.gap_lower_bound(sv, at, at), Some(10));
    assert_eq!(m.gap_lower_bound_at_max(sv, at, at), Some(30));
    assert_eq!(m.gap_lower_bound_at_max(sv, at, going), Some(0));
}

/// A resource token that equals no state variable's token is run by the zones'
/// controller, on its own token automaton: both encodings decide the planner's plan of
/// arms_during.pdl (its requirements within the welds) as the STNU path does,
/// `tgac simulate` takes the zones' controller for the ordered plan whose profile is
/// safe, and `--controller stnu` says why the dispatcher does not run it (E1009).
#[test]
fn a_resource_token_of_its_own_is_run_by_the_zones_controller() {
    let dir = Path::new(ROOT).join("tests/planner");
    let dom = dir.join("arms_during.ddl").display().to_string();
    let problem = dir.join("arms_during.pdl").display().to_string();
    let planned = tmp("arms_during.plan");
    let (rc, _, err) = tgac(&["plan", &dom, &problem, "-o", planned.to_str().unwrap()]);
    assert_eq!(rc, 0, "{err}");
    for encoding in ["paper", "plan2tiga"] {
        let args = ["solve", &dom, planned.to_str().unwrap(), "--algorithm", "zones"];
        let (rc, out, err) = tgac(&[&args[..], &["--encoding", encoding]].concat());
        assert_eq!(rc, 0, "{encoding}: {err}");
        assert!(out.starts_with("controllable"), "{encoding}: {out}");
    }
    let plan = dir.join("arms_during_ordered.tplan").display().to_string();
    let (rc, out, err) = tgac(&["simulate", &dom, &plan, "--runs", "3"]);
    assert_eq!(rc, 0, "{err}");
    assert!(out.contains("3 runs, every constraint met"), "{out}");
    let (rc, _, err) =
        tgac(&["simulate", &dom, &plan, "--controller", "stnu", "--error-format", "json"]);
    assert_ne!(rc, 0, "{err}");
    assert!(err.contains("E1009") && err.contains("q0"), "{err}");
}

/// The fbt problems with a tool change in the middle (docs/planner.md, *Search*: forced
/// content first): cirp17 and itia v5 plan, dynamically controllable, within a few
/// thousand partial plans (898 and 809; before, 123,389 and 142,596 in 2 s without a
/// complete plan). The limit keeps the debug test fast and fails when the heuristic is lost.
#[test]
fn fbt_tool_changes_plan_with_forced_content_first() {
    let Some(corpus) = support::corpus("the fbt problems") else { return };
    let dir = Path::new(&corpus).join("platinum/families/fbt/domains");
    // folder, domain, problem, partial plans at most
    let table = [
        ("cirp17", "cirp-a0-v1.ddl", "cirp.pdl", "3000"),
        ("itia", "itia_v5.ddl", "itia_v5.pdl", "3000"),
    ];
    for (folder, domain, problem, limit) in table {
        let (d, p) = (dir.join(folder).join(domain), dir.join(folder).join(problem));
        let args = ["plan", d.to_str().unwrap(), p.to_str().unwrap(), "--max-nodes", limit];
        let (rc, out, err) = tgac(&[&args[..], &["--format", "json", "-q"]].concat());
        assert_eq!(rc, 0, "{folder}/{problem}: {err}");
        assert!(out.contains("\"executable\":\"controllable\""), "{folder}/{problem}: {out}");
    }
}

/// ico v2 has no dynamically controllable plan (the base's two moves and the camera's two
/// observations at nature's longest pass its horizon, docs/families.md): the interleaved
/// search went through every path of the gaps before the second position (E0905 after
/// 98,684 partial plans); the complete order's probe after 4,000 refutes it at once.
#[test]
fn ico_v2_is_refuted_by_the_probe_of_the_complete_order() {
    let Some(corpus) = support::corpus("the ico problems") else { return };
    let dir = Path::new(&corpus).join("platinum/families/ico/domains/v2");
    let (d, p) = (dir.join("ico_1guest_1mug.ddl"), dir.join("ico_1guest_1mug_1task.pdl"));
    let (rc, _, err) = tgac(&[
        "plan",
        d.to_str().unwrap(),
        p.to_str().unwrap(),
        "--max-nodes",
        "6000",
        "--error-format",
        "json",
    ]);
    assert_eq!(rc, 1, "{err}");
    assert!(err.contains("E0905") && err.contains("`g0`"), "{err}");
}
