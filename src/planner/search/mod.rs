//! Partial-plan refinement: a partial plan ([`Node`]) holds tokens, the order of the
//! tokens on each timeline, a temporal network and a parameter store. Its flaws are
//! taken in a fixed order — a synchronization being instantiated (bind its next
//! token variable; a token it made that has one place on its timeline is placed
//! first), a token not yet on its timeline (scheduling: unify a goal with a token, or
//! insert the token at a free place; done as soon as a token is made, so that the
//! network knows its place before other choices), then forced content (`forced`: the
//! synchronization of a token a forcing gap made, and the forcing gaps), then, earliest
//! first, the open head
//! of a timeline (at time 0), a token whose synchronization is pending (choose a body)
//! or a gap between two tokens of a timeline (a direct transition or a path of
//! transitions), and last the tail of each timeline. Every resolver is applied to a
//! copy of the node; a copy whose network or store becomes inconsistent is pruned.
//! The search is a depth-first backtracking over the resolvers, ordered by the
//! heuristics of `Search::children` in the planner's module.

mod forced;
mod node;
mod resolvers;
mod resources;

use crate::planner::model::Model;

pub use node::{Choice, Fail, Flaw, FlawOrder, MAX_PATH, Node, SyncWork, Tok, USE_BASE, UseTok};

impl Node {
    /// The first flaw, in the order of the module's documentation: the pending
    /// synchronizations and the gaps between two tokens of a timeline are taken
    /// together, earliest first (a synchronization at its trigger's earliest start, a
    /// gap at the earliest end of the token before it; a synchronization first on a
    /// tie), so that the transitions and synchronizations of the first part of the plan
    /// tighten the network before any choice about a later part is made. An open head
    /// (a timeline whose first token is not a fact at 0) is a flaw at time 0 (after a
    /// synchronization or gap at 0): what comes before the first token must be chosen while the other
    /// timelines still have room for its synchronizations. The tails come last,
    /// earliest first. While a body is being instantiated, a token it made that has
    /// one place on its timeline is placed before the next binding.
    pub fn next_flaw(&self) -> Option<Flaw> {
        let live = |t: &&Tok| t.alias.is_none();
        let unplaced = |(i, t): &(usize, &Tok)| live(t) && !t.placed && self.forced_place(*i);
        if let Some(w) = &self.work {
            // a token made by the body so far goes on its timeline first when it has
            // only one place there: no choice, and the network learns its order
            return Some(match self.toks.iter().enumerate().find(unplaced) {
                Some((i, _)) => Flaw::Schedule(i),
                None => Flaw::Bind(w.trigger),
            });
        }
        if let Some((i, _)) = self.toks.iter().enumerate().find(|(_, t)| live(t) && !t.placed) {
            return Some(Flaw::Schedule(i));
        }
        if let Some(r) = self.resource_flaw() {
            return Some(Flaw::Resource(r));
        }
        let pending = |t: &Tok| live(&t) && t.placed && !t.synced;
        if let Some(&t) = self.eager.iter().find(|&&t| pending(&self.toks[t])) {
            return Some(Flaw::Sync(t));
        }
        if self.order == FlawOrder::SyncsFirst
            && let Some((i, _)) =
                self.toks.iter().enumerate().find(|(_, t)| live(t) && t.placed && !t.synced)
        {
            return Some(Flaw::Sync(i));
        }
        let mut best: Option<(i64, Flaw)> = None;
        let consider = |best: &mut Option<(i64, Flaw)>, time: i64, f: Flaw| {
            if best.is_none_or(|(b, _)| time < b) {
                *best = Some((time, f));
            }
        };
        // forcing gaps first, earliest first (`forced`)
        for (sv, seq) in self.seqs.iter().enumerate() {
            for i in 0..seq.len().saturating_sub(1) {
                let (a, b) = (&self.toks[seq[i]], &self.toks[seq[i + 1]]);
                if !a.meets_next && self.forced.gap[sv][a.value][b.value] {
                    consider(&mut best, self.stn.bounds(a.end).lb, Flaw::Gap(sv, i));
                }
            }
        }
        if best.is_some() {
            return best.map(|(_, f)| f);
        }
        for (i, t) in self.toks.iter().enumerate() {
            if live(&t) && t.placed && !t.synced {
                consider(&mut best, self.stn.bounds(t.start).lb, Flaw::Sync(i));
            }
        }
        for (sv, seq) in self.seqs.iter().enumerate() {
            for (i, &a) in seq.iter().enumerate().take(seq.len().saturating_sub(1)) {
                if !self.toks[a].meets_next {
                    consider(&mut best, self.stn.bounds(self.toks[a].end).lb, Flaw::Gap(sv, i));
                }
            }
        }
        if self.order == FlawOrder::Interleaved {
            for (sv, seq) in self.seqs.iter().enumerate() {
                if !seq.is_empty() && !self.head_done[sv] {
                    consider(&mut best, 0, Flaw::Head(sv));
                }
            }
        }
        if best.is_some() && self.order == FlawOrder::Interleaved {
            return best.map(|(_, f)| f);
        }
        for (sv, seq) in self.seqs.iter().enumerate() {
            let (Some(&first), Some(&last)) = (seq.front(), seq.back()) else { continue };
            if !self.head_done[sv] {
                consider(&mut best, self.stn.bounds(self.toks[first].start).lb, Flaw::Head(sv));
            }
            if !self.tail_done[sv] {
                consider(&mut best, self.stn.bounds(self.toks[last].end).lb, Flaw::Tail(sv));
            }
        }
        best.map(|(_, f)| f)
    }

    /// The resolvers of a flaw (not yet checked for consistency).
    pub fn choices(&self, m: &Model, flaw: Flaw) -> Vec<Choice> {
        match flaw {
            Flaw::Bind(_) => self.bind_choices(m),
            Flaw::Sync(t) => {
                let tok = &self.toks[t];
                (0..m.syncs[tok.sv][tok.value].len()).map(|b| Choice::Body(t, b)).collect()
            }
            Flaw::Schedule(t) => self.schedule_choices(m, t),
            Flaw::Resource(r) => self.resource_choices(r),
            Flaw::Head(sv) => {
                let first = &self.toks[self.seqs[sv][0]];
                let mut c = vec![Choice::HeadZero(sv)];
                c.extend(
                    m.predecessor_paths(sv, first.value, MAX_PATH)
                        .into_iter()
                        .map(|p| Choice::HeadPath(sv, p)),
                );
                c
            }
            Flaw::Gap(sv, i) => {
                let (a, b) = (&self.toks[self.seqs[sv][i]], &self.toks[self.seqs[sv][i + 1]]);
                m.paths(sv, a.value, Some(b.value), MAX_PATH)
                    .into_iter()
                    .map(|p| Choice::Connect(sv, i, p))
                    .collect()
            }
            Flaw::Tail(sv) => {
                let last = &self.toks[*self.seqs[sv].last().expect("non-empty")];
                let mut c = Vec::new();
                if m.domain.state_vars[sv].values[last.value].duration.ub.is_none()
                    || self.stn.bounds(last.end).ub == Some(m.horizon)
                {
                    c.push(Choice::TailHorizon(sv));
                }
                c.extend(
                    m.paths(sv, last.value, None, MAX_PATH)
                        .into_iter()
                        .map(|p| Choice::TailPath(sv, p)),
                );
                c
            }
        }
    }

    /// The next token variable to bind: `<?>` ones first, then `<!>` (a new token, no
    /// choice: made first, the network knows it before the choices of the plain ones),
    /// then plain.
    fn next_target(&self, m: &Model) -> Option<usize> {
        let w = self.work.as_ref()?;
        let trig = &self.toks[w.trigger];
        let body = &m.syncs[trig.sv][trig.value][w.body].body;
        let rank = |f: Option<char>| match f {
            Some('?') => 0,
            Some('!') => 1,
            _ => 2,
        };
        (0..body.targets.len())
            .filter(|&k| w.bound[k].is_none())
            .min_by_key(|&k| rank(body.targets[k].flag))
    }

    fn bind_choices(&self, m: &Model) -> Vec<Choice> {
        let Some(w) = &self.work else { return vec![] };
        let Some(k) = self.next_target(m) else { return vec![] };
        let trig = &self.toks[w.trigger];
        let target = &m.syncs[trig.sv][trig.value][w.body].body.targets[k];
        let mut out = Vec::new();
        if target.flag != Some('!') {
            let mut existing: Vec<usize> = (0..self.toks.len())
                .filter(|&o| {
                    let t = &self.toks[o];
                    o != w.trigger
                        && t.alias.is_none()
                        && t.sv == target.sv
                        && t.value == target.value
                        && !w.bound.contains(&Some(o))
                })
                .collect();
            existing.sort_by_key(|&o| self.stn.bounds(self.toks[o].start).lb);
            out.extend(existing.into_iter().map(|o| Choice::BindExisting(k, o)));
        }
        if target.flag != Some('?') && !m.domain.state_vars[target.sv].external {
            out.push(Choice::BindNew(k));
        }
        out
    }

    fn schedule_choices(&self, m: &Model, t: usize) -> Vec<Choice> {
        let tok = &self.toks[t];
        let mut out = Vec::new();
        if let Some(e) = tok.element
            && !m.elements[e].mandatory
        {
            for (o, other) in self.toks.iter().enumerate() {
                if o != t
                    && other.alias.is_none()
                    && other.placed
                    && other.sv == tok.sv
                    && other.value == tok.value
                {
                    out.push(Choice::Unify(t, o));
                }
            }
        }
        out.extend(self.free_places(tok.sv).map(|pos| Choice::Place(t, pos)));
        out
    }

    /// The free places of a timeline: before its first token while its head is open,
    /// after its last while its tail is, and between two tokens not yet joined.
    fn free_places(&self, sv: usize) -> impl Iterator<Item = usize> + '_ {
        let seq = &self.seqs[sv];
        (0..=seq.len()).filter(move |&pos| {
            if pos == 0 {
                seq.is_empty() || !self.head_done[sv]
            } else if pos == seq.len() {
                !self.tail_done[sv]
            } else {
                !self.toks[seq[pos - 1]].meets_next
            }
        })
    }

    /// Token `t` has exactly one place on its timeline (and is no problem element,
    /// which may also unify with another token).
    fn forced_place(&self, t: usize) -> bool {
        let tok = &self.toks[t];
        tok.element.is_none() && self.free_places(tok.sv).nth(1).is_none()
    }
}
