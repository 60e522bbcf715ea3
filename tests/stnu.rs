//! The STNU path (`src/stnu`): recognition of plans, the verdict against the zone
//! solver on random plans that are STNUs (chained contingent links included), the
//! examples, GraphML read and written, and the CLI (`solve --algorithm`, `export`).
//!
//! - every `tests/stnu/*.stnu` (GraphML) is solved; `<!-- expect: VERDICT -->` or
//!   `<!-- expect: CODE -->` inside it says what must come out;
//! - every `examples/stnu/*.plan` says `// expect: VERDICT`; both paths must give it.

mod support;

mod builders;
use builders::*;
use rand::{RngExt, SeedableRng};
use std::path::{Path, PathBuf};
use std::process::Command;
use tgac::ir::{Domain, Plan, TokenPoint};
use tgac::solver::{self, Decision, Verdict};
use tgac::stnu::{self, Check};
use tgac::ta::lower::{self, Options};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn tgac(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_tgac")).args(args).output().unwrap()
}

fn json_of_file(path: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn json_of(out: &std::process::Output) -> serde_json::Value {
    let text = String::from_utf8_lossy(&out.stdout);
    serde_json::from_str(text.trim()).unwrap_or_else(|e| {
        panic!("not JSON ({e}): {text}\nstderr: {}", String::from_utf8_lossy(&out.stderr))
    })
}

fn expectation(text: &str) -> String {
    let at = text.find("expect: ").expect("an expectation");
    text[at + 8..].split(['\n', '-']).next().unwrap().trim().to_string()
}

// ---------------------------------------------------------------- random plans

/// Three state variables, each with two values whose end nature decides (bounds
/// random) and two of the controller's; any value may follow any other.
fn random_domain(rng: &mut rand::rngs::StdRng) -> Domain {
    let mut d = stnu_domain();
    d.name = "R".into();
    d.state_vars = (0..3)
        .map(|i| {
            let b = |rng: &mut rand::rngs::StdRng| {
                let l = rng.random_range(0..=3i64);
                iv(l, Some(l + rng.random_range(0..=3i64)))
            };
            let (n1, n2) = (b(rng), b(rng));
            let all: &'static [&'static str] = &["N1", "N2", "C1", "C2"];
            let mut s = sv(
                &format!("T{i}"),
                &format!("t{i}"),
                false,
                &[
                    V("N1", n1, false, all),
                    V("N2", n2, false, all),
                    V("C1", iv(0, None), true, all),
                    V("C2", iv(0, None), true, all),
                ],
            );
            s.type_name = format!("T{i}Type");
            s
        })
        .collect();
    d
}

const H: i64 = 12;

fn random_plan(rng: &mut rand::rngs::StdRng, d: &Domain) -> Plan {
    let mut p = stnu_plan("random", 2);
    p.domain = d.name.clone();
    p.horizon = H;
    p.relations.clear();
    p.timelines = (0..rng.random_range(1..=3usize))
        .map(|i| {
            let n = rng.random_range(1..=3usize);
            let mut prev = usize::MAX;
            let tokens = (0..n)
                .map(|k| {
                    let mut v = rng.random_range(0..4usize);
                    if v == prev {
                        v = (v + 1) % 4;
                    }
                    prev = v;
                    let value = d.state_vars[i].values[v].name.clone();
                    let dom = d.state_vars[i].values[v].duration;
                    let nature = !d.state_vars[i].values[v].controllable;
                    let dur = if nature || rng.random_bool(0.5) {
                        dom
                    } else {
                        let l = rng.random_range(0..=3i64);
                        iv(l, Some(l + rng.random_range(0..=4i64)))
                    };
                    tok(&format!("x{i}_{k}"), &value, iv(0, Some(H)), dur, None)
                })
                .collect::<Vec<_>>();
            // A last token of the controller's, ending at the horizon (as in the
            // examples): in the paper encoding a violation by nature's move out of
            // a timeline's last token lands in `goal` and counts as a win.
            let last = if prev == 2 { "C2" } else { "C1" };
            let mut tokens = tokens;
            tokens.push(tok(&format!("x{i}_end"), last, iv(H, Some(H)), iv(0, None), None));
            timeline(&format!("T{i}.t{i}"), false, tokens)
        })
        .collect();
    let inner: Vec<usize> = p
        .tokens()
        .enumerate()
        .filter(|(_, (_, t))| !t.id.ends_with("_end"))
        .map(|(g, _)| g)
        .collect();
    for _ in 0..rng.random_range(1..=3usize) {
        let point = |rng: &mut rand::rngs::StdRng| {
            let t = inner[rng.random_range(0..inner.len())];
            if rng.random_bool(0.5) { TokenPoint::Start(t) } else { TokenPoint::End(t) }
        };
        let (a, b) = (point(rng), point(rng));
        let lo = rng.random_range(-3..=3i64);
        let bounds = iv(lo, Some(lo + rng.random_range(0..=4i64)));
        let reference = match a {
            TokenPoint::Start(t) | TokenPoint::End(t) => t,
            TokenPoint::Zero => 0,
        };
        p.relations.push(rel("PRIMITIVE", reference, None, vec![pc(a, b, bounds)]));
    }
    p
}

fn zone_verdict(d: &Domain, p: &Plan) -> Option<bool> {
    let (net, diags) = lower::lower(Some(d), p, &Options::default());
    let net = net.filter(|_| !tgac::diagnostic::has_errors(&diags))?;
    let mut opts = solver::Options { max_states: Some(200_000), ..Default::default() };
    match solver::decide(&net, &net.queries[0], &mut opts, false).expect("solves") {
        Decision::Decided { verdict, .. } => Some(verdict == Verdict::Controllable),
        Decision::Unknown { .. } => None,
    }
}

#[test]
fn stnu_path_agrees_with_the_zone_solver_on_random_plans() {
    let mut rng = rand::rngs::StdRng::seed_from_u64(20261216);
    let (mut compared, mut dc, mut not, mut chained) = (0, 0, 0, 0);
    for i in 0..1500 {
        if compared == 250 {
            break;
        }
        let d = random_domain(&mut rng);
        let p = random_plan(&mut rng, &d);
        if tgac::diagnostic::has_errors(&tgac::plan::check(&p, &d)) {
            continue;
        }
        let rec =
            stnu::recognise(&d, &p, &Options::default()).expect("a plan of this family is an STNU");
        let net = rec.network;
        let got = matches!(stnu::check(&net), Check::Controllable(_));
        let Some(zones) = zone_verdict(&d, &p) else { continue };
        assert_eq!(got, zones, "plan {i}: STNU path {got}, zones {zones}: {p:#?}\n{net:#?}");
        compared += 1;
        if got {
            dc += 1
        } else {
            not += 1
        }
        chained += net.links.iter().any(|l| net.links.iter().any(|m| m.contingent == l.activation))
            as usize;
    }
    println!("{compared} plans: {dc} controllable, {not} not, {chained} with chained links");
    assert!(
        compared >= 200 && dc >= 30 && not >= 30 && chained >= 30,
        "{compared} {dc} {not} {chained}"
    );
}

// ---------------------------------------------------------------- recognition

fn reasons(d: &Domain, p: &Plan) -> String {
    match stnu::recognise(d, p, &Options::default()) {
        Ok(_) => String::new(),
        Err(diags) => {
            assert!(diags.iter().all(|x| x.code == "E0701"), "{diags:#?}");
            diags
                .iter()
                .flat_map(|x| x.labels.iter().map(|l| l.message.clone()).chain(x.notes.clone()))
                .collect()
        }
    }
}

#[test]
fn plans_that_are_not_stnus_are_named_with_the_reason() {
    // Nature's value with no upper bound: not a contingent link.
    let mut d = stnu_domain();
    d.state_vars[0].values[0].duration = iv(1, None);
    assert!(reasons(&d, &stnu_plan("dc", 2)).contains("forever"));
    // The rover's plan implies its synchronizations; without the relations that put
    // the picture within a pointing, the one of Camera's TakingPicture is not.
    let (d, mut p) = rover();
    assert_eq!(reasons(&d, &p), "");
    let before = p.relations.len();
    let pic = camera_picture(&p);
    p.relations.retain(|r| !(r.name.eq_ignore_ascii_case("DURING") && r.reference == pic));
    assert!(p.relations.len() < before, "the plan has a DURING from the picture");
    let why = reasons(&d, &p);
    assert!(why.contains("synchronization") && why.contains("TakingPicture"), "{why}");
}

fn rover() -> (Domain, Plan) {
    let dir = Path::new(ROOT).join("examples/rover");
    load(&dir.join("rover.ddl"), &dir.join("rover_1p1w.plan")).expect("the rover example loads")
}

/// The global index of the rover plan's first TakingPicture token.
fn camera_picture(p: &Plan) -> usize {
    p.tokens().position(|(_, t)| t.value == "TakingPicture").expect("a picture")
}

#[test]
fn observed_tokens_are_given() {
    use tgac::stnu::Network;
    let (d, p) = rover();
    let net = stnu::recognise(&d, &p, &Options::default()).expect("an STNU").network;
    // Every observed token with a fixed end is a link from Z fixed at that end.
    for (g, (tl, t)) in p.tokens().enumerate() {
        if p.timelines[tl].external && t.end.ub == Some(t.end.lb) {
            let l = net.links.iter().find(|l| l.origin.what.contains(&t.id)).expect("a link");
            assert_eq!(
                (l.activation, l.lower, l.upper),
                (Network::ZERO, t.end.lb, t.end.lb),
                "{g}"
            );
        }
    }
}

// ---------------------------------------------------------------- CLI

fn examples() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(Path::new(ROOT).join("examples/stnu"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "plan"))
        .collect();
    v.sort();
    v
}

#[test]
fn examples_give_their_verdict_on_both_paths() {
    let ddl = format!("{ROOT}/examples/stnu/stnu.ddl");
    for plan in examples() {
        let want = expectation(&std::fs::read_to_string(&plan).unwrap());
        let plan = plan.to_str().unwrap();
        let auto = json_of(&tgac(&["solve", &ddl, plan, "--format", "json"]));
        assert_eq!(auto["algorithm"], "stnu", "{plan}: auto picks the STNU path");
        assert_eq!(auto["verdict"].as_str().unwrap().replace('-', " "), want, "{plan}");
        let zones =
            json_of(&tgac(&["solve", &ddl, plan, "--format", "json", "--algorithm", "zones"]));
        assert_ne!(zones["algorithm"], "stnu");
        assert_eq!(zones["verdict"], auto["verdict"], "{plan}: the two paths disagree");
    }
}

#[test]
fn graphml_cases_give_their_expectation() {
    let mut n = 0;
    for e in std::fs::read_dir(Path::new(ROOT).join("tests/stnu")).unwrap() {
        let path = e.unwrap().path();
        if path.extension().is_none_or(|x| x != "stnu") {
            continue;
        }
        n += 1;
        let want = expectation(&std::fs::read_to_string(&path).unwrap());
        let want = want.split(" (").next().unwrap().to_string();
        let file = path.to_str().unwrap();
        let out = tgac(&["--error-format", "json", "solve", file, "--format", "json"]);
        if want.starts_with('E') {
            let err = String::from_utf8_lossy(&out.stderr);
            assert!(err.contains(&format!("\"{want}\"")), "{file}: expected {want}, got {err}");
            assert_eq!(out.status.code(), Some(1), "{file}");
        } else {
            let v = json_of(&out);
            assert_eq!(v["verdict"].as_str().unwrap().replace('-', " "), want, "{file}");
        }
    }
    assert!(n >= 6, "{n} cases");
}

#[test]
fn export_writes_graphml_that_solves_the_same() {
    let dir = std::env::temp_dir().join(format!("tgac-stnu-export-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let ddl = format!("{ROOT}/examples/stnu/stnu.ddl");
    for plan in examples().iter().chain([&Path::new(ROOT).join("examples/rover/rover_2p1w.plan")]) {
        let ddl = if plan.to_string_lossy().contains("rover") {
            format!("{ROOT}/examples/rover/rover.ddl")
        } else {
            ddl.clone()
        };
        let out = dir.join(format!("{}.stnu", plan.file_stem().unwrap().to_string_lossy()));
        let o = tgac(&[
            "export",
            &ddl,
            plan.to_str().unwrap(),
            "--to",
            "stnu",
            "-o",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let text = std::fs::read_to_string(&out).unwrap();
        assert!(text.contains("<data key=\"NetworkType\">STNU</data>"));
        let from_plan =
            json_of(&tgac(&["solve", &ddl, plan.to_str().unwrap(), "--format", "json"]));
        let from_graphml = json_of(&tgac(&["solve", out.to_str().unwrap(), "--format", "json"]));
        assert_eq!(from_plan["verdict"], from_graphml["verdict"], "{}", plan.display());
        // Reading what was written gives the same network again.
        let net = stnu::graphml::read(tgac::source::FileId(0), &text).unwrap();
        assert_eq!(stnu::graphml::write(&net).lines().count(), text.lines().count());
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn evidence_and_refusals_on_the_command_line() {
    let ddl = format!("{ROOT}/examples/stnu/stnu.ddl");
    let dir = std::env::temp_dir().join(format!("tgac-stnu-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // The controller as JSON, the counter-play on the plan's tokens.
    let strat = dir.join("dc.json");
    let dc = format!("{ROOT}/examples/stnu/dc.plan");
    let o = tgac(&["solve", &ddl, &dc, "--strategy", strat.to_str().unwrap()]);
    assert!(o.status.success());
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&strat).unwrap()).unwrap();
    assert_eq!(j["kind"], "stnu-dispatcher");
    // The executive rebuilds the dispatcher from the file and runs it.
    let d: stnu::Dispatchable = serde_json::from_value(j["dispatchable"].clone()).unwrap();
    let mut disp = stnu::Dispatcher::new(&d);
    let first = disp.step(stnu::Event::Tick { time: 0 }).unwrap().to_vec();
    assert!(first.contains(&0), "Z is executed at 0: {first:?}");
    let not = format!("{ROOT}/examples/stnu/not_dc.plan");
    let o = tgac(&["solve", &ddl, &not, "--explain"]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        text.contains("semi-reducible negative cycle") && text.contains("end of c comes as late"),
        "{text}"
    );
    // Forced on a plan that is no STNU: E0701, exit 1.
    let un = format!("{ROOT}/tests/stnu/forever.plan");
    let o = tgac(&["--error-format", "json", "solve", &ddl, &un, "--algorithm", "stnu"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("\"E0701\""));
    // A GraphML STNU with zones: E0704.
    let chain = format!("{ROOT}/tests/stnu/chain.stnu");
    let o = tgac(&["--error-format", "json", "solve", &chain, "--algorithm", "zones"]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("\"E0704\""));
    // `--strategy-format tiga` on an STNU plan: the zone solver writes TIGA's text,
    // which PLATINUm's executive loads; with `--algorithm stnu` it is refused, and a
    // dispatcher cannot come from the zone solver.
    let tiga = dir.join("dc.strategy");
    let o = tgac(&[
        "solve",
        &ddl,
        &dc,
        "--strategy",
        tiga.to_str().unwrap(),
        "--strategy-format",
        "tiga",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&tiga).unwrap();
    assert!(
        text.contains("$v_gameInfoPlayInitial state:") && text.contains("Strategy to win:"),
        "{text}"
    );
    let o = tgac(&[
        "solve",
        &ddl,
        &dc,
        "--strategy",
        strat.to_str().unwrap(),
        "--strategy-format",
        "json",
    ]);
    assert!(o.status.success());
    assert_eq!(json_of_file(&strat)["kind"], "stnu-dispatcher");
    for (alg, form) in [("stnu", "tiga"), ("zones", "dispatcher")] {
        let args = ["--error-format", "json", "solve", &ddl, &dc, "--algorithm", alg];
        let o = tgac(
            &[&args[..], &["--strategy", tiga.to_str().unwrap(), "--strategy-format", form]]
                .concat(),
        );
        assert_eq!(o.status.code(), Some(1), "{alg} {form}");
        assert!(String::from_utf8_lossy(&o.stderr).contains("\"E0704\""), "{alg} {form}");
    }
    for code in ["E0701", "E0702", "E0703", "E0704"] {
        assert!(tgac(&["explain", code]).status.success(), "{code}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

// ---------------------------------------------------------------- the grid (corpus)

/// Expected verdicts of grid cells (issue 9, the issue author's measurements).
const GRID: &[(&str, bool)] = &[
    ("goac_1p_1w_0f", true),
    ("goac_2p_1w_0f", true),
    ("goac_3p_1w_0f", true),
    ("goac_1p_1w_10f", false),
    ("goac_3p_1w_10f", true),
];

/// Every grid plan is an STNU and is decided; the cells of [`GRID`] with their
/// verdict; the 1-picture 10 s cell (not controllable) with the zone solver's verdict too.
#[test]
fn grid_plans_are_decided_on_the_stnu_path() {
    let Some(corpus) = support::corpus("the grid plans") else { return };
    let opts = Options {
        uncontrollable: "GoingTo,MovingTo,Camera.TakingPicture,Communicating"
            .split(',')
            .map(String::from)
            .collect(),
        ..Options::default()
    };
    for n in 1..=5 {
        for f in [0, 10, 20] {
            let cell = format!("goac_{n}p_1w_{f}f");
            let plan = corpus.join(format!("platinum/plans/grid/{cell}.plan"));
            let ddl =
                corpus.join(format!("platinum/goac/dom/GOAC-Domain-PM3-controll{n}_{f}flex.ddl"));
            let (d, p) = load(&ddl, &plan).unwrap_or_else(|e| panic!("{cell}: {e:#?}"));
            let net = stnu::recognise(&d, &p, &opts).expect("a grid plan is an STNU").network;
            let got = matches!(stnu::check(&net), Check::Controllable(_));
            if let Some(&(_, want)) = GRID.iter().find(|g| g.0 == cell) {
                assert_eq!(got, want, "{cell}");
            }
            if n == 1 && f == 10 {
                let (net, diags) = lower::lower(Some(&d), &p, &opts);
                assert!(!tgac::diagnostic::has_errors(&diags), "{diags:#?}");
                let net = net.unwrap();
                let mut o = solver::Options::default();
                let Decision::Decided { verdict, .. } =
                    solver::decide(&net, &net.queries[0], &mut o, false).unwrap()
                else {
                    panic!("{cell}: zones gave no verdict")
                };
                assert_eq!(got, verdict == Verdict::Controllable, "{cell}: zones disagree");
            }
            println!("{cell}: {}", if got { "controllable" } else { "not controllable" });
        }
    }
}

/// `tgac bench --graphml`: networks in the CSTNU Tool's shapes written, each solving
/// to the verdict its row gives; a bad node count is E1118.
#[test]
fn bench_graphml_writes_networks_that_solve_to_their_row() {
    let dir = std::env::temp_dir().join(format!("tgac-bench-graphml-{}", std::process::id()));
    let out =
        tgac(&["bench", "--graphml", "40,120", "--format", "json", "-o", dir.to_str().unwrap()]);
    let v = json_of(&out);
    let rows = v["graphml"].as_array().unwrap();
    // Per size: the generator's default shape and its lanes, a DC and a non-DC
    // instance of each.
    assert_eq!(rows.len(), 8, "{v}");
    for (i, row) in rows.iter().enumerate() {
        let nodes = [40, 120][i / 4];
        let verdict = ["controllable", "not controllable"][i % 2];
        assert_eq!(row["verdict"], verdict, "{row}");
        assert_eq!(row["nodes"], nodes + 1, "{row}");
        assert_eq!(row["contingent"], nodes / 10, "{row}");
        let file = dir.join(format!("{}.stnu", row["name"].as_str().unwrap()));
        let solved = json_of(&tgac(&["solve", file.to_str().unwrap(), "--format", "json"]));
        assert_eq!(solved["verdict"].as_str().unwrap().replace('-', " "), row["verdict"], "{row}");
        assert_eq!(solved["points"], row["nodes"], "{row}");
        assert!(row["read"]["best"].as_f64().unwrap() > 0.0, "{row}");
    }
    assert!(dir.join("graphml.md").is_file());
    let bad = tgac(&["bench", "--graphml", "40,5"]);
    assert_eq!(bad.status.code(), Some(1));
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(err.contains("E1118") && err.contains("`5`"), "{err}");
}
