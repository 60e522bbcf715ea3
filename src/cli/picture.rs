//! `--gantt FILE.svg` (on `check`, `solve` and `simulate`): the plan's Gantt chart,
//! written atomically.

use super::Session;
use crate::ir::Plan;
use crate::picture::{self, GanttOptions};
use std::path::{Path, PathBuf};

/// The flags every command with a Gantt chart takes.
#[derive(clap::Args, Debug, Default)]
pub struct GanttArgs {
    /// Draw the plan as a Gantt chart into FILE (SVG): a row per timeline, tokens
    /// from earliest start to latest end, end windows dark, nature's in orange.
    #[arg(long, value_name = "FILE.svg")]
    pub gantt: Option<PathBuf>,
    /// Draw the plan's relations as arrows on the Gantt chart.
    #[arg(long, requires = "gantt")]
    pub gantt_relations: bool,
}

impl GanttArgs {
    /// Writes the chart if asked; problems are reported into the session.
    pub fn write(
        &self,
        session: &mut Session,
        plan: &Plan,
        nature: Vec<bool>,
        runs: Vec<Vec<(usize, f64)>>,
        inputs: &[PathBuf],
    ) {
        let Some(path) = &self.gantt else { return };
        let opts = GanttOptions { nature, runs, relations: self.gantt_relations };
        match picture::gantt(plan, &opts) {
            Ok(svg) => write(session, path, &svg, inputs),
            Err(d) => session.report([d]),
        }
    }
}

fn write(session: &mut Session, path: &Path, svg: &str, inputs: &[PathBuf]) {
    if let Err(d) = super::io::write_atomic(path, svg.as_bytes(), inputs) {
        session.report([d]);
    }
}

/// Whether each token's end is nature's, as the plan says against its domain (or,
/// without one, as the plan tags it).
pub fn nature_of(plan: &Plan, domain: Option<&crate::ir::Domain>) -> Vec<bool> {
    match domain.and_then(|d| crate::plan::resolve(plan, d).0) {
        Some(r) => r.controllable.iter().map(|c| !c).collect(),
        None => plan
            .timelines
            .iter()
            .flat_map(|tl| tl.tokens.iter().map(move |t| tl.external || t.controllable == Some(false)))
            .collect(),
    }
}
