#!/usr/bin/env python3
"""Two mpcbench builds side by side: alternating runs of the same command, one Markdown table.

    runtime/bench/side_by_side.py --baseline OLD/mpcbench --candidate build/runtime/bench/mpcbench \
        --rounds 5 [--statistic p99] -- --variant kin_lat_hp25 --variant dyn_coupled_hp25 --no-ipopt --no-footprint

Shared machines change speed between runs (here the same binary gives up to 2x different times),
so a single pair of runs compares little. Each round runs both builds back to back, in an order
that alternates between rounds; the table gives every round's medians of condensing, the warm QP
and the warm step, and two ratios that a change of machine speed between rounds does not move:
the median over rounds of candidate / baseline within a round, and the same after dividing each
run's time by the machine unit timed in that run (mpcbench's same-run calibration, when both
builds report it).

Exits 0 with the table, 2 on bad usage, 1 when a run fails or the two builds share no variant.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

PHASES = (("condense", "condense"), ("solve_qp_warm", "QP warm"), ("step_warm", "step warm"))


def run_once(binary, arguments, json_path, statistic):
    command = [binary, *arguments, "--json", json_path]
    done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        sys.exit(f"side_by_side: '{' '.join(command)}' exited {done.returncode}:\n{done.stderr}")
    with open(json_path, encoding="utf-8") as f:
        report = json.load(f)
    unit = (report.get("calibration") or {}).get("eigen_cholesky_solve_median_us")
    medians = {v["variant"]: {p: v["time_us"][p][statistic] for p, _ in PHASES} for v in report["variants"]}
    iterations = {v["variant"]: v["iterations"]["warm"] for v in report["variants"]}
    return medians, iterations, unit


def number(v):
    return f"{v:.3g}"


def ratio(ratios):
    """Median of the round ratios; "—" when no round had a baseline time above zero."""
    return f"{statistics.median(ratios):.2f}" if ratios else "—"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", required=True, help="the mpcbench binary to compare against")
    parser.add_argument("--candidate", required=True, help="the mpcbench binary of the change")
    parser.add_argument("--rounds", type=int, default=5, help="alternating rounds (default 5)")
    parser.add_argument("--statistic", choices=("median", "p99"), default="median",
                        help="which statistic of each run's per-QP times to compare (default median)")
    parser.add_argument("mpcbench_arguments", nargs=argparse.REMAINDER,
                        help="after --: the arguments both builds get (e.g. --variant NAME --no-ipopt)")
    args = parser.parse_args()
    for flag, path in (("--baseline", args.baseline), ("--candidate", args.candidate)):
        if not (os.path.isfile(path) and os.access(path, os.X_OK)):
            parser.error(f"{flag} {path}: not an executable file")
    if args.rounds < 1:
        parser.error(f"--rounds {args.rounds}: expected a whole number >= 1")
    forwarded = args.mpcbench_arguments[1:] if args.mpcbench_arguments[:1] == ["--"] else args.mpcbench_arguments
    if "--json" in forwarded:
        parser.error("--json is set by this script; leave it out of the mpcbench arguments")

    runs = {"baseline": [], "candidate": []}
    with tempfile.TemporaryDirectory() as work:
        for r in range(args.rounds):
            order = ("baseline", "candidate") if r % 2 == 0 else ("candidate", "baseline")
            for build in order:
                binary = args.baseline if build == "baseline" else args.candidate
                runs[build].append(run_once(binary, forwarded, os.path.join(work, f"{build}-{r}.json"), args.statistic))
                print(f"side_by_side: round {r + 1}/{args.rounds}: {build} done", file=sys.stderr)

    variants = [v for v in runs["baseline"][0][0] if v in runs["candidate"][0][0]]
    if not variants:
        # (an empty table would read as a comparison that found nothing)
        sys.exit(f"side_by_side: the two builds' reports have no variant in common (baseline: "
                 f"{', '.join(runs['baseline'][0][0]) or 'none'}; candidate: {', '.join(runs['candidate'][0][0]) or 'none'})")
    calibrated = all(run[2] for build in runs.values() for run in build)
    print(f"`{os.path.basename(args.candidate)}` (candidate) against `{args.baseline}` (baseline), "
          f"{args.rounds} alternating rounds of `mpcbench {' '.join(forwarded)}`; "
          f"{'medians' if args.statistic == 'median' else 'p99s'} over each run's QPs, in µs.\n")
    header = "| variant | phase | baseline, per round | candidate, per round | median of the round ratios |"
    if calibrated:
        header += " median ratio in same-run units |"
    print(header)
    print("| --- | --- | --- | --- | ---: |" + (" ---: |" if calibrated else ""))
    for v in variants:
        for phase, label in PHASES:
            base = [run[0][v][phase] for run in runs["baseline"]]
            cand = [run[0][v][phase] for run in runs["candidate"]]
            ratios = [c / b for b, c in zip(base, cand) if b > 0]
            row = (f"| {v} | {label} | {' / '.join(map(number, base))} | {' / '.join(map(number, cand))} | "
                   f"{ratio(ratios)} |")
            if calibrated:
                unit_ratios = [(c / uc) / (b / ub) for (b, ub), (c, uc) in
                               zip(((run[0][v][phase], run[2]) for run in runs["baseline"]),
                                   ((run[0][v][phase], run[2]) for run in runs["candidate"])) if b > 0]
                row += f" {ratio(unit_ratios)} |"
            print(row)
    for v in variants:
        b_it, c_it = runs["baseline"][0][1][v], runs["candidate"][0][1][v]
        keys = ("median", "mean", "p99", "max")
        if any(b_it[k] != c_it[k] for k in keys):
            shown = lambda it: ", ".join(f"{k} {it[k]:.3g}" for k in keys)
            print(f"\nNote: {v}'s warm iterations differ: baseline {shown(b_it)}; candidate {shown(c_it)}.")


if __name__ == "__main__":
    main()
