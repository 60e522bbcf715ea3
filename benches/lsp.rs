//! `tgac lsp` latency: the time from a change of a 1,000-line domain to its
//! diagnostics. Two measures: in process (the server's handling of `didChange`
//! and its analysis, [`tgac::lsp::Server::flush`]), and end to end over stdio
//! against the built binary (JSON-RPC both ways, the server's debounce included),
//! as an editor sees it. Each change toggles a typo, so every one is analysed anew.

use criterion::{Criterion, criterion_group, criterion_main};
use lsp_server::{Message, Notification};
use serde_json::{Value, json};
use std::io::{BufRead, BufReader, Read, Write};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// A domain of `n` state variables, each with three values, its transitions and a
/// synchronization on the one before it (19 lines each).
fn domain(n: usize) -> String {
    let mut s = String::from(
        "DOMAIN Big {\n    TEMPORAL_MODULE temporal_module = [0, 1000], 1000;\n    PAR_TYPE NumericParameterType coordinate = [-100, 100];\n\n",
    );
    for i in 0..n {
        s += &format!(
            "    COMP_TYPE SingletonStateVariable Type{i} (Idle(), Busy(coordinate), Done()) {{
        VALUE Idle() [1, +INF] MEETS {{
            Busy(?x);
        }}
        VALUE <u> Busy(?x) [5, 20] MEETS {{
            Done();
        }}
        VALUE Done() [1, +INF] MEETS {{
            Idle();
        }}
    }}
    COMPONENT Comp{i} {{FLEXIBLE tl{i}(functional)}} : Type{i};
"
        );
        if i > 0 {
            let j = i - 1;
            s += &format!(
                "    SYNCHRONIZE Comp{i}.tl{i} {{
        VALUE Busy(?x) {{
            cd1 Comp{j}.tl{j}.Done();
            AFTER [0, +INF] cd1;
        }}
    }}
"
            );
        }
        s.push('\n');
    }
    s + "}\n"
}

struct Nothing;

impl tgac::lsp::analysis::Disk for Nothing {
    fn read(&self, _: &Path) -> Option<String> {
        None
    }
    fn ddl_files(&self, _: &Path) -> Vec<PathBuf> {
        Vec::new()
    }
}

const URI: &str = "file:///bench/big.ddl";

fn open(text: &str) -> Value {
    json!({ "textDocument": { "uri": URI, "languageId": "ddl", "version": 1, "text": text } })
}

fn change(text: &str, version: i32) -> Value {
    json!({ "textDocument": { "uri": URI, "version": version }, "contentChanges": [{ "text": text }] })
}

fn note(method: &str, params: Value) -> Message {
    Message::Notification(Notification::new(method.into(), params))
}

/// The two texts a change toggles between: the domain, and the domain with a typo.
fn texts() -> [String; 2] {
    let right = domain(53);
    let typo = right.replacen("cd1 Comp3.tl3.Done()", "cd1 Comp3.tl3.Dne()", 1);
    eprintln!("benchmark input: a domain of {} lines", right.lines().count());
    [right, typo]
}

fn in_process(c: &mut Criterion) {
    let texts = texts();
    let mut server = tgac::lsp::Server::new(Box::new(Nothing));
    server.handle(note("textDocument/didOpen", open(&texts[0])));
    assert_eq!(server.flush().len(), 1);
    let mut version = 1;
    c.bench_function("lsp: change of a 1,000-line domain to its diagnostics (in process)", |b| {
        b.iter(|| {
            version += 1;
            let text = &texts[(version % 2) as usize];
            server.handle(note("textDocument/didChange", change(text, version)));
            let out = server.flush();
            assert_eq!(out.len(), 1);
        })
    });
}

/// The built binary, `tgac lsp`, as a child with its pipes.
struct Child {
    child: std::process::Child,
    stdin: std::process::ChildStdin,
    stdout: BufReader<std::process::ChildStdout>,
}

impl Child {
    fn send(&mut self, v: Value) {
        let body = v.to_string();
        write!(self.stdin, "Content-Length: {}\r\n\r\n{body}", body.len()).unwrap();
        self.stdin.flush().unwrap();
    }

    fn recv(&mut self) -> Value {
        let mut len = 0;
        loop {
            let mut line = String::new();
            self.stdout.read_line(&mut line).unwrap();
            let line = line.trim_end();
            if line.is_empty() {
                break;
            }
            if let Some(n) = line.strip_prefix("Content-Length: ") {
                len = n.parse().unwrap();
            }
        }
        let mut body = vec![0; len];
        self.stdout.read_exact(&mut body).unwrap();
        serde_json::from_slice(&body).unwrap()
    }

    /// Waits for the diagnostics of `version`; returns how many errors they hold.
    fn diagnostics(&mut self, version: i32) -> usize {
        loop {
            let v = self.recv();
            if v["method"] == "textDocument/publishDiagnostics" && v["params"]["version"] == version
            {
                let diags = v["params"]["diagnostics"].as_array().unwrap();
                return diags.iter().filter(|d| d["severity"] == 1).count();
            }
        }
    }
}

fn over_stdio(c: &mut Criterion) {
    let texts = texts();
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_tgac"))
        .arg("lsp")
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("tgac lsp starts");
    let stdin = child.stdin.take().unwrap();
    let stdout = BufReader::new(child.stdout.take().unwrap());
    let mut s = Child { child, stdin, stdout };
    s.send(json!({ "jsonrpc": "2.0", "id": 1, "method": "initialize", "params": { "capabilities": {} } }));
    s.recv();
    s.send(json!({ "jsonrpc": "2.0", "method": "initialized", "params": {} }));
    s.send(
        json!({ "jsonrpc": "2.0", "method": "textDocument/didOpen", "params": open(&texts[0]) }),
    );
    assert_eq!(s.diagnostics(1), 0);
    let mut version = 1;
    c.bench_function("lsp: change of a 1,000-line domain to its diagnostics (stdio, debounce included)", |b| {
        b.iter_custom(|iters| {
            let mut total = Duration::ZERO;
            for _ in 0..iters {
                version += 1;
                let text = &texts[(version % 2) as usize];
                let t0 = Instant::now();
                s.send(json!({ "jsonrpc": "2.0", "method": "textDocument/didChange", "params": change(text, version) }));
                let errors = s.diagnostics(version);
                total += t0.elapsed();
                assert_eq!(errors, (version % 2) as usize, "the typo's error, and none without it");
            }
            total
        })
    });
    s.send(json!({ "jsonrpc": "2.0", "id": 2, "method": "shutdown", "params": null }));
    s.recv();
    s.send(json!({ "jsonrpc": "2.0", "method": "exit", "params": null }));
    let _ = s.child.wait();
}

criterion_group!(benches, in_process, over_stdio);
criterion_main!(benches);
