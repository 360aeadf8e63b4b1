"""trajlab.solve_qp against `trajlab qp` on the same problem, and the stages used alone."""

import json

import numpy as np
import pytest
import scipy.sparse as sp

import trajlab

# min ½xᵀPx + qᵀx  s.t.  x₀ + x₁ = 1,  0 ≤ x ≤ 0.7; the optimum is (0.3, 0.7) (by hand: on
# x₁ = 1 − x₀ the objective is 2x₀² − x₀ + 2, least at x₀ = 1/4, so x₁ ≤ 0.7 is active).
P = sp.csc_matrix([[4.0, 1.0], [1.0, 2.0]])
Q = np.array([1.0, 1.0])
A = sp.csc_matrix([[1.0, 1.0], [1.0, 0.0], [0.0, 1.0]])
L = np.array([1.0, 0.0, 0.0])
U = np.array([1.0, 0.7, 0.7])


def write_problem(path):
    """The problem in trajlab's JSON format (docs/qp_format.md), P as its upper triangle."""
    upper = sp.triu(P).tocsc()

    def csc(m):
        return {"colptr": m.indptr.tolist(), "rowind": m.indices.tolist(), "values": m.data.tolist()}

    path.write_text(json.dumps({"format": "trajlab_qp", "version": 1, "name": "demo", "n": 2,
                                "m": 3, "P": csc(upper), "q": Q.tolist(), "c": 0.0, "A": csc(A),
                                "l": L.tolist(), "u": U.tolist()}))


@pytest.mark.parametrize("backend", ["admm", "ipm", "ipopt", "nlopt", "ceres"])
def test_solve_qp_equals_the_cli(backend, cli, tmp_path):
    problem, solution = tmp_path / "qp.json", tmp_path / "x.json"
    write_problem(problem)
    # 1e-7: ipopt stops at residuals of 1e-8, "approximate" under a 1e-9 tolerance.
    cli("qp", "--problem", problem, "--backend", backend, "--eps-abs", "1e-7", "--eps-rel",
        "1e-7", "--json", solution)
    theirs = json.loads(solution.read_text())
    ours = trajlab.solve_qp(P, Q, A, L, U, backend=backend, eps_abs=1e-7, eps_rel=1e-7)
    assert ours["status"] == theirs["status"] == "success"
    assert ours["x"].tolist() == theirs["x"]
    assert ours["y"].tolist() == theirs["y"]
    assert ours["x"] == pytest.approx([0.3, 0.7], abs=1e-5)
    assert ours["residuals"]["primal"] <= 1e-6


def test_every_registered_backend_is_reachable():
    assert {"admm", "ipm", "kkt", "ipopt", "nlopt", "ceres"} <= set(trajlab.qp_backend_types())
    equality_only = trajlab.solve_qp(P, Q, A[:1], L[:1], U[:1], backend="kkt")
    # On x₀ + x₁ = 1 alone the optimum is x₀ = 1/4 (2x₀² − x₀ + 2 minimal).
    assert equality_only["x"] == pytest.approx([0.25, 0.75], abs=1e-9)


def test_solve_qp_bad_input_raises():
    with pytest.raises(ValueError, match="l"):
        trajlab.solve_qp(P, Q, A, L[:2], U)
    with pytest.raises(trajlab.ConfigError, match="unknown QP backend|nosuch"):
        trajlab.solve_qp(P, Q, A, L, U, backend="nosuch")
    with pytest.raises(trajlab.ConfigError, match="eps_abs"):
        trajlab.solve_qp(P, Q, A, L, U, eps_abs=-1.0)


def test_allocate_time_uniform_by_hand():
    # uniform: every segment at v_max (docs/time_allocation.md): 3 m and 4 m at 0.5 m/s.
    points = np.array([[0.0, 0.0], [3.0, 0.0], [3.0, 4.0]])
    result = trajlab.allocate_time(points, v_max=0.5, a_max=1.0, type="uniform")
    assert result["segment_lengths"] == [3.0, 4.0]
    assert result["durations"] == pytest.approx([6.0, 8.0], rel=1e-12)
    with pytest.raises(ValueError):
        trajlab.allocate_time(points[:1], v_max=0.5, a_max=1.0)


def test_search_finds_the_straight_path():
    grid = trajlab.GridMap(np.zeros((5, 10), dtype=np.uint8), 0.1)
    result = trajlab.search(grid, (0, 2), (9, 2), type="astar", connectivity=4)
    assert result["status"] == "success"
    assert result["cells"].tolist() == [[x, 2] for x in range(10)]
    assert result["length"] == pytest.approx(0.9)
