//! The lossless formatter: on every `.ddl`, `.pdl` and plan file of `examples/`,
//! `tests/ui/` and `$TGAC_CORPUS`, formatting keeps every comment in order, is
//! idempotent and changes nothing `tgac check` reports; every example is already
//! formatted; and the CLI's `--check`, `--write` and `--diff` behave as documented.
//! The same properties hold for PLATINUm plan text, which has a formatter of its own
//! (over the plan reader's lossless tree): every such plan of `examples/`, `tests/`
//! and the corpus keeps its comments, formats idempotently and reads back to the
//! same plan with the same diagnostics.

mod support;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use tgac::source::{FileId, SourceMap};
use tgac::syntax::{self, fmt, trivia::Trivia};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(rd) = std::fs::read_dir(dir) else { return };
    for e in rd.flatten() {
        let p = e.path();
        if p.is_dir() {
            walk(&p, out);
        } else if p
            .extension()
            .is_some_and(|e| ["ddl", "pdl", "plan", "tplan"].iter().any(|x| e == *x))
        {
            out.push(p);
        }
    }
}

/// The files of the tgac language, grouped by directory (a problem or plan is
/// checked with the domains beside it), with how many PLATINUm plans were left out.
fn groups() -> (BTreeMap<PathBuf, Vec<(PathBuf, String)>>, usize) {
    let mut files = Vec::new();
    walk(&Path::new(ROOT).join("examples"), &mut files);
    walk(&Path::new(ROOT).join("tests/ui"), &mut files);
    if let Some(c) = support::corpus("the corpus part") {
        walk(&c, &mut files);
    }
    files.sort();
    let mut groups: BTreeMap<PathBuf, Vec<(PathBuf, String)>> = BTreeMap::new();
    let mut platinum = 0;
    for p in files {
        let text = tgac::source::decode(&std::fs::read(&p).unwrap()).text;
        if tgac::plan::is_platinum(&text) {
            platinum += 1;
            continue;
        }
        groups.entry(p.parent().unwrap().to_path_buf()).or_default().push((p, text));
    }
    (groups, platinum)
}

/// What `tgac check` reports on these files together: (file, severity, code, message).
fn check(files: &[(PathBuf, String)]) -> Vec<String> {
    let mut sources = SourceMap::new();
    for (p, text) in files {
        sources.add(p.file_name().unwrap().to_string_lossy().into_owned(), text.clone());
    }
    let checked = tgac::sema::check_sources(&sources);
    let mut out: Vec<String> = checked
        .diagnostics
        .iter()
        .map(|d| {
            let file = d.primary_span().map(|s| s.file.0);
            format!("{file:?} {:?} {} {}", d.severity, d.code, d.message)
        })
        .collect();
    out.sort();
    out
}

/// The formatted text, or `None` when the file has syntax errors (fmt refuses those).
fn format(text: &str) -> Option<String> {
    let (tree, diags) = syntax::parse(FileId(0), text);
    if tgac::diagnostic::has_errors(&diags) {
        return None;
    }
    Some(fmt::format_file(&tree, text))
}

#[test]
fn formatting_keeps_comments_is_idempotent_and_changes_no_check_result() {
    let (groups, platinum) = groups();
    let (mut formatted_files, mut comments) = (0, 0);
    for (dir, files) in &groups {
        let mut after = Vec::new();
        for (path, text) in files {
            let Some(once) = format(text) else {
                after.push((path.clone(), text.clone()));
                continue;
            };
            let (before_c, after_c) = (Trivia::of(text), Trivia::of(&once));
            assert_eq!(
                before_c.comment_texts(),
                after_c.comment_texts(),
                "{}: the comments changed:\n{once}",
                path.display()
            );
            comments += before_c.comments.len();
            let twice = format(&once).expect("the formatted text parses");
            assert_eq!(twice, once, "{}: formatting is not idempotent", path.display());
            let (a, _) = syntax::parse(FileId(0), text);
            let (b, _) = syntax::parse(FileId(0), &once);
            assert!(fmt::same_modulo_spans(&a, &b), "{}: the tree changed", path.display());
            after.push((path.clone(), once));
            formatted_files += 1;
        }
        assert_eq!(check(files), check(&after), "{}: check results changed", dir.display());
    }
    println!(
        "{formatted_files} files formatted, {comments} comments kept, {platinum} PLATINUm plans left out"
    );
    assert!(formatted_files > 10 && comments > 10);
}

#[test]
fn every_example_is_formatted() {
    let mut files = Vec::new();
    walk(&Path::new(ROOT).join("examples"), &mut files);
    for p in files {
        let text = std::fs::read_to_string(&p).unwrap();
        assert_eq!(
            format(&text).as_deref(),
            Some(text.as_str()),
            "{}: run tgac fmt --write",
            p.display()
        );
    }
}

#[test]
fn comments_and_blank_lines_stay_where_they_were() {
    let cases = [
        // (source, formatted)
        (
            "// head\nDOMAIN d { // after the brace\n\n\n  TEMPORAL_MODULE t = [0,10],10; // trailing\n  /* own line */\n  PAR_TYPE NumericParameterType p = [0,1];\n\n}\n// tail\n",
            "// head\nDOMAIN d { // after the brace\n    TEMPORAL_MODULE t = [0, 10], 10; // trailing\n    /* own line */\n    PAR_TYPE NumericParameterType p = [0, 1];\n}\n// tail\n",
        ),
        (
            "PROBLEM p (DOMAIN d) {\n  f <fact> c.t.A() AT [0,0] /* inside */ [1,1] [1,1];\n\n\n  g <goal> c.t.B();\n}\n",
            "PROBLEM p (DOMAIN d) {\n    f <fact> c.t.A() AT [0,0] /* inside */ [1,1] [1,1];\n\n    g <goal> c.t.B();\n}\n",
        ),
    ];
    for (src, want) in cases {
        let got = format(src).unwrap();
        assert_eq!(got, want);
        assert_eq!(format(&got).unwrap(), got);
    }
}

fn tgac(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_tgac")).args(args).output().unwrap()
}

#[test]
fn the_cli_checks_writes_diffs_and_refuses_platinum_plans() {
    let dir = std::env::temp_dir().join(format!("tgac-fmt-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let messy = dir.join("messy.ddl");
    let text = "DOMAIN d {\n  // kept\n  TEMPORAL_MODULE t = [0,10],10;\n}\n";
    std::fs::write(&messy, text).unwrap();
    let tidy = dir.join("tidy.ddl");
    std::fs::write(&tidy, format(text).unwrap()).unwrap();
    let platinum = dir.join("p.plan");
    std::fs::write(&platinum, "horizon = 10\nplan { timelines { } }\n").unwrap();
    let (m, t, p) = (messy.to_str().unwrap(), tidy.to_str().unwrap(), platinum.to_str().unwrap());

    let check = tgac(&["fmt", "--check", m, t]);
    let err = String::from_utf8_lossy(&check.stderr);
    assert_eq!(check.status.code(), Some(1));
    assert!(
        err.contains("E0120") && err.contains("messy.ddl") && !err.contains("tidy.ddl"),
        "{err}"
    );

    let diff = tgac(&["fmt", "--diff", m]);
    let out = String::from_utf8_lossy(&diff.stdout);
    assert!(out.contains("-  TEMPORAL_MODULE t = [0,10],10;"), "{out}");
    assert!(out.contains("+    TEMPORAL_MODULE t = [0, 10], 10;"), "{out}");

    assert!(tgac(&["fmt", "--write", m]).status.success());
    assert_eq!(std::fs::read_to_string(&messy).unwrap(), std::fs::read_to_string(&tidy).unwrap());
    assert!(tgac(&["fmt", "--check", m, t]).status.success());

    // PLATINUm plan text is formatted too, in place
    assert_eq!(tgac(&["fmt", "--check", p]).status.code(), Some(1));
    assert!(tgac(&["fmt", "--write", p]).status.success());
    let written = std::fs::read_to_string(&platinum).unwrap();
    assert_eq!(written, "horizon = 10\n\nplan {\n\ttimelines {\n\t}\n}\n");
    assert!(tgac(&["fmt", "--check", p]).status.success());
    std::fs::remove_dir_all(&dir).unwrap();
}

/// What tgac writes as PLATINUm text (`convert --to platinum`, `plan --to platinum`) is
/// already in the formatter's layout, for every plan of `examples/` and a planned one.
#[test]
fn the_platinum_writer_writes_canonical_text() {
    let dir = std::env::temp_dir().join(format!("tgac-fmt-writer-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut written = Vec::new();
    for plan in ["rover/rover_2p2w.plan", "stnu/dc.plan", "stnu/unallocated.plan"] {
        let out = dir.join(plan.replace('/', "_"));
        let src = Path::new(ROOT).join("examples").join(plan);
        let run = tgac(&[
            "convert",
            src.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--to",
            "platinum",
        ]);
        assert!(run.status.success(), "{plan}: {}", String::from_utf8_lossy(&run.stderr));
        written.push(out);
    }
    let planned = dir.join("planned.plan");
    let ex = Path::new(ROOT).join("examples/rover");
    let (d, p) = (ex.join("rover.ddl"), ex.join("rover_1p1w.pdl"));
    let run = tgac(&[
        "plan",
        d.to_str().unwrap(),
        p.to_str().unwrap(),
        "--to",
        "platinum",
        "-o",
        planned.to_str().unwrap(),
    ]);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    written.push(planned);
    for f in &written {
        let check = tgac(&["fmt", "--check", f.to_str().unwrap()]);
        assert!(
            check.status.success(),
            "{}: {}",
            f.display(),
            String::from_utf8_lossy(&check.stderr)
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Every PLATINUm plan of `examples/`, `tests/` and `$TGAC_CORPUS`.
fn platinum_plans() -> Vec<(PathBuf, String)> {
    let mut files = Vec::new();
    walk(&Path::new(ROOT).join("examples"), &mut files);
    walk(&Path::new(ROOT).join("tests"), &mut files);
    if let Some(c) = support::corpus("the corpus part") {
        walk(&c, &mut files);
    }
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let text = tgac::source::decode(&std::fs::read(&p).unwrap()).text;
            (p, text)
        })
        .filter(|(_, text)| tgac::plan::is_platinum(text))
        .collect()
}

/// The comments of PLATINUm plan text, in order.
fn platinum_comments(text: &str) -> Vec<&str> {
    tgac::plan::platinum_lexer::lex_all(text)
        .into_iter()
        .filter(|l| l.is_comment())
        .map(|l| text[l.start..l.end].trim_end())
        .collect()
}

/// What `tgac check PLAN` finds in a PLATINUm plan (read, then checked alone): the
/// plan without its spans, and the diagnostics without theirs.
fn platinum_check(text: &str) -> (Option<serde_json::Value>, Vec<String>) {
    let lib = tgac::sema::standard_library().0;
    let (plan, mut diags) = tgac::plan::read_platinum(FileId(0), text, &lib);
    if let Some(p) = &plan {
        diags.extend(tgac::plan::check_alone(p));
    }
    let said = diags.iter().map(|d| format!("{:?} {} {}", d.severity, d.code, d.message)).collect();
    (plan.map(|p| without_spans(serde_json::to_value(p).unwrap())), said)
}

fn without_spans(mut v: serde_json::Value) -> serde_json::Value {
    use serde_json::Value;
    fn go(v: &mut Value) {
        match v {
            Value::Object(m) => {
                m.remove("span");
                m.values_mut().for_each(go);
            }
            Value::Array(a) => a.iter_mut().for_each(go),
            _ => {}
        }
    }
    go(&mut v);
    v
}

#[test]
fn platinum_plans_keep_comments_format_idempotently_and_check_the_same() {
    let (mut formatted, mut comments, mut refused) = (0, 0, 0);
    for (path, text) in platinum_plans() {
        let Ok(once) = tgac::plan::format_platinum(FileId(0), &text) else {
            refused += 1; // syntax errors: fmt reports them and leaves the file alone
            continue;
        };
        let name = path.display();
        assert_eq!(platinum_comments(&text), platinum_comments(&once), "{name}: comments:\n{once}");
        comments += platinum_comments(&text).len();
        let twice = tgac::plan::format_platinum(FileId(0), &once).expect("formatted text parses");
        assert_eq!(twice, once, "{name}: formatting is not idempotent");
        assert!(tgac::plan::platinum_fmt::same_lexemes(&text, &once), "{name}: lexemes changed");
        assert_eq!(platinum_check(&text), platinum_check(&once), "{name}: check results changed");
        formatted += 1;
    }
    println!("{formatted} PLATINUm plans formatted, {comments} comments kept, {refused} refused");
    assert!(formatted >= 10, "{formatted} plans");
}

#[test]
fn platinum_comments_keep_their_places() {
    // (source, formatted)
    let cases = [
        (
            "# head\nhorizon=5 # h\nplan{timelines{pm{token 1 uncontrollable {a [1,+INF] [1,2]}\n\n\n# own\ntoken 2 # t\n{ b(3.0,x) [5,5] [0,infty] } }}\nrelations { pm 1 MEETS pm 2 /* r */ } }\n# tail\n",
            "# head\nhorizon = 5 # h\n\nplan {\n\ttimelines {\n\t\tpm {\n\t\t\ttoken 1 uncontrollable { a [1, +INF] [1, 2] }\n\n\t\t\t# own\n\t\t\ttoken 2 # t\n\t\t\t\t{ b(3.0, x) [5, 5] [0, infty] }\n\t\t}\n\t}\n\trelations {\n\t\tpm 1 MEETS pm 2 /* r */\n\t}\n}\n# tail\n",
        ),
        (
            "horizon = 9\nplan {\n  timelines {\n    pm {\n      token 1 { a [1, 9] /* mid */ [1, 9] }\n      # before the brace\n    }\n  }\n}\n",
            "horizon = 9\n\nplan {\n\ttimelines {\n\t\tpm {\n\t\t\ttoken 1 { a [1, 9] /* mid */ [1, 9] }\n\t\t\t# before the brace\n\t\t}\n\t}\n}\n",
        ),
    ];
    for (src, want) in cases {
        let got = tgac::plan::format_platinum(FileId(0), src).unwrap();
        assert_eq!(got, want);
        assert_eq!(tgac::plan::format_platinum(FileId(0), &got).unwrap(), got);
    }
}
