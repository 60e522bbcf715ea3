#!/usr/bin/env bash
# The pictures of docs/editors.md: Neovim (with editors/nvim/tgac.lua) in tmux on a
# copy of the rover domain with a misspelled value; the diagnostic's float, then
# the hover of a value, captured with `tmux capture-pane -e` and drawn as PNG by
# ansilove (Debian: apt-get install tmux neovim ansilove).
# usage: editors/nvim/screenshot.sh TGAC_BINARY OUT_DIR
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
tgac="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
out="$2"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"; tmux kill-session -t tgac-shot 2>/dev/null || true' EXIT
sed 's/Platine\.platine\.PointingAt(?pan = 0/Platine.platine.PointngAt(?pan = 0/' "$here/../../examples/rover/rover.ddl" > "$dir/rover.ddl"
cat > "$dir/init.lua" <<LUA
package.path = '$here/?.lua;' .. package.path
require('tgac').setup({ cmd = { '$tgac', 'lsp' } })
local ascii = { '+', '-', '+', '|', '+', '-', '+', '|' }
vim.diagnostic.config({ virtual_text = { prefix = '>' }, float = { border = ascii } })
vim.lsp.handlers['textDocument/hover'] = vim.lsp.with(vim.lsp.handlers.hover, { border = ascii })
vim.opt.number = true
vim.cmd('highlight NormalFloat ctermbg=black ctermfg=white')
vim.cmd('highlight FloatBorder ctermfg=yellow')
LUA
# shot NAME KEYS...: a fresh Neovim, the keys typed, the screen captured
shot() {
    local name="$1"; shift
    tmux new-session -d -s tgac-shot -x 110 -y 30 "cd $dir && TERM=xterm nvim -u init.lua -i NONE -n rover.ddl"
    sleep 3
    for k in "$@"; do tmux send-keys -t tgac-shot "$k"; sleep 0.5; done
    sleep 1
    tmux capture-pane -e -p -t tgac-shot | python3 "$here/ansi_basic.py" > "$dir/$name.ans"
    tmux kill-session -t tgac-shot
    ansilove -q -c 112 -o "$out/$name.png" "$dir/$name.ans"
}
shot editors-nvim-diagnostic ':72' Enter 'zz' ':lua vim.diagnostic.open_float()' Enter
shot editors-nvim-hover ':71' Enter 'z' Enter '0fGl' ':lua vim.lsp.buf.hover()' Enter
echo "wrote $out/editors-nvim-diagnostic.png $out/editors-nvim-hover.png"
