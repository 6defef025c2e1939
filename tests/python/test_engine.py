"""The engine: lp / milp on MPS files and on models built from NumPy / SciPy arrays, tsp."""
import itertools

import numpy as np
import pytest
import scipy.sparse as sp

import duet

# A small LP with a known optimum: max 3x + 2y + 4z s.t. x + y + 2z <= 4, 2x + z <= 5,
# x + 3y >= 1 (as a range row 1 <= x + 3y <= 9), 0 <= x, y, z, y <= 3.
TINY_MPS = """NAME          TINY
OBJSENSE
    MAX
ROWS
 N  obj
 L  c1
 L  c2
 G  c3
COLUMNS
    x         obj       3.0        c1        1.0
    x         c2        2.0        c3        1.0
    y         obj       2.0        c1        1.0
    y         c3        3.0
    z         obj       4.0        c1        2.0
    z         c2        1.0
RHS
    rhs       c1        4.0        c2        5.0
    rhs       c3        1.0
RANGES
    rng       c3        8.0
BOUNDS
 UP bnd       y         3.0
ENDATA
"""


def tiny_arrays():
    c = np.array([3.0, 2.0, 4.0])
    A = sp.csr_matrix(np.array([[1.0, 1.0, 2.0], [2.0, 0.0, 1.0], [1.0, 3.0, 0.0]]))
    return dict(c=c, A=A, row_lower=[-np.inf, -np.inf, 1.0], row_upper=[4.0, 5.0, 9.0],
                col_lower=0.0, col_upper=[np.inf, 3.0, np.inf], sense="max")


def test_lp_from_arrays_equals_its_mps_file(tmp_path):
    mps = tmp_path / "tiny.mps"
    mps.write_text(TINY_MPS)
    from_file = duet.lp(mps)
    model = duet.LpModel(**tiny_arrays())
    from_arrays = duet.lp(model)
    assert from_file.status == from_arrays.status == "optimal"
    assert from_arrays.objective == pytest.approx(from_file.objective, rel=1e-12)
    np.testing.assert_allclose(from_arrays.x, from_file.x, atol=1e-9)
    # The file's model read back has the same arrays.
    read = duet.read_mps(mps)
    assert read.sense == "max" and read.num_rows == 3 and read.num_cols == 3
    np.testing.assert_array_equal(read.A.toarray(), tiny_arrays()["A"].toarray())
    np.testing.assert_array_equal(read.row_lower, [-np.inf, -np.inf, 1.0])
    # Optimality: primal feasible, and strong duality b^T y + bound terms = c^T x.
    x, y, d = from_arrays.x, from_arrays.duals, from_arrays.reduced_costs
    A = tiny_arrays()["A"].toarray()
    assert np.all(A @ x <= np.array([4, 5, 9]) + 1e-9) and A[2] @ x >= 1 - 1e-9
    np.testing.assert_allclose(d, model.c - A.T @ y, atol=1e-9)
    assert from_arrays.objective == pytest.approx(model.c @ x)


def test_dense_and_sparse_matrices_give_the_same_model():
    args = tiny_arrays()
    dense = duet.LpModel(**{**args, "A": args["A"].toarray()})
    coo = duet.LpModel(**{**args, "A": sp.coo_matrix(args["A"])})
    assert (dense.A != coo.A).nnz == 0
    assert duet.lp(dense).objective == pytest.approx(duet.lp(coo).objective, rel=1e-12)


def test_milp_from_arrays_equals_its_mps_file(data_dir, tmp_path):
    path = data_dir / "miplib" / "egout.mps"
    if not path.exists():
        pytest.skip(f"{path} absent")
    from_file = duet.milp(path)
    m = duet.read_mps(path)
    rebuilt = duet.LpModel(c=m.c, A=m.A, row_lower=m.row_lower, row_upper=m.row_upper, col_lower=m.col_lower,
                           col_upper=m.col_upper, integrality=m.integrality, sense=m.sense, offset=m.offset)
    from_arrays = duet.milp(rebuilt)
    assert from_file.status == from_arrays.status == "optimal"
    assert from_arrays.objective == pytest.approx(from_file.objective, rel=1e-9)
    assert from_arrays.objective == pytest.approx(568.1007, rel=1e-6)  # MIPLIB 3's published optimum
    x = from_arrays.x
    assert np.all(np.abs(x[m.integrality] - np.round(x[m.integrality])) < 1e-6)


def test_milp_of_a_tiny_knapsack_by_enumeration():
    values, weights, cap = np.array([6, 5, 8, 9, 6, 7, 3]), np.array([2, 3, 6, 7, 5, 9, 4]), 15
    model = duet.LpModel(c=values, A=[weights], row_upper=[cap], col_upper=1.0, integrality=True, sense="max")
    result = duet.milp(model)
    best = max(sum(values[list(s)]) for r in range(8) for s in itertools.combinations(range(7), r)
               if sum(weights[list(s)]) <= cap)
    assert result.status == "optimal" and result.objective == pytest.approx(best)
    assert duet.lp(model).objective >= best - 1e-9  # the relaxation bounds it


def test_tsp_equals_brute_force():
    rng = np.random.default_rng(3)
    n = 7
    cost = rng.integers(1, 100, size=(n, n)).astype(float)
    cost[0, 1] = np.inf  # a forbidden arc
    result = duet.tsp(cost)

    def length(t):
        return sum(cost[t[k], t[(k + 1) % n]] for k in range(n))

    best = min(length((0,) + p) for p in itertools.permutations(range(1, n)))
    assert result.status == "optimal" and result.length == pytest.approx(best)
    assert sorted(result.tour) == list(range(n)) and result.tour[0] == 0
    assert length(result.tour) == pytest.approx(result.length)
    assert duet.tsp(cost, start=3).tour[0] == 3


def test_tsp_without_a_tour_is_infeasible():
    cost = np.ones((4, 4))
    cost[:, 0] = np.inf  # node 0 cannot be entered
    result = duet.tsp(cost)
    assert result.status == "infeasible" and result.length is None and result.tour == []
