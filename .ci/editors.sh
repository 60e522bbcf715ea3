#!/usr/bin/env bash
# CI for the editor packages (docs/editors.md, "Packages"):
#   editors/vscode           npm ci, then the TextMate grammar tests (vscode-tmgrammar-test)
#                            and the client configuration test (node --test)
#   editors/tree-sitter-ddl  tree-sitter generate, tree-sitter test (corpus tests), and every
#                            .ddl/.pdl/.plan/.tplan file of examples/ and $TGAC_CORPUS parsed
#                            without ERROR nodes
# Tools it lacks it installs: npm packages from the committed package-lock.json, and
# tree-sitter-cli from crates.io (cargo install, nice'd) into $TGAC_TOOLS (default
# ~/.cache/tgac-tools). A part is skipped, saying so, only when its tool cannot be had.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$(pwd)"
export TGAC_CORPUS="${TGAC_CORPUS:-$(cd .. && pwd)/shared/corpus}"
tools="${TGAC_TOOLS:-${HOME:-/tmp}/.cache/tgac-tools}"
ts_version="0.27.1"
start=$SECONDS

have() { command -v "$1" >/dev/null 2>&1; }

# ------------------------------------------------------------ VS Code extension
vscode() {
  if ! have npm || ! have node; then
    if [ "$(id -u)" = 0 ] && have apt-get; then
      echo "-- installing node and npm (apt-get)"
      apt-get install -y -q nodejs npm >/dev/null 2>&1 || true
    fi
  fi
  if ! have npm || ! have node; then
    echo "-- editors/vscode: skipped (node and npm are not installed and cannot be)"
    return 0
  fi
  cd "$root/editors/vscode"
  if ! npm ci --prefer-offline --no-audit --no-fund --loglevel=error >/dev/null; then
    if ! npm ping >/dev/null 2>&1; then
      echo "-- editors/vscode: skipped (npm ci failed and the npm registry cannot be reached)"
      cd "$root"
      return 0
    fi
    echo "-- editors/vscode: npm ci failed (is package-lock.json in step with package.json?)"
    return 1
  fi
  echo "-- editors/vscode: grammar tests"
  npx --no-install vscode-tmgrammar-test -c 'test/grammar/*.test.*'
  echo "-- editors/vscode: client configuration test"
  local bin="$root/target/release/tgac"
  if [ -z "${TGAC_BIN:-}" ] && [ -x "$bin" ] && "$bin" lsp --help >/dev/null 2>&1; then
    export TGAC_BIN="$bin"
  fi
  node --test test/
  cd "$root"
}

# ------------------------------------------------------------ tree-sitter grammar
tree_sitter_cli() {
  local ts="$tools/bin/tree-sitter"
  if [ -x "$ts" ] && "$ts" --version 2>/dev/null | grep -q "$ts_version"; then
    echo "$ts"
    return 0
  fi
  if have cargo; then
    echo "-- installing tree-sitter-cli $ts_version into $tools (cargo install, nice'd)" >&2
    if nice -n 10 cargo install tree-sitter-cli --version "$ts_version" --locked --root "$tools" >&2; then
      echo "$ts"
      return 0
    fi
  fi
  if have tree-sitter; then
    command -v tree-sitter
    return 0
  fi
  return 1
}

tree_sitter() {
  local ts
  if ! ts="$(tree_sitter_cli)"; then
    echo "-- editors/tree-sitter-ddl: skipped (tree-sitter-cli is not installed and cannot be)"
    return 0
  fi
  if ! have cc; then
    echo "-- editors/tree-sitter-ddl: skipped (no C compiler to build the parser)"
    return 0
  fi
  cd "$root/editors/tree-sitter-ddl"
  echo "-- editors/tree-sitter-ddl: generate ($("$ts" --version))"
  "$ts" generate
  echo "-- editors/tree-sitter-ddl: corpus tests"
  "$ts" test
  echo "-- editors/tree-sitter-ddl: every file of examples/ and the corpus"
  local dirs=("$root/examples")
  if [ -d "$TGAC_CORPUS" ]; then
    dirs+=("$TGAC_CORPUS")
  else
    echo "   (TGAC_CORPUS=$TGAC_CORPUS is not a directory: the corpus is skipped)"
  fi
  TREE_SITTER="$ts" script/parse-all.sh "${dirs[@]}"
  if ! have nvim && [ "$(id -u)" = 0 ] && have apt-get; then
    echo "-- installing neovim (apt-get)"
    apt-get install -y -q neovim >/dev/null 2>&1 || true
  fi
  if have nvim; then
    echo "-- editors/tree-sitter-ddl: the same files in headless Neovim"
    TREE_SITTER="$ts" script/nvim-check.sh "${dirs[@]}"
  else
    echo "-- editors/tree-sitter-ddl: Neovim check skipped (nvim is not installed and cannot be)"
  fi
  cd "$root"
}

vscode
tree_sitter
echo "-- editors: $((SECONDS - start)) s"
