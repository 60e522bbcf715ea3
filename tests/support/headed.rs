//! The test files of a folder that say what they expect in header lines
//! (`// KEY: VALUE`, e.g. `// zones: controllable`, `// domain: two_arms.ddl`). Apart
//! from `support/mod.rs`, so that only the test crates that read such files include it
//! (`#[path = "support/headed.rs"] mod headed;`).

use std::path::{Path, PathBuf};

/// A file and its text.
pub struct Headed {
    pub path: PathBuf,
    pub text: String,
}

impl Headed {
    /// Every file of `dir`, by name.
    pub fn all(dir: &Path) -> Vec<Headed> {
        let mut paths: Vec<PathBuf> =
            std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).collect();
        paths.sort();
        let read = |path: PathBuf| Headed { text: std::fs::read_to_string(&path).unwrap(), path };
        paths.into_iter().map(read).collect()
    }

    /// The value of the first line `// KEY: VALUE`, trimmed.
    pub fn header(&self, key: &str) -> Option<&str> {
        let prefix = format!("// {key}:");
        self.text.lines().find_map(|l| l.strip_prefix(&prefix)).map(str::trim)
    }

    /// The file named by `// domain: FILE`, beside this one.
    pub fn domain(&self) -> PathBuf {
        let name =
            self.header("domain").unwrap_or_else(|| panic!("{}: no domain", self.path.display()));
        self.path.with_file_name(name)
    }
}
