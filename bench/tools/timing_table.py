#!/usr/bin/env python3
"""The time-optimisation table of docs/time_optimization.md from a sweep's rows
(DIR/runs.jsonl of `trajlab bench`): per variant, how many runs succeeded and passed
verification, final duration / metrics.reference_duration_s (the paper's trapezoidal
allocation of the same segment points: median and worst), the QP solves (qp.tries + 1), the
optimise stages (timealloc + formulation + qp) and the whole plan, and how many queries are
slower than with the `--versus` variant (default timeopt_scale_retry).

    python3 bench/tools/timing_table.py DIR [--versus VARIANT] [--variants A,B,...]

Standard library only (any python3).
"""
import argparse
import json
import pathlib
import statistics
import sys


def load(folder):
    rows = []
    with open(pathlib.Path(folder) / "runs.jsonl", encoding="utf-8") as handle:
        for number, line in enumerate(handle, 1):
            if line.strip():
                try:
                    rows.append(json.loads(line))
                except json.JSONDecodeError as error:
                    sys.exit(f"{folder}/runs.jsonl:{number}: not JSON ({error})")
    return rows


def query_key(row):
    """The run id without its variant: the same map, query and repeat."""
    return row["run_id"].split("/", 1)[1]


def stage_time(row, stage):
    return ((row.get("stages") or {}).get(stage) or {}).get("time_s") or 0.0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder")
    parser.add_argument("--versus", default="timeopt_scale_retry")
    parser.add_argument("--variants", default="", help="comma-separated, in this order")
    args = parser.parse_args()
    rows = load(args.folder)
    by_variant = {}
    for row in rows:
        by_variant.setdefault(row["variant"], []).append(row)
    names = [v for v in args.variants.split(",") if v] or sorted(by_variant)
    versus = {query_key(r): r for r in by_variant.get(args.versus, [])}

    print("| variant | succeeded (verified) | median duration / reference | worst | "
          "QP solves median (max) | optimise stages median | plan median | slower than "
          f"{args.versus} |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for name in names:
        runs = by_variant.get(name)
        if not runs:
            sys.exit(f"no rows of variant '{name}'; variants: {', '.join(sorted(by_variant))}")
        ok = [r for r in runs if r["status"] == "success"]
        verified = [r for r in ok if (r.get("verification") or {}).get("passed")]
        ratios = [r["metrics"]["duration_s"] / r["metrics"]["reference_duration_s"] for r in ok
                  if r["metrics"].get("reference_duration_s")]
        solves = [(r["qp"].get("tries") or 0) + 1 for r in ok]
        optimise = [sum(stage_time(r, s) for s in ("timealloc", "formulation", "qp")) for r in ok]
        plan = [r["total_time_s"] for r in ok]
        slower = "—"
        if name != args.versus and versus:
            slower = str(sum(1 for r in ok if query_key(r) in versus and
                             versus[query_key(r)]["status"] == "success" and
                             r["metrics"]["duration_s"] >
                             versus[query_key(r)]["metrics"]["duration_s"] * (1 + 1e-9)))

        def med(values, scale=1.0, digits=1, unit=""):
            return f"{statistics.median(values) * scale:.{digits}f}{unit}" if values else "—"

        print(f"| `{name}` | {len(ok)}/{len(runs)} ({len(verified)}) | {med(ratios, digits=3)} | "
              f"{(max(ratios) if ratios else float('nan')):.3f} | "
              f"{med(solves, digits=0)} ({max(solves) if solves else '—'}) | "
              f"{med(optimise, 1e3, 1, ' ms')} | {med(plan, 1e3, 1, ' ms')} | {slower} |")


if __name__ == "__main__":
    main()
