//! `tgac execute` driven through its protocol (docs/execute.md): scripted systems
//! with an external clock on an STNU plan (the dispatcher, solved now or read from
//! its file) and on the zone strategy of the same plan and of the rover plan, each
//! violation and protocol error with its code, the run's record (validated against
//! `tgac schema execute`), the wall clock, the TCP socket, and the Python client of
//! docs/execute.md.

use serde_json::Value;
use std::io::{BufRead, BufReader, Write};
use std::path::PathBuf;
use std::process::{Command, Stdio};

const DDL: &str = "examples/stnu/stnu.ddl";
const DC: &str = "examples/stnu/dc.plan";

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tgac-execute-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn tgac() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_tgac"));
    c.current_dir(env!("CARGO_MANIFEST_DIR"));
    c
}

/// Runs `execute ARGS` with `input` on stdin: (exit status, messages out, stderr).
fn execute(args: &[&str], input: &str) -> (Option<i32>, Vec<Value>, String) {
    let mut child = tgac()
        .args(["-q", "execute"])
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("runs tgac");
    child.stdin.take().unwrap().write_all(input.as_bytes()).unwrap();
    let out = child.wait_with_output().unwrap();
    let msgs = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("{e}: {l}")))
        .collect();
    (out.status.code(), msgs, String::from_utf8_lossy(&out.stderr).into_owned())
}

/// The controller's ends sent, as `token@time`, and the last message's `done` and `code`.
fn summary(msgs: &[Value]) -> (Vec<String>, String, String) {
    let ends = msgs
        .iter()
        .filter(|m| m.get("end").is_some())
        .map(|m| format!("{}@{}", m["end"].as_str().unwrap(), m["at"]))
        .collect();
    let last = msgs.last().expect("a last message");
    let s = |k: &str| last.get(k).and_then(Value::as_str).unwrap_or_default().to_string();
    (ends, s("done"), s("code"))
}

/// The scripted systems on dc.plan: `(name, input lines, ends sent, outcome, code)`.
/// Nature's `c` ends in [1, 3]; the controller ends `b` with `c` when it comes by 2,
/// else at 2; `c_done` and `b_done` end at 10.
const DC_RUNS: &[(&str, &str, &[&str], &str, &str)] = &[
    (
        "c early",
        "{\"ended\": \"c\", \"at\": 1.5}\n{\"now\": 10}\n",
        &["b@1.5", "c_done@10.0", "b_done@10.0"],
        "executed",
        "",
    ),
    (
        "c late",
        "{\"now\": 2.5}\n{\"ended\": \"c\", \"at\": 2.6}\n{\"now\": 10}\n",
        &["b@2.0", "c_done@10.0", "b_done@10.0"],
        "executed",
        "",
    ),
    ("too late", "{\"ended\": \"c\", \"at\": 3.5}\n", &["b@2.0"], "violation", "E1022"),
    ("too early", "{\"ended\": \"c\", \"at\": 0.5}\n", &[], "violation", "E1022"),
    ("the controller's", "{\"ended\": \"b\", \"at\": 1}\n", &[], "violation", "E1022"),
    ("unknown", "{\"ended\": \"x\", \"at\": 1}\n", &[], "violation", "E1022"),
    (
        "twice",
        "{\"ended\": \"c\", \"at\": 1.5}\n{\"ended\": \"c\", \"at\": 1.6}\n",
        &["b@1.5"],
        "violation",
        "E1022",
    ),
    (
        "back in time",
        "{\"now\": 2}\n{\"ended\": \"c\", \"at\": 1.5}\n",
        &["b@2.0"],
        "violation",
        "E1022",
    ),
    ("not observed", "{\"now\": 5}\n", &["b@2.0"], "violation", "E1023"),
    ("not JSON", "xx\n", &[], "error", "E1021"),
    ("no at", "{\"ended\": \"c\"}\n", &[], "error", "E1021"),
    ("no kind", "{\"hello\": 1}\n", &[], "error", "E1021"),
    ("gone", "{\"now\": 1}\n", &[], "aborted", "E1024"),
];

/// The same scripts give the same ends and outcomes with the dispatcher solved now,
/// the dispatcher read from its file (text, JSON) and the zone strategy's files (TIGA
/// text, JSON): the protocol does not depend on the controller.
#[test]
fn scripted_systems_on_an_stnu_plan() {
    let dir = scratch("dc");
    let file = |n: &str| dir.join(n).display().to_string();
    let mut controllers: Vec<(String, Vec<String>)> = vec![("solved now".into(), vec![])];
    for (name, algorithm) in
        [("d.txt", "auto"), ("d.json", "auto"), ("z.txt", "zones"), ("z.json", "zones")]
    {
        let out = tgac()
            .args(["-q", "solve", DDL, DC, "--algorithm", algorithm, "--strategy", &file(name)])
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        controllers.push((name.into(), vec!["--strategy".into(), file(name)]));
    }
    for (ctl, extra) in &controllers {
        for &(name, input, ends, outcome, code) in DC_RUNS {
            let record = file("record.json");
            let mut args = vec![DDL, DC, "--clock", "external", "--trace", &record];
            args.extend(extra.iter().map(String::as_str));
            let (status, msgs, err) = execute(&args, input);
            let (sent, done, got) = summary(&msgs);
            assert_eq!(
                (sent, done.as_str(), got.as_str()),
                (ends.iter().map(|s| s.to_string()).collect(), outcome, code),
                "{ctl}, {name}: {err}"
            );
            assert_eq!(
                status,
                Some(if outcome == "executed" { 0 } else { 5 }),
                "{ctl}, {name}: {err}"
            );
            assert!(
                code.is_empty() || err.contains(code),
                "{ctl}, {name}: the message on stderr: {err}"
            );
            assert_eq!(msgs[0]["start"], "dc", "{ctl}, {name}: the first message");
            let rec: Value =
                serde_json::from_str(&std::fs::read_to_string(&record).unwrap()).unwrap();
            assert_eq!(rec["outcome"], outcome, "{ctl}, {name}");
            let traced = rec["runs"][0]["trace"].as_array().unwrap().len();
            let observed = input.lines().filter(|l| l.contains("ended")).count();
            assert!(
                traced >= ends.len() && traced <= ends.len() + observed,
                "{ctl}, {name}: {rec}"
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The rover plan's zone strategy (read from its file) executes when nature keeps to
/// her windows, and a traverse reported after its 30 time units is E1022.
#[test]
fn rover_zone_strategy_and_a_violation() {
    let dir = scratch("rover");
    let ddl = "examples/rover/rover.ddl";
    let plan = "examples/rover/rover_1p1w.plan";
    let ctl = dir.join("rover.json").display().to_string();
    let out = tgac()
        .args(["-q", "solve", ddl, plan, "--algorithm", "zones", "--strategy", &ctl])
        .output()
        .unwrap();
    assert!(out.status.success());
    // at0 ends by 10: go1 then starts, and lasts 30 at most: 45 is too late.
    let (status, msgs, err) = execute(
        &[ddl, plan, "--clock", "external", "--strategy", &ctl],
        "{\"now\": 5}\n{\"ended\": \"go1\", \"at\": 45}\n",
    );
    let (ends, done, code) = summary(&msgs);
    assert_eq!(msgs[0]["controller"], "zones");
    assert_eq!((done.as_str(), code.as_str(), status), ("violation", "E1022", Some(5)), "{err}");
    assert!(ends.first().is_some_and(|e| e.starts_with("at0@")), "{ends:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A controller file for another plan is refused before the run (E1020).
#[test]
fn a_file_for_another_plan() {
    let dir = scratch("other");
    let ctl = dir.join("dc.txt").display().to_string();
    tgac().args(["-q", "solve", DDL, DC, "--strategy", &ctl]).output().unwrap();
    let (status, msgs, err) = execute(&[DDL, "examples/stnu/early.plan", "--strategy", &ctl], "");
    assert_eq!((status, msgs.len()), (Some(1), 0), "{err}");
    assert!(err.contains("E1020"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The record validates against `tgac schema execute`.
#[test]
fn the_record_has_a_schema() {
    let dir = scratch("schema");
    let record = dir.join("r.json").display().to_string();
    let out = tgac().args(["schema", "execute"]).output().unwrap();
    let schema: Value = serde_json::from_slice(&out.stdout).unwrap();
    for (_, input, ..) in &DC_RUNS[..3] {
        execute(&[DDL, DC, "--clock", "external", "--trace", &record], input);
        let rec: Value = serde_json::from_str(&std::fs::read_to_string(&record).unwrap()).unwrap();
        assert!(jsonschema::is_valid(&schema, &rec), "{rec}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// On the wall clock (a time unit = 10 ms) a silent system gets `b` at 2 and then
/// E1023 once `c` is overdue (after 3).
#[test]
fn wall_clock() {
    let mut child = tgac()
        .args(["-q", "execute", DDL, DC, "--time-scale", "0.01"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let _stdin = child.stdin.take(); // kept open: the system is silent, not gone
    let lines: Vec<Value> = BufReader::new(child.stdout.take().unwrap())
        .lines()
        .map(|l| serde_json::from_str(&l.unwrap()).unwrap())
        .collect();
    let (ends, done, code) = summary(&lines);
    assert_eq!(
        (ends, done.as_str(), code.as_str()),
        (vec!["b@2.0".to_string()], "violation", "E1023")
    );
    assert_eq!(child.wait().unwrap().code(), Some(5));
}

/// `--listen`: the protocol on one TCP connection (port 0: the port chosen is said
/// on stderr).
#[test]
fn over_tcp() {
    let mut child = tgac()
        .args(["execute", DDL, DC, "--clock", "external", "--listen", "127.0.0.1:0"])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut err = BufReader::new(child.stderr.take().unwrap());
    let addr = loop {
        let mut line = String::new();
        assert!(err.read_line(&mut line).unwrap() > 0, "no `listening on` line");
        if let Some(a) = line.trim().strip_prefix("listening on ") {
            break a.to_string();
        }
    };
    let stream = std::net::TcpStream::connect(&addr).unwrap();
    (&stream).write_all(b"{\"ended\": \"c\", \"at\": 1.5}\n{\"now\": 10}\n").unwrap();
    let msgs: Vec<Value> = BufReader::new(&stream)
        .lines()
        .map(|l| serde_json::from_str(&l.unwrap()).unwrap())
        .collect();
    assert_eq!(
        summary(&msgs),
        (DC_RUNS[0].2.iter().map(|s| s.to_string()).collect(), "executed".into(), String::new())
    );
    assert_eq!(child.wait().unwrap().code(), Some(0));
}

/// The Python client of docs/execute.md drives the rover plan to its end (skipped,
/// with a note, when python3 is not installed).
#[test]
fn the_python_client_of_the_docs() {
    if Command::new("python3").arg("--version").output().is_err() {
        eprintln!("skipped: python3 is not installed (the client of docs/execute.md is not run)");
        return;
    }
    let doc =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/execute.md")).unwrap();
    let start = doc.find("```python\n").expect("a Python block in docs/execute.md") + 10;
    let client = &doc[start..start + doc[start..].find("```").unwrap()];
    let dir = scratch("python");
    let script = dir.join("client.py");
    std::fs::write(&script, client).unwrap();
    let record = dir.join("run.json");
    for _ in 0..3 {
        let out = Command::new("python3")
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .arg(&script)
            .arg(env!("CARGO_BIN_EXE_tgac"))
            .args(["--trace", record.to_str().unwrap()])
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success() && text.starts_with("executed"),
            "{text}{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let rec: Value = serde_json::from_str(&std::fs::read_to_string(&record).unwrap()).unwrap();
        assert_eq!(rec["outcome"], "executed");
        assert_eq!(
            rec["runs"][0]["trace"].as_array().unwrap().len(),
            19,
            "every token of the rover plan ended"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// An address tgac cannot listen on is E1025 (exit 1), before any message; W1020 and
/// the codes of the protocol have explanations.
#[test]
fn cannot_listen() {
    let out = tgac().args(["execute", DDL, DC, "--listen", "256.0.0.1:1"]).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!((out.status.code(), out.stdout.len()), (Some(1), 0), "{err}");
    assert!(err.contains("E1025"), "{err}");
    for code in ["E1020", "W1020", "E1021", "E1022", "E1023", "E1024", "E1025"] {
        assert!(tgac::cli::codes::lookup(code).is_some(), "{code} has no explanation");
    }
}

/// Plans with resources (docs/resources.md): `(plan, controller)`. The controller of the
/// unordered two-arm plan is the zones' (the STNU dispatcher knows nothing of the
/// resource); it starts the right weld only once nature has ended the left one, as the
/// ordered plan's dispatcher does.
#[test]
fn resource_plans_run_live_without_overlapping_their_welds() {
    let script = "{\"now\": 1}\n{\"ended\": \"lw\", \"at\": 9}\n{\"now\": 100}\n";
    // the arms_during plan's requirements are tokens of their own (E1009 for the
    // dispatcher): the zones' controller ends them, q0 before q1
    for (ddl, plan, controller, ended) in [
        ("two_arms", "two_arms_overlap", "zones", "r0@9.0"),
        ("two_arms", "two_arms_ordered", "stnu", "r0@9.0"),
        ("arms_during", "arms_during_ordered", "zones", "q0@3.0"),
    ] {
        let ddl = format!("{}/tests/planner/{ddl}.ddl", env!("CARGO_MANIFEST_DIR"));
        let plan = format!("{}/tests/planner/{plan}.tplan", env!("CARGO_MANIFEST_DIR"));
        let (status, msgs, err) = execute(&[&ddl, &plan, "--clock", "external"], script);
        assert_eq!(status, Some(0), "{plan}: {err}");
        assert_eq!(msgs[0]["controller"], controller, "{plan}");
        let (ends, done, _) = summary(&msgs);
        assert_eq!(done, "executed", "{plan}: {msgs:?}");
        assert!(ends.contains(&ended.to_string()), "{plan}: {ends:?}");
    }
}
