//! The planner: a domain and a problem in, a flexible plan ([`ir::Plan`]) out, with
//! statistics and diagnostics. A timeline-based planner in the style of
//! APSI-TRF/PLATINUm: partial-plan refinement ([`search`]) over an incremental
//! simple temporal network ([`stn`]) and a parameter store ([`params`]), with
//! complete depth-first backtracking. Plans that nature could break are rejected
//! by the exact controllability check of [`controllability`] until one holds (or
//! the first consistent plan is taken with [`Options::accept_uncontrollable`]); a
//! second, bounded search that ranks resolvers by the slack they leave nature then
//! looks for a controllable plan with more of it (`Search::more_slack`).

pub mod bounds;
mod children;
mod chunks;
mod codes;
pub mod controllability;
mod diagnosis;
mod facts;
pub mod model;
mod output;
pub mod params;
mod probe;
pub mod search;
pub mod stn;

use crate::diagnostic::{Diagnostic, Severity};
use crate::ir;
use children::{Frame, Rank};
pub use codes::CODES;
use controllability::Controllability;
pub use model::Model;
use search::{Choice, Flaw, Node};
use serde::Serialize;
use std::time::{Duration, Instant};

#[derive(Default)]
pub struct Options<'a> {
    /// Values whose ends nature decides (as `--uncontrollable` takes them).
    pub uncontrollable: Vec<String>,
    pub timeout: Option<Duration>,
    /// Stop after this many search nodes (partial plans).
    pub max_nodes: Option<u64>,
    /// Stop when the resident memory of the process exceeds this many bytes.
    pub max_memory: Option<u64>,
    /// Break ties between resolvers pseudo-randomly with this seed.
    pub seed: Option<u64>,
    /// Take the first consistent plan, controllable or not.
    pub accept_uncontrollable: bool,
    /// Keep the first plan found: no second search for one with more slack for nature.
    pub no_slack_search: bool,
    /// Name of the plan written.
    pub name: String,
    pub progress: Option<&'a mut dyn FnMut(&Stats)>,
}

#[derive(Clone, Debug, Default, Serialize, schemars::JsonSchema)]
pub struct Stats {
    /// Partial plans made (resolvers applied).
    pub nodes: u64,
    /// Resolvers pruned by an inconsistency.
    pub pruned: u64,
    /// Flaws left with no consistent resolver (dead ends).
    pub dead_ends: u64,
    /// Complete plans found.
    pub plans: u64,
    /// Complete plans rejected as not dynamically controllable.
    pub rejected: u64,
    /// Controllability checks and the time they took.
    pub dc_checks: u64,
    pub dc_seconds: f64,
    /// Bound tightenings of the temporal network.
    pub propagations: u64,
    /// Needless tokens of the plan returned (`output::detours`: a move to where the
    /// robot already is); least commitment keeps it at 0 on the GOAC grid.
    pub detours: u64,
    /// The room the plan returned leaves for nature ([`Node::worst_case_slack`]): the
    /// sum of the widths of its tokens' end windows with nature at its longest.
    pub slack: i64,
    /// Partial plans of the second search, for more slack (see [`plan`]).
    pub slack_nodes: u64,
    /// Slack gained by it: the plan it found less the first one, 0 when the first is kept.
    pub slack_gained: i64,
    /// Where the time went: applying resolvers to partial plans (copies, propagation,
    /// the lower bound's check), and the second search, for slack, as a whole.
    pub apply_seconds: f64,
    pub slack_seconds: f64,
    pub seconds: f64,
}

/// Whether the plan is known to be dynamically controllable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Executable {
    Controllable,
    /// Taken with `--accept-uncontrollable` without (or despite) the check.
    NotChecked,
    NotControllable,
}

pub struct Planned {
    pub plan: ir::Plan,
    pub executable: Executable,
}

pub struct Outcome {
    pub plan: Option<Planned>,
    pub stats: Stats,
    pub diagnostics: Vec<Diagnostic>,
}

/// Plans `model` (see the module documentation).
pub fn plan(model: &Model, opts: &mut Options) -> Outcome {
    let started = Instant::now();
    let base = model;
    let mut with_nature;
    let model = if opts.accept_uncontrollable {
        model
    } else {
        with_nature = model.clone();
        with_nature.set_nature(&opts.uncontrollable);
        &with_nature
    };
    let mut diags = model.warnings.clone();
    let mut stats = Stats::default();
    diags.extend(prechecks(model));
    diags.extend(facts::narrowed_nature(model));
    if crate::diagnostic::has_errors(&diags) {
        return Outcome { plan: None, stats, diagnostics: diags };
    }
    let root = match initial(model, &mut diags) {
        Some(n) => n,
        None => return Outcome { plan: None, stats, diagnostics: diags },
    };
    let (bounds, refuted) = bounds::Bounds::new(model, &root);
    if let Some(d) = refuted {
        diags.push(d);
        stats.seconds = started.elapsed().as_secs_f64();
        return Outcome { plan: None, stats, diagnostics: diags };
    }
    let mut search = Search {
        model,
        bounds: &bounds,
        opts,
        stats: &mut stats,
        started,
        deepest: None,
        rng: 0,
        rank: Rank::EarliestFirst,
        budget: None,
    };
    search.rng = search.opts.seed.unwrap_or(0).wrapping_mul(6364136223846793005) | 1;
    let mut result = search.first(root.clone());
    if let Ok(first) = result {
        result = Ok(search.more_slack(root, first));
    }
    let nodes = search.stats.nodes;
    if let Err(d) = &mut result
        && exhausted(d)
        && model.nature.is_some()
        && let Some(probe) = without_nature(base, opts, nodes, started)
    {
        diagnosis::explain_exhausted(&probe, &mut d[0]);
    }
    stats.seconds = started.elapsed().as_secs_f64();
    match result {
        Ok(p) => Outcome { plan: Some(p), stats, diagnostics: diags },
        Err(d) => {
            diags.extend(d);
            Outcome { plan: None, stats, diagnostics: diags }
        }
    }
}

/// The search of `base` (the model without nature) that tells an exhausted search's
/// E0903 from E0905 (`planner::diagnosis`): the first consistent plan, within `nodes`
/// partial plans (at least [`diagnosis::MIN_PROBE_NODES`]) and the time left since
/// `started`; none when no time is left.
fn without_nature(
    base: &Model,
    opts: &Options,
    nodes: u64,
    started: Instant,
) -> Option<diagnosis::Probe> {
    let mut probe = Options {
        timeout: opts.timeout.map(|t| t.saturating_sub(started.elapsed())),
        max_nodes: Some(nodes.max(diagnosis::MIN_PROBE_NODES)),
        max_memory: opts.max_memory,
        accept_uncontrollable: true,
        no_slack_search: true,
        name: opts.name.clone(),
        ..Options::default()
    };
    if probe.timeout.is_some_and(|t| t.is_zero()) {
        return None;
    }
    let out = plan(base, &mut probe);
    Some(diagnosis::Probe {
        tokens: out.plan.as_ref().map(|p| p.plan.tokens().count()),
        nodes: out.stats.nodes,
        exhausted: out.diagnostics.iter().any(|e| e.code == "E0903" || e.code == "E0910"),
    })
}

/// Whether a search ended because it had no node left (E0903, E0905), not at a limit.
fn exhausted(d: &[Diagnostic]) -> bool {
    matches!(d, [d] if d.code == "E0903" || d.code == "E0905")
}

/// Goals that cannot be met whatever the search does: E0901, E0902.
fn prechecks(m: &Model) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    for e in m.elements.iter().filter(|e| e.goal) {
        let mut s = stn::Stn::new(m.horizon);
        let (a, b) = (s.add_point(), s.add_point());
        let dur = m.domain.state_vars[e.sv].values[e.value].duration;
        let fits = s.restrict(a, e.start).is_ok()
            && s.restrict(b, e.end).is_ok()
            && s.constrain(a, b, dur).is_ok()
            && s.constrain(a, b, e.duration).is_ok();
        let sv = &m.domain.state_vars[e.sv];
        if !fits {
            out.push(
                Diagnostic::error(
                    "E0901",
                    format!(
                        "goal `{}` ({}.{}) cannot be met within the horizon [0, {}]",
                        e.id,
                        sv.qualified_name(),
                        sv.values[e.value].name,
                        m.horizon
                    ),
                )
                .at(e.span, "this goal")
                .note(format!(
                    "start {}, end {}, duration {} and the value's duration {dur} leave no time for it",
                    e.start, e.end, e.duration
                )),
            );
            continue;
        }
        if !reachable(m, e) {
            out.push(
                Diagnostic::error(
                    "E0902",
                    format!(
                        "no path of transitions leads to goal `{}` ({}.{})",
                        e.id,
                        sv.qualified_name(),
                        sv.values[e.value].name
                    ),
                )
                .at(e.span, "this goal cannot be reached")
                .help("the MEETS lists of the goal's timeline never lead from its facts to this value"),
            );
        }
    }
    out
}

fn reachable(m: &Model, goal: &model::Element) -> bool {
    let facts: Vec<&model::Element> =
        m.elements.iter().filter(|e| !e.goal && e.sv == goal.sv).collect();
    if facts.is_empty() {
        return true;
    }
    let n = m.domain.state_vars[goal.sv].values.len();
    let reach = |from: usize, to: usize| {
        let mut seen = vec![false; n];
        let mut stack = vec![from];
        while let Some(v) = stack.pop() {
            if v == to && v != from {
                return true;
            }
            for t in &m.transitions[goal.sv][v] {
                if t.to == to {
                    return true;
                }
                if !seen[t.to] {
                    seen[t.to] = true;
                    stack.push(t.to);
                }
            }
        }
        false
    };
    let anchored = facts.iter().any(|f| f.start.ub == Some(0));
    facts.iter().any(|f| f.value == goal.value || reach(f.value, goal.value))
        || (!anchored && facts.iter().any(|f| reach(goal.value, f.value)))
}

/// The root partial plan: facts on their timelines, goals pending, observed
/// timelines completed (W0902, E0906, E0907), the problem's relations.
fn initial(m: &Model, diags: &mut Vec<Diagnostic>) -> Option<Node> {
    let mut node = Node::new(m);
    let mut map = Vec::new();
    for (i, e) in m.elements.iter().enumerate() {
        let t = facts::new_element_token(m, &mut node, i);
        let ok = t.is_some_and(|t| element_bounds(&mut node, m, t, i).is_ok());
        let Some(t) = t.filter(|_| ok) else {
            diags.push(
                Diagnostic::error("E0903", format!("no plan exists: `{}` cannot hold", e.id))
                    .at(e.span, "its bounds or parameters are inconsistent"),
            );
            return None;
        };
        map.push(t);
    }
    if let Err(i) = facts::place_facts(m, &mut node, &map) {
        diags.push(
            Diagnostic::error("E0903", "no plan exists: the facts of a timeline overlap")
                .at(m.elements[i].span, "this fact")
                .note("no order of the timeline's facts that their bounds allow places this one after the facts before it"),
        );
        return None;
    }
    for r in &m.relations {
        if node.relate(r, &map).is_err() {
            diags.push(Diagnostic::error(
                "E0903",
                format!("no plan exists: the problem's relation {} cannot hold", r.name),
            ));
            return None;
        }
    }
    complete_observed(m, &mut node, diags).then_some(node)
}

fn element_bounds(node: &mut Node, m: &Model, t: usize, i: usize) -> Result<(), ()> {
    let e = &m.elements[i];
    let tok = node.toks[t].clone();
    node.toks[t].element = Some(i);
    for (p, a) in tok.params.iter().zip(&e.args) {
        if let Some(c) = a {
            node.params.fix(*p, *c, *c).map_err(drop)?;
        }
    }
    node.restrict(tok.start, e.start).map_err(drop)?;
    node.restrict(tok.end, e.end).map_err(drop)?;
    node.constrain(tok.start, tok.end, e.duration).map_err(drop)
}

/// Fills the gaps of every observed timeline with the only shortest completion.
fn complete_observed(m: &Model, node: &mut Node, diags: &mut Vec<Diagnostic>) -> bool {
    for sv in 0..m.domain.state_vars.len() {
        if !m.domain.state_vars[sv].external || node.seqs[sv].is_empty() {
            continue;
        }
        let mut filled = Vec::new();
        while let Some(flaw) = gap_of(node, sv) {
            let choices = node.choices(m, flaw);
            let mut viable: Vec<(Choice, Node)> =
                choices.iter().filter_map(|c| node.apply(m, c).map(|n| (c.clone(), n))).collect();
            let shortest = viable.iter().map(|(c, _)| c.added_tokens()).min();
            viable.retain(|(c, _)| Some(c.added_tokens()) == shortest);
            let s = &m.domain.state_vars[sv];
            let what = match flaw {
                Flaw::Head(_) => "before its first fact".to_string(),
                Flaw::Tail(_) => "after its last fact".to_string(),
                _ => "between two facts".to_string(),
            };
            match viable.len() {
                1 => {
                    let (c, n) = viable.into_iter().next().expect("one");
                    *node = n;
                    if c.added_tokens() > 0 {
                        filled.push(format!("{what}: {}", path_names(m, sv, &c)));
                    }
                }
                0 => {
                    diags.push(
                        Diagnostic::error(
                            "E0906",
                            format!(
                                "observed timeline {} cannot be completed {what}",
                                s.qualified_name()
                            ),
                        )
                        .help("give the timeline's values there as facts of the problem"),
                    );
                    return false;
                }
                k => {
                    diags.push(
                        Diagnostic::error(
                            "E0907",
                            format!(
                                "observed timeline {} has {k} completions {what}",
                                s.qualified_name()
                            ),
                        )
                        .help("give the timeline's values there as facts of the problem"),
                    );
                    return false;
                }
            }
        }
        if !filled.is_empty() {
            let s = &m.domain.state_vars[sv];
            diags.push(Diagnostic {
                code: "W0902".into(),
                severity: Severity::Note,
                message: format!(
                    "observed timeline {}: {} gap(s) completed with the values its MEETS lists force",
                    s.qualified_name(),
                    filled.len()
                ),
                labels: vec![],
                help: None,
                notes: filled,
                suggestions: Vec::new(),
            });
        }
    }
    true
}

fn gap_of(node: &Node, sv: usize) -> Option<Flaw> {
    let seq = &node.seqs[sv];
    if !node.head_done[sv] {
        return Some(Flaw::Head(sv));
    }
    if let Some(i) = (0..seq.len().saturating_sub(1)).find(|&i| !node.toks[seq[i]].meets_next) {
        return Some(Flaw::Gap(sv, i));
    }
    (!node.tail_done[sv]).then_some(Flaw::Tail(sv))
}

fn path_names(m: &Model, sv: usize, c: &Choice) -> String {
    let path = match c {
        Choice::HeadPath(_, p) | Choice::Connect(_, _, p) | Choice::TailPath(_, p) => p.clone(),
        _ => vec![],
    };
    let s = &m.domain.state_vars[sv];
    path.iter().map(|v| s.values[*v].name.clone()).collect::<Vec<_>>().join(", ")
}

/// The depth-first search with its limits and statistics.
struct Search<'m, 'o, 'a> {
    model: &'m Model,
    /// The lower bounds that prune partial plans ([`bounds::Bounds::holds`]).
    bounds: &'m bounds::Bounds,
    opts: &'o mut Options<'a>,
    stats: &'o mut Stats,
    started: Instant,
    /// The dead end met deepest: (depth, flaw text, goal).
    deepest: Option<(usize, String, Option<usize>)>,
    rng: u64,
    rank: Rank,
    /// A cap on `stats.nodes` for this search alone (the slack search's).
    budget: Option<u64>,
}

/// The slack search may make this many times the partial plans of the first search.
const SLACK_SEARCH_BUDGET: u64 = 2;

impl Search<'_, '_, '_> {
    fn run(&mut self, root: Node) -> Result<Planned, Vec<Diagnostic>> {
        let mut stack: Vec<Frame> = Vec::new();
        let mut current = Some(root);
        let mut last_progress = Instant::now();
        loop {
            if let Some(d) = self.limit_reached() {
                return Err(vec![d]);
            }
            if self.opts.progress.is_some() && last_progress.elapsed() > Duration::from_millis(250)
            {
                last_progress = Instant::now();
                self.stats.seconds = self.started.elapsed().as_secs_f64();
                let s = self.stats.clone();
                if let Some(p) = self.opts.progress.as_mut() {
                    p(&s);
                }
            }
            let node = match current.take() {
                Some(n) => n,
                None => match stack.last_mut() {
                    Some(f) => match self.next_child(f) {
                        Some(n) => n,
                        None => {
                            stack.pop();
                            continue;
                        }
                    },
                    None => return Err(vec![self.no_plan()]),
                },
            };
            let Some(flaw) = node.next_flaw() else {
                self.stats.plans += 1;
                if let Some(p) = self.accept(&node)? {
                    return Ok(p);
                }
                continue;
            };
            let mut frame = self.frame(&node, flaw);
            match self.next_child(&mut frame) {
                None => match self.open_tail(&node, flaw) {
                    Some(n) => current = Some(n),
                    None => self.dead_end(&node, flaw, stack.len()),
                },
                Some(first) => {
                    current = Some(first);
                    if !frame.is_empty() {
                        stack.push(frame);
                    }
                }
            }
        }
    }

    /// The resolvers of `flaw` on `node`, ranked as the search ranks them; each
    /// counts as a partial plan made, applied or not (see [`Frame`]).
    fn frame(&mut self, node: &Node, flaw: Flaw) -> Frame {
        let (seeded, rank, model) = (self.opts.seed.is_some(), self.rank, self.model);
        let mut ties = || if seeded { self.next_random() } else { 0 };
        let frame = Frame::new(model, node, flaw, rank, &mut ties);
        self.stats.nodes += frame.len() as u64;
        frame
    }

    /// A tail none of whose resolvers holds: the timeline ends with its last token
    /// ([`Choice::TailOpen`]), as PLATINUm's plans end (it completes only the gaps
    /// between a timeline's tokens, never up to the horizon). Two traffic lights whose
    /// fixed cycles cannot both end at the horizon plan so; where a tail resolver
    /// holds, nothing changes.
    fn open_tail(&mut self, node: &Node, flaw: Flaw) -> Option<Node> {
        let Flaw::Tail(sv) = flaw else { return None };
        self.stats.nodes += 1;
        node.apply(self.model, &Choice::TailOpen(sv))
    }

    fn next_child(&mut self, frame: &mut Frame) -> Option<Node> {
        let t0 = Instant::now();
        let child = frame.next(self.model, self.bounds);
        self.stats.apply_seconds += t0.elapsed().as_secs_f64();
        let (pruned, propagations) = frame.take_counts();
        self.stats.pruned += pruned;
        self.stats.propagations += propagations;
        child
    }

    /// Slack for nature: a second search that ranks the resolvers by the slack they leave
    /// before their time ([`Rank::SlackFirst`]), within [`SLACK_SEARCH_BUDGET`] times the
    /// partial plans of the first and what is left of the limits; its plan is kept when it
    /// leaves nature more slack than `first`. Greedy slack alone is a worse guide to a
    /// plan than the earliest-first order (on the GOAC grid it loses five of the
    /// four-window cells within 10 s), hence the first search, and the greedy choices do
    /// not always add up to more slack, hence the comparison.
    fn more_slack(&mut self, root: Node, first: Planned) -> Planned {
        if self.opts.accept_uncontrollable || self.opts.no_slack_search {
            return first;
        }
        let (slack, detours, nodes) = (self.stats.slack, self.stats.detours, self.stats.nodes);
        self.rank = Rank::SlackFirst;
        self.budget = Some(nodes.saturating_mul(SLACK_SEARCH_BUDGET + 1));
        self.deepest = None;
        let t0 = Instant::now();
        let second = self.run(root);
        self.stats.slack_seconds = t0.elapsed().as_secs_f64();
        self.stats.slack_nodes = self.stats.nodes - nodes;
        match second {
            Ok(p) if self.stats.slack > slack => {
                self.stats.slack_gained = self.stats.slack - slack;
                p
            }
            _ => {
                (self.stats.slack, self.stats.detours) = (slack, detours);
                first
            }
        }
    }

    fn next_random(&mut self) -> u64 {
        self.rng ^= self.rng << 13;
        self.rng ^= self.rng >> 7;
        self.rng ^= self.rng << 17;
        self.rng
    }

    fn dead_end(&mut self, node: &Node, flaw: Flaw, depth: usize) {
        self.stats.dead_ends += 1;
        if self.deepest.as_ref().is_none_or(|(d, _, _)| depth >= *d) {
            let (text, goal) = describe(self.model, node, flaw);
            self.deepest = Some((depth, text, goal));
        }
    }

    /// A limit of the search reached: E0612 partial plans (`--max-states`,
    /// `--max-nodes`), E0613 time, E0614 memory (the codes of the solver's limits),
    /// with the partial statistics.
    fn limit_reached(&self) -> Option<Diagnostic> {
        let elapsed = self.started.elapsed();
        let (code, what) = if self.opts.timeout.is_some_and(|t| elapsed >= t) {
            (
                "E0613",
                format!("planning stopped: time limit of {:.1} s reached", elapsed.as_secs_f64()),
            )
        } else if self.opts.max_nodes.is_some_and(|n| self.stats.nodes >= n)
            || self.budget.is_some_and(|n| self.stats.nodes >= n)
        {
            (
                "E0612",
                format!("planning stopped: limit of {} partial plans reached", self.stats.nodes),
            )
        } else if let Some(m) = self.opts.max_memory
            && self.stats.nodes.is_multiple_of(256)
            && let Some(rss) = crate::solver::game::memory_kib("VmRSS:")
            && rss * 1024 > m
        {
            let what = format!(
                "planning stopped: memory limit of {} MiB reached ({} MiB resident)",
                m >> 20,
                rss >> 10
            );
            ("E0614", what)
        } else {
            return None;
        };
        Some(
            Diagnostic::error(code, what)
                .note(format!(
                    "explored so far: {} partial plans, {} pruned, {} dead ends, {} complete plans found, {} rejected as not dynamically controllable, {:.3} s",
                    self.stats.nodes, self.stats.pruned, self.stats.dead_ends, self.stats.plans, self.stats.rejected, elapsed.as_secs_f64()
                ))
                .help("raise the limit, or use --accept-uncontrollable to take the first consistent plan"),
        )
    }

    /// A complete plan: kept if it is controllable (or if any plan will do).
    fn accept(&mut self, node: &Node) -> Result<Option<Planned>, Vec<Diagnostic>> {
        let m = self.model;
        let opts = crate::ta::lower::Options {
            encoding: crate::ta::lower::Encoding::Paper,
            uncontrollable: self.opts.uncontrollable.clone(),
        };
        let nature =
            |sv: usize, v: usize| !crate::ta::lower::value_controllable(&m.domain, sv, v, &opts);
        let plan = output::write(m, node, &self.opts.name, &nature);
        self.stats.detours = output::detours(m, node) as u64;
        self.stats.slack = node.worst_case_slack();
        if self.opts.accept_uncontrollable {
            return Ok(Some(Planned { plan, executable: Executable::NotChecked }));
        }
        let left = self.opts.timeout.map(|t| t.saturating_sub(self.started.elapsed()));
        let t0 = Instant::now();
        let verdict = controllability::check(&m.domain, &plan, &self.opts.uncontrollable, left);
        self.stats.dc_checks += 1;
        self.stats.dc_seconds += t0.elapsed().as_secs_f64();
        match verdict {
            Ok(Controllability::Controllable) => {
                Ok(Some(Planned { plan, executable: Executable::Controllable }))
            }
            Ok(_) => {
                self.stats.rejected += 1;
                Ok(None)
            }
            Err(mut d) => {
                d.insert(
                    0,
                    Diagnostic::error("E0909", "the controllability check of a plan failed"),
                );
                Err(d)
            }
        }
    }

    fn no_plan(&self) -> Diagnostic {
        if self.stats.plans > 0 {
            return Diagnostic::error(
                "E0905",
                format!(
                    "no dynamically controllable plan found: all {} consistent plans were rejected",
                    self.stats.plans
                ),
            )
            .note("nature's durations can make every plan found miss a deadline or a window")
            .help("--accept-uncontrollable takes the first consistent plan");
        }
        let (text, goal) = self
            .deepest
            .clone()
            .map(|(_, t, g)| (t, g))
            .unwrap_or_else(|| ("the search space is empty".into(), None));
        let mut d = match goal {
            Some(g) => {
                let e = &self.model.elements[g];
                Diagnostic::error("E0903", format!("no plan exists: goal `{}` cannot be met", e.id))
                    .at(e.span, "this goal")
            }
            None => Diagnostic::error("E0903", "no plan exists"),
        };
        d = d.note(format!("deepest dead end: {text}"));
        d
    }
}

fn describe(m: &Model, node: &Node, flaw: Flaw) -> (String, Option<usize>) {
    let name = |t: usize| {
        let tok = &node.toks[t];
        let s = &m.domain.state_vars[tok.sv];
        format!("{}.{}", s.qualified_name(), s.values[tok.value].name)
    };
    let sv_name = |sv: usize| m.domain.state_vars[sv].qualified_name();
    match flaw {
        Flaw::Bind(t) | Flaw::Sync(t) => {
            (format!("the synchronization of {} cannot be satisfied", name(t)), node.toks[t].goal)
        }
        Flaw::Schedule(t) => {
            (format!("{} has no consistent place on its timeline", name(t)), node.toks[t].goal)
        }
        Flaw::Head(sv) => {
            let t = node.seqs[sv][0];
            (
                format!("the start of {} cannot be reached from time 0", sv_name(sv)),
                node.toks[t].goal,
            )
        }
        Flaw::Gap(sv, i) => {
            let (a, b) = (node.seqs[sv][i], node.seqs[sv][i + 1]);
            (
                format!("no path of transitions fits between {} and {}", name(a), name(b)),
                node.toks[b].goal.or(node.toks[a].goal),
            )
        }
        Flaw::Tail(sv) => {
            let t = *node.seqs[sv].last().expect("non-empty");
            (format!("{} cannot be extended to the horizon", sv_name(sv)), node.toks[t].goal)
        }
        Flaw::Resource(r) => {
            let res = m.domain.resources[r].qualified_name();
            (format!("the uses of the resource {res} cannot be ordered within its bounds"), None)
        }
    }
}
