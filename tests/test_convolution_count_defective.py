"""stability.convolution_unstable_count with a state-space part whose A has no eigenvector basis (a Jordan
block, e.g. controller sections sharing a pole): the root count against the eigenvalues of the same
system assembled as one state matrix (a second method, written here)."""

import numpy as np
import pytest
import timedomain_analytic as ana

from striptheory.timedomain.stability import convolution_unstable_count

M = np.diag([1.0e6, 1.0e6, 1.0e6, 1.0e8, 1.0e9, 1.0e9])
C = np.diag([1.0e5, 1.0e5, 1.0e7, 1.0e8, 1.0e10, 1.0e9])


def _memory(gain, integral):
    """A chain of three integrators of the heave velocity (q, int q, int int q: a nilpotent A, whose
    eigenvector matrix numpy's eig returns exactly singular), force ``-(gain q + integral int q)``."""
    a = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    b = np.zeros((3, 6))
    b[0, 2] = 1.0
    c = np.zeros((6, 3))
    c[2, 0], c[2, 1] = gain, integral
    return a, b, c


@pytest.mark.parametrize("heave_damping", [2.0e5, -2.0e5])
def test_defective_memory_is_counted_like_the_state_matrix(heave_damping):
    damping = np.diag([1e4, 1e4, heave_damping, 1e6, 1e8, 1e8])
    # stable with positive damping (Routh: B (C + gain) > M integral), unstable with negative
    memory = _memory(5.0e4, 1.0e5)
    with pytest.raises(np.linalg.LinAlgError):  # really defective: no eigenvector basis
        np.linalg.solve(np.linalg.eig(memory[0])[1], np.ones(3))
    kernel = np.zeros((4, 6, 6))
    roots, resid = convolution_unstable_count(M, np.zeros((6, 6)), C, damping, kernel, 0.025, memory)
    expected = ana.unstable_eigenvalue_count(M, C, damping, memory, 1e-6)
    assert (expected == 0) == (heave_damping > 0)
    assert resid < 0.25 and roots == expected


def test_shifted_triangular_solve_is_the_resolvent_of_the_schur_form():
    """``C (sI - A)^-1 B`` through the complex Schur form and the vectorised back substitution against a
    fresh dense solve per shift (numpy), on a non-normal A (a cascade of lightly damped second-order
    sections sharing poles, as the wave filters' notches) and on the nilpotent chain above."""
    import scipy.linalg

    from striptheory.timedomain.stability import shifted_triangular_solve

    rng = np.random.default_rng(3)
    n = 12
    a = np.zeros((n, n))
    for k in range(0, n, 2):  # p'' + 2 z w p' + w^2 p = previous output, w = 0.4 for all
        a[k, k + 1] = 1.0
        a[k + 1, k], a[k + 1, k + 1] = -0.16, -0.08
        if k:
            a[k + 1, k - 1] = 1.0
    b = rng.standard_normal((n, 6))
    c = rng.standard_normal((6, n))
    s = 1e-3 + 1j * np.concatenate([[0.0], np.geomspace(1e-3, 50.0, 40)])
    for mat in (a, _memory(1.0, 2.0)[0]):
        m = mat.shape[0]
        bb, cc = b[:m], c[:, :m]
        tri, q = scipy.linalg.schur(mat.astype(complex), output="complex")
        got = np.einsum("ik,wkj->wij", cc @ q, shifted_triangular_solve(tri, q.conj().T @ bb, s))
        ref = np.array([cc @ np.linalg.solve(sk * np.eye(m) - mat, bb) for sk in s])
        assert np.max(np.abs(got - ref)) <= 1e-9 * np.max(np.abs(ref))
