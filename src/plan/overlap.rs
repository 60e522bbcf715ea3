//! Forced overlaps (E0331): two tokens of one timeline that the plan's own constraints
//! make overlap, so that no order of the timeline's tokens can hold. Found when the
//! temporal network is inconsistent: with the order between the timeline's unjoined
//! runs of tokens left out the network is consistent, yet for two tokens of different
//! runs neither "the first ends before the second starts" nor the converse can be
//! added.

use crate::diagnostic::Diagnostic;
use crate::ir::stn::{NegativeCycle, Stn, token_name};
use crate::ir::{Interval, Plan};
use crate::source::Origin;

/// The E0331 diagnostic of the first timeline of `plan` (whose network is `stn`)
/// whose tokens must overlap, if any.
pub fn forced_overlap(plan: &Plan, stn: &Stn) -> Option<Diagnostic> {
    (0..plan.timelines.len()).find_map(|tl| timeline_overlap(plan, stn, tl))
}

/// The maximal runs of joined tokens of timeline `tl` (global indices).
fn runs(plan: &Plan, tl: usize) -> Vec<Vec<usize>> {
    let mut runs: Vec<Vec<usize>> = Vec::new();
    for (k, t) in plan.timelines[tl].tokens.iter().enumerate() {
        let g = plan.token_index(tl, k);
        match runs.last_mut() {
            Some(run) if t.joined => run.push(g),
            _ => runs.push(vec![g]),
        }
    }
    runs
}

fn timeline_overlap(plan: &Plan, stn: &Stn, tl: usize) -> Option<Diagnostic> {
    let runs = runs(plan, tl);
    if runs.len() < 2 {
        return None;
    }
    let mut relaxed = stn.clone();
    let first = plan.token_index(tl, 0);
    relaxed.constraints.retain(|c| {
        !c.gap.is_some_and(|g| g != first && plan.token_at(g).is_some_and(|(t, _)| t == tl))
    });
    relaxed.propagate().ok()?;
    for i in 0..runs.len() {
        for j in i + 1..runs.len() {
            let (a, b) = (&runs[i], &runs[j]);
            let last = |r: &Vec<usize>| *r.last().expect("non-empty");
            let Err(ab) = before(plan, &relaxed, last(a), b[0]) else { continue };
            let Err(ba) = before(plan, &relaxed, last(b), a[0]) else { continue };
            let pair = a.iter().flat_map(|&x| b.iter().map(move |&y| (x, y))).find_map(|(x, y)| {
                let xy = before(plan, &relaxed, x, y).err()?;
                let yx = before(plan, &relaxed, y, x).err()?;
                Some((x, y, xy, yx))
            });
            let (x, y, xy, yx) = match pair {
                Some((x, y, xy, yx)) => (vec![x], vec![y], xy, yx),
                None => (a.clone(), b.clone(), ab, ba),
            };
            return Some(diagnostic(plan, tl, (&x, &y), &xy, &yx));
        }
    }
    None
}

/// The network with "token `x` ends before token `y` starts" added, if inconsistent.
fn before(plan: &Plan, stn: &Stn, x: usize, y: usize) -> Result<(), (Stn, NegativeCycle)> {
    let mut tried = stn.clone();
    let what = format!("{} before {}", token_name(plan, x), token_name(plan, y));
    tried.require(
        stn.end(x),
        stn.start(y),
        Interval::ANY_NONNEG,
        Origin { span: None, what: format!("the order tried ({what})") },
        None,
    );
    match tried.propagate() {
        Ok(_) => Ok(()),
        Err(cycle) => Err((tried, cycle)),
    }
}

fn diagnostic(
    plan: &Plan,
    tl: usize,
    (x, y): (&[usize], &[usize]),
    xy: &(Stn, NegativeCycle),
    yx: &(Stn, NegativeCycle),
) -> Diagnostic {
    let (nx, ny) = (run_name(plan, x), run_name(plan, y));
    let name = &plan.timelines[tl].name;
    let span =
        |g: usize| plan.token_at(g).and_then(|(t, k)| plan.timelines[t].tokens[k].origin.span);
    let mut d = Diagnostic::error(
        "E0331",
        format!(
            "{nx} and {ny} must overlap on `{name}`: no order of the timeline's tokens can hold"
        ),
    );
    let mut labelled = Vec::new();
    for (g, n) in [(x[0], &nx), (y[0], &ny)] {
        if let Some(s) = span(g) {
            d = if labelled.is_empty() { d.at(s, n.clone()) } else { d.also(s, n.clone()) };
            labelled.push(s);
        }
    }
    for (stn, cycle) in [xy, yx] {
        for (s, text) in cycle.labels(stn) {
            if let Some(s) = s.filter(|s| !labelled.contains(s)) {
                d = d.also(s, text);
                labelled.push(s);
            }
        }
    }
    let fails = |(stn, cycle): &(Stn, NegativeCycle), a: &str, b: &str| {
        format!("{a} cannot end before {b} starts: {}", cycle.chain(stn))
    };
    d.note(fails(xy, &nx, &ny))
        .note(fails(yx, &ny, &nx))
        .note(format!(
            "a timeline holds one token at a time, and the relations labelled above force \
             these two to share time, whatever the order of `{name}`'s tokens"
        ))
        .help("the plan is malformed: drop or correct one of these relations")
}

/// "`pm 1`", or "the chain `pm 16` … `pm 15`" for a run of joined tokens.
fn run_name(plan: &Plan, run: &[usize]) -> String {
    match run {
        [one] => format!("`{}`", token_name(plan, *one)),
        [first, .., last] => {
            format!("the chain `{}` … `{}`", token_name(plan, *first), token_name(plan, *last))
        }
        [] => String::new(),
    }
}
