//! Difference bound matrices: one convex zone, kept canonical (shortest-path closed) or empty.

// Matrix code reads best with explicit indices.
#![allow(clippy::needless_range_loop)]

use super::bound::Bound;

/// A zone over `dim - 1` clocks `x1..x_{dim-1}`; index 0 is the reference clock (always 0).
///
/// Entry `(i, j)` bounds `x_i - x_j`. The matrix is stored row-major in one flat vector and
/// is always canonical (every entry is the tightest bound implied by the others), or empty.
/// Every empty DBM of a dimension has the same matrix (all entries `< 0`), so the derived
/// `PartialEq` and `Hash` are equality and hashing of the sets of points.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub struct Dbm {
    dim: usize,
    m: Vec<Bound>,
}

impl Dbm {
    /// All valuations with every clock `≥ 0`.
    pub fn universe(dim: usize) -> Dbm {
        assert!(dim >= 1, "a DBM has at least the reference clock");
        let mut m = vec![Bound::INF; dim * dim];
        for j in 0..dim {
            m[j] = Bound::LE_ZERO;
            m[j * dim + j] = Bound::LE_ZERO;
        }
        Dbm { dim, m }
    }

    /// The single valuation where every clock is 0.
    pub fn zero(dim: usize) -> Dbm {
        assert!(dim >= 1, "a DBM has at least the reference clock");
        Dbm { dim, m: vec![Bound::LE_ZERO; dim * dim] }
    }

    /// The empty zone.
    pub fn empty(dim: usize) -> Dbm {
        assert!(dim >= 1, "a DBM has at least the reference clock");
        Dbm { dim, m: vec![Bound::LT_ZERO; dim * dim] }
    }

    /// The number of clocks plus one (the reference clock).
    #[inline]
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The bound on `x_i - x_j`.
    #[inline]
    pub fn get(&self, i: usize, j: usize) -> Bound {
        self.m[i * self.dim + j]
    }

    /// The whole matrix, row-major.
    #[inline]
    pub fn as_slice(&self) -> &[Bound] {
        &self.m
    }

    /// Whether the zone has no point.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.m[0] < Bound::LE_ZERO
    }

    /// Whether the zone is the universe (every clock `≥ 0`, nothing more).
    pub fn is_universe(&self) -> bool {
        let d = self.dim;
        self.m.iter().enumerate().all(|(k, &b)| {
            let (i, j) = (k / d, k % d);
            b == if i == 0 || i == j { Bound::LE_ZERO } else { Bound::INF }
        })
    }

    fn set_empty(&mut self) {
        self.m.fill(Bound::LT_ZERO);
    }

    /// Adds `x_i - x_j ≺ b` and restores the canonical form incrementally in O(dim²).
    /// Returns false (and the zone becomes empty) if no point is left.
    pub fn constrain(&mut self, i: usize, j: usize, b: Bound) -> bool {
        let n = self.dim;
        debug_assert!(i < n && j < n);
        if self.is_empty() {
            return false;
        }
        if i == j {
            if b < Bound::LE_ZERO {
                self.set_empty();
                return false;
            }
            return true;
        }
        let old = self.m[i * n + j];
        if b >= old {
            return true;
        }
        if b.add(self.m[j * n + i]) < Bound::LE_ZERO {
            self.set_empty();
            return false;
        }
        // Every new shortest path uses the new edge i→j once: k→i→j→l. Row j never changes
        // (b + D[j][i] ≥ 0), and a row k whose bound k→j does not improve keeps all its
        // entries (D[k][j] + D[j][l] ≥ D[k][l] already held).
        for k in 0..n {
            let dki = self.m[k * n + i];
            if dki.is_inf() {
                continue;
            }
            let t = dki.add(b);
            // (Row i is still the old one: D[i][j] is set when k = i comes.)
            if t >= self.m[k * n + j] {
                continue;
            }
            for l in 0..n {
                let s = t.add(self.m[j * n + l]);
                if s < self.m[k * n + l] {
                    self.m[k * n + l] = s;
                }
            }
        }
        true
    }

    /// Whether the zone has a point with `x_i - x_j ≺ b`, in O(1) (on a canonical matrix,
    /// one constraint empties the zone exactly when it closes a negative cycle with the
    /// opposite entry).
    #[inline]
    pub fn meets(&self, i: usize, j: usize, b: Bound) -> bool {
        if self.is_empty() {
            return false;
        }
        if i == j {
            return b >= Bound::LE_ZERO;
        }
        b.add(self.get(j, i)) >= Bound::LE_ZERO
    }

    /// Shortest-path closure (Floyd–Warshall), O(dim³). Returns false (and empties the
    /// zone) on a negative cycle.
    fn close(&mut self) -> bool {
        let n = self.dim;
        for k in 0..n {
            for i in 0..n {
                let dik = self.m[i * n + k];
                if i == k || dik.is_inf() {
                    continue;
                }
                for j in 0..n {
                    let s = dik.add(self.m[k * n + j]);
                    if s < self.m[i * n + j] {
                        self.m[i * n + j] = s;
                    }
                }
                if self.m[i * n + i] < Bound::LE_ZERO {
                    self.set_empty();
                    return false;
                }
            }
        }
        true
    }

    /// Intersects with `other` (same dim). Returns false if the result is empty.
    pub fn intersect(&mut self, other: &Dbm) -> bool {
        debug_assert_eq!(self.dim, other.dim);
        if self.is_empty() {
            return false;
        }
        if other.is_empty() {
            self.set_empty();
            return false;
        }
        let n = self.dim;
        let tighter = self.m.iter().zip(&other.m).filter(|(a, b)| b < a).count();
        if tighter == 0 {
            return true;
        }
        if tighter < n {
            for i in 0..n {
                for j in 0..n {
                    let b = other.m[i * n + j];
                    if b < self.m[i * n + j] && !self.constrain(i, j, b) {
                        return false;
                    }
                }
            }
            return true;
        }
        for (a, &b) in self.m.iter_mut().zip(&other.m) {
            if b < *a {
                *a = b;
            }
        }
        self.close()
    }

    /// The future: lets time pass (removes the upper bounds of the clocks).
    pub fn up(&mut self) {
        if self.is_empty() {
            return;
        }
        let n = self.dim;
        for i in 1..n {
            self.m[i * n] = Bound::INF;
        }
    }

    /// The past: `{ v ≥ 0 | ∃d ≥ 0, v + d ∈ Z }`. Lower bounds are removed except those
    /// implied by the differences between clocks and the non-negativity of the clocks.
    pub fn down(&mut self) {
        if self.is_empty() {
            return;
        }
        let n = self.dim;
        for i in 1..n {
            let mut b = Bound::LE_ZERO;
            for j in 1..n {
                let dji = self.m[j * n + i];
                if dji < b {
                    b = dji;
                }
            }
            self.m[i] = b;
        }
    }

    /// The assignment `x := value` (`value ≥ 0`, `x ≥ 1`).
    pub fn reset(&mut self, x: usize, value: i32) {
        debug_assert!(x >= 1 && x < self.dim && value >= 0);
        if self.is_empty() {
            return;
        }
        let n = self.dim;
        let up = Bound::le(value);
        let lo = Bound::le(-value);
        for y in 0..n {
            if y == x {
                continue;
            }
            self.m[x * n + y] = up.add(self.m[y]);
            self.m[y * n + x] = self.m[y * n].add(lo);
        }
        self.m[x] = lo;
        self.m[x * n] = up;
        self.m[x * n + x] = Bound::LE_ZERO;
    }

    /// Makes `x` unconstrained (any value `≥ 0`).
    pub fn free(&mut self, x: usize) {
        debug_assert!(x >= 1 && x < self.dim);
        if self.is_empty() {
            return;
        }
        let n = self.dim;
        for y in 0..n {
            if y == x {
                continue;
            }
            self.m[x * n + y] = Bound::INF;
            self.m[y * n + x] = self.m[y * n];
        }
    }

    /// Whether `self ⊆ other`.
    pub fn is_subset_of(&self, other: &Dbm) -> bool {
        debug_assert_eq!(self.dim, other.dim);
        if self.is_empty() {
            return true;
        }
        if other.is_empty() {
            return false;
        }
        self.m.iter().zip(&other.m).all(|(a, b)| a <= b)
    }

    /// Whether `self ∩ other ≠ ∅`.
    pub fn intersects(&self, other: &Dbm) -> bool {
        debug_assert_eq!(self.dim, other.dim);
        if self.is_empty() || other.is_empty() {
            return false;
        }
        if !self.may_intersect(other) {
            return false;
        }
        if self.is_subset_of(other) || other.is_subset_of(self) {
            return true;
        }
        let mut t = self.clone();
        t.intersect(other)
    }

    /// A cheap necessary condition for `self ∩ other ≠ ∅`, O(dim²): both are non-empty and
    /// no cycle `i → j → i` taking one edge from each matrix is negative. (Not sufficient:
    /// a negative cycle of the intersection may need four clocks, see [`Dbm::intersects`].)
    pub fn may_intersect(&self, other: &Dbm) -> bool {
        debug_assert_eq!(self.dim, other.dim);
        if self.is_empty() || other.is_empty() {
            return false;
        }
        let n = self.dim;
        for i in 0..n {
            for j in (i + 1)..n {
                if self.m[i * n + j].add(other.m[j * n + i]) < Bound::LE_ZERO
                    || other.m[i * n + j].add(self.m[j * n + i]) < Bound::LE_ZERO
                {
                    return false;
                }
            }
        }
        true
    }

    /// Classic max-constant extrapolation (`Extra_M`) with one constant per clock
    /// (`max[0]` is unused; a negative constant means the clock is never compared, and the
    /// clock is then forgotten entirely). Bounds above `max[i]` on `x_i - x_j` become `∞`
    /// and bounds below `-max[j]` become `< -max[j]`; the result is closed again.
    pub fn extrapolate_max(&mut self, max: &[i32]) {
        self.extrapolate(max, false);
    }

    /// `Extra+_M` (Behrmann, Bouyer, Larsen, Pelánek 2006): `Extra_M`, and besides
    /// every bound `x_i - x_j` is forgotten once `x_i` (or `x_j`, for `i ≠ 0`) is above
    /// its constant: a clock past its constant is compared with nothing any more. The
    /// result lies within the region closure of the zone (`Extra_M ⊆ Extra+_M ⊆
    /// Closure_M`), so it is as sound as `Extra_M` for networks without clock
    /// differences. Same conventions as [`Dbm::extrapolate_max`].
    pub fn extrapolate_max_plus(&mut self, max: &[i32]) {
        self.extrapolate(max, true);
    }

    /// `Extra_M`, or `Extra+_M` with `plus`: a clock is "gone" when it is never
    /// compared (`max < 0`) or, for `Extra+_M`, when its lower bound is above its
    /// constant; every bound from a gone clock, and every difference with one, is
    /// forgotten. Row 0 is read before it is changed (the last loop).
    fn extrapolate(&mut self, max: &[i32], plus: bool) {
        let n = self.dim;
        assert!(max.len() >= n, "one max constant per clock");
        if self.is_empty() {
            return;
        }
        let gone =
            |m: &[Bound], k: usize| k != 0 && (max[k] < 0 || (plus && -m[k].constant() > max[k]));
        let mut modified = false;
        for i in 1..n {
            let gone_i = gone(&self.m, i);
            for j in 0..n {
                let b = self.m[i * n + j];
                if i == j || b.is_inf() {
                    continue;
                }
                let c = b.constant();
                let nb = if gone_i || c > max[i] || gone(&self.m, j) {
                    Bound::INF
                } else if j != 0 && -c > max[j] {
                    Bound::lt(-max[j])
                } else {
                    continue;
                };
                self.m[i * n + j] = nb;
                modified = true;
            }
        }
        for j in 1..n {
            let b = self.m[j];
            if b == Bound::LE_ZERO {
                continue;
            }
            let nb = if max[j] < 0 {
                Bound::LE_ZERO
            } else if -b.constant() > max[j] {
                Bound::lt(-max[j])
            } else {
                continue;
            };
            self.m[j] = nb;
            modified = true;
        }
        if modified {
            self.close();
        }
    }

    /// Whether the valuation `v` (with `v[0] == 0`) lies in the zone. Exact for dyadic
    /// coordinates (integers, halves, quarters) of moderate size.
    pub fn contains_point(&self, v: &[f64]) -> bool {
        let n = self.dim;
        debug_assert!(v.len() >= n && v[0] == 0.0);
        if self.is_empty() {
            return false;
        }
        (0..n).all(|i| (0..n).all(|j| i == j || self.m[i * n + j].admits(v[i] - v[j])))
    }

    /// The smallest zone containing both (the entrywise maximum of two canonical DBMs,
    /// which is canonical). Not the union: it may contain points of neither.
    pub fn convex_hull(&self, other: &Dbm) -> Dbm {
        debug_assert_eq!(self.dim, other.dim);
        if self.is_empty() {
            return other.clone();
        }
        if other.is_empty() {
            return self.clone();
        }
        let m = self.m.iter().zip(&other.m).map(|(&a, &b)| a.max(b)).collect();
        Dbm { dim: self.dim, m }
    }

    /// The topological closure: every strict bound made non-strict (canonical again).
    pub fn closure(&self) -> Dbm {
        if self.is_empty() {
            return self.clone();
        }
        let m = self
            .m
            .iter()
            .map(|&b| if b.is_strict() { Bound::le(b.constant()) } else { b })
            .collect();
        Dbm { dim: self.dim, m }
    }

    /// Whether the stored matrix is canonical (closed), for tests and debug assertions.
    pub fn is_canonical(&self) -> bool {
        if self.is_empty() {
            return *self == Dbm::empty(self.dim);
        }
        let n = self.dim;
        (0..n).all(|i| {
            self.m[i * n + i] == Bound::LE_ZERO
                && self.m[i] <= Bound::LE_ZERO
                && (0..n).all(|j| {
                    (0..n).all(|k| self.m[i * n + k].add(self.m[k * n + j]) >= self.m[i * n + j])
                })
        })
    }

    /// Builds a zone from constraints `x_i - x_j ≺ b` on top of the universe.
    pub fn from_constraints(dim: usize, cs: &[(usize, usize, Bound)]) -> Dbm {
        let mut z = Dbm::universe(dim);
        for &(i, j, b) in cs {
            if !z.constrain(i, j, b) {
                break;
            }
        }
        z
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn z2(cs: &[(usize, usize, Bound)]) -> Dbm {
        Dbm::from_constraints(3, cs)
    }

    #[test]
    fn basics() {
        let u = Dbm::universe(3);
        assert!(u.is_canonical() && !u.is_empty() && u.is_universe());
        assert!(Dbm::zero(3).is_canonical() && Dbm::zero(3).is_subset_of(&u));
        assert!(Dbm::empty(3).is_empty() && Dbm::empty(3).is_subset_of(&Dbm::zero(3)));
        let mut z = Dbm::zero(3);
        z.up();
        assert!(z.contains_point(&[0.0, 2.5, 2.5]) && !z.contains_point(&[0.0, 2.5, 2.0]));
    }

    #[test]
    fn universe_is_told_apart() {
        let mut up = Dbm::zero(3);
        up.up();
        for (z, universe) in [
            (Dbm::universe(3), true),
            (Dbm::universe(1), true),
            (Dbm::zero(3), false),
            (Dbm::empty(3), false),
            (up, false),
            (z2(&[(1, 0, Bound::le(3))]), false),
            (z2(&[(1, 2, Bound::lt(7))]), false),
        ] {
            assert_eq!(z.is_universe(), universe, "{z:?}");
        }
    }

    #[test]
    fn constrain_and_close() {
        // x <= 3, y - x < 2  ⇒  y < 5
        let z = z2(&[(1, 0, Bound::le(3)), (2, 1, Bound::lt(2))]);
        assert!(z.is_canonical());
        assert_eq!(z.get(2, 0), Bound::lt(5));
        let mut e = z.clone();
        assert!(!e.constrain(0, 2, Bound::le(-5)));
        assert!(e.is_empty() && e == Dbm::empty(3));
        let mut f = z.clone();
        assert!(f.constrain(0, 2, Bound::lt(-4)));
        assert!(f.contains_point(&[0.0, 3.0, 4.5]) && !f.contains_point(&[0.0, 2.5, 4.5]));
    }

    #[test]
    fn down_keeps_clocks_nonnegative() {
        // x - y = 2, y in [1,2]: past is x - y = 2, y <= 2 (y >= 0 hence x >= 2)
        let mut z = z2(&[
            (1, 2, Bound::le(2)),
            (2, 1, Bound::le(-2)),
            (0, 2, Bound::le(-1)),
            (2, 0, Bound::le(2)),
        ]);
        z.down();
        assert!(z.is_canonical());
        assert_eq!(z.get(0, 1), Bound::le(-2));
        assert!(z.contains_point(&[0.0, 2.0, 0.0]) && !z.contains_point(&[0.0, 1.5, -0.5]));
    }

    #[test]
    fn reset_free_extrapolate() {
        let mut z = z2(&[(1, 0, Bound::le(3)), (0, 1, Bound::le(-1)), (2, 1, Bound::le(0))]);
        z.reset(2, 1);
        assert!(z.is_canonical() && z.contains_point(&[0.0, 2.0, 1.0]));
        z.free(1);
        assert!(z.is_canonical() && z.contains_point(&[0.0, 7.0, 1.0]));
        let mut w = z2(&[(0, 1, Bound::le(-7)), (1, 0, Bound::le(9))]);
        w.extrapolate_max(&[0, 5, 5]);
        assert_eq!(w.get(0, 1), Bound::lt(-5));
        assert!(w.get(1, 0).is_inf());
    }
}
