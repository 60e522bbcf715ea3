//! `tgac simulate DOMAIN PLAN`: solves the plan's game, then runs the controller
//! found against nature (`--runs`, `--seed`, `--nature`) and prints per run the
//! completion time and the trace, and over runs mean, standard deviation, min and max (the variance too in JSON).
//! `--strategy FILE` runs the controller `solve --strategy FILE` wrote instead of
//! solving again (read and checked by `exec::strategy_file`).
//!
//! Exit status: 0 when every run met every constraint, 1 for errors in the input
//! or a plan that has no controller (E1001), 3 when a limit stopped the solve
//! (`--timeout`, `--max-states`, `--max-memory`: E0612-E0614 with the partial
//! statistics) or for an internal error (a violation under the checked controller,
//! E1003/E1004/E1007, or E0606).

use super::args::AlgorithmArg;
use super::outputs::{RunOutput, SimulateOutput, TraceEvent};
use super::session::Session;
use crate::diagnostic::Diagnostic;
use crate::exec::simulate::{self, NatureMode, Report, SimOptions};
use crate::exec::{PlanModel, Who};
use crate::solver::optimal::TimeOutcome;
use crate::solver::{self, Decision, Options, Verdict};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// `DOMAIN.ddl PLAN` (a tgac PLAN unit or a PLATINUm plan).
    #[arg(required = true, num_args = 1..=2, value_name = "[DOMAIN] PLAN")]
    pub files: Vec<PathBuf>,
    /// How many runs.
    #[arg(long, default_value_t = 20)]
    pub runs: usize,
    /// Seed of nature's random choices (the same seed gives the same runs).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// How nature ends her tokens.
    #[arg(long, value_enum, default_value_t = NatureArg::Random)]
    pub nature: NatureArg,
    /// Ticks per time unit of the plan (the grid of the simulated times).
    #[arg(long, default_value_t = 10, value_parser = clap::value_parser!(i64).range(1..=1000))]
    pub resolution: i64,
    /// Output: per run the completion time and trace, then the summary.
    #[arg(long, value_enum, default_value_t = super::args::Format::Human)]
    pub format: super::args::Format,
    /// `control`: run the controller `solve` finds; `time`: run the time-optimal one.
    #[arg(long, value_enum, default_value_t = super::args::ObjectiveArg::Control)]
    pub objective: super::args::ObjectiveArg,
    /// Which controller runs: the zone strategy of the timed game, or the dispatcher
    /// of the plan's STNU (plans that are STNUs only).
    #[arg(long, value_enum, default_value_t = ControllerArg::Zones)]
    pub controller: ControllerArg,
    /// Run the controller stored in FILE (what `tgac solve --strategy FILE` wrote for
    /// these inputs, JSON or TIGA text) instead of solving again; it is checked in
    /// closed loop first.
    #[arg(long, value_name = "FILE")]
    pub strategy: Option<PathBuf>,
    /// Print each run's trace (human format; JSON always has them).
    #[arg(long)]
    pub trace: bool,
    /// The solve's limits: `--timeout SECONDS`, `--max-states N`, `--max-memory MIB`.
    #[command(flatten)]
    pub limits: super::limits::LimitArgs,
    #[command(flatten)]
    pub lowering: super::lowering::LowerArgs,
    #[command(flatten)]
    pub gantt: super::picture::GanttArgs,
}

#[derive(Copy, Clone, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ControllerArg {
    /// The winning strategy of the timed game (zones)
    Zones,
    /// The real-time dispatcher of the plan's STNU (Morris 2014)
    Stnu,
}

#[derive(Copy, Clone, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum NatureArg {
    /// Uniform over her allowed ends (seeded)
    Random,
    /// As early as allowed
    Earliest,
    /// As late as allowed
    Latest,
    /// Reacts to catch the controller out: just after its next action, else late
    Adversarial,
}

impl NatureArg {
    fn mode(self) -> NatureMode {
        match self {
            NatureArg::Random => NatureMode::Random,
            NatureArg::Earliest => NatureMode::Earliest,
            NatureArg::Latest => NatureMode::Latest,
            NatureArg::Adversarial => NatureMode::Adversarial,
        }
    }
}

/// Runs the command; `Some(code)` overrides the session's exit code.
pub fn run(args: Args, session: &mut Session) -> Option<ExitCode> {
    session.profile_by_game = true;
    let loaded = super::load::load(&args.files, session);
    if session.has_errors() {
        return None;
    }
    let (net, p) = super::lowering::lower_loaded(session, &loaded, &args.lowering.options())?;
    let domain = p.domain.and_then(|i| loaded.domains[i].as_ref());
    if let Some(path) = &args.strategy {
        return run_stored(&args, path, &net, &p.plan, domain, session);
    }
    if args.controller == ControllerArg::Stnu {
        return run_dispatcher(&args, &p.plan, domain, session);
    }
    let Some(query) = net.queries.first().cloned() else {
        session.report([Diagnostic::error("E0605", "the network has no query")]);
        return None;
    };
    let mut optimal = None;
    let mut opts: Options = args.limits.options(AlgorithmArg::Auto.algorithm());
    let decision = match args.objective {
        super::args::ObjectiveArg::Control => solver::decide(&net, &query, &mut opts, true),
        super::args::ObjectiveArg::Time => {
            let target = crate::exec::makespan_target(&net, &p.plan).ok();
            match solver::optimal::time_optimal(&net, &query, target.as_ref(), &mut opts) {
                Ok(TimeOutcome::Plain(d)) => Ok(d),
                Ok(TimeOutcome::Optimal { bound, net: n, query: q, evidence, .. }) => {
                    optimal = Some((bound, n, q));
                    Ok(Decision::Decided {
                        verdict: Verdict::Controllable,
                        stats: Default::default(),
                        evidence: Some(evidence),
                    })
                }
                Err(d) => Err(d),
            }
        }
    };
    let strategy = match decision {
        Err(d) => return internal(session, d),
        Ok(Decision::Unknown { limit, stats }) => {
            let d = solver::limit_diagnostic(&limit, &stats)
                .note("the solve stopped without a verdict: there is no controller to simulate");
            session.report([d]);
            return Some(ExitCode::from(3));
        }
        Ok(Decision::Decided { verdict: Verdict::NotControllable, evidence, .. }) => {
            let mut d = Diagnostic::error(
                "E1001",
                format!(
                    "the plan `{}` is not controllable: there is no controller to simulate",
                    p.plan.name
                ),
            )
            .help("`tgac solve --explain` prints nature's counter-play on the plan's tokens");
            if let Some(ev) = evidence {
                d = d.note(format!("nature wins with a counter-play of {} rules", ev.rules));
            }
            if let Some(span) = p.plan.origin.span {
                d = d.at(span, "this plan");
            }
            session.report([d]);
            return None;
        }
        Ok(Decision::Decided { evidence, .. }) => evidence?.strategy,
    };
    let (net, query, bound) = match &optimal {
        Some((b, n, q)) => (n, q, Some(*b)),
        None => (&net, &query, None),
    };
    run_zones(&args, net, query, strategy, &p.plan, domain, bound, session)
}

/// `--strategy FILE`: the controller stored in FILE (a zone strategy or the STNU
/// dispatcher, checked to belong to the plan: [`super::controller::from_file`]).
fn run_stored(
    args: &Args,
    path: &std::path::Path,
    net: &crate::ta::Network,
    plan: &crate::ir::Plan,
    domain: Option<&crate::ir::Domain>,
    session: &mut Session,
) -> Option<ExitCode> {
    if args.objective == super::args::ObjectiveArg::Time {
        session.report([Diagnostic::error(
            "E1016",
            "`--strategy FILE` runs the file's controller of the plan's game; `--objective time` solves another game",
        )
        .help("run the time-optimal controller by solving again: `tgac simulate --objective time`")]);
        return None;
    }
    let Some(query) = net.queries.first().cloned() else {
        session.report([Diagnostic::error("E0605", "the network has no query")]);
        return None;
    };
    let lowering = args.lowering.options();
    let inputs = super::controller::Inputs {
        net,
        query: &query,
        plan,
        domain,
        lowering: &lowering,
        resolution: args.resolution,
        limits: &args.limits,
    };
    let mut ready = match super::controller::from_file(&inputs, path, session) {
        Ok(r) => r,
        Err(code) => return code,
    };
    if args.controller == ControllerArg::Stnu && ready.kind != "stnu" {
        session.report([Diagnostic::error(
            "E1016",
            "`--controller stnu` runs the STNU dispatcher, and the file holds a zone strategy",
        )
        .help("drop `--controller stnu`: the file's content says which controller runs")]);
        return None;
    }
    let sim = SimOptions { runs: args.runs, seed: args.seed, nature: args.nature.mode() };
    match simulate::simulate(&mut *ready.controller, &ready.model, &sim) {
        Ok(report) => {
            print_report(args, &ready.model, &report, None);
            draw(args, plan, domain, &ready.model, &report, session);
            None
        }
        Err(d) => internal(session, d),
    }
}

/// Runs the zone strategy `strategy` of `query` on `net` against nature.
#[allow(clippy::too_many_arguments)]
fn run_zones(
    args: &Args,
    net: &crate::ta::Network,
    query: &crate::ta::Query,
    strategy: crate::solver::strategy::Strategy,
    plan: &crate::ir::Plan,
    domain: Option<&crate::ir::Domain>,
    bound: Option<i64>,
    session: &mut Session,
) -> Option<ExitCode> {
    let (model, ctl) =
        match crate::exec::zone_controller(net, query, strategy, plan, domain, args.resolution) {
            Ok(x) => x,
            Err(d) if d.code == "E1002" => {
                session.report([d]);
                return None;
            }
            Err(d) => return internal(session, d),
        };
    let sim = SimOptions { runs: args.runs, seed: args.seed, nature: args.nature.mode() };
    match simulate::simulate(ctl, &model, &sim) {
        Ok(report) => {
            print_report(args, &model, &report, bound);
            draw(args, plan, domain, &model, &report, session);
            None
        }
        Err(d) => internal(session, d),
    }
}

/// `--controller stnu`: the dispatcher of the plan's STNU.
fn run_dispatcher(
    args: &Args,
    plan: &crate::ir::Plan,
    domain: Option<&crate::ir::Domain>,
    session: &mut Session,
) -> Option<ExitCode> {
    use crate::exec::dispatch::{Stnu, stnu_controller};
    let Some(domain) = domain else {
        session.report([Diagnostic::error("E1002", "the STNU dispatcher needs the plan's domain")]);
        return None;
    };
    if args.objective == super::args::ObjectiveArg::Time {
        session.report([Diagnostic::error(
            "E1008",
            "`--objective time` runs a time-optimal zone strategy; the STNU dispatcher has none",
        )
        .help("use `--controller zones` with `--objective time`")]);
        return None;
    }
    let (ctl, controllable) =
        match stnu_controller(plan, domain, &args.lowering.options(), args.resolution) {
            Stnu::Controller(c, k) => (c, k),
            Stnu::NotControllable(d) => {
                session.report([d]);
                return None;
            }
            Stnu::NotStnu(reasons) => {
                session.report(reasons);
                return None;
            }
        };
    let model = crate::exec::plan_model(plan, Some(domain), &controllable, args.resolution);
    let sim = SimOptions { runs: args.runs, seed: args.seed, nature: args.nature.mode() };
    match simulate::simulate(ctl, &model, &sim) {
        Ok(report) => {
            print_report(args, &model, &report, None);
            draw(args, plan, Some(domain), &model, &report, session);
            None
        }
        Err(d) => internal(session, d),
    }
}

/// `--gantt`: the plan with the runs' ends.
fn draw(
    args: &Args,
    plan: &crate::ir::Plan,
    domain: Option<&crate::ir::Domain>,
    model: &PlanModel,
    report: &Report,
    session: &mut Session,
) {
    // the model's tokens may be more than the plan's, in another order (gaps made
    // explicit, resource tokens on timelines of their own): drawn as the plan's
    let of_plan = model.plan_tokens(plan);
    let mut nature = vec![false; plan.token_count()];
    for (t, g) in model.tokens.iter().zip(&of_plan) {
        if let Some(g) = *g {
            nature[g] = !t.controllable;
        }
    }
    let end = |e: &crate::exec::Event| Some((of_plan[e.token]?, model.units(e.time)));
    let runs = report.runs.iter().map(|r| r.trace.iter().filter_map(end).collect()).collect();
    args.gantt.write(session, plan, domain, nature, runs, &args.files);
}

fn internal(session: &mut Session, d: Diagnostic) -> Option<ExitCode> {
    let code3 = matches!(d.code.as_str(), "E0606" | "E1003" | "E1004" | "E1007");
    session.report([d]);
    code3.then(|| {
        session.flush();
        ExitCode::from(3)
    })
}

/// Prints the runs; `bound` is the time-optimal controller's worst-case time to the goal.
fn print_report(args: &Args, model: &PlanModel, report: &Report, bound: Option<i64>) {
    let trace = |r: &simulate::Run| -> Vec<TraceEvent> {
        r.trace
            .iter()
            .map(|e| TraceEvent {
                time: model.units(e.time),
                token: model.tokens[e.token].name.clone(),
                by: e.by,
            })
            .collect()
    };
    match args.format {
        super::args::Format::Json => {
            let runs = report
                .runs
                .iter()
                .map(|r| RunOutput { completion: r.completion, trace: trace(r) })
                .collect();
            let v = SimulateOutput {
                nature: args.nature.mode(),
                seed: args.seed,
                resolution: args.resolution,
                time_bound: bound,
                runs,
                summary: report.summary.clone(),
            };
            outln!("{}", serde_json::to_string(&v).unwrap_or_default());
        }
        super::args::Format::Human => {
            for (i, r) in report.runs.iter().enumerate() {
                outln!("run {}: completed at {}", i + 1, r.completion);
                if args.trace {
                    let events: Vec<String> = r
                        .trace
                        .iter()
                        .map(|e| {
                            let who = if e.by == Who::Nature { " (nature)" } else { "" };
                            format!("{} {}{who}", model.units(e.time), model.tokens[e.token].name)
                        })
                        .collect();
                    outln!("  {}", events.join(", "));
                }
            }
            if let Some(b) = bound {
                outln!("time-optimal controller: worst-case time to the goal {b}");
            }
            let s = &report.summary;
            outln!(
                "{} runs, every constraint met: completion mean {:.2}, standard deviation {:.2}, min {}, max {}",
                s.runs,
                s.mean,
                s.std_dev,
                s.min,
                s.max
            );
        }
    }
}
