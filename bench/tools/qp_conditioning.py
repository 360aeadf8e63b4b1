#!/usr/bin/python3
"""Why a QP is hard for a first-order method: conditioning and active-set identification.

Reads a QP in trajlab's JSON format (docs/qp_format.md; `trajlab plan --export-qp` writes the
pipeline's final QP) and a reference optimum (the JSON of `trajlab qp --json`, or solved here
with `--trajlab BIN`, backend ipm at 1e-9), and prints

  * the reduced Hessian ZᵀPZ on the null space of the equality rows and on the null space of
    the equality + active inequality rows at the optimum (Z: orthonormal basis from an SVD):
    its eigenvalue range and condition number, the quantities that govern how fast ADMM's
    dual iterates converge (docs/bezier_corridor.md, "Conditioning");
  * with --admm-iterations K1,K2,...: admm stopped after K iterations (`trajlab qp --max-iter
    K`), how many of the optimum's active rows its multipliers already mark, how many extra,
    and its objective relative to the optimum.

Dense linear algebra (numpy): meant for QPs of up to a few thousand variables. Debian's numpy
is needed, so run it with /usr/bin/python3 (scripts/install_deps.sh installs python3-numpy).

  /usr/bin/python3 bench/tools/qp_conditioning.py QP.json --trajlab build/bench/trajlab \\
      --admm-iterations 100,1000,5000
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

try:
    import numpy as np
except ImportError:
    sys.exit("qp_conditioning: numpy is missing; run with /usr/bin/python3 after "
             "`sudo apt-get install -y python3-numpy`")


def bound(value):
    """A JSON bound: a number, or "inf"/"-inf" (docs/qp_format.md)."""
    return float(value)


def dense_csc(matrix, rows, cols):
    out = np.zeros((rows, cols))
    colptr, rowind, values = matrix["colptr"], matrix["rowind"], matrix["values"]
    for j in range(cols):
        for p in range(colptr[j], colptr[j + 1]):
            out[rowind[p], j] += values[p]
    return out


def load_qp(path):
    with open(path) as f:
        d = json.load(f)
    n, m = d["n"], d["m"]
    upper = dense_csc(d["P"], n, n)
    P = upper + np.triu(upper, 1).T  # the file stores the upper triangle
    qp = {
        "name": d.get("name", ""),
        "n": n,
        "m": m,
        "P": P,
        "q": np.array(d["q"], dtype=float),
        "c": float(d.get("c", 0.0)),
        "A": dense_csc(d["A"], m, n),
        "l": np.array([bound(v) for v in d["l"]]),
        "u": np.array([bound(v) for v in d["u"]]),
    }
    return qp


def objective(qp, x):
    return 0.5 * x @ qp["P"] @ x + qp["q"] @ x + qp["c"]


def solve(trajlab, qp_path, backend, eps, max_iter=None):
    """Runs `trajlab qp` and returns its JSON report."""
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "solution.json")
        cmd = [trajlab, "qp", "--problem", qp_path, "--backend", backend,
               "--eps-abs", str(eps), "--eps-rel", str(eps), "--json", out]
        if max_iter is not None:
            cmd += ["--max-iter", str(max_iter)]
        run = subprocess.run(cmd, capture_output=True, text=True)
        if not os.path.exists(out):
            sys.exit("qp_conditioning: `%s` wrote no solution (exit %d): %s"
                     % (" ".join(cmd), run.returncode, run.stderr.strip()))
        with open(out) as f:
            return json.load(f)


def null_space(rows, n, relative_tolerance=1e-10):
    """Orthonormal basis of {x : rows·x = 0} and the rank of `rows`."""
    if rows.shape[0] == 0:
        return np.eye(n), 0
    _, s, vt = np.linalg.svd(rows)
    rank = int((s > relative_tolerance * s.max()).sum()) if s.size else 0
    return vt[rank:].T, rank


def reduced_hessian_report(qp, rows, label):
    basis, rank = null_space(qp["A"][rows], qp["n"])
    line = "%s: %d rows (rank %d), null space of dimension %d" % (
        label, int(rows.sum()), rank, basis.shape[1])
    if basis.shape[1] == 0:
        return line + "; the rows fix x"
    eig = np.linalg.eigvalsh(basis.T @ qp["P"] @ basis)
    lo, hi = eig.min(), eig.max()
    cond = hi / lo if lo > 0 else float("inf")
    return line + "; eigenvalues of ZᵀPZ in [%.3e, %.3e], condition %.3e" % (lo, hi, cond)


def active_rows(qp, x, equality, tolerance):
    """Inequality rows at a bound at x (relative tolerance), by side: (-1 lower, +1 upper)."""
    ax = qp["A"] @ x
    at_lower = np.isfinite(qp["l"]) & (np.abs(ax - qp["l"]) <= tolerance * (1 + np.abs(qp["l"])))
    at_upper = np.isfinite(qp["u"]) & (np.abs(ax - qp["u"]) <= tolerance * (1 + np.abs(qp["u"])))
    side = np.zeros(qp["m"], dtype=int)
    side[at_lower & ~equality] = -1
    side[at_upper & ~equality] = 1
    return side


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("qp", help="QP in trajlab's JSON format")
    parser.add_argument("--solution", help="reference optimum: the JSON of `trajlab qp --json`")
    parser.add_argument("--trajlab", help="the trajlab binary (solves the reference with ipm "
                        "when --solution is not given, and runs --admm-iterations)")
    parser.add_argument("--admm-iterations", default="",
                        help="comma-separated iteration limits for admm runs")
    parser.add_argument("--active-tolerance", type=float, default=1e-7,
                        help="relative distance to a bound that counts as active (default 1e-7)")
    args = parser.parse_args()
    if args.solution is None and args.trajlab is None:
        parser.error("give --solution FILE or --trajlab BIN")
    if args.admm_iterations and args.trajlab is None:
        parser.error("--admm-iterations needs --trajlab BIN")

    qp = load_qp(args.qp)
    if args.solution:
        with open(args.solution) as f:
            reference = json.load(f)
    else:
        reference = solve(args.trajlab, args.qp, "ipm", 1e-9)
    if reference.get("status") != "success":
        sys.exit("qp_conditioning: the reference solve did not succeed (%s): %s"
                 % (reference.get("status"), reference.get("message", "")))
    x_star = np.array(reference["x"], dtype=float)
    f_star = objective(qp, x_star)
    equality = qp["l"] == qp["u"]
    side = active_rows(qp, x_star, equality, args.active_tolerance)
    active = side != 0

    print("QP %s: n = %d, m = %d, %d equality rows, %d inequality rows"
          % (qp["name"] or args.qp, qp["n"], qp["m"], int(equality.sum()),
             int((~equality).sum())))
    print("reference (%s): objective %.10g, %d inequality rows active at the optimum"
          % (reference.get("backend", "?"), f_star, int(active.sum())))
    eig_p = np.linalg.eigvalsh(qp["P"])
    print("P: eigenvalues in [%.3e, %.3e], rank %d of %d"
          % (eig_p.min(), eig_p.max(), int((eig_p > 1e-12 * eig_p.max()).sum()), qp["n"]))
    print(reduced_hessian_report(qp, equality, "equality rows"))
    print(reduced_hessian_report(qp, equality | active, "equality + active rows"))

    if args.admm_iterations:
        print("\n| admm iterations | status | active rows marked | missing | extra "
              "| objective / optimum − 1 |")
        print("| --- | --- | --- | --- | --- | --- |")
        for k in [int(v) for v in args.admm_iterations.split(",") if v]:
            run = solve(args.trajlab, args.qp, "admm", 1e-6, max_iter=k)
            y = np.array(run["y"], dtype=float)
            # admm's multipliers are exactly 0 on rows its projection left inactive.
            guess = np.zeros(qp["m"], dtype=int)
            guess[(y < 0) & ~equality] = -1
            guess[(y > 0) & ~equality] = 1
            marked = int(((guess == side) & active).sum())
            extra = int(((guess != 0) & (guess != side)).sum())
            excess = objective(qp, np.array(run["x"], dtype=float)) / f_star - 1 \
                if f_star != 0 else float("nan")
            print("| %d | %s | %d of %d | %d | %d | %+.3e |"
                  % (run["iterations"], run["status"], marked, int(active.sum()),
                     int(active.sum()) - marked, extra, excess))


if __name__ == "__main__":
    main()
