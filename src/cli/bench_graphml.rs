//! `tgac bench --graphml 2500,10000 [--seed S] [-o DIR] [--format md|json]`: random
//! STNUs in the shape of the CSTNU Tool's generator ([`crate::bench::cstnu`]), each
//! read from its GraphML text, checked and reported as `tgac solve NET.stnu` does;
//! the best and the median of 10 rounds per stage. With `-o DIR` the networks
//! (`stnu_2500n_250c_0.stnu`, to give to `tgac solve`) and `graphml.md`,
//! `graphml.json` are written there.

use super::session::Session;
use crate::bench::cstnu;
use crate::diagnostic::Diagnostic;
use crate::source::FileId;
use crate::stnu::{self, Check};
use serde::Serialize;
use std::path::Path;
use std::time::Instant;

const ROUNDS: usize = 10;

/// One stage's seconds over the rounds.
#[derive(Serialize)]
struct Times {
    best: f64,
    median: f64,
}

#[derive(Serialize)]
struct Row {
    name: String,
    nodes: usize,
    contingent: usize,
    edges: usize,
    bytes: usize,
    verdict: &'static str,
    /// The GraphML text to the network (XML events, building, validation).
    read: Times,
    /// Morris 2014.
    check: Times,
    /// The controller's text and JSON (or nature's), as `solve` makes them.
    report: Times,
}

/// What `tgac bench` passes on: the seed, JSON or Markdown on stdout, `-o DIR`.
pub struct Options<'a> {
    pub seed: u64,
    pub json: bool,
    pub output: Option<&'a Path>,
}

pub fn run(spec: &str, args: &Options, session: &mut Session) {
    let sizes = match parse(spec) {
        Ok(s) => s,
        Err(why) => {
            session.report([Diagnostic::error("E1118", format!("--graphml: {why}"))
                .help("give node counts separated by commas, such as `--graphml 2500,10000`")]);
            return;
        }
    };
    let mut rows = Vec::new();
    let mut files = Vec::new();
    for (k, &nodes) in sizes.iter().enumerate() {
        let inst = match cstnu::generate(nodes, nodes / 10, args.seed) {
            Ok(i) => i,
            Err(why) => {
                session.report([Diagnostic::error("E1118", format!("--graphml: {why}"))]);
                return;
            }
        };
        let row = measure(&inst);
        eprintln!(
            "bench [{}/{}] {}: {} edges, read {:.2} ms, check {:.2} ms, report {:.2} ms ({})",
            k + 1,
            sizes.len(),
            row.name,
            row.edges,
            1e3 * row.read.best,
            1e3 * row.check.best,
            1e3 * row.report.best,
            row.verdict
        );
        rows.push(row);
        files.push((format!("{}.stnu", inst.name), inst.text));
    }
    let md = markdown(&rows);
    let json = serde_json::to_string_pretty(&serde_json::json!({ "graphml": rows }))
        .unwrap_or_default()
        + "\n";
    {
        use std::io::Write;
        let text = if args.json { &json } else { &md };
        let _ = std::io::stdout().lock().write_all(text.as_bytes());
    }
    let Some(dir) = args.output else { return };
    files.push(("graphml.md".into(), md));
    files.push(("graphml.json".into(), json));
    if let Err(e) = std::fs::create_dir_all(dir) {
        let d = Diagnostic::error("E0002", format!("cannot create `{}`: {e}", dir.display()));
        session.report([d]);
        return;
    }
    for (name, body) in files {
        if let Err(d) = super::io::write_atomic(&dir.join(name), body.as_bytes(), &[]) {
            session.report([d]);
        }
    }
}

/// `2500,10000`: node counts from 10 to 100,000.
fn parse(spec: &str) -> Result<Vec<usize>, String> {
    spec.split(',')
        .map(|s| match s.trim().parse::<usize>() {
            Ok(n) if (10..=100_000).contains(&n) => Ok(n),
            _ => Err(format!("`{}` is not a node count from 10 to 100000", s.trim())),
        })
        .collect()
}

fn measure(inst: &cstnu::Instance) -> Row {
    let mut read = Vec::new();
    let mut check = Vec::new();
    let mut report = Vec::new();
    let mut verdict = "not read";
    for _ in 0..ROUNDS {
        let t = Instant::now();
        let Ok(net) = stnu::graphml::read(FileId(0), &inst.text) else { break };
        read.push(t.elapsed().as_secs_f64());
        let t = Instant::now();
        let result = stnu::check(&net);
        check.push(t.elapsed().as_secs_f64());
        let t = Instant::now();
        let (text, json) = match &result {
            Check::Controllable(d) => {
                verdict = "controllable";
                (stnu::controller_text(&net, d), stnu::controller_json(&net, d))
            }
            Check::NotControllable(c) => {
                verdict = "not controllable";
                (stnu::nature_text(&net, c), stnu::nature_json(&net, c))
            }
        };
        std::hint::black_box((text, json));
        report.push(t.elapsed().as_secs_f64());
    }
    Row {
        name: inst.name.clone(),
        nodes: inst.nodes,
        contingent: inst.contingent,
        edges: inst.edges,
        bytes: inst.text.len(),
        verdict,
        read: times(read),
        check: times(check),
        report: times(report),
    }
}

fn times(mut v: Vec<f64>) -> Times {
    v.sort_by(f64::total_cmp);
    Times {
        best: v.first().copied().unwrap_or(0.0),
        median: v.get(v.len() / 2).copied().unwrap_or(0.0),
    }
}

fn markdown(rows: &[Row]) -> String {
    let mut md = String::from(
        "| network | nodes | contingent links | edges | KiB | verdict | read ms (best / median) | check ms | report ms |\n\
         |---|---|---|---|---|---|---|---|---|\n",
    );
    let ms = |t: &Times| format!("{:.2} / {:.2}", 1e3 * t.best, 1e3 * t.median);
    for r in rows {
        md += &format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            r.name,
            r.nodes,
            r.contingent,
            r.edges,
            r.bytes / 1024,
            r.verdict,
            ms(&r.read),
            ms(&r.check),
            ms(&r.report)
        );
    }
    md
}
