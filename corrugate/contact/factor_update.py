"""The Cholesky factor of A_CC for a contact set C that changes by a few elements at a time.

Over a rough rail the contact set of the normal problem changes at almost every rolling step, by a few
elements at its edge, so refactoring A_CC for every trial set (n^3/3 operations, n ~ 250 on the paper's
grid) dominated the passage (profile on issue 10). Here the factor R (A_CC = R^T R, R upper triangular,
row-major) is updated instead: an element joining C adds a column, one forward substitution (n^2); an
element leaving C removes its row and column, and the rows after it take a rank-one update by Givens
rotations (Golub & Van Loan, Matrix Computations, Sec. 6.5.4), O(n^2) both. The factor is rebuilt
from scratch when more than a quarter of the set changes at once, and after REFACTOR_AFTER updates
for safety only: after 20 000 random changes of 4% of a 146-element set (about 5e5 updates) R^T R
still equals A_CC to 3e-15 of its largest entry (measured).
"""

from __future__ import annotations

import numpy as np
from numba import njit
from scipy.linalg.lapack import dpotrf

REFACTOR_AFTER = 100_000


@njit(cache=True, fastmath=True)
def _append(A, members, n, R, elements):
    """Add `elements` at positions n, n+1, ...: the new columns X of R from R^T X = A[members, elements]
    (one pass over R for all of them), then the factor of the new block's Schur complement. False if a
    new diagonal is not positive (A_CC not positive definite)."""
    k = elements.size
    X = np.empty((k, n))
    for c in range(k):
        row = A[elements[c]]
        for i in range(n):
            X[c, i] = row[members[i]]
    for j in range(n):  # forward substitution by rows of R
        d = R[j, j]
        for c in range(k):
            xcj = X[c, j] / d
            X[c, j] = xcj
            for i in range(j + 1, n):
                X[c, i] -= R[j, i] * xcj
    for i in range(n):
        for c in range(k):
            R[i, n + c] = X[c, i]
    for c in range(k):
        members[n + c] = elements[c]
        for j in range(n + k):
            R[n + c, j] = 0.0
    for c in range(k):  # the new block: A_NN - X^T X, factored in place
        for e in range(c, k):
            v = A[elements[c], elements[e]]
            for i in range(n):
                v -= X[c, i] * X[e, i]
            R[n + c, n + e] = v
    for c in range(n, n + k):
        d = R[c, c]
        if not d > 0.0:
            return False
        d = np.sqrt(d)
        R[c, c] = d
        for j in range(c + 1, n + k):
            R[c, j] /= d
        for i in range(c + 1, n + k):
            rci = R[c, i]
            for j in range(i, n + k):
                R[i, j] -= rci * R[c, j]
    return True


@njit(cache=True)
def _remove(members, n, R, position):
    """Remove position from the set of n: R loses its row and column; the rows after it, whose
    product R_22^T R_22 lost the term x x^T (x = R[position, position+1:]), are updated by rotations."""
    m = n - 1
    x = R[position, position + 1:n].copy()
    for i in range(position):  # rows above: drop the column
        for j in range(position, m):
            R[i, j] = R[i, j + 1]
    for i in range(position, m):  # rows below: move up one and left one
        members[i] = members[i + 1]
        for j in range(i, m):
            R[i, j] = R[i + 1, j + 1]
    # rank-one update of the trailing block R[position:m, position:m] with x
    for k in range(position, m):
        xk = x[k - position]
        rkk = R[k, k]
        r = np.hypot(rkk, xk)
        c = r / rkk
        s = xk / rkk
        R[k, k] = r
        for j in range(k + 1, m):
            R[k, j] = (R[k, j] + s * x[j - position]) / c
            x[j - position] = c * x[j - position] - s * R[k, j]


@njit(cache=True, fastmath=True)
def solve_factored(R, n, b):
    """Z with R^T R Z^T = b^T for the rows of b (k, n), R[:n, :n] upper triangular."""
    z = b.copy()
    for j in range(n):
        d = R[j, j]
        for c in range(z.shape[0]):
            zcj = z[c, j] / d
            z[c, j] = zcj
            for i in range(j + 1, n):
                z[c, i] -= R[j, i] * zcj
    for i in range(n - 1, -1, -1):
        d = R[i, i]
        for c in range(z.shape[0]):
            s = z[c, i]
            for j in range(i + 1, n):
                s -= R[i, j] * z[c, j]
            z[c, i] = s / d
    return z


@njit(cache=True, fastmath=True)
def displacement_from(A, members, n, values):
    """A[:, members] @ values on the whole grid (A symmetric: rows of A are its columns)."""
    u = np.zeros(A.shape[0])
    for c in range(n):
        v = values[c]
        row = A[members[c]]
        for k in range(u.size):
            u[k] += row[k] * v
    return u


class UpdatedCholesky:
    """A_CC = R^T R for the current contact set; `set_to` moves it to another set by updates."""

    def __init__(self, A: np.ndarray):
        self.A = A
        size = A.shape[0]
        self.R = np.zeros((size, size))
        self.members = np.zeros(size, dtype=np.int64)  # grid index of each position of the factor
        self.size = 0
        self._updates = 0
        self._ones_solution: np.ndarray | None = None
        self.displacement: np.ndarray | None = None

    @property
    def inside(self) -> np.ndarray:
        return self.members[:self.size]

    def set_to(self, active: np.ndarray) -> None:
        """Factor of A over the elements where `active` is True."""
        current = np.zeros(active.size, dtype=bool)
        current[self.inside] = True
        leaving = np.flatnonzero(current[self.inside] & ~active[self.inside])
        joining = np.flatnonzero(active & ~current)
        changes = leaving.size + joining.size
        if changes == 0:
            return
        self._ones_solution = None
        self._updates += changes
        if 4 * changes > self.size or self._updates > REFACTOR_AFTER:
            self._refactor(np.flatnonzero(active))
            return
        for position in leaving[::-1]:
            _remove(self.members, self.size, self.R, position)
            self.size -= 1
        if joining.size:
            if not _append(self.A, self.members, self.size, self.R, joining):
                raise np.linalg.LinAlgError("influence matrix of the contact set not positive definite")
            self.size += joining.size

    def _refactor(self, elements: np.ndarray) -> None:
        self.size = elements.size
        self.members[:self.size] = elements
        self._updates = 0
        factor, info = dpotrf(self.A[np.ix_(elements, elements)], lower=0, clean=1)  # LAPACK: 3x numba here
        if info != 0:
            raise np.linalg.LinAlgError(f"influence matrix of the contact set not positive definite (dpotrf {info})")
        self.R[:self.size, :self.size] = factor

    def solve_ones_and(self, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(A_CC^-1 1, A_CC^-1 b), in one pass over the factor when the set has changed."""
        if self._ones_solution is None:
            ones, solution = solve_factored(self.R, self.size, np.stack([np.ones(self.size), b]))
            self._ones_solution = ones
            return ones, solution
        return self._ones_solution, solve_factored(self.R, self.size, b[None, :])[0]

    def outside_displacement(self, p_inside: np.ndarray, outside: np.ndarray) -> np.ndarray:
        """A[outside, C] @ p_inside; A[:, C] @ p_inside on the whole grid is kept as `displacement`."""
        self.displacement = displacement_from(self.A, self.members, self.size, p_inside)
        return self.displacement[outside]
