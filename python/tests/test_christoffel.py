"""The index order of the Christoffel tensor: c[i, j, k] = c_ijk, C_kj = sum_i c_ijk qd_i,
c_ijk = 1/2 (dM_kj/dq_i + dM_ki/dq_j - dM_ij/dq_k), with dM[k, i, j] = dM_ij/dq_k."""
import numpy as np

import eldyn
from conftest import path, states


def test_christoffel_index_order_on_both_paths():
    model = eldyn.load(path("models/iiwa14.urdf"))
    for q, qd, _, _ in states(model.n, count=2):
        dM = eldyn.lagrange.mass_matrix_derivatives(model, q)
        want = 0.5 * (np.einsum("ikj->ijk", dM) + np.einsum("jki->ijk", dM) - dM.transpose(1, 2, 0))
        for c in (eldyn.lagrange.christoffel(model, q), eldyn.recursive.christoffel(model, q)):
            scale = np.abs(want).max()
            assert np.abs(c - want).max() <= 1e-13 * scale
            assert np.abs(c - c.transpose(1, 0, 2)).max() <= 1e-15 * scale  # c_ijk = c_jik
            C = np.einsum("ijk,i->kj", c, qd)  # C_kj = sum_i c_ijk qd_i
            Cr = eldyn.coriolis_matrix(model, q, qd)
            assert np.abs(C - Cr).max() <= 1e-13 * np.abs(Cr).max()
        # dM[k] = dM/dq_k by central differences
        h, k = 1e-6, 2
        e = np.eye(model.n)[k] * h
        fd = (eldyn.crba(model, q + e) - eldyn.crba(model, q - e)) / (2 * h)
        assert np.abs(dM[k] - fd).max() <= 1e-7 * np.abs(fd).max()


def test_christoffel_is_not_symmetric_in_the_last_index():
    model = eldyn.load(path("models/ur5.urdf"))
    c = eldyn.christoffel(model, states(model.n)[0][0])
    assert np.abs(c - c.transpose(0, 2, 1)).max() > 1e-3 * np.abs(c).max()
