//! `tgac execute [DOMAIN] PLAN [--strategy FILE]`: the plan's controller run live
//! against a real system, speaking line-delimited JSON on stdin/stdout (or on one TCP
//! connection with `--listen ADDR`). The system reports the ends of nature's tokens
//! (`{"ended": "tok", "at": 12.5}`) and, with `--clock external`, its time
//! (`{"now": 13}`); tgac sends the controller's ends when they fall due (`{"end":
//! "tok", "at": 14}`), on the wall clock (`--time-scale` seconds a time unit) or on
//! the system's times. The protocol is defined in docs/execute.md; the run is an
//! [`crate::exec::live::Live`] run. `--trace FILE` writes the run's record.
//!
//! Exit status: 0 when the plan was executed; 1 for errors in the inputs (or no
//! controller, E1001); 3 for a limit of the solve or an internal error; 5 when the
//! run ended without executing the plan (a violation E1022/E1023, a malformed message
//! E1021, the system gone E1024).

use super::args::ClockArg;
use super::outputs::{ExecuteDiagnostic, ExecuteRecord, RunOutput, TraceEvent};
use super::session::Session;
use crate::diagnostic::Diagnostic;
use crate::exec::live::{Command, Live};
use crate::exec::{Controller, PlanModel, Tick};
use serde_json::{Value, json};
use std::io::{BufRead, Write};
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::time::{Duration, Instant};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// `DOMAIN.ddl PLAN` (a tgac PLAN unit or a PLATINUm plan), or a plan alone.
    #[arg(required = true, num_args = 1..=2, value_name = "[DOMAIN] PLAN")]
    pub files: Vec<PathBuf>,
    /// The controller `tgac solve --strategy FILE` wrote for this plan (any form);
    /// without it the plan is solved now.
    #[arg(long, value_name = "FILE")]
    pub strategy: Option<PathBuf>,
    /// Whose clock: tgac's wall clock, or the times the system sends.
    #[arg(long, value_enum, default_value_t = ClockArg::Wall)]
    pub clock: ClockArg,
    /// Wall clock: seconds of real time per time unit of the plan.
    #[arg(long, default_value_t = 1.0, value_name = "SECONDS", value_parser = positive)]
    pub time_scale: f64,
    /// Speak the protocol on one TCP connection accepted at ADDR (`PORT` alone:
    /// 127.0.0.1:PORT) instead of stdin/stdout.
    #[arg(long, value_name = "ADDR")]
    pub listen: Option<String>,
    /// Write the run's record (its trace, outcome and violation) to FILE as JSON.
    #[arg(long, value_name = "FILE")]
    pub trace: Option<PathBuf>,
    /// Ticks per time unit of the plan (times are rounded to the nearest tick).
    #[arg(long, default_value_t = 10, value_parser = clap::value_parser!(i64).range(1..=1000))]
    pub resolution: i64,
    #[command(flatten)]
    pub limits: super::limits::LimitArgs,
    #[command(flatten)]
    pub lowering: super::lowering::LowerArgs,
}

fn positive(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(x) if x.is_finite() && x > 0.0 => Ok(x),
        _ => Err("expected a positive number of seconds".into()),
    }
}

/// Runs the command; `Some(code)` overrides the session's exit code.
pub fn run(args: Args, session: &mut Session) -> Option<ExitCode> {
    session.profile_by_game = true;
    let loaded = super::load::load(&args.files, session);
    if session.has_errors() {
        return None;
    }
    let lowering = args.lowering.options();
    let (net, p) = super::lowering::lower_loaded(session, &loaded, &lowering)?;
    let domain = p.domain.and_then(|i| loaded.domains[i].as_ref());
    let Some(query) = net.queries.first().cloned() else {
        session.report([Diagnostic::error("E0605", "the network has no query")]);
        return None;
    };
    let inputs = super::controller::Inputs {
        net: &net,
        query: &query,
        plan: &p.plan,
        domain,
        lowering: &lowering,
        resolution: args.resolution,
        limits: &args.limits,
    };
    let made = match &args.strategy {
        Some(path) => super::controller::from_file(&inputs, path, session),
        None => super::controller::solved(&inputs, session),
    };
    let mut ready = match made {
        Ok(r) => r,
        Err(code) => return code,
    };
    let (input, output) = connect(&args, session)?;
    session.flush();
    let fingerprint = crate::exec::fingerprint::Fingerprint::of(&p.plan, domain).hash;
    let mut talk = Talk { out: output, model: &ready.model };
    talk.send(hello(&args, &p.plan, &ready.model, ready.kind, &fingerprint));
    let clock = Clock { kind: args.clock, start: Instant::now(), scale: args.time_scale };
    let end = drive(&mut *ready.controller, &ready.model, &input, &clock, &mut talk);
    let record = ExecuteRecord {
        plan: p.plan.name.clone(),
        fingerprint,
        controller: ready.kind.into(),
        clock: args.clock,
        resolution: args.resolution,
        outcome: end.outcome.into(),
        diagnostic: end
            .diagnostic
            .as_ref()
            .map(|d| ExecuteDiagnostic { code: d.code.clone(), message: d.message.clone() }),
        runs: vec![run_output(&ready.model, &end.run)],
    };
    if let Some(path) = &args.trace {
        let text = serde_json::to_string_pretty(&record).unwrap_or_default() + "\n";
        if let Err(d) = super::io::write_atomic(path, text.as_bytes(), &args.files) {
            session.report([d]);
        }
    }
    match end.diagnostic {
        None => None,
        Some(d) => {
            session.report([d]);
            session.flush();
            Some(ExitCode::from(5))
        }
    }
}

/// The protocol's input (lines, through a reader thread) and output.
type Io = (Receiver<Option<String>>, Box<dyn Write>);

/// stdin/stdout, or the one connection accepted at `--listen`.
fn connect(args: &Args, session: &mut Session) -> Option<Io> {
    let Some(addr) = &args.listen else {
        return Some((lines(|| std::io::stdin().lock()), Box::new(std::io::stdout())));
    };
    let addr = if addr.contains(':') { addr.clone() } else { format!("127.0.0.1:{addr}") };
    let listener = match std::net::TcpListener::bind(&addr) {
        Ok(l) => l,
        Err(e) => {
            session.report([Diagnostic::error("E1025", format!("cannot listen on `{addr}`: {e}"))]);
            return None;
        }
    };
    let local = listener.local_addr().map_or(addr, |a| a.to_string());
    if !session.quiet {
        eprintln!("listening on {local}");
    }
    let accepted = listener.accept().and_then(|(s, _)| Ok((s.try_clone()?, s)));
    match accepted {
        Ok((r, w)) => Some((lines(move || std::io::BufReader::new(r)), Box::new(w))),
        Err(e) => {
            session
                .report([Diagnostic::error("E1025", format!("no connection on `{local}`: {e}"))]);
            None
        }
    }
}

/// The lines of `r`, read on a thread; `None` at the end of the input.
fn lines<R: BufRead>(reader: impl FnOnce() -> R + Send + 'static) -> Receiver<Option<String>> {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for line in reader().lines() {
            let Ok(line) = line else { break };
            if tx.send(Some(line)).is_err() {
                return;
            }
        }
        let _ = tx.send(None);
    });
    rx
}

struct Clock {
    kind: ClockArg,
    start: Instant,
    scale: f64,
}

impl Clock {
    /// The wall clock's time in ticks.
    fn now(&self, model: &PlanModel) -> Tick {
        let units = self.start.elapsed().as_secs_f64() / self.scale;
        (units * model.ticks_per_unit as f64).floor() as Tick
    }

    /// How long until tick `t` on the wall clock.
    fn until(&self, t: Tick, model: &PlanModel) -> Duration {
        let at = t as f64 / model.ticks_per_unit as f64 * self.scale;
        Duration::from_secs_f64(at).saturating_sub(self.start.elapsed())
    }
}

struct Talk<'m> {
    out: Box<dyn Write>,
    model: &'m PlanModel,
}

impl Talk<'_> {
    fn send(&mut self, v: Value) {
        let _ = writeln!(self.out, "{v}");
        let _ = self.out.flush();
    }

    fn commands(&mut self, cs: &[Command]) {
        for c in cs {
            let at = self.model.units(c.at);
            self.send(json!({ "end": self.model.tokens[c.token].name, "at": at }));
        }
    }
}

/// How a run ended.
struct End {
    outcome: &'static str,
    diagnostic: Option<Diagnostic>,
    run: crate::exec::simulate::Run,
}

/// The loop: inputs and due times in, commands out, until the plan is executed or
/// the run fails.
fn drive(
    ctl: &mut dyn Controller,
    model: &PlanModel,
    input: &Receiver<Option<String>>,
    clock: &Clock,
    talk: &mut Talk,
) -> End {
    let (mut live, first) = match Live::start(ctl, model) {
        Ok(x) => x,
        Err(d) => return failed::<&mut dyn Controller>(talk, None, d, model),
    };
    talk.commands(&first);
    loop {
        if live.done() {
            let run = live.record();
            let at = model.units(live.now());
            talk.send(json!({ "done": "executed", "at": at, "completion": run.completion }));
            return End { outcome: "executed", diagnostic: None, run };
        }
        talk.send(json!({ "waiting": model.units(live.now()), "next": live.next_decision().map(|t| model.units(t)) }));
        let got = match (clock.kind, live.due()) {
            (ClockArg::Wall, Some(t)) => match input.recv_timeout(clock.until(t, model)) {
                Ok(line) => Some(line),
                Err(RecvTimeoutError::Timeout) => None,
                Err(RecvTimeoutError::Disconnected) => Some(None),
            },
            _ => Some(input.recv().unwrap_or(None)),
        };
        let mut sent = Vec::new();
        let step = match got {
            None => live.advance(clock.now(model).max(live.due().unwrap_or(0)), &mut sent),
            Some(None) => {
                let d = Diagnostic::error(
                    "E1024",
                    format!(
                        "the system's input ended at {} before the plan was executed",
                        model.units(live.now())
                    ),
                );
                return failed(talk, Some(&live), d, model);
            }
            Some(Some(line)) => message(&line, &mut live, clock, model, &mut sent),
        };
        talk.commands(&sent);
        if let Err(d) = step {
            return failed(talk, Some(&live), d, model);
        }
    }
}

/// One input line.
fn message<C: Controller>(
    line: &str,
    live: &mut Live<C>,
    clock: &Clock,
    model: &PlanModel,
    out: &mut Vec<Command>,
) -> Result<(), Diagnostic> {
    if line.trim().is_empty() {
        return Ok(());
    }
    let bad = |m: String| Diagnostic::error("E1021", format!("{m}: `{}`", line.trim()));
    let v: Value = serde_json::from_str(line).map_err(|e| bad(format!("not JSON ({e})")))?;
    let time = |k: &str| -> Result<Option<Tick>, Diagnostic> {
        match v.get(k) {
            None | Some(Value::Null) => Ok(None),
            Some(t) => match t.as_f64().filter(|t| t.is_finite() && *t >= 0.0) {
                Some(t) => Ok(Some((t * model.ticks_per_unit as f64).round() as Tick)),
                None => Err(bad(format!("`{k}` is not a time (a number >= 0)"))),
            },
        }
    };
    let external = clock.kind == ClockArg::External;
    if let Some(tok) = v.get("ended") {
        let tok = tok.as_str().ok_or_else(|| bad("`ended` is not a token name".into()))?;
        let at = match (external, time("at")?) {
            (true, Some(t)) => t,
            (true, None) => {
                return Err(bad("an observation without `at` (`--clock external`)".into()));
            }
            (false, _) => clock.now(model).max(live.now()),
        };
        return live.observe(at, tok, out);
    }
    if v.get("now").is_some() {
        if !external {
            return Err(bad("`now` is the system's clock: run with `--clock external`".into()));
        }
        return live.advance(time("now")?.unwrap_or(0), out);
    }
    Err(bad("expected `{\"ended\": TOKEN, \"at\": T}` or `{\"now\": T}`".into()))
}

fn failed<C: Controller>(
    talk: &mut Talk,
    live: Option<&Live<C>>,
    d: Diagnostic,
    model: &PlanModel,
) -> End {
    let outcome = match d.code.as_str() {
        "E1022" | "E1023" => "violation",
        "E1024" => "aborted",
        _ => "error",
    };
    let at = live.map_or(0.0, |l| model.units(l.now()));
    talk.send(json!({ "done": outcome, "at": at, "code": d.code, "message": d.message }));
    let run = live
        .map_or(crate::exec::simulate::Run { completion: 0.0, trace: Vec::new() }, |l| l.record());
    End { outcome, diagnostic: Some(d), run }
}

/// The first message: the plan, the controller, the clock and the tokens.
fn hello(args: &Args, plan: &crate::ir::Plan, model: &PlanModel, kind: &str, fp: &str) -> Value {
    let tokens: Vec<Value> = model
        .tokens
        .iter()
        .enumerate()
        .map(|(g, t)| {
            let after = (g > 0 && model.tokens[g - 1].next == Some(g))
                .then(|| model.tokens[g - 1].name.clone());
            let mut v = json!({
                "token": t.name,
                "timeline": model.timelines[t.timeline],
                "by": if t.controllable { "controller" } else { "nature" },
                "after": after,
            });
            if !t.controllable {
                v["duration"] = json!([t.contingent.lb, t.contingent.ub]);
                v["end"] = json!([t.observed_end.lb, t.observed_end.ub]);
            }
            v
        })
        .collect();
    json!({
        "start": plan.name,
        "fingerprint": fp,
        "controller": kind,
        "clock": args.clock,
        "resolution": args.resolution,
        "horizon": plan.horizon,
        "tokens": tokens,
    })
}

fn run_output(model: &PlanModel, run: &crate::exec::simulate::Run) -> RunOutput {
    let trace = run
        .trace
        .iter()
        .map(|e| TraceEvent {
            time: model.units(e.time),
            token: model.tokens[e.token].name.clone(),
            by: e.by,
        })
        .collect();
    RunOutput { completion: run.completion, trace }
}
