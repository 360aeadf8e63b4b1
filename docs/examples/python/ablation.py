"""A small ablation: four configs on turtlebot3_world, three queries each, into a figure.

    PYTHONPATH=build/release/python /usr/bin/python3 docs/examples/python/ablation.py OUT_DIR
"""
import pathlib
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import trajlab

root = pathlib.Path(__file__).resolve().parents[3]
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "ablation_out")
configs = ["paper.yaml", "ablations/uniform_timealloc.yaml", "ablations/min_snap_waypoints.yaml",
           "ablations/search_jps.yaml"]
suite = {"name": "ablation", "maps": [{"file": str(root / "tests/data/rosmaps/turtlebot3_world/map.yaml")}],
         "queries": {"random": {"count": 3, "seed": 7, "min_distance": 2.0}},
         "variants": [{"config": str(root / "configs" / c)} for c in configs]}
trajlab.bench(suite, out=str(out / "runs"), jobs=2)
rows = trajlab.read_runs(out / "runs")
table = rows[rows.status == "success"].groupby("variant", observed=True)[
    ["metrics.duration_s", "metrics.snap_energy"]].mean()
print(table.to_string())
table.plot.bar(subplots=True, layout=(1, 2), figsize=(9, 3.5), legend=False, rot=20)
plt.tight_layout()
plt.savefig(out / "ablation.png", dpi=120)
print("wrote", out / "ablation.png")
