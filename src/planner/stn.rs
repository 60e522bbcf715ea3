//! The planner's simple temporal network: time points bounded by `[0, horizon]`,
//! constraints `lb ≤ to − from ≤ ub`, propagated incrementally — each new
//! constraint tightens the bounds of the points it reaches (arc consistency on the
//! distance graph, which for simple temporal problems decides consistency: a
//! negative cycle drives a lower bound above an upper bound).

use crate::ir::Interval;

pub type Point = usize;

#[derive(Clone, Debug)]
pub struct Stn {
    lb: Vec<i64>,
    ub: Vec<i64>,
    /// `out[u]`: edges `u → v` of weight `w` (`v − u ≤ w`).
    out: Vec<Vec<(Point, i64)>>,
    /// `inn[v]`: the same edges seen from `v`.
    inn: Vec<Vec<(Point, i64)>>,
    horizon: i64,
    /// Bound tightenings done so far (a statistic).
    pub propagations: u64,
}

/// The network became inconsistent.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Inconsistent;

impl Stn {
    pub fn new(horizon: i64) -> Stn {
        Stn { lb: vec![], ub: vec![], out: vec![], inn: vec![], horizon, propagations: 0 }
    }

    pub fn add_point(&mut self) -> Point {
        self.lb.push(0);
        self.ub.push(self.horizon);
        self.out.push(Vec::new());
        self.inn.push(Vec::new());
        self.lb.len() - 1
    }

    /// `[lb, ub]` of a point's time.
    pub fn bounds(&self, p: Point) -> Interval {
        Interval::new(self.lb[p], Some(self.ub[p]))
    }

    /// `ub − lb` of a point's time: how far it can still move.
    pub fn width(&self, p: Point) -> i64 {
        self.ub[p] - self.lb[p]
    }

    /// `p ∈ window` (absolute time).
    pub fn restrict(&mut self, p: Point, window: Interval) -> Result<(), Inconsistent> {
        let mut changed = Vec::new();
        if window.lb > self.lb[p] {
            self.lb[p] = window.lb;
            changed.push(p);
        }
        if let Some(u) = window.ub
            && u < self.ub[p]
        {
            self.ub[p] = u;
            changed.push(p);
        }
        self.propagate(changed)
    }

    /// `bounds.lb ≤ to − from ≤ bounds.ub`.
    pub fn constrain(
        &mut self,
        from: Point,
        to: Point,
        bounds: Interval,
    ) -> Result<(), Inconsistent> {
        if let Some(u) = bounds.ub {
            self.edge(from, to, u);
        }
        self.edge(to, from, -bounds.lb);
        self.propagate(vec![from, to])
    }

    fn edge(&mut self, u: Point, v: Point, w: i64) {
        self.out[u].push((v, w));
        self.inn[v].push((u, w));
    }

    fn propagate(&mut self, mut queue: Vec<Point>) -> Result<(), Inconsistent> {
        while let Some(p) = queue.pop() {
            if self.lb[p] > self.ub[p] {
                return Err(Inconsistent);
            }
            for i in 0..self.out[p].len() {
                let (v, w) = self.out[p][i];
                let nu = self.ub[p].saturating_add(w);
                if nu < self.ub[v] {
                    self.ub[v] = nu;
                    self.propagations += 1;
                    if nu < self.lb[v] {
                        return Err(Inconsistent);
                    }
                    queue.push(v);
                }
            }
            for i in 0..self.inn[p].len() {
                let (u, w) = self.inn[p][i];
                let nl = self.lb[p].saturating_sub(w);
                if nl > self.lb[u] {
                    self.lb[u] = nl;
                    self.propagations += 1;
                    if nl > self.ub[u] {
                        return Err(Inconsistent);
                    }
                    queue.push(u);
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constraints_tighten_bounds_and_cycles_are_found() {
        let mut s = Stn::new(100);
        let (a, b) = (s.add_point(), s.add_point());
        s.restrict(a, Interval::new(10, Some(20))).unwrap();
        s.constrain(a, b, Interval::new(5, Some(7))).unwrap();
        assert_eq!(s.bounds(b), Interval::new(15, Some(27)));
        s.restrict(b, Interval::new(0, Some(16))).unwrap();
        assert_eq!(s.bounds(a), Interval::new(10, Some(11)));
        assert_eq!(s.constrain(b, a, Interval::new(1, None)), Err(Inconsistent));
    }
}
