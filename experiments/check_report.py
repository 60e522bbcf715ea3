#! /usr/bin/env python3
"""Checks a finished tgac experiment: its reports exist, every run of each problem
has the expected verdict, and stnu and zones agree wherever both decide.

    check_report.py EXP_DIR PROBLEM=VERDICT ...     (1p1w10f=controllable "1p4w20f=no plan")
"""

import json
import sys
from pathlib import Path


def main(exp_dir, expectations):
    eval_dir = Path(exp_dir + "-eval")
    runs = json.loads((eval_dir / "properties").read_text())
    html = (eval_dir / "tgac.html").read_text()
    problems = {}
    failures = []
    checks = 0
    for run in runs.values():
        problems.setdefault(run["problem"], {})[run["algorithm"]] = run.get("verdict")
    for item in expectations:
        problem, want = item.split("=", 1)
        got = problems.get(problem)
        if not got:
            failures.append(f"{problem}: no run")
            continue
        checks += len(got) + 1
        for algorithm, verdict in sorted(got.items()):
            if verdict != want:
                failures.append(f"{problem} with {algorithm}: {verdict}, expected {want}")
        if want not in html:
            failures.append(f"tgac.html does not show `{want}`")
    for problem, got in sorted(problems.items()):
        checks += 1
        both = [got.get(a) for a in ("stnu", "zones")]
        if all(v in ("controllable", "not-controllable") for v in both) and both[0] != both[1]:
            failures.append(f"{problem}: stnu says {both[0]}, zones {both[1]}")
    for report in ["tgac.txt", "stnu-vs-zones.png"]:
        checks += 1
        if not (eval_dir / report).is_file():
            failures.append(f"{report} is missing")
    for f in failures:
        print(f"lab check: {f}")
    print(f"lab: {len(runs)} runs")
    print(f"lab: {checks - len(failures)} passed, {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2:]))
