//! tgac: flexible temporal plans to timed games, solved into controllers.
//!
//! The pipeline, one module a stage (see `docs/ARCHITECTURE.md`):
//! [`source`] → [`syntax`] → [`sema`] → [`ir`] (with [`plan`]) → [`ta`] → [`export`] / [`solver`];
//! [`uppaal`] reads UPPAAL-TIGA models into [`ta`] networks;
//! [`cli`] is the only module that reads files, prints or picks exit codes.

// Diagnostics are the error type of every fallible stage function; they are large
// (labels, help, notes) but only travel on the cold error path.
#![allow(clippy::result_large_err)]

pub mod bench;
pub mod cli;
pub mod diagnostic;
pub mod exec;
pub mod export;
pub mod fuzzing;
pub mod ir;
pub mod lsp;
pub mod picture;
pub mod plan;
pub mod planner;
pub mod sema;
pub mod solver;
pub mod source;
pub mod stnu;
pub mod syntax;
pub mod ta;
pub mod uppaal;
