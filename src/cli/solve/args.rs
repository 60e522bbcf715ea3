//! The arguments of `tgac solve`, shared by the ways it solves (a network, a plan on
//! zones or on the STNU path, an UPPAAL model).

use crate::cli::args::{AlgorithmArg, Format, ObjectiveArg, StrategyFormat};
use crate::cli::{limits::LimitArgs, lowering::LowerArgs, picture::GanttArgs};
use crate::diagnostic::Diagnostic;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// `NET.json`, `DOMAIN.ddl PLAN`, or `PLAN` alone.
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Which query of the network to solve (1 = the first).
    #[arg(long, default_value_t = 1)]
    pub query: usize,
    /// UPPAAL models: solve every query, in order.
    #[arg(long)]
    pub all_queries: bool,
    /// UPPAAL XTA models: the query file (default: `MODEL.q` beside the model).
    #[arg(long, value_name = "FILE")]
    pub queries: Option<PathBuf>,
    /// Output of the verdict and statistics.
    #[arg(long, value_enum, default_value_t = Format::Human)]
    pub format: Format,
    /// Write the controller (or, when lost, nature's counter-play) to FILE:
    /// `.json` as JSON, anything else in UPPAAL-TIGA's text form.
    #[arg(long, value_name = "FILE")]
    pub strategy: Option<PathBuf>,
    /// The strategy file's form: `tiga` (UPPAAL-TIGA's text, which PLATINUm's
    /// executive loads; the plan is then solved on zones even when it is an STNU),
    /// `dispatcher` (the STNU path's controller), `json`. Default: `json` for
    /// `FILE.json`, else the text form of the path that solves.
    #[arg(long, value_enum, value_name = "FORM", requires = "strategy")]
    pub strategy_format: Option<StrategyFormat>,
    /// Exit with status 4 when the verdict is `not controllable` (for scripts; a
    /// limit reached is still 3).
    #[arg(long)]
    pub fail_if_not_controllable: bool,
    /// Print the strategy or counter-play explained on the plan (origins of edges).
    #[arg(long)]
    pub explain: bool,
    /// Only the verdict: no strategy or counter-play is extracted, checked or
    /// written (refused beside the flags that ask for one).
    #[arg(long, conflicts_with_all = ["strategy", "explain", "write_strategy", "trace"])]
    pub no_evidence: bool,
    /// verifytga's `-w0`, UPPAAL models: print the strategy in TIGA's text form
    /// (other formats are refused).
    #[arg(short = 'w', value_name = "N")]
    pub write_strategy: Option<u8>,
    /// verifytga's `-t0`, UPPAAL models: print a trace (the strategy, or nature's
    /// counter-play when the property does not hold) on stderr.
    #[arg(short = 't', value_name = "N")]
    pub trace: Option<u8>,
    #[command(flatten)]
    pub limits: LimitArgs,
    /// Which game algorithm.
    #[arg(long, value_enum, default_value_t = AlgorithmArg::Auto)]
    pub algorithm: AlgorithmArg,
    /// `control`: decide the query; `time`: also minimise the worst-case time to
    /// its goal (reachability queries; UPPAAL-TIGA's `control_t*`), on zones.
    #[arg(long, value_enum, default_value_t = ObjectiveArg::Control)]
    pub objective: ObjectiveArg,
    #[command(flatten)]
    pub lowering: LowerArgs,
    #[command(flatten)]
    pub gantt: GanttArgs,
}

impl Args {
    /// The forms of the evidence that this command shows or writes, `None` when it
    /// needs none: networks and plans (the strategy file's form, `--explain`, the Gantt
    /// chart's counter-play).
    pub fn forms(&self) -> Option<crate::solver::Forms> {
        let file = self.strategy.is_some();
        let forms = crate::solver::Forms {
            text: file && !self.strategy_json(),
            json: file && self.strategy_json(),
            explained: self.explain || self.gantt.gantt.is_some(),
        };
        (forms != crate::solver::Forms::default()).then_some(forms)
    }

    /// [`Args::forms`] for UPPAAL models: the text form for `-w0` and the strategy
    /// file (always verifytga's text), explained for `--explain` and `-t0`.
    pub fn uppaal_forms(&self) -> Option<crate::solver::Forms> {
        let forms = crate::solver::Forms {
            text: self.strategy.is_some() || self.write_strategy.is_some(),
            json: false,
            explained: self.explain || self.trace.is_some(),
        };
        (forms != crate::solver::Forms::default()).then_some(forms)
    }

    /// Whether the strategy file is written as JSON.
    pub fn strategy_json(&self) -> bool {
        match self.strategy_format {
            Some(f) => f == StrategyFormat::Json,
            None => {
                self.strategy.as_ref().is_some_and(|p| p.extension().is_some_and(|e| e == "json"))
            }
        }
    }

    /// W1026 when `--strategy-format` writes a form other than the one the file's
    /// name says (JSON for `.json`, the text form otherwise).
    pub fn form_mismatch(&self) -> Option<Diagnostic> {
        let (path, form) = (self.strategy.as_ref()?, self.strategy_format?);
        let named_json = path.extension().is_some_and(|e| e == "json");
        if named_json == (form == StrategyFormat::Json) {
            return None;
        }
        let (named, written) = if named_json { ("JSON", "text") } else { ("text", "JSON") };
        Some(
            Diagnostic::warning(
                "W1026",
                format!(
                    "`{}` is named as {named} but `--strategy-format` writes it as {written}",
                    path.display()
                ),
            )
            .help(if named_json {
                "name the file `.txt` (or drop `--strategy-format`) so that its name says its form"
            } else {
                "name the file `.json` so that its name says its form"
            }),
        )
    }

    /// The strategy file's bytes: `json`, or `text` (the text form), with the
    /// fingerprint of the plan and domain when there is one (first line of the text,
    /// `fingerprint` member of the JSON).
    pub fn strategy_bytes(
        &self,
        json: &serde_json::Value,
        text: &str,
        stamp: Option<&crate::exec::fingerprint::Fingerprint>,
    ) -> String {
        let pretty =
            |v: &serde_json::Value| serde_json::to_string_pretty(v).unwrap_or_default() + "\n";
        match (self.strategy_json(), stamp) {
            (true, Some(f)) => pretty(&f.stamp_json(json.clone())),
            (true, None) => pretty(json),
            (false, Some(f)) if text.ends_with('\n') || text.is_empty() => {
                text.to_string() + &f.line()
            }
            (false, Some(f)) => format!("{text}\n{}", f.line()),
            (false, None) => text.to_string(),
        }
    }
}
