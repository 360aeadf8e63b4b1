#!/usr/bin/env python3
"""Fails when a source file includes a folder above its own layer, or sideways into another
stage without a declared need (docs/architecture.md, "Layers").

    python3 scripts/check_layers.py [REPO_ROOT]

Prints one line per offending include and exits 1, or a one-line summary and exits 0.
"""
import pathlib
import re
import sys

# The layers, lowest first. A file may include its own layer and the layers it lists.
GROUND = "core"
STAGES = ("frontends", "timealloc", "solvers")
ALLOWED = {
    "core": {"core"},
    "frontends": {"core", "frontends"},
    "timealloc": {"core", "timealloc"},
    "solvers": {"core", "solvers"},
    # The pipeline composes the stages; nothing below it includes it.
    "bench/pipeline": {"core", *STAGES, "bench/pipeline"},
    # The tool, the runner, the reproduction and the benchmarks: the top.
    "bench": {"core", *STAGES, "bench/pipeline", "bench"},
}

# Sideways includes between stages that an interface needs, each with its reason. Keep this
# list short: every entry is a dependency a newcomer must know about.
DECLARED_SIDEWAYS = {
}

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def layer_of(path):
    """The layer key of a repository-relative path, or None for files outside the layers."""
    parts = path.parts
    if len(parts) >= 2 and parts[0] == "bench" and parts[1] == "pipeline":
        return "bench/pipeline"
    if parts and parts[0] in ALLOWED:
        return parts[0]
    return None


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    offences = []
    checked = 0
    for folder in (GROUND, *STAGES, "bench"):
        for source in sorted((root / folder).rglob("*")):
            if source.suffix not in (".h", ".cc") or not source.is_file():
                continue
            relative = source.relative_to(root)
            own = layer_of(relative)
            for number, line in enumerate(source.read_text(errors="replace").splitlines(), 1):
                match = INCLUDE.match(line)
                if not match:
                    continue
                target = pathlib.PurePosixPath(match.group(1))
                target_layer = layer_of(target)
                if target_layer is None:
                    continue  # generated or third-party headers
                checked += 1
                if target_layer in ALLOWED[own]:
                    continue
                if (str(relative), str(target)) in DECLARED_SIDEWAYS:
                    continue
                kind = ("upward" if target_layer.startswith("bench") or own == GROUND
                        else "undeclared sideways")
                offences.append(f"{relative}:{number}: {kind} include of {target} "
                                f"({own} may include {', '.join(sorted(ALLOWED[own]))})")
    for offence in offences:
        print(offence)
    if offences:
        print(f"check_layers: {len(offences)} include(s) break the layering "
              f"(docs/architecture.md)")
        return 1
    print(f"check_layers: {checked} project includes follow the layers "
          f"(core < frontends, timealloc, solvers < bench/pipeline < bench)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
