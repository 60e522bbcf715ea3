//! `tgac solve MODEL.xml` and `tgac solve MODEL.xta [--queries FILE]`: reads an
//! UPPAAL-TIGA model, decides its queries and answers like verifytga
//! (`Verifying property N at line L` / ` -- Property is satisfied.`), or as JSON
//! lines with `--format json`; `--strategy FILE` writes what `verifytga -w0` prints.

use super::Session;
use super::solve::{Args, Format};
use crate::diagnostic::Diagnostic;
use crate::solver::{self, Decision, Verdict};
use crate::uppaal::{self, Elaborated};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// True when the inputs are one UPPAAL model: an `.xta` file, or an `<nta>` XML
/// document (whatever its name; a GraphML `.xml` is not one).
pub fn is_uppaal(files: &[PathBuf]) -> bool {
    let [f] = files else { return false };
    f.extension().is_some_and(|e| e == "xta")
        || std::fs::read_to_string(f).is_ok_and(|t| uppaal::is_xml(&t))
}

macro_rules! out {
    ($($t:tt)*) => {{
        use std::io::Write;
        let _ = writeln!(std::io::stdout().lock(), $($t)*);
    }};
}

/// Reads the model given (with its queries) into the session's sources.
pub fn load(args: &Args, session: &mut Session) -> Option<Elaborated> {
    let path = &args.files[0];
    let file = super::io::read_source(session, path)?;
    let name = path.file_stem().map_or("model".into(), |s| s.to_string_lossy().into_owned());
    let text = session.sources.get(file).text.clone();
    let read = if uppaal::is_xml(&text) {
        uppaal::read_xml(file, &name, &text)
    } else {
        let qpath =
            args.queries.clone().or_else(|| Some(path.with_extension("q")).filter(|q| q.exists()));
        let qfile = match &qpath {
            Some(q) => Some(super::io::read_source(session, q)?),
            None => None,
        };
        let qtext = qfile.map(|q| (q, session.sources.get(q).text.clone()));
        uppaal::read_xta(file, &name, &text, qtext.as_ref().map(|(q, t)| (*q, t.as_str())))
    };
    match read {
        Ok(mut m) => {
            session.report(std::mem::take(&mut m.warnings));
            if m.queries.is_empty() {
                session.report([Diagnostic::error("E0822", format!("`{}` has no queries", path.display()))
                    .help("give the queries in `<queries>`, in a `.q` file beside the `.xta`, or with `--queries FILE`")]);
                return None;
            }
            Some(m)
        }
        Err(d) => {
            session.report([d]);
            None
        }
    }
}

pub fn run(args: Args, session: &mut Session, opts: &mut solver::Options) -> Option<ExitCode> {
    let model = load(&args, session)?;
    let picked: Vec<usize> = if args.all_queries {
        (1..=model.queries.len()).collect()
    } else if args.query == 0 || args.query > model.queries.len() {
        session.report([Diagnostic::error(
            "E0605",
            format!(
                "the model has {} queries; there is no query {}",
                model.queries.len(),
                args.query
            ),
        )]);
        return None;
    } else {
        vec![args.query]
    };
    let evidence = args.strategy.is_some() || args.explain;
    let mut strategies = String::new();
    let mut unknown = false;
    for n in picked {
        let q = &model.queries[n - 1];
        let net = uppaal::game_network(&model.net, q);
        let decision = match solver::decide(&net, &q.query, opts, evidence) {
            Ok(d) => d,
            Err(d) => {
                let internal = d.code == "E0606";
                session.report([d]);
                if internal {
                    session.flush();
                    return Some(ExitCode::from(3));
                }
                return None;
            }
        };
        match &decision {
            Decision::Unknown { limit, stats } => {
                unknown = true;
                match args.format {
                    Format::Human => {
                        out!("Verifying property {n} at line {}\n -- unknown: {limit}", q.line)
                    }
                    Format::Json => out!(
                        "{}",
                        serde_json::json!({"query": n, "line": q.line, "formula": q.text,
                        "verdict": "unknown", "reason": limit.to_string(), "stats": stats})
                    ),
                }
            }
            Decision::Decided { verdict, stats, evidence } => {
                let sat = *verdict == Verdict::Controllable;
                let lines = uppaal::verdict_lines(n, q.line, sat);
                if let Some(ev) = evidence {
                    strategies.push_str(&lines);
                    strategies.push_str(&ev.text);
                }
                match args.format {
                    Format::Human => {
                        out!("{}", lines.trim_end());
                        if let (true, Some(ev)) = (args.explain, evidence) {
                            out!("{}", ev.explained);
                        }
                    }
                    Format::Json => {
                        let mut v = serde_json::json!({"query": n, "line": q.line, "formula": q.text,
                            "satisfied": sat, "verdict": verdict, "algorithm": stats.algorithm,
                            "states": stats.states, "zones": stats.zones, "seconds": stats.seconds});
                        if let Some(ev) = evidence {
                            v["evidence"] =
                                serde_json::json!({"player": ev.player, "rules": ev.rules});
                        }
                        out!("{v}");
                    }
                }
            }
        }
    }
    if let Some(path) = &args.strategy {
        write(path, &strategies, &args, session);
    }
    unknown.then(|| {
        session.flush();
        ExitCode::from(3)
    })
}

fn write(path: &Path, text: &str, args: &Args, session: &mut Session) {
    let mut inputs = args.files.clone();
    inputs.extend(args.queries.clone());
    if let Err(d) = super::io::write_atomic(path, text.as_bytes(), &inputs) {
        session.report([d]);
    }
}
