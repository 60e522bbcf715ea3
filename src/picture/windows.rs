//! The time windows a Gantt chart draws for each token, in plan units: the end
//! window the plan writes (for an observed token, the time it holds its value), the
//! window the plan's temporal network tightens it to, and the earliest start.

use crate::ir::stn::{Stn, Tightened};
use crate::ir::{Interval, Plan};

/// One token's windows; `None` upper bounds are open (up to the horizon).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TokenTimes {
    /// The earliest start.
    pub start: f64,
    /// The window as the plan writes it: the end window, or for an observed token
    /// from its start to its end.
    pub own: (f64, Option<f64>),
    /// The end window tightened by the temporal network, when it is consistent and
    /// the tightening narrows the plan's own window.
    pub tightened: Option<(f64, Option<f64>)>,
}

/// The windows of every token of `plan` (global token order).
pub fn token_times(plan: &Plan) -> Vec<TokenTimes> {
    let tightened: Option<Tightened> = Stn::from_plan(plan, None, None).propagate().ok();
    let mut out = Vec::new();
    for (i, tl) in plan.timelines.iter().enumerate() {
        let mut prev_end = Interval::exactly(0);
        for (k, t) in tl.tokens.iter().enumerate() {
            let g = plan.token_index(i, k);
            let start = match &tightened {
                Some(tt) => tt.start[g],
                None if t.joined => prev_end,
                None => Interval::new(t.end.lb - t.duration.ub.unwrap_or(t.end.lb), t.end.ub),
            };
            let own = if tl.external {
                (start.lb.max(0) as f64, t.end.ub.map(|u| u as f64))
            } else {
                (t.end.lb as f64, t.end.ub.map(|u| u as f64))
            };
            let narrowed = tightened.as_ref().map(|tt| tt.end[g]).filter(|e| *e != t.end);
            let tightened =
                narrowed.filter(|_| !tl.external).map(|e| (e.lb as f64, e.ub.map(|u| u as f64)));
            out.push(TokenTimes { start: start.lb.max(0) as f64, own, tightened });
            prev_end = t.end;
        }
    }
    out
}

/// The time axis's extent: a tenth past the latest bounded time of a window or a
/// run before the horizon, or the horizon when nothing ends before it. A plan planned
/// against a long horizon then is not squashed into its first tenth; a window open up
/// to the horizon is drawn to the edge of the chart.
pub fn x_extent(horizon: i64, times: &[TokenTimes], runs: &[Vec<(usize, f64)>]) -> f64 {
    let h = horizon.max(1) as f64;
    let windows = times.iter().flat_map(|t| {
        let (a, b) = t.own;
        let (c, d) = t.tightened.unwrap_or(t.own);
        [Some(t.start), Some(a), b, Some(c), d].into_iter().flatten()
    });
    let runs = runs.iter().flatten().map(|&(_, t)| t);
    let last = windows.chain(runs).filter(|&t| t < h).fold(0f64, f64::max);
    if last > 0.0 { (last + last / 10.0).ceil().min(h) } else { h }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn times(own: (f64, Option<f64>)) -> TokenTimes {
        TokenTimes { start: 0.0, own, tightened: None }
    }

    #[test]
    fn the_time_axis_stops_after_the_last_bounded_end() {
        let ts = [times((10.0, Some(20.0))), times((30.0, None))];
        assert_eq!(x_extent(1000, &ts, &[]), 33.0);
        assert_eq!(x_extent(1000, &ts, &[vec![(1, 50.0)]]), 55.0);
        assert_eq!(x_extent(1000, &[], &[]), 1000.0);
    }
}
