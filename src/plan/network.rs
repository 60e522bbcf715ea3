//! The temporal network of a plan ([`Stn::from_plan`]): the plan stage builds it from
//! the IR plan and, when the plan was checked against its domain, the mapping
//! ([`ResolvedPlan`]) that gives nature's tokens their value's duration. `ir::stn`
//! holds the network and its propagation and knows nothing of this stage.

use super::ResolvedPlan;
use crate::ir::stn::{PointId, Stn, point_name, token_name};
use crate::ir::{Domain, Interval, Plan};
use crate::source::Origin;

impl Stn {
    /// The network of `plan`. With `resolved` and `domain`, uncontrollable tokens get
    /// their value's duration as contingent bound and controllability is the
    /// resolved one; without, the plan's own bounds and tags (observed timelines
    /// uncontrollable) are used. A token the plan does not join to the one before it
    /// gets a start point of its own, after that end (time 0 for a first token).
    pub fn from_plan(plan: &Plan, resolved: Option<&ResolvedPlan>, domain: Option<&Domain>) -> Stn {
        let mut stn = Stn::new();
        for (i, tl) in plan.timelines.iter().enumerate() {
            let mut prev = Stn::ZERO;
            for (k, tok) in tl.tokens.iter().enumerate() {
                let g = plan.token_index(i, k);
                let controllable = match resolved {
                    Some(r) => r.controllable[g],
                    None => tok.controllable.unwrap_or(true) && !tl.external,
                };
                let contingent = (!controllable).then(|| {
                    resolved
                        .zip(domain)
                        .and_then(|(r, d)| super::value_bound(d, r, g))
                        .unwrap_or(tok.duration)
                });
                let start = if tok.joined { prev } else { free_start(&mut stn, plan, g, prev) };
                prev = stn.add_token(plan, g, start, contingent);
            }
            if prev != Stn::ZERO {
                let origin =
                    Origin { span: plan.origin.span, what: format!("horizon {}", plan.horizon) };
                stn.require(Stn::ZERO, prev, Interval::new(0, Some(plan.horizon)), origin, None);
            }
        }
        stn.add_relations(plan);
        stn.add_resources(plan);
        stn
    }

    /// The resource tokens of `plan` (after the state variables' tokens, in global
    /// order): a start of its own after time 0, an end within its bound and the
    /// horizon, its duration, all requirements; then the resource relations.
    fn add_resources(&mut self, plan: &Plan) {
        for (r, tl) in plan.resources.iter().enumerate() {
            for (k, tok) in tl.tokens.iter().enumerate() {
                let g = plan.resource_token_index(r, k);
                let name = token_name(plan, g);
                let origin = |what: String| Origin { span: tok.origin.span, what };
                let start = self.add_point(format!("start of {name}"));
                let end = self.add_point(format!("end of {name}"));
                self.add_token_points(start, end);
                let within = Interval::new(0, Some(plan.horizon));
                self.require(Stn::ZERO, start, within, origin(format!("start of {name}")), None);
                self.require(Stn::ZERO, end, tok.end, origin(format!("end of {name}")), None);
                self.require(
                    Stn::ZERO,
                    end,
                    within,
                    origin(format!("horizon {}", plan.horizon)),
                    None,
                );
                self.require(
                    start,
                    end,
                    tok.duration,
                    origin(format!("duration of {name}")),
                    Some(g),
                );
            }
        }
        for r in &plan.resource_relations {
            for c in &r.constraints {
                let (Some(from), Some(to)) = (self.point(c.from), self.point(c.to)) else {
                    continue;
                };
                self.require(from, to, c.bounds, r.origin.clone(), None);
                let last = self.constraints.last_mut().expect("just pushed");
                last.names = (point_name(plan, c.from), point_name(plan, c.to));
            }
        }
    }
}

/// The start point of token `g`, which the plan does not join to `prev` (the end of
/// the token before it, or time 0): `start − prev ≥ 0`, an unallocated interval
/// of any length between.
fn free_start(stn: &mut Stn, plan: &Plan, g: usize, prev: PointId) -> PointId {
    let (tl, k) = plan.token_at(g).expect("a token of the plan");
    let name = token_name(plan, g);
    let start = stn.add_point(format!("start of {name}"));
    let origin = Origin {
        span: plan.timelines[tl].tokens[k].origin.span,
        what: format!("order of `{}`", plan.timelines[tl].name),
    };
    stn.require(prev, start, Interval::ANY_NONNEG, origin, None);
    stn.constraints.last_mut().expect("just pushed").gap = Some(g);
    start
}
