//! A small builder for [`Network`]s, for tests, benchmarks and examples written in
//! Rust: `let x = b.clock("x"); let a = b.automaton("A"); let l0 = b.loc(a, "l0"); ...`.
//! The first location added to an automaton is its initial location.

use super::*;

#[derive(Default)]
pub struct NetBuilder {
    net: Network,
}

/// Chained setters of one edge.
pub struct EdgeMut<'a>(pub &'a mut Edge);

/// Chained setters of one location.
pub struct LocMut<'a>(pub &'a mut Location);

impl NetBuilder {
    pub fn new(name: &str) -> NetBuilder {
        NetBuilder { net: Network { name: name.into(), ..Network::default() } }
    }

    pub fn clock(&mut self, name: &str) -> ClockId {
        self.net.clocks.push(Clock { name: name.into(), origin: Origin::generated(name) });
        self.net.clocks.len() - 1
    }

    pub fn int(&mut self, name: &str, min: i64, max: i64, init: i64) -> VarId {
        self.net.vars.push(Var {
            name: name.into(),
            kind: VarKind::Int { min, max },
            init,
            origin: Origin::generated(name),
        });
        self.net.vars.len() - 1
    }

    pub fn chan(&mut self, name: &str, broadcast: bool) -> ChanId {
        self.net.channels.push(Channel {
            name: name.into(),
            broadcast,
            urgent: false,
            origin: Origin::generated(name),
        });
        self.net.channels.len() - 1
    }

    pub fn automaton(&mut self, name: &str) -> AutId {
        self.net.automata.push(Automaton {
            name: name.into(),
            locations: Vec::new(),
            initial: 0,
            edges: Vec::new(),
            origin: Origin::generated(name),
        });
        self.net.automata.len() - 1
    }

    pub fn loc(&mut self, aut: AutId, name: &str) -> LocId {
        let a = &mut self.net.automata[aut];
        a.locations.push(Location {
            name: name.into(),
            invariant: Vec::new(),
            kind: LocKind::Normal,
            origin: Origin::generated(format!("{}.{name}", a.name)),
        });
        a.locations.len() - 1
    }

    pub fn loc_mut(&mut self, aut: AutId, loc: LocId) -> LocMut<'_> {
        LocMut(&mut self.net.automata[aut].locations[loc])
    }

    /// A controllable internal edge; refine it with the [`EdgeMut`] setters.
    pub fn edge(&mut self, aut: AutId, source: LocId, target: LocId) -> EdgeMut<'_> {
        let a = &mut self.net.automata[aut];
        let what =
            format!("{}.{} -> {}", a.name, a.locations[source].name, a.locations[target].name);
        a.edges.push(Edge::new(source, target, true, Origin::generated(what)));
        EdgeMut(a.edges.last_mut().expect("just pushed"))
    }

    pub fn query(&mut self, q: Query) {
        self.net.queries.push(q);
    }

    pub fn build(self) -> Network {
        self.net
    }
}

impl LocMut<'_> {
    /// Adds the invariant `x <= c`.
    pub fn inv(self, x: ClockId, c: i64) -> Self {
        self.0.invariant.push(UpperBound { clock: x, minus: None, bound: c });
        self
    }
    pub fn urgent(self) -> Self {
        self.0.kind = LocKind::Urgent;
        self
    }
    pub fn committed(self) -> Self {
        self.0.kind = LocKind::Committed;
        self
    }
}

impl EdgeMut<'_> {
    /// Adds the clock atom `x REL c`.
    pub fn when(self, x: ClockId, rel: Rel, c: i64) -> Self {
        self.0.guard.clocks.push(ClockAtom { clock: x, minus: None, rel, constant: c });
        self
    }
    /// Adds the clock atom `x - y REL c`.
    pub fn diff(self, x: ClockId, y: ClockId, rel: Rel, c: i64) -> Self {
        self.0.guard.clocks.push(ClockAtom { clock: x, minus: Some(y), rel, constant: c });
        self
    }
    /// Sets the data guard (conjoined with an existing one).
    pub fn data(self, e: Expr) -> Self {
        self.0.guard.data = Some(match self.0.guard.data.take() {
            None => e,
            Some(old) => Expr::Bin(BinOp::And, Box::new(old), Box::new(e)),
        });
        self
    }
    pub fn reset(self, x: ClockId) -> Self {
        self.0.resets.push((x, 0));
        self
    }
    pub fn set(self, v: VarId, e: Expr) -> Self {
        self.0.updates.push((v, e));
        self
    }
    pub fn send(self, ch: ChanId) -> Self {
        self.0.sync = Some(SyncLabel { channel: ch, dir: SyncDir::Send });
        self
    }
    pub fn recv(self, ch: ChanId) -> Self {
        self.0.sync = Some(SyncLabel { channel: ch, dir: SyncDir::Receive });
        self
    }
    /// Marks the edge as nature's.
    pub fn nature(self) -> Self {
        self.0.controllable = false;
        self
    }
    pub fn origin(self, what: &str) -> Self {
        self.0.origin = Origin::generated(what);
        self
    }
}

/// `v OP c` as a data expression.
pub fn var_op(v: VarId, op: BinOp, c: i64) -> Expr {
    Expr::Bin(op, Box::new(Expr::Var(v)), Box::new(Expr::Int(c)))
}
