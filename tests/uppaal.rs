//! The UPPAAL reader: the hand-written models of `tests/uppaal/` (each says in a
//! comment `expect: sat unsat ...`, one word per query, worked out there), a table of
//! refusals (code and the text the diagnostic points at), round trips of every
//! network tgac exports (examples, and corpus plans with `TGAC_CORPUS`), the layouts
//! PLATINUm's executive reads, and the command line.

mod support;

use std::path::{Path, PathBuf};
use std::process::Command;
use tgac::solver::{self, Decision, Options, Verdict};
use tgac::source::SourceMap;
use tgac::ta::{Network, Prop, Query};
use tgac::uppaal::{self, Elaborated};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn tgac(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_tgac")).args(args).output().unwrap();
    let s = |b: &[u8]| String::from_utf8_lossy(b).into_owned();
    (out.status.code().unwrap_or(-1), s(&out.stdout), s(&out.stderr))
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("tgac-uppaal-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Reads a model (`.xml` or `.xta`, with the `.q` beside it when there is one) through
/// the library.
fn read(sm: &mut SourceMap, path: &Path) -> Result<Elaborated, Box<tgac::diagnostic::Diagnostic>> {
    let text = std::fs::read_to_string(path).unwrap();
    let name = path.file_stem().unwrap().to_string_lossy().into_owned();
    let file = sm.add(path.display().to_string(), text.clone());
    let q = path.with_extension("q");
    let qtext = std::fs::read_to_string(&q).ok();
    let qfile = qtext.as_ref().map(|t| sm.add(q.display().to_string(), t.clone()));
    uppaal::read(file, &name, &text, qfile.zip(qtext.as_deref())).map_err(Box::new)
}

fn verdict(net: &Network, q: &Query) -> Option<Verdict> {
    let mut opts = Options { max_states: Some(200_000), ..Options::default() };
    match solver::decide(net, q, &mut opts, true).unwrap() {
        Decision::Decided { verdict, .. } => Some(verdict),
        Decision::Unknown { .. } => None,
    }
}

#[test]
fn hand_written_models_have_their_verdicts() {
    let mut files: Vec<PathBuf> = std::fs::read_dir(root().join("tests/uppaal"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "xml" || e == "xta"))
        .collect();
    files.sort();
    assert!(files.len() >= 10, "{files:?}");
    for path in files {
        let text = std::fs::read_to_string(&path).unwrap();
        // `sat`, `unsat`, or with the least worst-case time of a `control_t*` query:
        // `sat@T`, `unsat@T` (beyond its limit); `E08xx` for a query read and not
        // answered (a statistical one, ...), with that code.
        let expect: Vec<Result<(bool, Option<i64>), String>> = text
            .lines()
            .find_map(|l| l.split_once("expect:").map(|(_, r)| r.to_string()))
            .unwrap_or_else(|| panic!("{}: no `expect:` line", path.display()))
            .split_whitespace()
            .map(|w| {
                if w.starts_with("E08") {
                    return Err(w.to_string());
                }
                let (v, t) =
                    w.split_once('@').map_or((w, None), |(v, t)| (v, Some(t.parse().unwrap())));
                match v {
                    "sat" => Ok((true, t)),
                    "unsat" => Ok((false, t)),
                    _ => panic!("{}: bad expectation {w}", path.display()),
                }
            })
            .collect();
        let mut sm = SourceMap::new();
        let m = read(&mut sm, &path).unwrap_or_else(|d| panic!("{}: {d:#?}", path.display()));
        assert_eq!(m.queries.len(), expect.len(), "{}: queries", path.display());
        for (i, (q, want)) in m.queries.iter().zip(expect).enumerate() {
            let what = format!("{} query {} `{}`", path.display(), i + 1, q.text);
            let (sat, time) = match want {
                Ok(w) => w,
                Err(code) => {
                    let got = q.refused.as_ref().map(|d| d.code.as_str());
                    assert_eq!(got, Some(code.as_str()), "{what}");
                    assert!(tgac::cli::codes::lookup(&code).is_some(), "{code} explained");
                    continue;
                }
            };
            assert!(q.refused.is_none(), "{what}: {:?}", q.refused);
            let mut opts = Options { max_states: Some(200_000), ..Options::default() };
            let a = uppaal::answer_in(&m, i + 1, &mut opts, true)
                .unwrap_or_else(|d| panic!("{what}: {d:#?}"));
            let got = match a.decision {
                Decision::Decided { verdict, .. } => Some(verdict),
                Decision::Unknown { .. } => None,
            };
            let want = if sat { Verdict::Controllable } else { Verdict::NotControllable };
            assert_eq!(got, Some(want), "{what}");
            assert_eq!(a.time.map(|t| t.optimum), time, "{what}");
            if q.time.is_none() && q.under.is_none() {
                let net = uppaal::game_network(&m.net, q);
                assert_eq!(verdict(&net, &q.query), Some(want), "{what} (decide)");
            }
        }
    }
}

/// (model, queries, code, the text the primary label must cover)
const REFUSALS: &[(&str, &str, &str, &str)] = &[
    ("double r = 1.5;", "", "E0802", "double"),
    ("int n = 2.5;", "", "E0802", "2.5"),
    (
        "hybrid clock h;\nprocess P() { state a, b; init a; trans a -> b { guard h > 1; }; }\nsystem P;",
        "",
        "E0803",
        "h",
    ),
    (
        "clock x;\nprocess P() { state a, b; init a; trans a -> b { guard x' == 2; }; }\nsystem P;",
        "",
        "E0803",
        "x'",
    ),
    (
        "int n;\nprocess P() { state a, b; init a; trans a -> b { assign n = random(3); }; }\nsystem P;",
        "",
        "E0804",
        "random",
    ),
    ("import \"libm.so\" { int f(); };", "", "E0805", "import"),
    ("typedef struct { int a; chan c; } t;", "", "E0811", "chan"),
    (
        "typedef struct { int a; } t; t s, u;\nprocess P() { state a, b; init a; trans a -> b { guard s == 1; }; }\nsystem P;",
        "",
        "E0811",
        "s == 1",
    ),
    (
        "clock x; urgent chan u;\nprocess P() { state a, b; init a; trans a -> b { guard x > 1; sync u!; }; }\nsystem P;",
        "",
        "E0812",
        "x > 1",
    ),
    (
        "int sum(int a) { return a; }\nprocess P() { state a; init a; }\nsystem P;",
        "",
        "E0801",
        "sum",
    ),
    (
        "int n; process P() { state a, b; init a; trans a -> b { assign n = sum(n, 1); }; }\nsystem P;",
        "",
        "E0801",
        "sum",
    ),
    (
        "process P() { state a; init a; }\nsystem P;",
        "control_t*(5): A[] P.a",
        "E0808",
        "control_t*(5)",
    ),
    (
        "process P() { state a; init a; }\nsystem P;",
        "control_t*: A[ P.a W P.a ]",
        "E0808",
        "control_t*",
    ),
    ("int n;\nprocess P() { state a; init a; }\nsystem P;", "control_t*(n): A<> P.a", "E0823", "n"),
    ("process P() { state a; init a; }\nsystem P;", "control_t*(-1): A<> P.a", "E0823", "-1"),
    ("process P() { state a; init a; }\nsystem P;", "control_x: A<> P.a", "E0806", "control_x"),
    ("process P() { state a; init a; }\nsystem Q;", "", "E0817", "Q"),
    ("int[0,3] n = 5;", "", "E0811", "n = 5"),
    (
        "process P() { state a, b; init a; trans a -> b { select i : int[0, 999], j : int[0, 999]; }; }\nsystem P;",
        "",
        "E0825",
        "j",
    ),
    (
        "clock x; bool b;\nprocess P() { state a, c; init a; trans a -> c { guard x > 1 || b; }; }\nsystem P;",
        "",
        "E0812",
        "x",
    ),
    (
        "clock x; int n;\nprocess P() { state a, c; init a; trans a -> c { guard x > n; }; }\nsystem P;",
        "",
        "E0812",
        "n",
    ),
    ("clock x;\nprocess P() { state a { x < 5 }; init a; }\nsystem P;", "", "E0813", "x < 5"),
    (
        "int f() { int i = 0; while (i < 200000) { i++; } return i; }\nconst int N = f();\nprocess P() { state a; init a; }\nsystem P;",
        "",
        "E0814",
        "while",
    ),
    (
        "clock y;\nint[0,5] n;\nbool f() { while (n < 3) { if (y > 2) return true; n++; } return false; }\nprocess P() { state a, b; init a; trans a -> b { guard f(); }; }\nsystem P;",
        "",
        "E0812",
        "y",
    ),
    (
        "int a[2];\nprocess P() { state s, t; init s; trans s -> t { assign a[2] = 1; }; }\nsystem P;",
        "",
        "E0815",
        "a[2]",
    ),
    (
        "process P(const int k) { state a; init a; }\nQ = P(1, 2);\nsystem Q;",
        "",
        "E0816",
        "Q = P(1, 2);",
    ),
    ("process P() { state a; init a; }\nsystem P;", "control: A<> P.nowhere", "E0819", "P.nowhere"),
    (
        "clock x;\nprocess P() { state a, b; init a; trans a -> b { assign x = -1; }; }\nsystem P;",
        "",
        "E0820",
        "x = -1",
    ),
    ("process P() { state a; init a; trans a -> { }; }", "", "E0801", "{"),
    ("process P() { state a; init b; }", "", "E0810", "b"),
    (
        "int n;\nprocess P() { state a, b; init a; trans a -> b { guard m > 0; }; }\nsystem P;",
        "",
        "E0810",
        "m",
    ),
];

#[test]
fn constructs_outside_the_subset_are_refused_where_they_are() {
    for &(model, queries, code, at) in REFUSALS {
        let mut sm = SourceMap::new();
        let f = sm.add("m.xta", model);
        let q = sm.add("m.q", queries);
        let qs = (!queries.is_empty()).then_some((q, queries));
        let err = match uppaal::read_xta(f, "m", model, qs) {
            Err(d) => d,
            Ok(_) => panic!("`{model}` / `{queries}` was accepted"),
        };
        assert_eq!(err.code, code, "`{model}` / `{queries}`: {err:#?}");
        assert!(tgac::cli::codes::lookup(code).is_some(), "{code} has no explanation");
        let span = err.primary_span().unwrap_or_else(|| panic!("{code} has no location"));
        let covered = sm.get(span.file).slice(span);
        assert!(covered.contains(at), "{code}: points at `{covered}`, not at `{at}` in `{model}`");
    }
}

/// A diagnostic on a query of a `.q` file quotes the query, not the model's text at
/// the same offsets.
#[test]
fn a_query_files_diagnostic_quotes_the_query_file() {
    let model = "int[0,1] n;\nprocess P() { state a; init a; }\nsystem P;";
    let q = "E<> P.a.b == 1";
    let mut sm = SourceMap::new();
    let f = sm.add("m.xta", model);
    let qf = sm.add("m.q", q);
    let Err(err) = uppaal::read_xta(f, "m", model, Some((qf, q))) else { panic!("read") };
    assert_eq!(err.code, "E0819", "{err:#?}");
    assert!(err.message.contains("`P.a.b`"), "{}", err.message);
    assert_eq!(err.primary_span().unwrap().file, qf);
}

#[test]
fn an_index_that_may_leave_its_array_is_checked_or_warned_about() {
    // In an assignment (and a guard) it is checked on the state: the label runs there.
    let model = "int[0,5] i; int[0,3] ok; int a[3];\nprocess P() { state s, t; init s; trans s -> t { guard a[i] == 0; assign a[ok % 3] = 1, a[i] = 2; }; }\nsystem P;";
    let mut sm = SourceMap::new();
    let f = sm.add("m.xta", model);
    let m = uppaal::read_xta(f, "m", model, None).unwrap();
    assert!(m.warnings.is_empty(), "{:#?}", m.warnings);
    let edge = &m.net.automata[0].edges[0];
    assert!(edge.run.is_some() && edge.guard.test.is_some(), "{edge:#?}");
    // In a query (and an invariant, a synchronisation) it is warned about.
    let q = "E<> a[i] == 2";
    let qf = sm.add("m.q", q);
    let m = uppaal::read_xta(f, "m", model, Some((qf, q))).unwrap();
    let codes: Vec<&str> = m.warnings.iter().map(|w| w.code.as_str()).collect();
    assert_eq!(codes, ["W0801"], "{:#?}", m.warnings);
    assert_eq!(sm.get(qf).slice(m.warnings[0].primary_span().unwrap()), "a[i]");
    assert!(tgac::cli::codes::lookup("W0801").is_some());
    let idx = "int[0,2] i; int a[3];\nprocess P() { state s, t; init s; trans s -> t { assign a[i] = 2; }; }\nsystem P;";
    let f = sm.add("n.xta", idx);
    let m = uppaal::read_xta(f, "n", idx, None).unwrap();
    assert!(m.warnings.is_empty() && m.net.automata[0].edges[0].run.is_none());
}

#[test]
fn xml_refusals_are_located_too() {
    let cases = [
        (
            "<nta><template><name>P</name><location id=\"a\"><name>a</name></location><init ref=\"z\"/></template></nta>",
            "E0818",
        ),
        ("<nta><declaration>int x</declaration>", "E0818"),
    ];
    for (xml, code) in cases {
        let mut sm = SourceMap::new();
        let f = sm.add("m.xml", xml);
        let err = uppaal::read_xml(f, "m", xml).err().unwrap_or_else(|| panic!("{xml} accepted"));
        assert_eq!(err.code, code, "{xml}: {err:#?}");
        assert!(err.primary_span().is_some(), "{code} not located");
    }
}

/// A network with origins dropped and conjunctions/disjunctions of queries flattened.
fn normal(net: &Network) -> Network {
    let mut n = net.clone();
    n.name.clear();
    n.clocks.iter_mut().for_each(|c| c.origin = Default::default());
    n.vars.iter_mut().for_each(|v| v.origin = Default::default());
    n.channels.iter_mut().for_each(|c| c.origin = Default::default());
    for a in &mut n.automata {
        a.origin = Default::default();
        a.locations.iter_mut().for_each(|l| l.origin = Default::default());
        a.edges.iter_mut().for_each(|e| e.origin = Default::default());
    }
    for q in &mut n.queries {
        match q {
            Query::Reach { goal } => flatten(goal),
            Query::Safety { safe } => flatten(safe),
            Query::Until { safe, goal } | Query::WeakUntil { safe, goal } => {
                flatten(safe);
                flatten(goal);
            }
        }
    }
    n
}

fn flatten(p: &mut Prop) {
    match p {
        Prop::Not(q) => flatten(q),
        Prop::And(_) | Prop::Or(_) => {
            let and = matches!(p, Prop::And(_));
            let (Prop::And(qs) | Prop::Or(qs)) = p else { unreachable!() };
            let mut out = Vec::new();
            for mut q in std::mem::take(qs) {
                flatten(&mut q);
                match q {
                    Prop::And(inner) if and => out.extend(inner),
                    Prop::Or(inner) if !and => out.extend(inner),
                    q => out.push(q),
                }
            }
            *qs = out;
        }
        _ => {}
    }
}

/// Builds `files` with `args`, reads the JSON, XML and XTA (+ .q) written back, and
/// compares the networks and (with `solve`) the verdicts of every query.
fn round_trip(label: &str, files: &[PathBuf], args: &[&str], solve: bool) {
    let dir = tmp(&label.replace(['/', ' '], "_"));
    let mut cmd: Vec<String> = vec!["build".into()];
    cmd.extend(files.iter().map(|f| f.display().to_string()));
    cmd.extend(args.iter().map(|a| a.to_string()));
    cmd.extend(["-o".into(), dir.display().to_string(), "--emit".into(), "json,xml,xta,q".into()]);
    let cmd: Vec<&str> = cmd.iter().map(String::as_str).collect();
    let (code, _, err) = tgac(&cmd);
    assert_eq!(code, 0, "{label}: {err}");
    let stem = files.last().unwrap().file_stem().unwrap().to_string_lossy().into_owned();
    let json = std::fs::read_to_string(dir.join(format!("{stem}.json"))).unwrap();
    let original = tgac::export::read_json(&json).unwrap();
    for ext in ["xml", "xta"] {
        let path = dir.join(format!("{stem}.{ext}"));
        let mut sm = SourceMap::new();
        let m = read(&mut sm, &path).unwrap_or_else(|d| {
            let text = tgac::diagnostic::render_terminal(&[*d], &sm, true);
            panic!("{label} {ext}: {text}")
        });
        assert_eq!(
            normal(&m.net),
            normal(&original),
            "{label}: {ext} reads back to another network"
        );
        for (i, q) in original.queries.iter().enumerate().filter(|_| solve) {
            let (a, b) = (verdict(&original, q), verdict(&m.net, &m.queries[i].query));
            assert_eq!(a, b, "{label} {ext}: query {} has another verdict", i + 1);
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn exported_examples_read_back_equal() {
    let ex = root().join("examples");
    let pairs = [
        ("stnu/stnu.ddl", "stnu/dc.plan"),
        ("stnu/stnu.ddl", "stnu/not_dc.plan"),
        ("rover/rover.ddl", "rover/rover_1p1w.plan"),
        ("rover/rover.ddl", "rover/rover_1p2w.plan"),
        ("rover/rover.ddl", "rover/rover_2p1w.plan"),
        ("rover/rover.ddl", "rover/rover_2p2w.plan"),
    ];
    for (d, p) in pairs {
        for enc in ["paper", "plan2tiga"] {
            let files = [ex.join(d), ex.join(p)];
            round_trip(&format!("{p} {enc}"), &files, &["--encoding", enc], true);
        }
    }
}

#[test]
fn exported_corpus_plans_read_back_equal() {
    let Some(corpus) = support::corpus("the exported corpus plans") else { return };
    let plans = Path::new(&corpus).join("platinum/plans");
    let mut files: Vec<PathBuf> = std::fs::read_dir(plans.join("examples"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "plan"))
        .filter(|p| !p.ends_with("Errore.plan"))
        .collect();
    files.sort();
    for p in &files {
        let args = ["--encoding", "plan2tiga"];
        round_trip(&p.display().to_string(), std::slice::from_ref(p), &args, true);
    }
    let domain = Path::new(&corpus).join("platinum/goac/dom/GOAC-Domain-PM3-controll2_20flex.ddl");
    for e in std::fs::read_dir(plans.join("goac")).unwrap() {
        let p = e.unwrap().path();
        if p.file_name().unwrap().to_string_lossy().starts_with("20160524_180149") {
            // Equal networks (origins aside) solve alike; this one takes minutes in debug.
            round_trip(&p.display().to_string(), &[domain.clone(), p.clone()], &[], false);
        }
    }
}

/// What PLATINUm's strategy loader reads: after the marker line, the initial
/// locations `( a.l b.m ) ` (it drops the first character and the last three) and the
/// clock equalities `(x==y && y==0)`; in the `.xta`, after a `-u->` line (which has
/// the `{`), the line with `assign` and one assignment a line while lines hold `:=`.
#[test]
fn platinum_executive_layouts() {
    let model = root().join("tests/uppaal/clockdiff.xta");
    let dir = tmp("platinum");
    let strat = dir.join("s.txt");
    let (code, out, err) = tgac(&[
        "solve",
        model.to_str().unwrap(),
        "--query",
        "2",
        "--strategy",
        strat.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out, "Verifying property 2 at line 2\n -- Property is satisfied.\n");
    let text = std::fs::read_to_string(&strat).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "Verifying property 2 at line 2");
    assert_eq!(lines[1], " -- Property is satisfied.");
    let at = lines.iter().position(|l| l.contains("gameInfoPlayInitial state:")).unwrap();
    assert_eq!(lines[at], "$v_gameInfoPlayInitial state:");
    let locs = lines[at + 1];
    assert!(locs.starts_with("( ") && locs.ends_with(" ) "), "`{locs}`");
    assert_eq!(locs[1..locs.len() - 3].trim(), "Game.s0");
    assert_eq!(lines[at + 2], "(x==y && y==0)");
    assert!(lines[at + 3..].iter().any(|l| l.starts_with("Strategy to win:")));
    assert!(lines.iter().any(|l| l.starts_with("State: ( ") && l.ends_with(" ) ")));
    // The XTA of a plan: nature's resets one a line after the `-u->` line.
    let Some(corpus) = support::corpus("the plan part") else { return };
    let plan = Path::new(&corpus).join("platinum/plans/examples/observation.plan");
    let (code, _, err) = tgac(&[
        "build",
        plan.to_str().unwrap(),
        "--encoding",
        "plan2tiga",
        "-o",
        dir.to_str().unwrap(),
        "--emit",
        "xta",
    ]);
    assert_eq!(code, 0, "{err}");
    let xta = std::fs::read_to_string(dir.join("observation.xta")).unwrap();
    let resets = nature_resets(&xta);
    let theirs = nature_resets(&std::fs::read_to_string(plan.with_extension("xta")).unwrap());
    assert_eq!(resets, theirs, "tgac's and plan2tiga's nature resets as the executive reads them");
    assert!(!resets.is_empty());
    std::fs::remove_dir_all(&dir).unwrap();
}

/// One nature's edge as the executive's loader reads it: from, to, [(clock, value)].
type NatureReset = (String, String, Vec<(String, String)>);

/// Every `-u->` edge, read the way the loader does.
fn nature_resets(xta: &str) -> Vec<NatureReset> {
    let lines: Vec<&str> = xta.lines().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        let l = lines[i];
        i += 1;
        if !l.contains("-u->") {
            continue;
        }
        let from = l[..l.find('-').unwrap()].trim().to_string();
        let to = l[l.find('>').unwrap() + 1..l.find('{').expect("`{` on the -u-> line")]
            .trim()
            .to_string();
        while !lines[i].contains("assign") {
            i += 1;
        }
        let mut rs = Vec::new();
        while lines[i].contains(":=") {
            let (lhs, rhs) = lines[i].split_once(":=").unwrap();
            let clock = lhs.split_whitespace().find(|w| w.contains("_clock")).unwrap_or("none");
            let v = if rhs.contains('0') {
                "0"
            } else if rhs.contains('H') {
                "H"
            } else {
                "?"
            };
            rs.push((clock.replace("_clock", ""), v.to_string()));
            i += 1;
        }
        rs.sort();
        out.push((from, to, rs));
    }
    out.sort();
    out
}

#[test]
fn command_line_answers_like_verifytga() {
    let model = root().join("tests/uppaal/plain.xta");
    let (code, out, err) = tgac(&["solve", model.to_str().unwrap(), "--all-queries"]);
    assert_eq!(code, 0, "{err}");
    let verdicts: Vec<&str> = out.lines().filter(|l| l.starts_with(" -- ")).collect();
    assert_eq!(verdicts.len(), 6, "{out}");
    assert!(
        out.starts_with("Verifying property 1 at line 2\n -- Property is satisfied.\n"),
        "{out}"
    );
    assert!(
        out.contains("Verifying property 2 at line 3\n -- Property is not satisfied.\n"),
        "{out}"
    );
    let (code, out, _) =
        tgac(&["solve", model.to_str().unwrap(), "--query", "4", "--format", "json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(
        (v["query"].as_u64(), v["line"].as_u64(), v["satisfied"].as_bool()),
        (Some(4), Some(5), Some(true))
    );
    // An XTA without a .q and no --queries: E0822; --queries gives them.
    let dir = tmp("cli");
    let lone = dir.join("lone.xta");
    std::fs::copy(&model, &lone).unwrap();
    let (code, _, err) = tgac(&["solve", lone.to_str().unwrap()]);
    assert_eq!(code, 1);
    assert!(err.contains("E0822"), "{err}");
    let q = model.with_extension("q");
    let (code, out, _) =
        tgac(&["solve", lone.to_str().unwrap(), "--queries", q.to_str().unwrap(), "--query", "5"]);
    assert_eq!(
        (code, out.as_str()),
        (0, "Verifying property 5 at line 6\n -- Property is not satisfied.\n")
    );
    // A refusal on the command line: coded and located in the file.
    let bad = dir.join("bad.xta");
    std::fs::write(&bad, "double d;\nprocess P() { state a; init a; }\nsystem P;\n").unwrap();
    let (code, _, err) = tgac(&["solve", bad.to_str().unwrap(), "--error-format", "json"]);
    assert_eq!(code, 1);
    assert!(err.contains("\"code\":\"E0802\"") && err.contains("\"line\":1"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_xml_model_takes_its_queries_from_a_file() {
    let model = root().join("tests/uppaal/separate.xml");
    let stale = "Verifying property 1 at line 1\n -- Property is not satisfied.\n";
    // The `.q` beside the model replaces its `<queries>`, with the note W0803.
    let (code, out, err) = tgac(&["solve", model.to_str().unwrap(), "--all-queries"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.starts_with("Verifying property 1 at line 2\n -- Property is satisfied.\n"),
        "{out}"
    );
    assert!(out.contains("Verifying property 3 at line 5\n"), "{out}");
    assert!(err.contains("W0803"), "{err}");
    // `--queries FILE` with an XML model (a copy away from its `.q`).
    let dir = tmp("xmlq");
    let lone = dir.join("lone.xml");
    std::fs::copy(&model, &lone).unwrap();
    let (code, out, _) = tgac(&["solve", lone.to_str().unwrap()]);
    assert_eq!((code, out.as_str()), (0, stale), "without a file, `<queries>`");
    let qs = dir.join("mine.q");
    std::fs::write(&qs, "E<> Door.locked\ncontrol: A[] Door.closed\n").unwrap();
    let (code, out, err) = tgac(&[
        "solve",
        lone.to_str().unwrap(),
        "--queries",
        qs.to_str().unwrap(),
        "--all-queries",
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(
        out,
        "Verifying property 1 at line 1\n -- Property is satisfied.\nVerifying property 2 at line 2\n -- Property is not satisfied.\n"
    );
    // The same queries in both: no note (as `tgac build --emit xml,q` writes them).
    assert!(err.contains("W0803"), "{err}");
    std::fs::write(&qs, "control: A[] Door.closed\n").unwrap();
    let (code, out, err) =
        tgac(&["solve", lone.to_str().unwrap(), "--queries", qs.to_str().unwrap()]);
    assert_eq!((code, out.as_str()), (0, stale));
    assert!(!err.contains("W0803"), "{err}");
    // Neither `<queries>` nor a file: E0822, whose help names the flag.
    let bare = dir.join("bare.xml");
    let text = std::fs::read_to_string(&model).unwrap();
    let cut = text[..text.find("  <queries>").unwrap()].to_string() + "</nta>\n";
    std::fs::write(&bare, cut).unwrap();
    let (code, _, err) = tgac(&["solve", bare.to_str().unwrap()]);
    assert_eq!(code, 1);
    assert!(err.contains("E0822") && err.contains("--queries"), "{err}");
    let (code, out, _) =
        tgac(&["solve", bare.to_str().unwrap(), "--queries", qs.to_str().unwrap()]);
    assert_eq!((code, out.as_str()), (0, stale));
    assert!(tgac::cli::codes::lookup("W0803").is_some());
    std::fs::remove_dir_all(&dir).unwrap();
}

fn json_of(out: &str) -> serde_json::Value {
    serde_json::from_str(out.trim()).unwrap_or_else(|e| panic!("{e}: {out}"))
}

/// `tgac build --objective time` writes `control_t*:` queries; the XML and the XTA
/// read back give the same least worst-case time as `solve NET.json --objective time`.
#[test]
fn time_optimal_queries_round_trip() {
    let dir = tmp("time");
    for plan in ["dc", "early"] {
        let (ddl, p) = ("examples/stnu/stnu.ddl".to_string(), format!("examples/stnu/{plan}.plan"));
        let o = dir.to_str().unwrap();
        let (code, _, err) =
            tgac(&["build", &ddl, &p, "--objective", "time", "--emit", "json,xml,q,xta", "-o", o]);
        assert_eq!(code, 0, "{err}");
        let file = |ext: &str| dir.join(format!("{plan}.{ext}")).display().to_string();
        assert!(std::fs::read_to_string(file("q")).unwrap().starts_with("control_t*: "));
        let (code, out, err) =
            tgac(&["solve", &file("json"), "--objective", "time", "--format", "json"]);
        assert_eq!(code, 0, "{err}");
        let want = json_of(&out)["time_bound"].as_i64().expect("a time bound");
        for ext in ["xml", "xta"] {
            let (code, out, err) = tgac(&["solve", &file(ext), "--format", "json"]);
            assert_eq!(code, 0, "{err}");
            let v = json_of(&out);
            assert_eq!(v["satisfied"], true, "{plan}.{ext}: {v}");
            assert_eq!(v["time_bound"].as_i64(), Some(want), "{plan}.{ext}: {v}");
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// verifytga's `-w0` prints the strategy after the verdict (as `--strategy` writes
/// it), `-t0` a trace on stderr; other formats, and the flags on plans, are E0824.
#[test]
fn verifytga_flags() {
    let model = root().join("tests/uppaal/time.xta");
    let m = model.to_str().unwrap();
    let dir = tmp("flags");
    let file = dir.join("s.txt");
    let (code, out, err) =
        tgac(&["solve", m, "--query", "3", "-w0", "-t", "0", "--strategy", file.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.starts_with("Verifying property 3 at line 3\n -- Property is not satisfied.\n"),
        "{out}"
    );
    assert!(out.contains("beyond the limit 3"), "{out}");
    let written = std::fs::read_to_string(&file).unwrap();
    let printed: String =
        out.lines().filter(|l| !l.contains("worst-case")).map(|l| l.to_string() + "\n").collect();
    assert_eq!(printed.trim_end(), written.trim_end());
    assert!(written.contains("$v_gameInfoPlayInitial state:\n( P.start ) \n"), "{written}");
    assert!(written.contains("Counter strategy"), "{written}");
    assert!(err.contains("Trace of property 3, the counter-play"), "{err}");
    assert!(err.contains("nature: P.mid -> P.detour"), "{err}");
    // The heuristic of query 4 is read but not used.
    assert!(err.contains("W0802"), "{err}");
    for bad in [&["-w1"][..], &["-t", "2"]] {
        let mut args = vec!["solve", m];
        args.extend_from_slice(bad);
        let (code, _, err) = tgac(&args);
        assert_eq!(code, 1, "{bad:?}");
        assert!(err.contains("E0824"), "{bad:?}: {err}");
    }
    let (code, _, err) = tgac(&["solve", "examples/stnu/stnu.ddl", "examples/stnu/dc.plan", "-w0"]);
    assert_eq!(code, 1);
    assert!(err.contains("E0824"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// UPPAAL's language, construct by construct, as docs/uppaal.md's table "The language,
/// construct by construct" lists it: `(construct, XTA model, query, expected)`, the
/// expectation `sat`/`unsat` for a construct read and solved, or the code of a refusal
/// (when reading, or when solving: E0601 is UPPAAL's run-time error of an assignment
/// out of range). Each row's model is minimal and its verdict worked out by hand.
const LANGUAGE: &[(&str, &str, &str, &str)] = &[
    (
        "bool",
        "bool b = false;\nprocess P() { state a, c; init a; trans a -> c { assign b = true; }; }\nsystem P;",
        "E<> b",
        "sat",
    ),
    (
        "int[a,b]",
        "int[0,3] n;\nprocess P() { state a, c; init a; trans a -> c { assign n = 3; }; }\nsystem P;",
        "E<> n == 3",
        "sat",
    ),
    (
        "int (16-bit)",
        "int n = 32767;\nprocess P() { state a, c; init a; trans a -> c { assign n = n + 1; }; }\nsystem P;",
        "E<> P.c",
        "E0601",
    ),
    (
        "assignment out of range",
        "int[0,3] n = 3;\nprocess P() { state a, c; init a; trans a -> c { assign n++; }; }\nsystem P;",
        "E<> P.c",
        "E0601",
    ),
    (
        "const",
        "const int N = 2;\nint[0,N] n;\nprocess P() { state a, c; init a; trans a -> c { assign n = N; }; }\nsystem P;",
        "E<> n == 2",
        "sat",
    ),
    (
        "typedef",
        "typedef int[0,2] id_t;\nid_t i;\nprocess P() { state a, c; init a; trans a -> c { assign i = 2; }; }\nsystem P;",
        "E<> i == 2",
        "sat",
    ),
    (
        "arrays",
        "int a[3] = {1, 2, 3};\nprocess P() { state s, c; init s; trans s -> c { assign a[1] = a[0] + a[2]; }; }\nsystem P;",
        "E<> a[1] == 4",
        "sat",
    ),
    (
        "clock, guard, invariant",
        "clock x;\nprocess P() { state a { x <= 2 }, c; init a; trans a -> c { guard x >= 1; }; }\nsystem P;",
        "control: A<> P.c",
        "sat",
    ),
    (
        "clock difference",
        "clock x, y;\nprocess P() { state a, c; init a; trans a -> c { guard x - y > 0; }; }\nsystem P;",
        "E<> P.c",
        "unsat",
    ),
    (
        "nature's edge (-u->)",
        "clock x;\nprocess P() { state a { x <= 2 }, c, d; init a; trans a -u-> c { }, a -> d { guard x >= 1; }; }\nsystem P;",
        "control: A<> P.d",
        "unsat",
    ),
    (
        "chan",
        "chan g;\nprocess P() { state a, c; init a; trans a -> c { sync g!; }; }\nprocess Q() { state a, c; init a; trans a -> c { sync g?; }; }\nsystem P, Q;",
        "E<> P.c && Q.c",
        "sat",
    ),
    (
        "broadcast chan",
        "broadcast chan g;\nprocess P() { state a, c; init a; trans a -> c { sync g!; }; }\nsystem P;",
        "E<> P.c",
        "sat",
    ),
    (
        "urgent chan",
        "urgent chan g; clock x;\nprocess P() { state a, c; init a; trans a -> c { sync g!; }; }\nprocess Q() { state a, c; init a; trans a -> c { sync g?; }; }\nsystem P, Q;",
        "E<> P.a && x > 0",
        "unsat",
    ),
    (
        "urgent location",
        "clock x;\nprocess P() { state a, c; urgent a; init a; trans a -> c { }; }\nsystem P;",
        "E<> P.a && x > 0",
        "unsat",
    ),
    (
        "committed location",
        "clock x;\nprocess P() { state a, c; commit a; init a; trans a -> c { }; }\nsystem P;",
        "E<> P.a && x > 0",
        "unsat",
    ),
    (
        "template parameters",
        "int[0,5] n;\nprocess P(int &v, const int k) { state a, c; init a; trans a -> c { assign v = k; }; }\nQ = P(n, 4);\nsystem Q;",
        "E<> n == 4",
        "sat",
    ),
    (
        "select",
        "int[0,2] n;\nprocess P() { state a, c; init a; trans a -> c { select i : int[0,2]; assign n = i; }; }\nsystem P;",
        "E<> n == 2",
        "sat",
    ),
    (
        "forall, exists, sum",
        "int a[3] = {1, 2, 3};\nprocess P() { state s, c; init s; trans s -> c { guard forall (i : int[0,2]) a[i] > 0 && exists (i : int[0,2]) a[i] == 3 && (sum (i : int[0,2]) a[i]) == 6; }; }\nsystem P;",
        "E<> P.c",
        "sat",
    ),
    (
        "c ? a : b, <?, >?",
        "int[0,9] n;\nprocess P() { state a, c; init a; trans a -> c { assign n = (n == 0 ? 4 : 1) >? (2 <? 7); }; }\nsystem P;",
        "E<> n == 4",
        "sat",
    ),
    (
        "function: for over a constant range",
        "int[0,9] n;\nvoid f() { for (i : int[0,2]) { n = n + 1; } }\nprocess P() { state a, c; init a; trans a -> c { assign f(); }; }\nsystem P;",
        "E<> n == 3",
        "sat",
    ),
    (
        "function: if on the state, return",
        "int[0,9] n = 2;\nint g(int v) { if (v > 1) { return v - 1; } return v + 5; }\nprocess P() { state a, c; init a; trans a -> c { assign n = g(n); }; }\nsystem P;",
        "E<> n == 1",
        "sat",
    ),
    (
        "function: while with a local counter",
        "int[0,9] n;\nvoid f() { int i = 0; while (i < 4) { n++; i++; } }\nprocess P() { state a, c; init a; trans a -> c { assign f(); }; }\nsystem P;",
        "E<> n == 4",
        "sat",
    ),
    (
        "function: while over the state",
        "int[0,5] n;\nvoid f() { while (n < 3) { n++; } }\nprocess P() { state a, c; init a; trans a -> c { assign f(); }; }\nsystem P;",
        "E<> n == 3",
        "sat",
    ),
    (
        "function: for (init; cond; step) over the state",
        "int[0,9] n = 4;\nint[0,9] m;\nvoid f() { int i; for (i = 0; i < n; i++) { m = m + 2; } m = m / 2; }\nprocess P() { state a, c; init a; trans a -> c { assign f(); }; }\nsystem P;",
        "E<> m == 4",
        "sat",
    ),
    (
        "function: do ... while over the state",
        "int[0,9] n = 0;\nvoid f() { do { n++; } while (n < 0); }\nprocess P() { state a, c; init a; trans a -> c { assign f(); }; }\nsystem P;",
        "E<> n == 1",
        "sat",
    ),
    (
        "function: local array, loop over the state",
        "int[0,3] len = 3;\nint a[3] = {4, 5, 6};\nvoid f() { int t[3]; int i = 0; while (i < len) { t[i] = a[i]; i++; } a[0] = t[2]; a[2] = t[0]; }\nprocess P() { state s, c; init s; trans s -> c { assign f(); }; }\nsystem P;",
        "E<> a[0] == 6 && a[2] == 4",
        "sat",
    ),
    (
        "function: reference parameter, loop over the state",
        "int[0,9] n;\nint[0,9] k = 3;\nvoid f(int &x) { while (x < k) { x++; } }\nprocess P() { state a, c; init a; trans a -> c { assign f(n); }; }\nsystem P;",
        "E<> n == 3",
        "sat",
    ),
    (
        "function: a guard calling a loop over the state",
        "int[0,5] n = 2;\nbool big() { int i = 0; while (i < n) { i++; } return i >= 2; }\nprocess P() { state a, c; init a; trans a -> c { guard big(); }; }\nsystem P;",
        "E<> P.c",
        "sat",
    ),
    (
        "function: recursion",
        "int[0,5] n = 2;\nint f(int k) { return k == 0 ? 0 : 2 + f(k - 1); }\nprocess P() { state a, c; init a; trans a -> c { assign n = f(n); }; }\nsystem P;",
        "E<> n == 4",
        "sat",
    ),
    (
        "function: recursion deeper than 100 calls",
        "int[0,200] n = 150;\nint f(int k) { return k == 0 ? 0 : f(k - 1); }\nprocess P() { state a, c; init a; trans a -> c { assign n = f(n); }; }\nsystem P;",
        "E<> P.c",
        "E0616",
    ),
    (
        "function: an assignment out of range, run on the state",
        "int[0,3] n;\nvoid f() { int i = 0; while (i <= n + 3) { n++; i++; } }\nprocess P() { state a, c; init a; trans a -> c { assign f(); }; }\nsystem P;",
        "E<> P.c",
        "E0601",
    ),
    (
        "function: an index out of bounds, run on the state",
        "int a[2];\nint[0,3] n = 3;\nvoid f() { int i = 0; while (i < n) { a[i] = 1; i++; } }\nprocess P() { state s, c; init s; trans s -> c { assign f(); }; }\nsystem P;",
        "E<> P.c",
        "E0615",
    ),
    (
        "function: a clock reset under a condition on the state",
        "clock x;\nint[0,1] n = 1;\nvoid f() { if (n == 1) { x = 0; } }\nprocess P() { state a { x <= 3 }, c, d; init a; trans a -> c { guard x >= 2; assign f(); }, c -> d { guard x >= 1 && x <= 1; }; }\nsystem P;",
        "E<> P.d",
        "sat",
    ),
    (
        "struct: a variable, its fields in an update and a guard",
        "typedef struct { int[0,9] id; bool busy; } job_t;\njob_t j = {2, true};\nprocess P() { state a, c, d; init a; trans a -> c { guard j.busy && j.id == 2; assign j.id = j.id + 1, j.busy = false; }, c -> d { guard !j.busy; }; }\nsystem P;",
        "E<> P.d && j.id == 3",
        "sat",
    ),
    (
        "struct: `struct { ... }` written in place",
        "struct { int[0,3] a; int[0,3] b[2]; } s = {1, {2, 3}};\nprocess P() { state a, c; init a; trans a -> c { assign s.b[1] = s.a + s.b[0]; }; }\nsystem P;",
        "E<> s.b[1] == 3",
        "sat",
    ),
    (
        "struct: an array of structs, an index on the state",
        "typedef struct { int[0,9] id; bool busy; } job_t;\njob_t q[2]; int[0,1] i = 1;\nprocess P() { state a, c; init a; trans a -> c { assign q[i].id = 5, q[i].busy = true; }; }\nsystem P;",
        "E<> q[1].id == 5 && q[1].busy && q[0].id == 0",
        "sat",
    ),
    (
        "struct: assignment of a whole struct",
        "typedef struct { int[0,9] id; bool busy; } job_t;\njob_t a = {4, true}, b;\nprocess P() { state s, t; init s; trans s -> t { assign b = a, a.id = 0; }; }\nsystem P;",
        "E<> b.id == 4 && b.busy && a.id == 0",
        "sat",
    ),
    (
        "struct: nested structs",
        "typedef struct { int[0,9] id; bool busy; } job_t;\ntypedef struct { job_t j; int[0,9] n; } slot_t; slot_t s = {{7, false}, 1};\nprocess P() { state a, c; init a; trans a -> c { assign s.n = s.j.id, s.j.busy = true; }; }\nsystem P;",
        "E<> s.n == 7 && s.j.busy",
        "sat",
    ),
    (
        "struct: a parameter by value (a copy) and by reference (an alias)",
        "typedef struct { int[0,9] id; bool busy; } job_t;\njob_t a = {3, true}; int[0,9] m;\nint get(job_t r) { r.id = 0; return r.id + r.busy; }\nvoid bump(job_t &r) { r.id++; }\nprocess P() { state s, t; init s; trans s -> t { assign m = get(a), bump(a); }; }\nsystem P;",
        "E<> m == 1 && a.id == 4",
        "sat",
    ),
    (
        "struct: a local struct in a function",
        "typedef struct { int[0,9] id; bool busy; } job_t;\njob_t a = {3, true};\nvoid f() { job_t t = a; t.id = 1; a.id = t.id + a.id; }\nprocess P() { state s, c; init s; trans s -> c { assign f(); }; }\nsystem P;",
        "E<> a.id == 4",
        "sat",
    ),
    (
        "struct: fields in a function run on the state",
        "typedef struct { int[0,9] id; bool busy; } job_t;\njob_t q[3] = {{1, true}, {2, true}, {3, false}}; int[0,3] len = 3; int[0,9] n;\nvoid count() { int i = 0; while (i < len) { if (q[i].busy) n += q[i].id; i++; } }\nprocess P() { state s, c; init s; trans s -> c { assign count(); }; }\nsystem P;",
        "E<> n == 3",
        "sat",
    ),
    (
        "struct: a template parameter by reference",
        "typedef struct { int[0,9] id; bool busy; } job_t;\njob_t a, b;\nprocess P(job_t &j, const int k) { state s, c; init s; trans s -> c { assign j.id = k; }; }\nP1 = P(a, 1); P2 = P(b, 2);\nsystem P1, P2;",
        "E<> a.id == 1 && b.id == 2",
        "sat",
    ),
    (
        "struct: a constant struct as a template parameter by value",
        "typedef struct { int[0,9] id; bool busy; } job_t;\nconst job_t one = {1, true}; int[0,9] n;\nprocess P(const job_t j) { state s, c; init s; trans s -> c { assign n = j.id + j.busy; }; }\nP1 = P(one);\nsystem P1;",
        "E<> n == 2",
        "sat",
    ),
    (
        "struct: `meta`",
        "typedef struct { int[0,9] id; bool busy; } job_t;\nmeta job_t t; int[0,9] n;\nprocess P() { state s, c; init s; trans s -> c { assign t.id = 4, n = t.id; }; }\nsystem P;",
        "E<> n == 4",
        "sat",
    ),
    (
        "struct: a field out of its range",
        "typedef struct { int[0,9] id; bool busy; } job_t;\njob_t j = {9, false};\nprocess P() { state s, c; init s; trans s -> c { assign j.id++; }; }\nsystem P;",
        "E<> P.c",
        "E0601",
    ),
    (
        "struct: compared with `==` and `!=` (a guard, a query)",
        "typedef struct { int[0,9] id; bool busy; } job_t;\njob_t a = {3, true}, b;\nprocess P() { state s, c, d; init s; trans s -> c { guard a != b; assign b = a; }, c -> d { guard a == b; }; }\nsystem P;",
        "E<> P.d && a == b && !(a != b)",
        "sat",
    ),
    (
        "struct: compared with a struct of another type",
        "typedef struct { int[0,9] id; } a_t;\ntypedef struct { int[0,9] n; } b_t;\na_t a; b_t b;\nprocess P() { state s, c; init s; trans s -> c { guard a == b; }; }\nsystem P;",
        "",
        "E0811",
    ),
    (
        "struct: compared with a number",
        "typedef struct { int[0,9] id; bool busy; } job_t;\njob_t a;\nprocess P() { state s, c; init s; trans s -> c { guard a == 0; }; }\nsystem P;",
        "",
        "E0811",
    ),
    (
        "struct: compared with a number in a function run on the state",
        "typedef struct { int[0,9] id; bool busy; } job_t;\njob_t a;\nbool f() { return a == 0; }\nprocess P() { state s, c; init s; trans s -> c { guard f(); }; }\nsystem P;",
        "",
        "E0811",
    ),
    (
        "struct: a call's struct compared in a function run on the state",
        "typedef struct { int[0,9] id; bool busy; } job_t;\njob_t a = {3, true}, b;\njob_t mk() { return a; }\nbool eq() { return mk() == b; }\nbool ne() { return b != mk(); }\nprocess P() { state s, c, d; init s; trans s -> c { guard ne() && !eq(); assign b = a; }, c -> d { guard eq() && !ne(); }; }\nsystem P;",
        "E<> P.d && b == a",
        "sat",
    ),
    (
        "a location as a boolean in a query (`==`, `!=`)",
        "int[0,1] n;\nprocess P(const int[0,1] i) { state off, on; init off; trans off -> on { guard n == i; assign n = 1 - n; }; }\nQ0 = P(0); Q1 = P(1);\nsystem Q0, Q1;",
        "E<> Q0.on == Q1.on && Q0.on && Q1.on != false",
        "sat",
    ),
    (
        "a location as a boolean in a query: never both",
        "int[0,1] n;\nprocess P(const int[0,1] i) { state off, on; init off; trans off -> on { guard n == i; assign n = 1 - n; }; }\nQ0 = P(0); Q1 = P(1);\nsystem Q0, Q1;",
        "E<> Q0.off == Q1.on && Q1.on",
        "unsat",
    ),
    (
        "struct: a field of a call's struct in a function run on the state",
        "typedef struct { int[0,9] id; bool busy; } job_t;\nint[0,9] n = 2; int[0,9] m;\njob_t mk(int[0,9] i) { job_t r = {0, true}; r.id = i; return r; }\nint[0,9] idof() { int[0,9] k = 0; while (k < n) k++; return mk(k + 1).id; }\nprocess P() { state s, c; init s; trans s -> c { guard mk(n).busy; assign m = idof(); }; }\nsystem P;",
        "E<> P.c && m == 3",
        "sat",
    ),
    (
        "arrays compared with `==`",
        "int a[2] = {1, 2}, b[2];\nprocess P() { state s, c, d; init s; trans s -> c { assign b[0] = 1, b[1] = 2; }, c -> d { guard a == b; }; }\nsystem P;",
        "E<> P.d",
        "sat",
    ),
    (
        "struct: returned by a function (at load time)",
        "typedef struct { int[0,9] id; bool busy; } job_t;\njob_t a;\njob_t mk(int[0,9] i) { job_t r = {0, true}; r.id = i; return r; }\nprocess P() { state s, c; init s; trans s -> c { assign a = mk(4); }; }\nsystem P;",
        "E<> a.id == 4 && a.busy",
        "sat",
    ),
    (
        "struct: returned under a condition on the state",
        "typedef struct { int[0,9] id; bool busy; } job_t;\nint[0,1] n = 1; job_t a = {1, true}, b = {2, false}, c;\njob_t pick() { if (n > 0) return a; return b; }\nprocess P() { state s, t; init s; trans s -> t { assign c = pick(), n = 0; }; }\nsystem P;",
        "E<> P.t && c == a && c.id == 1",
        "sat",
    ),
    (
        "struct: returned by a function run on the state, passed on by value",
        "typedef struct { int[0,9] id; bool busy; } job_t;\njob_t q[3] = {{1, false}, {2, true}, {3, true}}; int[0,3] len = 2; int[0,9] n;\njob_t first() { int[0,2] i = 0; while (i + 1 < len && !q[i].busy) i++; return q[i]; }\nint id_of(job_t j) { return j.id; }\nprocess P() { state s, c; init s; trans s -> c { assign n = id_of(first()); }; }\nsystem P;",
        "E<> P.c && n == 2",
        "sat",
    ),
    (
        "struct: `c ? a : b` of structs",
        "typedef struct { int[0,9] id; bool busy; } job_t;\nint[0,1] n = 1; job_t a = {1, true}, b = {2, false}, c;\nprocess P() { state s, t; init s; trans s -> t { assign c = n > 0 ? a : b; }; }\nsystem P;",
        "E<> c == a",
        "sat",
    ),
    (
        "struct: a returned struct used as a number",
        "typedef struct { int[0,9] id; bool busy; } job_t;\njob_t a;\njob_t mk() { return a; }\nint[0,9] n;\nprocess P() { state s, c; init s; trans s -> c { assign n = mk() + 1; }; }\nsystem P;",
        "",
        "E0811",
    ),
    (
        "struct: a clock field in a guard, a reset and a query",
        "typedef struct { clock x; int[0,3] n; } timer_t;\ntimer_t t;\nprocess P() { state a, b; init a; trans a -> b { guard t.x >= 1; assign t.n = 1, t.x = 0; }; }\nsystem P;",
        "E<> P.b && t.n == 1 && t.x > 5",
        "sat",
    ),
    (
        "struct: a clock field in an invariant",
        "typedef struct { clock x; int[0,3] n; } timer_t;\ntimer_t t;\nprocess P() { state a { t.x <= 2 }, b; init a; trans a -> b { guard t.x >= 1; }; }\nsystem P;",
        "E<> P.a && t.x > 2",
        "unsat",
    ),
    (
        "struct: a clock field initialised to other than 0",
        "typedef struct { clock x; int[0,3] n; } timer_t;\ntimer_t t = {1, 0};\nprocess P() { state a; init a; }\nsystem P;",
        "",
        "E0811",
    ),
    (
        "struct: a function returning a struct with a clock field",
        "typedef struct { clock x; int[0,3] n; } timer_t;\ntimer_t t;\ntimer_t get() { return t; }\nint[0,3] n;\nprocess P() { state a, b; init a; trans a -> b { assign n = get().n; }; }\nsystem P;",
        "",
        "E0811",
    ),
    (
        "struct: a channel field (UPPAAL's type checker refuses it too)",
        "typedef struct { chan c; } t;",
        "",
        "E0811",
    ),
    (
        "meta",
        "meta int m;\nint[0,9] n;\nprocess P() { state a, c; init a; trans a -> c { assign m = 4, n = m; }; }\nsystem P;",
        "E<> n == 4",
        "sat",
    ),
    ("double", "double d;", "", "E0802"),
    (
        "`scalar[N]`: a variable, assigned from a select, compared with `==`, `!=`",
        "typedef scalar[3] id_t;\nid_t a, b;\nprocess P() { state s, c; init s; trans s -> c { select i : id_t; guard i != a; assign b = i; }; }\nsystem P;",
        "E<> P.c && b != a && !(b == a)",
        "sat",
    ),
    (
        "`scalar[N]`: an array indexed by the set, `forall`, `exists`, `sum`",
        "typedef scalar[3] id_t;\nint[0,1] a[id_t];\nprocess P() { state s; init s; trans s -> s { select i : id_t; guard a[i] == 0; assign a[i] = 1; }; }\nsystem P;",
        "E<> (sum (i : id_t) a[i]) == 3 && forall (i : id_t) a[i] == 1 && !exists (i : id_t) a[i] == 0",
        "sat",
    ),
    (
        "`scalar[N]`: template parameters, one process per element",
        "typedef scalar[2] id_t;\nid_t owner; bool taken;\nprocess P(const id_t id) { state idle, cs; init idle; trans idle -> cs { guard !taken; assign taken = true, owner = id; }; }\nsystem P;",
        "A[] forall (i : id_t) P(i).cs imply owner == i",
        "sat",
    ),
    (
        "`scalar[N]`: `for (i : T)` in a function, a scalar parameter",
        "typedef scalar[3] id_t;\nint[0,3] a[id_t]; id_t k;\nvoid fill(id_t j) { for (i : id_t) a[i] = 1; a[j] = 3; }\nprocess P() { state s, c; init s; trans s -> c { assign fill(k); }; }\nsystem P;",
        "E<> P.c && a[k] == 3 && (sum (i : id_t) a[i]) == 5",
        "sat",
    ),
    (
        "`scalar[N]`: compared with `<`",
        "typedef scalar[3] id_t;\nid_t a, b;\nprocess P() { state s, c; init s; trans s -> c { guard a < b; }; }\nsystem P;",
        "",
        "E0811",
    ),
    (
        "`scalar[N]`: arithmetic",
        "typedef scalar[3] id_t;\nid_t a; int n;\nprocess P() { state s, c; init s; trans s -> c { assign n = a + 1; }; }\nsystem P;",
        "",
        "E0811",
    ),
    (
        "`scalar[N]`: assigned a number",
        "typedef scalar[3] id_t;\nid_t a;\nprocess P() { state s, c; init s; trans s -> c { assign a = 1; }; }\nsystem P;",
        "",
        "E0811",
    ),
    (
        "`scalar[N]`: an array indexed by the set, indexed by a number",
        "typedef scalar[3] id_t;\nint a[id_t];\nprocess P() { state s, c; init s; trans s -> c { assign a[0] = 1; }; }\nsystem P;",
        "",
        "E0811",
    ),
    (
        "`scalar[N]`: scalars of two sets compared",
        "typedef scalar[3] id_t;\ntypedef scalar[3] other_t;\nid_t a; other_t b;\nprocess P() { state s, c; init s; trans s -> c { guard a == b; }; }\nsystem P;",
        "",
        "E0811",
    ),
    (
        "break, continue",
        "int[0,5] n;\nvoid f() { for (i : int[0,4]) { if (i == 1) continue; if (i == 3) break; n = n + 1; } }\nprocess P() { state a, c; init a; trans a -> c { assign f(); }; }\nsystem P;",
        "E<> n == 2",
        "sat",
    ),
    (
        "bitwise operators `&`, `|`, `^`, `<<`, `>>`, `~`",
        "int n = 6; int a, b, c, d, e, f;\nprocess P() { state s, t; init s; trans s -> t { assign a = n & 3, b = n | 9, c = n ^ 5, d = 1 << 4, e = n >> 1, f = ~n; }; }\nsystem P;",
        "E<> a == 2 && b == 15 && c == 3 && d == 16 && e == 3 && f == -7",
        "sat",
    ),
    (
        "bitwise compound assignments (`&=`, `|=`, `^=`, `<<=`, `>>=`)",
        "int n = 12;\nprocess P() { state s, t; init s; trans s -> t { assign n &= 10, n |= 1, n ^= 3, n <<= 2, n >>= 3; }; }\nsystem P;",
        "E<> n == 5",
        "sat",
    ),
    (
        "bitwise operators in a guard and a query",
        "int n = 5;\nprocess P() { state s, t; init s; trans s -> t { guard (n & 4) != 0 && (n & 2) == 0; }; }\nsystem P;",
        "E<> P.t && (n & 1) == 1",
        "sat",
    ),
    (
        "a shift by a negative count",
        "int n = 1; int[-1,1] k = -1;\nprocess P() { state s, t; init s; trans s -> t { assign n = n << k; }; }\nsystem P;",
        "E<> P.t",
        "E0602",
    ),
    (
        "`sum` as a function's name (UPPAAL reserves it)",
        "int sum(int a, int b) { return a + b; }\nprocess P() { state s; init s; }\nsystem P;",
        "",
        "E0801",
    ),
    (
        "`sum(...)` called as a function",
        "int n;\nprocess P() { state s, t; init s; trans s -> t { assign n = sum(1, 2); }; }\nsystem P;",
        "",
        "E0801",
    ),
    ("import", "import \"libm.so\" { int f(); };", "", "E0805"),
    ("process priorities", "process P() { state a; init a; }\nsystem P < P;", "", "E0806"),
    (
        "random",
        "int n;\nprocess P() { state a, c; init a; trans a -> c { assign n = random(3); }; }\nsystem P;",
        "",
        "E0804",
    ),
];

#[test]
fn the_language_construct_by_construct() {
    let mut failures = Vec::new();
    for &(construct, model, query, want) in LANGUAGE {
        let mut sm = SourceMap::new();
        let f = sm.add("m.xta", model);
        let q = sm.add("m.q", query);
        let qs = (!query.is_empty()).then_some((q, query));
        let got = match uppaal::read_xta(f, "m", model, qs) {
            Err(d) => d.code,
            Ok(m) if m.queries.is_empty() => "read".to_string(),
            Ok(m) => {
                let mut opts = Options { max_states: Some(100_000), ..Options::default() };
                match uppaal::answer_in(&m, 1, &mut opts, false) {
                    Err(d) => d.code,
                    Ok(a) => match a.decision {
                        Decision::Decided { verdict: Verdict::Controllable, .. } => "sat".into(),
                        Decision::Decided { .. } => "unsat".into(),
                        Decision::Unknown { .. } => "unknown".into(),
                    },
                }
            }
        };
        if got != want {
            failures.push(format!("{construct}: {got}, expected {want}"));
        }
        assert!(!want.starts_with('E') || tgac::cli::codes::lookup(want).is_some(), "{want}");
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Functions run on the state when an edge is taken (a loop whose condition reads
/// the state, recursion, `break`, ...): (what, global declarations, the edge's
/// labels, the successor worked out by hand). The model is one process `P` with a
/// clock `x` and one edge `a -> b`; the successor is the values of the variables
/// named in it (`name=value`, `y:=k` for a reset of clock `y`), `disabled` when the guard
/// is false, or the code of the run-time error (with `~text` the message holds).
const SUCCESSORS: &[(&str, &str, &str, &str)] = &[
    (
        "dequeue: a for loop over the queue",
        "int q[3] = {1, 2, 3}; int[0,3] len = 3;
         void dequeue() { int i; for (i = 0; i + 1 < len; i++) q[i] = q[i + 1]; len--; q[len] = 0; }",
        "assign dequeue();",
        "q[0]=2 q[1]=3 q[2]=0 len=2",
    ),
    (
        "a guard calling a while loop: true",
        "int q[3] = {1, 2, 0}; int[0,3] len = 2;
         bool queued(int u) { int i = 0; while (i < len) { if (q[i] == u) return true; i++; } return false; }",
        "guard queued(2);",
        "len=2",
    ),
    (
        "a guard calling a while loop: false",
        "int q[3] = {1, 2, 0}; int[0,3] len = 2;
         bool queued(int u) { int i = 0; while (i < len) { if (q[i] == u) return true; i++; } return false; }",
        "guard queued(3);",
        "disabled",
    ),
    (
        "a local array, two while loops",
        "int q[3] = {1, 2, 3}; int[0,3] len = 3;
         void rev() { int t[3]; int i = 0; while (i < len) { t[i] = q[i]; i++; }
                      i = 0; while (i < len) { q[i] = t[len - 1 - i]; i++; } }",
        "assign rev();",
        "q[0]=3 q[1]=2 q[2]=1",
    ),
    (
        "a reference to an array element",
        "int a[2] = {0, 1}; int[0,9] lim = 4;
         void upto(int &v) { while (v < lim) v++; }",
        "assign upto(a[1]);",
        "a[0]=0 a[1]=4",
    ),
    (
        "do ... while",
        "int n = 1; int k = 5;
         void dbl() { do { n = n * 2; } while (n < k); }",
        "assign dbl();",
        "n=8",
    ),
    (
        "for (i : T) with break",
        "typedef int[0,2] id_t; int q[3] = {5, 0, 0}; int[0,3] pos = 3;
         void first() { for (i : id_t) { if (q[i] == 0) { pos = i; break; } } }",
        "assign first();",
        "pos=1",
    ),
    (
        "continue",
        "int q[4] = {1, 2, 3, 4}; int[0,4] len = 4; int s;
         void odd() { int i = 0; while (i < len) { i++; if (q[i - 1] % 2 == 0) continue; s += q[i - 1]; } }",
        "assign odd();",
        "s=4",
    ),
    (
        "recursion on the state",
        "int[0,10] n = 4; int[0,200] r;
         int fact(int k) { if (k <= 1) return 1; return k * fact(k - 1); }",
        "assign r = fact(n);",
        "r=24",
    ),
    (
        "an array by value is a copy",
        "int q[3] = {1, 2, 3}; int[0,3] len = 2; int s;
         int total(int a[3]) { int t = 0; int i = 0; while (i < len) { t += a[i]; a[i] = 0; i++; } return t; }",
        "assign s = total(q);",
        "s=3 q[0]=1 q[1]=2",
    ),
    (
        "an exchange through a local (E0821 at load time)",
        "int a = 1; int b = 2;
         void swap() { int t = a; a = b; b = t; }",
        "assign swap();",
        "a=2 b=1",
    ),
    (
        "a clock reset under a condition on the state (E0820 at load time)",
        "int n = 1; clock y;
         void f() { if (n > 0) y = 2; n = 0; }",
        "assign f();",
        "n=0 y:=2",
    ),
    (
        "a meta variable as a temporary",
        "meta int tmp; int a = 3; int[0,3] len = 3;
         void f() { int i = 0; while (i < len) { tmp = a; a = tmp + 1; i++; } }",
        "assign f();",
        "a=6",
    ),
    (
        "the label's order: updates before and after the call",
        "int n = 1; int[0,3] len = 2;
         void f() { int i = 0; while (i < len) { n = n * 3; i++; } }",
        "assign n = n + 1, f(), len = 0;",
        "n=18 len=0",
    ),
    (
        "an array by reference",
        "int q[3] = {1, 2, 3}; int[0,3] len = 2;
         void clear(int &a[3]) { int i = 0; while (i < len) { a[i] = 0; i++; } }",
        "assign clear(q);",
        "q[0]=0 q[1]=0 q[2]=3",
    ),
    (
        "a clock by reference, reset to a computed value",
        "clock y; int[0,3] n = 2;
         void rst(clock &c) { int i = 0; while (i < n) i++; c = i + 1; }",
        "assign rst(y);",
        "y:=3 n=2",
    ),
    (
        "the returned value out of the return type's range",
        "int[0,9] n = 3;
         int[0,3] inc(int k) { int i = 0; while (i < k) i++; return i + 1; }",
        "assign n = inc(n);",
        "E0601 ~the returned value 4 is out of range [0,3]",
    ),
    (
        "an argument out of its parameter's range",
        "int[0,9] n = 3;
         void f(int[0,2] k) { while (k > 0) k--; }",
        "assign f(n);",
        "E0601 ~k (a local of `f`) := 3",
    ),
    (
        "an assignment out of range",
        "int[0,3] n = 0; bool go = true;
         void f() { while (go) n++; }",
        "assign f();",
        "E0601 ~in `f`: assignment n := 4 is out of range [0,3]",
    ),
    (
        "a local out of its range",
        "int[0,9] len = 5;
         void f() { int[0,3] i = 0; while (i < len) i++; }",
        "assign f();",
        "E0601 ~i (a local of `f`) := 4",
    ),
    (
        "an index out of bounds",
        "int a[2]; int[0,3] n = 3;
         void f() { int i = 0; while (i < n) { a[i] = 1; i++; } }",
        "assign f();",
        "E0615 ~index 2 is outside an array of size 2",
    ),
    (
        "an index that may leave its array, in an assignment (W0801 at load time)",
        "int a[3]; int[0,5] i = 4;",
        "assign a[i] = 2;",
        "E0615 ~index 4 is outside an array of size 3",
    ),
    (
        "an index that may leave its array, in a guard",
        "int a[3]; int[0,5] i = 3;",
        "guard a[i] == 0;",
        "E0615 ~index 3 is outside an array of size 3",
    ),
    (
        "an index that may leave its array, in range",
        "int a[3] = {1, 2, 3}; int[0,5] i = 2; int n;",
        "guard a[i] == 3; assign n = a[i] + i;",
        "n=5",
    ),
    (
        "a queue of records: dequeue by whole-struct assignments",
        "typedef struct { int[0,9] id; int[0,9] prio; } rec_t;
         rec_t q[3] = {{1, 5}, {2, 7}, {3, 1}}; int[0,3] len = 3; rec_t head;
         void pop() { int i; head = q[0]; for (i = 0; i + 1 < len; i++) q[i] = q[i + 1]; len--; q[len].id = 0; q[len].prio = 0; }",
        "assign pop();",
        "head.id=1 head.prio=5 q[0].id=2 q[0].prio=7 q[1].id=3 q[1].prio=1 q[2].id=0 q[2].prio=0 len=2",
    ),
    (
        "a queue of records: the highest priority, by a loop",
        "typedef struct { int[0,9] id; int[0,9] prio; } rec_t;
         rec_t q[3] = {{1, 5}, {2, 7}, {3, 1}}; int[0,3] len = 3; int[0,2] best;
         void top() { int i = 0; best = 0; while (i < len) { if (q[i].prio > q[best].prio) best = i; i++; } }",
        "assign top();",
        "best=1",
    ),
    (
        "a record by value is a copy, by reference an alias",
        "typedef struct { int[0,9] id; int[0,9] prio; } rec_t;
         rec_t q[2] = {{1, 5}, {2, 7}}; int[0,9] m;
         int drain(rec_t r) { while (r.id > 0) { r.id--; r.prio++; } return r.prio; }
         void raise(rec_t &r) { while (r.prio < 9) r.prio++; }",
        "assign m = drain(q[0]), raise(q[1]);",
        "m=6 q[0].id=1 q[0].prio=5 q[1].prio=9",
    ),
    (
        "a record's field out of its range",
        "typedef struct { int[0,9] id; int[0,3] prio; } rec_t;
         rec_t r = {1, 2}; bool go = true;
         void f() { while (go) r.prio++; }",
        "assign f();",
        "E0601 ~r.prio := 4 is out of range [0,3]",
    ),
    (
        "records compared in a loop on the state",
        "typedef struct { int[0,9] id; int[0,9] prio; } rec_t;
         rec_t q[3] = {{1, 5}, {2, 7}, {1, 5}}; int[0,3] len = 3; int[0,3] same;
         void count() { int i = 0; while (i < len) { if (q[i] == q[0]) same++; i++; } }",
        "assign count();",
        "same=2",
    ),
    (
        "a record returned by a function run on the state",
        "typedef struct { int[0,9] id; int[0,9] prio; } rec_t;
         rec_t q[3] = {{1, 5}, {2, 7}, {3, 1}}; int[0,3] len = 3; rec_t top;
         rec_t best() { int i = 0; rec_t r = q[0]; while (i < len) { if (q[i].prio > r.prio) r = q[i]; i++; } return r; }",
        "assign top = best();",
        "top.id=2 top.prio=7",
    ),
    (
        "a record returned with a field out of its range",
        "typedef struct { int[0,9] id; int[0,3] prio; } rec_t;
         typedef struct { int[0,9] id; int[0,9] prio; } wide_t;
         wide_t w = {1, 8}; int[0,3] len = 1; rec_t r;
         rec_t narrow() { int i = 0; rec_t t; while (i < len) { t.id = w.id; t.prio = w.prio; i++; } return t; }",
        "assign r = narrow();",
        "E0601 ~:= 8 is out of range [0,3]",
    ),
    (
        "a clock field reset by a function run on the state",
        "typedef struct { clock y; int[0,3] n; } timer_t;
         timer_t t = {0, 2};
         void f() { int i = 0; while (i < t.n) i++; t.y = i; }",
        "assign f();",
        "t.y:=2 t.n=2",
    ),
    (
        "recursion too deep",
        "int[0,1000] n = 1000; int r;
         int d(int k) { if (k == 0) return 0; return 1 + d(k - 1); }",
        "assign r = d(n);",
        "E0616 ~calls nest more than 100 deep",
    ),
    (
        "bitwise operators in a loop: the parity of k",
        "int[0,15] k = 13; int n;
         void parity() { while (k > 0) { n ^= k & 1; k >>= 1; } }",
        "assign parity();",
        "n=1 k=0",
    ),
    (
        "a loop that does not end",
        "int n = 0;
         void f() { while (n >= 0) n = 0; }",
        "assign f();",
        "E0616 ~more than 1000000 steps",
    ),
];

#[test]
fn functions_run_on_the_state_give_hand_computed_successors() {
    use tgac::solver::semantics::System;
    let mut failures = Vec::new();
    for &(what, decls, labels, want) in SUCCESSORS {
        let model = format!(
            "{decls}\nprocess P() {{ clock x; state a, b; init a; trans a -> b {{ {labels} }}; }}\nsystem P;"
        );
        let mut sm = SourceMap::new();
        let f = sm.add("m.xta", model.clone());
        let m = uppaal::read_xta(f, "m", &model, None).unwrap_or_else(|d| panic!("{what}: {d:#?}"));
        let edge = &m.net.automata[0].edges[0];
        assert!(
            edge.run.is_some() || edge.guard.test.is_some(),
            "{what}: the edge should run a function on the state"
        );
        let sys = System::new(&m.net, &[]).unwrap();
        let got = match sys.moves(&sys.initial()) {
            Err(d) => format!("{} ~{}", d.code, d.message),
            Ok(ms) if ms.is_empty() => "disabled".to_string(),
            Ok(ms) => {
                let mv = &ms[0];
                let value = |w: &str| {
                    if let Some((c, _)) = w.split_once(":=") {
                        let i = m.net.clocks.iter().position(|k| k.name == c).map(|i| i + 1);
                        let r = mv.resets.iter().find(|&&(j, _)| Some(j) == i);
                        return r.map_or(format!("{c} not reset"), |r| format!("{c}:={}", r.1));
                    }
                    let n = w.split('=').next().unwrap();
                    let v = m.net.vars.iter().position(|v| v.name == n);
                    v.map_or(format!("{n}=?"), |v| format!("{n}={}", mv.target.vars[v]))
                };
                want.split_whitespace().map(value).collect::<Vec<_>>().join(" ")
            }
        };
        let ok = match want.split_once(" ~") {
            Some((code, text)) => got.starts_with(code) && got.contains(text),
            None => got == want,
        };
        if !ok {
            failures.push(format!("{what}: got `{got}`, expected `{want}`"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
