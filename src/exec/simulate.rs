//! Simulated runs of a controller against nature: nature ends her tokens within
//! her duration bounds (drawn uniformly, earliest, latest, or adversarially), the
//! [`Executive`] asks the controller what to end at every instant and monitors the
//! run, and the runs are summed up (completion time: mean, standard deviation and variance, min, max).
//!
//! A run goes event by event. At time `now` the controller ends what it wants and
//! says when it wants to be asked again (`At(c)`); nature's next token end `n` (the
//! earliest end of her running tokens) happens first when `n <= c` (ties go to
//! nature, as in the game: the controller may react at the same instant), else time
//! moves to `c`. A run ends when the controller says the plan is executed.
//!
//! The completion time of a run is the end of its last token that is not the last
//! of its planned timeline (the last tokens last to the horizon; observed
//! timelines are not the plan's activities): when the plan's activities are over,
//! as in the paper's Table 5.

use super::{Controller, Event, Executive, Next, PlanModel, Tick, TokenId};
use crate::diagnostic::Diagnostic;
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

/// Moves of a run before it is declared not to progress (E1007).
const MAX_STEPS: usize = 1_000_000;

/// How nature picks the ends of her tokens.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum NatureMode {
    /// Uniformly over the ticks of her duration bounds (reproducible with the seed).
    #[default]
    Random,
    /// As early as her bounds allow.
    Earliest,
    /// As late as her bounds allow (an unbounded duration: at the horizon).
    Latest,
    /// Reactive: one tick after the controller's next planned action when that
    /// falls inside her bounds (to catch it out), else as late as allowed.
    Adversarial,
}

#[derive(Clone, Copy, Debug)]
pub struct SimOptions {
    pub runs: usize,
    pub seed: u64,
    pub nature: NatureMode,
}

impl Default for SimOptions {
    fn default() -> SimOptions {
        SimOptions { runs: 20, seed: 0, nature: NatureMode::Random }
    }
}

/// One run: its completion time and trace.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Run {
    /// Plan units.
    pub completion: f64,
    pub trace: Vec<Event>,
}

/// Figures over runs (plan units).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct Summary {
    pub runs: usize,
    pub mean: f64,
    /// Population variance.
    pub variance: f64,
    /// Population standard deviation (the square root of `variance`).
    pub std_dev: f64,
    pub min: f64,
    pub max: f64,
}

impl Summary {
    pub fn of(xs: &[f64]) -> Summary {
        if xs.is_empty() {
            return Summary::default();
        }
        let n = xs.len() as f64;
        let mean = xs.iter().sum::<f64>() / n;
        let variance = xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n;
        let min = xs.iter().copied().fold(f64::INFINITY, f64::min);
        let max = xs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        Summary { runs: xs.len(), mean, variance, std_dev: variance.sqrt(), min, max }
    }
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct Report {
    pub runs: Vec<Run>,
    pub summary: Summary,
}

/// Runs `opts.runs` simulations of `controller` on `model`.
pub fn simulate<C: Controller>(
    controller: C,
    model: &PlanModel,
    opts: &SimOptions,
) -> Result<Report, Diagnostic> {
    let mut ex = Executive::new(controller, model);
    let mut rng = StdRng::seed_from_u64(opts.seed);
    let mut runs = Vec::new();
    for _ in 0..opts.runs {
        ex.reset();
        runs.push(run(&mut ex, model, opts.nature, &mut rng)?);
    }
    let times: Vec<f64> = runs.iter().map(|r| r.completion).collect();
    Ok(Report { summary: Summary::of(&times), runs })
}

/// Nature's side of a run: when each of her running tokens ends.
struct World<'a> {
    model: &'a PlanModel,
    mode: NatureMode,
    /// Per token: `(start, drawn end)` while it runs (nature's tokens only).
    running: Vec<Option<(Tick, Tick)>>,
}

impl World<'_> {
    fn start(&mut self, token: TokenId, now: Tick, rng: &mut StdRng) {
        let t = &self.model.tokens[token];
        if t.controllable {
            return;
        }
        let (lo, hi) = self.bounds(token, now);
        let end = match self.mode {
            NatureMode::Random => rng.random_range(lo..=hi),
            NatureMode::Earliest => lo,
            NatureMode::Latest | NatureMode::Adversarial => hi,
        };
        self.running[token] = Some((now, end));
    }

    fn bounds(&self, token: TokenId, start: Tick) -> (Tick, Tick) {
        self.model.nature_window(token, start)
    }

    /// The next end of nature's, given the controller's next planned time.
    fn next(&self, planned: Option<Tick>) -> Option<(Tick, TokenId)> {
        self.running
            .iter()
            .enumerate()
            .filter_map(|(k, r)| {
                let (start, end) = (*r)?;
                let at = match (self.mode, planned) {
                    (NatureMode::Adversarial, Some(c)) => {
                        let (lo, hi) = self.bounds(k, start);
                        if (lo..hi).contains(&c) { c + 1 } else { end }
                    }
                    _ => end,
                };
                Some((at, k))
            })
            .min()
    }
}

fn run<C: Controller>(
    ex: &mut Executive<C>,
    model: &PlanModel,
    mode: NatureMode,
    rng: &mut StdRng,
) -> Result<Run, Diagnostic> {
    let mut world = World { model, mode, running: vec![None; model.tokens.len()] };
    for &t in &model.firsts {
        world.start(t, 0, rng);
    }
    let mut now = 0;
    for _ in 0..MAX_STEPS {
        let step = ex.step(now)?;
        for &t in &step.ended {
            if let Some(n) = model.tokens[t].next {
                world.start(n, now, rng);
            }
        }
        let planned = match step.next {
            Next::Done => return Ok(finish(ex, model)),
            Next::At(c) => Some(c),
            Next::Event => None,
        };
        let nature = world.next(planned).filter(|(n, _)| planned.is_none_or(|c| *n <= c));
        match (nature, planned) {
            (Some((n, tok)), _) => {
                now = n.max(now);
                ex.observe(now, tok)?;
                world.running[tok] = None;
                if let Some(next) = model.tokens[tok].next {
                    world.start(next, now, rng);
                }
            }
            (None, Some(c)) => now = c,
            (None, None) => {
                return Err(Diagnostic::error(
                    "E1007",
                    format!(
                        "internal error: at {} the controller waits for nature, who has no token running",
                        model.units(now)
                    ),
                ));
            }
        }
    }
    Err(Diagnostic::error(
        "E1007",
        format!("internal error: a run took more than {MAX_STEPS} steps"),
    ))
}

/// The run `ex` made: its completion time and its trace.
pub fn finish<C: Controller>(ex: &Executive<C>, model: &PlanModel) -> Run {
    let completion = (0..model.tokens.len())
        .filter(|&t| !model.tokens[t].last && !model.tokens[t].external)
        .filter_map(|t| ex.end_of(t))
        .max()
        .unwrap_or(0);
    Run { completion: model.units(completion), trace: ex.trace().to_vec() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summary_of_runs() {
        let s = Summary::of(&[1.0, 3.0]);
        assert_eq!(
            s,
            Summary { runs: 2, mean: 2.0, variance: 1.0, std_dev: 1.0, min: 1.0, max: 3.0 }
        );
        assert_eq!(Summary::of(&[]).runs, 0);
    }
}
