//! `tgac solve` on the STNU path: a GraphML STNU (`NET.stnu`, `NET.graphml`), or a
//! plan over its domain that is an STNU (always with `--algorithm stnu`, when it is
//! one with `auto`). Decides dynamic controllability (`stnu::decide`; Morris 2014's
//! dispatchable network only for the controller's evidence) and writes the
//! same kinds of evidence as the zone solver: the controller (the dispatchable
//! network) or nature's strategy (the negative cycle), as text or JSON.

use super::args::Args;
use crate::cli::args::{AlgorithmArg, Format, StrategyFormat};
use crate::cli::outputs::{SolveOutput, StnuEvidence, StnuVerdict};
use crate::cli::{load::Loaded, session::Session};
use crate::diagnostic::Diagnostic;
use crate::picture::CounterPlay;
use crate::solver::Verdict;
use crate::stnu::{self, Check, Network};
use crate::ta::lower::Encoding;
use std::process::ExitCode;
use std::time::Instant;

/// `None` when the zone solver is to solve the inputs; `Some(exit)` when this path
/// did (or reported why it could not).
/// On a plan that is not controllable, nature's counter-play goes into `counter`.
pub(super) fn run(
    args: &Args,
    loaded: &Loaded,
    session: &mut Session,
    counter: &mut Option<CounterPlay>,
) -> Option<Option<ExitCode>> {
    let tiga = args.strategy_format == Some(StrategyFormat::Tiga);
    if tiga && args.algorithm == AlgorithmArg::Stnu {
        session.report([not_here(
            "the STNU path writes a dispatcher, not a TIGA strategy: `--strategy-format tiga` needs the zone solver (drop `--algorithm stnu`)",
        )]);
        return Some(None);
    }
    let zones = tiga || !matches!(args.algorithm, AlgorithmArg::Auto | AlgorithmArg::Stnu);
    if let Some(&file) = loaded.stnus.first() {
        if zones || args.files.len() != 1 {
            session.report([not_here(
                "a GraphML STNU is solved on the STNU path alone: give it alone, with `--algorithm auto` or `stnu`",
            )]);
            return Some(None);
        }
        let net = match stnu::graphml::read(file, &session.sources.get(file).text) {
            Ok(net) => net,
            Err(d) => {
                session.report([d]);
                return Some(None);
            }
        };
        let code = decide(args, &net, None, session).0;
        // Not dropped: the command ends with the verdict just printed, and the exit
        // gives the memory back at once, where a drop frees each requirement's origin
        // in turn (27,000 on the 2,500-node networks of the CSTNU Tool's generator).
        std::mem::forget(net);
        return Some(code);
    }
    if zones {
        return None;
    }
    let forced = args.algorithm == AlgorithmArg::Stnu;
    let opts = args.lowering.options();
    if opts.encoding != Encoding::Paper || !loaded.networks.is_empty() {
        if forced {
            session.report([not_here(
                "the STNU path reads a domain and a plan (with the paper encoding's controllability)",
            )]);
            return Some(None);
        }
        return None;
    }
    let (domain, p) = match crate::cli::load::single_plan(loaded, true) {
        Ok((Some(d), p)) => (d, p),
        Ok((None, _)) => return None,
        Err(d) => {
            if forced {
                session.report([d]);
                return Some(None);
            }
            return None;
        }
    };
    let resources = !p.plan.resources.is_empty();
    let resolved = crate::plan::resolve_with(&p.plan, domain, &opts.uncontrollable).0;
    let unsafe_profile = crate::plan::unsafe_profile(&p.plan, domain, resolved.as_ref());
    if !unsafe_profile.is_empty() {
        if forced {
            session.report(unsafe_profile);
            session.report([not_here(
                "the STNU path decides a plan with resources only when its precedences keep them within bounds: `--algorithm zones` (or auto) decides this one with the resource observer",
            )]);
            return Some(None);
        }
        session.report([path_note(format!(
            "auto: solved with zones, since the plan's precedences do not keep its resources within bounds ({}): the resource observer decides whether the controller can",
            unsafe_profile[0].message
        ))]);
        return None;
    }
    match stnu::recognise(domain, &p.plan, &opts) {
        Ok(rec) => {
            if resources && !forced {
                session.report([path_note(
                    "auto: solved on the STNU path, since the plan's precedences keep every resource within bounds in every execution (no E0332, E0333)",
                )]);
            }
            session.report(rec.warnings.clone());
            let stamp = crate::exec::fingerprint::Fingerprint::of(&p.plan, Some(domain));
            let (code, check) = decide(args, &rec.network, Some(&stamp), session);
            if let Some(Check::NotControllable(cycle)) = &check {
                *counter = Some(super::counter::of_cycle(
                    &p.plan,
                    domain,
                    &opts.uncontrollable,
                    &rec,
                    cycle,
                ));
            }
            Some(code)
        }
        Err(diags) if forced => {
            session.report(diags);
            Some(None)
        }
        Err(_) => {
            if resources {
                session.report([path_note(
                    "auto: solved with zones, since the plan is not an STNU (E0701); the resource observer checks its resources",
                )]);
            }
            None
        }
    }
}

/// N0706: which path `auto` took for a plan with resources, and why.
fn path_note(msg: impl Into<String>) -> Diagnostic {
    let mut d = Diagnostic::warning("N0706", msg);
    d.severity = crate::diagnostic::Severity::Note;
    d
}

fn not_here(msg: &str) -> Diagnostic {
    Diagnostic::error("E0704", msg.to_string())
}

/// Decides `net` and writes its evidence (with `stamp`, the fingerprint of the plan
/// and domain it was recognised in, when there are); the exit code, and the verdict
/// with its evidence when there is one.
fn decide(
    args: &Args,
    net: &Network,
    stamp: Option<&crate::exec::fingerprint::Fingerprint>,
    session: &mut Session,
) -> (Option<ExitCode>, Option<Check>) {
    if let Err(m) = net.validate() {
        session.report([Diagnostic::error("E0703", m)]);
        return (None, None);
    }
    // The verdict (and nature's cycle) from `stnu::decide`; the dispatchable
    // network from Morris 2014 only when the controller is shown or written.
    let t0 = Instant::now();
    let fast = stnu::decide(net);
    let seconds = t0.elapsed().as_secs_f64();
    let verdict = match &fast {
        Ok(()) => Verdict::Controllable,
        Err(_) => Verdict::NotControllable,
    };
    // The evidence in words and as JSON, each made only when it is shown or written:
    // a controller's text of a large network is megabytes.
    let human = args.format == Format::Human;
    let to_file_json = args.strategy.is_some() && args.strategy_json();
    let need_text = (human && args.explain) || (args.strategy.is_some() && !to_file_json);
    let need_json = (!human && (args.strategy.is_some() || args.explain)) || to_file_json;
    let t1 = Instant::now();
    let result = match fast {
        Err(cycle) => Some(Check::NotControllable(cycle)),
        Ok(()) if need_text || need_json => Some(stnu::check(net)),
        Ok(()) => None,
    };
    let build = t1.elapsed().as_secs_f64();
    let peak = crate::solver::game::memory_kib("VmHWM:");
    let text = match &result {
        _ if !need_text => String::new(),
        Some(Check::Controllable(d)) => stnu::controller_text(net, d),
        Some(Check::NotControllable(c)) => stnu::nature_text(net, c),
        None => String::new(),
    };
    let json = match &result {
        _ if !need_json => serde_json::Value::Null,
        Some(Check::Controllable(d)) => stnu::controller_json(net, d),
        Some(Check::NotControllable(c)) => stnu::nature_json(net, c),
        None => serde_json::Value::Null,
    };
    super::verdicts::note(verdict);
    if let Some(path) = &args.strategy {
        let bytes = args.strategy_bytes(&json, &text, stamp);
        if let Err(d) = crate::cli::io::write_atomic(path, bytes.as_bytes(), &args.files) {
            session.report([d]);
        }
    }
    let (derived, waits) = match &result {
        Some(Check::Controllable(d)) => (Some(d.edges.len()), Some(d.waits.len())),
        _ => (None, None),
    };
    match args.format {
        Format::Human => {
            outln!("{}", verdict.text());
            let mem = peak.map_or("?".into(), |k| format!("{:.1} MiB", k as f64 / 1024.0));
            let dispatchable = match (derived, waits) {
                (Some(e), Some(w)) => {
                    format!("; dispatcher (Morris 2014): {e} edges, {w} waits, {build:.6} s")
                }
                _ => String::new(),
            };
            outln!(
                "  stnu (Morris 2014 over potentials): {} points, {} contingent links, {} requirements; {seconds:.6} s{dispatchable}, peak memory {mem}",
                net.points.len(),
                net.links.len(),
                net.requirements.len(),
            );
            if args.explain {
                let head = match verdict {
                    Verdict::Controllable => "strategy",
                    Verdict::NotControllable => "counter-play (nature's moves)",
                };
                outln!("{head}:\n{text}");
            }
        }
        Format::Json => {
            let evidence = (args.strategy.is_some() || args.explain).then(|| StnuEvidence {
                player: match verdict {
                    Verdict::Controllable => "controller",
                    Verdict::NotControllable => "nature",
                }
                .into(),
                stnu: json,
                file: args.strategy.as_ref().map(|p| p.display().to_string()),
            });
            let v = SolveOutput::Stnu(StnuVerdict {
                verdict,
                query: args.query,
                algorithm: "stnu".into(),
                points: net.points.len(),
                contingent_links: net.links.len(),
                requirements: net.requirements.len(),
                dispatchable_edges: derived,
                waits,
                seconds,
                peak_memory_kib: peak,
                evidence,
            });
            outln!("{}", serde_json::to_string(&v).unwrap_or_default());
        }
    }
    (None, result)
}
