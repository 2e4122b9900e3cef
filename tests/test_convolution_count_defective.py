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
