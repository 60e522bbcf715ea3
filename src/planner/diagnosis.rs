//! Why an exhausted search found no plan. With nature's values, the search keeps every
//! partial plan consistent in the copies of its network where nature takes its longest
//! and its shortest durations (necessary for dynamic controllability), so its
//! exhaustion proves that no *controllable* plan exists, not that no plan does: PLATINUm,
//! which checks only pseudo-controllability, may well plan the problem. A second search
//! without nature (`--accept-uncontrollable`'s), within the first one's partial plans and
//! what is left of the limits, tells the two apart: a consistent plan found makes the
//! diagnostic E0905 (nature's durations are the reason), none says that no plan exists
//! even with nature's durations left free. The search itself is the planner's
//! (`planner::without_nature`); this module words what it found.

use crate::diagnostic::Diagnostic;

/// The search without nature's budget: at least this many partial plans.
pub const MIN_PROBE_NODES: u64 = 1_000;

/// What the search without nature found.
pub struct Probe {
    /// The tokens of the consistent plan it found, if any.
    pub tokens: Option<usize>,
    /// Its partial plans.
    pub nodes: u64,
    /// It ended without a plan and without reaching a limit.
    pub exhausted: bool,
}

/// Rewrites `d`, the exhausted search's E0903, by what the search without nature found.
pub fn explain_exhausted(probe: &Probe, d: &mut Diagnostic) {
    if d.code != "E0903" {
        return;
    }
    let searched = probe.nodes;
    match probe.tokens {
        Some(tokens) => {
            d.code = "E0905".into();
            d.message =
                d.message.replacen("no plan exists", "no dynamically controllable plan exists", 1);
            d.notes.insert(
                0,
                format!(
                    "every partial plan fails when nature takes its longest (or shortest) \
                     durations; with nature's durations left free a consistent plan exists \
                     ({tokens} tokens, found in {searched} partial plans), as PLATINUm, which \
                     checks only pseudo-controllability, would take it"
                ),
            );
            d.help = Some("--accept-uncontrollable takes the first consistent plan".into());
        }
        None if probe.exhausted => d.notes.push(format!(
            "nor is there a consistent plan with nature's durations left free \
             ({searched} partial plans searched)"
        )),
        None => d.notes.push(format!(
            "whether a consistent plan exists with nature's durations left free is not known: \
             that search stopped at its limit ({searched} partial plans)"
        )),
    }
}
