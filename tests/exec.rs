//! The executive and `tgac simulate`: runs of the controllers of the example plans
//! against every kind of nature meet every constraint, seeded runs are
//! reproducible, the plan-level monitor catches a controller that breaks a
//! requirement, and each code of the stage (E1001-E1007) is produced where it
//! should be.

mod builders;
mod support;

use tgac::diagnostic::Diagnostic;
use tgac::exec::simulate::{self, NatureMode, SimOptions};
use tgac::exec::{self, Controller, Executive, Next, PlanModel, Step, Tick, TokenId, Who};
use tgac::ir::{Domain, Plan};
use tgac::solver::strategy::{Player, Strategy};
use tgac::solver::{self, Decision, Options, Verdict};
use tgac::ta::lower;
use tgac::ta::{Network, Query};

const MODES: [NatureMode; 4] =
    [NatureMode::Random, NatureMode::Earliest, NatureMode::Latest, NatureMode::Adversarial];

fn example(dir: &str, domain: &str, plan: &str) -> (Domain, Plan) {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples").join(dir);
    builders::load(&root.join(domain), &root.join(plan)).unwrap_or_else(|e| panic!("{e:#?}"))
}

fn stnu(name: &str) -> (Domain, Plan) {
    example("stnu", "stnu.ddl", &format!("{name}.plan"))
}

fn network(d: &Domain, p: &Plan) -> Network {
    let (net, diags) = lower::lower(Some(d), p, &lower::Options::default());
    assert!(!tgac::diagnostic::has_errors(&diags), "{diags:#?}");
    net.expect("a network")
}

/// The verdict and, when controllable, the checked strategy.
fn solve(net: &Network) -> (Verdict, Option<Strategy>) {
    let q = &net.queries[0];
    match solver::decide(net, q, &mut Options::default(), true).expect("solves") {
        Decision::Decided { verdict, evidence, .. } => {
            let s = evidence.expect("evidence").strategy;
            (verdict, (s.player == Player::Controller).then_some(s))
        }
        Decision::Unknown { limit, .. } => panic!("no verdict: {limit}"),
    }
}

fn run_sims(d: &Domain, p: &Plan, opts: &SimOptions) -> Result<simulate::Report, Box<Diagnostic>> {
    let net = network(d, p);
    let (verdict, strat) = solve(&net);
    assert_eq!(verdict, Verdict::Controllable);
    let (model, ctl) =
        exec::zone_controller(&net, &net.queries[0], strat.unwrap(), p, Some(d), 10)?;
    Ok(simulate::simulate(ctl, &model, opts)?)
}

/// The DC plan of DESIGN.md §4: every run of every nature meets every constraint;
/// c (nature's, in [1, 3]) and b (the executive's, by 2, with c - b in [0, 1]) end as
/// the hand solution says: b at c when c comes by 2, else at 2.
#[test]
fn dc_plan_runs_meet_every_constraint() {
    let (d, p) = stnu("dc");
    for nature in MODES {
        for seed in 0..3 {
            let opts = SimOptions { runs: 30, seed, nature };
            let report = run_sims(&d, &p, &opts).unwrap_or_else(|e| panic!("{nature:?}: {e:#?}"));
            assert_eq!(report.runs.len(), 30);
            for r in &report.runs {
                let at = |tok: TokenId| r.trace.iter().find(|e| e.token == tok).unwrap().time;
                let (c, b) = (at(0), at(2));
                assert_eq!(b, c.min(20), "{nature:?} {:?}", r.trace);
                assert_eq!(r.completion, c.max(b) as f64 / 10.0);
            }
            let s = &report.summary;
            assert!(1.0 <= s.min && s.max <= 3.0 && s.min <= s.mean && s.mean <= s.max, "{s:?}");
        }
    }
    let earliest = run_sims(&d, &p, &SimOptions { runs: 3, seed: 0, nature: NatureMode::Earliest });
    assert_eq!(earliest.unwrap().summary.mean, 1.0);
    let latest = run_sims(&d, &p, &SimOptions { runs: 3, seed: 0, nature: NatureMode::Latest });
    assert_eq!(latest.unwrap().summary.mean, 3.0);
}

#[test]
fn seeded_runs_are_reproducible() {
    let (d, p) = stnu("dc");
    let traces = |seed| {
        let opts = SimOptions { runs: 10, seed, nature: NatureMode::Random };
        let r = run_sims(&d, &p, &opts).unwrap();
        r.runs.into_iter().map(|r| r.trace).collect::<Vec<_>>()
    };
    assert_eq!(traces(7), traces(7));
    assert_ne!(traces(7), traces(8));
}

/// The rover plans: 20 runs under each nature, all monitored.
#[test]
fn rover_plans_run_under_every_nature() {
    for plan in ["rover_1p1w.plan", "rover_2p2w.plan"] {
        let (d, p) = example("rover", "rover.ddl", plan);
        for nature in MODES {
            let opts = SimOptions { runs: 20, seed: 1, nature };
            let r = run_sims(&d, &p, &opts).unwrap_or_else(|e| panic!("{plan} {nature:?}: {e:#?}"));
            assert!(r.summary.min > 0.0 && r.summary.max <= p.horizon as f64, "{:?}", r.summary);
        }
    }
}

/// The executive fed by hand: it waits for b's deadline (2), and ends b as soon as
/// nature ends c before it.
#[test]
fn executive_reacts_to_observations() {
    let (d, p) = stnu("dc");
    let net = network(&d, &p);
    let strat = solve(&net).1.unwrap();
    let (model, ctl) =
        exec::zone_controller(&net, &net.queries[0], strat, &p, Some(&d), 10).unwrap();
    let mut ex = Executive::new(ctl, &model);
    assert_eq!(ex.step(0).unwrap(), Step { ended: vec![], next: Next::At(20) });
    ex.observe(15, 0).unwrap();
    assert_eq!(ex.step(15).unwrap().ended, vec![2]);
    // A controllable token cannot be observed: E1005.
    ex.reset();
    assert_eq!(ex.observe(5, 2).unwrap_err().code, "E1005");
    // Nature's token before its duration allows (c in [1, 3]): E1005.
    ex.reset();
    assert_eq!(ex.observe(5, 0).unwrap_err().code, "E1005");
    assert_eq!(ex.trace().len(), 0);
    ex.reset();
    ex.observe(12, 0).unwrap();
    assert_eq!(ex.trace()[0].by, Who::Nature);
}

/// A controller that ends `b` at once, whatever happens.
struct Hasty {
    done: bool,
}

impl Controller for Hasty {
    fn reset(&mut self) {
        self.done = false;
    }
    fn observe(&mut self, _: Tick, _: TokenId) -> Result<(), Diagnostic> {
        Ok(())
    }
    fn decide(&mut self, _: Tick) -> Result<Step, Diagnostic> {
        let ended = if self.done { vec![] } else { vec![2] };
        self.done = true;
        Ok(Step { ended, next: Next::Event })
    }
}

fn stnu_model(name: &str) -> (Plan, PlanModel) {
    let (d, p) = stnu(name);
    let net = network(&d, &p);
    let strat = Strategy { player: Player::Controller, states: vec![] };
    let (model, _) = exec::zone_controller(&net, &net.queries[0], strat, &p, Some(&d), 10).unwrap();
    (p, model)
}

/// The plan-level monitor is the controller's judge: ending b at 0 and c at 2
/// breaks `b END-END [0, 1] c` (E1003); with nature at 1 it holds.
#[test]
fn monitor_catches_a_broken_requirement() {
    let (_, model) = stnu_model("dc");
    let mut ex = Executive::new(Hasty { done: false }, &model);
    assert_eq!(ex.step(0).unwrap().ended, vec![2]);
    let err = ex.observe(20, 0).unwrap_err();
    assert_eq!(err.code, "E1003", "{err:#?}");
    assert!(err.message.contains("end of c - end of b in [0, 1]"), "{}", err.message);
    ex.reset();
    ex.step(0).unwrap();
    ex.observe(10, 0).unwrap();
    // Time passing beyond an upper bound is caught before the event: c by 3.
    ex.reset();
    ex.step(0).unwrap();
    assert_eq!(ex.step(31).unwrap_err().code, "E1003");
}

/// A controller that waits for nature when nothing runs: the simulation says the run
/// does not progress (E1007).
#[test]
fn a_run_that_does_not_progress_is_e1007() {
    let (_, mut model) = stnu_model("dc");
    model.tokens.iter_mut().for_each(|t| t.controllable = true);
    let err = simulate::simulate(Hasty { done: false }, &model, &SimOptions::default());
    assert_eq!(err.unwrap_err().code, "E1007");
}

/// A strategy without rules leaves the zone controller with nothing to do: E1004.
#[test]
fn a_strategy_without_rules_is_e1004() {
    let (d, p) = stnu("dc");
    let net = network(&d, &p);
    let strat = Strategy { player: Player::Controller, states: vec![] };
    let (model, ctl) =
        exec::zone_controller(&net, &net.queries[0], strat, &p, Some(&d), 10).unwrap();
    let err = simulate::simulate(ctl, &model, &SimOptions::default()).unwrap_err();
    assert_eq!(err.code, "E1004", "{err:#?}");
}

/// A network that does not come from the plan: E1002.
#[test]
fn a_network_without_the_plans_tokens_is_e1002() {
    let (d, p) = stnu("dc");
    let mut b = tgac::ta::builder::NetBuilder::new("other");
    let a = b.automaton("A");
    let l = b.loc(a, "l");
    let net = b.build();
    let q = Query::Reach { goal: tgac::ta::Prop::At(a, l) };
    let strat = Strategy { player: Player::Controller, states: vec![] };
    let err = exec::zone_controller(&net, &q, strat, &p, Some(&d), 10).err().unwrap();
    assert_eq!(err.code, "E1002");
}

fn tgac(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_tgac"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(args)
        .output()
        .expect("runs tgac")
}

/// The command: the DC plan's runs in JSON, the not-DC plan refused with E1001, a
/// solve stopped at a limit refused with E0612 (exit 3).
#[test]
fn simulate_command() {
    let dir = "examples/stnu/";
    let out = tgac(&[
        "simulate",
        &format!("{dir}stnu.ddl"),
        &format!("{dir}dc.plan"),
        "--runs",
        "4",
        "--seed",
        "3",
        "--format",
        "json",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["runs"].as_array().unwrap().len(), 4);
    assert_eq!(v["runs"][0]["trace"].as_array().unwrap().len(), 4);
    assert!(v["summary"]["mean"].as_f64().unwrap() >= 1.0);
    let again = tgac(&[
        "simulate",
        &format!("{dir}stnu.ddl"),
        &format!("{dir}dc.plan"),
        "--runs",
        "4",
        "--seed",
        "3",
        "--format",
        "json",
    ]);
    assert_eq!(out.stdout, again.stdout);

    let out = tgac(&["simulate", &format!("{dir}stnu.ddl"), &format!("{dir}not_dc.plan")]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("E1001") && err.contains("not controllable"), "{err}");

    let out = tgac(&[
        "simulate",
        &format!("{dir}stnu.ddl"),
        &format!("{dir}dc.plan"),
        "--max-states",
        "1",
    ]);
    assert_eq!(out.status.code(), Some(3));
    assert!(String::from_utf8_lossy(&out.stderr).contains("E0612"));
}

/// The time-optimal controller of `early.plan` (b at or after c, last tokens free):
/// its worst-case makespan is 3 (nature's latest c), and in every run it ends b and
/// both last tokens at the instant nature ends c; against the latest nature the
/// run takes exactly the bound.
#[test]
fn time_optimal_plan_ends_tokens_as_early_as_nature_allows() {
    use tgac::solver::optimal::{TimeOutcome, time_optimal};
    let (d, p) = stnu("early");
    let net = network(&d, &p);
    let target = exec::makespan_target(&net, &p).unwrap();
    let outcome = time_optimal(&net, &net.queries[0], Some(&target), &mut Options::default());
    let Ok(TimeOutcome::Optimal { bound, net: n, query: q, evidence, .. }) = outcome else {
        panic!("no optimum")
    };
    assert_eq!(bound, 3);
    for nature in MODES {
        let (model, ctl) =
            exec::zone_controller(&n, &q, evidence.strategy.clone(), &p, Some(&d), 10).unwrap();
        let opts = SimOptions { runs: 10, seed: 5, nature };
        let report = simulate::simulate(ctl, &model, &opts).unwrap();
        for r in &report.runs {
            let c = r.trace.iter().find(|e| e.token == 0).unwrap().time;
            assert!(r.trace.iter().all(|e| e.time == c), "{nature:?} {:?}", r.trace);
            assert!(r.completion <= bound as f64);
        }
        if nature == NatureMode::Latest {
            assert_eq!(report.summary.max, bound as f64);
        }
    }
    // The plain plan `dc`: b must come by 2 and c by 3, so its makespan bound is 3 too.
    let (d, p) = stnu("dc");
    let net = network(&d, &p);
    let target = exec::makespan_target(&net, &p).unwrap();
    let outcome = time_optimal(&net, &net.queries[0], Some(&target), &mut Options::default());
    assert!(matches!(outcome, Ok(TimeOutcome::Optimal { bound: 3, .. })));
}

/// `solve --objective time` reports the bound; `build --objective time` writes the
/// query as `control_t*:` in the .q and in the XML.
#[test]
fn time_objective_commands() {
    let dir = "examples/stnu/";
    let out = tgac(&[
        "solve",
        &format!("{dir}stnu.ddl"),
        &format!("{dir}early.plan"),
        "--objective",
        "time",
        "--format",
        "json",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["verdict"], "controllable");
    assert_eq!(v["time_bound"], 3);
    let tmp = std::env::temp_dir().join(format!("tgac-time-{}", std::process::id()));
    let out = tgac(&[
        "build",
        &format!("{dir}stnu.ddl"),
        &format!("{dir}dc.plan"),
        "--objective",
        "time",
        "--emit",
        "xml,q",
        "-o",
        tmp.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let q = std::fs::read_to_string(tmp.join("dc.q")).unwrap();
    assert!(q.starts_with("control_t*: A[ Observer.OK U "), "{q}");
    let xml = std::fs::read_to_string(tmp.join("dc.xml")).unwrap();
    assert!(xml.contains("<formula>control_t*: A[ Observer.OK U "), "{xml}");
    std::fs::remove_dir_all(&tmp).unwrap();
}

/// `--gantt` on check, solve and simulate writes an SVG with a row per timeline
/// (and, for simulate, the runs' ends); a network file has no plan to draw (W1001).
#[test]
fn gantt_charts() {
    let tmp = std::env::temp_dir().join(format!("tgac-gantt-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let (ddl, plan) = ("examples/stnu/stnu.ddl", "examples/stnu/dc.plan");
    for cmd in ["check", "solve", "simulate"] {
        let svg = tmp.join(format!("{cmd}.svg"));
        let out = tgac(&[cmd, ddl, plan, "--gantt", svg.to_str().unwrap(), "--gantt-relations"]);
        assert!(out.status.success(), "{cmd}: {}", String::from_utf8_lossy(&out.stderr));
        let text = std::fs::read_to_string(&svg).unwrap();
        assert!(
            text.starts_with("<svg") && text.contains("Work.work") && text.contains("Exec.exec")
        );
        assert!(text.contains("c (u)"), "nature's token marked");
        let runs = text.contains("with 20 runs");
        assert_eq!(runs, cmd == "simulate", "{cmd}");
    }
    let net = tmp.join("net");
    assert!(
        tgac(&["build", ddl, plan, "--emit", "json", "-o", net.to_str().unwrap()]).status.success()
    );
    let svg = tmp.join("net.svg");
    let out =
        tgac(&["solve", net.join("dc.json").to_str().unwrap(), "--gantt", svg.to_str().unwrap()]);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("W1001"));
    assert!(!svg.exists());
    std::fs::remove_dir_all(&tmp).unwrap();
}

/// `build --emit svg` draws the automata with Graphviz when `dot` is installed, and
/// says that it is not (E1011) otherwise, writing the other formats anyway.
#[test]
fn emit_svg_needs_graphviz() {
    let tmp = std::env::temp_dir().join(format!("tgac-svg-{}", std::process::id()));
    let out = tgac(&[
        "build",
        "examples/stnu/stnu.ddl",
        "examples/stnu/dc.plan",
        "--emit",
        "q,svg",
        "-o",
        tmp.to_str().unwrap(),
    ]);
    let has_dot = std::process::Command::new("dot").arg("-V").output().is_ok();
    assert!(tmp.join("dc.q").exists());
    if has_dot {
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let svg = std::fs::read_to_string(tmp.join("dc.svg")).unwrap();
        assert!(svg.contains("<svg") && svg.contains("Plan_Work_work"));
    } else {
        assert_eq!(out.status.code(), Some(1));
        assert!(String::from_utf8_lossy(&out.stderr).contains("E1011"));
        assert!(!tmp.join("dc.svg").exists());
    }
    std::fs::remove_dir_all(&tmp).unwrap();
}

/// The STNU dispatcher plugs into the same executive: on the DC plan its runs meet
/// every constraint and follow the hand solution under every nature, with the same
/// traces as the zone controller's; the not-DC plan has no dispatcher (E1001).
#[test]
fn stnu_dispatcher_as_controller() {
    use tgac::exec::dispatch::{Stnu, stnu_controller};
    let (d, p) = stnu("dc");
    let net = network(&d, &p);
    let strat = solve(&net).1.unwrap();
    for nature in MODES {
        let opts = SimOptions { runs: 20, seed: 2, nature };
        let Stnu::Controller(ctl, controllable) = stnu_controller(&p, &d, &Default::default(), 10)
        else {
            panic!("dc is a DC STNU")
        };
        let model = exec::plan_model(&p, Some(&d), &controllable, 10);
        let by_stnu = simulate::simulate(ctl, &model, &opts).unwrap();
        let (zmodel, zctl) =
            exec::zone_controller(&net, &net.queries[0], strat.clone(), &p, Some(&d), 10).unwrap();
        let by_zones = simulate::simulate(zctl, &zmodel, &opts).unwrap();
        for (a, b) in by_stnu.runs.iter().zip(&by_zones.runs) {
            let at = |r: &simulate::Run, tok| r.trace.iter().find(|e| e.token == tok).unwrap().time;
            assert_eq!((at(a, 0), at(a, 2)), (at(b, 0), at(b, 2)), "{nature:?}");
            assert_eq!(at(a, 2), at(a, 0).min(20));
        }
    }
    let (d, p) = stnu("not_dc");
    let Stnu::NotControllable(diag) = stnu_controller(&p, &d, &Default::default(), 10) else {
        panic!("not_dc is not DC")
    };
    assert_eq!(diag.code, "E1001");
    let out = tgac(&[
        "simulate",
        "examples/stnu/stnu.ddl",
        "examples/stnu/dc.plan",
        "--controller",
        "stnu",
        "--objective",
        "time",
    ]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("E1008"));
}

/// A plan with tokens no MEETS joins to the token before them, their starts bounded by
/// relations: both controllers run it under every nature, each unallocated interval a
/// token of the executive's model that the controller ends when the token after it
/// starts (the dispatcher executes that start; the zones end the gap's edge); with
/// `TGAC_CORPUS`, two of PLATINUm's grid plans alike.
#[test]
fn unjoined_tokens_start_when_their_gap_ends() {
    let (ddl, plan) = ("examples/stnu/stnu.ddl", "tests/lower/unjoined.plan");
    for controller in ["zones", "stnu"] {
        for nature in ["random", "adversarial", "latest"] {
            let out = tgac(&[
                "simulate",
                ddl,
                plan,
                "--controller",
                controller,
                "--nature",
                nature,
                "--runs",
                "6",
                "--format",
                "json",
            ]);
            let what = format!("{controller}, {nature}");
            assert!(out.status.success(), "{what}: {}", String::from_utf8_lossy(&out.stderr));
            let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
            for run in v["runs"].as_array().unwrap() {
                let at = |id: &str| {
                    let e = run["trace"].as_array().unwrap().iter().find(|e| e["token"] == id);
                    e.unwrap_or_else(|| panic!("{what}: {id} ends: {run}"))["time"]
                        .as_f64()
                        .unwrap()
                };
                // Busy 2 starts 1 to 2 after Wait 4 ends, and lasts 1 to 3 (nature's)
                let (wait, busy_start, busy) = (at("4"), at("gap_2"), at("2"));
                assert!((1.0..=2.0).contains(&(busy_start - wait)), "{what}: {run}");
                assert!((1.0..=3.0).contains(&(busy - busy_start)), "{what}: {run}");
                assert!(at("gap_5") - at("1") <= 3.0, "{what}: {run}");
            }
        }
    }
    // PLATINUm's grid plans start the observation's token, and with two pictures the
    // first picture, when the relations say: the dispatcher runs them as the zones do
    let Some(corpus) = support::corpus("the grid plans") else { return };
    let p = corpus.join("platinum");
    let cells = [("1_0flex", "goac_1p_1w_0f"), ("2_0flex", "goac_2p_1w_0f")];
    for (domain, plan) in cells {
        let ddl = p.join(format!("goac/dom/GOAC-Domain-PM3-controll{domain}.ddl"));
        let plan = p.join(format!("plans/grid/{plan}.plan"));
        let said: Vec<String> = ["zones", "stnu"]
            .into_iter()
            .map(|controller| {
                let (ddl, plan) = (ddl.to_str().unwrap(), plan.to_str().unwrap());
                let out = tgac(&["simulate", ddl, plan, "--controller", controller, "--runs", "3"]);
                let err = String::from_utf8_lossy(&out.stderr);
                assert!(out.status.success(), "{plan} ({controller}): {err}");
                String::from_utf8_lossy(&out.stdout).lines().last().unwrap().to_string()
            })
            .collect();
        assert!(said[0].contains("every constraint met"), "{}", said[0]);
        assert_eq!(said[0], said[1], "{}", plan.display());
    }
}

/// `simulate --strategy FILE` runs the controller `solve --strategy FILE` wrote (the
/// zone strategy as TIGA text and JSON, the STNU dispatcher as text and JSON) and
/// gives the same runs as simulating after a solve, seed for seed (also on a plan
/// with unjoined tokens); a file for
/// another plan (E1020 by its fingerprint; E1013 without one, with W1020), a
/// counter-play (E1015), a strategy edited so that it no longer wins (E1014), a
/// malformed file (E1012) and `--controller stnu` with a zone strategy (E1016) are
/// refused; the check of the file's strategy stops at `--timeout`.
#[test]
fn simulate_from_a_strategy_file() {
    let dir = std::env::temp_dir().join(format!("tgac-simfile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = |n: &str| dir.join(n).display().to_string();
    let run = |args: &[&str]| {
        let out = tgac(args);
        let s = |b: &[u8]| String::from_utf8_lossy(b).into_owned();
        (out.status.code(), s(&out.stdout), s(&out.stderr))
    };
    let cases = [
        ("examples/stnu/stnu.ddl", "examples/stnu/dc.plan"),
        ("examples/rover/rover.ddl", "examples/rover/rover_1p1w.plan"),
    ];
    // and a plan with unallocated intervals no token of its text writes (first: the
    // checks below read the files of `cases`)
    let unjoined = ("examples/stnu/stnu.ddl", "tests/lower/unjoined.plan");
    // STNU plans take the STNU path by default (the dispatcher's file, simulated as
    // `--controller stnu`); `--algorithm zones` writes the zone strategy.
    let forms = [
        ("s.txt", "zones", "zones"),
        ("s.json", "zones", "zones"),
        ("d.txt", "auto", "stnu"),
        ("d.json", "auto", "stnu"),
    ];
    for (ddl, plan) in std::iter::once(unjoined).chain(cases) {
        for (name, algorithm, controller) in forms {
            let file = f(name);
            let (code, _, err) =
                run(&["solve", ddl, plan, "--algorithm", algorithm, "--strategy", &file]);
            assert_eq!(code, Some(0), "{err}");
            let head = std::fs::read_to_string(&file).unwrap();
            assert!(head.contains("fnv1a64:"), "{name}: no fingerprint");
            for seed in ["0", "7"] {
                let sim = [
                    "simulate",
                    ddl,
                    plan,
                    "--runs",
                    "4",
                    "--seed",
                    seed,
                    "--format",
                    "json",
                    "--controller",
                    controller,
                ];
                let (code, solved, err) = run(&sim);
                assert_eq!(code, Some(0), "{err}");
                let mut with = sim.to_vec();
                with.extend(["--strategy", file.as_str()]);
                let (code, stored, err) = run(&with);
                assert_eq!(code, Some(0), "{plan} {file}: {err}");
                assert_eq!(stored, solved, "{plan} {file} seed {seed}");
            }
        }
    }
    // The closed-loop check of the file's strategy runs within the limits: E0613, exit 3.
    let (ddl, plan) = cases[1];
    let (status, _, err) =
        run(&["simulate", ddl, plan, "--strategy", &f("s.txt"), "--timeout", "0"]);
    assert_eq!(status, Some(3), "{err}");
    assert!(err.contains("E0613"), "{err}");
    let (ddl, dc) = cases[0];
    let refused = |args: &[&str], code: &str| {
        let (status, _, err) = run(args);
        assert_eq!(status, Some(1), "{args:?}: {err}");
        assert!(err.contains(code), "{args:?}: expected {code}: {err}");
        assert!(tgac::cli::codes::lookup(code).is_some(), "{code} has no explanation");
    };
    let (s, n) = (f("s.txt"), f("n.txt"));
    run(&["solve", ddl, dc, "--algorithm", "zones", "--strategy", &s]);
    let early = "examples/stnu/early.plan";
    for file in [f("s.txt"), f("s.json"), f("d.txt"), f("d.json")] {
        refused(&["simulate", ddl, early, "--strategy", &file], "E1020");
    }
    // Without its fingerprint the file is read (W1020) and found not to fit (E1013).
    let text = std::fs::read_to_string(&s).unwrap();
    let bare: String = text
        .lines()
        .filter(|l| !l.starts_with("// tgac fingerprint"))
        .map(|l| l.to_string() + "\n")
        .collect();
    std::fs::write(f("bare.txt"), &bare).unwrap();
    refused(&["simulate", ddl, early, "--strategy", &f("bare.txt")], "E1013");
    let (_, _, err) = run(&["simulate", ddl, early, "--strategy", &f("bare.txt")]);
    assert!(err.contains("W1020"), "{err}");
    run(&["solve", ddl, dc, "--strategy", &f("d.txt")]);
    let dtext = std::fs::read_to_string(f("d.txt")).unwrap();
    let dbare: String = dtext
        .lines()
        .filter(|l| !l.starts_with("// tgac fingerprint"))
        .map(|l| l.to_string() + "\n")
        .collect();
    std::fs::write(f("dbare.txt"), &dbare).unwrap();
    refused(&["simulate", ddl, early, "--strategy", &f("dbare.txt")], "E1013");
    std::fs::write(f("dbad.txt"), dtext.replace("not after", "nicht nach")).unwrap();
    refused(&["simulate", ddl, dc, "--strategy", &f("dbad.txt")], "E1012");
    let not_dc = "examples/stnu/not_dc.plan";
    run(&["solve", ddl, not_dc, "--algorithm", "zones", "--strategy", &n]);
    refused(&["simulate", ddl, not_dc, "--strategy", &n], "E1015");
    for cycle in [f("c.txt"), f("c.json")] {
        run(&["solve", ddl, not_dc, "--strategy", &cycle]);
        refused(&["simulate", ddl, not_dc, "--strategy", &cycle], "E1015");
    }
    // Without its moves the controller waits for ever: it no longer wins.
    let text = std::fs::read_to_string(&s).unwrap();
    let idle: String = text
        .lines()
        .filter(|l| !l.starts_with("When you are in"))
        .map(|l| l.to_string() + "\n")
        .collect();
    std::fs::write(f("idle.txt"), idle).unwrap();
    refused(&["simulate", ddl, dc, "--strategy", &f("idle.txt")], "E1014");
    std::fs::write(f("bad.txt"), text.replace("), wait.", ") wait")).unwrap();
    refused(&["simulate", ddl, dc, "--strategy", &f("bad.txt")], "E1012");
    refused(&["simulate", ddl, dc, "--strategy", &s, "--controller", "stnu"], "E1016");
    refused(&["simulate", ddl, dc, "--strategy", &s, "--objective", "time"], "E1016");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The fingerprint is the plan's and domain's content, not their text: a comment and
/// blank lines added keep it (the file runs), a bound changed does not (E1020).
#[test]
fn fingerprint_is_content() {
    let dir = std::env::temp_dir().join(format!("tgac-fingerprint-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let ctl = dir.join("dc.txt").display().to_string();
    let out = tgac(&[
        "-q",
        "solve",
        "examples/stnu/stnu.ddl",
        "examples/stnu/dc.plan",
        "--strategy",
        &ctl,
    ]);
    assert!(out.status.success());
    let plan = std::fs::read_to_string("examples/stnu/dc.plan").unwrap();
    let commented = format!("// a comment of the user's\n\n{}", plan.replace(";", "; "));
    let edited = plan.replacen("HORIZON 10;", "HORIZON 11;", 1);
    assert_ne!(edited, plan);
    for (text, ok) in [(commented, true), (edited, false)] {
        let p = dir.join("dc.plan");
        std::fs::write(&p, text).unwrap();
        let args = [
            "simulate",
            "examples/stnu/stnu.ddl",
            p.to_str().unwrap(),
            "--strategy",
            &ctl,
            "--runs",
            "2",
        ];
        let out = tgac(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.success(), ok, "{err}");
        assert_eq!(err.contains("E1020"), !ok, "{err}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
