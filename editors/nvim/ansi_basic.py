"""Reduce a `tmux capture-pane -e` capture to what ansilove draws: the 16 basic
colours (bright ones as bold), `-` for the box-drawing line, CR LF line ends.
Used by screenshot.sh for the pictures of docs/editors.md."""
import re, sys
def conv(m):
    parts = m.group(1).split(';') if m.group(1) else ['0']
    out = []; i = 0
    while i < len(parts):
        p = parts[i]
        n = int(p) if p else 0
        if n in (38, 48) and i + 2 < len(parts) and parts[i+1] == '5':
            c = int(parts[i+2]); base = 30 if n == 38 else 40
            if c < 8: out.append(str(base + c))
            elif c < 16: out += (['1'] if n == 38 else []) + [str(base + c - 8)]
            elif c >= 232: out.append(str(base + (7 if c > 243 else 0)))
            else:
                c -= 16; r, g, b = c // 36, (c // 6) % 6, c % 6
                out.append(str(base + ((r > 2) | ((g > 2) << 1) | ((b > 2) << 2))))
            i += 3; continue
        if 90 <= n <= 97: out += ['1', str(n - 60)]
        elif 100 <= n <= 107: out.append(str(n - 60))
        elif n in (39, 49, 0, 1, 7) or 30 <= n <= 37 or 40 <= n <= 47: out.append(str(n))
        i += 1
    return '\x1b[' + ';'.join(out) + 'm' if out else ''
text = sys.stdin.read().replace('─', '-')
text = re.sub(r'\x1b\[([0-9;]*)m', conv, text)
sys.stdout.write('\x1b[0m' + text.replace('\n', '\x1b[0m\r\n'))
