//! The planner's lower bounds (`planner::bounds`, E0910): the five GOAC cells without a
//! controllable plan are refuted before the search with their goal, bound and window, and
//! the bound refutes no problem of the corpus that plans (every GOAC cell is in
//! `tests/planner.rs`'s grid test; here every problem of the other PLATINUm families, with
//! its domain). Both read `$TGAC_CORPUS` and say they were skipped when it is unset.

mod support;

use std::path::{Path, PathBuf};
use tgac::diagnostic::{Diagnostic, Severity};

fn corpus() -> Option<PathBuf> {
    support::corpus("the corpus problems")
}

fn read(p: &Path) -> (String, String) {
    let bytes = std::fs::read(p).unwrap();
    (p.display().to_string(), String::from_utf8_lossy(&bytes).into_owned())
}

/// The first error of planning `domain` and `problem` with one partial plan at most
/// (the refutation comes before the search; the search stops at once with E0612).
fn first_error(domain: &Path, problem: &Path, uncontrollable: &[String]) -> Option<Diagnostic> {
    let (d, p) = (read(domain), read(problem));
    let prepared = tgac::bench::run::prepare((&d.0, &d.1), (&p.0, &p.1)).ok()?;
    let mut opts = tgac::planner::Options {
        uncontrollable: uncontrollable.to_vec(),
        max_nodes: Some(1),
        name: "plan".into(),
        ..Default::default()
    };
    let outcome = tgac::planner::plan(&prepared.model, &mut opts);
    outcome.diagnostics.into_iter().find(|d| d.severity == Severity::Error)
}

#[test]
fn the_goac_cells_without_a_plan_are_refuted_with_their_bound_and_window() {
    let Some(corpus) = corpus() else { return };
    let goac = corpus.join("platinum/goac");
    // cell, the goal named, the least end of the last goal, the latest end allowed
    let table = [
        ("4p1w20f", "tp4", 400, 390),
        ("4p2w20f", "tp4", 400, 390),
        ("4p3w20f", "tp4", 400, 390),
        ("4p4w20f", "tp4", 400, 390),
        ("6p4w20f", "tp5", 600, 540),
    ];
    let limits = tgac::bench::Limits::default();
    for (spec, goal, bound, window) in table {
        let cell = tgac::bench::parse_cells(spec).unwrap()[0];
        let d = goac.join("dom").join(cell.domain_file());
        let p = goac.join("prob").join(cell.problem_file());
        let e = first_error(&d, &p, &limits.uncontrollable).expect(spec);
        let notes = e.notes.join("\n");
        assert_eq!(e.code, "E0910", "{spec}: {e:?}");
        assert!(e.message.contains(&format!("goal `{goal}`")), "{spec}: {}", e.message);
        assert!(!e.labels.is_empty(), "{spec}: the goal is pointed at");
        assert!(
            notes.contains(&format!("the last one ends at {bound} at the earliest")),
            "{spec}: {notes}"
        );
        assert!(notes.contains(&format!("none of them can end after {window}")), "{spec}: {notes}");
        assert!(notes.contains(&format!("Visible ends by {window}")), "{spec}: {notes}");
    }
}

/// Every problem of the families with the domain written for it, as `tgac bench
/// --families` pairs them (`bench::family_pairs`: its folder, the DOMAIN name it gives,
/// then the file names).
fn family_pairs(root: &Path) -> Vec<(PathBuf, PathBuf)> {
    use tgac::bench::family_pairs::{Entry, pair, unit_of};
    let mut entries = Vec::new();
    let mut dirs = vec![root.to_path_buf()];
    while let Some(dir) = dirs.pop() {
        let mut files: Vec<PathBuf> =
            std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).collect();
        files.sort();
        dirs.extend(files.iter().filter(|f| f.is_dir()).cloned());
        for f in files.iter().filter(|f| f.extension().is_some_and(|x| x == "ddl" || x == "pdl")) {
            let path = f.strip_prefix(root).unwrap().to_string_lossy().replace('\\', "/");
            entries.push(Entry { path, unit: unit_of(&read(f).1) });
        }
    }
    let pairs = pair(&entries).into_iter();
    pairs.filter_map(|p| Some((root.join(p.domain?), root.join(p.problem)))).collect()
}

#[test]
fn the_bound_refutes_no_family_problem_with_its_own_domain() {
    let Some(corpus) = corpus() else { return };
    let root = corpus.join("platinum/families");
    let pairs = family_pairs(&root);
    assert!(pairs.len() >= 300, "{} pairs", pairs.len());
    let refuted: Vec<String> = pairs
        .iter()
        .filter(|(d, p)| first_error(d, p, &[]).is_some_and(|e| e.code == "E0910"))
        .map(|(d, p)| format!("{} / {}", d.display(), p.display()))
        .collect();
    assert!(refuted.is_empty(), "{refuted:#?}");
}

/// A problem of more tasks than its domain's horizon holds: europa-rover's 4 samples in
/// the 2-task domain's 50 s (14 s to the first sample, 16 s more for each next one: 62).
/// Without the bound the search was exhausted with E0903 after 135,280 partial plans.
#[test]
fn four_europa_samples_do_not_fit_the_two_task_horizon() {
    let Some(corpus) = corpus() else { return };
    let dir = corpus.join("platinum/families/ijcai16/dom/europa-rover");
    let e =
        first_error(&dir.join("europa-rover-2task.ddl"), &dir.join("europa-rover-4task.pdl"), &[])
            .unwrap();
    assert_eq!(e.code, "E0910", "{e:?}");
    let notes = e.notes.join("\n");
    assert!(notes.contains("the last one ends at 62 at the earliest"), "{notes}");
    assert!(notes.contains("none of them can end after 50"), "{notes}");
}

/// A timeline's load (E0911): the hand-written tool change (tests/planner/tool_change.*)
/// on 80 s is refuted with the arm's tokens in their order, the `Mounting` forced between
/// `Mounted(T1)` and `Mounted(T2)` bringing the changer `At(C)` and the human's swap; on
/// 120 s it plans.
#[test]
fn a_tool_change_overloads_the_arm_on_a_short_horizon() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/planner");
    let problem = dir.join("tool_change.pdl");
    // domain, the first error's code (None: it plans), what its notes say
    let table = [
        (
            "tool_change.ddl",
            Some("E0911"),
            "the last one ends at 82 at the earliest, past the horizon 80",
        ),
        ("tool_change_fit.ddl", None, ""),
    ];
    for (domain, code, note) in table {
        let e = first_error(&dir.join(domain), &problem, &[]);
        match code {
            Some(code) => {
                let e = e.expect(domain);
                assert_eq!(e.code, code, "{domain}: {e:?}");
                assert!(e.message.contains("Arm.arm"), "{domain}: {}", e.message);
                let notes = e.notes.join("\n");
                assert!(notes.contains(note), "{domain}: {notes}");
                assert!(notes.contains("At(C)"), "{domain}: {notes}");
            }
            None => assert!(e.as_ref().is_none_or(|e| e.code == "E0612"), "{domain}: {e:?}"),
        }
    }
}

/// fbt itia v4 (no controllable plan: the arm's motions, the tool change and the
/// human's tasks need 380 s and more of its 300) ends with E0911 before the search.
#[test]
fn itia_v4_overloads_the_arm() {
    let Some(corpus) = corpus() else { return };
    let dir = corpus.join("platinum/families/fbt/domains/itia");
    let e = first_error(&dir.join("itia_v4.ddl"), &dir.join("itia_v4.pdl"), &[]).unwrap();
    assert_eq!(e.code, "E0911", "{e:?}");
    assert!(e.message.contains("RobotArm.motion"), "{}", e.message);
    assert!(e.notes.join("\n").contains("At(P4, red)"), "{:?}", e.notes);
}
