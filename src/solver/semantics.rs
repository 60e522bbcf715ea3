//! The symbolic semantics of a [`Network`]: discrete states (a location per
//! automaton and a value per variable), zones over the network's clocks, delay
//! successors under invariants, and the product moves (internal edges, binary and
//! broadcast synchronisations, committed priority) with their guards and resets.
//!
//! Clock `c` of the network is DBM index `c + 1`; index 0 is the reference clock.
//! Data guards and updates are evaluated on the discrete state, so a [`Move`] is
//! already resolved to its target discrete state; only its clock part is symbolic.
//! An update that leaves a variable's range, or an arithmetic error, is a run-time
//! error of the model (as in UPPAAL): the solve stops with E0601 / E0602.

use super::arith::binop;
use super::zone::{Bound, Dbm, Federation};
use crate::diagnostic::Diagnostic;
use crate::ta::{
    AutId, BinOp, ClockAtom, Edge, Expr, LocKind, Network, Prop, Rel, SyncDir, UpperBound, VarKind,
};

/// A discrete state: the location of every automaton and the value of every variable.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Discrete {
    pub locs: Vec<usize>,
    pub vars: Vec<i64>,
}

/// One DBM constraint `x_i - x_j ≺ c`.
pub type Constraint = (usize, usize, Bound);

/// A product move from one discrete state: the edges taking part (automaton,
/// edge index), who controls it, its clock guard, its resets and its target.
#[derive(Clone, Debug)]
pub struct Move {
    pub parts: Vec<(AutId, usize)>,
    pub controllable: bool,
    pub guard: Vec<Constraint>,
    /// (DBM index, value)
    pub resets: Vec<(usize, i32)>,
    pub target: Discrete,
}

/// The network prepared for symbolic exploration.
pub struct System<'n> {
    pub net: &'n Network,
    pub dim: usize,
    pub max_consts: Vec<i32>,
    /// No clock difference in the network or the query: `Extra+_M` applies.
    pub diagonal_free: bool,
    nature_locs: Vec<Vec<bool>>,
    /// Some channel is urgent (otherwise no move needs looking at for urgency).
    has_urgent: bool,
}

impl<'n> System<'n> {
    /// Prepares `net`, checking the indices it uses (E0607) and broadcast receivers (E0604).
    pub fn new(net: &'n Network, extra_props: &[&Prop]) -> Result<System<'n>, Diagnostic> {
        validate(net)?;
        check_constants(net, extra_props)?;
        let dim = net.clocks.len() + 1;
        let nature_locs = net
            .automata
            .iter()
            .map(|a| {
                (0..a.locations.len())
                    .map(|l| {
                        let mut out = a.edges.iter().filter(|e| e.source == l).peekable();
                        out.peek().is_some() && out.all(|e| !e.controllable)
                    })
                    .collect()
            })
            .collect();
        let mut sys = System {
            net,
            dim,
            max_consts: vec![0; dim],
            diagonal_free: false,
            nature_locs,
            has_urgent: net.channels.iter().any(|c| c.urgent),
        };
        sys.compute_max_consts(extra_props);
        Ok(sys)
    }

    /// The initial discrete state.
    pub fn initial(&self) -> Discrete {
        Discrete {
            locs: self.net.automata.iter().map(|a| a.initial).collect(),
            vars: self.net.vars.iter().map(|v| v.init).collect(),
        }
    }

    /// The initial symbolic state: all clocks zero, then the delay closure.
    pub fn initial_zone(&self, d: &Discrete) -> Result<Dbm, Diagnostic> {
        let mut z = Dbm::zero(self.dim);
        if !self.apply_invariant(d, &mut z) {
            return Err(Diagnostic::error(
                "E0603",
                "the initial state violates the invariant of an initial location",
            ));
        }
        self.delay(d, &mut z);
        Ok(z)
    }

    /// True when time may pass in `d` (no urgent or committed location, no enabled
    /// synchronisation on an urgent channel).
    pub fn can_delay(&self, d: &Discrete) -> bool {
        self.net.automata.iter().zip(&d.locs).all(|(a, &l)| a.locations[l].kind == LocKind::Normal)
            && !self.urgent_sync(d).0
    }

    /// Whether a synchronisation on an urgent channel is enabled in `d`, and whether
    /// one of those is nature's. Urgent channels carry no clock guards (checked by
    /// [`validate`]), so this is a property of the discrete state.
    fn urgent_sync(&self, d: &Discrete) -> (bool, bool) {
        if !self.has_urgent {
            return (false, false);
        }
        let urgent = |m: &Move| {
            m.parts.iter().any(|&(a, e)| {
                let edge = &self.net.automata[a].edges[e];
                edge.sync.is_some_and(|s| self.net.channels[s.channel].urgent)
            })
        };
        let moves = self.moves(d).unwrap_or_default();
        let mut found = (false, false);
        for m in moves.iter().filter(|m| urgent(m)) {
            found.0 = true;
            found.1 |= !m.controllable;
        }
        found
    }

    fn committed(&self, d: &Discrete, aut: AutId) -> bool {
        self.net.automata[aut].locations[d.locs[aut]].kind == LocKind::Committed
    }

    /// The invariant constraints of `d`.
    pub fn invariant(&self, d: &Discrete) -> Vec<Constraint> {
        let mut out = Vec::new();
        for (a, &l) in self.net.automata.iter().zip(&d.locs) {
            out.extend(a.locations[l].invariant.iter().map(upper_constraint));
        }
        out
    }

    /// The invariant of `d` as a zone.
    pub fn invariant_zone(&self, d: &Discrete) -> Dbm {
        let mut z = Dbm::universe(self.dim);
        self.apply_invariant(d, &mut z);
        z
    }

    /// Constrains `z` by the invariant of `d`; false when it becomes empty.
    pub fn apply_invariant(&self, d: &Discrete, z: &mut Dbm) -> bool {
        for (i, j, b) in self.invariant(d) {
            if !z.constrain(i, j, b) {
                return false;
            }
        }
        !z.is_empty()
    }

    /// Delay closure of `z` in `d` under its invariant, then extrapolation.
    pub fn delay(&self, d: &Discrete, z: &mut Dbm) {
        if self.can_delay(d) {
            z.up();
            self.apply_invariant(d, z);
        }
        if self.diagonal_free {
            z.extrapolate_max_plus(&self.max_consts);
        } else {
            z.extrapolate_max(&self.max_consts);
        }
    }

    /// The states of `z` where time cannot pass any more: on the upper boundary of
    /// a single-clock invariant bound, or everywhere when `d` is urgent/committed.
    /// With `nature_only`, only the bounds of nature's locations count (see
    /// [`System::nature_owned`]): there nature is forced to move.
    pub fn time_boundary(&self, d: &Discrete, z: &Dbm, nature_only: bool) -> Federation {
        let mut out = Federation::empty(self.dim);
        let (urgent, natures) = self.urgent_sync(d);
        if urgent && (natures || !nature_only) {
            return Federation::from_dbm(z.clone());
        }
        for (aut, (a, &l)) in self.net.automata.iter().zip(&d.locs).enumerate() {
            if nature_only && !self.nature_owned(aut, l) {
                continue;
            }
            let loc = &a.locations[l];
            if loc.kind != LocKind::Normal {
                return Federation::from_dbm(z.clone());
            }
            for ub in &loc.invariant {
                if ub.minus.is_some() {
                    continue;
                }
                let mut b = z.clone();
                if b.constrain(0, ub.clock + 1, Bound::le(-(ub.bound as i32))) {
                    out.add(b);
                }
            }
        }
        out
    }

    /// A location is nature's when it has outgoing edges and all are uncontrollable:
    /// its invariant is nature's own bound, and when it stops time nature must move.
    /// Any other invariant is the controller's: when it stops time, the controller
    /// must move, or the time-lock is its loss.
    pub fn nature_owned(&self, aut: AutId, loc: usize) -> bool {
        self.nature_locs[aut][loc]
    }

    /// All product moves enabled by the data guards in `d`, with their targets.
    pub fn moves(&self, d: &Discrete) -> Result<Vec<Move>, Diagnostic> {
        let mut out = Vec::new();
        let any_committed = (0..d.locs.len()).any(|a| self.committed(d, a));
        let enabled = self.enabled_edges(d)?;
        for (aut, edges) in enabled.iter().enumerate() {
            for &e in edges {
                let edge = &self.net.automata[aut].edges[e];
                match edge.sync {
                    None => out.push(vec![(aut, e)]),
                    Some(s) if s.dir == SyncDir::Send => {
                        if self.net.channels[s.channel].broadcast {
                            out.extend(self.broadcast(aut, e, s.channel, &enabled));
                        } else {
                            out.extend(self.binary(aut, e, s.channel, &enabled));
                        }
                    }
                    Some(_) => {}
                }
            }
        }
        let mut moves = Vec::new();
        for parts in out {
            if any_committed && !parts.iter().any(|&(a, _)| self.committed(d, a)) {
                continue;
            }
            moves.push(self.make_move(d, parts)?);
        }
        Ok(moves)
    }

    fn enabled_edges(&self, d: &Discrete) -> Result<Vec<Vec<usize>>, Diagnostic> {
        let mut out = Vec::new();
        for (aut, a) in self.net.automata.iter().enumerate() {
            let mut es = Vec::new();
            for (i, e) in a.edges.iter().enumerate() {
                if e.source != d.locs[aut] {
                    continue;
                }
                let ok = match &e.guard.data {
                    None => true,
                    Some(g) => eval(g, &d.vars).map_err(|m| self.runtime(aut, e, m))? != 0,
                };
                let ok = ok
                    && match e.guard.test {
                        None => true,
                        Some(f) => super::run::test(self.net, f, &d.vars)
                            .map_err(|x| self.fault(aut, e, x))?,
                    };
                if ok {
                    es.push(i);
                }
            }
            out.push(es);
        }
        Ok(out)
    }

    fn binary(
        &self,
        aut: AutId,
        e: usize,
        ch: usize,
        enabled: &[Vec<usize>],
    ) -> Vec<Vec<(AutId, usize)>> {
        self.receivers(aut, ch, enabled)
            .flat_map(|(other, recv)| recv.into_iter().map(move |r| vec![(aut, e), (other, r)]))
            .collect()
    }

    /// A broadcast: the sender and, for every other automaton with an enabled
    /// receiving edge, one of them (every choice is a separate move).
    fn broadcast(
        &self,
        aut: AutId,
        e: usize,
        ch: usize,
        enabled: &[Vec<usize>],
    ) -> Vec<Vec<(AutId, usize)>> {
        let mut combos = vec![vec![(aut, e)]];
        for (other, recv) in self.receivers(aut, ch, enabled) {
            combos = combos
                .iter()
                .flat_map(|c| recv.iter().map(move |&r| [c.as_slice(), &[(other, r)]].concat()))
                .collect();
        }
        combos
    }

    /// Every automaton but `aut` with enabled edges receiving on `ch`, and those edges.
    fn receivers<'a>(
        &'a self,
        aut: AutId,
        ch: usize,
        enabled: &'a [Vec<usize>],
    ) -> impl Iterator<Item = (AutId, Vec<usize>)> + 'a {
        enabled.iter().enumerate().filter(move |&(other, _)| other != aut).filter_map(
            move |(other, edges)| {
                let recv: Vec<usize> =
                    edges.iter().copied().filter(|&r| self.receives(other, r, ch)).collect();
                (!recv.is_empty()).then_some((other, recv))
            },
        )
    }

    fn receives(&self, aut: AutId, e: usize, ch: usize) -> bool {
        matches!(self.net.automata[aut].edges[e].sync, Some(s) if s.channel == ch && s.dir == SyncDir::Receive)
    }

    fn make_move(&self, d: &Discrete, parts: Vec<(AutId, usize)>) -> Result<Move, Diagnostic> {
        let mut target = d.clone();
        let mut guard = Vec::new();
        let mut resets = Vec::new();
        let mut controllable = true;
        for &(aut, e) in &parts {
            let edge = &self.net.automata[aut].edges[e];
            controllable &= edge.controllable;
            for atom in &edge.guard.clocks {
                guard.extend(atom_constraints(atom));
            }
            target.locs[aut] = edge.target;
            for (v, expr) in &edge.updates {
                let val = eval(expr, &target.vars).map_err(|m| self.runtime(aut, edge, m))?;
                self.check_range(*v, val).map_err(|m| self.runtime(aut, edge, m))?;
                target.vars[*v] = val;
            }
            resets.extend(edge.resets.iter().map(|&(c, v)| (c + 1, v as i32)));
            if let Some(f) = edge.run {
                let (_, rs) = super::run::run(self.net, f, &mut target.vars)
                    .map_err(|x| self.fault(aut, edge, x))?;
                if let Some(&(c, v)) = rs.iter().find(|&&(_, v)| v > MAX_CLOCK_CONSTANT) {
                    let message = format!(
                        "in `{}`: clock reset {} := {v} is out of range [0,{MAX_CLOCK_CONSTANT}]",
                        self.net.functions[f].name, self.net.clocks[c].name
                    );
                    return Err(self.fault(
                        aut,
                        edge,
                        super::run::Fault { code: "E0601", message },
                    ));
                }
                resets.retain(|&(c, _)| rs.iter().all(|&(x, _)| x + 1 != c));
                resets.extend(rs.iter().map(|&(c, v)| (c + 1, v as i32)));
            }
        }
        Ok(Move { parts, controllable, guard, resets, target })
    }

    fn check_range(&self, v: usize, val: i64) -> Result<(), String> {
        let var = &self.net.vars[v];
        let (lo, hi) = match var.kind {
            VarKind::Int { min, max } => (min, max),
            VarKind::Bool => (0, 1),
        };
        if val < lo || val > hi {
            return Err(format!("assignment {} := {val} is out of range [{lo},{hi}]", var.name));
        }
        Ok(())
    }

    fn runtime(&self, aut: AutId, edge: &Edge, msg: String) -> Diagnostic {
        let code = if msg.contains("out of range") { "E0601" } else { "E0602" };
        self.fault(aut, edge, super::run::Fault { code, message: msg })
    }

    /// The run-time error `f` of `edge` (its update, guard or function).
    fn fault(&self, aut: AutId, edge: &Edge, f: super::run::Fault) -> Diagnostic {
        let (a, code, msg) = (&self.net.automata[aut], f.code, f.message);
        let mut d = Diagnostic::error(
            code,
            format!(
                "run-time error on edge {}.{} -> {}.{}: {msg}",
                a.name, a.locations[edge.source].name, a.name, a.locations[edge.target].name
            ),
        );
        if let Some(span) = edge.origin.span {
            d = d.at(span, edge.origin.what.clone());
        } else if !edge.origin.what.is_empty() {
            d = d.note(format!("the edge comes from {}", edge.origin.what));
        }
        d
    }

    /// Successor of `z` (already delay-closed in the source) by `m`: guard, resets,
    /// target invariant, delay closure and extrapolation. `None` when disabled.
    pub fn post(&self, m: &Move, z: &Dbm) -> Option<Dbm> {
        let mut z = z.clone();
        for &(i, j, b) in &m.guard {
            if !z.constrain(i, j, b) {
                return None;
            }
        }
        for &(x, v) in &m.resets {
            z.reset(x, v);
        }
        if !self.apply_invariant(&m.target, &mut z) {
            return None;
        }
        self.delay(&m.target, &mut z);
        Some(z)
    }

    /// The valuations of the source (within `src_inv`) from which `m` leads into `w`.
    pub fn pre(&self, m: &Move, w: &Federation, src_inv: &[Constraint]) -> Federation {
        self.pre_within(m, w, src_inv, None)
    }

    /// [`System::pre`] intersected with `within`, zone by zone.
    pub fn pre_within(
        &self,
        m: &Move,
        w: &Federation,
        src_inv: &[Constraint],
        within: Option<&Dbm>,
    ) -> Federation {
        let mut out = Federation::empty(self.dim);
        'zones: for z in w.zones() {
            let mut d = z.clone();
            for &(x, v) in m.resets.iter().rev() {
                if !d.constrain(x, 0, Bound::le(v)) || !d.constrain(0, x, Bound::le(-v)) {
                    continue 'zones;
                }
                d.free(x);
            }
            for &(i, j, b) in m.guard.iter().chain(src_inv) {
                if !d.constrain(i, j, b) {
                    continue 'zones;
                }
            }
            if within.is_some_and(|w| !d.intersect(w)) || d.is_empty() {
                continue;
            }
            out.add(d);
        }
        out
    }

    /// The valuations from which `m` is enabled (guard and target invariant).
    pub fn enabled_zone(&self, m: &Move, src_inv: &[Constraint]) -> Federation {
        let w = Federation::from_dbm(self.invariant_zone(&m.target));
        self.pre(m, &w, src_inv)
    }

    /// The clock valuations satisfying `p` in `d`.
    pub fn prop(&self, p: &Prop, d: &Discrete) -> Result<Federation, String> {
        Ok(match p {
            Prop::True => Federation::universe(self.dim),
            Prop::False => Federation::empty(self.dim),
            Prop::At(a, l) => self.bool_fed(d.locs[*a] == *l),
            Prop::Data(e) => self.bool_fed(eval(e, &d.vars)? != 0),
            Prop::Clock(atom) => {
                let mut z = Dbm::universe(self.dim);
                for (i, j, b) in atom_constraints(atom) {
                    z.constrain(i, j, b);
                }
                Federation::from_dbm(z)
            }
            Prop::Not(q) => Federation::universe(self.dim).subtract(&self.prop(q, d)?),
            Prop::And(qs) => {
                let mut f = Federation::universe(self.dim);
                for q in qs {
                    f = f.intersect(&self.prop(q, d)?);
                }
                f
            }
            Prop::Or(qs) => {
                let mut f = Federation::empty(self.dim);
                for q in qs {
                    f.union(&self.prop(q, d)?);
                }
                f
            }
        })
    }

    fn bool_fed(&self, b: bool) -> Federation {
        if b { Federation::universe(self.dim) } else { Federation::empty(self.dim) }
    }

    fn compute_max_consts(&mut self, extra: &[&Prop]) {
        let mut m = vec![0i32; self.dim];
        let mut note = |c: usize, k: i64| {
            let k = k.unsigned_abs() as i32; // in range: checked by `check_constants`
            m[c + 1] = m[c + 1].max(k);
        };
        for a in &self.net.automata {
            for l in &a.locations {
                for ub in &l.invariant {
                    note(ub.clock, ub.bound);
                    if let Some(y) = ub.minus {
                        note(y, ub.bound);
                    }
                }
            }
            for e in &a.edges {
                for at in &e.guard.clocks {
                    note(at.clock, at.constant);
                    if let Some(y) = at.minus {
                        note(y, at.constant);
                    }
                }
                for &(c, v) in &e.resets {
                    note(c, v);
                }
            }
        }
        for p in extra {
            prop_atoms(p, &mut |at| {
                note(at.clock, at.constant);
                if let Some(y) = at.minus {
                    note(y, at.constant);
                }
            });
        }
        // Extra_M is unsound with clock differences (Bouyer 2004) unless the clocks
        // compared stay below their constant: with any difference constraint, every
        // clock gets the global maximum, which is exact while clocks stay below it
        // (lowered plans bound every clock by the horizon).
        self.diagonal_free = !has_diagonals(self.net, extra);
        if !self.diagonal_free {
            let top = m.iter().copied().max().unwrap_or(0);
            m.iter_mut().skip(1).for_each(|c| *c = top);
        }
        self.max_consts = m;
    }

    /// `Automaton.location` names of a discrete state, as in `( a.l1 b.l2 )`.
    pub fn state_name(&self, d: &Discrete) -> String {
        let locs: Vec<String> = self
            .net
            .automata
            .iter()
            .zip(&d.locs)
            .map(|(a, &l)| format!("{}.{}", a.name, a.locations[l].name))
            .collect();
        let vars: Vec<String> =
            self.net.vars.iter().zip(&d.vars).map(|(v, x)| format!("{}={x}", v.name)).collect();
        format!("( {} ) {}", locs.join(" "), vars.join(" ")).trim_end().to_string()
    }

    /// Clock names for printing zones (index 0 is the reference).
    pub fn clock_names(&self) -> Vec<&str> {
        std::iter::once("0").chain(self.net.clocks.iter().map(|c| c.name.as_str())).collect()
    }
}

fn has_diagonals(net: &Network, extra: &[&Prop]) -> bool {
    let mut diag = false;
    for p in extra {
        prop_atoms(p, &mut |a| diag |= a.minus.is_some());
    }
    diag || net.automata.iter().any(|a| {
        a.locations.iter().any(|l| l.invariant.iter().any(|u| u.minus.is_some()))
            || a.edges.iter().any(|e| e.guard.clocks.iter().any(|g| g.minus.is_some()))
    })
}

fn prop_atoms(p: &Prop, f: &mut impl FnMut(&ClockAtom)) {
    match p {
        Prop::Clock(a) => f(a),
        Prop::Not(q) => prop_atoms(q, f),
        Prop::And(qs) | Prop::Or(qs) => qs.iter().for_each(|q| prop_atoms(q, f)),
        _ => {}
    }
}

fn upper_constraint(ub: &UpperBound) -> Constraint {
    (ub.clock + 1, ub.minus.map_or(0, |y| y + 1), Bound::le(ub.bound as i32))
}

/// The DBM constraints of a clock atom.
pub fn atom_constraints(a: &ClockAtom) -> Vec<Constraint> {
    let x = a.clock + 1;
    let y = a.minus.map_or(0, |y| y + 1);
    let c = a.constant as i32;
    match a.rel {
        Rel::Le => vec![(x, y, Bound::le(c))],
        Rel::Lt => vec![(x, y, Bound::lt(c))],
        Rel::Ge => vec![(y, x, Bound::le(-c))],
        Rel::Gt => vec![(y, x, Bound::lt(-c))],
        Rel::Eq => vec![(x, y, Bound::le(c)), (y, x, Bound::le(-c))],
    }
}

/// Evaluates a data expression (booleans are 0/1). Errors are run-time errors.
pub fn eval(e: &Expr, vars: &[i64]) -> Result<i64, String> {
    Ok(match e {
        Expr::Int(i) => *i,
        Expr::Bool(b) => *b as i64,
        Expr::Var(v) => *vars.get(*v).ok_or_else(|| format!("unknown variable #{v}"))?,
        Expr::Not(x) => (eval(x, vars)? == 0) as i64,
        Expr::Neg(x) => eval(x, vars)?.checked_neg().ok_or("arithmetic overflow")?,
        Expr::Bin(op, a, b) => {
            let x = eval(a, vars)?;
            // Short-circuit like C.
            match op {
                BinOp::And if x == 0 => return Ok(0),
                BinOp::Or if x != 0 => return Ok(1),
                _ => {}
            }
            let y = eval(b, vars)?;
            binop(*op, x, y)?
        }
        Expr::Cond(c, a, b) => {
            if eval(c, vars)? != 0 {
                eval(a, vars)?
            } else {
                eval(b, vars)?
            }
        }
    })
}

/// `a ∪ b` by value.
pub fn join(mut a: Federation, b: &Federation) -> Federation {
    a.union(b);
    a
}

/// Checks the indices a network uses and the broadcast restriction.
/// The largest clock constant zones represent exactly: bounds are `i32`s holding
/// `2c + strictness`, and sums of two bounds must not overflow.
pub const MAX_CLOCK_CONSTANT: i64 = (i32::MAX / 4) as i64;

/// Every clock constant (invariants, guards, resets, query atoms) within
/// ±[`MAX_CLOCK_CONSTANT`]; otherwise E0610 rather than a silently truncated bound.
fn check_constants(net: &Network, props: &[&Prop]) -> Result<(), Diagnostic> {
    let mut worst = 0i64;
    let mut note = |k: i64| worst = worst.max(k.saturating_abs());
    for a in &net.automata {
        a.locations.iter().flat_map(|l| &l.invariant).for_each(|u| note(u.bound));
        for e in &a.edges {
            e.guard.clocks.iter().for_each(|g| note(g.constant));
            e.resets.iter().for_each(|&(_, v)| note(v));
        }
    }
    for p in props {
        prop_atoms(p, &mut |at| note(at.constant));
    }
    if worst <= MAX_CLOCK_CONSTANT {
        return Ok(());
    }
    Err(Diagnostic::error(
        "E0610",
        format!(
            "the clock constant {worst} is too large for the solver (at most {MAX_CLOCK_CONSTANT})"
        ),
    )
    .help("scale the plan's times (a coarser time unit) or shorten its horizon"))
}

fn validate(net: &Network) -> Result<(), Diagnostic> {
    let bad = |what: String| Diagnostic::error("E0607", format!("malformed network: {what}"));
    let nc = net.clocks.len();
    for a in &net.automata {
        let nl = a.locations.len();
        if a.initial >= nl {
            return Err(bad(format!("automaton {} has no initial location", a.name)));
        }
        for l in &a.locations {
            if l.invariant.iter().any(|u| u.clock >= nc || u.minus.is_some_and(|y| y >= nc)) {
                return Err(bad(format!(
                    "invariant of {}.{} uses an unknown clock",
                    a.name, l.name
                )));
            }
        }
        for e in &a.edges {
            if e.source >= nl || e.target >= nl {
                return Err(bad(format!("edge of {} has an unknown location", a.name)));
            }
            let clocks_ok =
                e.guard.clocks.iter().all(|g| g.clock < nc && g.minus.is_none_or(|y| y < nc))
                    && e.resets.iter().all(|&(c, v)| c < nc && v >= 0);
            if !clocks_ok {
                return Err(bad(format!(
                    "edge of {} uses an unknown clock or a negative reset",
                    a.name
                )));
            }
            if e.updates.iter().any(|(v, _)| *v >= net.vars.len()) {
                return Err(bad(format!("edge of {} assigns an unknown variable", a.name)));
            }
            if let Some(s) = e.sync {
                if s.channel >= net.channels.len() {
                    return Err(bad(format!("edge of {} uses an unknown channel", a.name)));
                }
                if net.channels[s.channel].urgent && !e.guard.clocks.is_empty() {
                    return Err(Diagnostic::error(
                        "E0604",
                        format!(
                            "edge {}.{} synchronises on urgent channel {} with a clock guard",
                            a.name, a.locations[e.source].name, net.channels[s.channel].name
                        ),
                    )
                    .help("as in UPPAAL, edges on urgent channels may only have data guards"));
                }
                if s.dir == SyncDir::Receive
                    && net.channels[s.channel].broadcast
                    && !e.guard.clocks.is_empty()
                {
                    return Err(Diagnostic::error(
                        "E0604",
                        format!(
                            "edge {}.{} receives on broadcast channel {} with a clock guard",
                            a.name, a.locations[e.source].name, net.channels[s.channel].name
                        ),
                    )
                    .help(
                        "as in UPPAAL, receivers of a broadcast channel may only have data guards",
                    ));
                }
            }
        }
    }
    Ok(())
}
