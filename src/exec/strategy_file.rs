//! Strategies read back from the files `tgac solve --strategy FILE` writes, in
//! either of its forms: JSON (`FILE.json`, [`crate::solver::print::json`]) and
//! UPPAAL-TIGA's text form ([`crate::solver::print::tiga_text`]), so that
//! `tgac simulate --strategy FILE` runs the executive from a stored controller
//! instead of solving again.
//!
//! Both forms name discrete states by their locations (`Automaton.location`) and
//! variables, zones as conjunctions of clock constraints (`x<=3 && y-x<2`, as
//! [`Dbm::fmt_with`] prints them) and moves by their edges (the JSON by index, the
//! text as `A.l1->A.l2 { guard, sync, assign }`). They are read against the network
//! the strategy was computed on (the plan lowered again); what does not fit it is
//! E1013, a malformed file E1012. The strategy read is then checked in closed loop
//! like every strategy ([`read_checked`]): one that does not win is E1014.

use crate::diagnostic::{CodeInfo, Diagnostic};
use crate::solver::check::{Budget, Stopped, closed_loop_wins};
use crate::solver::game::Objective;
use crate::solver::print::transition_text;
use crate::solver::semantics::{Discrete, System};
use crate::solver::strategy::{Action, Player, Rule, StateRules, Strategy};
use crate::solver::zone::{Bound, Dbm, Federation};
use crate::source::{FileId, Span};
use crate::ta::{Network, Query};
use serde_json::Value;

/// Reads the strategy of `text` (JSON when it starts with `{`, else TIGA text) on `net`.
pub fn read(file: FileId, text: &str, net: &Network) -> Result<Strategy, Diagnostic> {
    let r = Reader { file, text, net, names: clock_names(net) };
    let stnu =
        text.starts_with("STNU controller") || text.contains("\"kind\": \"stnu-dispatcher\"");
    let read = if text.trim_start().starts_with('{') { r.json() } else { r.tiga() };
    read.map_err(|d| {
        if stnu {
            d.help("this is the STNU dispatcher's controller (`tgac solve` took the STNU path): simulate it with `--controller stnu`, or write a zone strategy with `tgac solve --algorithm zones --strategy FILE`")
        } else {
            d
        }
    })
}

/// [`read`], then: the strategy must be the controller's (E1015 for a counter-play)
/// and win `query` on `net` in closed loop (E1014), checked within `budget`
/// (`Stopped::Limit` when a limit stopped the check).
pub fn read_checked(
    file: FileId,
    text: &str,
    net: &Network,
    query: &Query,
    budget: Budget,
) -> Result<Strategy, Stopped> {
    let strat = read(file, text, net)?;
    if strat.player == Player::Nature {
        return Err(Stopped::Error(Diagnostic::error(
            "E1015",
            "the strategy file holds nature's counter-play: the plan was not controllable when it was solved",
        )
        .at(Span::new(file, 0, 0), "a counter-play")
        .help("there is no controller to run; `tgac solve --explain` prints the counter-play")));
    }
    let obj = Objective::of(query);
    let sys = System::new(net, &[&obj.goal, &obj.bad])?;
    if !closed_loop_wins(&sys, &obj, &strat, budget)? {
        return Err(Stopped::Error(Diagnostic::error(
            "E1014",
            "the strategy of the file does not win the plan's game: some play of its closed loop breaks the plan",
        )
        .at(Span::new(file, 0, 0), "this strategy")
        .help("the file was written for another plan or domain, another encoding, or edited; solve again")));
    }
    Ok(strat)
}

/// The text form prints a rule's zone one DBM a line: the lines of one action are
/// one rule again (a strategy has one rule an action and state).
fn add_rule(st: &mut StateRules, zone: Dbm, action: Action) {
    match st.rules.iter_mut().find(|r| r.action == action) {
        Some(r) => r.zone.add(zone),
        None => st.rules.push(Rule { zone: Federation::from_dbm(zone), action }),
    }
}

fn clock_names(net: &Network) -> Vec<String> {
    std::iter::once("0".to_string()).chain(net.clocks.iter().map(|c| c.name.clone())).collect()
}

struct Reader<'a> {
    file: FileId,
    text: &'a str,
    net: &'a Network,
    names: Vec<String>,
}

impl Reader<'_> {
    /// A diagnostic at byte range `at` of the file.
    fn err(&self, code: &str, at: (usize, usize), msg: String) -> Diagnostic {
        let label = if code == "E1012" { "here" } else { "not in the network" };
        Diagnostic::error(code, msg).at(Span::new(self.file, at.0, at.1), label)
    }

    fn dim(&self) -> usize {
        self.net.clocks.len() + 1
    }

    // ---- zones ----

    /// A conjunction of clock constraints as [`Dbm::fmt_with`] prints it.
    fn zone(&self, s: &str, at: (usize, usize)) -> Result<Dbm, Diagnostic> {
        let s = s.trim();
        match s {
            "true" => return Ok(Dbm::universe(self.dim())),
            "false" => return Ok(Dbm::empty(self.dim())),
            _ => {}
        }
        let mut cs = Vec::new();
        for atom in s.split("&&") {
            self.atom(atom.trim(), at, &mut cs)?;
        }
        Ok(Dbm::from_constraints(self.dim(), &cs))
    }

    fn clock(&self, name: &str, at: (usize, usize)) -> Result<usize, Diagnostic> {
        match self.names.iter().skip(1).position(|n| n == name) {
            Some(i) => Ok(i + 1),
            None => Err(self.err("E1013", at, format!("the network has no clock `{name}`"))),
        }
    }

    /// `x~c`, `x-y~c` or `x==y` (`~` in `<`, `<=`, `==`, `>=`, `>`) into DBM constraints.
    fn atom(
        &self,
        a: &str,
        at: (usize, usize),
        cs: &mut Vec<(usize, usize, Bound)>,
    ) -> Result<(), Diagnostic> {
        let bad = || self.err("E1012", at, format!("`{a}` is not a clock constraint"));
        let ops = ["<=", ">=", "==", "<", ">"];
        let (pos, op) = a
            .char_indices()
            .find_map(|(i, _)| ops.iter().find(|o| a[i..].starts_with(**o)).map(|o| (i, *o)))
            .ok_or_else(bad)?;
        let (lhs, rhs) = (a[..pos].trim(), a[pos + op.len()..].trim());
        let (x, y) = match lhs.split_once('-') {
            Some((x, y)) => (self.clock(x.trim(), at)?, self.clock(y.trim(), at)?),
            None => (self.clock(lhs, at)?, 0),
        };
        let (y, c) = match rhs.parse::<i64>() {
            Ok(c) => (y, c),
            // `x==y`: a zero difference.
            Err(_) if op == "==" && y == 0 => (self.clock(rhs, at)?, 0),
            Err(_) => return Err(bad()),
        };
        let c = i32::try_from(c).map_err(|_| bad())?;
        // x - y ~ c
        match op {
            "<=" => cs.push((x, y, Bound::le(c))),
            "<" => cs.push((x, y, Bound::lt(c))),
            ">=" => cs.push((y, x, Bound::le(-c))),
            ">" => cs.push((y, x, Bound::lt(-c))),
            _ => {
                cs.push((x, y, Bound::le(c)));
                cs.push((y, x, Bound::le(-c)));
            }
        }
        Ok(())
    }

    // ---- discrete states ----

    /// `( A.l B.m ) v=1 w=0` (the text form's `State:` line, after `State:`).
    fn state_text(&self, s: &str, at: (usize, usize)) -> Result<Discrete, Diagnostic> {
        let bad = |m: &str| self.err("E1012", at, format!("a state `( A.l ... ) v=1 ...`: {m}"));
        let s = s.trim();
        let inner = s.strip_prefix('(').ok_or_else(|| bad("no `(`"))?;
        let (locs, vars) = inner.split_once(')').ok_or_else(|| bad("no `)`"))?;
        let locs: Vec<&str> = locs.split_whitespace().collect();
        let pairs: Vec<(String, String)> = locs
            .iter()
            .map(|l| match l.rsplit_once('.') {
                Some((a, b)) => Ok((a.to_string(), b.to_string())),
                None => Err(bad(&format!("`{l}` is not `Automaton.location`"))),
            })
            .collect::<Result<_, _>>()?;
        let mut values = Vec::new();
        for v in vars.split_whitespace() {
            let (n, x) =
                v.split_once('=').ok_or_else(|| bad(&format!("`{v}` is not `var=value`")))?;
            let x: i64 = x.parse().map_err(|_| bad(&format!("`{x}` is not a number")))?;
            values.push((n.to_string(), x));
        }
        self.discrete(&pairs, &values, at)
    }

    /// The discrete state of the network with these locations and variable values
    /// (every automaton and every variable named once).
    fn discrete(
        &self,
        locs: &[(String, String)],
        vars: &[(String, i64)],
        at: (usize, usize),
    ) -> Result<Discrete, Diagnostic> {
        let net = self.net;
        let mut d = Discrete { locs: Vec::new(), vars: Vec::new() };
        for a in &net.automata {
            let Some((_, l)) = locs.iter().find(|(n, _)| *n == a.name) else {
                return Err(self.err(
                    "E1013",
                    at,
                    format!("the state names no location of `{}`", a.name),
                ));
            };
            match a.locations.iter().position(|x| x.name == *l) {
                Some(i) => d.locs.push(i),
                None => {
                    return Err(self.err(
                        "E1013",
                        at,
                        format!("`{}` has no location `{l}`", a.name),
                    ));
                }
            }
        }
        if let Some((n, _)) = locs.iter().find(|(n, _)| !net.automata.iter().any(|a| a.name == *n))
        {
            return Err(self.err("E1013", at, format!("the network has no automaton `{n}`")));
        }
        for v in &net.vars {
            match vars.iter().find(|(n, _)| *n == v.name) {
                Some((_, x)) => d.vars.push(*x),
                None => {
                    return Err(self.err(
                        "E1013",
                        at,
                        format!("the state gives no value of `{}`", v.name),
                    ));
                }
            }
        }
        if let Some((n, _)) = vars.iter().find(|(n, _)| !net.vars.iter().any(|v| v.name == *n)) {
            return Err(self.err("E1013", at, format!("the network has no variable `{n}`")));
        }
        Ok(d)
    }

    // ---- moves ----

    /// `A.l1->A.l2 { g, s, a } B.m1->B.m2 { ... }`: the edges of one move from `d`,
    /// matched against the network's edges as the text form prints them.
    fn move_text(
        &self,
        s: &str,
        d: &Discrete,
        at: (usize, usize),
    ) -> Result<Vec<(usize, usize)>, Diagnostic> {
        let net = self.net;
        let mut parts = Vec::new();
        let mut rest = s.trim();
        while !rest.is_empty() {
            // The edges whose printed form starts `rest`; of those, one leaving the
            // automaton's location in `d` (the longest text first).
            let mut best: Option<((usize, usize), usize)> = None;
            for (a, aut) in net.automata.iter().enumerate() {
                if parts.iter().any(|&(b, _)| b == a) {
                    continue;
                }
                for (e, edge) in aut.edges.iter().enumerate() {
                    let t = transition_text(net, &[(a, e)]);
                    let fits = rest.starts_with(&t)
                        && rest[t.len()..].chars().next().is_none_or(char::is_whitespace);
                    if fits && edge.source == d.locs[a] && best.is_none_or(|(_, n)| t.len() > n) {
                        best = Some(((a, e), t.len()));
                    }
                }
            }
            let Some((edge, n)) = best else {
                let what: String = rest.chars().take(80).collect();
                return Err(self.err(
                    "E1013",
                    at,
                    format!("no edge of the network leaving this state is `{what}`"),
                ));
            };
            parts.push(edge);
            rest = rest[n..].trim_start();
        }
        parts.sort_unstable();
        Ok(parts)
    }

    // ---- the text form ----

    fn tiga(&self) -> Result<Strategy, Diagnostic> {
        let mut player = None;
        let mut states: Vec<StateRules> = Vec::new();
        let mut offset = 0;
        for line in self.text.split_inclusive('\n') {
            let at = (offset, offset + line.trim_end().len());
            offset += line.len();
            let l = line.trim_end_matches(['\n', '\r']);
            if l.starts_with("Strategy to win:") {
                player = Some(Player::Controller);
                continue;
            }
            if l.starts_with("Counter strategy to prevent from winning:") {
                player = Some(Player::Nature);
                continue;
            }
            if player.is_none() || super::fingerprint::is_line(l) {
                continue; // verdict lines, verifytga's initial-state block, the fingerprint
            }
            if let Some(s) = l.strip_prefix("State:") {
                let disc = self.state_text(s, at)?;
                states.push(StateRules { disc, rules: Vec::new() });
            } else if let Some(r) = l.strip_prefix("When you are in (") {
                let Some((zone, mv)) = r.split_once("), take transition ") else {
                    return Err(self.err("E1012", at, "expected `), take transition ...`".into()));
                };
                let st = states.last_mut().ok_or_else(|| self.no_state(at))?;
                let action = Action::Take(self.move_text(mv, &st.disc, at)?);
                add_rule(st, self.zone(zone, at)?, action);
            } else if let Some(r) = l.strip_prefix("While you are in") {
                let r = r.trim_start();
                let zone = r
                    .strip_prefix('(')
                    .and_then(|r| r.strip_suffix("), wait."))
                    .ok_or_else(|| self.err("E1012", at, "expected `(zone), wait.`".into()))?;
                let zone = self.zone(zone, at)?;
                let st = states.last_mut().ok_or_else(|| self.no_state(at))?;
                add_rule(st, zone, Action::Wait);
            } else if !l.trim().is_empty() {
                return Err(self.err("E1012", at, format!("unexpected line `{}`", l.trim())));
            }
        }
        let Some(player) = player else {
            return Err(self.err(
                "E1012",
                (0, 0),
                "no `Strategy to win:` or `Counter strategy to prevent from winning:` line".into(),
            ));
        };
        Ok(Strategy { player, states })
    }

    fn no_state(&self, at: (usize, usize)) -> Diagnostic {
        self.err("E1012", at, "a rule before the first `State:` line".into())
    }

    // ---- JSON ----

    fn json(&self) -> Result<Strategy, Diagnostic> {
        // Diagnostics point at the first line (the whole file would be shown).
        let whole = (0, self.text.find('\n').unwrap_or(self.text.len()));
        let v: Value = serde_json::from_str(self.text)
            .map_err(|e| self.err("E1012", whole, format!("not JSON: {e}")))?;
        let bad =
            |m: &str| self.err("E1012", whole, format!("not a strategy of `tgac solve`: {m}"));
        let player = match v["player"].as_str() {
            Some("controller") => Player::Controller,
            Some("nature") => Player::Nature,
            _ => return Err(bad("no `player` (`controller` or `nature`)")),
        };
        let mut states = Vec::new();
        for s in v["states"].as_array().ok_or_else(|| bad("no `states` list"))? {
            let strings = |o: &Value, what: &str| -> Result<Vec<(String, Value)>, Diagnostic> {
                let m = o.as_object().ok_or_else(|| bad(&format!("a state without `{what}`")))?;
                Ok(m.iter().map(|(k, v)| (k.clone(), v.clone())).collect())
            };
            let locs: Vec<(String, String)> = strings(&s["locations"], "locations")?
                .into_iter()
                .map(|(k, v)| {
                    v.as_str()
                        .map(|l| (k, l.to_string()))
                        .ok_or_else(|| bad("a location that is not a name"))
                })
                .collect::<Result<_, _>>()?;
            let vars: Vec<(String, i64)> = strings(&s["vars"], "vars")?
                .into_iter()
                .map(|(k, v)| {
                    v.as_i64()
                        .map(|x| (k, x))
                        .ok_or_else(|| bad("a variable value that is not an integer"))
                })
                .collect::<Result<_, _>>()?;
            let disc = self.discrete(&locs, &vars, whole)?;
            let mut rules = Vec::new();
            for r in s["rules"].as_array().ok_or_else(|| bad("a state without `rules`"))? {
                let zones = r["zone"].as_array().ok_or_else(|| bad("a rule without `zone`"))?;
                let mut fed = Federation::empty(self.dim());
                for z in zones {
                    fed.add(
                        self.zone(
                            z.as_str().ok_or_else(|| bad("a zone that is not text"))?,
                            whole,
                        )?,
                    );
                }
                let action = match r["action"].as_str() {
                    Some("wait") => Action::Wait,
                    Some("take") => Action::Take(self.edges_json(&r["edges"], &disc, whole)?),
                    _ => return Err(bad("a rule whose `action` is not `wait` or `take`")),
                };
                rules.push(Rule { zone: fed, action });
            }
            states.push(StateRules { disc, rules });
        }
        Ok(Strategy { player, states })
    }

    /// `[{"automaton", "from", "to", "edge"}, ...]`: each an edge of the network
    /// leaving the state's location.
    fn edges_json(
        &self,
        v: &Value,
        d: &Discrete,
        at: (usize, usize),
    ) -> Result<Vec<(usize, usize)>, Diagnostic> {
        let net = self.net;
        let list =
            v.as_array().ok_or_else(|| self.err("E1012", at, "a move without `edges`".into()))?;
        let mut parts = Vec::new();
        for e in list {
            let name = e["automaton"].as_str().unwrap_or_default();
            let Some(a) = net.automata.iter().position(|x| x.name == name) else {
                return Err(self.err(
                    "E1013",
                    at,
                    format!("the network has no automaton `{name}`"),
                ));
            };
            let aut = &net.automata[a];
            let i = e["edge"].as_u64().map_or(usize::MAX, |i| i as usize);
            let fits = aut.edges.get(i).is_some_and(|edge| {
                edge.source == d.locs[a]
                    && Some(aut.locations[edge.source].name.as_str()) == e["from"].as_str()
                    && Some(aut.locations[edge.target].name.as_str()) == e["to"].as_str()
            });
            if !fits {
                return Err(self.err(
                    "E1013",
                    at,
                    format!(
                        "`{name}` has no edge {i} from `{}` to `{}` in this state",
                        e["from"], e["to"]
                    ),
                ));
            }
            parts.push((a, i));
        }
        parts.sort_unstable();
        Ok(parts)
    }
}

/// Codes of reading strategy files (the execution stage's table).
pub const CODES: &[CodeInfo] = &[
    CodeInfo {
        code: "E1012",
        title: "malformed strategy file",
        explanation: "`tgac simulate --strategy FILE` reads what `tgac solve --strategy FILE` \
writes: JSON (`{\"player\": ..., \"states\": [...]}`) or UPPAAL-TIGA's text form (`Strategy to \
win:`, then `State: ( A.l ... ) v=1` lines, each followed by `When you are in (zone), take \
transition ...` and `While you are in (zone), wait.` lines). The line pointed at follows neither.",
    },
    CodeInfo {
        code: "E1013",
        title: "the strategy file does not fit the plan's network",
        explanation: "The strategy names an automaton, location, variable, clock or edge that the \
network lowered from the plan (with the options given: domain, encoding, `--uncontrollable`) does \
not have, or a move that does not leave the state it is given in. The file was written for another \
plan, domain or encoding; simulate with the inputs it was solved from, or solve again.",
    },
    CodeInfo {
        code: "E1014",
        title: "the strategy of the file does not win",
        explanation: "A strategy read from a file is checked in closed loop on the plan's game \
before it runs, like every strategy tgac computes: some play that it allows breaks the objective \
or does not reach the goal. Its file was edited, or written for other inputs; solve again.",
    },
    CodeInfo {
        code: "E1015",
        title: "the strategy file holds nature's counter-play",
        explanation: "`tgac solve --strategy FILE` writes nature's counter-play when the plan is \
not controllable (`Counter strategy to prevent from winning:`, `\"player\": \"nature\"`). There is \
no controller to run.",
    },
    CodeInfo {
        code: "E1016",
        title: "--strategy does not combine with this controller",
        explanation: "`tgac simulate --strategy FILE` runs the controller of the file on the \
plan's game (`--objective control`): the time-optimal game's network has a clock of its own and a \
bound that the file does not record, so solve with `--objective time` again instead. The file's \
content says which controller runs: `--controller stnu` with a file that holds a zone strategy is \
refused too.",
    },
    CodeInfo {
        code: "E1020",
        title: "the controller file belongs to another plan or domain",
        explanation: "Every controller file `tgac solve --strategy FILE` writes carries a \
fingerprint of the plan and domain it was solved for: a 64-bit FNV-1a hash of their IR (as JSON, \
keys sorted, source positions left out), on a last line `// tgac fingerprint fnv1a64:... plan P \
domain D` in the text forms and in a `fingerprint` member in JSON. The plan and domain given to \
`simulate` or `execute` have another fingerprint: a token, bound, relation, value or \
synchronization differs (comments and layout do not count). Solve this plan again.",
    },
    CodeInfo {
        code: "W1020",
        title: "the controller file has no fingerprint",
        explanation: "The file has no `// tgac fingerprint` line or `fingerprint` member (it \
was written by verifytga, by hand, or by an older tgac), so it cannot be checked to belong to the \
plan given. A zone strategy is still read against the plan's network and checked in closed loop \
(E1013, E1014); a dispatcher is still matched to the plan's time points (E1013).",
    },
];
