//! The state of one Dijkstra search over a network's points, shared by Morris 2014's
//! searches ([`super::check`]) and the verdict's ([`super::decide`]): the distances,
//! the edge each point was reached by, the points touched (so that a reset costs what
//! the search visited, not the network's size) and the heap of points to settle.

use super::network::Point;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// An edge's index in the searching graph's edge list.
pub(super) type EdgeId = usize;
/// No edge: a point not reached.
pub(super) const NONE: EdgeId = usize::MAX;
/// The distance of a point not reached.
const INF: i64 = i64::MAX / 4;

pub(super) struct Dijkstra {
    /// Distance of each point from the search's source (`INF`: not reached).
    pub dist: Vec<i64>,
    /// The edge each point was last reached by (`NONE`: not reached); the searches
    /// may mark the edge ids (a high bit) as they settle points.
    pub via: Vec<EdgeId>,
    touched: Vec<Point>,
    heap: BinaryHeap<Reverse<(i64, Point)>>,
}

impl Dijkstra {
    /// A search over `n` points, nothing reached.
    pub fn new(n: usize) -> Dijkstra {
        Dijkstra {
            dist: vec![INF; n],
            via: vec![NONE; n],
            touched: Vec::new(),
            heap: BinaryHeap::new(),
        }
    }

    /// Back to nothing reached, in the time of the points the search touched.
    pub fn reset(&mut self) {
        for &u in &self.touched {
            self.dist[u] = INF;
            self.via[u] = NONE;
        }
        self.touched.clear();
        self.heap.clear();
    }

    /// `u` at distance `d` through edge `via`, if that is shorter than it was.
    pub fn relax(&mut self, u: Point, d: i64, via: EdgeId) {
        if d < self.dist[u] {
            if self.dist[u] == INF {
                self.touched.push(u);
            }
            self.dist[u] = d;
            self.via[u] = via;
            self.heap.push(Reverse((d, u)));
        }
    }

    /// The nearest entry of the heap, `(distance, point)`; an entry whose distance
    /// has since been lowered (`d > dist[u]`) is the caller's to skip.
    pub fn pop(&mut self) -> Option<(i64, Point)> {
        self.heap.pop().map(|Reverse(e)| e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relaxing_keeps_the_shortest_and_reset_forgets_it() {
        let mut s = Dijkstra::new(4);
        s.relax(2, 5, 7);
        s.relax(2, 9, 8);
        s.relax(1, 3, 9);
        s.relax(2, 4, 10);
        assert_eq!((s.dist[2], s.via[2], s.dist[1], s.via[1]), (4, 10, 3, 9));
        let order: Vec<_> = std::iter::from_fn(|| s.pop()).collect();
        assert_eq!(order, [(3, 1), (4, 2), (5, 2)]);
        s.reset();
        assert_eq!((s.dist, s.via), (vec![INF; 4], vec![NONE; 4]));
        assert!(s.touched.is_empty());
    }
}
