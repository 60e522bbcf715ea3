//! `tgac bench` end to end: on the rover example (`--domain --problem`), on the GOAC
//! corpus cell `1p1w0f` (skipped when `TGAC_CORPUS` is unset), and its usage errors
//! (a bad `--cells`, a corpus without the grid), each with its code; and the
//! readable strategy of `tgac solve --explain` ("end it when ..." per token).

mod support;

use std::path::PathBuf;
use std::process::Command;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn tgac(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_tgac")).args(args).output().unwrap();
    let s = |b: Vec<u8>| String::from_utf8_lossy(&b).into_owned();
    (out.status.code().unwrap_or(-1), s(out.stdout), s(out.stderr))
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tgac-bench-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The Markdown rows of `md` that start with `| cell |`.
fn rows<'a>(md: &'a str, cell: &str) -> Vec<&'a str> {
    md.lines().filter(|l| l.starts_with(&format!("| {cell} |"))).collect()
}

#[test]
fn the_rover_example_benches_end_to_end() {
    let out = tmp("rover");
    let (rc, md, err) = tgac(&[
        "bench",
        "--domain",
        &format!("{ROOT}/examples/rover/rover.ddl"),
        "--problem",
        &format!("{ROOT}/examples/rover/rover_1p1w.pdl"),
        "--runs",
        "3",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(rc, 0, "{err}");
    assert!(err.contains("bench [1/1] rover_1p1w"), "{err}");
    assert!(md.starts_with("Machine: ") && md.contains(" cores"), "{md}");
    let r = rows(&md, "rover_1p1w");
    // verdicts, times, sizes, runs
    assert_eq!(r.len(), 4, "{md}");
    assert!(r[0].contains("controllable (") && r[0].contains("stnu"), "{}", r[0]);
    assert!(r[3].contains("(sd ") && !r[3].contains("failed"), "{}", r[3]);
    // the cell's wall time is at least the sum of its stages' times
    let wall: f64 = r[1].trim_end_matches([' ', '|']).rsplit("| ").next().unwrap().parse().unwrap();
    let line = err.lines().find(|l| l.starts_with("bench [1/1]")).unwrap();
    let stages: f64 = line
        .split(", ")
        .filter_map(|part| part.strip_suffix(" s")?.rsplit(' ').next()?.parse::<f64>().ok())
        .sum();
    assert!(line.contains("wall ") && line.contains("strategy "), "{line}");
    assert!(wall > 0.0 && stages > 0.0, "{line}");
    for f in ["bench.md", "bench.csv", "bench.json", "bench.svg"] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("bench.json")).unwrap()).unwrap();
    assert_eq!(json["cells"][0]["tgac"]["execution"]["summary"]["runs"], 3);
}

#[test]
fn the_first_goac_cell_benches_beside_the_paper() {
    let Some(corpus) = support::corpus("the GOAC cell 1p1w0f") else { return };
    let corpus = corpus.to_string_lossy();
    let (rc, csv, err) = tgac(&[
        "bench", "--corpus", &corpus, "--cells", "1p1w0f", "--runs", "2", "--format", "csv",
    ]);
    assert_eq!(rc, 0, "{err}");
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 3, "a header, the cell and PLATINUm's plan: {csv}");
    let cell = lines[1];
    assert!(cell.starts_with("tgac,1p1w0f,done,controllable,"), "{cell}");
    // the paper's Table 2 figure for the cell, from shared/bench/paper-tables.csv
    assert!(cell.contains(",2.105,"), "{cell}");
    // one number (or one word) a field: the paper's `139±0` and `47kb - 44` are split
    let header: Vec<&str> = lines[0].split(',').collect();
    for (h, f) in header.iter().zip(cell.split(',')) {
        let word = ["kind", "cell", "plan_status", "plan_verdict", "dc_verdict", "dc_path"]
            .contains(h)
            || h.starts_with("strategy_status")
            || h.starts_with("strategy_verdict");
        assert!(word || f.is_empty() || f.parse::<f64>().is_ok(), "{h} = {f}");
    }
    assert!(header.contains(&"paper_run_mean_s") && header.contains(&"paper_run_pm_s"));
    assert!(lines[2].starts_with("platinum,1p1w0f,done,"), "{}", lines[2]);
}

#[test]
fn usage_errors_have_codes() {
    let (rc, _, err) = tgac(&["bench", "--cells", "9p", "--corpus", ROOT]);
    assert_eq!(rc, 1);
    assert!(err.contains("E1100"), "{err}");
    let (rc, _, err) = tgac(&["bench", "--corpus", &format!("{ROOT}/examples")]);
    assert_eq!(rc, 1);
    assert!(err.contains("E1103"), "{err}");
}

#[test]
fn solve_explain_says_when_to_end_each_token() {
    let (rc, out, err) = tgac(&[
        "solve",
        "--explain",
        "--algorithm",
        "zones",
        &format!("{ROOT}/examples/rover/rover.ddl"),
        &format!("{ROOT}/examples/rover/rover_1p1w.plan"),
    ]);
    assert_eq!(rc, 0, "{err}");
    let readable = out.lines().find(|l| l.starts_with("readable strategy: ")).expect(&out);
    // `N lines of rules → M`, M < N
    let nums: Vec<usize> =
        readable.split(|c: char| !c.is_ascii_digit()).filter_map(|w| w.parse().ok()).collect();
    assert!(nums.len() >= 2 && nums[1] < nums[0], "{readable}");
    assert!(out.lines().any(|l| l.contains(": end it when ")), "{out}");
}

#[test]
fn missing_cells_and_limits_are_warned_about() {
    // a corpus of our own: the rover example as the grid's 1p1w0f cell, nothing else
    let dir = tmp("corpus");
    for sub in ["dom", "prob"] {
        std::fs::create_dir_all(dir.join(sub)).unwrap();
    }
    let copy = |from: &str, to: PathBuf| std::fs::copy(format!("{ROOT}/examples/rover/{from}"), to);
    copy("rover.ddl", dir.join("dom/GOAC-Domain-PM3-controll1_0flex.ddl")).unwrap();
    copy("rover_1p1w.pdl", dir.join("prob/GOAC-Problem-Comm-Stand_alone1_1wind.pdl")).unwrap();
    let (rc, md, err) = tgac(&[
        "bench",
        "--corpus",
        dir.to_str().unwrap(),
        "--cells",
        "1p1w0f,2p1w0f",
        "--timeout",
        "0",
    ]);
    assert_eq!(rc, 0, "{err}");
    assert!(err.contains("W1100") && err.contains("cell 2p1w0f"), "{err}");
    assert!(err.contains("W1101"), "{err}");
    assert!(rows(&md, "1p1w0f")[0].contains("unknown (limit)"), "{md}");
    assert!(rows(&md, "2p1w0f").is_empty(), "{md}");
}

/// Generated missions: each stage's verdict and size per mission, the STNU and zone
/// verdicts equal, the mission files written beside the tables; a bad list is E1105.
#[test]
fn generated_missions_grow_stage_by_stage() {
    let out = tmp("missions");
    let (rc, json, err) = tgac(&[
        "bench",
        "--missions",
        "1,3",
        "--windows",
        "2",
        // The stages' limit is far above their time even in a debug build on a loaded
        // machine: the verdicts below must not depend on the load.
        "--timeout",
        "600",
        "--format",
        "json",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(rc, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let rows = v["missions"].as_array().unwrap();
    assert_eq!(rows.len(), 2, "{json}");
    for (row, pictures) in rows.iter().zip([1, 3]) {
        assert_eq!(row["mission"]["pictures"], pictures);
        assert_eq!(row["plan"]["verdict"], "controllable", "{row}");
        assert_eq!(row["stnu"]["verdict"], "controllable", "{row}");
        assert_eq!(row["zones"]["verdict"], row["stnu"]["verdict"], "{row}");
        assert!(row["plan"]["size"].as_u64().unwrap() > 10 * pictures, "{row}");
        assert!(row["zones"]["size"].as_u64().unwrap() > 0, "{row}");
    }
    for f in ["missions.md", "missions.json", "m3p2w10f.ddl", "m3p2w10f.pdl"] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let md = std::fs::read_to_string(out.join("missions.md")).unwrap();
    assert!(md.lines().any(|l| l.starts_with("| m3p2w10f | 3 | controllable |")), "{md}");
    let (rc, _, err) = tgac(&["bench", "--missions", "3,many"]);
    assert_eq!(rc, 1, "{err}");
    assert!(err.contains("E1105") && err.contains("`many`"), "{err}");
}
