#!/usr/bin/env bash
# Neovim's built-in LSP client against `tgac lsp`, headless: a copy of the rover
# domain with a misspelled value is opened; the check waits for the diagnostic on
# the typo's line with its suggestion, then asks for a hover on a value's use.
# usage: .ci/nvim-lsp.sh [TGAC_BINARY]   (default: target/release/tgac, else target/debug/tgac)
set -euo pipefail
cd "$(dirname "$0")/.."
tgac="${1:-}"
if [ -z "$tgac" ]; then
    for t in "${CARGO_TARGET_DIR:-target}/release/tgac" "${CARGO_TARGET_DIR:-target}/debug/tgac"; do
        if [ -x "$t" ]; then tgac="$t"; break; fi
    done
fi
[ -x "$tgac" ] || { echo "nvim-lsp: no tgac binary (build it first)" >&2; exit 2; }
tgac="$(cd "$(dirname "$tgac")" && pwd)/$(basename "$tgac")"
command -v nvim >/dev/null || { echo "nvim-lsp: nvim is not installed" >&2; exit 2; }

dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
file="$dir/rover.ddl"
sed 's/Platine\.platine\.PointingAt(?pan = 0/Platine.platine.PointngAt(?pan = 0/' examples/rover/rover.ddl > "$file"
typo_line=$(( $(grep -n 'PointngAt' "$file" | head -1 | cut -d: -f1) - 1 ))
hover_line=$(( $(grep -n 'VALUE GoingTo(?x, ?y) {' "$file" | head -1 | cut -d: -f1) - 1 ))
hover_col=$(( $(sed -n "$((hover_line + 1))p" "$file" | grep -b -o 'GoingTo' | head -1 | cut -d: -f1) + 2 ))

TGAC="$tgac" FILE="$file" TYPO_LINE="$typo_line" WANT='did you mean `PointingAt`?' \
HOVER_LINE="$hover_line" HOVER_COL="$hover_col" HOVER_WANT='duration **[10, 30]**' \
    timeout 120 nvim --headless -u NONE -i NONE -n -c 'luafile editors/nvim/check.lua' </dev/null
