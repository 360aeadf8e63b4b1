#!/usr/bin/env python3
"""Compares two sweeps' rows (DIR/runs.jsonl of `trajlab bench`) run by run, ignoring the keys
that legitimately differ between two runs of the same code on the same inputs: wall times,
dates, the git hash and the host. Used to show that a refactoring left every result unchanged.

    python3 bench/tools/compare_runs.py BEFORE_DIR AFTER_DIR [--ignore KEY ...]

Prints the number of rows compared and every difference (run id, dotted key, both values);
exits 0 when the rows are equal, 1 when they differ or a run is missing from one side.
"""
import argparse
import json
import pathlib
import sys

# Keys whose values depend on when and where a run happened, not on what it computed.
TIMING_SUFFIXES = ("time_s", "_time_ms")
METADATA = {"meta"}


def load(folder):
    rows = {}
    with open(pathlib.Path(folder) / "runs.jsonl", encoding="utf-8") as handle:
        for number, line in enumerate(handle, 1):
            if not line.strip():
                continue
            try:
                row = json.loads(line)
            except json.JSONDecodeError as error:
                sys.exit(f"{folder}/runs.jsonl:{number}: not JSON ({error})")
            rows[row["run_id"]] = row
    return rows


def ignored(key, extra):
    return key in METADATA or key in extra or key.endswith(TIMING_SUFFIXES)


def differences(before, after, path, extra):
    """Yields (dotted key, before, after) for every leaf that differs."""
    if isinstance(before, dict) and isinstance(after, dict):
        for key in sorted(set(before) | set(after)):
            if ignored(key, extra):
                continue
            yield from differences(before.get(key), after.get(key), f"{path}.{key}" if path else key,
                                   extra)
    elif isinstance(before, list) and isinstance(after, list) and len(before) == len(after):
        for index, (b, a) in enumerate(zip(before, after)):
            yield from differences(b, a, f"{path}[{index}]", extra)
    elif before != after:
        yield path, before, after


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("before")
    parser.add_argument("after")
    parser.add_argument("--ignore", action="append", default=[],
                        help="another key to ignore wherever it appears")
    args = parser.parse_args()
    before, after = load(args.before), load(args.after)
    found = 0
    for run_id in sorted(set(before) - set(after)):
        print(f"{run_id}: only in {args.before}")
        found += 1
    for run_id in sorted(set(after) - set(before)):
        print(f"{run_id}: only in {args.after}")
        found += 1
    common = sorted(set(before) & set(after))
    for run_id in common:
        for key, b, a in differences(before[run_id], after[run_id], "", set(args.ignore)):
            print(f"{run_id}: {key}: {b!r} -> {a!r}")
            found += 1
    print(f"compare_runs: {len(common)} runs in both, {found} difference(s) "
          f"(ignoring meta and *time_s)")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
