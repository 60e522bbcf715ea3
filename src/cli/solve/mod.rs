//! `tgac solve NET.json` (a network written by `tgac build --emit json`) or
//! `tgac solve DOMAIN.ddl PLAN`: decides a control query of the network, prints the
//! verdict and statistics, and writes the checked strategy (or the counter-play).
//!
//! Exit status: 0 with a verdict (`controllable` or `not controllable`), 1 for
//! errors in the input, 3 when a limit stopped the solve (`unknown: ...`) or a
//! strategy failed its closed-loop check (E0606); with `--fail-if-not-controllable`,
//! 4 when the verdict (of some query) is `not controllable`.

mod args;
mod counter;
mod stnu;
mod uppaal;
mod verdicts;

use crate::cli::args::{AlgorithmArg, Format, ObjectiveArg, StrategyFormat};
use crate::cli::outputs::{SolveOutput, UnknownVerdict, ZoneEvidence, ZoneVerdict};
use crate::cli::session::{ErrorFormat, Session};
use crate::diagnostic::Diagnostic;
use crate::exec::fingerprint::Fingerprint;
use crate::picture;
use crate::solver::{self, Decision, Options, Stats, Verdict};
use crate::ta::{Network, Query};
pub use args::Args;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
/// Runs the command; `Some(code)` overrides the session's exit code.
pub fn run(args: Args, session: &mut Session) -> Option<ExitCode> {
    let fail = args.fail_if_not_controllable;
    let code = solve_inputs(args, session);
    if fail && code.is_none() && !session.has_errors() && verdicts::any_lost() {
        session.flush();
        return Some(ExitCode::from(4));
    }
    code
}

fn solve_inputs(args: Args, session: &mut Session) -> Option<ExitCode> {
    let started = std::time::Instant::now();
    if uppaal::is_uppaal(&args.files) {
        return run_uppaal(args, session);
    }
    if !(1..=2).contains(&args.files.len()) {
        session.report([unsupported()]);
        return None;
    }
    if args.write_strategy.is_some() || args.trace.is_some() {
        session.report([Diagnostic::error(
            "E0824",
            "`-w` and `-t` are verifytga's flags, for UPPAAL models (`.xml`, `.xta`)",
        )
        .help("for networks and plans, `--strategy FILE` writes the strategy and `--explain` prints it")]);
        return None;
    }
    session.profile_by_game = true;
    if let Some(w) = args.form_mismatch() {
        session.report([w]);
    }
    let loaded = if args.files.len() == 2 && super::plan::is_problem(&args.files[1]) {
        loaded_of_problem(&args, session)?
    } else {
        super::load::load(&args.files, session)
    };
    if session.has_errors() {
        return None;
    }
    if loaded.plans.len() != 1 && args.gantt.gantt.is_some() {
        session.report([Diagnostic::warning(
            "W1001",
            "--gantt draws a plan; a network file has none",
        )]);
    }
    let mut counter = None;
    let code = solve_loaded(&args, &loaded, session, &mut counter, started);
    if loaded.plans.len() == 1 {
        gantt(&args, &loaded, counter, session);
    }
    code
}

/// Solves what was loaded; on a plan that is not controllable, nature's counter-play
/// goes into `counter`. The `seconds` reported on zones are since `started` (reading
/// and lowering the inputs, the solve, the evidence).
fn solve_loaded(
    args: &Args,
    loaded: &super::load::Loaded,
    session: &mut Session,
    counter: &mut Option<picture::CounterPlay>,
    started: std::time::Instant,
) -> Option<ExitCode> {
    let time = args.objective == ObjectiveArg::Time;
    // The time objective is solved on zones.
    if !time && let Some(done) = stnu::run(args, loaded, session, counter) {
        return done;
    }
    if args.strategy_format == Some(StrategyFormat::Dispatcher) {
        session.report([Diagnostic::error(
            "E0704",
            "`--strategy-format dispatcher` is the STNU path's controller, and these inputs are solved on zones: drop it, or use `--algorithm stnu` on a plan that is an STNU",
        )]);
        return None;
    }
    let net = network_of(loaded, args.files.len(), &args.lowering.options(), session)?;
    let query = match pick_query(&net, args.query) {
        Ok(q) => q.clone(),
        Err(d) => {
            session.report([d]);
            return None;
        }
    };
    let forms = args.forms();
    let evidence = forms.is_some();
    let stamp = fingerprint(loaded);
    let shown = progress_shown(session);
    if time {
        let target = match loaded.plans.as_slice() {
            [p] => crate::exec::makespan_target(&net, &p.plan).ok(),
            _ => None,
        };
        let outcome = with_progress(&args.limits, args.algorithm, shown, |opts| {
            solver::optimal::time_optimal(&net, &query, target.as_ref(), opts)
        });
        return match outcome {
            Ok(solver::optimal::TimeOutcome::Plain(mut d)) => {
                d.stats_mut().seconds = started.elapsed().as_secs_f64();
                report(args, &d, None, stamp.as_ref(), session)
            }
            Ok(solver::optimal::TimeOutcome::Optimal {
                bound,
                evidence: ev,
                stats,
                solves,
                ..
            }) => {
                let d = Decision::Decided {
                    verdict: Verdict::Controllable,
                    stats: Stats { seconds: started.elapsed().as_secs_f64(), ..stats },
                    evidence: evidence.then_some(ev),
                };
                report(args, &d, Some((bound, solves)), stamp.as_ref(), session)
            }
            Err(d) => {
                let internal = d.code == "E0606" || d.code == "E0632";
                session.report([d]);
                internal.then(|| {
                    session.flush();
                    ExitCode::from(3)
                })
            }
        };
    }
    let decision = with_progress(&args.limits, args.algorithm, shown, |opts| {
        solver::decide_forms(&net, &query, opts, forms)
    });
    let mut decision = match decision {
        Ok(d) => d,
        Err(d) => {
            let internal = d.code == "E0606";
            session.report([d]);
            return internal.then(|| {
                session.flush();
                ExitCode::from(3)
            });
        }
    };
    decision.stats_mut().seconds = started.elapsed().as_secs_f64();
    let code = report(args, &decision, None, stamp.as_ref(), session);
    if let (Decision::Decided { verdict: Verdict::NotControllable, evidence: Some(ev), .. }, [p]) =
        (&decision, loaded.plans.as_slice())
    {
        *counter = Some(counter::of_strategy(&net, &p.plan, &ev.strategy, &ev.explained));
    }
    if args.explain
        && args.format == Format::Human
        && let Some(text) = super::readable::explain(&net, &query, loaded, &decision)
    {
        outln!("{text}");
    }
    code
}

/// `--gantt`: the plan's chart, nature's tokens as the lowering makes them, and
/// nature's counter-play when the plan is not controllable.
fn gantt(
    args: &Args,
    loaded: &super::load::Loaded,
    counter: Option<picture::CounterPlay>,
    session: &mut Session,
) {
    if args.gantt.gantt.is_none() {
        return;
    }
    let Ok((domain, p)) = super::load::single_plan(loaded, false) else { return };
    let (net, _) = crate::ta::lower::lower(domain, &p.plan, &args.lowering.options());
    let edges = net.as_ref().and_then(|n| crate::exec::zone::token_edges(n, &p.plan).ok());
    let nature = match (&net, edges) {
        (Some(net), Some(edges)) => {
            let n = p.plan.tokens().count();
            crate::exec::zone::controllable_tokens(net, &edges, n).iter().map(|c| !c).collect()
        }
        _ => super::picture::nature_of(&p.plan, domain),
    };
    args.gantt.write_with(session, &p.plan, domain, nature, Vec::new(), counter, &args.files);
}

/// An UPPAAL model: verifytga's answers (see [`uppaal`]).
fn run_uppaal(args: Args, session: &mut Session) -> Option<ExitCode> {
    let (limits, algorithm, shown) = (args.limits.clone(), args.algorithm, progress_shown(session));
    with_progress(&limits, algorithm, shown, |opts| uppaal::run(args, session, opts))
}

/// Whether the solver's progress line is shown: on a terminal, with human output.
fn progress_shown(session: &Session) -> bool {
    std::io::stderr().is_terminal() && session.error_format == ErrorFormat::Human
}

/// Runs `solve` with the solver's options of `limits` and `algorithm`, and the
/// progress line when `shown` (cleared when it ends).
fn with_progress<T>(
    limits: &super::limits::LimitArgs,
    algorithm: AlgorithmArg,
    shown: bool,
    solve: impl FnOnce(&mut Options) -> T,
) -> T {
    let mut progress = Progress::new();
    let mut hook = |s: &Stats| progress.show(s);
    let mut opts: Options = limits.options(algorithm.algorithm());
    if shown {
        opts.progress = Some(&mut hook);
    }
    let out = solve(&mut opts);
    progress.clear();
    out
}

/// The fingerprint of the plan and domain solved (none for a network file), which
/// the strategy file carries ([`crate::exec::fingerprint`]).
fn fingerprint(loaded: &super::load::Loaded) -> Option<Fingerprint> {
    let [p] = loaded.plans.as_slice() else { return None };
    let domain = p.domain.and_then(|i| loaded.domains[i].as_ref());
    Some(Fingerprint::of(&p.plan, domain))
}

/// Prints the decision; `optimum` is the time-optimal bound and the number of games
/// solved; `stamp` the fingerprint the strategy file carries.
fn report(
    args: &Args,
    decision: &Decision,
    optimum: Option<(i64, usize)>,
    stamp: Option<&Fingerprint>,
    session: &mut Session,
) -> Option<ExitCode> {
    let peak = solver::game::memory_kib("VmHWM:");
    match decision {
        Decision::Unknown { limit, stats } => {
            session.report([solver::limit_diagnostic(limit, stats)]);
            match args.format {
                Format::Human => {
                    outln!("unknown: {limit}");
                    print_stats(stats, peak);
                }
                Format::Json => {
                    let v = SolveOutput::Unknown(UnknownVerdict {
                        verdict: "unknown".into(),
                        reason: limit.to_string(),
                        code: limit.code().into(),
                        query: args.query,
                        stats: stats.clone(),
                        peak_memory_kib: peak,
                    });
                    outln!("{}", serde_json::to_string(&v).unwrap_or_default());
                }
            }
            Some(ExitCode::from(3))
        }
        Decision::Decided { verdict, stats, evidence } => {
            verdicts::note(*verdict);
            if let (Some(path), Some(ev)) = (&args.strategy, evidence) {
                let sat = *verdict == Verdict::Controllable;
                let text = crate::uppaal::verdict_lines(args.query, args.query, sat) + &ev.text;
                let bytes = args.strategy_bytes(&ev.json, &text, stamp);
                if let Err(d) = super::io::write_atomic(path, bytes.as_bytes(), &args.files) {
                    session.report([d]);
                }
            }
            match args.format {
                Format::Human => {
                    outln!("{}", verdict.text());
                    if let Some((t, n)) = optimum {
                        outln!(
                            "  worst-case time to the goal: {t} (time-optimal; {n} games solved)"
                        );
                    }
                    print_stats(stats, peak);
                    if let (true, Some(ev)) = (args.explain, evidence) {
                        let head = match verdict {
                            Verdict::Controllable => "strategy",
                            Verdict::NotControllable => "counter-play (nature's moves)",
                        };
                        outln!("{head}:\n{}", ev.explained);
                    }
                }
                Format::Json => {
                    let evidence = evidence.as_ref().map(|ev| ZoneEvidence {
                        player: ev.player,
                        rules: ev.rules,
                        file: args.strategy.as_ref().map(|p| p.display().to_string()),
                    });
                    let v = SolveOutput::Zones(ZoneVerdict {
                        verdict: *verdict,
                        query: args.query,
                        algorithm: stats.algorithm,
                        states: stats.states,
                        discrete_states: stats.discrete_states,
                        zones: stats.zones,
                        seconds: stats.seconds,
                        peak_memory_kib: peak,
                        time_bound: optimum.map(|(t, _)| t),
                        games_solved: optimum.map(|(_, n)| n),
                        evidence,
                    });
                    outln!("{}", serde_json::to_string(&v).unwrap_or_default());
                }
            }
            None
        }
    }
}

fn print_stats(s: &Stats, peak_kib: Option<u64>) {
    let mem = peak_kib.map_or("?".into(), |k| format!("{:.1} MiB", k as f64 / 1024.0));
    outln!(
        "  {}: {} symbolic states ({} discrete), {} zones, {:.3} s, peak memory {mem}",
        s.algorithm.text(),
        s.states,
        s.discrete_states,
        s.zones,
        s.seconds
    );
}

/// The network to solve: `NET.json` read as written by `tgac build --emit json`,
/// `DOMAIN.ddl PLAN` checked and lowered, or `PLAN` alone lowered without a domain. Problems are reported into the session.
pub fn load_network(
    files: &[PathBuf],
    lowering: &crate::ta::lower::Options,
    session: &mut Session,
) -> Option<Network> {
    if !(1..=2).contains(&files.len()) {
        session.report([unsupported()]);
        return None;
    }
    session.profile_by_game = true;
    let loaded = super::load::load(files, session);
    if session.has_errors() {
        return None;
    }
    network_of(&loaded, files.len(), lowering, session)
}

/// The network of loaded inputs (see [`load_network`]).
fn network_of(
    loaded: &super::load::Loaded,
    files: usize,
    lowering: &crate::ta::lower::Options,
    session: &mut Session,
) -> Option<Network> {
    if !loaded.stnus.is_empty() {
        session.report([unsupported()]);
        return None;
    }
    match (loaded.networks.as_slice(), files) {
        ([], _) => super::lowering::lower_loaded(session, loaded, lowering).map(|(net, _)| net),
        ([net], 1) => crate::export::json::read_json(&session.sources.get(*net).text)
            .map_err(|d| session.report([d]))
            .ok(),
        _ => {
            session.report([unsupported()]);
            None
        }
    }
}

/// `tgac solve DOMAIN PROBLEM.pdl`: plans first (a controllable plan when one is
/// found within the limits); the plan is then solved as a loaded one.
fn loaded_of_problem(args: &Args, session: &mut Session) -> Option<super::load::Loaded> {
    let opts = args.lowering.options();
    let (domain, plan) =
        super::plan::plan_for_solve(&args.files, &opts.uncontrollable, &args.limits, session)?;
    Some(super::load::Loaded {
        domains: vec![Some(domain)],
        plans: vec![super::load::LoadedPlan { plan, domain: Some(0) }],
        ..Default::default()
    })
}

pub(super) fn unsupported() -> Diagnostic {
    Diagnostic::error(
        "E0609",
        "`tgac solve` takes a network `NET.json`, an STNU `NET.stnu` (GraphML), a domain and a plan, or a plan alone",
    )
}

fn pick_query(net: &Network, n: usize) -> Result<&Query, Diagnostic> {
    if n == 0 || n > net.queries.len() {
        return Err(Diagnostic::error(
            "E0605",
            format!("the network has {} queries; there is no query {n}", net.queries.len()),
        ));
    }
    Ok(&net.queries[n - 1])
}

/// A one-line progress display on stderr for solves longer than a second.
struct Progress {
    shown: bool,
}

impl Progress {
    fn new() -> Progress {
        Progress { shown: false }
    }

    fn show(&mut self, s: &Stats) {
        if s.seconds < 1.0 {
            return;
        }
        self.shown = true;
        eprint!(
            "\r\x1b[2Ksolving: {} states explored, {} waiting, {:.1} s",
            s.states, s.waiting, s.seconds
        );
    }

    fn clear(&mut self) {
        if self.shown {
            eprint!("\r\x1b[2K");
            self.shown = false;
        }
    }
}
