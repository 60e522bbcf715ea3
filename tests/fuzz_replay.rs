//! Never a panic, never a lost result, on the stable toolchain:
//! - the fuzzers' regression files (`fuzz/regressions/<target>/`), the seed corpora
//!   (examples, ui cases, stdlib and, with `TGAC_CORPUS`, the PLATINUm corpus) and
//!   a table of structural extremes go through `tgac::fuzzing::run`, the entry
//!   point the cargo-fuzz targets call;
//! - through the binary: an empty file is E0007, the one-line 20,000-timeline plan
//!   gets its diagnostics and exit 1, and each resource limit of `solve` ends it
//!   with its code, the partial statistics and exit 3.

mod support;

use std::path::{Path, PathBuf};
use std::process::Command;
use tgac::fuzzing::{GRAPHICAL_DIAGNOSTICS, Target, run, run_files};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn files_in(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|rd| rd.flatten().map(|e| e.path()).filter(|p| p.is_file()).collect())
        .unwrap_or_default();
    v.sort();
    v
}

fn replay(target: Target, path: &Path) -> tgac::fuzzing::Report {
    let data = std::fs::read(path).unwrap();
    let caught = std::panic::catch_unwind(|| run(target, &data));
    caught.unwrap_or_else(|_| panic!("{} panicked on {}", target.name(), path.display()))
}

#[test]
fn regressions_replay_without_panics() {
    let mut n = 0;
    for target in Target::ALL {
        for path in files_in(&Path::new(ROOT).join("fuzz/regressions").join(target.name())) {
            let report = replay(target, &path);
            assert!(report.rendered > 0 || report.diagnostics == 0, "{}", path.display());
            n += 1;
        }
    }
    println!("replayed {n} regression files");
}

/// The seeds in the repository, with the target each is fed to.
#[test]
fn seeds_replay_without_panics() {
    let cases: [(&str, &str, Target); 5] = [
        ("examples/rover", "ddl", Target::Ddl),
        ("examples/stnu", "ddl", Target::Ddl),
        ("stdlib", "ddl", Target::Ddl),
        ("tests/ui", "pdl", Target::Pdl),
        ("tests/ui", "tplan", Target::Plan),
    ];
    for (dir, ext, target) in cases {
        for path in files_in(&Path::new(ROOT).join(dir)) {
            if path.extension().is_some_and(|e| e == ext) {
                replay(target, &path);
            }
        }
    }
    for path in files_in(&Path::new(ROOT).join("examples/rover")) {
        if path.extension().is_some_and(|e| e == "plan") {
            let report = replay(Target::Plan, &path);
            let refused = ["E0826", "E0827", "E0828"];
            let only_refused = report
                .codes
                .iter()
                .filter(|c| c.starts_with('E'))
                .all(|c| refused.contains(&&c[..]));
            assert!(
                report.network && (!report.errors || only_refused),
                "{}: {:?}",
                path.display(),
                report.codes
            );
        }
    }
}

/// `run` gives the pdl and plan targets the rover domain parsed once a process:
/// what it reports is what running the two files from their text reports, for the
/// ui cases, the examples and a few broken inputs (run twice, so that the second
/// run takes the tree made by the first).
#[test]
fn the_domain_parsed_once_reports_as_the_domain_parsed_again() {
    let rover = std::fs::read(Path::new(ROOT).join("examples/rover/rover.ddl")).unwrap();
    let mut inputs: Vec<(Target, Vec<u8>)> = Vec::new();
    for dir in ["tests/ui", "examples/rover"] {
        for path in files_in(&Path::new(ROOT).join(dir)) {
            let target = match path.extension().and_then(|e| e.to_str()) {
                Some("pdl") => Target::Pdl,
                Some("tplan" | "plan") => Target::Plan,
                _ => continue,
            };
            inputs.push((target, std::fs::read(&path).unwrap()));
        }
    }
    for broken in ["PROBLEM p (DOMAIN rover) {", "PLAN q", "DOMAIN rover { }", "\u{ff}"] {
        inputs.push((Target::Pdl, broken.as_bytes().to_vec()));
        inputs.push((Target::Plan, broken.as_bytes().to_vec()));
    }
    assert!(inputs.len() > 10, "only {} inputs", inputs.len());
    for (target, data) in &inputs {
        let name = if *target == Target::Pdl { "fuzz.pdl" } else { "fuzz.tplan" };
        let again = run_files(*target, &[("rover.ddl", &rover), (name, data)]);
        assert_eq!(
            run(*target, data),
            again,
            "{}: {}",
            target.name(),
            String::from_utf8_lossy(data)
        );
        assert_eq!(run(*target, data), again);
    }
}

/// Past the first `GRAPHICAL_DIAGNOSTICS` diagnostics of an input, the others are
/// rendered in the plain form (and all as JSON): the rendering of 200 repeated
/// names is far shorter than 200 graphical reports.
#[test]
fn only_the_first_diagnostics_are_rendered_graphically() {
    let one = "A { token 1 { V [1, 2] [1, 2] } }\n";
    let plan = |n: usize| format!("horizon = 100 plan {{ timelines {{\n{} }} }}", one.repeat(n));
    let small = run(Target::Platinum, plan(GRAPHICAL_DIAGNOSTICS).as_bytes());
    let big = run(Target::Platinum, plan(200).as_bytes());
    assert!(small.diagnostics <= GRAPHICAL_DIAGNOSTICS, "{:?}", small.codes);
    assert!(big.diagnostics >= small.diagnostics + 150, "{:?}", big.codes);
    // Each further diagnostic costs its plain line and its JSON, not a graphical report.
    let graphical_each = small.rendered / small.diagnostics;
    let further_each = (big.rendered - small.rendered) / (big.diagnostics - small.diagnostics);
    assert!(further_each < graphical_each, "{further_each} vs {graphical_each}");
}

/// The UPPAAL models of `tests/uppaal/` (an XTA with its `.q` after a NUL byte, as
/// the uppaal target takes it) and the STNUs of `tests/stnu/` as seeds: the
/// hand-written models read without errors and their queries are answered (but for
/// those read and not answered by design: statistical queries, E0826-E0828; and those
/// beyond the fuzz target's state budget, E0612).
#[test]
fn uppaal_and_stnu_seeds_replay_without_panics() {
    let mut n = 0;
    for path in files_in(&Path::new(ROOT).join("tests/uppaal")) {
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
        let data = match ext {
            "xml" => std::fs::read(&path).unwrap(),
            "xta" => {
                let mut d = std::fs::read(&path).unwrap();
                d.push(0);
                d.extend(std::fs::read(path.with_extension("q")).unwrap_or_default());
                d
            }
            _ => continue,
        };
        let caught = std::panic::catch_unwind(|| run(Target::Uppaal, &data));
        let report = caught.unwrap_or_else(|_| panic!("uppaal panicked on {}", path.display()));
        // (E0612: a query stopped at the fuzz target's budget of 40 states, which the
        // larger seeds, such as airlock.xta, need more than)
        let refused = ["E0826", "E0827", "E0828", "E0612"];
        let only_refused =
            report.codes.iter().filter(|c| c.starts_with('E')).all(|c| refused.contains(&&c[..]));
        assert!(
            report.network && (!report.errors || only_refused),
            "{}: {:?}",
            path.display(),
            report.codes
        );
        n += 1;
    }
    assert!(n >= 10, "only {n} UPPAAL seeds");
    for path in files_in(&Path::new(ROOT).join("tests/stnu")) {
        if path.extension().is_some_and(|e| e == "stnu") {
            replay(Target::Stnu, &path);
        }
    }
    // A model alone (no NUL byte: no queries) and broken halves are refusals, not panics.
    let xta = std::fs::read(Path::new(ROOT).join("tests/uppaal/time.xta")).unwrap();
    assert!(run(Target::Uppaal, &xta).network);
    assert!(run(Target::Uppaal, &xta[..xta.len() / 2]).errors);
    assert!(run(Target::Stnu, b"<graphml><graph id=\"g\"><node").errors);
}

/// The PLATINUm corpus as seeds of the ddl, pdl and platinum targets.
#[test]
fn corpus_seeds_replay_without_panics() {
    let Some(corpus) = support::corpus("the corpus seeds") else { return };
    let p = corpus.join("platinum");
    let dirs = [
        ("goac/dom", Target::Ddl),
        ("goac/prob", Target::Pdl),
        ("plans/examples", Target::Platinum),
        ("plans/goac", Target::Platinum),
        ("plans/grid", Target::Platinum),
    ];
    let mut n = 0;
    for (dir, target) in dirs {
        for path in files_in(&p.join(dir)) {
            let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
            if ["ddl", "pdl", "plan"].contains(&ext) {
                replay(target, &path);
                n += 1;
            }
        }
    }
    assert!(n > 20, "only {n} corpus files");
}

/// The one-line PLATINUm plan of issue 13: `n` timelines named `A`.
fn wide_plan(n: usize) -> String {
    let one = "A { token 1 { V [1, 2] [1, 2] } } ";
    format!("horizon = 100 plan {{ timelines {{ {} }} }}", one.repeat(n))
}

/// Structural extremes, each through every target.
#[test]
fn structural_extremes_never_panic() {
    let deep = format!("DOMAIN D {{ {} }}", "{".repeat(5000));
    let parens = format!("PLAN p {{ HORIZON {}1{}; }}", "(".repeat(5000), ")".repeat(5000));
    let long_name = format!("DOMAIN {} {{ }}", "x".repeat(100_000));
    let huge = format!("horizon = {} plan {{ }}", "9".repeat(10_000));
    let repeated = format!(
        "DOMAIN D {{ TEMPORAL_MODULE t = [0, 10], 10; {} }}",
        "COMP_TYPE SingletonStateVariable T (A()) { VALUE A() [1, 2] MEETS { A(); } } "
            .repeat(2000)
    );
    let extremes: Vec<(&str, Vec<u8>)> = vec![
        ("empty", Vec::new()),
        ("comment only", b"// nothing\n/* at all */\n".to_vec()),
        ("white space", b" \n\t\r\n ".to_vec()),
        ("NUL bytes", vec![0; 64]),
        ("invalid UTF-8", b"DOMAIN \xff\xfe { }".to_vec()),
        ("unclosed comment", b"DOMAIN D { /* ".to_vec()),
        ("deep nesting", deep.into_bytes()),
        ("deep parentheses", parens.into_bytes()),
        ("very long line", long_name.into_bytes()),
        ("huge number", huge.into_bytes()),
        ("many repeated names", repeated.into_bytes()),
        ("wide plan", wide_plan(2000).into_bytes()),
    ];
    for (what, data) in &extremes {
        for target in Target::ALL {
            let caught = std::panic::catch_unwind(|| run(target, data));
            let report = caught.unwrap_or_else(|_| panic!("{} panicked on {what}", target.name()));
            let language = !matches!(target, Target::Uppaal | Target::Stnu);
            if language
                && (what.contains("empty") || what.contains("only") || what.contains("white"))
            {
                assert!(report.codes.contains(&"E0007".to_string()), "{what}: {:?}", report.codes);
            }
        }
    }
}

fn tgac(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_tgac")).args(args).output().unwrap();
    let text = |b: Vec<u8>| String::from_utf8_lossy(&b).into_owned();
    (out.status.code().unwrap_or(-1), text(out.stdout), text(out.stderr))
}

fn scratch(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tgac-fuzz-replay-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn an_empty_file_is_a_coded_error() {
    for (name, text) in [("empty.ddl", ""), ("comments.ddl", "// a domain, one day\n/* */\n")] {
        let path = scratch(name, text);
        let (code, _, err) = tgac(&["check", "--no-color", path.to_str().unwrap()]);
        assert_eq!(code, 1, "{name}: {err}");
        assert!(err.contains("E0007") && err.contains("holds no domain, problem or plan"), "{err}");
    }
}

#[test]
fn the_wide_one_line_plan_gets_diagnostics_not_a_panic() {
    let path = scratch("wide.plan", &wide_plan(20_000));
    let p = path.to_str().unwrap();
    let (code, _, err) = tgac(&["check", "--no-color", p]);
    assert_eq!(code, 1, "{}", &err[..err.len().min(2000)]);
    assert!(err.contains("error[E0310]: timeline `A` is declared twice"), "{}", &err[..500]);
    assert!(err.contains("wide.plan:1:"), "{}", &err[..500]);
    assert!(!err.contains("panicked"), "{}", &err[..500]);
    let (code, _, err) = tgac(&["--error-format", "json", "check", p]);
    assert_eq!(code, 1);
    assert!(err.lines().all(|l| serde_json::from_str::<serde_json::Value>(l).is_ok()));
}

/// Each limit stops the solve of a rover plan with its code and the statistics.
#[test]
fn each_limit_ends_the_solve_with_its_code() {
    let dom = format!("{ROOT}/examples/rover/rover.ddl");
    let plan = format!("{ROOT}/examples/rover/rover_2p2w.plan");
    let cases: [(&[&str], &str, &str); 3] = [
        (&["--max-states", "5"], "E0612", "state limit reached after 5 states"),
        (&["--timeout", "0"], "E0613", "time limit reached"),
        (&["--max-memory", "1"], "E0614", "memory limit reached"),
    ];
    for (limit, code, text) in cases {
        let mut args = vec!["solve", "--no-color", &dom, &plan, "--algorithm", "on-the-fly"];
        args.extend_from_slice(limit);
        let (status, out, err) = tgac(&args);
        assert_eq!(status, 3, "{limit:?}: {out}{err}");
        assert!(out.starts_with(&format!("unknown: {text}")), "{limit:?}: {out}");
        assert!(out.contains("symbolic states"), "{limit:?}: {out}");
        assert!(err.contains(code) && err.contains("explored so far"), "{limit:?}: {err}");
        args.extend_from_slice(&["--format", "json"]);
        let (_, out, _) = tgac(&args);
        let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
        assert_eq!(v["code"], code, "{out}");
        assert!(v["stats"]["states"].is_u64(), "{out}");
    }
    let (status, _, err) = tgac(&["solve", &dom, &plan, "--timeout", "-1"]);
    assert_eq!(status, 2, "{err}");
}

/// Each limit stops `plan` (the search, with its partial statistics) and `simulate`
/// (its solve, with the solver's) with the code `solve` gives it, and exit 3.
#[test]
fn each_limit_ends_plan_and_simulate_with_its_code() {
    let dom = format!("{ROOT}/examples/rover/rover.ddl");
    let problem = format!("{ROOT}/examples/rover/rover_1p1w.pdl");
    let plan = format!("{ROOT}/examples/rover/rover_2p2w.plan");
    let commands: [(&str, &str, &str); 2] =
        [("plan", &problem, "partial plans"), ("simulate", &plan, "symbolic states")];
    let limits: [(&str, &str, &str); 3] = [
        ("--max-states", "1", "E0612"),
        ("--timeout", "0", "E0613"),
        ("--max-memory", "1", "E0614"),
    ];
    for (command, file, stats) in commands {
        for (flag, value, code) in limits {
            let args = [command, "--no-color", &dom, file, flag, value];
            let (status, out, err) = tgac(&args);
            assert_eq!(status, 3, "{args:?}: {out}{err}");
            assert!(err.contains(code), "{args:?}: {err}");
            assert!(err.contains("explored so far") && err.contains(stats), "{args:?}: {err}");
        }
    }
    let (status, out, _) = tgac(&["plan", &dom, &problem, "--max-states", "1", "--format", "json"]);
    assert_eq!(status, 3);
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(v["status"], "stopped", "{out}");
    assert!(v["codes"].as_array().unwrap().iter().any(|c| c == "E0612"), "{out}");
    assert!(v["stats"]["nodes"].is_u64(), "{out}");
}
