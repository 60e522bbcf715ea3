//! `tgac lsp`: the language server over stdio. The transport (`lsp-server`'s
//! connection: JSON-RPC with `Content-Length` headers) and the loop live here; the
//! answers come from [`crate::lsp::Server`].
//!
//! The loop keeps the server responsive: every message waiting is handled before
//! anything is analysed, so a burst of changes is analysed once, at the latest
//! version of each document; and the analysis waits [`DEBOUNCE`] after the last
//! change for the next one (a request is answered at once, on the latest text). A
//! solve asked for runs on a thread of its own, so that the server goes on
//! answering; a change of its document before it ends makes it moot.

use crate::lsp::{Server, analysis::Disk};
use lsp_server::{Connection, Message};
use std::path::{Path, PathBuf};
use std::time::Duration;

/// How long the server waits after a change for another before analysing.
pub const DEBOUNCE: Duration = Duration::from_millis(30);

/// How often the loop looks for the end of a solve running on its thread.
const SOLVE_POLL: Duration = Duration::from_millis(20);

#[derive(clap::Args, Debug)]
pub struct Args {
    /// Accepted for editors that pass it (the server always talks over stdio).
    #[arg(long)]
    pub stdio: bool,
}

/// The files beside a document, read from the file system.
struct FileSystem;

impl Disk for FileSystem {
    fn read(&self, path: &Path) -> Option<String> {
        std::fs::read(path).ok().map(|b| crate::source::decode(&b).text)
    }

    fn ddl_files(&self, dir: &Path) -> Vec<PathBuf> {
        let Ok(entries) = std::fs::read_dir(dir) else { return Vec::new() };
        let mut files: Vec<PathBuf> = entries
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|x| x == "ddl"))
            .collect();
        files.sort();
        files
    }
}

/// Runs the server until the client shuts it down; `false` on a protocol error.
pub fn run(_args: Args) -> bool {
    let (connection, io) = Connection::stdio();
    let served = serve(&connection);
    drop(connection);
    let joined = io.join();
    match (served, joined) {
        (Ok(()), Ok(())) => true,
        (Err(e), _) => {
            eprintln!("tgac lsp: {e}");
            false
        }
        (_, Err(e)) => {
            eprintln!("tgac lsp: {e}");
            false
        }
    }
}

fn serve(connection: &Connection) -> Result<(), String> {
    let caps = serde_json::to_value(crate::lsp::capabilities()).map_err(|e| e.to_string())?;
    let init = serde_json::json!({
        "capabilities": caps,
        "serverInfo": { "name": "tgac", "version": env!("CARGO_PKG_VERSION") },
    });
    let (id, _params) = connection.initialize_start().map_err(|e| e.to_string())?;
    connection.initialize_finish(id, init).map_err(|e| e.to_string())?;
    let mut server = Server::new(Box::new(FileSystem));
    loop {
        let wait = if server.has_stale() {
            Some(DEBOUNCE)
        } else if server.is_solving() {
            Some(SOLVE_POLL)
        } else {
            None
        };
        let received = match wait {
            Some(t) => connection.receiver.recv_timeout(t).map_err(|e| e.is_timeout()),
            None => connection.receiver.recv().map_err(|_| false),
        };
        let msg = match received {
            Ok(m) => m,
            Err(true) => {
                let mut out = server.flush();
                out.extend(server.poll());
                send(connection, out)?;
                continue;
            }
            Err(false) => return Ok(()),
        };
        if let Message::Request(req) = &msg
            && connection.handle_shutdown(req).map_err(|e| e.to_string())?
        {
            return Ok(());
        }
        let mut out = server.handle(msg);
        out.extend(server.poll());
        send(connection, out)?;
    }
}

fn send(connection: &Connection, out: Vec<Message>) -> Result<(), String> {
    for m in out {
        connection.sender.send(m).map_err(|e| e.to_string())?;
    }
    Ok(())
}
