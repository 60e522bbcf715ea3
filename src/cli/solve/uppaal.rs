//! `tgac solve MODEL.xml|MODEL.xta [--queries FILE]`: reads an UPPAAL-TIGA model
//! (its queries from FILE, else a `.q` beside it, else `<queries>`), decides its queries and answers like verifytga
//! (`Verifying property N at line L` / ` -- Property is satisfied.`; a query it reads
//! but does not answer, a statistical one say, ` -- not answered by tgac (CODE)` and
//! its diagnostic, the others answered all the same), or as JSON
//! lines with `--format json`; `--strategy FILE` writes what `verifytga -w0` prints
//! (`-w0` prints it too), `-t0` prints a trace; `control_t*` queries are answered by
//! [`uppaal::answer`] with the optimal time.

use super::args::Args;
use crate::cli::args::Format;
use crate::cli::session::Session;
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
        || crate::cli::io::head(f, crate::cli::io::SNIFF_BYTES).is_some_and(|t| uppaal::is_xml(&t))
}

/// Reads the model given (with its queries) into the session's sources.
pub fn load(args: &Args, session: &mut Session) -> Option<Elaborated> {
    let path = &args.files[0];
    let file = crate::cli::io::read_source(session, path)?;
    let name = path.file_stem().map_or("model".into(), |s| s.to_string_lossy().into_owned());
    let text = session.sources.get(file).text.clone();
    // `--queries FILE`, else `MODEL.q` beside the model (both forms; for XML the file
    // replaces `<queries>`, W0803).
    let qpath =
        args.queries.clone().or_else(|| Some(path.with_extension("q")).filter(|q| q.exists()));
    let qfile = match &qpath {
        Some(q) => Some(crate::cli::io::read_source(session, q)?),
        None => None,
    };
    let qtext = qfile.map(|q| (q, session.sources.get(q).text.clone()));
    let read = uppaal::read(file, &name, &text, qtext.as_ref().map(|(q, t)| (*q, t.as_str())));
    match read {
        Ok(mut m) => {
            session.report(std::mem::take(&mut m.warnings));
            if m.queries.is_empty() {
                session.report([Diagnostic::error("E0822", format!("`{}` has no queries", path.display()))
                    .help("give the queries with `--queries FILE`, in a `.q` file beside the model, or (XML) in `<queries>`")]);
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
    if let Err(d) = verifytga_flags(&args) {
        session.report([d]);
        return None;
    }
    // Each answer's `seconds` is the time since the previous answer (the first: since
    // the model was read), so that they add up to everything the command did.
    let mut since = std::time::Instant::now();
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
    let forms = args.uppaal_forms();
    let mut strategies = String::new();
    let mut unknown = false;
    for n in picked {
        let q = &model.queries[n - 1];
        if let Some(d) = &q.refused {
            // read, not answered (a statistical query, ...): the others still are
            match args.format {
                Format::Human => {
                    outln!(
                        "Verifying property {n} at line {}\n -- not answered by tgac ({})",
                        q.line,
                        d.code
                    )
                }
                Format::Json => outln!(
                    "{}",
                    serde_json::json!({"query": n, "line": q.line, "formula": q.text,
                    "verdict": "refused", "code": d.code, "reason": d.message})
                ),
            }
            session.report([d.clone()]);
            continue;
        }
        let mut answer = match uppaal::answer_in_forms(&model, n, opts, forms) {
            Ok(a) => a,
            Err(d) => {
                let internal = d.code == "E0606" || d.code == "E0632";
                session.report([d]);
                if internal {
                    session.flush();
                    return Some(ExitCode::from(3));
                }
                return None;
            }
        };
        let now = std::time::Instant::now();
        answer.decision.stats_mut().seconds = (now - since).as_secs_f64();
        since = now;
        match &answer.decision {
            Decision::Unknown { limit, stats } => {
                unknown = true;
                match args.format {
                    Format::Human => {
                        outln!("Verifying property {n} at line {}\n -- unknown: {limit}", q.line)
                    }
                    Format::Json => outln!(
                        "{}",
                        serde_json::json!({"query": n, "line": q.line, "formula": q.text,
                        "verdict": "unknown", "reason": limit.to_string(), "stats": stats})
                    ),
                }
            }
            Decision::Decided { verdict, stats, evidence } => {
                let sat = *verdict == Verdict::Controllable;
                super::verdicts::note(*verdict);
                let lines = uppaal::verdict_lines(n, q.line, sat);
                if let Some(ev) = evidence {
                    strategies.push_str(&lines);
                    strategies.push_str(&ev.text);
                }
                if let (Some(_), Some(ev)) = (args.trace, evidence) {
                    trace(n, ev);
                }
                match args.format {
                    Format::Human => {
                        outln!("{}", lines.trim_end());
                        if let Some(t) = &answer.time {
                            outln!("{}", t.line());
                        }
                        if let (Some(_), Some(ev)) = (args.write_strategy, evidence) {
                            outln!("{}", ev.text.trim_end());
                        }
                        if let (true, Some(ev)) = (args.explain, evidence) {
                            outln!("{}", ev.explained);
                        }
                    }
                    Format::Json => {
                        let mut v = serde_json::json!({"query": n, "line": q.line, "formula": q.text,
                            "satisfied": sat, "verdict": verdict, "algorithm": stats.algorithm,
                            "states": stats.states, "zones": stats.zones, "seconds": stats.seconds});
                        if let Some(t) = &answer.time {
                            v["time_bound"] = t.optimum.into();
                            v["games_solved"] = t.solves.into();
                            if let Some(u) = t.limit {
                                v["time_limit"] = u.into();
                            }
                        }
                        if let Some(ev) = evidence {
                            v["evidence"] =
                                serde_json::json!({"player": ev.player, "rules": ev.rules});
                            if args.write_strategy.is_some() {
                                v["evidence"]["strategy"] = ev.text.clone().into();
                            }
                        }
                        outln!("{v}");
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

/// verifytga's `-w N` and `-t N` where they map: `-w0` (the strategy in TIGA's text
/// form, on stdout) and `-t0` (some trace: the strategy or counter-play, on stderr).
pub fn verifytga_flags(args: &Args) -> Result<(), Diagnostic> {
    if let Some(w) = args.write_strategy.filter(|w| *w != 0) {
        return Err(Diagnostic::error(
            "E0824",
            format!("`-w{w}` is one of verifytga's strategy formats that tgac does not write"),
        )
        .help("`-w0` prints the strategy in TIGA's text form; `--strategy FILE.json` writes it as JSON"));
    }
    if let Some(t) = args.trace.filter(|t| *t != 0) {
        let what = if t == 1 { "the shortest trace" } else { "the fastest trace" };
        return Err(Diagnostic::error(
            "E0824",
            format!("`-t{t}` ({what}) is one of verifytga's trace options that tgac does not offer"),
        )
        .help("`-t0` prints some trace: the strategy when the property holds, nature's counter-play when not"));
    }
    Ok(())
}

/// `-t0`: the evidence of query `n` explained, on stderr (where verifytga prints traces).
fn trace(n: usize, ev: &solver::Rendered) {
    use std::io::Write;
    let what = match ev.player {
        solver::strategy::Player::Controller => "the strategy (the controller's moves)",
        solver::strategy::Player::Nature => "the counter-play (nature's moves)",
    };
    let _ = writeln!(std::io::stderr().lock(), "Trace of property {n}, {what}:\n{}", ev.explained);
}

fn write(path: &Path, text: &str, args: &Args, session: &mut Session) {
    let mut inputs = args.files.clone();
    inputs.extend(args.queries.clone());
    if let Err(d) = crate::cli::io::write_atomic(path, text.as_bytes(), &inputs) {
        session.report([d]);
    }
}
