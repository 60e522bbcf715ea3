// Reads the extension's client configuration back: package.json's contributes and
// activation events, and the server command and arguments that extension.js gives the
// language client, with `vscode` and the client class replaced by recorders (VS Code
// itself does not run here). With TGAC_BIN set, also starts that command as the client
// would and talks JSON-RPC to it over stdio: it must answer `initialize`, and publish
// diagnostics for a broken document of each language opened with the client's ids.
'use strict';

const test = require('node:test');
const assert = require('node:assert/strict');
const fs = require('fs');
const path = require('path');
const Module = require('module');
const { spawn } = require('child_process');

const root = path.join(__dirname, '..');
const manifest = JSON.parse(fs.readFileSync(path.join(root, 'package.json'), 'utf8'));

// ---------------------------------------------------------------- recorders

const recorded = { clients: [], commands: {}, configListeners: [], errors: [] };
let settings = {};

function makeVscode() {
  return {
    workspace: {
      workspaceFolders: [{ uri: { fsPath: '/work/project' } }],
      getConfiguration(section) {
        assert.equal(section, 'tgac');
        return { get: (key, dflt) => (key in settings ? settings[key] : dflt) };
      },
      onDidChangeConfiguration(listener) {
        recorded.configListeners.push(listener);
        return { dispose() {} };
      },
    },
    commands: {
      registerCommand(name, fn) {
        recorded.commands[name] = fn;
        return { dispose() {} };
      },
    },
    window: {
      showErrorMessage(message) {
        recorded.errors.push(message);
      },
    },
  };
}

let failStart = false;
class RecordingClient {
  constructor(id, name, serverOptions, clientOptions) {
    Object.assign(this, { id, name, serverOptions, clientOptions, started: 0, stopped: 0 });
    recorded.clients.push(this);
  }
  async start() {
    this.started += 1;
    if (failStart) throw new Error('spawn tgac ENOENT');
  }
  async stop() {
    this.stopped += 1;
  }
}

// The real vscode-languageclient module loads against a stub `vscode`; its TransportKind
// is the one the extension must use.
const stubVscode = new Proxy(function () {}, {
  get: (_t, key) => (key === '__esModule' ? false : stubVscode),
  apply: () => stubVscode,
  construct: () => stubVscode,
});
const realLoad = Module._load;
let vscodeFake = stubVscode;
Module._load = function (request, ...rest) {
  if (request === 'vscode') return vscodeFake;
  return realLoad.call(this, request, ...rest);
};
const realClientModule = require('vscode-languageclient/node');
const { TransportKind } = realClientModule;
vscodeFake = makeVscode();
Module._load = function (request, ...rest) {
  if (request === 'vscode') return vscodeFake;
  if (request === 'vscode-languageclient/node') {
    return { TransportKind, LanguageClient: RecordingClient };
  }
  return realLoad.call(this, request, ...rest);
};
const extension = require(path.join(root, manifest.main));

function fakeContext() {
  return { subscriptions: [] };
}

function reset(newSettings) {
  settings = newSettings;
  recorded.clients = [];
  recorded.commands = {};
  recorded.configListeners = [];
  recorded.errors = [];
  failStart = false;
}

// ---------------------------------------------------------------- package.json

test('every language has extensions, a language configuration and a grammar', () => {
  const expected = { ddl: ['.ddl'], pdl: ['.pdl'], 'tgac-plan': ['.plan', '.tplan'] };
  const languages = manifest.contributes.languages;
  assert.deepEqual(languages.map((l) => l.id).sort(), Object.keys(expected).sort());
  for (const lang of languages) {
    assert.deepEqual(lang.extensions, expected[lang.id], lang.id);
    const conf = JSON.parse(fs.readFileSync(path.join(root, lang.configuration), 'utf8'));
    assert.equal(conf.comments.lineComment, '//', lang.id);
    assert.deepEqual(conf.comments.blockComment, ['/*', '*/'], lang.id);
    for (const pair of [['{', '}'], ['[', ']'], ['(', ')']]) {
      assert.ok(conf.brackets.some((b) => b[0] === pair[0] && b[1] === pair[1]), `${lang.id} ${pair}`);
      assert.ok(conf.autoClosingPairs.some((p) => p.open === pair[0] && p.close === pair[1]), `${lang.id} ${pair}`);
    }
    new RegExp(conf.wordPattern);
    const grammars = manifest.contributes.grammars.filter((g) => g.language === lang.id);
    assert.equal(grammars.length, 1, lang.id);
    const grammar = JSON.parse(fs.readFileSync(path.join(root, grammars[0].path), 'utf8'));
    assert.equal(grammar.scopeName, grammars[0].scopeName, lang.id);
  }
});

test('the word pattern takes whole names, variables and signed numbers', () => {
  const conf = JSON.parse(fs.readFileSync(path.join(root, 'language-configuration.json'), 'utf8'));
  const words = (text) => text.match(new RegExp(conf.wordPattern, 'g'));
  const cases = [
    ['VALUE <u> GoingTo(?x2, ?y)', ['VALUE', 'u', 'GoingTo', '?x2', '?y']],
    ['cd1 MET-BY cd2;', ['cd1', 'MET-BY', 'cd2']],
    ['a->b [-5, +INF]', ['a', 'b', '-5', 'INF']],
  ];
  for (const [text, expected] of cases) assert.deepEqual(words(text), expected, text);
});

test('the extension activates on each of its languages and runs extension.js', () => {
  const ids = manifest.contributes.languages.map((l) => l.id);
  assert.deepEqual([...manifest.activationEvents].sort(), ids.map((id) => `onLanguage:${id}`).sort());
  assert.ok(fs.existsSync(path.join(root, manifest.main)));
  assert.deepEqual(extension.LANGUAGES, ids);
  assert.ok(manifest.dependencies['vscode-languageclient']);
});

test('tgac.path is a string setting that defaults to tgac on PATH', () => {
  const props = manifest.contributes.configuration.properties;
  assert.equal(props['tgac.path'].type, 'string');
  assert.equal(props['tgac.path'].default, 'tgac');
  assert.equal(props['tgac.server.extraArgs'].type, 'array');
  assert.deepEqual(props['tgac.trace.server'].enum, ['off', 'messages', 'verbose']);
});

// ---------------------------------------------------------------- extension.js

test('the server command comes from tgac.path', () => {
  const cases = [
    ['', 'tgac'],
    ['  ', 'tgac'],
    [undefined, 'tgac'],
    ['tgac', 'tgac'],
    ['/opt/tgac/bin/tgac', '/opt/tgac/bin/tgac'],
    ['~/bin/tgac', '/home/u/bin/tgac'],
    ['target/release/tgac', '/work/project/target/release/tgac'],
  ];
  for (const [configured, expected] of cases) {
    assert.equal(extension.serverCommand(configured, '/work/project', '/home/u'), expected, String(configured));
  }
});

test('activate starts `tgac lsp` over stdio for the three languages', async () => {
  reset({ path: '/opt/tgac/bin/tgac', 'server.extraArgs': ['--verbose'] });
  const context = fakeContext();
  await extension.activate(context);
  assert.equal(recorded.clients.length, 1);
  const client = recorded.clients[0];
  assert.equal(client.id, 'tgac');
  assert.equal(client.started, 1);
  const run = client.serverOptions.run;
  assert.deepEqual(run, { command: '/opt/tgac/bin/tgac', args: ['lsp', '--verbose'], transport: TransportKind.stdio });
  assert.deepEqual(client.serverOptions.debug, run);
  const selected = client.clientOptions.documentSelector.map((s) => `${s.scheme}:${s.language}`).sort();
  assert.deepEqual(selected, [
    'file:ddl', 'file:pdl', 'file:tgac-plan', 'untitled:ddl', 'untitled:pdl', 'untitled:tgac-plan',
  ]);
  assert.equal(context.subscriptions.length, 2);
  await extension.deactivate();
  assert.equal(client.stopped, 1);
});

test('the restart command is contributed and restarts the server', async () => {
  reset({});
  await extension.activate(fakeContext());
  const declared = manifest.contributes.commands.map((c) => c.command);
  assert.deepEqual(Object.keys(recorded.commands), declared);
  await recorded.commands['tgac.restartServer']();
  assert.equal(recorded.clients.length, 2);
  assert.equal(recorded.clients[0].stopped, 1);
  assert.deepEqual(recorded.clients[1].serverOptions.run.args, ['lsp']);
  assert.equal(recorded.clients[1].serverOptions.run.command, 'tgac');
  await extension.deactivate();
});

test('changing tgac.path restarts the server with the new command; other settings do not', async () => {
  reset({ path: 'tgac' });
  await extension.activate(fakeContext());
  const change = (key) => recorded.configListeners[0]({ affectsConfiguration: (s) => s === key });
  await change('editor.fontSize');
  assert.equal(recorded.clients.length, 1);
  settings = { path: '/usr/local/bin/tgac' };
  await change('tgac.path');
  assert.equal(recorded.clients.length, 2);
  assert.equal(recorded.clients[0].stopped, 1);
  assert.equal(recorded.clients[1].serverOptions.run.command, '/usr/local/bin/tgac');
  await extension.deactivate();
});

test('a server that cannot start is reported with the setting to fix', async () => {
  reset({ path: '/nowhere/tgac' });
  failStart = true;
  await extension.activate(fakeContext());
  assert.equal(recorded.errors.length, 1);
  assert.match(recorded.errors[0], /\/nowhere\/tgac lsp/);
  assert.match(recorded.errors[0], /tgac\.path/);
  await extension.deactivate();
});

// ---------------------------------------------------------------- the real server

/** A JSON-RPC session over a child's stdio: send(), request() and notifications(method). */
function session(command, args) {
  const child = spawn(command, args, { stdio: ['pipe', 'pipe', 'pipe'] });
  let buffer = Buffer.alloc(0);
  const pending = new Map();
  const notes = [];
  let waiters = [];
  let exited = null;
  const fail = (err) => {
    for (const { reject } of pending.values()) reject(err);
    pending.clear();
    waiters.forEach((w) => w.reject(err));
    waiters = [];
  };
  child.on('error', fail);
  child.on('exit', (code) => {
    exited = code;
    fail(new Error(`the server exited (${code})`));
  });
  child.stdout.on('data', (chunk) => {
    buffer = Buffer.concat([buffer, chunk]);
    for (;;) {
      const headerEnd = buffer.indexOf('\r\n\r\n');
      if (headerEnd < 0) return;
      const length = Number(/Content-Length: (\d+)/i.exec(buffer.subarray(0, headerEnd).toString('ascii'))[1]);
      if (buffer.length < headerEnd + 4 + length) return;
      const msg = JSON.parse(buffer.subarray(headerEnd + 4, headerEnd + 4 + length).toString('utf8'));
      buffer = buffer.subarray(headerEnd + 4 + length);
      if (msg.id !== undefined && pending.has(msg.id)) {
        pending.get(msg.id).resolve(msg);
        pending.delete(msg.id);
      } else if (msg.method) {
        notes.push(msg);
        waiters = waiters.filter((w) => !w.check());
      }
    }
  });
  const send = (msg) => {
    const json = JSON.stringify({ jsonrpc: '2.0', ...msg });
    child.stdin.write(`Content-Length: ${Buffer.byteLength(json)}\r\n\r\n${json}`);
  };
  let nextId = 1;
  const request = (method, params) =>
    new Promise((resolve, reject) => {
      const id = nextId++;
      pending.set(id, { resolve, reject });
      send({ id, method, params });
    });
  /** The first notification that satisfies `pred`, waiting for it. */
  const notification = (pred) =>
    new Promise((resolve, reject) => {
      const check = () => {
        const found = notes.find(pred);
        if (found) resolve(found);
        return Boolean(found);
      };
      if (!check()) waiters.push({ check, reject });
    });
  const close = async () => {
    if (exited === null) {
      await request('shutdown', null).catch(() => {});
      send({ method: 'exit' });
      child.stdin.end();
    }
  };
  return { send, request, notification, close, child };
}

function withTimeout(promise, ms, what) {
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new Error(`${what}: nothing within ${ms / 1000} s`)), ms);
  });
  return Promise.race([promise, timeout]).finally(() => clearTimeout(timer));
}

const serverSkip = !process.env.TGAC_BIN && 'TGAC_BIN is not set';

test('the command the client runs answers initialize and checks each language (TGAC_BIN)', { skip: serverSkip }, async () => {
  const options = extension.serverOptions({ get: (key, dflt) => (key === 'path' ? process.env.TGAC_BIN : dflt) });
  const lsp = session(options.run.command, options.run.args);
  try {
    const reply = await withTimeout(
      lsp.request('initialize', { processId: process.pid, rootUri: null, capabilities: {} }),
      20000,
      'initialize'
    );
    assert.ok(reply.result && reply.result.capabilities, JSON.stringify(reply));
    lsp.send({ method: 'initialized', params: {} });
    // One broken document of each language, opened with the language id the client sends.
    const documents = [
      ['ddl', 'file:///tmp/tgac-client-test/broken.ddl', 'DOMAIN d {\n    VALUE\n}\n'],
      ['pdl', 'file:///tmp/tgac-client-test/broken.pdl', 'PROBLEM p (DOMAIN d) {\n    ?x = ;\n}\n'],
      ['tgac-plan', 'file:///tmp/tgac-client-test/broken.plan', 'horizon = never\n'],
    ];
    for (const [languageId, uri, text] of documents) {
      lsp.send({ method: 'textDocument/didOpen', params: { textDocument: { uri, languageId, version: 1, text } } });
    }
    for (const [languageId, uri] of documents) {
      const note = await withTimeout(
        lsp.notification((n) => n.method === 'textDocument/publishDiagnostics' && n.params.uri === uri && n.params.diagnostics.length > 0),
        20000,
        `diagnostics of the ${languageId} document`
      );
      assert.ok(note.params.diagnostics.every((d) => d.range && d.message), languageId);
    }
  } finally {
    await lsp.close();
  }
});
