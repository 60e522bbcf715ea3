//! A controller run live against a real system (`tgac execute`): the [`Live`] run
//! takes the system's observations of nature's token ends and the passing of time,
//! and gives the controller's token ends as they fall due. It does no I/O and reads
//! no clock: the caller says what time it is (the wall clock, or the times the
//! system reports).
//!
//! An observation the plan does not allow is E1022 (a token that does not exist, is
//! the controller's, has not started, has already ended, or ends outside nature's
//! window; a time before the last event); a nature's token still running past its
//! latest end is E1023. Either ends the run; the trace so far is its record.

use super::simulate::{Run, finish};
use super::{Controller, Executive, Next, PlanModel, Tick, TokenId};
use crate::diagnostic::{CodeInfo, Diagnostic};

/// A run in progress.
pub struct Live<'m, C: Controller> {
    ex: Executive<'m, C>,
    model: &'m PlanModel,
    /// When each running token started (`None`: not started, or ended).
    started: Vec<Option<Tick>>,
    next: Next,
    now: Tick,
}

/// A token end the controller decided: send it to the system.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Command {
    pub token: TokenId,
    pub at: Tick,
}

impl<'m, C: Controller> Live<'m, C> {
    /// The run at time 0, and the controller's first ends (at 0).
    pub fn start(controller: C, model: &'m PlanModel) -> Result<(Self, Vec<Command>), Diagnostic> {
        let mut started = vec![None; model.tokens.len()];
        for &t in &model.firsts {
            started[t] = Some(0);
        }
        let ex = Executive::new(controller, model);
        let mut live = Live { ex, model, started, next: Next::Event, now: 0 };
        let mut out = Vec::new();
        live.decide(0, &mut out)?;
        Ok((live, out))
    }

    /// The plan is executed.
    pub fn done(&self) -> bool {
        self.next == Next::Done
    }

    pub fn now(&self) -> Tick {
        self.now
    }

    /// When the controller decides next if nothing is observed before (`None`: it
    /// waits for nature).
    pub fn next_decision(&self) -> Option<Tick> {
        match self.next {
            Next::At(c) => Some(c),
            _ => None,
        }
    }

    /// When something falls due if nothing is observed before: the controller's
    /// next decision, or the first time a nature's token is overdue.
    pub fn due(&self) -> Option<Tick> {
        let c = self.next_decision();
        let late = self.overdue().map(|(_, t)| t + 1);
        c.into_iter().chain(late).min()
    }

    /// Time passes to `t` with nothing observed: the controller's ends due by `t`
    /// are pushed on `out` (also those decided before a violation is found).
    pub fn advance(&mut self, t: Tick, out: &mut Vec<Command>) -> Result<(), Diagnostic> {
        self.advance_except(t, None, out)
    }

    /// The system observed that nature's `token` (by name) ended at `t`: the
    /// controller's ends due before, then its reaction at `t`, are pushed on `out`.
    pub fn observe(
        &mut self,
        t: Tick,
        token: &str,
        out: &mut Vec<Command>,
    ) -> Result<(), Diagnostic> {
        let model = self.model;
        let Some(g) = model.tokens.iter().position(|k| k.name == token) else {
            let names: Vec<&str> = nature_names(model).collect();
            return Err(violation(format!("there is no token `{token}` in the plan"))
                .help(format!("nature's tokens (the ones to observe): {}", names.join(", "))));
        };
        if model.tokens[g].controllable {
            return Err(violation(format!(
                "`{token}` is the controller's token: tgac ends it (`{{\"end\": \"{token}\", ...}}`), the system does not"
            )));
        }
        self.advance_except(t, Some(g), out)?;
        let Some(start) = self.started[g] else {
            let what =
                if self.ex.end_of(g).is_some() { "has already ended" } else { "has not started" };
            return Err(violation(format!("`{token}` {what} (at {})", model.units(t))));
        };
        let (lo, hi) = model.nature_window(g, start);
        if t < lo || t > hi {
            let how = if t < lo { "too early" } else { "too late" };
            return Err(violation(format!(
                "`{token}` ended at {}, {how}: the plan allows its end in [{}, {}] (it started at {})",
                model.units(t),
                model.units(lo),
                model.units(hi),
                model.units(start)
            )));
        }
        self.ex.observe(t, g)?;
        self.ended(g, t);
        self.decide(t, out)
    }

    /// What happened so far: the completion (the last planned end so far) and the trace.
    pub fn record(&self) -> Run {
        finish(&self.ex, self.model)
    }

    fn advance_except(
        &mut self,
        t: Tick,
        except: Option<TokenId>,
        out: &mut Vec<Command>,
    ) -> Result<(), Diagnostic> {
        if t < self.now {
            return Err(violation(format!(
                "time {} is before the last event ({})",
                self.model.units(t),
                self.model.units(self.now)
            )));
        }
        loop {
            let c = match self.next {
                Next::At(c) if c <= t => Some(c),
                _ => None,
            };
            let late = self.overdue_except(except).filter(|&(_, d)| d < c.unwrap_or(t));
            if let Some((g, d)) = late {
                self.now = d + 1;
                let name = &self.model.tokens[g].name;
                return Err(Diagnostic::error(
                    "E1023",
                    format!(
                        "nature's `{name}` was not observed by its latest end {} (now {})",
                        self.model.units(d),
                        self.model.units(t)
                    ),
                )
                .help(format!(
                    "the system must send `{{\"ended\": \"{name}\", \"at\": ...}}` by then"
                )));
            }
            let Some(c) = c else { break };
            self.decide(c, out)?;
        }
        self.now = t;
        Ok(())
    }

    /// The controller decides at `t`.
    fn decide(&mut self, t: Tick, out: &mut Vec<Command>) -> Result<(), Diagnostic> {
        self.now = t;
        let step = self.ex.step(t)?;
        for &g in &step.ended {
            self.ended(g, t);
            out.push(Command { token: g, at: t });
        }
        self.next = match step.next {
            Next::At(c) if c < t => Next::At(t),
            n => n,
        };
        Ok(())
    }

    fn ended(&mut self, g: TokenId, t: Tick) {
        self.started[g] = None;
        if let Some(n) = self.model.tokens[g].next {
            self.started[n] = Some(t);
        }
    }

    fn overdue(&self) -> Option<(TokenId, Tick)> {
        self.overdue_except(None)
    }

    /// The running nature's token whose window closes first, and when.
    fn overdue_except(&self, except: Option<TokenId>) -> Option<(TokenId, Tick)> {
        (0..self.model.tokens.len())
            .filter(|&g| Some(g) != except && !self.model.tokens[g].controllable)
            .filter_map(|g| Some((g, self.model.nature_window(g, self.started[g]?).1)))
            .min_by_key(|&(_, d)| d)
    }
}

/// The names of nature's tokens.
pub fn nature_names(model: &PlanModel) -> impl Iterator<Item = &str> {
    model.tokens.iter().filter(|t| !t.controllable).map(|t| t.name.as_str())
}

fn violation(msg: String) -> Diagnostic {
    Diagnostic::error("E1022", msg)
}

/// The codes of a live run and of `tgac execute`'s protocol.
pub const CODES: &[CodeInfo] = &[
    CodeInfo {
        code: "E1021",
        title: "a malformed message of the execute protocol",
        explanation: "`tgac execute` reads one JSON object a line: `{\"ended\": \"TOKEN\", \"at\": T}` \
(nature's token TOKEN ended at time T, in plan units) or `{\"now\": T}` (the system's clock, with \
`--clock external`). This line is not JSON, not an object, has no `ended` or `now` member, a time \
that is not a finite number, or (with `--clock external`) an observation without `at`. The run ends \
and its record is written. See docs/execute.md for the protocol.",
    },
    CodeInfo {
        code: "E1022",
        title: "an observation the plan does not allow",
        explanation: "The system reported the end of a token that the plan does not let nature end \
then: no token has that name, the token is the controller's (tgac sends its end, the system does \
not), it has not started (the token before it on its timeline has not ended), it has already ended, \
or its end lies outside nature's window (her value's duration in the domain from the token's start, \
and an observed timeline's end bounds): too early or too late. A time before the last event is one \
too. The run ends with this violation and its record (the trace so far) is written; the controller \
guarantees the plan only against the nature the plan describes.",
    },
    CodeInfo {
        code: "E1023",
        title: "a nature's token not observed by its latest end",
        explanation: "The clock (the wall clock, or the times the system reports with `--clock \
external`) passed the latest time at which one of nature's running tokens may end, and the system \
has not reported its end. Either the system's activity overran what the domain allows, or the \
system did not send `{\"ended\": ...}`. The run ends and its record is written.",
    },
    CodeInfo {
        code: "E1025",
        title: "cannot listen on the address",
        explanation: "`tgac execute --listen ADDR` binds a TCP socket at ADDR (`HOST:PORT`, or \
`PORT` alone for 127.0.0.1:PORT) and accepts one connection. The address is malformed, in use, or \
not this machine's, or accepting failed.",
    },
    CodeInfo {
        code: "E1024",
        title: "the system went away before the plan was executed",
        explanation: "The input of `tgac execute` (stdin, or the TCP connection with `--listen`) \
ended before the controller said the plan is executed. The run ends and its record (what happened \
so far) is written with the outcome `aborted`.",
    },
];
