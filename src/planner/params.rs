//! The planner's parameter store: variables with integer ranges (enumerations by
//! index), equalities kept by union-find, disequalities and orderings checked as
//! ranges shrink.

use crate::syntax::ast::CmpOp;

pub type Var = usize;

#[derive(Clone, Debug, Default)]
pub struct Params {
    parent: Vec<Var>,
    lo: Vec<i64>,
    hi: Vec<i64>,
    /// `a != b`.
    ne: Vec<(Var, Var)>,
    /// `a + k <= b`.
    le: Vec<(Var, Var, i64)>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Conflict;

impl Params {
    pub fn var(&mut self, lo: i64, hi: i64) -> Var {
        self.parent.push(self.parent.len());
        self.lo.push(lo);
        self.hi.push(hi);
        self.parent.len() - 1
    }

    pub fn find(&self, mut v: Var) -> Var {
        while self.parent[v] != v {
            v = self.parent[v];
        }
        v
    }

    /// The value of `v` when its range is a single value.
    pub fn value(&self, v: Var) -> Option<i64> {
        let r = self.find(v);
        (self.lo[r] == self.hi[r]).then_some(self.lo[r])
    }

    pub fn range(&self, v: Var) -> (i64, i64) {
        let r = self.find(v);
        (self.lo[r], self.hi[r])
    }

    pub fn unify(&mut self, a: Var, b: Var) -> Result<(), Conflict> {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra == rb {
            return Ok(());
        }
        self.parent[rb] = ra;
        self.lo[ra] = self.lo[ra].max(self.lo[rb]);
        self.hi[ra] = self.hi[ra].min(self.hi[rb]);
        self.check()
    }

    pub fn fix(&mut self, a: Var, lo: i64, hi: i64) -> Result<(), Conflict> {
        let r = self.find(a);
        self.lo[r] = self.lo[r].max(lo);
        self.hi[r] = self.hi[r].min(hi);
        self.check()
    }

    /// `a op b` between variables.
    pub fn relate(&mut self, a: Var, op: CmpOp, b: Var) -> Result<(), Conflict> {
        match op {
            CmpOp::Eq => return self.unify(a, b),
            CmpOp::Ne => self.ne.push((a, b)),
            CmpOp::Le => self.le.push((a, b, 0)),
            CmpOp::Lt => self.le.push((a, b, 1)),
            CmpOp::Ge => self.le.push((b, a, 0)),
            CmpOp::Gt => self.le.push((b, a, 1)),
        }
        self.check()
    }

    /// `a op c` with a constant.
    pub fn relate_const(&mut self, a: Var, op: CmpOp, c: i64) -> Result<(), Conflict> {
        match op {
            CmpOp::Eq => self.fix(a, c, c),
            CmpOp::Ne => {
                let k = self.var(c, c);
                self.relate(a, CmpOp::Ne, k)
            }
            CmpOp::Le => self.fix(a, i64::MIN, c),
            CmpOp::Lt => self.fix(a, i64::MIN, c - 1),
            CmpOp::Ge => self.fix(a, c, i64::MAX),
            CmpOp::Gt => self.fix(a, c + 1, i64::MAX),
        }
    }

    /// Would `a = b` be consistent?
    pub fn compatible(&self, a: Var, b: Var) -> bool {
        self.clone().unify(a, b).is_ok()
    }

    fn check(&mut self) -> Result<(), Conflict> {
        loop {
            let mut changed = false;
            for &(a, b, k) in &self.le {
                let (ra, rb) = (self.find(a), self.find(b));
                let nh = self.hi[rb].saturating_sub(k);
                if nh < self.hi[ra] {
                    self.hi[ra] = nh;
                    changed = true;
                }
                let nl = self.lo[ra].saturating_add(k);
                if nl > self.lo[rb] {
                    self.lo[rb] = nl;
                    changed = true;
                }
            }
            for r in 0..self.parent.len() {
                if self.parent[r] == r && self.lo[r] > self.hi[r] {
                    return Err(Conflict);
                }
            }
            if !changed {
                break;
            }
        }
        for &(a, b) in &self.ne {
            let (ra, rb) = (self.find(a), self.find(b));
            if ra == rb || (self.value(ra).is_some() && self.value(ra) == self.value(rb)) {
                return Err(Conflict);
            }
        }
        Ok(())
    }

    /// Gives every variable a value: its only one, else the one nearest 0 that keeps
    /// the store consistent.
    pub fn ground(&mut self) -> Result<(), Conflict> {
        for v in 0..self.parent.len() {
            let r = self.find(v);
            if self.value(r).is_some() {
                continue;
            }
            let (lo, hi) = (self.lo[r], self.hi[r]);
            let mut candidates = vec![0i64.clamp(lo, hi), lo, hi];
            candidates.extend((lo..=hi).take(64));
            let mut done = false;
            for c in candidates {
                let mut t = self.clone();
                if t.fix(r, c, c).is_ok() {
                    *self = t;
                    done = true;
                    break;
                }
            }
            if !done {
                return Err(Conflict);
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equalities_ranges_and_disequalities() {
        let mut p = Params::default();
        let (a, b, c) = (p.var(0, 10), p.var(5, 20), p.var(0, 10));
        p.unify(a, b).unwrap();
        assert_eq!(p.range(a), (5, 10));
        p.relate(a, CmpOp::Ne, c).unwrap();
        p.relate_const(c, CmpOp::Eq, 7).unwrap();
        assert!(!p.compatible(a, c));
        assert_eq!(p.clone().relate_const(b, CmpOp::Eq, 7), Err(Conflict));
        p.relate(c, CmpOp::Lt, a).unwrap();
        assert_eq!(p.range(a), (8, 10));
        p.ground().unwrap();
        assert_eq!(p.value(b), Some(8));
    }
}
