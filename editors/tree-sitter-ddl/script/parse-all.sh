#!/usr/bin/env bash
# Parses every .ddl, .pdl, .plan and .tplan file under the given directories with the
# tree-sitter grammar (after `tree-sitter generate`) and names each file whose tree has
# an ERROR or MISSING node; exits 1 if there is one (or if there is no file at all).
#
# tree-sitter reads UTF-8 only. A file that is not UTF-8 is decoded from Mac Roman to
# UTF-8 first, as tgac reads it (W0001) and as an editor shows it, and the decoded text
# must parse; how its raw bytes parse is reported, not failed on.
set -euo pipefail
TS="${TREE_SITTER:-tree-sitter}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

for dir in "$@"; do
  find "$(cd "$dir" && pwd)" -type f \( -name '*.ddl' -o -name '*.pdl' -o -name '*.plan' -o -name '*.tplan' \)
done | sort >"$tmp/all"
cd "$(dirname "$0")/.."

: >"$tmp/utf8"
: >"$tmp/raw"
: >"$tmp/decoded"
n=0
while IFS= read -r f; do
  if iconv -f UTF-8 -t UTF-8 "$f" >/dev/null 2>&1; then
    echo "$f" >>"$tmp/utf8"
  else
    n=$((n + 1))
    copy="$tmp/macroman-$n-$(basename "$f")"
    iconv -f MACINTOSH -t UTF-8 "$f" >"$copy"
    echo "$f" >>"$tmp/raw"
    echo "$copy" >>"$tmp/decoded"
  fi
done <"$tmp/all"

# Prints the files of list $1 that have errors (tree-sitter parse --quiet prints only
# those, on stdout, and exits 1); a failure that names no file stops the script.
errors() {
  [ -s "$1" ] || return 0
  local rc=0
  "$TS" parse --quiet --paths "$1" >"$1.out" 2>"$1.stderr" || rc=$?
  if [ "$rc" -ne 0 ] && ! grep -q . "$1.out"; then
    echo "tree-sitter parse failed (exit $rc) without naming a file:" >&2
    cat "$1.stderr" >&2
    exit 2
  fi
  cat "$1.out"
}

errors "$tmp/utf8" >"$tmp/utf8.err"
errors "$tmp/decoded" >"$tmp/decoded.err"
errors "$tmp/raw" >"$tmp/raw.err"

total=$(wc -l <"$tmp/all")
bad=$(($(grep -c . "$tmp/utf8.err" || true) + $(grep -c . "$tmp/decoded.err" || true)))
raw_bad=$(grep -c . "$tmp/raw.err" || true)
if [ -s "$tmp/raw" ]; then
  echo "not UTF-8 (parsed decoded from Mac Roman):"
  sed 's/^/    /' "$tmp/raw"
  echo "  as raw bytes, $raw_bad of them have errors (invalid UTF-8 is no character of the grammar):"
  sed 's/^/    /' "$tmp/raw.err"
fi
if [ "$bad" -gt 0 ]; then
  echo "files with errors:"
  cat "$tmp/utf8.err"
  # name the original file for each decoded copy
  while IFS= read -r line; do
    copy="${line%%[[:space:]]*}"
    orig=$(paste "$tmp/decoded" "$tmp/raw" | awk -v c="$copy" '$1 == c { print $2 }')
    echo "$orig (decoded from Mac Roman): ${line#"$copy"}"
  done <"$tmp/decoded.err"
fi
echo "tree-sitter parse: $total files, $bad with errors ($n not UTF-8, parsed decoded from Mac Roman)"
[ "$total" -gt 0 ] && [ "$bad" -eq 0 ]
