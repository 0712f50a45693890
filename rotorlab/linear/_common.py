"""Shared pieces of the linear analyses: argument checks, the state-space eigen-solution,
whirl classification and DOF look-up."""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla

from .. import _validate as v
from ..rotor.elements import NODE_DOFS
from ..rotor.model import Rotor


def check_rotor(rotor) -> Rotor:
    """The argument ``rotor``, checked to be a :class:`~rotorlab.rotor.model.Rotor`.

    Parameters
    ----------
    rotor : Rotor
        The rotor to analyse.

    Returns
    -------
    Rotor
        ``rotor`` itself.

    Raises
    ------
    TypeError
        If ``rotor`` is not a Rotor.
    """
    if not isinstance(rotor, Rotor):
        raise TypeError(f"rotor must be a rotorlab Rotor, got {type(rotor).__name__}")
    return rotor


def check_free_dofs(rotor: Rotor) -> None:
    """Refuse a rotor whose joints fix every degree of freedom: it has nothing to move.

    Parameters
    ----------
    rotor : Rotor
        The rotor to analyse.

    Raises
    ------
    ValueError
        If no DOF is left free by the joints.
    """
    if rotor.assembled.free.size == 0:
        raise ValueError(f"rotor: its joints fix all {rotor.assembled.M.shape[0]} degrees of "
                         "freedom, so it has no free degree of freedom to analyse (no modes, "
                         "no response); remove a joint or use spherical joints")


def solve_dynamic(matrix, rhs, name: str, value, unit: str):
    """Solve the dynamic-stiffness system ``matrix @ x = rhs``.

    A singular system (an undamped resonance, or the rigid-body modes of an unsupported rotor
    at zero frequency) is a ValueError naming the argument ``name`` = ``value`` that put it
    there.

    Parameters
    ----------
    matrix : ndarray
        (n, n) dynamic stiffness, complex, SI.
    rhs : ndarray
        (n,) or (n, k) right-hand side.
    name : str
        Name of the argument that set the frequency or speed (for the message).
    value : float
        Its value (for the message).
    unit : str
        Its unit (for the message).

    Returns
    -------
    ndarray
        The solution, shaped like ``rhs``.

    Raises
    ------
    ValueError
        If the system is singular or the solution not finite.
    """
    try:
        with np.errstate(all="ignore"):
            out = np.linalg.solve(matrix, rhs)
    except np.linalg.LinAlgError:
        out = None
    if out is None or not np.all(np.isfinite(out)):
        raise ValueError(
            f"{name}={value:.6g} {unit}: the dynamic stiffness is singular there (an undamped "
            "natural frequency, or a rigid-body mode of a rotor its supports leave free at "
            "zero frequency), so the response is unbounded; step around it, add damping or "
            "supports")
    return out


def check_speed(speed) -> float:
    """A rotational speed, checked.

    Parameters
    ----------
    speed : float
        Speed, rad/s: finite, 0 or in [1e-23, 1e7] (at most MAX_SPEED).

    Returns
    -------
    float
        ``speed`` as a float.

    Raises
    ------
    TypeError, ValueError
        If ``speed`` is not a real number in that range.
    """
    return v.speed("speed", speed)


def check_speeds(speeds) -> np.ndarray:
    """A 1-D array of speeds, checked.

    Parameters
    ----------
    speeds : array_like
        Speeds, rad/s: non-empty, 1-D, finite, in [0, 1e7], strictly increasing.

    Returns
    -------
    ndarray
        ``speeds`` as a float array.

    Raises
    ------
    TypeError, ValueError
        If ``speeds`` is not such an array.
    """
    s = v.real_array("speeds", speeds, "rad/s")
    if s.ndim != 1 or s.size == 0:
        raise ValueError(f"speeds must be a non-empty 1-D array, got shape {s.shape}")
    if np.any(s < 0.0):
        raise ValueError(f"speeds contains {s[s < 0][0]:.6g} rad/s: speeds must be >= 0")
    if np.any(s > v.MAX_SPEED):
        raise ValueError(f"speeds contains {s[s > v.MAX_SPEED][0]:.6g} rad/s: speeds must be "
                         f"at most {v.MAX_SPEED:g} rad/s")
    if s.size > 1 and np.any(np.diff(s) <= 0.0):
        i = int(np.argmax(np.diff(s) <= 0.0))
        raise ValueError(
            f"speeds must be strictly increasing: speeds[{i}]={s[i]:.6g} is followed by "
            f"speeds[{i + 1}]={s[i + 1]:.6g} rad/s"
        )
    return s


def dof_index(rotor: Rotor, dof) -> int:
    """Global DOF index from an int or a (node, name) pair.

    Parameters
    ----------
    rotor : Rotor
        The rotor.
    dof : int or (int, str)
        A global index in [0, n_dofs − 1], or (node, name) with node in [0, n_nodes − 1] and
        name one of "u_x", "u_y", "phi_x", "phi_y".

    Returns
    -------
    int
        Index into the rotor's full (assembled) DOFs.

    Raises
    ------
    TypeError, ValueError
        If ``dof`` is neither form or out of range.
    """
    n = rotor.assembled.M.shape[0]
    if isinstance(dof, tuple):
        if len(dof) != 2:
            raise ValueError(f"dof={dof!r}: give a global index or (node, name), name one of "
                             f"{', '.join(NODE_DOFS)}")
        node, name = dof
        v.integer("node", node, 0, rotor.n_nodes - 1)
        v.choice("dof name", name, NODE_DOFS)
        return 4 * node + NODE_DOFS.index(name)
    return v.integer("dof", dof, 0, n - 1)


def _gyroscopic_eig(M, K, G):
    """M q̈ + G q̇ + K q = 0 with M, K symmetric positive definite and G skew: with
    M = RRᵀ, K̃ = R⁻¹KR⁻ᵀ = LLᵀ and y = [Lᵀp; ṗ] (q = R⁻ᵀp) the state matrix
    [[0, Lᵀ], [−L, −R⁻¹GR⁻ᵀ]] is real skew-symmetric, so −i times it is Hermitian and the
    eigenvalues λ = iω are found by ``eigh`` (Meirovitch's form; several times faster than a
    general eigen-solution). Raises LinAlgError if M or K is not positive definite."""
    n = M.shape[0]
    if _is_modal_basis(M, K):
        # mass-normalised modal coordinates (the reduced basis of campbell): R = I and
        # L = diag(ω), so the factorisations are skipped (half the cost of a Campbell speed)
        omega = np.sqrt(np.diag(K))
        a = np.zeros((2 * n, 2 * n))
        a[:n, n:] = np.diag(omega)
        a[n:, :n] = -np.diag(omega)
        a[n:, n:] = -G
        w, y = sla.eigh(-1j * a, check_finite=False, driver="evd")
        keep = w > 0.0
        return 1j * w[keep], y[:n, keep] / omega[:, None]
    R = sla.cholesky(M, lower=True)
    k_t = sla.solve_triangular(R, sla.solve_triangular(R, K, lower=True).T, lower=True)
    g_t = sla.solve_triangular(R, sla.solve_triangular(R, G, lower=True).T, lower=True).T
    L = sla.cholesky(0.5 * (k_t + k_t.T), lower=True)
    a = np.block([[np.zeros((n, n)), L.T], [-L, -g_t]])
    # the divide-and-conquer driver is about 3x faster than the default here
    w, y = sla.eigh(-1j * a, check_finite=False, driver="evd")
    keep = w > 0.0
    w, y = w[keep], y[:, keep]
    p = sla.solve_triangular(L.T, y[:n], lower=False)
    q = sla.solve_triangular(R.T, p, lower=False)
    return 1j * w, q


def _is_modal_basis(M, K) -> bool:
    """M = I and K diagonal with positive entries, to rounding (1e-12 of the largest entry:
    a projection on mass-normalised modes leaves ~1e-15)."""
    n = M.shape[0]
    k_diag = np.diag(K)
    if k_diag.min(initial=1.0) <= 0.0:
        return False
    eye = np.eye(n)
    return (np.abs(M - eye).max(initial=0.0) <= 1e-12
            and np.abs(K - np.diag(k_diag)).max(initial=0.0) <= 1e-12 * k_diag.max())


def state_space_eig(M, K, C):
    """Eigen-solution of M q̈ + C q̇ + K q = 0.

    The eigenvalues with positive imaginary part (one of each conjugate pair), sorted by |λ|.
    Without dissipation (C skew-symmetric, i.e. gyroscopic only) and with K positive definite
    the Hermitian form of ``_gyroscopic_eig`` (Meirovitch's) is used; otherwise the first-order
    form, or the generalised problem when M is singular (a massless DOF).

    Parameters
    ----------
    M, K, C : ndarray
        (n, n) mass, stiffness and velocity (damping + Ω·gyroscopic) matrices, SI.

    Returns
    -------
    lam : ndarray
        Complex eigenvalues λ, rad/s (ω = Im λ), sorted by |λ|.
    vec : ndarray
        (n, n_modes) displacement part of the eigenvectors.
    """
    n = M.shape[0]
    # "no dissipation" and "K symmetric" up to rounding (projected matrices are not exact)
    scale_c = np.abs(C).max(initial=0.0)
    scale_k = np.abs(K).max(initial=0.0)
    undamped = np.abs(C + C.T).max(initial=0.0) <= 1e-12 * scale_c
    k_symmetric = np.abs(K - K.T).max(initial=0.0) <= 1e-12 * scale_k
    if undamped and k_symmetric:
        try:
            lam, vec = _gyroscopic_eig(M, 0.5 * (K + K.T), 0.5 * (C - C.T))
            order = np.argsort(np.abs(lam))
            return lam[order], vec[:, order]
        except sla.LinAlgError:  # rigid-body modes (K singular): the general solution below
            pass
    try:
        factor = sla.cho_factor(M)
        minv_k = sla.cho_solve(factor, K)
        minv_c = sla.cho_solve(factor, C)
        a = np.block([[np.zeros((n, n)), np.eye(n)], [-minv_k, -minv_c]])
        lam, vec = sla.eig(a, check_finite=False)
    except sla.LinAlgError:  # a massless DOF: fall back to the generalised problem
        a = np.block([[np.zeros((n, n)), np.eye(n)], [-K, -C]])
        b = np.block([[np.eye(n), np.zeros((n, n))], [np.zeros((n, n)), M]])
        lam, vec = sla.eig(a, b, check_finite=False)
        keep = np.isfinite(lam)
        lam, vec = lam[keep], vec[:, keep]
    keep = lam.imag > 0.0
    lam, vec = lam[keep], vec[:n, keep]
    order = np.argsort(np.abs(lam))
    return lam[order], vec[:, order]


#: Eigenvalues closer than this, relative to |λ|, form one degenerate cluster. Exact
#: degeneracies (an axisymmetric rotor's x/y pairs) come out of LAPACK split by 1e-12 to 1e-10
#: relative, in an order and a basis that depend on the BLAS kernel; a physical split this
#: small is far below anything a model or a measurement resolves.
DEGENERATE_RTOL = 1e-7
#: Two members of a cluster whose gyroscopic slopes dω/dΩ differ by less than this are
#: split by direction instead (dimensionless; a rotor whose mode tilts nothing, such as a
#: disc at mid-span, has slope 0 for both members).
SLOPE_TOL = 1e-6


def canonical_degenerate_modes(lam, vec, M, G, x_map):
    """A basis and an order for every degenerate cluster that depend on the physics only.

    Not on the CPU or the BLAS kernel. The rule, applied to each cluster of ``lam`` (sorted by
    |λ|; |λ_i − λ_j| ≤ DEGENERATE_RTOL·|λ|):

    1. The cluster's modes are M-orthonormalised and rotated to diagonalise the Hermitian
       matrix i·VᴴGV, whose eigenvalues are 2·dω/dΩ, the first-order slopes of the
       frequencies with speed Ω. So at rest each pair is the limit of the modes at the
       lowest positive speed (circular whirl), ordered by slope: backward below forward,
       as they are ordered as soon as the rotor turns.
    2. Members whose slopes tie (no gyroscopic splitting) are rotated to diagonalise the
       energy of their x translations ``x_map @ v`` and ordered x (horizontal) first.
    3. Each vector's phase is fixed by its largest entry being real and positive.

    Eigenvalues keep their sorted order; within a cluster they agree to DEGENERATE_RTOL, so
    the vectors are not re-associated.

    Parameters
    ----------
    lam : ndarray
        Eigenvalues, sorted by |λ|.
    vec : ndarray
        Displacement vectors (columns) in the coordinates of ``M`` and ``G``.
    M : ndarray
        Mass matrix in those coordinates.
    G : ndarray
        Gyroscopic matrix in those coordinates.
    x_map : ndarray
        Maps the vectors to the x translations of the shaft nodes (see
        :func:`x_translation_map`).

    Returns
    -------
    lam : ndarray
        ``lam`` unchanged.
    vec : ndarray
        The vectors, each cluster's replaced by its canonical basis (a copy when changed).
    """
    n = lam.size
    if n < 2:
        return lam, vec
    mag = np.abs(lam)
    close = np.abs(np.diff(lam)) <= DEGENERATE_RTOL * np.maximum(mag[1:], 1e-300)
    if not np.any(close):
        return lam, vec
    vec = np.array(vec, dtype=complex, copy=True)
    start = 0
    for i in range(1, n + 1):
        if i < n and close[i - 1]:
            continue
        if i - start > 1:
            vec[:, start:i] = _canonical_cluster(vec[:, start:i], M, G, x_map)
        start = i
    return lam, vec


def _canonical_cluster(V, M, G, x_map):
    gram = V.conj().T @ M @ V
    try:
        chol = np.linalg.cholesky(0.5 * (gram + gram.conj().T))
    except np.linalg.LinAlgError:  # linearly dependent members: leave the cluster as it is
        return V
    V = np.linalg.solve(chol.conj(), V.T).T  # V L⁻ᴴ: M-orthonormal columns
    slope = 1j * (V.conj().T @ G @ V)
    mu, R = np.linalg.eigh(0.5 * (slope + slope.conj().T))
    V = V @ R
    start = 0
    for i in range(1, mu.size + 1):
        if i < mu.size and mu[i] - mu[i - 1] <= 2.0 * SLOPE_TOL:
            continue
        if i - start > 1:
            X = x_map @ V[:, start:i]
            energy = X.conj().T @ X
            _, Rx = np.linalg.eigh(0.5 * (energy + energy.conj().T))
            V[:, start:i] = V[:, start:i] @ Rx[:, ::-1]  # most horizontal first
        start = i
    big = np.argmax(np.abs(V) >= (1.0 - 1e-9) * np.abs(V).max(axis=0), axis=0)
    phase = V[big, np.arange(V.shape[1])]
    return V * (np.abs(phase) / np.where(np.abs(phase) > 0, phase, 1.0))


def x_translation_map(rotor: Rotor, basis=None) -> np.ndarray:
    """Rows of the free-DOF space (or of ``basis`` on it) that are x translations u_x.

    Parameters
    ----------
    rotor : Rotor
        The rotor.
    basis : ndarray, optional
        (n_free, m) reduced basis on the free DOFs; default None (the identity).

    Returns
    -------
    ndarray
        (n_ux, n_free) selection matrix, or the (n_ux, m) rows of ``basis``.
    """
    free = rotor.assembled.free
    rows = np.flatnonzero(free % 4 == NODE_DOFS.index("u_x"))
    if basis is None:
        return np.eye(free.size)[rows]
    return basis[rows]


def rotor_rigid_body_filter(rotor: Rotor) -> tuple[int, float]:
    """:func:`rigid_body_filter` of the rotor's free-DOF matrices, cached on the rotor.

    Parameters
    ----------
    rotor : Rotor
        The rotor.

    Returns
    -------
    (r, threshold) : tuple of (int, float)
        As :func:`rigid_body_filter`.
    """
    cache = rotor.__dict__.setdefault("_analysis_cache", {})
    if "rigid" not in cache:
        M, K, _, _ = rotor.assembled.reduced()
        cache["rigid"] = rigid_body_filter(M, K)
    return cache["rigid"]


def rigid_body_filter(M, K) -> tuple[int, float]:
    """Number of rigid-body motions and the |λ| below which an eigenvalue belongs to them.

    r rigid-body motions are the null space of K, counted from its own eigenvalues: K's null
    space is exact to rounding, ~1e-16 of its largest eigenvalue, while the softest real
    spring in a rotor model sits many decades above that. The threshold is 1 % of the lowest
    flexible natural frequency at rest: zero eigenvalues come out of a dense eigen-solution
    only to about √ε·ω_max, so they must be cut with a threshold, and the threshold must stay
    far below any flexible mode.

    Parameters
    ----------
    M, K : ndarray
        (n, n) mass and stiffness matrices, SI.

    Returns
    -------
    (r, threshold) : tuple of (int, float)
        r rigid-body motions and the threshold, rad/s; threshold is 0 when r = 0 (nothing is
        dropped), inf when every motion is rigid.
    """
    ks = 0.5 * (K + K.T)
    try:  # the common case, a supported rotor: K clearly positive definite
        pivots = np.diag(sla.cholesky(ks, check_finite=False)) ** 2
        if pivots.min() > 1e-10 * pivots.max():
            return 0, 0.0
    except sla.LinAlgError:
        pass  # singular or indefinite: count the null space below
    k_eigs = np.linalg.eigvalsh(ks)
    r = int(np.count_nonzero(k_eigs < 1e-12 * max(abs(k_eigs).max(), 1e-300)))
    if r == 0:
        return 0, 0.0
    w2 = sla.eigh(ks, M, eigvals_only=True)
    flexible = w2[r:]
    return r, 0.01 * float(np.sqrt(flexible[0])) if flexible.size else np.inf


def whirl_direction(shapes: np.ndarray, n_nodes: int, tol: float = 1e-6) -> list[str]:
    """Whirl direction of each mode shape, from the sense of the orbit at every node that moves.

    With x = Re(X e^{iωt}), y = Re(Y e^{iωt}), the orbit turns in the sense of the spin (+z)
    when Im(X Ȳ) > 0. Nodes moving less than 1e-4 of the most moving one (in |X|² + |Y|²)
    are ignored.

    Parameters
    ----------
    shapes : ndarray
        (n_dofs, n_modes) complex mode shapes on the full DOFs.
    n_nodes : int
        Number of shaft nodes (the first 4·n_nodes DOFs).
    tol : float, optional
        Smallest normalised Im(X Ȳ)/(|X|² + |Y|²) counted as a sense; default 1e-6.

    Returns
    -------
    list of str
        'forward', 'backward', 'mixed' or 'planar' for each column of ``shapes``.
    """
    x = shapes[0 : 4 * n_nodes : 4]
    y = shapes[1 : 4 * n_nodes : 4]
    amp = np.abs(x) ** 2 + np.abs(y) ** 2
    sense = np.imag(x * np.conj(y)) / np.where(amp > 0, amp, 1.0)
    out = []
    for j in range(shapes.shape[1]):
        moving = amp[:, j] > 1e-4 * amp[:, j].max() if amp[:, j].max() > 0 else amp[:, j] > 0
        s = sense[moving, j]
        fw, bw = np.any(s > tol), np.any(s < -tol)
        out.append("mixed" if fw and bw else "forward" if fw else "backward" if bw else "planar")
    return out


def expand(rotor: Rotor, reduced_vectors: np.ndarray) -> np.ndarray:
    """Vectors on the free DOFs -> vectors on all DOFs (zeros at constraints).

    Parameters
    ----------
    rotor : Rotor
        The rotor.
    reduced_vectors : ndarray
        (n_free, ...) vectors on the free DOFs.

    Returns
    -------
    ndarray
        (n_dofs, ...) the same vectors on all DOFs, same dtype.
    """
    asm = rotor.assembled
    full = np.zeros((asm.M.shape[0],) + reduced_vectors.shape[1:], dtype=reduced_vectors.dtype)
    full[asm.free] = reduced_vectors
    return full
