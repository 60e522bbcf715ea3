//! The controller a command runs (`simulate`, `execute`): read from the file
//! `solve --strategy FILE` wrote — a zone strategy (UPPAAL-TIGA text or JSON) or the
//! STNU dispatcher (its text or JSON), told apart by the content — after checking
//! the file's fingerprint against the plan and domain given (E1020; W1020 when it
//! has none); or solved now, as `solve` would (the dispatcher for a plan that is a
//! dynamically controllable STNU, else the zone strategy).

use super::session::Session;
use crate::diagnostic::Diagnostic;
use crate::exec::dispatch::{Stnu, StnuController, stnu_controller};
use crate::exec::fingerprint::Fingerprint;
use crate::exec::{Controller, PlanModel};
use crate::ir::{Domain, Plan};
use crate::solver::check::Stopped;
use crate::solver::{self, Decision, Verdict};
use crate::ta::{Network, Query};
use std::path::Path;
use std::process::ExitCode;

/// A controller ready to run, with the plan's model at its resolution.
pub struct Ready<'n> {
    pub model: PlanModel,
    pub controller: Box<dyn Controller + 'n>,
    /// `zones` or `stnu`.
    pub kind: &'static str,
}

/// What the caller gives: the plan lowered, its domain, the resolution, the limits.
pub struct Inputs<'a> {
    pub net: &'a Network,
    pub query: &'a Query,
    pub plan: &'a Plan,
    pub domain: Option<&'a Domain>,
    pub lowering: &'a crate::ta::lower::Options,
    pub resolution: i64,
    pub limits: &'a super::limits::LimitArgs,
}

/// `Err(exit status override)` once the reason is reported.
pub type Failed = Option<ExitCode>;

/// The controller stored in `path`, checked to belong to the inputs; a zone strategy
/// is checked in closed loop (E1014) within the limits.
pub fn from_file<'a>(
    inputs: &Inputs<'a>,
    path: &Path,
    session: &mut Session,
) -> Result<Ready<'a>, Failed> {
    let file = super::io::read_source(session, path).ok_or(None)?;
    let text = session.sources.get(file).text.clone();
    match Fingerprint::of(inputs.plan, inputs.domain).check(file, &text) {
        Ok(warning) => session.report(warning),
        Err(d) => {
            session.report([d]);
            return Err(None);
        }
    }
    if crate::exec::dispatcher_file::is_dispatcher(&text) {
        let (d, names) = crate::exec::dispatcher_file::read(file, &text).map_err(|d| {
            session.report([d]);
            None
        })?;
        if let Some(domain) = inputs.domain
            && let Ok(rec) = crate::stnu::recognise(domain, inputs.plan, inputs.lowering)
            && let Err(why) = crate::exec::dispatcher_file::fits(&d, &rec.network)
        {
            session.report([Diagnostic::error(
                "E1013",
                format!(
                    "the dispatcher of the file does not fit plan `{}`: {why}",
                    inputs.plan.name
                ),
            )
            .at(crate::source::Span::new(file, 0, 0), "this controller")
            .help("the file was written for another plan or domain, or edited: solve again")]);
            return Err(None);
        }
        let (ctl, controllable) = StnuController::new(inputs.plan, &d, &names, inputs.resolution)
            .map_err(|d| {
            session.report([d]);
            None
        })?;
        return Ok(dispatcher(inputs, ctl, &controllable));
    }
    let opts = inputs.limits.options(super::args::AlgorithmArg::Auto.algorithm());
    let budget = solver::check::Budget::left(&opts, std::time::Duration::ZERO);
    let strategy =
        crate::exec::strategy_file::read_checked(file, &text, inputs.net, inputs.query, budget)
            .map_err(|stop| {
                let code = matches!(stop, Stopped::Limit(_)).then(|| ExitCode::from(3));
                session.report([stop.into_diagnostic()]);
                code
            })?;
    zones(inputs, strategy, session)
}

/// The controller solved now: the STNU dispatcher when the plan is a dynamically
/// controllable STNU, else the zone strategy of the plan's game (E1001 when it is
/// lost; a limit reached is E0612-E0614, exit status 3).
pub fn solved<'a>(inputs: &Inputs<'a>, session: &mut Session) -> Result<Ready<'a>, Failed> {
    if let Some(domain) = inputs.domain {
        match stnu_controller(inputs.plan, domain, inputs.lowering, inputs.resolution) {
            Stnu::Controller(ctl, controllable) => {
                return Ok(dispatcher(inputs, ctl, &controllable));
            }
            Stnu::NotControllable(d) => {
                session.report([d]);
                return Err(None);
            }
            Stnu::NotStnu(_) => {}
        }
    }
    let mut opts = inputs.limits.options(super::args::AlgorithmArg::Auto.algorithm());
    let strategy = match solver::decide(inputs.net, inputs.query, &mut opts, true) {
        Err(d) => {
            session.report([d]);
            return Err(Some(ExitCode::from(3)));
        }
        Ok(Decision::Unknown { limit, stats }) => {
            session.report([solver::limit_diagnostic(&limit, &stats)
                .note("the solve stopped without a verdict: there is no controller to run")]);
            return Err(Some(ExitCode::from(3)));
        }
        Ok(Decision::Decided { verdict: Verdict::NotControllable, .. }) => {
            session.report([not_controllable(inputs.plan)]);
            return Err(None);
        }
        Ok(Decision::Decided { evidence, .. }) => match evidence {
            Some(ev) => ev.strategy,
            None => return Err(None),
        },
    };
    zones(inputs, strategy, session)
}

/// E1001 on `plan`.
pub fn not_controllable(plan: &Plan) -> Diagnostic {
    let mut d = Diagnostic::error(
        "E1001",
        format!("the plan `{}` is not controllable: there is no controller to run", plan.name),
    )
    .help("`tgac solve --explain` prints nature's counter-play on the plan's tokens");
    if let Some(span) = plan.origin.span {
        d = d.at(span, "this plan");
    }
    d
}

fn dispatcher<'a>(inputs: &Inputs<'a>, ctl: StnuController, controllable: &[bool]) -> Ready<'a> {
    let model =
        crate::exec::plan_model(inputs.plan, inputs.domain, controllable, inputs.resolution);
    Ready { model, controller: Box::new(ctl), kind: "stnu" }
}

fn zones<'a>(
    inputs: &Inputs<'a>,
    strategy: crate::solver::strategy::Strategy,
    session: &mut Session,
) -> Result<Ready<'a>, Failed> {
    let made = crate::exec::zone_controller(
        inputs.net,
        inputs.query,
        strategy,
        inputs.plan,
        inputs.domain,
        inputs.resolution,
    );
    match made {
        Ok((model, ctl)) => Ok(Ready { model, controller: Box::new(ctl), kind: "zones" }),
        Err(d) => {
            let internal = d.code != "E1002";
            session.report([d]);
            Err(internal.then(|| ExitCode::from(3)))
        }
    }
}
