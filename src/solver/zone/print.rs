//! Minimal constraint sets of zones, and printing zones and federations as clock
//! constraints in UPPAAL's syntax (`x<=3 && y-x<2`).

// Matrix code reads best with explicit indices.
#![allow(clippy::needless_range_loop)]

use super::bound::Bound;
use super::dbm::Dbm;

impl Dbm {
    /// A minimal set of constraints `x_i - x_j ≺ b` whose conjunction, with the implicit
    /// `x ≥ 0` of every clock, is the zone (after Larsen et al., 1997: clocks whose
    /// differences are fixed form classes, written as equalities `x_j - x_r = c` to the
    /// class's smallest clock `r`, each as two opposite bounds; between classes, an edge is
    /// kept unless a two-edge path through a third class implies it). O(dim³).
    /// Empty for the universe; for an empty zone, the single unsatisfiable `0 - 0 < 0`.
    pub fn constraints(&self) -> Vec<(usize, usize, Bound)> {
        let n = self.dim();
        if self.is_empty() {
            return vec![(0, 0, Bound::LT_ZERO)];
        }
        // rep[i]: the smallest clock whose difference to i is fixed; each class is written
        // as equalities to its representative (a pair of opposite non-strict bounds).
        let mut rep: Vec<usize> = (0..n).collect();
        // A zone of a game's state has a bound or two per clock, most of them kept.
        let mut out = Vec::with_capacity(2 * n);
        for i in 0..n {
            if rep[i] != i {
                continue;
            }
            for j in (i + 1)..n {
                if rep[j] == j && self.get(i, j).add(self.get(j, i)) == Bound::LE_ZERO {
                    rep[j] = i;
                    out.push((j, i, self.get(j, i)));
                    out.push((i, j, self.get(i, j)));
                }
            }
        }
        let reps: Vec<usize> = (0..n).filter(|&i| rep[i] == i).collect();
        for &i in &reps {
            for &j in &reps {
                let b = self.get(i, j);
                if i == j || b.is_inf() {
                    continue;
                }
                // `x ≥ 0` is implicit: a lower bound of class j is implied when some clock of
                // the class has the bound `0 - x ≤ 0` (paths through these implicit edges are
                // never tighter than D's own, so the test below stays exact).
                if i == 0 && (j..n).any(|m| rep[m] == j && self.get(0, m) == Bound::LE_ZERO) {
                    continue;
                }
                let implied = reps
                    .iter()
                    .any(|&k| k != i && k != j && self.get(i, k).add(self.get(k, j)) <= b);
                if !implied {
                    out.push((i, j, b));
                }
            }
        }
        out
    }

    /// The zone as a conjunction in UPPAAL syntax, e.g. `x<=3 && y-x<2`; `true` for the
    /// universe and `false` for the empty zone. `names[i]` names clock `i` (`names[0]`
    /// unused); missing names print as `x1`, `x2`, …
    pub fn fmt_with(&self, names: &[&str]) -> String {
        if self.is_empty() {
            return "false".to_string();
        }
        let name = |i: usize| -> String {
            names.get(i).map(|s| s.to_string()).unwrap_or_else(|| format!("x{i}"))
        };
        let cs = self.constraints();
        let mut atoms: Vec<(u8, usize, usize, String)> = Vec::new();
        let mut used = vec![false; cs.len()];
        for (a, &(i, j, b)) in cs.iter().enumerate() {
            if used[a] {
                continue;
            }
            used[a] = true;
            // An equality: the reverse bound is present with the opposite constant.
            let rev = cs.iter().enumerate().position(|(k, &(p, q, c))| {
                !used[k]
                    && p == j
                    && q == i
                    && !b.is_strict()
                    && !c.is_strict()
                    && c.constant() == -b.constant()
            });
            if let Some(k) = rev {
                used[k] = true;
                let (p, q, c) = if i == 0 { (j, 0, -b.constant()) } else { (i, j, b.constant()) };
                let text = if q == 0 {
                    format!("{}=={}", name(p), c)
                } else if c == 0 {
                    format!("{}=={}", name(p.min(q)), name(p.max(q)))
                } else {
                    format!("{}-{}=={}", name(p), name(q), c)
                };
                atoms.push(if q == 0 { (0, p, 0, text) } else { (1, p.min(q), p.max(q), text) });
                continue;
            }
            let op = if b.is_strict() { "<" } else { "<=" };
            let text = if j == 0 {
                format!("{}{}{}", name(i), op, b.constant())
            } else if i == 0 {
                let op = if b.is_strict() { ">" } else { ">=" };
                format!("{}{}{}", name(j), op, -b.constant())
            } else {
                format!("{}-{}{}{}", name(i), name(j), op, b.constant())
            };
            let key = if i == 0 || j == 0 {
                (0, i.max(j), usize::from(j == 0))
            } else {
                (1, i.min(j), i.max(j))
            };
            atoms.push((key.0, key.1, key.2, text));
        }
        if atoms.is_empty() {
            return "true".to_string();
        }
        atoms.sort();
        atoms.into_iter().map(|a| a.3).collect::<Vec<_>>().join(" && ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn printing() {
        let names = ["0", "x", "y"];
        assert_eq!(Dbm::universe(3).fmt_with(&names), "true");
        assert_eq!(Dbm::empty(3).fmt_with(&names), "false");
        assert_eq!(Dbm::zero(3).fmt_with(&names), "x==0 && y==0");
        let z = Dbm::from_constraints(3, &[(1, 0, Bound::le(3)), (2, 1, Bound::lt(2))]);
        assert_eq!(z.fmt_with(&names), "x<=3 && y-x<2");
        let mut w = Dbm::zero(3);
        w.up();
        w.constrain(0, 1, Bound::lt(-1));
        assert_eq!(w.fmt_with(&names), "x>1 && x==y");
        assert_eq!(Dbm::from_constraints(3, &w.constraints()), w);
    }
}
