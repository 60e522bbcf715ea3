//! The first search's two orders: the interleaved one, with a probe of the complete one
//! ([`FlawOrder::SyncsFirst`]) when it runs long, and the complete one, whose exhaustion
//! alone proves that no plan exists.

use super::search::{FlawOrder, Node};
use super::{Planned, Search, exhausted};
use crate::diagnostic::Diagnostic;

/// Partial plans of the interleaved search after which the complete order is probed for
/// as many ([`Search::first`]).
const PROBE_AFTER: u64 = 4_000;

impl Search<'_, '_, '_> {
    /// The first search: the interleaved order, and the complete one
    /// ([`FlawOrder::SyncsFirst`]) whose exhaustion alone proves that no plan exists.
    /// When the interleaved search has made [`PROBE_AFTER`] partial plans without an
    /// answer, the complete order is tried for as many: a problem without a plan is
    /// often refuted there at once (ico v2: the complete order expands the two
    /// synchronizations whose base positions nature's longest moves cannot join before
    /// any gap, where the interleaved order first went through every path of the gaps
    /// before them, 44,000 partial plans); its plan, if it finds one, is kept. Else the
    /// interleaved search runs again from the start (the same search: the order is
    /// deterministic) within what is left of the limits, and the complete order decides
    /// when it is exhausted.
    pub(super) fn first(&mut self, mut root: Node) -> Result<Planned, Vec<Diagnostic>> {
        let rng = self.rng;
        let result = self.run_within(root.clone(), PROBE_AFTER);
        let result = match result {
            None => {
                root.order = FlawOrder::SyncsFirst;
                self.deepest = None;
                match self.run_within(root.clone(), PROBE_AFTER) {
                    Some(r) if r.is_ok() || matches!(&r, Err(d) if exhausted(d)) => return r,
                    _ => {}
                }
                root.order = FlawOrder::Interleaved;
                self.rng = rng;
                self.deepest = None;
                self.run(root.clone())
            }
            Some(r) => r,
        };
        if !matches!(&result, Err(d) if exhausted(d)) {
            return result;
        }
        // The interleaved order is not complete (see `FlawOrder`): the complete one
        // decides, within what is left of the limits.
        self.deepest = None;
        root.order = FlawOrder::SyncsFirst;
        self.run(root)
    }

    /// [`Search::run`] within `nodes` more partial plans; `None` when it stopped there
    /// (and at no limit of the options).
    fn run_within(&mut self, root: Node, nodes: u64) -> Option<Result<Planned, Vec<Diagnostic>>> {
        self.budget = Some(self.stats.nodes.saturating_add(nodes));
        let result = self.run(root);
        let cap = self.budget.take();
        let user = self.opts.max_nodes.is_some_and(|n| self.stats.nodes >= n);
        let at_cap = cap.is_some_and(|c| self.stats.nodes >= c);
        match &result {
            Err(d) if at_cap && !user && d.len() == 1 && d[0].code == "E0612" => None,
            _ => Some(result),
        }
    }
}
