//! The lowering: the paper encoding on hand-built IR (the STNU pair, a small rover
//! plan), and the plan2tiga encoding against the translator's own `.xta` outputs.

mod support;

mod builders;
mod syncs;

use builders::*;
use tgac::ir::TokenPoint::Zero;
use tgac::ta::lower::{self, Encoding, Options};
use tgac::ta::*;

fn paper(d: &tgac::ir::Domain, p: &tgac::ir::Plan) -> Network {
    let (net, diags) = lower::lower(Some(d), p, &Options::default());
    assert!(!tgac::diagnostic::has_errors(&diags), "{diags:#?}");
    net.expect("a network")
}

fn corpus() -> Option<std::path::PathBuf> {
    support::corpus("the corpus plans")
}

fn plan2tiga_xta(p: &tgac::ir::Plan) -> String {
    let opts = Options { encoding: Encoding::Plan2tiga, ..Options::default() };
    let (net, diags) = lower::lower(None, p, &opts);
    assert!(!tgac::diagnostic::has_errors(&diags), "{diags:#?}");
    tgac::export::xta::write(&net.expect("network"))
}

/// `.xta` files whose `.plan` changed after the translator ran, so they differ on purpose.
const XTA_OF_ANOTHER_PLAN: &[(&str, &str)] = &[(
    "sample-plan",
    "the .xta has a 6th gv token and two relations (`pm 1 start_before_start pm 2`, \
     `pm 9 end_before_end gv 6`) that are commented out in the .plan",
)];

/// Plans kept upstream because they are wrong.
const REJECTED: &[(&str, &str)] = &[("Errore", "a relation names `pm 10`, which does not exist")];

#[test]
fn plan2tiga_matches_the_translator() {
    let Some(corpus) = corpus() else { return };
    let dir = corpus.join("platinum/plans/examples");
    let mut compared = 0;
    let mut stems: Vec<String> = std::fs::read_dir(&dir)
        .expect("examples")
        .filter_map(|e| {
            e.ok()?.path().file_name()?.to_str()?.strip_suffix(".plan").map(String::from)
        })
        .collect();
    stems.sort();
    for stem in stems {
        let xta = dir.join(format!("{stem}.xta"));
        if !xta.exists() {
            continue;
        }
        let plan = match read_platinum(&dir.join(format!("{stem}.plan"))) {
            Ok(p) => p,
            Err(diags) => {
                let why = REJECTED.iter().find(|(s, _)| *s == stem).map(|(_, w)| w);
                assert!(why.is_some(), "{stem} is rejected: {diags:#?}");
                println!("{stem}: rejected as expected ({})", why.unwrap());
                continue;
            }
        };
        if let Some(mirror) = platinum_mirror(&stem) {
            // the hand-written IR of the first tests agrees with the reader's
            assert_eq!(
                plan2tiga_xta(&mirror),
                plan2tiga_xta(&plan),
                "{stem}: mirror and reader differ"
            );
        }
        let theirs = xta::normalise(xta::parse(&std::fs::read_to_string(&xta).unwrap()));
        let ours = xta::normalise(xta::parse(&plan2tiga_xta(&plan)));
        match XTA_OF_ANOTHER_PLAN.iter().find(|(s, _)| *s == stem) {
            Some((_, why)) => assert_ne!(ours, theirs, "{stem} was expected to differ: {why}"),
            None => assert_eq!(ours, theirs, "{stem}: plan2tiga structure differs"),
        }
        compared += 1;
    }
    assert!(compared >= 8, "compared only {compared} plans");
}

#[test]
fn rover_plans_lower() {
    for (n, w) in [(1, 1), (1, 2), (2, 1), (2, 2), (5, 4)] {
        let net = paper(&rover::rover_domain(), &rover::rover_plan(n, w));
        let s = net.stats();
        println!("{n}p{w}w: {s:?} xml {}", tgac::export::xml::write(&net).len());
        assert!(net.validate().is_empty());
    }
}

fn verdict(net: &Network) -> tgac::solver::game::Verdict {
    let mut opts = tgac::solver::game::Options::default();
    match tgac::solver::game::solve(net, &net.queries[0], &mut opts).expect("solves") {
        tgac::solver::game::Outcome::Decided(s) => s.verdict,
        tgac::solver::game::Outcome::Unknown { .. } => panic!("no verdict"),
    }
}

/// DESIGN.md §4: contingent A→C in [1,3], B−A ∈ [0,2], C−B ∈ [0,1] is dynamically
/// controllable (B at C if C ≤ 2, else at 2); with B−A ∈ [0,1] it is not.
#[test]
fn stnu_pair_verdicts() {
    use tgac::solver::game::Verdict;
    let d = stnu_domain();
    assert_eq!(verdict(&paper(&d, &stnu_plan("dc", 2))), Verdict::Controllable);
    assert_eq!(verdict(&paper(&d, &stnu_plan("not_dc", 1))), Verdict::NotControllable);
}

/// Every lowering code, each from a small wrong input.
#[test]
fn lowering_codes() {
    use tgac::ir::Interval;
    let d = stnu_domain();
    let codes = |p: &tgac::ir::Plan, opts: &Options| -> Vec<String> {
        lower::lower(Some(&d), p, opts).1.into_iter().map(|x| x.code).collect()
    };
    let plain = Options::default();
    let mut p = stnu_plan("x", 2);
    p.timelines[0].name = "Nope.nope".into();
    assert!(codes(&p, &plain).contains(&"E0501".into()));
    let mut p = stnu_plan("x", 2);
    p.timelines[0].tokens[1].value = "Flying".into();
    assert!(codes(&p, &plain).contains(&"E0502".into()));
    // E0503 is no longer emitted: an unallocated token lowers (see `unallocated_intervals`)
    let mut p = stnu_plan("x", 2);
    p.timelines[0].tokens[1].value.clear();
    p.timelines[0].tokens[1].unallocated = true;
    assert!(codes(&p, &plain).is_empty());
    let mut p = stnu_plan("x", 2);
    p.timelines[0].tokens[0].value = "Done".into();
    p.timelines[0].tokens[1].value = "Busy".into();
    assert!(codes(&p, &plain).contains(&"E0504".into()));
    let mut p = stnu_plan("x", 2);
    p.relations.push(rel("BEFORE", 0, Some(99), vec![pc(End(0), Start(99), Interval::ANY_NONNEG)]));
    assert!(codes(&p, &plain).contains(&"E0505".into()));
    let mut p = stnu_plan("x", 2);
    p.relations.push(rel("ENDS-AT", 2, None, vec![pc(Zero, End(2), iv(-5, Some(-1)))]));
    assert!(codes(&p, &plain).contains(&"E0506".into()));
    let mut p = stnu_plan("x", 2);
    p.timelines.iter_mut().for_each(|t| t.tokens.clear());
    p.relations.clear();
    assert!(codes(&p, &plain).contains(&"E0507".into()));
    let bad = Options { uncontrollable: vec!["Nope".into()], ..Options::default() };
    assert!(codes(&stnu_plan("x", 2), &bad).contains(&"E0512".into()));
    let (_, diags) = lower::lower(Some(&rover::rover_domain()), &rover::rover_plan(1, 1), &plain);
    assert!(diags.iter().all(|x| x.code != "W0508"), "{diags:?}");
    assert!(!tgac::diagnostic::has_errors(&diags));
    for code in [
        "E0501", "E0502", "E0503", "E0504", "E0505", "E0506", "E0507", "W0508", "E0510", "E0511",
        "E0512", "E0513", "E0520", "E0521", "E0522", "E0523", "E0524", "W0520",
    ] {
        assert!(tgac::cli::codes::lookup(code).is_some(), "{code} registered");
    }
}

#[test]
fn build_rejects_unknown_formats() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_tgac"))
        .args(["--error-format", "json", "build", "d.ddl", "p.plan", "--emit", "xml,bogus"])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("E0513"));
}

/// Nature's ends are bounded only by the domain: no invariant on nature's planned
/// tokens, and only the domain's lower bound in the guards of their edges.
#[test]
fn nothing_restricts_nature() {
    let d = rover::rover_domain();
    for (n, w) in [(1, 1), (2, 2)] {
        let p = rover::rover_plan(n, w);
        let net = paper(&d, &p);
        for (tl, t) in p.timelines.iter().enumerate().filter(|(_, t)| !t.external) {
            let aut = &net.automata
                [net.find_automaton(&format!("Plan_{}", t.name.replace('.', "_"))).unwrap()];
            for (k, tok) in t.tokens.iter().enumerate() {
                if tok.controllable != Some(false) {
                    continue;
                }
                let sv = &d.state_vars[d.find_sv(&t.name).unwrap()];
                let dom = sv.values[sv.find_value(&tok.value).unwrap()].duration;
                let loc = aut
                    .locations
                    .iter()
                    .position(|l| l.name.starts_with(&format!("t{k}_")))
                    .unwrap();
                assert!(
                    aut.locations[loc].invariant.is_empty(),
                    "{}: invariant on nature's token",
                    tok.id
                );
                for e in aut.edges.iter().filter(|e| e.source == loc) {
                    assert!(!e.controllable, "{tl}/{k}");
                    // the union of the edges' clock guards is the domain's `c >= lb`: each
                    // edge has it, plus at most one requirement atom negated on a violating edge
                    assert!(
                        e.guard.clocks.iter().any(|c| c.rel == Rel::Ge && c.constant == dom.lb)
                    );
                }
            }
        }
    }
}

fn examples() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples")
}

/// The example plans read through the front end lower to the same networks as their
/// IR mirrors (which the snapshots and the benchmark use).
#[test]
fn examples_match_their_mirrors() {
    let dir = examples();
    for (n, w) in [(1, 1), (1, 2), (2, 1), (2, 2)] {
        let plan = dir.join(format!("rover/rover_{n}p{w}w.plan"));
        let (d, p) = load(&dir.join("rover/rover.ddl"), &plan).unwrap_or_else(|e| panic!("{e:#?}"));
        let xta = |d, p| tgac::export::xta::write(&paper(d, p));
        assert_eq!(xta(&d, &p), xta(&rover::rover_domain(), &rover::rover_plan(n, w)), "{n}p{w}w");
    }
    for (name, ub) in [("dc", 2), ("not_dc", 1)] {
        let (d, p) =
            load(&dir.join("stnu/stnu.ddl"), &dir.join(format!("stnu/{name}.plan"))).unwrap();
        let xta = |d, p| tgac::export::xta::write(&paper(d, p));
        assert_eq!(xta(&d, &p), xta(&stnu_domain(), &stnu_plan(name, ub)), "{name}");
    }
}

/// Every example plan (and every plan of `tests/lower/`, over the same domain) whose
/// first line says `// expect: VERDICT` gets that verdict.
#[test]
fn example_verdicts() {
    use tgac::solver::game::Verdict;
    let dir = examples().join("stnu");
    let cases = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/lower");
    let mut seen = 0;
    let entries = std::fs::read_dir(&dir).unwrap().chain(std::fs::read_dir(&cases).unwrap());
    for entry in entries {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        let Some(expect) = text.lines().next().and_then(|l| l.strip_prefix("// expect: ")) else {
            continue;
        };
        let (d, p) = load(&dir.join("stnu.ddl"), &path).unwrap();
        let want = if expect.trim() == "controllable" {
            Verdict::Controllable
        } else {
            Verdict::NotControllable
        };
        assert_eq!(verdict(&paper(&d, &p)), want, "{}", path.display());
        seen += 1;
    }
    assert!(
        seen >= 4,
        "the dc, not_dc and early examples and tests/lower say their verdicts ({seen})"
    );
}

/// The domain's maximal duration of a controller's value is a deadline of the
/// Observer, not an invariant (which would let the controller stop time).
#[test]
fn controller_value_durations_are_observer_deadlines() {
    let mut d = stnu_domain();
    d.state_vars[1].values[0].duration = iv(0, Some(5));
    let net = paper(&d, &stnu_plan("x", 2));
    let sv = &net.automata[net.find_automaton("SV_Exec_exec").unwrap()];
    assert!(sv.locations.iter().all(|l| l.invariant.is_empty()));
    let obs = &net.automata[net.find_automaton("Observer").unwrap()];
    assert!(
        obs.edges.iter().any(|e| e
            .guard
            .clocks
            .iter()
            .any(|c| c.rel == Rel::Gt && c.constant == 5))
    );
    let work = &net.automata[net.find_automaton("SV_Work_work").unwrap()];
    assert_eq!(work.locations[0].invariant.len(), 1, "nature's Busy keeps its invariant");
}

mod random_plans {
    use super::*;
    use proptest::prelude::*;

    fn bounds() -> impl Strategy<Value = (i64, Option<i64>)> {
        (0i64..8, proptest::option::of(0i64..8)).prop_map(|(a, b)| (a, b.map(|b| a + b)))
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]
        /// Any bounds and relations over the STNU domain lower without panic, to a
        /// network whose references resolve and whose XML is well formed.
        #[test]
        fn lowering_is_total(
            ends in proptest::collection::vec(bounds(), 4),
            rels in proptest::collection::vec((0usize..4, 0usize..4, any::<bool>(), -3i64..4, proptest::option::of(0i64..4)), 0..4),
            enc in any::<bool>(),
        ) {
            let mut p = stnu_plan("r", 2);
            for (t, (lb, ub)) in p.timelines.iter_mut().flat_map(|t| t.tokens.iter_mut()).zip(&ends) {
                t.end = iv(*lb, *ub);
            }
            for (a, b, starts, l, u) in rels {
                let from = if starts { Start(a) } else { End(a) };
                p.relations.push(rel("R", a, Some(b), vec![pc(from, End(b), iv(l, u.map(|u| l + u)))]));
            }
            let encoding = if enc { Encoding::Paper } else { Encoding::Plan2tiga };
            let (net, diags) = lower::lower(Some(&stnu_domain()), &p, &Options { encoding, ..Options::default() });
            if let Some(net) = net {
                prop_assert!(net.validate().is_empty());
                let xml = tgac::export::xml::write(&net);
                let mut r = quick_xml::Reader::from_str(&xml);
                loop {
                    match r.read_event() {
                        Ok(quick_xml::events::Event::Eof) => break,
                        Ok(_) => {}
                        Err(e) => prop_assert!(false, "{e}"),
                    }
                }
            } else {
                prop_assert!(tgac::diagnostic::has_errors(&diags));
            }
        }
    }
}

/// The GOAC plans of the corpus with the 5-picture, 20 s domain (horizon 550, the
/// plans' durations): each either lowers or is rejected with coded diagnostics.
#[test]
fn goac_plans_build_or_are_rejected_with_codes() {
    let Some(corpus) = corpus() else { return };
    let domain = corpus.join("platinum/goac/dom/GOAC-Domain-PM3-controll5_20flex.ddl");
    let opts = Options {
        uncontrollable: ["GoingTo", "MovingTo", "TakingPicture", "Communicating"]
            .map(String::from)
            .to_vec(),
        ..Options::default()
    };
    let dir = corpus.join("platinum/plans/goac");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        n += 1;
        match load(&domain, &path) {
            Ok((d, p)) => {
                let (net, diags) = lower::lower(Some(&d), &p, &opts);
                let net = net.unwrap_or_else(|| panic!("{}: {diags:#?}", path.display()));
                println!("{}: {:?}", path.display(), net.stats());
            }
            Err(diags) => {
                assert!(diags.iter().all(|d| d.code.len() == 5), "{diags:?}");
                let codes: Vec<&str> =
                    diags.iter().filter(|d| d.is_error()).map(|d| d.code.as_str()).collect();
                assert!(!codes.is_empty());
                println!("{}: rejected {codes:?}", path.display());
            }
        }
    }
    assert_eq!(n, 5);
}

/// Each controller's token has a committed `due` copy, entered only by nature at the
/// token's deadline, left only by the controller's end edge.
#[test]
fn controller_deadlines_have_a_due_escape() {
    let net = paper(&stnu_domain(), &stnu_plan("dc", 2));
    let aut = &net.automata[net.find_automaton("Plan_Exec_exec").unwrap()];
    let due = aut.find_location("t0_b_due").expect("due copy");
    assert_eq!(aut.locations[due].kind, LocKind::Committed);
    let into: Vec<&Edge> = aut.edges.iter().filter(|e| e.target == due).collect();
    assert!(!into.is_empty() && into.iter().all(|e| !e.controllable));
    let plan_clock = net.clocks.iter().position(|c| c.name == "plan_clock").unwrap();
    assert!(into.iter().any(|e| e.guard.clocks.contains(&ClockAtom::new(plan_clock, Rel::Ge, 2))));
    let out: Vec<&Edge> = aut.edges.iter().filter(|e| e.source == due).collect();
    assert_eq!(out.len(), 1);
    assert!(out[0].controllable && out[0].target == aut.find_location("t1_b_done").unwrap());
    let inv = &aut.locations[aut.find_location("t0_b").unwrap()].invariant;
    assert!(inv.contains(&UpperBound { clock: plan_clock, minus: None, bound: 2 }));
}

/// The consistent GOAC plan: its containment relations (lower bound 0 between events
/// of two timelines) read the timeline clocks, and the controller's bounds implied by
/// the others are not emitted, so it needs 12 clocks (19 before: one pool clock per
/// containment).
#[test]
fn goac_consistent_plan_needs_few_clocks() {
    let Some(corpus) = corpus() else { return };
    let domain = corpus.join("platinum/goac/dom/GOAC-Domain-PM3-controll2_20flex.ddl");
    let plan = corpus.join("platinum/plans/goac/20160524_180149_goac-2g-1wind_p.plan");
    let (d, p) = load(&domain, &plan).unwrap_or_else(|e| panic!("{e:#?}"));
    let net = paper(&d, &p);
    assert!(net.clocks.len() <= 12, "{} clocks", net.clocks.len());
    // the plan writes its joins (MEETS); RobotBase's first token, the fact `At` whose
    // duration bound is its end bound, starts at 0 (no unallocated interval before it),
    // and its duration equals its end: no duration invariant is left there
    let plan_rb = net.find_automaton("Plan_RobotBase").expect("Plan_RobotBase");
    let first = &net.automata[plan_rb].locations[0];
    assert!(!first.name.contains("gap"), "{}", first.name);
    assert!(first.invariant.is_empty(), "{:?}", first.invariant);
}

/// PLATINUm's exporter writes ground values as `Value-p1-p2`; the lowering reads them
/// as the plan checks do (`plan::split_value`), not as unknown values.
#[test]
fn platinum_value_names_with_parameters_resolve() {
    let text = "horizon = 60\nplan { timelines { RobotBase { token 1 { At-0-0 [1, 10] [1, 10] }\n\
                token 2 { GoingTo--3-5 [11, 40] [10, 30] } token 3 { At--3-5 [60, 60] [1, infty] } } } }";
    let lib = tgac::sema::standard_library().0;
    let (plan, diags) = tgac::plan::read_platinum(Default::default(), text, &lib);
    let plan = plan.unwrap_or_else(|| panic!("{diags:?}"));
    let (res, diags) = lower::resolve(&builders::rover::rover_domain(), &plan, &Options::default());
    let res = res.unwrap_or_else(|| panic!("{diags:?}"));
    assert!(res.token_value.iter().all(Option::is_some), "{:?}", res.token_value);
}

/// A two-timeline domain for the release of the last token: `Arm.arm` (nature's
/// `Move` [2, 4], the controller's `Rest` with the given minimal duration) and
/// `Clock.tick`, whose one token lasts until the horizon.
fn release_domain(rest_lb: i64) -> tgac::ir::Domain {
    tgac::ir::Domain {
        name: "Release".into(),
        origin_time: 0,
        horizon: 10,
        state_vars: vec![
            sv(
                "Arm",
                "arm",
                false,
                &[
                    V("Move", iv(2, Some(4)), false, &["Rest"]),
                    V("Rest", iv(rest_lb, INF), true, &["Move"]),
                ],
            ),
            sv("Clock", "tick", false, &[V("Idle", iv(0, INF), true, &[])]),
        ],
        syncs: Vec::new(),
        par_types: Vec::new(),
        resources: Vec::new(),
        origin: o("Release"),
    }
}

fn release_plan(arm: Vec<tgac::ir::Token>) -> tgac::ir::Plan {
    tgac::ir::Plan {
        name: "release".into(),
        domain: "Release".into(),
        horizon: 10,
        timelines: vec![
            timeline("Arm.arm", false, arm),
            timeline(
                "Clock.tick",
                false,
                vec![tok("i", "Idle", iv(10, Some(10)), iv(10, Some(10)), None)],
            ),
        ],
        relations: Vec::new(),
        resources: Vec::new(),
        resource_relations: Vec::new(),
        origin: o("release"),
    }
}

/// The last token of a timeline ends into the StateVar's `released` location (no
/// invariant): a nature's value ending before the horizon does not block time (it
/// did, through `c <= ub` of the value, and the controller lost), and the domain's
/// minimal duration of the last value is a guard of its end.
#[test]
fn last_token_releases_its_state_variable() {
    use tgac::solver::game::Verdict::{self, *};
    // nature's Move ending in `end`, lasting [2, 4] (the domain's) or less
    let m = |end: (i64, Option<i64>), u| {
        tok("m", "Move", iv(end.0, end.1), iv(2, end.1.map(|e| e.min(4))), u)
    };
    // the controller's Rest ending at `end`, lasting at least the domain's `lb` (as
    // the plan checks require of a token: within its value's duration)
    let r = |id: &str, end: i64, lb: i64| tok(id, "Rest", iv(end, Some(end)), iv(lb, INF), None);
    let cases: Vec<(&str, i64, Vec<tgac::ir::Token>, Verdict)> = vec![
        (
            "nature's last token before the horizon",
            0,
            vec![m((2, Some(4)), Some(false))],
            Controllable,
        ),
        (
            "nature's last token, plan tighter than the domain",
            0,
            vec![m((2, Some(3)), Some(false))],
            NotControllable,
        ),
        (
            "after a controller's token",
            0,
            vec![r("r0", 3, 0), m((5, Some(7)), Some(false))],
            Controllable,
        ),
        (
            "controller's last token within its minimal duration",
            3,
            vec![r("r0", 3, 3)],
            Controllable,
        ),
        (
            "controller's last token shorter than its minimal duration",
            3,
            vec![r("r0", 2, 3)],
            NotControllable,
        ),
    ];
    for (what, rest_lb, arm, expected) in cases {
        let d = release_domain(rest_lb);
        let net = paper(&d, &release_plan(arm));
        assert_eq!(verdict(&net), expected, "{what}");
    }
    // the structure: the last end sends `release_Arm_arm`, the StateVar leaves Move for
    // `released` (no invariant) with the domain's guard, as nature's edge
    let net = paper(&release_domain(0), &release_plan(vec![m((2, Some(4)), Some(false))]));
    let chan = net.channels.iter().position(|c| c.name == "release_Arm_arm").expect("channel");
    let plan = &net.automata[net.find_automaton("Plan_Arm_arm").unwrap()];
    let goal = plan.find_location("goal").unwrap();
    assert!(
        plan.edges
            .iter()
            .filter(|e| e.target == goal)
            .all(|e| e.sync.is_some_and(|s| s.channel == chan && s.dir == SyncDir::Send))
    );
    let sv = &net.automata[net.find_automaton("SV_Arm_arm").unwrap()];
    let released = sv.find_location("released").expect("released location");
    assert!(sv.locations[released].invariant.is_empty());
    let into: Vec<&Edge> = sv.edges.iter().filter(|e| e.target == released).collect();
    assert_eq!(into.len(), 1);
    assert_eq!(into[0].source, sv.find_location("Move").unwrap());
    assert!(!into[0].controllable);
    assert!(into[0].guard.clocks.iter().any(|c| c.rel == Rel::Ge && c.constant == 2));
}

/// `--uncontrollable` names a value everywhere (`Go`) or on one state variable,
/// qualified by its component, its timeline or both (`A.Go`, `a.Go`, `A.a.Go`);
/// names that match no value are E0512.
#[test]
fn uncontrollable_names_may_be_qualified() {
    let go = |c: &str, t: &str| {
        sv(
            c,
            t,
            false,
            &[V("Go", iv(1, Some(3)), true, &["Stop"]), V("Stop", iv(1, INF), true, &["Go"])],
        )
    };
    let d = tgac::ir::Domain {
        name: "Two".into(),
        origin_time: 0,
        horizon: 20,
        state_vars: vec![go("A", "a"), go("B", "b")],
        syncs: Vec::new(),
        par_types: Vec::new(),
        resources: Vec::new(),
        origin: o("Two"),
    };
    let tl = |name: &str| {
        timeline(
            name,
            false,
            vec![
                tok("g", "Go", iv(1, Some(3)), iv(1, Some(3)), None),
                tok("s", "Stop", iv(20, Some(20)), iv(1, INF), None),
            ],
        )
    };
    let p = tgac::ir::Plan {
        name: "two".into(),
        domain: "Two".into(),
        horizon: 20,
        timelines: vec![tl("A.a"), tl("B.b")],
        relations: Vec::new(),
        resources: Vec::new(),
        resource_relations: Vec::new(),
        origin: o("two"),
    };
    // entries → controllability of (A's Go, B's Go), or None for E0512
    type Case = (&'static [&'static str], Option<(bool, bool)>);
    let cases: [Case; 10] = [
        (&[], Some((true, true))),
        (&["Go"], Some((false, false))),
        (&["A.Go"], Some((false, true))),
        (&["a.Go"], Some((false, true))),
        (&["A.a.Go"], Some((false, true))),
        (&["B.Go", "A.Go"], Some((false, false))),
        (&["b.Go"], Some((true, false))),
        (&["C.Go"], None),
        (&["A.Nope"], None),
        (&["A.b.Go"], None),
    ];
    for (entries, expected) in cases {
        let opts = Options {
            uncontrollable: entries.iter().map(|s| s.to_string()).collect(),
            ..Options::default()
        };
        let (res, diags) = lower::resolve(&d, &p, &opts);
        match expected {
            Some((a, b)) => {
                let res = res.unwrap_or_else(|| panic!("{entries:?}: {diags:?}"));
                assert_eq!(res.token_controllable, vec![a, true, b, true], "{entries:?}");
            }
            None => {
                assert!(res.is_none(), "{entries:?}");
                let e = diags.iter().find(|x| x.code == "E0512");
                let e = e.unwrap_or_else(|| panic!("{entries:?}: {diags:?}"));
                if entries == ["C.Go"] {
                    // the qualified names that would have matched
                    assert_eq!(e.help.as_deref(), Some("the domain has A.Go, B.Go"));
                }
            }
        }
    }
    // the plan2tiga encoding without a domain reads qualified entries by timeline name
    let opts = Options { encoding: Encoding::Plan2tiga, uncontrollable: vec!["A.a.Go".into()] };
    let (net, _) = lower::lower(None, &p, &opts);
    let net = net.expect("a network");
    let ctl = |name: &str| {
        let a = &net.automata[net.find_automaton(name).unwrap()];
        a.edges.iter().any(|e| !e.controllable)
    };
    assert!(ctl("A_a") && !ctl("B_b"));
}

/// The GOAC plan's lost play in small: the domain asks `Arm.Move DURING
/// Window.Visible`; the plan's last Arm token is a Move inside the window, and the
/// window closes later. Once the last token ends the state variable is released, so
/// the Observer's check of the synchronization does not fire when the window closes
/// (it did: the StateVar stayed in Move for ever).
#[test]
fn a_released_trigger_is_not_checked_against_its_synchronization() {
    use tgac::ir::{SyncBody, SyncTarget, Synchronization};
    let mut d = release_domain(0);
    // the controller's Move: no invariant, so only the synchronization can fail it
    d.state_vars[0].values[0].controllable = true;
    d.state_vars.push(sv(
        "Window",
        "window",
        true,
        &[V("Visible", iv(1, INF), false, &["None"]), V("None", iv(1, INF), false, &["Visible"])],
    ));
    let body = SyncBody {
        trigger_args: Vec::new(),
        constraints: Vec::new(),
        targets: vec![SyncTarget {
            var: "w".into(),
            sv: 2,
            value: 0,
            flag: None,
            args: Vec::new(),
            origin: o("w"),
        }],
        relations: vec![during_rel()],
        uses: Vec::new(),
        use_relations: Vec::new(),
        origin: o("body"),
    };
    d.syncs.push(Synchronization { sv: 0, value: 0, bodies: vec![body], origin: o("sync") });
    let mut p = release_plan(vec![tok("m", "Move", iv(2, Some(4)), iv(2, Some(4)), None)]);
    p.timelines.push(timeline(
        "Window.window",
        true,
        vec![
            tok("v", "Visible", iv(5, Some(5)), iv(5, Some(5)), None),
            tok("n", "None", iv(10, Some(10)), iv(5, Some(5)), None),
        ],
    ));
    let (net, diags) = lower::lower(Some(&d), &p, &Options::default());
    assert!(!tgac::diagnostic::has_errors(&diags), "{diags:#?}");
    assert_eq!(verdict(&net.expect("a network")), tgac::solver::game::Verdict::Controllable);
}

/// The trigger (token 0) DURING target 1, with lower bounds 0.
fn during_rel() -> tgac::ir::Relation {
    rel(
        "DURING",
        0,
        Some(1),
        vec![pc(Start(1), Start(0), iv(0, None)), pc(End(0), End(1), iv(0, None))],
    )
}

/// A PLATINUm plan over the STNU domain whose `Work` timeline starts late: `c` (nature's
/// `Busy`, [1, 3]) must start when `b` ends, at 2 (`BEFORE [0, 0]`), so an unallocated
/// interval of the controller's lies before it. `END` is `c`'s end bound.
fn late_work(end: &str) -> String {
    format!(
        "horizon = 10
plan {{
  timelines {{
    Work {{ token 1 uncontrollable {{ Busy {end} [1, 3] }} token 2 {{ Done [10, 10] [0, 10] }} }}
    Exec {{ token 1 {{ Wait [2, 2] [2, 2] }} token 2 {{ Fired [10, 10] [0, 10] }} }}
  }}
  relations {{
    Work 1 MEETS Work 2
    Exec 1 MEETS Exec 2
    Exec 1 BEFORE [0, 0] Work 1
  }}
}}"
    )
}

/// Unallocated intervals in both encodings, each case checked by hand:
/// - `c` may end in [3, 5]: it starts at 2 and nature takes 1 to 3: controllable;
/// - `c` must end in [3, 4]: nature may take 3 and end at 5: not controllable in the
///   paper encoding (nature's bounds are requirements there); the plan2tiga encoding,
///   which makes them guards of nature's own edges, builds it too;
/// - an explicit `unallocated` token between two values lowers in the paper encoding
///   (E0503 before): the controller ends the gap in [4, 6], then `Done`.
#[test]
fn unallocated_intervals() {
    use tgac::solver::game::Verdict;
    let d = stnu_domain();
    let read = |text: &str| {
        let (p, diags) = tgac::plan::read_platinum(
            tgac::source::FileId(0),
            text,
            &tgac::sema::standard_library().0,
        );
        assert!(!tgac::diagnostic::has_errors(&diags), "{diags:#?}");
        let p = p.expect("a plan");
        assert!(tgac::plan::check(&p, &d).is_empty(), "{:#?}", tgac::plan::check(&p, &d));
        p
    };
    let wide = read(&late_work("[3, 5]"));
    assert!(!wide.timelines[0].tokens[0].joined, "Work's first token starts late");
    let net = paper(&d, &wide);
    assert!(net.automata.iter().any(|a| a.locations.iter().any(|l| l.name.starts_with("t0_gap"))));
    assert_eq!(verdict(&net), Verdict::Controllable);
    let narrow = read(&late_work("[3, 4]"));
    assert_eq!(verdict(&paper(&d, &narrow)), Verdict::NotControllable);
    let opts = Options { encoding: Encoding::Plan2tiga, ..Options::default() };
    let (t2p, diags) = lower::lower(Some(&d), &narrow, &opts);
    assert!(!tgac::diagnostic::has_errors(&diags), "{diags:#?}");
    let t2p = t2p.expect("plan2tiga network");
    let work = t2p.automata.iter().find(|a| a.name == "Work").expect("Work's process");
    let names: Vec<&str> = work.locations.iter().map(|l| l.name.as_str()).collect();
    assert_eq!(names, ["start", "Workgap_1", "Work1", "Work2", "finish"]);
    let explicit = read(
        "horizon = 10
plan { timelines {
  Work { token 1 uncontrollable { Busy [1, 3] [1, 3] } unallocated 2 { [4, 6] } token 3 { Done [10, 10] [0, 10] } }
  Exec { token 1 { Wait [2, 2] [2, 2] } token 2 { Fired [10, 10] [0, 10] } } } }",
    );
    assert_eq!(verdict(&paper(&d, &explicit)), Verdict::Controllable);
}
