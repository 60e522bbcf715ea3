//! The corpus test: every real input file under `$TGAC_CORPUS` goes through the
//! tool. A case is a set of files and a check; [`cases`] builds the table from the
//! corpus directories. Other stages add their checks as new [`Check`] variants
//! and new rows in [`cases`].
//!
//! A harness of its own (libtest-mimic): every case is a test of its own, and
//! when `TGAC_CORPUS` is unset the parts of the corpus are listed as ignored tests
//! whose names say they were skipped and why.

use libtest_mimic::Trial;
use std::path::{Path, PathBuf};
use tgac::diagnostic::{has_errors, render_terminal};
use tgac::source::SourceMap;
use tgac::syntax::ast;

#[derive(Clone, Copy, Debug)]
enum Check {
    /// `tgac check` reports no error.
    NoErrors,
    /// No error, and every domain lowers to an `ir::Domain`.
    Lowers,
    /// `tgac check` (a plan alone) or `tgac build` (a domain and a plan): success, or
    /// exit 1 with the given diagnostic code.
    Cli(Expect),
    /// `tgac solve [DOMAIN] PLAN ARGS --max-states N --format json` gives the verdict.
    Solves { args: &'static [&'static str], verdict: &'static str },
}

/// The paper's uncontrollable activities of the GOAC domain.
const PAPER_UNCONTROLLABLE: &str = "GoingTo,MovingTo,Camera.TakingPicture,Communicating";

/// States the solver may use on a corpus plan (a regression bound, not a timing).
const MAX_STATES: &str = "200000";

#[derive(Clone, Copy, Debug)]
enum Expect {
    Builds,
    Fails(&'static str),
}

struct Case {
    name: String,
    files: Vec<PathBuf>,
    check: Check,
}

fn files_in(dir: &Path, ext: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|rd| rd.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    v.retain(|p| p.extension().is_some_and(|e| e == ext));
    v.sort();
    v
}

fn file_name(p: &Path) -> String {
    p.file_name().unwrap().to_string_lossy().into_owned()
}

/// `Stand_aloneN_Wwind` fits the `controllN_*` domains.
fn pictures(name: &str, marker: &str) -> Option<char> {
    name.split(marker).nth(1)?.chars().next().filter(char::is_ascii_digit)
}

fn cases(corpus: &Path) -> Vec<Case> {
    let goac = corpus.join("platinum/goac");
    let domains = files_in(&goac.join("dom"), "ddl");
    let problems = files_in(&goac.join("prob"), "pdl");
    let mut cases = Vec::new();
    for d in &domains {
        cases.push(Case { name: file_name(d), files: vec![d.clone()], check: Check::Lowers });
    }
    for p in &problems {
        let n = pictures(&file_name(p), "Stand_alone");
        for d in domains.iter().filter(|d| n.is_some() && pictures(&file_name(d), "controll") == n)
        {
            let name = format!("{} + {}", file_name(d), file_name(p));
            cases.push(Case { name, files: vec![d.clone(), p.clone()], check: Check::NoErrors });
        }
    }
    cases.extend(plan_cases(corpus));
    cases
}

/// The plans: the hand-written examples have no domain and are checked alone
/// (`Errore` names a token that does not exist); the GOAC plans are built with the
/// 2-picture, 20 s flexibility domain, whose durations they fit. Four of the five are
/// malformed as written: RobotBase token 0 (an `At` outside the timeline's MEETS
/// chain) must overlap the chain, E0331. The grid plans are built with their own
/// domains (see [`grid_cases`]).
fn plan_cases(corpus: &Path) -> Vec<Case> {
    let plans = corpus.join("platinum/plans");
    let mut cases = Vec::new();
    for p in files_in(&plans.join("examples"), "plan") {
        let name = file_name(&p);
        let expect = if name == "Errore.plan" { Expect::Fails("E0306") } else { Expect::Builds };
        if matches!(expect, Expect::Builds) {
            // With the translator's encoding, which needs no domain. (`nonDC` too: its
            // requirements are guards of nature's edges there, and nature, forced by
            // the invariant of `earth`, ends the window first.)
            let args: &[&str] = &["--encoding", "plan2tiga"];
            let check = Check::Solves { args, verdict: "controllable" };
            cases.push(Case { name: format!("{name} solve"), files: vec![p.clone()], check });
            // The paper encoding of the plan alone (the default): nature's tokens last
            // what their durations allow, the rest of what the plan says of them is
            // checked.
            let check = Check::Solves { args: &[], verdict: alone_verdict(&name) };
            cases.push(Case { name: format!("{name} solve alone"), files: vec![p.clone()], check });
        }
        cases.push(Case { name, files: vec![p], check: Check::Cli(expect) });
    }
    let domain = corpus.join("platinum/goac/dom/GOAC-Domain-PM3-controll2_20flex.ddl");
    for p in files_in(&plans.join("goac"), "plan") {
        let name = file_name(&p);
        let expect = if name.starts_with("20160524_180149") {
            Expect::Builds
        } else {
            Expect::Fails("E0331")
        };
        let files = vec![domain.clone(), p];
        if matches!(expect, Expect::Builds) {
            cases.extend(solve_cases(&name, &files));
        }
        cases.push(Case { name, files, check: Check::Cli(expect) });
    }
    cases.extend(grid_cases(corpus));
    cases
}

/// The verdict of every grid cell with the paper's uncontrollable activities, as
/// `tgac solve` gives it (`auto`: the plans are STNUs, so the STNU path decides, in
/// under 1.2 s each in a debug build). They agree with the five cells the issue's
/// author measured by hand (1p/0s, 2p/0s, 3p/0s, 3p/10s controllable; 1p/10s not):
/// with flexibility, a Communicating that nature stretches can end after the window
/// closes unless the plan leaves slack, which the 20 s cells never do.
const GRID_VERDICTS: &[(&str, &str)] = &[
    ("goac_1p_1w_0f.plan", "controllable"),
    ("goac_1p_1w_10f.plan", "not controllable"),
    ("goac_1p_1w_20f.plan", "not controllable"),
    ("goac_2p_1w_0f.plan", "controllable"),
    ("goac_2p_1w_10f.plan", "controllable"),
    ("goac_2p_1w_20f.plan", "not controllable"),
    ("goac_3p_1w_0f.plan", "controllable"),
    ("goac_3p_1w_10f.plan", "controllable"),
    ("goac_3p_1w_20f.plan", "not controllable"),
    ("goac_4p_1w_0f.plan", "controllable"),
    ("goac_4p_1w_10f.plan", "not controllable"),
    ("goac_4p_1w_20f.plan", "not controllable"),
    ("goac_5p_1w_0f.plan", "controllable"),
    ("goac_5p_1w_10f.plan", "controllable"),
    ("goac_5p_1w_20f.plan", "not controllable"),
];

/// The cells the zone solver (`--algorithm zones`, the paper encoding) decides within
/// the state bound: every one since the reductions of docs/solver.md (393-1,889
/// discrete states), with the STNU path's verdicts.
const GRID_ZONE_CELLS: &[&str] = &[
    "goac_1p_1w_0f.plan",
    "goac_1p_1w_10f.plan",
    "goac_1p_1w_20f.plan",
    "goac_2p_1w_0f.plan",
    "goac_2p_1w_10f.plan",
    "goac_2p_1w_20f.plan",
    "goac_3p_1w_0f.plan",
    "goac_3p_1w_10f.plan",
    "goac_3p_1w_20f.plan",
    "goac_4p_1w_0f.plan",
    "goac_4p_1w_10f.plan",
    "goac_4p_1w_20f.plan",
    "goac_5p_1w_0f.plan",
    "goac_5p_1w_10f.plan",
    "goac_5p_1w_20f.plan",
];

/// The 15 grid plans, as PLATINUm wrote them (the observation's only token and, for 2+
/// pictures, the mission's first token start after 0), each built over the domain it
/// was planned with and solved ([`GRID_VERDICTS`], [`GRID_ZONE_CELLS`]).
fn grid_cases(corpus: &Path) -> Vec<Case> {
    let plans = corpus.join("platinum/plans/grid");
    let mut cases = Vec::new();
    for p in files_in(&plans, "plan") {
        let name = file_name(&p);
        let Some((n, f)) = name
            .strip_prefix("goac_")
            .and_then(|r| r.strip_suffix("f.plan"))
            .and_then(|r| r.split_once("p_1w_"))
        else {
            continue;
        };
        let dom = format!("platinum/goac/dom/GOAC-Domain-PM3-controll{n}_{f}flex.ddl");
        let files = vec![corpus.join(dom), p.clone()];
        if let Some((_, verdict)) = GRID_VERDICTS.iter().find(|(c, _)| *c == name) {
            let args: &[&str] = &["--uncontrollable", PAPER_UNCONTROLLABLE];
            let check = Check::Solves { args, verdict };
            cases.push(Case { name: format!("{name} solve"), files: files.clone(), check });
            if GRID_ZONE_CELLS.contains(&name.as_str()) {
                let args: &[&str] =
                    &["--uncontrollable", PAPER_UNCONTROLLABLE, "--algorithm", "zones"];
                let check = Check::Solves { args, verdict };
                let name = format!("{name} solve with zones");
                cases.push(Case { name, files: files.clone(), check });
            }
        }
        cases.push(Case { name, files, check: Check::Cli(Expect::Builds) });
    }
    cases
}

/// The verdict of an example plan alone under the paper encoding, checked by hand:
/// - `nonDC`, `bug`: `pm 2` (comm) must start within the window `gv 2`
///   (`start_before_start`), but `pm 1` (nature's earth, 10 to 20) may end at 10 and
///   the observed `gv 1` (not_visible, 10 to 40) at 40: the window opens after comm
///   has started. Not controllable (under plan2tiga the requirement is a guard of
///   nature's own edge, so nature is made to keep it);
/// - `observation`: `prima 1 meets seconda 2` relates two observed tokens whose
///   ends nature picks apart in [50, 80]; the file's comment says the environment
///   can break it. Not controllable;
/// - `plan-paper`, `plan-paper-con-abbrev`: the controller ends `pm 7` (earth) in
///   [240, 250] when the window `gv 4` has ended (by 250), so the contingent comm
///   (30 to 50) ends by 300 inside `gv 5` (ending in [300, 320]), and `pm 5`'s end
///   at 200 keeps `pm 5 before [0, 50] pm 8`. Controllable;
/// - `sample-plan`, `non-alloc`: the same schedule, the unallocated intervals the
///   controller's. Controllable;
/// - `simple-non-alloc`, `token2process`: the controller's tokens only, each relation
///   met by some choice (`pm 1` at 10, the interval to 70..80). Controllable.
fn alone_verdict(name: &str) -> &'static str {
    match name {
        "nonDC.plan" | "bug.plan" | "observation.plan" => "not controllable",
        _ => "controllable",
    }
}

/// The consistent GOAC plan solved as planned (only the visibility window is
/// nature's), with the paper's uncontrollable activities, and with every value named
/// `TakingPicture` nature's: MissionTimeline's too, whose end the plan requires to
/// coincide with the end of a contingent Communicating (CONTAINS [0,+INF] [0,0]),
/// which no controller can ensure.
fn solve_cases(name: &str, files: &[PathBuf]) -> Vec<Case> {
    let runs: [(&[&str], &str); 3] = [
        (&[], "controllable"),
        (&["--uncontrollable", PAPER_UNCONTROLLABLE], "controllable"),
        (&["--uncontrollable", "GoingTo,MovingTo,TakingPicture,Communicating"], "not controllable"),
    ];
    runs.into_iter()
        .map(|(args, verdict)| Case {
            name: format!("{name} solve {}", args.join(" ")),
            files: files.to_vec(),
            check: Check::Solves { args, verdict },
        })
        .collect()
}

/// `tgac solve` on a plan (and its domain): the verdict of its JSON line, and the
/// evidence (the checked strategy or the counter-play) written.
fn run_solve(case: &Case, args: &[&str], verdict: &str) -> Result<(), String> {
    static RUNS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let run = RUNS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let evidence =
        std::env::temp_dir().join(format!("tgac-corpus-{}-{run}.json", std::process::id()));
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_tgac"))
        .arg("solve")
        .args(&case.files)
        .args(args)
        .args(["--max-states", MAX_STATES, "--format", "json", "--error-format", "json"])
        .arg("--strategy")
        .arg(&evidence)
        .output()
        .map_err(|e| e.to_string())?;
    let written = std::fs::metadata(&evidence).is_ok_and(|m| m.len() > 0);
    let _ = std::fs::remove_file(&evidence);
    if !written {
        return Err(format!("no evidence written: {}", String::from_utf8_lossy(&out.stderr)));
    }
    let stdout = String::from_utf8_lossy(&out.stdout);
    let got: serde_json::Value = serde_json::from_str(stdout.trim())
        .map_err(|e| format!("{e}: {stdout}\n{}", String::from_utf8_lossy(&out.stderr)))?;
    if got["verdict"] == verdict.replace(' ', "-") {
        Ok(())
    } else {
        Err(format!("expected {verdict}, got {got}"))
    }
}

/// Runs the `tgac` binary as a user would: `check` for one file, `build` for two.
fn run_cli(case: &Case, expect: Expect) -> Result<(), String> {
    // One directory per case: the cases run in parallel, and each removes its own.
    static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let out_dir = std::env::temp_dir().join(format!("tgac-corpus-{}-{n}", std::process::id()));
    let mut cmd = std::process::Command::new(env!("CARGO_BIN_EXE_tgac"));
    cmd.args(["--error-format", "json"]);
    match case.files.as_slice() {
        [plan] => cmd.arg("check").arg(plan),
        [domain, plan] => cmd.arg("build").arg(domain).arg(plan).arg("-o").arg(&out_dir),
        _ => return Err("a plan case has one or two files".into()),
    };
    let out = cmd.output().map_err(|e| e.to_string())?;
    let stderr = String::from_utf8_lossy(&out.stderr);
    let _ = std::fs::remove_dir_all(&out_dir);
    match expect {
        Expect::Builds if out.status.success() => Ok(()),
        Expect::Fails(code) if out.status.code() == Some(1) && stderr.contains(code) => Ok(()),
        _ => Err(format!("expected {expect:?}, got {:?}:\n{stderr}", out.status.code())),
    }
}

fn run(case: &Case) -> Result<(), String> {
    match case.check {
        Check::Cli(expect) => return run_cli(case, expect),
        Check::Solves { args, verdict } => return run_solve(case, args, verdict),
        _ => {}
    }
    let mut sources = SourceMap::new();
    let mut diags = Vec::new();
    let mut parsed: Vec<ast::File> = Vec::new();
    for f in &case.files {
        let text = std::fs::read_to_string(f).map_err(|e| format!("{}: {e}", f.display()))?;
        let id = sources.add(f.display().to_string(), text);
        let (file, d) = tgac::syntax::parse(id, &sources.get(id).text);
        diags.extend(d);
        parsed.push(file);
    }
    let names: Vec<String> = case.files.iter().map(|f| f.display().to_string()).collect();
    let named: Vec<(&str, &ast::File)> = names.iter().map(String::as_str).zip(&parsed).collect();
    let checked = tgac::sema::check_units(&named);
    diags.extend(checked.diagnostics);
    if let Check::Lowers = case.check {
        for hir in &checked.domains {
            let (dom, d) = tgac::sema::lower_domain(hir);
            diags.extend(d);
            if dom.is_none_or(|d| d.state_vars.is_empty()) {
                return Err(format!("domain {} did not lower", hir.name));
            }
        }
    }
    if has_errors(&diags) {
        return Err(render_terminal(&diags, &sources, true));
    }
    Ok(())
}

/// The harness (libtest-mimic, `harness = false`): one test a corpus case, named
/// after its files; without `TGAC_CORPUS` one ignored test per part of the corpus,
/// whose name says why, so that `cargo test` lists them as ignored.
fn main() -> std::process::ExitCode {
    let args = libtest_mimic::Arguments::from_args();
    let trials = match std::env::var("TGAC_CORPUS") {
        Ok(dir) => trials(Path::new(&dir)),
        Err(_) => PARTS
            .iter()
            .map(|part| {
                Trial::test(format!("{part} (skipped: TGAC_CORPUS is unset)"), || Ok(()))
                    .with_ignored_flag(true)
            })
            .collect(),
    };
    libtest_mimic::run(&args, trials).exit_code()
}

/// The parts of the corpus the cases come from (what is skipped without it).
const PARTS: [&str; 4] = [
    "platinum/goac/dom (every GOAC domain lowers)",
    "platinum/goac/prob (every problem checks with its domains)",
    "platinum/plans/examples and goac (check, build, solve alone)",
    "platinum/plans/grid (PLATINUm's grid plans solve)",
];

fn trials(dir: &Path) -> Vec<Trial> {
    let cases = cases(dir);
    if cases.is_empty() {
        let name = format!("corpus under {}", dir.display());
        return vec![Trial::test(name, || Err("no corpus files found".into()))];
    }
    cases
        .into_iter()
        .map(|c| {
            let name = format!("{} ({:?})", c.name, c.check);
            Trial::test(name, move || run(&c).map_err(Into::into))
        })
        .collect()
}
