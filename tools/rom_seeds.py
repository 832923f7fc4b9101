#!/usr/bin/env python3
"""ROM runs of shoulder-experiments, one per settings x direction x seed, with planner overrides, as JSON lines;
and the comparison of two named planners' means over the seeds both ran.

Each run is rom_jobs' job (experiments.cli.rom_job: the settings' stages and holds) on one protocol, with the
settings' trial planner (experiments.cli.experiment_planner) changed by --planner; the settled elevation of a stage
is read as rom_protocol reads it (experiments.cli.rom_settled_windows) and the ROM is the highest stage.
Runs are sequential in this process (2 rollout threads), so their numbers are those of `--workers 1`.
--angles, --hold and --final-hold replace the settings' stages and holds (for every direction asked), e.g. to tell
the effect of the step size from that of the hold time.

    .venv/bin/python tools/rom_seeds.py run out/shoulder.xml --name baseline --seeds 0 1 2 --log rows.jsonl
    .venv/bin/python tools/rom_seeds.py run out/shoulder.xml --name h024 --planner '{"horizon_s": 0.24}' ...
    .venv/bin/python tools/rom_seeds.py compare rows.jsonl baseline h024
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from collections import defaultdict
from pathlib import Path

import numpy as np
from scipy import stats

from shoulder_runtime.experiments import cli
from shoulder_runtime.experiments.jobs import execute
from shoulder_runtime.model.report import report_beside
from shoulder_runtime.control.planner import load_model
from shoulder_runtime.model.skeleton import Skeleton

SETTINGS = {"quick": cli.QUICK, "full": cli.FULL, "smoke": cli.SMOKE}


def run_rows(model_path: Path, name: str, overrides: dict, settings: list[str], directions: list[str],
             seeds: list[int], protocol: str, angles: list[float] | None = None, hold: float | None = None,
             final_hold: float | None = None):
    """Yield one row per run: stages and holds, settled elevation per stage (deg), ROM, wall time."""
    report = report_beside(model_path)
    model = load_model(model_path, report)
    skeleton = Skeleton.of(model, report)
    side = skeleton.sides[0]
    models = {"estimated": model_path}
    for key in settings:
        given = SETTINGS[key]
        chosen = dataclasses.replace(given, rom_hold_s=given.rom_hold_s if hold is None else hold,
                                     rom_final_hold_s=given.rom_final_hold_s if final_hold is None else final_hold)
        planner = dataclasses.replace(cli.experiment_planner(chosen), **overrides)
        for direction in directions:
            stages = tuple(angles) if angles else chosen.rom_angles[direction]
            for seed in seeds:
                job = cli.rom_job(side, direction, stages, chosen, protocol, seed=seed)
                start = time.perf_counter()
                run = execute(job, models, planner).run
                wall = time.perf_counter() - start
                _, _, settled = cli.rom_settled(model, skeleton, run, len(stages), chosen, side)
                yield {"name": name, "planner": overrides, "settings": key,
                       "direction": direction, "seed": seed, "protocol": protocol, "angles": list(stages),
                       "hold_s": chosen.rom_hold_s, "final_hold_s": chosen.rom_final_hold_s, "settled": settled,
                       "rom": max(settled), "wall_s": wall}


def compare(rows: list[dict], first: str, second: str) -> list[dict]:
    """Per (protocol, direction, settings): both names' mean and sd over the seeds both ran, the change, a two-sided
    Welch p and each name's stage and last-stage holds. Runs of one name with different holds are refused (name
    them apart); rows logged before holds were recorded read as (None, None)."""
    by, holds = defaultdict(dict), defaultdict(set)
    for row in rows:
        key = (row["name"], row["protocol"], row["direction"], row["settings"])
        by[key][row["seed"]] = row["rom"]
        holds[key].add((row.get("hold_s"), row.get("final_hold_s")))
    mixed = [key for key, found in holds.items() if len(found) > 1 and key[0] in (first, second)]
    if mixed:
        raise ValueError(f"runs with different holds share a name: {mixed[0]} ({sorted(holds[mixed[0]], key=str)})")
    out = []
    for (name, protocol, direction, settings), values in sorted(by.items()):
        other = by.get((second, protocol, direction, settings))
        if name != first or not other:
            continue
        seeds = sorted(set(values) & set(other))
        a, b = np.array([values[s] for s in seeds]), np.array([other[s] for s in seeds])
        p = float(stats.ttest_ind(b, a, equal_var=False).pvalue) if len(seeds) > 1 else float("nan")
        out.append({"protocol": protocol, "direction": direction, "settings": settings, "seeds": seeds,
                    "holds_s": {n: next(iter(holds[(n, protocol, direction, settings)])) for n in (first, second)},
                    first: float(a.mean()), f"{first}_sd": float(a.std(ddof=1)) if len(a) > 1 else 0.0,
                    second: float(b.mean()), f"{second}_sd": float(b.std(ddof=1)) if len(b) > 1 else 0.0,
                    "change": float(b.mean() - a.mean()), "p": p})
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    run = commands.add_parser("run")
    run.add_argument("model", type=Path)
    run.add_argument("--name", required=True)
    run.add_argument("--planner", type=json.loads, default={},
                     help="PlannerConfig changes (JSON) over the experiments' planner")
    run.add_argument("--settings", nargs="+", choices=list(SETTINGS), default=["quick", "full"])
    run.add_argument("--directions", nargs="+", default=["flexion", "abduction", "extension"])
    run.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    run.add_argument("--protocol", choices=list(cli.ROM_PROTOCOLS), default=cli.ROM_JUDGED_ON)
    run.add_argument("--angles", type=float, nargs="+", default=None, help="stage elevations (deg) instead of the settings'")
    run.add_argument("--hold", type=float, default=None, help="seconds per stage instead of the settings'")
    run.add_argument("--final-hold", type=float, default=None, help="seconds at the last stage instead of the settings'")
    run.add_argument("--log", type=Path, required=True, help="JSON lines, appended")
    versus = commands.add_parser("compare")
    versus.add_argument("log", type=Path)
    versus.add_argument("first")
    versus.add_argument("second")
    args = parser.parse_args(argv)
    if args.command == "run":
        for row in run_rows(args.model, args.name, args.planner, args.settings, args.directions, args.seeds,
                            args.protocol, args.angles, args.hold, args.final_hold):
            with args.log.open("a") as log:
                log.write(json.dumps(row) + "\n")
            print(f"{row['settings']} {row['direction']} seed {row['seed']}: ROM {row['rom']:.1f} deg "
                  f"({', '.join(f'{s:.1f}' for s in row['settled'])}; {row['wall_s']:.0f} s)")
        return 0
    rows = [json.loads(line) for line in args.log.read_text().splitlines() if line.strip()]
    for line in compare(rows, args.first, args.second):
        holds = "; ".join(f"{n} holds {h[0]:g}/{h[1]:g} s" for n, h in line["holds_s"].items() if None not in h)
        print(f"{line['protocol']} {line['direction']:9s} {line['settings']:5s} seeds {line['seeds']}"
              + (f" ({holds})" if holds else "") + ": "
              f"{args.first} {line[args.first]:.1f} ± {line[args.first + '_sd']:.1f}, "
              f"{args.second} {line[args.second]:.1f} ± {line[args.second + '_sd']:.1f}, "
              f"change {line['change']:+.2f}, Welch p {line['p']:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
