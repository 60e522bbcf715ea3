//! Federations: finite unions of zones of one dimension, with subtraction, inclusion and
//! reduction.

use super::bound::Bound;
use super::dbm::Dbm;

/// A union of DBMs of the same dim. Members are never empty. `add`, and the operations
/// built on it (`union`, `intersect`, `up`, `down`, `constrain`, `reset`, `free`,
/// `extrapolate_max`, `reduce`), keep no member inside another; subtraction may leave
/// overlapping pieces. The representation is not unique: compare with
/// [`Federation::set_eq`], not `==`.
#[derive(Clone, PartialEq, Eq, Debug)]
pub struct Federation {
    dim: usize,
    zones: Vec<Dbm>,
}

impl Federation {
    /// The empty set.
    pub fn empty(dim: usize) -> Federation {
        assert!(dim >= 1, "a federation has at least the reference clock");
        Federation { dim, zones: Vec::new() }
    }

    /// The union of the given zones (with inclusion pruning).
    pub fn from_zones(dim: usize, zones: impl IntoIterator<Item = Dbm>) -> Federation {
        let mut f = Federation::empty(dim);
        for z in zones {
            f.add(z);
        }
        f
    }

    /// The members, by value.
    pub fn into_zones(self) -> Vec<Dbm> {
        self.zones
    }

    /// The set of one zone.
    pub fn from_dbm(z: Dbm) -> Federation {
        let dim = z.dim();
        let zones = if z.is_empty() { Vec::new() } else { vec![z] };
        Federation { dim, zones }
    }

    /// All valuations.
    pub fn universe(dim: usize) -> Federation {
        Federation::from_dbm(Dbm::universe(dim))
    }

    /// The number of clocks plus one.
    #[inline]
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Whether the set has no point.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.zones.is_empty()
    }

    /// The members.
    #[inline]
    pub fn zones(&self) -> &[Dbm] {
        &self.zones
    }

    /// The number of members.
    #[inline]
    pub fn len(&self) -> usize {
        self.zones.len()
    }

    /// Union with one zone, with inclusion pruning: `z` is dropped if it lies inside a
    /// member, and the members inside `z` are dropped.
    pub fn add(&mut self, z: Dbm) {
        debug_assert_eq!(z.dim(), self.dim);
        if z.is_empty() || self.zones.iter().any(|m| z.is_subset_of(m)) {
            return;
        }
        self.zones.retain(|m| !m.is_subset_of(&z));
        self.zones.push(z);
    }

    /// Union with another federation.
    pub fn union(&mut self, other: &Federation) {
        for z in &other.zones {
            self.add(z.clone());
        }
    }

    /// Intersection with one zone.
    pub fn intersect_dbm(&self, z: &Dbm) -> Federation {
        let mut out = Federation::empty(self.dim);
        for m in &self.zones {
            if z.is_subset_of(m) {
                return Federation::from_dbm(z.clone());
            }
            if !m.may_intersect(z) {
                continue;
            }
            let mut t = m.clone();
            if t.intersect(z) {
                out.add(t);
            }
        }
        out
    }

    /// Intersection.
    pub fn intersect(&self, other: &Federation) -> Federation {
        let mut out = Federation::empty(self.dim);
        for b in &other.zones {
            self.intersect_dbm(b).into_zones().into_iter().for_each(|z| out.add(z));
        }
        out
    }

    /// `self \ z`.
    pub fn subtract_dbm(&self, z: &Dbm) -> Federation {
        let mut out = self.clone();
        out.subtract_dbm_mut(z);
        out
    }

    /// `self := self \ z`; members that miss `z` stay where they are, uncopied.
    fn subtract_dbm_mut(&mut self, z: &Dbm) {
        if z.is_empty() || self.zones.iter().all(|m| !m.may_intersect(z)) {
            return;
        }
        if z.is_universe() {
            // (nothing is left, and the universe's constraints need not be computed)
            self.zones.clear();
            return;
        }
        let cs = z.constraints();
        let old = std::mem::take(&mut self.zones);
        for m in old {
            if m.may_intersect(z) {
                subtract_into(&m, z, &cs, &mut self.zones);
            } else {
                self.zones.push(m);
            }
        }
    }

    /// `self \ other`.
    pub fn subtract(&self, other: &Federation) -> Federation {
        let mut out = self.clone();
        for z in &other.zones {
            if out.is_empty() {
                break;
            }
            out.subtract_dbm_mut(z);
        }
        out
    }

    /// Whether `z ⊆ self` (exact, by subtraction).
    pub fn contains_dbm(&self, z: &Dbm) -> bool {
        if z.is_empty() || self.zones.iter().any(|m| z.is_subset_of(m)) {
            return true;
        }
        let mut rest = Federation::from_dbm(z.clone());
        for m in &self.zones {
            rest.subtract_dbm_mut(m);
            if rest.is_empty() {
                return true;
            }
        }
        false
    }

    /// Whether `self ⊆ other`.
    pub fn is_subset_of(&self, other: &Federation) -> bool {
        self.zones.iter().all(|z| other.contains_dbm(z))
    }

    /// Whether both denote the same set of points.
    pub fn set_eq(&self, other: &Federation) -> bool {
        self.is_subset_of(other) && other.is_subset_of(self)
    }

    /// Applies a zone operation to every member and rebuilds with inclusion pruning.
    fn map(&mut self, f: impl Fn(&mut Dbm)) {
        let old = std::mem::take(&mut self.zones);
        for mut z in old {
            f(&mut z);
            self.add(z);
        }
    }

    /// The future of every point.
    pub fn up(&mut self) {
        self.map(Dbm::up);
    }

    /// The past of every point (clocks stay `≥ 0`).
    pub fn down(&mut self) {
        self.map(Dbm::down);
    }

    /// Adds `x_i - x_j ≺ b` to every member.
    pub fn constrain(&mut self, i: usize, j: usize, b: Bound) {
        self.map(|z| {
            z.constrain(i, j, b);
        });
    }

    /// The assignment `x := value` on every point.
    pub fn reset(&mut self, x: usize, value: i32) {
        self.map(|z| z.reset(x, value));
    }

    /// Makes `x` unconstrained.
    pub fn free(&mut self, x: usize) {
        self.map(|z| z.free(x));
    }

    /// Max-constant extrapolation of every member.
    pub fn extrapolate_max(&mut self, max: &[i32]) {
        self.map(|z| z.extrapolate_max(max));
    }

    /// Removes members included in other members, and replaces two members by their
    /// convex hull when the hull is exactly their union.
    pub fn reduce(&mut self) {
        self.prune_included();
        // Passes over all pairs until one merges nothing (a merge can enable others).
        let mut merged = true;
        while merged {
            merged = self.merge_pass();
        }
    }

    /// One pass of [`Federation::reduce`]'s merging; whether something merged.
    fn merge_pass(&mut self) -> bool {
        let mut merged = false;
        // Per member: its topological closure (members whose closures are disjoint have a
        // disconnected union, which no hull equals) and its minimal constraints.
        let mut cl: Vec<Dbm> = self.zones.iter().map(Dbm::closure).collect();
        let mut cs: Vec<Vec<(usize, usize, Bound)>> =
            self.zones.iter().map(Dbm::constraints).collect();
        let mut a = 0;
        while a < self.zones.len() {
            let mut b = a + 1;
            while b < self.zones.len() {
                let hull = if cl[a].may_intersect(&cl[b]) {
                    exact_hull(&self.zones[a], &cs[a], &self.zones[b])
                } else {
                    None
                };
                let Some(hull) = hull else {
                    b += 1;
                    continue;
                };
                merged = true;
                self.zones.swap_remove(b);
                cl.swap_remove(b);
                cs.swap_remove(b);
                let keep: Vec<bool> = self
                    .zones
                    .iter()
                    .enumerate()
                    .map(|(k, m)| k == a || !m.is_subset_of(&hull))
                    .collect();
                cl[a] = hull.closure();
                cs[a] = hull.constraints();
                self.zones[a] = hull;
                retain_flags(&mut self.zones, &keep);
                retain_flags(&mut cl, &keep);
                retain_flags(&mut cs, &keep);
                // Members before `a` inside the hull are gone: find the hull again.
                a -= keep[..a].iter().filter(|k| !**k).count();
                b = a + 1;
            }
            a += 1;
        }
        merged
    }

    /// Whether the valuation `v` (with `v[0] == 0`) lies in some member.
    pub fn contains_point(&self, v: &[f64]) -> bool {
        self.zones.iter().any(|z| z.contains_point(v))
    }

    /// The members printed with [`Dbm::fmt_with`], joined by ` || `; `false` when empty.
    pub fn fmt_with(&self, names: &[&str]) -> String {
        if self.zones.is_empty() {
            return "false".to_string();
        }
        let parts: Vec<String> = self.zones.iter().map(|z| z.fmt_with(names)).collect();
        if parts.len() == 1 {
            parts.into_iter().next().unwrap_or_default()
        } else {
            parts.iter().map(|p| format!("({p})")).collect::<Vec<_>>().join(" || ")
        }
    }

    /// Removes the members included in other members (the first of equal members stays).
    /// O(len²) inclusion tests of O(dim²) each.
    pub fn prune_included(&mut self) {
        let old = std::mem::take(&mut self.zones);
        for z in old {
            self.add(z);
        }
    }

    /// Pushes a zone without inclusion pruning (the caller knows it is not redundant, or
    /// will call [`Federation::reduce`]). Empty zones are dropped.
    pub fn push_unpruned(&mut self, z: Dbm) {
        debug_assert_eq!(z.dim(), self.dim);
        if !z.is_empty() {
            self.zones.push(z);
        }
    }
}

/// Keeps the elements whose flag is true.
fn retain_flags<T>(v: &mut Vec<T>, keep: &[bool]) {
    let mut it = keep.iter();
    v.retain(|_| *it.next().unwrap_or(&true));
}

/// The convex hull of `za` (with its minimal constraints `cs`) and `zb` if it is exactly
/// their union: every piece of `hull \ za` lies inside `zb`.
fn exact_hull(za: &Dbm, cs: &[(usize, usize, Bound)], zb: &Dbm) -> Option<Dbm> {
    let hull = za.convex_hull(zb);
    let mut rest = hull.clone();
    for &(i, j, b) in cs {
        if rest.get(i, j) <= b {
            continue;
        }
        if rest.meets(j, i, b.negate()) {
            let mut piece = rest.clone();
            piece.constrain(j, i, b.negate());
            if !piece.is_subset_of(zb) {
                return None;
            }
        }
        if !rest.constrain(i, j, b) {
            break;
        }
    }
    Some(hull)
}

/// `m \ z` as disjoint zones pushed on `out`: for each constraint `c_k` of `z` (given as a
/// minimal set `cs`) not already implied, the piece `m ∧ c_1 ∧ … ∧ c_{k-1} ∧ ¬c_k`.
/// When `m ∩ z = ∅` (found when the rest becomes empty), `m` itself is pushed instead of
/// its pieces.
pub(crate) fn subtract_into(m: &Dbm, z: &Dbm, cs: &[(usize, usize, Bound)], out: &mut Vec<Dbm>) {
    if !m.may_intersect(z) {
        out.push(m.clone());
        return;
    }
    let start = out.len();
    let mut rest = m.clone();
    for &(i, j, b) in cs {
        if rest.get(i, j) <= b {
            continue;
        }
        if rest.meets(j, i, b.negate()) {
            let mut piece = rest.clone();
            piece.constrain(j, i, b.negate());
            out.push(piece);
        }
        if !rest.constrain(i, j, b) {
            out.truncate(start);
            out.push(m.clone());
            return;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn zone(cs: &[(usize, usize, Bound)]) -> Dbm {
        Dbm::from_constraints(3, cs)
    }

    #[test]
    fn subtract_and_contain() {
        // [0,4]² minus [1,2]² leaves points like (0.5, 1.5) and (1.5, 3) but not (1.5, 1.5).
        let sq = |a: i32, b: i32| {
            zone(&[
                (0, 1, Bound::le(-a)),
                (1, 0, Bound::le(b)),
                (0, 2, Bound::le(-a)),
                (2, 0, Bound::le(b)),
            ])
        };
        let big = Federation::from_dbm(sq(0, 4));
        let d = big.subtract_dbm(&sq(1, 2));
        assert!(d.contains_point(&[0.0, 0.5, 1.5]) && d.contains_point(&[0.0, 1.5, 3.0]));
        assert!(!d.contains_point(&[0.0, 1.5, 1.5]) && !d.contains_point(&[0.0, 2.0, 1.0]));
        assert!(!d.contains_dbm(&sq(1, 2)) && d.contains_dbm(&sq(3, 4)));
        let mut back = d.clone();
        back.add(sq(1, 2));
        assert!(back.set_eq(&big));
        back.reduce();
        assert_eq!(back.len(), 1);
    }

    #[test]
    fn no_clocks() {
        let u = Federation::universe(1);
        assert!(!u.is_empty() && u.contains_point(&[0.0]));
        assert_eq!(u.fmt_with(&["0"]), "true");
        let mut d = u.clone();
        d.up();
        d.down();
        assert!(d.set_eq(&u));
        assert!(Federation::pred_t(&u, &Federation::empty(1)).set_eq(&u));
        assert!(Federation::pred_t(&u, &u).is_empty());
        assert!(u.subtract(&u).is_empty());
    }

    #[test]
    fn the_universe_subtracted_leaves_nothing() {
        let mut diagonal = Dbm::zero(3);
        diagonal.up();
        for f in [
            Federation::universe(3),
            Federation::from_dbm(diagonal),
            Federation::from_zones(
                3,
                [zone(&[(1, 0, Bound::le(2))]), zone(&[(0, 2, Bound::lt(-4))])],
            ),
        ] {
            assert!(f.subtract(&Federation::universe(3)).is_empty());
            assert!(f.subtract_dbm(&Dbm::universe(3)).is_empty());
        }
    }

    #[test]
    fn add_prunes() {
        let mut f = Federation::empty(3);
        f.add(zone(&[(1, 0, Bound::le(1))]));
        f.add(zone(&[(1, 0, Bound::le(2))]));
        f.add(zone(&[(1, 0, Bound::lt(2))]));
        assert_eq!(f.len(), 1);
        assert_eq!(f.fmt_with(&["0", "x", "y"]), "x<=2");
    }

    #[test]
    fn pred_t_strictness() {
        let names = ["0", "x"];
        let z = |cs: &[(usize, usize, Bound)]| Federation::from_dbm(Dbm::from_constraints(2, cs));
        // G = x >= 2, B = x > 1 and x < 2... B = (1,2): from x <= 1 one must cross B.
        let g = z(&[(0, 1, Bound::le(-2))]);
        let b = z(&[(0, 1, Bound::lt(-1)), (1, 0, Bound::lt(2))]);
        assert_eq!(Federation::pred_t(&g, &b).fmt_with(&names), "x>=2");
        // B = x == 1 only: from x < 1 one must pass x = 1.
        let b = z(&[(0, 1, Bound::le(-1)), (1, 0, Bound::le(1))]);
        assert_eq!(Federation::pred_t(&g, &b).fmt_with(&names), "x>1");
        // G = x >= 1, B = x > 1: x = 1 is reached before B, so x <= 1 is won too.
        let g = z(&[(0, 1, Bound::le(-1))]);
        let b = z(&[(0, 1, Bound::lt(-1))]);
        assert_eq!(Federation::pred_t(&g, &b).fmt_with(&names), "x<=1");
        assert_eq!(Federation::pred_t(&g, &Federation::empty(2)).fmt_with(&names), "true");
    }
}
