"""Small dense linear algebra and Newton-type solvers (python3 standard library only)."""

import math


def solve(a, b):
    """Solves the square system a x = b by Gaussian elimination with partial pivoting.

    Returns None if the matrix is (numerically) singular.
    """
    n = len(a)
    m = [list(row) + [b[i]] for i, row in enumerate(a)]
    for col in range(n):
        piv = max(range(col, n), key=lambda r: abs(m[r][col]))
        if abs(m[piv][col]) < 1e-300:
            return None
        m[col], m[piv] = m[piv], m[col]
        p = m[col][col]
        for r in range(col + 1, n):
            f = m[r][col] / p
            if f != 0.0:
                row, prow = m[r], m[col]
                for c in range(col, n + 1):
                    row[c] -= f * prow[c]
    x = [0.0] * n
    for r in range(n - 1, -1, -1):
        s = m[r][n] - sum(m[r][c] * x[c] for c in range(r + 1, n))
        x[r] = s / m[r][r]
    return x


def matmul_t(a, b):
    """a^T b for row-major matrices a (m x n), b (m x k)."""
    n, k = len(a[0]), len(b[0])
    out = [[0.0] * k for _ in range(n)]
    for ra, rb in zip(a, b):
        for i in range(n):
            ai = ra[i]
            if ai != 0.0:
                oi = out[i]
                for j in range(k):
                    oi[j] += ai * rb[j]
    return out


def gauss_newton_step(jac, f):
    """Minimum-norm least-squares step dx with jac dx ~ -f.

    Uses (J^T J) dx = -J^T f when rows >= columns and dx = -J^T (J J^T)^-1 f otherwise,
    with a tiny Tikhonov term so rank-deficient Jacobians (points on positive-dimensional
    solution sets) still give the minimum-norm step.
    """
    m, n = len(jac), len(jac[0])
    if m >= n:
        jtj = matmul_t(jac, jac)
        scale = max(jtj[i][i] for i in range(n)) or 1.0
        for i in range(n):
            jtj[i][i] += 1e-14 * scale
        jtf = [sum(jac[r][i] * f[r] for r in range(m)) for i in range(n)]
        dx = solve(jtj, [-v for v in jtf])
    else:
        jjt = [[sum(a * b for a, b in zip(jac[i], jac[j])) for j in range(m)] for i in range(m)]
        scale = max(jjt[i][i] for i in range(m)) or 1.0
        for i in range(m):
            jjt[i][i] += 1e-14 * scale
        y = solve(jjt, [-v for v in f])
        dx = None if y is None else [sum(jac[r][i] * y[r] for r in range(m)) for i in range(n)]
    return dx


def newton(func, jacf, x0, tol=1e-13, max_iter=60, max_step=None):
    """Gauss-Newton iteration on func(x) = 0; returns (x, |f|_inf) or (None, inf)."""
    x = list(x0)
    for _ in range(max_iter):
        f = func(x)
        nf = max(abs(v) for v in f)
        if not math.isfinite(nf):
            return None, math.inf
        if nf < tol:
            return x, nf
        dx = gauss_newton_step(jacf(x), f)
        if dx is None:
            return None, math.inf
        if max_step is not None:
            nd = math.sqrt(sum(v * v for v in dx))
            if nd > max_step:
                dx = [v * max_step / nd for v in dx]
        x = [a + b for a, b in zip(x, dx)]
    f = func(x)
    nf = max(abs(v) for v in f)
    return (x, nf) if nf < tol * 1e3 else (None, math.inf)


def sym_eigenvalues(a, sweeps=100):
    """Eigenvalues of a symmetric matrix by the cyclic Jacobi method."""
    n = len(a)
    m = [list(r) for r in a]
    for _ in range(sweeps):
        off = sum(m[i][j] ** 2 for i in range(n) for j in range(n) if i != j)
        if off < 1e-30 * max(1.0, sum(m[i][i] ** 2 for i in range(n))):
            break
        for p in range(n - 1):
            for q in range(p + 1, n):
                if abs(m[p][q]) < 1e-300:
                    continue
                theta = (m[q][q] - m[p][p]) / (2 * m[p][q])
                t = (1.0 if theta >= 0 else -1.0) / (abs(theta) + math.sqrt(theta * theta + 1))
                c = 1 / math.sqrt(t * t + 1)
                s = t * c
                for k in range(n):
                    mkp, mkq = m[k][p], m[k][q]
                    m[k][p] = c * mkp - s * mkq
                    m[k][q] = s * mkp + c * mkq
                for k in range(n):
                    mpk, mqk = m[p][k], m[q][k]
                    m[p][k] = c * mpk - s * mqk
                    m[q][k] = s * mpk + c * mqk
    return sorted(m[i][i] for i in range(n))


def singular_values(jac):
    """Singular values of a (row-major) matrix, ascending."""
    if len(jac) < len(jac[0]):  # use the smaller Gram matrix J J^T
        gram = [[sum(a * b for a, b in zip(ri, rj)) for rj in jac] for ri in jac]
    else:
        gram = matmul_t(jac, jac)
    return [math.sqrt(max(v, 0.0)) for v in sym_eigenvalues(gram)]


def numerical_rank(jac, rel_tol=1e-6):
    sv = singular_values(jac)
    top = sv[-1] if sv else 0.0
    return sum(1 for v in sv if v > rel_tol * top), sv


# ---- helpers to run Newton on a parsed CuikSystem -----------------------------------------
def system_functions(system, equalities_only=True, extra=None):
    """(func, jac) over the ordered variables of a CuikSystem.

    extra: list of (var, value) pins appended as equations var - value = 0 (used to pick a
    point of a positive-dimensional solution set).
    """
    names = system.variables
    eqs = [e for e in system.equations if e.cmp == "=" or not equalities_only]
    pins = list(extra or [])
    index = {v: i for i, v in enumerate(names)}

    def func(x):
        pt = dict(zip(names, x))
        return [e.residual(pt) for e in eqs] + [pt[v] - val for v, val in pins]

    def jac(x):
        pt = dict(zip(names, x))
        rows = []
        for e in eqs:
            row = [0.0] * len(names)
            for v, g in e.gradient(pt).items():
                row[index[v]] = g
            rows.append(row)
        for v, _ in pins:
            row = [0.0] * len(names)
            row[index[v]] = 1.0
            rows.append(row)
        return rows

    return func, jac


def refine_point(system, point, pins=None, tol=1e-14):
    """Newton-refines a {var: value} point on the system's equalities (+ optional pins)."""
    func, jac = system_functions(system, extra=pins)
    x, nf = newton(func, jac, [point[v] for v in system.variables], tol=tol)
    if x is None:
        return None
    return dict(zip(system.variables, x))


def jacobian_at(system, point):
    _, jac = system_functions(system)
    return jac([point[v] for v in system.variables])
