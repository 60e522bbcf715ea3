#!/usr/bin/env bash
# The tree-sitter package in a real editor: builds the parser for ABI 14 (what Neovim 0.7
# to 0.10 load; Debian 12 ships 0.7.2) into a throwaway runtime directory with
# queries/highlights.scm, then opens every .ddl/.pdl/.plan/.tplan file under the given
# directories in headless Neovim (script/nvim-check.lua): each must parse without errors,
# and the highlights query must load and capture. Files that are not UTF-8 are read as
# Mac Roman (fileencodings=ucs-bom,utf-8,macintosh: glibc iconv names it so), as a user
# of those files would set.
set -euo pipefail
TS="${TREE_SITTER:-tree-sitter}"
NVIM="${NVIM:-nvim}"
here="$(cd "$(dirname "$0")/.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

for dir in "$@"; do
  find "$(cd "$dir" && pwd)" -type f \( -name '*.ddl' -o -name '*.pdl' -o -name '*.plan' -o -name '*.tplan' \)
done | sort >"$tmp/files"

mkdir -p "$tmp/grammar" "$tmp/rt/parser" "$tmp/rt/queries/ddl"
cp "$here/grammar.js" "$here/tree-sitter.json" "$tmp/grammar/"
cp "$here/queries/highlights.scm" "$tmp/rt/queries/ddl/"
(cd "$tmp/grammar" && "$TS" generate --abi 14 && "$TS" build -o "$tmp/rt/parser/ddl.so")

NVIM_CHECK_FILES="$tmp/files" "$NVIM" --headless -u NONE -i NONE \
  --cmd "set runtimepath^=$tmp/rt fileencodings=ucs-bom,utf-8,macintosh" \
  -c "luafile $here/script/nvim-check.lua" 2>&1 | tr '\r' '\n' | grep -v '^$'
exit "${PIPESTATUS[0]}"
