//! Orders of a discrete graph for one-pass evaluations: every state after its
//! successors (a depth-first post-order, through petgraph), and whether the graph has
//! a cycle that makes one pass not enough.

use petgraph::algo::toposort;
use petgraph::graph::{DiGraph, NodeIndex};
use petgraph::visit::{DfsPostOrder, VisitMap};

/// The graph on the states `0..n` with the given edges (source, target).
pub struct StateGraph(DiGraph<(), ()>);

impl StateGraph {
    pub fn new(n: usize, edges: impl IntoIterator<Item = (usize, usize)>) -> StateGraph {
        let mut g = DiGraph::with_capacity(n, n);
        (0..n).for_each(|_| {
            g.add_node(());
        });
        g.extend_with_edges(edges.into_iter().map(|(a, b)| (a as u32, b as u32)));
        StateGraph(g)
    }

    /// Every state after all of its successors where the graph allows (wherever no
    /// cycle is involved): a depth-first post-order from each state not yet visited.
    pub fn successors_first(&self) -> Vec<usize> {
        let g = &self.0;
        let mut dfs = DfsPostOrder::empty(g);
        let mut order = Vec::with_capacity(g.node_count());
        for root in g.node_indices() {
            if dfs.discovered.is_visited(&root) {
                continue;
            }
            dfs.move_to(root);
            while let Some(n) = dfs.next(g) {
                order.push(n.index());
            }
        }
        order
    }

    /// A state on a cycle, if there is one.
    pub fn on_cycle(&self) -> Option<usize> {
        toposort(&self.0, None).err().map(|c| NodeIndex::index(c.node_id()))
    }
}
