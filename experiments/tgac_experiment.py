#! /usr/bin/env python3
"""tgac over the GOAC grid and generated GOAC missions, as a Downward Lab experiment.

Each run plans one problem (`tgac plan`) and decides the plan's dynamic
controllability (`tgac solve`) with one algorithm: the lab "algorithms" are
`stnu`, `zones` and `auto` (`tgac solve --algorithm ...`). The parser reads the
`--format json` outputs of both commands; the reports are lab's AbsoluteReport
(HTML tables) and a ScatterPlotReport of the solve time, stnu against zones.

    ./tgac_experiment.py --all              # build, run, parse, fetch, report
    ./tgac_experiment.py build start        # or steps by name or number

Configured by environment variables (experiments/README.md): TGAC, TGAC_CORPUS,
TGAC_CELLS, TGAC_MISSIONS, TGAC_WINDOWS, TGAC_FLEX, TGAC_ALGORITHMS, TGAC_TIMEOUT,
TGAC_MEMORY, TGAC_ENV, TGAC_PROCESSES, TGAC_EXP_DIR, TGAC_PARTITION.
"""

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from downward.reports.absolute import AbsoluteReport
from downward.reports.scatter import ScatterPlotReport
from lab.environments import LocalEnvironment, SlurmEnvironment, TetralithEnvironment
from lab.experiment import Experiment
from lab.parser import Parser
from lab.reports import Attribute

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
#: The values whose ends nature decides in the paper (`tgac bench --help`).
UNCONTROLLABLE = "GoingTo,MovingTo,Camera.TakingPicture,Communicating"
ALGORITHMS = ["stnu", "zones", "auto"]
PICTURES, WINDOWS, FLEXES = range(1, 7), range(1, 5), (0, 10, 20)


def env(name, default):
    value = os.environ.get(name)
    return default if value is None else value


class SlurmCluster(SlurmEnvironment):
    """A generic Slurm cluster: lab's SlurmEnvironment with defaults of our own.

    Give the partition with TGAC_PARTITION (and TGAC_QOS, TGAC_MEMORY_PER_CPU);
    `setup` loads nothing: the job scripts run the venv's python that started the
    experiment, so lab and the tgac binary must be reachable from the nodes (a
    shared file system).
    """

    DEFAULT_PARTITION = env("TGAC_PARTITION", "batch")
    DEFAULT_QOS = env("TGAC_QOS", "normal")
    DEFAULT_MEMORY_PER_CPU = env("TGAC_MEMORY_PER_CPU", "4G")
    DEFAULT_TIME_LIMIT_PER_TASK = "24:00:00"
    DEFAULT_EXPORT = ["PATH"]
    DEFAULT_SETUP = ""
    MAX_TASKS = int(env("TGAC_MAX_TASKS", "1000"))

    @classmethod
    def is_present(cls):
        return shutil.which("sbatch") is not None


def environment():
    kind = env("TGAC_ENV", "local")
    if kind == "local":
        processes = env("TGAC_PROCESSES", "")
        return LocalEnvironment(processes=int(processes) if processes else None)
    if kind == "slurm":
        return SlurmCluster(email=os.environ.get("TGAC_EMAIL"))
    if kind == "tetralith":
        return TetralithEnvironment(email=os.environ.get("TGAC_EMAIL"))
    sys.exit(f"TGAC_ENV={kind}: give local, slurm or tetralith")


def tgac_binary():
    given = os.environ.get("TGAC")
    for path in [given, REPO / "target/release/tgac", shutil.which("tgac")]:
        if path and Path(path).is_file():
            return str(Path(path).resolve())
    sys.exit("no tgac binary: build it (cargo build --release) or give TGAC=PATH")


def grid_cells(spec):
    """`all` or `1p1w0f,2p4w10f`: the paper's cells (pictures, windows, flex)."""
    if spec == "all":
        return [(p, w, f) for p in PICTURES for w in WINDOWS for f in FLEXES]
    cells = []
    for item in filter(None, spec.split(",")):
        m = re.fullmatch(r"(\d)p(\d)w(\d+)f", item.strip())
        if not m:
            sys.exit(f"TGAC_CELLS: `{item}` is no cell such as 2p1w10f")
        cells.append(tuple(int(g) for g in m.groups()))
    return cells


def grid_problems(corpus, cells):
    """(family, name, domain, problem, properties) of each grid cell."""
    goac = Path(corpus) / "platinum/goac"
    for p, w, f in cells:
        dom = goac / f"dom/GOAC-Domain-PM3-controll{p}_{f}flex.ddl"
        prob = goac / f"prob/GOAC-Problem-Comm-Stand_alone{p}_{w}wind.pdl"
        if not (dom.is_file() and prob.is_file()):
            sys.exit(f"cell {p}p{w}w{f}f: {dom} or {prob} is missing (TGAC_CORPUS)")
        yield "goac-grid", f"{p}p{w}w{f}f", dom, prob, {"pictures": p, "windows": w, "flex": f}


def mission_problems(tgac, spec, windows, flex, outdir):
    """The generated missions, written by `tgac bench --missions ... -o DIR`.

    `--timeout 0` stops every stage of the bench at once: only the files are wanted.
    """
    if not spec:
        return
    outdir.mkdir(parents=True, exist_ok=True)
    subprocess.run(
        [tgac, "-q", "bench", "--missions", spec, "--windows", str(windows), "--flex",
         str(flex), "--zones-up-to", "0", "--timeout", "0", "-o", str(outdir)],
        check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
    )
    for n in spec.split(","):
        name = f"m{int(n)}p{windows}w{flex}f"
        yield (f"missions-{windows}w{flex}f", name, outdir / f"{name}.ddl",
               outdir / f"{name}.pdl", {"pictures": int(n), "windows": windows, "flex": flex})


def into(name, command):
    """`command` with its stdout in NAME.json and its stderr (warnings, diagnostics)
    in NAME.err: lab counts anything on a run's own stderr as an unexplained error."""
    return ["sh", "-c", f'exec "$0" "$@" > {name}.json 2> {name}.err', *command]


def add_runs(exp, tgac, problems, algorithms, timeout, memory):
    for family, name, dom, prob, props in problems:
        for algo in algorithms:
            run = exp.add_run()
            run.add_resource("domain", dom, symlink=True)
            run.add_resource("problem", prob, symlink=True)
            common = ["--uncontrollable", UNCONTROLLABLE, "--timeout", str(timeout),
                      "--format", "json"]
            run.add_command(
                "plan",
                into("plan", [tgac, "-q", "plan", "{domain}", "{problem}", "-o", "plan.plan", *common]),
                time_limit=timeout + 10, memory_limit=memory,
            )
            run.add_command(
                "solve",
                into("solve", [tgac, "-q", "solve", "{domain}", "plan.plan", "--algorithm", algo, *common]),
                time_limit=timeout + 10, memory_limit=memory,
            )
            run.set_property("algorithm", algo)
            run.set_property("domain", family)
            run.set_property("problem", name)
            for k, v in props.items():
                run.set_property(k, v)
            run.set_property("id", [algo, family, name])


def read_json(run_dir, name):
    try:
        text = (Path(run_dir) / name).read_text().strip()
        return json.loads(text.splitlines()[-1]) if text else None
    except (OSError, ValueError, IndexError):
        return None


def parse_outputs(content, props):
    """The lab parser: tgac's JSON on the two commands' stdout (lab runs it in the
    run's directory)."""
    run_dir = Path.cwd()
    plan = read_json(run_dir, "plan.json")
    solve = read_json(run_dir, "solve.json")
    props["plan_status"] = plan.get("status", "?") if plan else "crashed"
    stats = (plan or {}).get("stats", {})
    if "seconds" in stats:
        props["plan_time"] = stats["seconds"]
    if "nodes" in stats:
        props["plan_nodes"] = stats["nodes"]
    if plan and "tokens" in plan:
        props["tokens"] = len(plan["tokens"])
    if plan and plan.get("codes"):
        props["plan_codes"] = ",".join(plan["codes"])
    if solve and "verdict" in solve:
        props["verdict"] = solve["verdict"]
        props["solve_algorithm"] = solve.get("algorithm", "?")
        props["solve_time"] = solve.get("seconds")
        for key in ["states", "points", "dispatchable_edges"]:
            if key in solve:
                props[key] = solve[key]
        kib = [x.get("peak_memory_kib") for x in [plan or {}, solve] if x.get("peak_memory_kib")]
        if kib:
            props["memory"] = max(kib)
        props["total_time"] = props.get("plan_time", 0.0) + (solve.get("seconds") or 0.0)
    else:
        # The planner's own verdict (`no plan`, `unknown`, ...), or the solve failed.
        props["verdict"] = props["plan_status"] if props["plan_status"] != "planned" else "unsolved"
    decided = props["verdict"] in ("controllable", "not-controllable", "not controllable")
    props["coverage"] = int(decided)
    props["error"] = "none" if decided else props["verdict"]


def make_parser():
    parser = Parser()
    # The function reads both JSON files itself (`content` is the plan's).
    parser.add_function(parse_outputs, file="plan.json")
    return parser


ATTRIBUTES = [
    "coverage",
    "verdict",
    "solve_algorithm",
    Attribute("plan_time", absolute=False, min_wins=True, function=sum),
    Attribute("solve_time", absolute=False, min_wins=True, function=sum),
    Attribute("total_time", absolute=False, min_wins=True, function=sum),
    Attribute("states", absolute=False, min_wins=True, function=sum),
    "points",
    "tokens",
    Attribute("memory", absolute=False, min_wins=True, function=max),
    "plan_status",
]


def main():
    tgac = tgac_binary()
    corpus = env("TGAC_CORPUS", str(REPO.parent / "shared/corpus"))
    algorithms = [a for a in env("TGAC_ALGORITHMS", ",".join(ALGORITHMS)).split(",") if a]
    timeout = int(env("TGAC_TIMEOUT", "60"))
    memory = int(env("TGAC_MEMORY", "4096"))
    path = env("TGAC_EXP_DIR", str(HERE / "data/tgac_experiment"))
    exp = Experiment(path=path, environment=environment())
    cells = grid_cells(env("TGAC_CELLS", "all"))
    windows, flex = int(env("TGAC_WINDOWS", "4")), int(env("TGAC_FLEX", "10"))
    problems = list(grid_problems(corpus, cells))
    problems += list(mission_problems(tgac, env("TGAC_MISSIONS", "5,10,20"), windows, flex,
                                      Path(path + "-inputs")))
    add_runs(exp, tgac, problems, algorithms, timeout, memory)
    exp.add_parser(make_parser())
    exp.add_step("build", exp.build)
    exp.add_step("start", exp.start_runs)
    exp.add_step("parse", exp.parse)
    exp.add_fetcher(name="fetch")
    exp.add_report(AbsoluteReport(attributes=ATTRIBUTES, format="html"), outfile="tgac.html")
    exp.add_report(AbsoluteReport(attributes=ATTRIBUTES, format="txt"), outfile="tgac.txt")
    if "stnu" in algorithms and "zones" in algorithms:
        exp.add_report(
            ScatterPlotReport(attributes=["solve_time"], filter_algorithm=["stnu", "zones"],
                              scale="log", format="png",
                              xlabel="stnu: seconds", ylabel="zones: seconds"),
            name="scatter", outfile="stnu-vs-zones.png",
        )
    exp.run_steps()


if __name__ == "__main__":
    main()
