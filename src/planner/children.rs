//! The children of a partial plan, one flaw's resolvers, handed to the search in the
//! order of its heuristics ([`Rank`]) but applied only when they are needed.
//!
//! The order is that of the consistent children sorted by their key (the tokens a
//! resolver adds, the time of its effect, the slack it leaves nature, a random tie),
//! the order of the resolvers breaking ties. A resolver's key is known only once it is
//! applied, but a bound of it is known before: applying a resolver only tightens the
//! network, so the time of its effect is at least the current earliest time, and
//! the slack a resolver that adds no token leaves is at most the current one. The
//! frame keeps every resolver under such a lower bound of its key and applies the
//! least one when it comes first; it is then put back with its exact key (or
//! dropped, when inconsistent). A child is handed out only when no bound is below
//! its key, so the order is exactly that of applying every resolver and sorting —
//! but a depth-first search that succeeds with the first child never applies the
//! others (a GOAC mission's bindings have a candidate per token of the target's
//! value, most never needed).

use super::bounds::Bounds;
use super::model::Model;
use super::search::{Choice, Flaw, Node};
use std::cmp::{Ordering, Reverse};
use std::collections::BinaryHeap;

/// How the resolvers of a flaw are ranked, after the tokens they add (fewer first).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rank {
    /// The earliest effect first, then the most slack for nature: the first search.
    EarliestFirst,
    /// The most slack for nature first ([`Node::worst_case_slack`]), then the earliest.
    SlackFirst,
}

/// The key a child is sorted by (smaller first).
type Key = (usize, i64, i64, u64);

/// A resolver, applied or not yet, under its key or a lower bound of it.
struct Entry {
    key: Key,
    /// Its place among the flaw's resolvers (ties keep that order).
    index: usize,
    item: Item,
}

enum Item {
    Pending(Choice),
    Applied(Box<Node>),
}

impl PartialEq for Entry {
    fn eq(&self, other: &Entry) -> bool {
        (self.key, self.index) == (other.key, other.index)
    }
}

impl Eq for Entry {}

impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Entry) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Entry {
    fn cmp(&self, other: &Entry) -> Ordering {
        (self.key, self.index).cmp(&(other.key, other.index))
    }
}

/// The resolvers of one flaw of one partial plan, handed out best first.
pub struct Frame {
    parent: Node,
    rank: Rank,
    heap: BinaryHeap<Reverse<Entry>>,
    /// Resolvers found inconsistent, and bound tightenings, since the last
    /// [`Frame::take_counts`].
    pruned: u64,
    propagations: u64,
}

impl Frame {
    /// The resolvers of `flaw` on `parent`, none applied yet; `ties` gives the random
    /// tie of each (0 when the search is not seeded).
    pub fn new(
        m: &Model,
        parent: &Node,
        flaw: Flaw,
        rank: Rank,
        ties: &mut dyn FnMut() -> u64,
    ) -> Frame {
        let slack = -parent.worst_case_slack();
        let heap = parent
            .choices(m, flaw)
            .into_iter()
            .enumerate()
            .map(|(index, c)| {
                // only tightening resolvers surely leave no more slack than now
                let slack = if tightens_only(&c) { slack } else { i64::MIN };
                let key = key(rank, &c, time_key(parent, &c), slack, ties());
                Reverse(Entry { key, index, item: Item::Pending(c) })
            })
            .collect();
        Frame { parent: parent.clone(), rank, heap, pruned: 0, propagations: 0 }
    }

    /// Resolvers not yet handed out (some may turn out inconsistent).
    pub fn len(&self) -> usize {
        self.heap.len()
    }

    pub fn is_empty(&self) -> bool {
        self.heap.is_empty()
    }

    /// The next consistent child in the order of the keys, `None` when none is left; a
    /// child that cannot meet the goals' windows by `bounds` is pruned.
    pub fn next(&mut self, m: &Model, bounds: &Bounds) -> Option<Node> {
        while let Some(Reverse(e)) = self.heap.pop() {
            let c = match e.item {
                Item::Applied(n) => return Some(*n),
                Item::Pending(c) => c,
            };
            let applied = self.parent.may_apply(m, &c).then(|| self.parent.apply(m, &c)).flatten();
            let applied = applied.filter(|n| bounds.holds(n));
            let Some(n) = applied else {
                self.pruned += 1;
                continue;
            };
            self.propagations += n.stn.propagations.saturating_sub(self.parent.stn.propagations);
            let key = key(self.rank, &c, time_key(&n, &c), -n.worst_case_slack(), e.key.3);
            self.heap.push(Reverse(Entry {
                key,
                index: e.index,
                item: Item::Applied(Box::new(n)),
            }));
        }
        None
    }

    /// `(pruned, propagations)` since the last call.
    pub fn take_counts(&mut self) -> (u64, u64) {
        (std::mem::take(&mut self.pruned), std::mem::take(&mut self.propagations))
    }
}

/// Resolvers that add no token and only tighten the network or alias a token, so
/// that they cannot leave nature more slack than the node before them.
fn tightens_only(c: &Choice) -> bool {
    matches!(
        c,
        Choice::Place(..)
            | Choice::Unify(..)
            | Choice::BindExisting(..)
            | Choice::HeadZero(_)
            | Choice::TailHorizon(_)
            | Choice::TailOpen(_)
    )
}

fn key(rank: Rank, c: &Choice, time: i64, slack: i64, tie: u64) -> Key {
    match rank {
        Rank::EarliestFirst => (c.added_tokens(), time, slack, tie),
        Rank::SlackFirst => (c.added_tokens(), slack, time, tie),
    }
}

/// The time of the resolver's effect, earliest first (on a node the resolver has
/// been applied to: its key; on the node before: a lower bound of it).
fn time_key(n: &Node, c: &Choice) -> i64 {
    let start = |t: usize| n.stn.bounds(n.toks[t].start).lb;
    match c {
        Choice::Place(t, _) | Choice::Unify(t, _) => start(*t),
        Choice::BindExisting(_, o) => start(*o),
        _ => 0,
    }
}
