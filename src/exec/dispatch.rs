//! The STNU dispatcher (`stnu::Dispatcher`, the controller of a plan that is a
//! dynamically controllable STNU) as an executive's [`Controller`]: token ends are
//! the STNU's points (the plan's temporal network's), ticks are its time unit (the
//! dispatchable network's weights are scaled by the ticks per unit).

use super::controller::{Controller, Next, Step, Tick, TokenId};
use crate::diagnostic::Diagnostic;
use crate::ir::stn::Stn;
use crate::ir::{Domain, Plan};
use crate::stnu::{self, Dispatchable, Dispatcher, Event, Point};

/// The dispatcher of a plan's STNU, driven by token ends.
pub struct StnuController {
    start: Dispatcher,
    d: Dispatcher,
    token_of_point: Vec<Option<TokenId>>,
    point_of_token: Vec<Point>,
    /// Points executed by the dispatcher during an observation, reported at the next decision.
    pending: Vec<Point>,
}

/// What [`stnu_controller`] found (made once per command: its size does not matter).
#[allow(clippy::large_enum_variant)]
pub enum Stnu {
    /// The controller, and whether each token's end is the controller's (the tokens of
    /// [`super::model_plan`]).
    Controller(StnuController, Vec<bool>),
    /// The plan is an STNU that is not dynamically controllable (E1001).
    NotControllable(Diagnostic),
    /// The plan is not an STNU: the reasons (E0701).
    NotStnu(Vec<Diagnostic>),
}

/// The dispatcher of `plan` over `domain`, with `ticks_per_unit` ticks per time unit.
pub fn stnu_controller(
    plan: &Plan,
    domain: &Domain,
    opts: &crate::ta::lower::Options,
    ticks_per_unit: i64,
) -> Stnu {
    // the dispatcher knows nothing of resources: a plan whose precedences do not keep
    // them within bounds is the zones' (the resource observer)
    let resolved = crate::plan::resolve_with(plan, domain, &opts.uncontrollable).0;
    let unsafe_profile = crate::plan::unsafe_profile(plan, domain, resolved.as_ref());
    if !unsafe_profile.is_empty() {
        return Stnu::NotStnu(unsafe_profile);
    }
    if let Some(d) = own_resource_token(plan) {
        return Stnu::NotStnu(vec![d]);
    }
    let rec = match stnu::recognise(domain, plan, opts) {
        Ok(r) => r,
        Err(reasons) => return Stnu::NotStnu(reasons),
    };
    let dispatchable = match stnu::check(&rec.network) {
        stnu::Check::Controllable(d) => d,
        stnu::Check::NotControllable(_) => {
            return Stnu::NotControllable(Diagnostic::error(
                "E1001",
                format!("the plan `{}` is not dynamically controllable: there is no dispatcher to run", plan.name),
            )
            .help("`tgac solve --algorithm stnu` shows the negative cycle on the plan's tokens"));
        }
    };
    match StnuController::new(plan, &dispatchable, &rec.network.points, ticks_per_unit) {
        Ok((ctl, controllable)) => Stnu::Controller(ctl, controllable),
        Err(d) => Stnu::NotStnu(vec![d]),
    }
}

/// E1009 on the first resource token that equals no state variable's token: its start
/// and end are its own, which the dispatcher does not run (the zones' controller does).
fn own_resource_token(plan: &Plan) -> Option<Diagnostic> {
    let twins = crate::plan::resource_twins(plan);
    let (_, tok) = plan.resource_tokens().zip(twins).find(|(_, t)| t.is_none())?.0;
    let d = Diagnostic::error(
        "E1009",
        format!("the STNU dispatcher does not run the resource token {}", tok.id),
    )
    .note("it equals no state variable's token: its start and its end are its own")
    .help("run the zones' controller (`--controller zones`, the default for such a plan)");
    Some(match tok.origin.span {
        Some(span) => d.at(span, "a resource token of its own"),
        None => d,
    })
}

impl StnuController {
    /// The dispatcher of `dispatchable` (weights in time units), whose points are
    /// named `names` as the plan's temporal network names them (`Z`, `end of TOKEN`,
    /// ...), and whether each token's end is the controller's (of the tokens of the
    /// executive's model, [`super::model_plan`]; nature's are the ends of the
    /// contingent links). E1013 when the points are not the plan's.
    pub fn new(
        plan: &Plan,
        dispatchable: &Dispatchable,
        names: &[String],
        ticks_per_unit: i64,
    ) -> Result<(StnuController, Vec<bool>), Diagnostic> {
        let stn = Stn::from_plan(plan, None, None);
        let fits = names.len() == stn.points.len()
            && names.len() == dispatchable.points
            && names.iter().zip(&stn.points).skip(1).all(|(a, b)| a == b);
        if !fits {
            return Err(Diagnostic::error(
                "E1013",
                format!(
                    "the dispatcher's {} points are not the {} time points of plan `{}`",
                    names.len(),
                    stn.points.len(),
                    plan.name
                ),
            )
            .help("the controller was written for another plan: solve this one again"));
        }
        let scaled = scale(dispatchable, ticks_per_unit);
        let point_of_token = model_points(plan, &stn);
        let n = point_of_token.len();
        let mut token_of_point = vec![None; scaled.points];
        for (g, &p) in point_of_token.iter().enumerate() {
            if let Some(slot) = token_of_point.get_mut(p) {
                *slot = Some(g);
            }
        }
        let mut controllable = vec![true; n];
        for l in &scaled.links {
            if let Some(Some(g)) = token_of_point.get(l.1) {
                controllable[*g] = false;
            }
        }
        let start = Dispatcher::new(&scaled);
        let ctl = StnuController {
            d: start.clone(),
            start,
            token_of_point,
            point_of_token,
            pending: Vec::new(),
        };
        Ok((ctl, controllable))
    }
}

/// The point of the plan's temporal network `stn` that ends each token of the
/// executive's model of `plan` ([`super::model_plan`]): a token's end, and for an
/// unallocated interval the model makes a token, the free start of the token after it.
fn model_points(plan: &Plan, stn: &Stn) -> Vec<Point> {
    let model = super::model_plan(plan);
    let mut out = Vec::new();
    for (tl, t) in model.timelines.iter().enumerate() {
        let own = &plan.timelines[tl].tokens;
        let mut k = 0;
        for tok in &t.tokens {
            let g = plan.token_index(tl, k);
            if own.get(k).is_some_and(|o| o.id == tok.id) {
                out.push(stn.end(g));
                k += 1;
            } else {
                out.push(stn.start(g));
            }
        }
    }
    out
}

/// The network with every weight in ticks.
fn scale(d: &Dispatchable, s: i64) -> Dispatchable {
    let mut out = d.clone();
    out.links.iter_mut().for_each(|l| (l.2, l.3) = (l.2 * s, l.3 * s));
    out.edges.iter_mut().for_each(|e| e.2 *= s);
    out.waits.iter_mut().for_each(|w| w.delay *= s);
    out
}

impl StnuController {
    fn tokens(&self, points: &[Point]) -> Vec<TokenId> {
        points.iter().filter_map(|&p| self.token_of_point.get(p).copied().flatten()).collect()
    }
}

impl Controller for StnuController {
    fn reset(&mut self) {
        self.d = self.start.clone();
        self.pending.clear();
    }

    fn observe(&mut self, now: Tick, token: TokenId) -> Result<(), Diagnostic> {
        let point = self.point_of_token[token];
        match self.d.step(Event::Observe { point, time: now }) {
            Ok(executed) => {
                self.pending.extend_from_slice(executed);
                Ok(())
            }
            Err(v) => Err(Diagnostic::error(
                "E1005",
                format!("the dispatcher refuses the event: {}", v.message),
            )),
        }
    }

    fn decide(&mut self, now: Tick) -> Result<Step, Diagnostic> {
        let executed = match self.d.step(Event::Tick { time: now }) {
            Ok(e) => e.to_vec(),
            Err(v) => {
                return Err(Diagnostic::error(
                    "E1003",
                    format!("internal error: the dispatcher missed a deadline: {}", v.message),
                ));
            }
        };
        let mut points = std::mem::take(&mut self.pending);
        points.extend(executed);
        let ended = self.tokens(&points);
        let next = if self.d.finished() {
            Next::Done
        } else {
            self.d.next_time().map_or(Next::Event, Next::At)
        };
        Ok(Step { ended, next })
    }
}
