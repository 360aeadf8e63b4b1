#!/usr/bin/env python3
"""Writes a synthetic runs.jsonl of N rows for measuring `trajlab report --html` on large
sweeps (docs/dashboard.md): the rows of a real sweep repeated, each copy a new query index (so
a new run id and instance), its wall-clock fields scaled by a seeded log-normal factor and its
snap energy by another, so that distributions and profiles have spread. Standard library only."""

import argparse
import json
import math
import random
import re


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("template", help="runs.jsonl of a real sweep")
    parser.add_argument("out", help="the synthetic runs.jsonl")
    parser.add_argument("--rows", type=int, required=True)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    with open(args.template) as f:
        template = [json.loads(line) for line in f if line.strip()]
    # The template's queries per (variant, map), so that copies get fresh query indices.
    queries = 1 + max(row["query"]["index"] for row in template)
    rng = random.Random(args.seed)
    with open(args.out, "w") as out:
        for i in range(args.rows):
            row = json.loads(json.dumps(template[i % len(template)]))
            copy = i // len(template)
            row["query"]["index"] += copy * queries
            row["run_id"] = re.sub(r"/q\d+/", f"/q{row['query']['index']}/", row["run_id"])
            time_factor = math.exp(rng.gauss(0.0, 0.5))
            row["total_time_s"] *= time_factor
            for stage in row["stages"].values():
                stage["time_s"] *= time_factor
            if isinstance(row.get("metrics", {}).get("snap_energy"), (int, float)):
                row["metrics"]["snap_energy"] *= math.exp(rng.gauss(0.0, 0.3))
            out.write(json.dumps(row, sort_keys=True) + "\n")


if __name__ == "__main__":
    main()
