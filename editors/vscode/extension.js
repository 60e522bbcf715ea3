// The VS Code side of tgac: starts `tgac lsp` (the language server, over stdio) for
// .ddl, .pdl and .plan files, and restarts it when its settings change.
'use strict';

const path = require('path');
const vscode = require('vscode');
const { LanguageClient, TransportKind } = require('vscode-languageclient/node');

/** The language ids of package.json's contributes.languages. */
const LANGUAGES = ['ddl', 'pdl', 'tgac-plan'];

/** The settings that change how the server is started. */
const SERVER_SETTINGS = ['tgac.path', 'tgac.server.extraArgs'];

let client;

/**
 * The `tgac` executable: `tgac.path`, a bare name looked up on PATH, a relative path
 * taken from the first workspace folder, `~/` from the home directory.
 */
function serverCommand(configured, workspaceRoot, home) {
  const command = (configured || '').trim() || 'tgac';
  if (command.startsWith('~/') && home) {
    return path.join(home, command.slice(2));
  }
  if (!path.isAbsolute(command) && command.includes('/') && workspaceRoot) {
    return path.join(workspaceRoot, command);
  }
  return command;
}

/** How the client starts the server: `tgac lsp [extraArgs...]` over stdio. */
function serverOptions(config, workspaceRoot, home) {
  const extra = config.get('server.extraArgs', []);
  const run = {
    command: serverCommand(config.get('path', 'tgac'), workspaceRoot, home),
    args: ['lsp', ...(Array.isArray(extra) ? extra.map(String) : [])],
    transport: TransportKind.stdio,
  };
  return { run, debug: run };
}

/** The documents the server is told about: the three languages, saved or not. */
function clientOptions() {
  return {
    documentSelector: LANGUAGES.flatMap((language) => [
      { scheme: 'file', language },
      { scheme: 'untitled', language },
    ]),
    outputChannelName: 'tgac',
  };
}

function workspaceRoot() {
  const folders = vscode.workspace.workspaceFolders;
  return folders && folders.length > 0 ? folders[0].uri.fsPath : undefined;
}

async function start() {
  const config = vscode.workspace.getConfiguration('tgac');
  const options = serverOptions(config, workspaceRoot(), process.env.HOME);
  client = new LanguageClient('tgac', 'tgac language server', options, clientOptions());
  try {
    await client.start();
  } catch (err) {
    const command = options.run.command;
    vscode.window.showErrorMessage(
      `tgac: could not start \`${command} lsp\` (${err && err.message ? err.message : err}). ` +
        'Install tgac or set `tgac.path`.'
    );
  }
}

async function stop() {
  if (client) {
    const running = client;
    client = undefined;
    await running.stop();
  }
}

async function restart() {
  await stop();
  await start();
}

async function activate(context) {
  context.subscriptions.push(
    vscode.commands.registerCommand('tgac.restartServer', restart),
    vscode.workspace.onDidChangeConfiguration((event) => {
      if (SERVER_SETTINGS.some((s) => event.affectsConfiguration(s))) {
        return restart();
      }
      return undefined;
    })
  );
  await start();
}

function deactivate() {
  return stop();
}

module.exports = { activate, deactivate, serverCommand, serverOptions, clientOptions, LANGUAGES };
