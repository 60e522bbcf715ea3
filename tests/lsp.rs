//! `tgac lsp` driven as an editor drives it: the built binary spawned, JSON-RPC
//! messages with `Content-Length` headers over its stdin and stdout.

mod support;

use serde_json::{Value, json};
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{Receiver, channel};
use std::time::Duration;

/// A client of the server: requests, notifications and what the server sent.
struct Client {
    child: Child,
    stdin: ChildStdin,
    incoming: Receiver<Value>,
    /// Notifications received while waiting for a response.
    notes: Vec<Value>,
    next_id: i64,
}

const WAIT: Duration = Duration::from_secs(60);

impl Client {
    fn start() -> Client {
        let mut child = Command::new(env!("CARGO_BIN_EXE_tgac"))
            .arg("lsp")
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .expect("tgac lsp starts");
        let stdout = child.stdout.take().unwrap();
        let stdin = child.stdin.take().unwrap();
        let (tx, incoming) = channel();
        std::thread::spawn(move || {
            let mut r = BufReader::new(stdout);
            while let Some(v) = read_message(&mut r) {
                if tx.send(v).is_err() {
                    break;
                }
            }
        });
        let mut c = Client { child, stdin, incoming, notes: Vec::new(), next_id: 1 };
        let init = c.request(
            "initialize",
            json!({ "processId": null, "rootUri": null, "capabilities": {} }),
        );
        assert!(init["capabilities"]["hoverProvider"].as_bool().unwrap_or(false), "{init}");
        assert_eq!(init["capabilities"]["textDocumentSync"], 2, "incremental sync: {init}");
        c.notify("initialized", json!({}));
        c
    }

    fn send(&mut self, v: Value) {
        let body = v.to_string();
        write!(self.stdin, "Content-Length: {}\r\n\r\n{body}", body.len()).unwrap();
        self.stdin.flush().unwrap();
    }

    fn notify(&mut self, method: &str, params: Value) {
        self.send(json!({ "jsonrpc": "2.0", "method": method, "params": params }));
    }

    /// Sends a request and waits for its response (`result`, or the error as `Err`).
    fn try_request(&mut self, method: &str, params: Value) -> Result<Value, Value> {
        let id = self.next_id;
        self.next_id += 1;
        self.send(json!({ "jsonrpc": "2.0", "id": id, "method": method, "params": params }));
        loop {
            let v = self.incoming.recv_timeout(WAIT).expect("the server answers");
            if v["id"] == json!(id) && v.get("method").is_none() {
                return match v.get("error") {
                    Some(e) => Err(e.clone()),
                    None => Ok(v["result"].clone()),
                };
            }
            self.notes.push(v);
        }
    }

    fn request(&mut self, method: &str, params: Value) -> Value {
        self.try_request(method, params).unwrap_or_else(|e| panic!("{method}: {e}"))
    }

    /// The next `publishDiagnostics` for `uri` (received before or after this call).
    fn diagnostics(&mut self, uri: &str) -> Vec<Value> {
        let is_it = |v: &Value| {
            v["method"] == "textDocument/publishDiagnostics" && v["params"]["uri"] == uri
        };
        if let Some(i) = self.notes.iter().position(is_it) {
            return self.notes.remove(i)["params"]["diagnostics"].as_array().unwrap().clone();
        }
        loop {
            let v = self.incoming.recv_timeout(WAIT).expect("diagnostics are published");
            if is_it(&v) {
                return v["params"]["diagnostics"].as_array().unwrap().clone();
            }
            self.notes.push(v);
        }
    }

    fn open(&mut self, uri: &str, text: &str) -> Vec<Value> {
        let doc = json!({ "uri": uri, "languageId": "ddl", "version": 1, "text": text });
        self.notify("textDocument/didOpen", json!({ "textDocument": doc }));
        self.diagnostics(uri)
    }

    fn at(&mut self, method: &str, uri: &str, (line, character): (usize, usize)) -> Value {
        let params = json!({ "textDocument": { "uri": uri }, "position": { "line": line, "character": character } });
        self.request(method, params)
    }

    fn stop(mut self) {
        self.request("shutdown", Value::Null);
        self.notify("exit", Value::Null);
        let status = self.child.wait().unwrap();
        assert!(status.success(), "tgac lsp exits cleanly: {status}");
    }
}

fn read_message(r: &mut impl BufRead) -> Option<Value> {
    let mut len = None;
    loop {
        let mut line = String::new();
        if r.read_line(&mut line).ok()? == 0 {
            return None;
        }
        let line = line.trim_end();
        if line.is_empty() {
            break;
        }
        if let Some(n) = line.strip_prefix("Content-Length: ") {
            len = n.parse::<usize>().ok();
        }
    }
    let mut body = vec![0; len?];
    r.read_exact(&mut body).ok()?;
    serde_json::from_slice(&body).ok()
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn uri_of(path: &Path) -> String {
    format!("file://{}", path.display())
}

/// (line, column) of the `nth` occurrence of `needle` in `text`, plus `shift` columns.
fn find(text: &str, needle: &str, shift: usize) -> (usize, usize) {
    let at = text.find(needle).unwrap_or_else(|| panic!("`{needle}` in the text"));
    let line_start = text[..at].rfind('\n').map_or(0, |i| i + 1);
    (text[..at].matches('\n').count(), at - line_start + shift)
}

fn errors(diags: &[Value]) -> Vec<&Value> {
    diags.iter().filter(|d| d["severity"] == 1).collect()
}

fn hover_text(v: &Value) -> String {
    v["contents"]["value"].as_str().unwrap_or_default().to_string()
}

/// A domain with a misspelled value: what the editor shows for it, and what the
/// server answers about the names of the domain.
struct Domain<'a> {
    name: &'a str,
    text: String,
    /// A value's use, its misspelling, the value it should be, and another value of
    /// the same type (completion offers both).
    value_use: &'a str,
    typo: &'a str,
    right: &'a str,
    sibling: &'a str,
    /// Where the value is declared (the declaration's line holds it).
    declared_in: &'a str,
    /// Something the hover of the value says.
    hover_says: &'a str,
}

fn domains() -> Vec<Domain<'static>> {
    let rover = std::fs::read_to_string(root().join("examples/rover/rover.ddl")).unwrap();
    let mut cases = vec![Domain {
        name: "rover.ddl",
        text: rover,
        value_use: "Platine.platine.PointingAt(?pan = 0",
        typo: "Platine.platine.PointngAt(?pan = 0",
        right: "PointingAt",
        sibling: "MovingTo",
        declared_in: "COMP_TYPE SingletonStateVariable PtuType",
        hover_says: "duration **[1, +INF]**",
    }];
    match std::env::var("TGAC_CORPUS") {
        Ok(dir) => {
            let path = Path::new(&dir).join("platinum/goac/dom/GOAC-Domain-PM3.ddl");
            cases.push(Domain {
                name: "GOAC-Domain-PM3.ddl",
                text: String::from_utf8_lossy(&std::fs::read(path).unwrap()).into_owned(),
                value_use: "Platine.platine.PointingAt(?pan1 = 0",
                typo: "Platine.platine.PointingAd(?pan1 = 0",
                right: "PointingAt",
                sibling: "MovingTo",
                declared_in: "PointingAt(",
                hover_says: "MEETS (transitions to): MovingTo",
            });
        }
        Err(_) => drop(support::corpus("the GOAC domain case")),
    }
    cases
}

#[test]
fn a_domain_gets_diagnostics_hover_definition_symbols_and_completion() {
    let mut c = Client::start();
    let dir = std::env::temp_dir().join("tgac-lsp-test");
    for d in domains() {
        let uri = uri_of(&dir.join(d.name));
        assert!(d.text.contains(d.value_use), "{}", d.name);
        let typo = d.text.replacen(d.value_use, d.typo, 1);
        let diags = c.open(&uri, &typo);
        let errs = errors(&diags);
        assert_eq!(errs.len(), 1, "{}: one mistake, one error: {diags:?}", d.name);
        let (line, _) = find(&typo, d.typo, 0);
        assert_eq!(errs[0]["range"]["start"]["line"], line, "{}: on the typo's line", d.name);
        let msg = errs[0]["message"].as_str().unwrap();
        assert!(msg.contains(&format!("did you mean `{}`?", d.right)), "{}: {msg}", d.name);
        assert_eq!(errs[0]["data"][0]["replacement"], d.right, "{}: the suggestion", d.name);

        // the quick fix repairs it
        let range = errs[0]["range"].clone();
        let actions = c.request(
            "textDocument/codeAction",
            json!({ "textDocument": { "uri": uri }, "range": range, "context": { "diagnostics": [] } }),
        );
        let fix = &actions.as_array().unwrap()[0];
        assert_eq!(fix["kind"], "quickfix", "{fix}");
        assert_eq!(fix["edit"]["changes"][&uri][0]["newText"], d.right);

        // the right text: no errors, and the names answer
        let change = json!({ "textDocument": { "uri": uri, "version": 2 }, "contentChanges": [{ "text": d.text }] });
        c.notify("textDocument/didChange", change);
        let at = find(&d.text, d.value_use, d.value_use.find(d.right).unwrap() + 2);
        let hover = hover_text(&c.at("textDocument/hover", &uri, at));
        assert!(hover.contains(d.hover_says), "{}: {hover}", d.name);
        assert!(errors(&c.diagnostics(&uri)).is_empty(), "{}", d.name);

        let def = c.at("textDocument/definition", &uri, at);
        let line = def[0]["range"]["start"]["line"].as_u64().unwrap() as usize;
        let decl_line = d.text.lines().nth(line).unwrap();
        assert!(
            decl_line.contains(d.declared_in) && decl_line.contains(d.right),
            "{}: {decl_line}",
            d.name
        );

        let items = c.at("textDocument/completion", &uri, at);
        let labels: Vec<&str> =
            items.as_array().unwrap().iter().map(|i| i["label"].as_str().unwrap()).collect();
        for want in [d.right, d.sibling] {
            assert!(labels.contains(&want), "{}: completion offers {want}: {labels:?}", d.name);
        }
        assert!(!labels.contains(&"DOMAIN"), "{}: values only after `Comp.timeline.`", d.name);

        let symbols =
            c.request("textDocument/documentSymbol", json!({ "textDocument": { "uri": uri } }));
        let text = symbols.to_string();
        for want in ["\"Platine\"", "\"PointingAt\"", "SYNCHRONIZE RobotBase.robot_base"] {
            assert!(text.contains(want), "{}: the outline holds {want}", d.name);
        }
    }
    c.stop();
}

#[test]
fn formatting_is_the_lossless_formatter() {
    let mut c = Client::start();
    let uri = uri_of(&std::env::temp_dir().join("tgac-lsp-test/messy.ddl"));
    let messy = "DOMAIN D {   // the domain\n TEMPORAL_MODULE tm = [0, 10], 10;\n\n\n  COMP_TYPE SingletonStateVariable T (A(), B()) {\nVALUE A() [1, 5] MEETS { B(); } /* then B */\n VALUE B() [1, +INF] MEETS { A(); }\n }\n COMPONENT C {FLEXIBLE c(functional)} : T;\n}\n";
    c.open(&uri, messy);
    let edits = c.request("textDocument/formatting", json!({ "textDocument": { "uri": uri }, "options": { "tabSize": 4, "insertSpaces": true } }));
    let new = edits[0]["newText"].as_str().unwrap();
    // `tgac fmt` reads files: the same text through one
    let file = std::env::temp_dir().join(format!("tgac-lsp-fmt-{}.ddl", std::process::id()));
    std::fs::write(&file, messy).unwrap();
    let cli = Command::new(env!("CARGO_BIN_EXE_tgac")).arg("fmt").arg(&file).output().unwrap();
    let _ = std::fs::remove_file(&file);
    assert_eq!(new, String::from_utf8(cli.stdout).unwrap(), "the same layout as `tgac fmt`");
    for comment in ["// the domain", "/* then B */"] {
        assert!(new.contains(comment), "{comment} kept");
    }
    c.stop();
}

#[test]
fn a_plan_reads_its_domain_beside_it_and_shows_tightened_bounds() {
    let mut c = Client::start();
    let path = root().join("examples/rover/rover_1p1w.plan");
    let text = std::fs::read_to_string(&path).unwrap();
    let uri = uri_of(&path);
    let diags = c.open(&uri, &text);
    assert!(errors(&diags).is_empty(), "{diags:?}");
    let hover = hover_text(&c.at("textDocument/hover", &uri, find(&text, "TOKEN go1", 7)));
    assert!(hover.contains("tightened network") && hover.contains("GoingTo(3, 5)"), "{hover}");
    // a value of the plan goes to its declaration in the domain beside it
    let def = c.at("textDocument/definition", &uri, find(&text, "GoingTo(3, 5)", 1));
    assert!(def[0]["uri"].as_str().unwrap().ends_with("rover.ddl"), "{def}");
    // the relations: definition text on hover
    let hover = hover_text(&c.at("textDocument/hover", &uri, find(&text, "go1 DURING", 5)));
    assert!(hover.contains("RELATION DURING"), "{hover}");
    // rename a token: its declaration and its uses in relations
    let edit = c.request(
        "textDocument/rename",
        json!({ "textDocument": { "uri": uri }, "position": pos(find(&text, "TOKEN go1", 7)), "newName": "traverse1" }),
    );
    let edits = edit["changes"][&uri].as_array().unwrap();
    assert_eq!(edits.len(), 1 + text.matches("go1 DURING").count(), "{edit}");
    let refs = c.request(
        "textDocument/references",
        json!({ "textDocument": { "uri": uri }, "position": pos(find(&text, "TIMELINE RobotBase", 10)), "context": { "includeDeclaration": true } }),
    );
    assert!(
        refs.as_array().unwrap().iter().any(|r| r["uri"].as_str().unwrap().ends_with("rover.ddl")),
        "{refs}"
    );
    c.stop();
}

fn pos((line, character): (usize, usize)) -> Value {
    json!({ "line": line, "character": character })
}

#[test]
fn solving_on_request_shows_natures_counter_play() {
    let mut c = Client::start();
    // (plan, counter-play shown)
    let cases = [("examples/stnu/not_dc.plan", true), ("examples/stnu/dc.plan", false)];
    for (file, lost) in cases {
        let path = root().join(file);
        let text = std::fs::read_to_string(&path).unwrap();
        let uri = uri_of(&path);
        let diags = c.open(&uri, &text);
        assert!(diags.iter().all(|d| d["source"] == "tgac"), "no solve on open: {diags:?}");
        let answer = c.request(
            "workspace/executeCommand",
            json!({ "command": "tgac.solve", "arguments": [uri] }),
        );
        let summary = answer["summary"].as_str().unwrap();
        assert_eq!(summary.starts_with("not controllable"), lost, "{file}: {summary}");
        let diags = c.diagnostics(&uri);
        let shown: Vec<&Value> = diags.iter().filter(|d| d["source"] == "tgac solve").collect();
        assert_eq!(!shown.is_empty(), lost, "{file}: {diags:?}");
        for d in shown {
            assert!(d["message"].as_str().unwrap().starts_with("counter-play"), "{d}");
        }
    }
    c.stop();
}

/// (line, UTF-16 column) of byte offset `at` of `text`, as an editor counts.
fn utf16_pos(text: &str, at: usize) -> Value {
    let line_start = text[..at].rfind('\n').map_or(0, |i| i + 1);
    let character = text[line_start..at].encode_utf16().count();
    json!({ "line": text[..at].matches('\n').count(), "character": character })
}

/// The server syncs incrementally: range edits, counted in UTF-16 columns, applied
/// in order within one `didChange`.
#[test]
fn range_edits_are_applied_with_utf16_columns() {
    let mut c = Client::start();
    let rover = std::fs::read_to_string(root().join("examples/rover/rover.ddl")).unwrap();
    let use_at = rover.find("Platine.platine.PointingAt(?pan = 0").unwrap();
    // a comment of wide characters before the use, on its line: 𝄞 is two UTF-16 units
    let text = format!("{}/* 𝄞 é */ {}", &rover[..use_at], &rover[use_at..]);
    let uri = uri_of(&std::env::temp_dir().join("tgac-lsp-test/incremental.ddl"));
    assert!(errors(&c.open(&uri, &text)).is_empty());
    // two edits in one change: `PointingAt` becomes `PointngAt` (an error), then a
    // second edit on the edited text puts the `i` back
    let value_at = text.find("/* 𝄞 é */ Platine.platine.PointingAt").unwrap()
        + "/* 𝄞 é */ Platine.platine.Point".len();
    let typo = format!("{}{}", &text[..value_at], &text[value_at + 1..]);
    let edits = json!([
        { "range": { "start": utf16_pos(&text, value_at), "end": utf16_pos(&text, value_at + 1) }, "text": "" },
    ]);
    let change = json!({ "textDocument": { "uri": uri, "version": 2 }, "contentChanges": edits });
    c.notify("textDocument/didChange", change);
    let diags = c.diagnostics(&uri);
    let errs = errors(&diags);
    assert_eq!(errs.len(), 1, "{diags:?}");
    assert!(errs[0]["message"].as_str().unwrap().contains("`PointngAt`"), "{diags:?}");
    assert_eq!(errs[0]["range"]["start"], utf16_pos(&typo, value_at - "Point".len()));
    let fix = json!([
        { "range": { "start": utf16_pos(&typo, value_at), "end": utf16_pos(&typo, value_at) }, "text": "X" },
        { "range": { "start": utf16_pos(&typo, value_at), "end": utf16_pos(&typo, value_at + 1) }, "text": "i" },
    ]);
    let change = json!({ "textDocument": { "uri": uri, "version": 3 }, "contentChanges": fix });
    c.notify("textDocument/didChange", change);
    assert!(errors(&c.diagnostics(&uri)).is_empty(), "the edits restored the text");
    // a hover after the comment's wide characters finds the value
    let hover = c.request(
        "textDocument/hover",
        json!({ "textDocument": { "uri": uri }, "position": utf16_pos(&text, value_at) }),
    );
    assert!(hover_text(&hover).contains("PtuType.PointingAt"), "{hover}");
    c.stop();
}

/// A PLATINUm plan and the domain it is read with: where to ask, what to find.
struct PlatinumCase {
    /// The domain, opened in the editor first (`None`: found beside the plan on disk).
    domain: Option<PathBuf>,
    plan: PathBuf,
    /// A token's id in its declaration (`token ID ... { VALUE`), its value, and the
    /// value's duration in the domain.
    token: &'static str,
    value: &'static str,
    duration: &'static str,
    /// A timeline of the plan and the line of the domain that declares its component.
    timeline: &'static str,
    component_line: &'static str,
}

fn platinum_cases() -> Vec<PlatinumCase> {
    let mut cases = vec![PlatinumCase {
        domain: None,
        plan: root().join("tests/lsp/mini.plan"),
        token: "token 2 uncontrollable { Going",
        value: "Going",
        duration: "[5, 20]",
        timeline: "Camera {",
        component_line: "COMPONENT Camera",
    }];
    match std::env::var("TGAC_CORPUS") {
        Ok(dir) => cases.push(PlatinumCase {
            domain: Some(
                Path::new(&dir).join("platinum/goac/dom/GOAC-Domain-PM3-controll1_10flex.ddl"),
            ),
            plan: Path::new(&dir).join("platinum/plans/grid/goac_1p_1w_10f.plan"),
            token: "token 300  { TakingPicture",
            value: "TakingPicture",
            duration: "[10, 20]",
            timeline: "Platine {",
            component_line: "COMPONENT Platine",
        }),
        Err(_) => drop(support::corpus("the corpus PLATINUm plan case")),
    }
    cases
}

/// PLATINUm plan text: read with its domain; hover on a token (bounds as written,
/// tightened, and its value's duration in the domain) and on its value; definition
/// of a value and of a timeline in the domain; references of a token; the outline;
/// formatting as `tgac fmt` formats it.
#[test]
fn a_platinum_plan_reads_its_domain_and_answers() {
    for case in platinum_cases() {
        let mut c = Client::start();
        if let Some(d) = &case.domain {
            let text = String::from_utf8_lossy(&std::fs::read(d).unwrap()).into_owned();
            assert!(errors(&c.open(&uri_of(d), &text)).is_empty());
        }
        let text = std::fs::read_to_string(&case.plan).unwrap();
        let uri = uri_of(&case.plan);
        let name = case.plan.display().to_string();
        let diags = c.open(&uri, &text);
        assert!(errors(&diags).is_empty(), "{name}: {diags:?}");

        let id_at = find(&text, case.token, "token ".len());
        let hover = hover_text(&c.at("textDocument/hover", &uri, id_at));
        assert!(hover.contains("as written: end"), "{name}: {hover}");
        assert!(hover.contains("tightened network: start **"), "{name}: {hover}");
        let in_domain = format!("value `{}`", case.value);
        assert!(hover.contains(&in_domain) && hover.contains(case.duration), "{name}: {hover}");

        let value_at = find(&text, case.token, case.token.len() - 1);
        let hover = hover_text(&c.at("textDocument/hover", &uri, value_at));
        assert!(hover.contains(&format!("duration **{}**", case.duration)), "{name}: {hover}");
        let domain_text = |def: &Value| {
            let path = def[0]["uri"].as_str().unwrap().strip_prefix("file://").unwrap().to_string();
            let line = def[0]["range"]["start"]["line"].as_u64().unwrap() as usize;
            let bytes = std::fs::read(&path).unwrap();
            String::from_utf8_lossy(&bytes).lines().nth(line).unwrap().to_string()
        };
        let def = c.at("textDocument/definition", &uri, value_at);
        let line = domain_text(&def);
        assert!(line.contains(case.value) && !line.contains("token"), "{name}: {line}");
        let def = c.at("textDocument/definition", &uri, find(&text, case.timeline, 1));
        assert!(domain_text(&def).contains(case.component_line), "{name}: {def}");

        // the token's references: its declaration and the relations that name it
        let refs = c.request(
            "textDocument/references",
            json!({ "textDocument": { "uri": uri }, "position": pos(id_at), "context": { "includeDeclaration": true } }),
        );
        let refs = refs.as_array().unwrap();
        assert!(refs.len() >= 2, "{name}: {refs:?}");
        assert_eq!(refs[0]["range"]["start"]["line"], id_at.0, "{name}: the declaration first");

        let symbols =
            c.request("textDocument/documentSymbol", json!({ "textDocument": { "uri": uri } }));
        let outline = symbols.to_string();
        let timeline = case.timeline.trim_end_matches(" {");
        for want in [format!("\"{timeline}\""), "\"TIMELINE\"".into(), "\"token ".into()] {
            assert!(outline.contains(&want), "{name}: the outline holds {want}: {outline}");
        }

        // formatting: the text `tgac fmt` prints
        let edits = c.request("textDocument/formatting", json!({ "textDocument": { "uri": uri }, "options": { "tabSize": 4, "insertSpaces": true } }));
        let cli =
            Command::new(env!("CARGO_BIN_EXE_tgac")).arg("fmt").arg(&case.plan).output().unwrap();
        let by_cli = String::from_utf8(cli.stdout).unwrap();
        let by_server = edits[0]["newText"].as_str().map_or(text.clone(), str::to_string);
        assert_eq!(by_server, by_cli, "{name}: the same layout as `tgac fmt`");
        c.stop();
    }
}
