"""`trajlab bench --mpi` under mpirun on this machine (loopback only), against a plain
`--jobs 1` sweep of the same suite as the truth:

1. `mpirun -np 3 ... --mpi`: every run exactly once, each row equal to the --jobs 1 row
   except the timing keys and where it ran (meta.rank, meta.hostname, meta.cpu_model,
   meta.hardware_threads); meta.rank names ranks 0, 1 and 2, all of which ran something.
2. `--mpi --shard 2/3`: exactly the runs of that shard (FNV-1a of the id, computed here).
3. SIGKILL of rank 0 (the writer) mid-sweep, `--resume`; SIGKILL of a worker rank in that
   resumed job (the others may finish all but its runs in flight before mpirun ends them),
   `--resume` again: every run exactly once, rows equal to the truth.

Run by ctest (tests/CMakeLists.txt) as
  python3 mpi_sweep_test.py --trajlab BUILD/bench/trajlab --mpirun mpirun --source SRC
Only the standard library: rows are compared with json, independently of trajlab's readers.
"""
import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

TIMING = {"total_time_s", "qp.solve_time_s", "map.prepare_time_s", "meta.date"}
PLACEMENT = {"meta.rank", "meta.hostname", "meta.cpu_model", "meta.hardware_threads"}
RANKS = 3


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def suite_text(source):
    # 3 generated 10 m homes × 6 random queries × 2 variants = 36 runs of 5-50 ms: long
    # enough for a kill to land mid-sweep.
    return (
        "name: mpi_small\n"
        "maps:\n"
        "  - name: home\n"
        "    generator: {width_m: 10, height_m: 10, obstacle_count: 24}\n"
        "    seeds: [1, 2, 3]\n"
        "queries:\n"
        "  random: {count: 6, seed: 11, min_distance: 3.0}\n"
        "variants:\n"
        f"  - {{config: {source}/configs/paper.yaml}}\n"
        f"  - {{config: {source}/configs/ablations/timeopt_scale_retry.yaml}}\n")


def fnv1a64(text):
    value = 0xcbf29ce484222325
    for byte in text.encode():
        value = ((value ^ byte) * 0x100000001b3) % (1 << 64)
    return value


def flatten(node, prefix=""):
    out = {}
    if isinstance(node, dict):
        for key, value in node.items():
            out.update(flatten(value, prefix + key + "."))
    else:
        out[prefix[:-1]] = node
    return out


def results(row):
    flat = flatten(row)
    return {k: v for k, v in flat.items()
            if k not in TIMING and k not in PLACEMENT
            and not (k.startswith("stages.") and k.endswith(".time_s"))}


def read_rows(folder):
    """Rows by run id; fails on a duplicate; a partial last line is not a row."""
    with open(os.path.join(folder, "runs.jsonl"), encoding="utf-8") as f:
        text = f.read()
    lines = text.split("\n")
    complete = lines[:-1]  # after the last newline: empty, or a write cut by the kill
    rows = {}
    for line in complete:
        row = json.loads(line)
        if row["run_id"] in rows:
            fail("run %s recorded twice in %s" % (row["run_id"], folder))
        rows[row["run_id"]] = row
    return rows


def count_lines(folder):
    try:
        with open(os.path.join(folder, "runs.jsonl"), "rb") as f:
            return f.read().count(b"\n")
    except FileNotFoundError:
        return 0


class Mpi:
    def __init__(self, mpirun):
        self.mpirun = mpirun
        self.env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
                        OMPI_MCA_rmaps_base_oversubscribe="1")

    def command(self, args):
        # Shared memory between the ranks, the runtime's own channel on loopback only.
        return [self.mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(RANKS),
                "--mca", "btl", "self,vader", "--mca", "btl_vader_single_copy_mechanism", "none",
                "--mca", "oob_tcp_if_include", "lo"] + args

    def run(self, args):
        return subprocess.run(self.command(args), env=self.env, stdin=subprocess.DEVNULL,
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                              timeout=240)

    def start(self, args):
        return subprocess.Popen(self.command(args), env=self.env, stdin=subprocess.DEVNULL,
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def rank_pid(mpirun_pid, rank):
    """The pid of MPI rank `rank` among mpirun's descendants (read from /proc)."""
    children = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % entry) as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            children.setdefault(ppid, []).append(int(entry))
        except (OSError, ValueError, IndexError):
            continue
    stack = list(children.get(mpirun_pid, []))
    while stack:
        pid = stack.pop()
        stack.extend(children.get(pid, []))
        try:
            with open("/proc/%d/environ" % pid, "rb") as f:
                env = f.read().split(b"\0")
        except OSError:
            continue
        if ("OMPI_COMM_WORLD_RANK=%d" % rank).encode() in env:
            return pid
    return None


def kill_mid_sweep(mpi, args, folder, rank, total):
    """Starts the sweep, SIGKILLs `rank` once a new row appeared, waits for mpirun."""
    before = count_lines(folder)
    job = mpi.start(args)
    deadline = time.time() + 120
    pid = None
    while pid is None:  # found before the first row, so that the kill follows it closely
        if job.poll() is not None or time.time() > deadline:
            fail("no process of rank %d under mpirun: %s" % (rank, job.stdout.read()))
        pid = rank_pid(job.pid, rank)
    while count_lines(folder) <= before:
        if job.poll() is not None or time.time() > deadline:
            fail("the sweep ended before a row appeared: " + job.stdout.read())
        time.sleep(0.001)
    os.kill(pid, signal.SIGKILL)
    output = job.communicate(timeout=120)[0]
    lines = count_lines(folder)
    if job.returncode == 0 or lines >= total:
        fail("killing rank %d did not cut the sweep short (exit %d, %d of %d rows)\n%s"
             % (rank, job.returncode, lines, total, output))
    print("killed rank %d after %d rows: mpirun exit %d, %d of %d rows on disk"
          % (rank, before, job.returncode, lines, total))


def check_equal(rows, truth, what):
    if set(rows) != set(truth):
        fail("%s: run ids differ from the --jobs 1 sweep: missing %s, extra %s"
             % (what, sorted(set(truth) - set(rows)), sorted(set(rows) - set(truth))))
    for run_id, row in truth.items():
        a, b = results(rows[run_id]), results(row)
        if a != b:
            key = next(k for k in sorted(set(a) | set(b)) if a.get(k) != b.get(k))
            fail("%s: run %s differs from --jobs 1 at %s: %r vs %r"
                 % (what, run_id, key, a.get(key), b.get(key)))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--trajlab", required=True)
    parser.add_argument("--mpirun", required=True)
    parser.add_argument("--source", required=True)
    args = parser.parse_args()
    mpi = Mpi(args.mpirun)
    with tempfile.TemporaryDirectory(prefix="trajlab_mpi_") as work:
        suite = os.path.join(work, "suite.yaml")
        with open(suite, "w") as f:
            f.write(suite_text(args.source))
        truth_dir = os.path.join(work, "jobs1")
        done = subprocess.run([args.trajlab, "bench", suite, "--out", truth_dir, "--jobs", "1",
                               "--no-progress"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              text=True, timeout=240)
        if done.returncode != 0:
            fail("--jobs 1 sweep: exit %d\n%s" % (done.returncode, done.stdout))
        truth = read_rows(truth_dir)
        total = len(truth)
        if total != 36:
            fail("the suite should have 36 runs, the --jobs 1 sweep has %d" % total)

        # 1. One sweep over 3 ranks.
        mpi_dir = os.path.join(work, "mpi")
        bench = [args.trajlab, "bench", suite, "--out", mpi_dir, "--mpi", "--jobs", "1",
                 "--no-progress"]
        done = mpi.run(bench)
        if done.returncode != 0:
            fail("mpirun -np 3 sweep: exit %d\n%s" % (done.returncode, done.stdout))
        rows = read_rows(mpi_dir)
        check_equal(rows, truth, "mpirun -np 3")
        ranks = sorted({row["meta"]["rank"] for row in rows.values()})
        if ranks != list(range(RANKS)):
            fail("rows should come from ranks %s, got %s" % (list(range(RANKS)), ranks))
        if any(not row["meta"]["hostname"] for row in rows.values()):
            fail("a row without meta.hostname")
        if any(row["meta"]["rank"] is not None for row in truth.values()):
            fail("a --jobs 1 row with a rank")
        if done.stdout.count("bench: suite 'mpi_small'") != 1:
            fail("rank 0 alone should report:\n" + done.stdout)
        print("mpirun -np 3: %d rows equal to --jobs 1, from ranks %s" % (len(rows), ranks))

        # 2. A shard under MPI: exactly the runs whose FNV-1a id hash is 1 mod 3.
        shard_dir = os.path.join(work, "mpi_shard")
        done = mpi.run([args.trajlab, "bench", suite, "--out", shard_dir, "--mpi", "--shard", "2/3",
                        "--no-progress"])
        if done.returncode != 0:
            fail("mpirun -np 3 --shard 2/3: exit %d\n%s" % (done.returncode, done.stdout))
        check_equal(read_rows(shard_dir), {k: v for k, v in truth.items() if fnv1a64(k) % 3 == 1},
                    "mpirun -np 3 --shard 2/3")
        print("mpirun -np 3 --shard 2/3: %d rows, the shard's runs" % len(read_rows(shard_dir)))

        # 3. Killed (the writer, then a worker) and resumed: every run exactly once.
        killed_dir = os.path.join(work, "killed")
        bench = [args.trajlab, "bench", suite, "--out", killed_dir, "--mpi", "--jobs", "1",
                 "--no-progress"]
        kill_mid_sweep(mpi, bench, killed_dir, 0, total)
        kill_mid_sweep(mpi, bench + ["--resume"], killed_dir, 1, total)
        done = mpi.run(bench + ["--resume"])
        if done.returncode != 0:
            fail("--resume after the kills: exit %d\n%s" % (done.returncode, done.stdout))
        check_equal(read_rows(killed_dir), truth, "killed twice and resumed")
        print("killed twice, resumed: %d runs, each exactly once, equal to --jobs 1" % total)
    print("PASS")


if __name__ == "__main__":
    main()
