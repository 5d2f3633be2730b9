#!/usr/bin/env python3
"""SciPy rows of the work-precision benchmark (`cargo bench -p ode --bench work_precision`).

Usage: work_precision.py REFERENCES.csv OUT.csv [--quick]

Runs SciPy's solve_ivp with RK45 and DOP853 at rtol = atol = 1e-4 .. 1e-12 on
the problems of `work_precision.rs` (same right-hand sides, spans and initial
values), against the reference end states the benchmark wrote to
REFERENCES.csv (one line per problem: name, components). Wall time: best of
repeated runs (at least 3 and until 0.1 s; --quick: 1). Rejected steps are
derived from the evaluation count, nfev = 2 + s (accepted + rejected) with
s = 6 (RK45) and 12 (DOP853). Also prints SciPy's DOP853 at 1e-14 against the
reference. Exits with status 1 and a message if SciPy is missing.
"""
import sys
import time

try:
    import numpy as np
    import scipy
    from scipy.integrate import solve_ivp
except ImportError as e:  # the benchmark reports this line
    print(f"SciPy is not installed here ({e}); pip install scipy", file=sys.stderr)
    sys.exit(1)

MU = 0.012277471
MUP = 1.0 - MU
T_ARENSTORF = 17.0652165601579625588917206249
Y0_ARENSTORF = [0.994, 0.0, 0.0, -2.00158510637908252240537862224]


def arenstorf(t, y):
    x, yy, vx, vy = y
    d1 = ((x + MU) ** 2 + yy ** 2) ** 1.5
    d2 = ((x - MUP) ** 2 + yy ** 2) ** 1.5
    return [vx, vy, x + 2.0 * vy - MUP * (x + MU) / d1 - MU * (x - MUP) / d2,
            yy - 2.0 * vx - MUP * yy / d1 - MU * yy / d2]


MASSES = np.arange(1.0, 8.0)


def pleiades(t, y):
    x, yy = y[0:7], y[7:14]
    dx = x[None, :] - x[:, None]
    dy = yy[None, :] - yy[:, None]
    r2 = dx * dx + dy * dy
    np.fill_diagonal(r2, 1.0)
    w = MASSES[None, :] / (r2 * np.sqrt(r2))
    np.fill_diagonal(w, 0.0)
    return np.concatenate([y[14:28], (w * dx).sum(axis=1), (w * dy).sum(axis=1)])


Y0_PLEIADES = [3.0, 3.0, -1.0, -3.0, 2.0, -2.0, 2.0,
               3.0, -3.0, 2.0, 0.0, 0.0, -4.0, 4.0,
               0.0, 0.0, 0.0, 0.0, 0.0, 1.75, -1.5,
               0.0, 0.0, 0.0, -1.25, 1.0, 0.0, 0.0]


def lorenz(t, y):
    return [10.0 * (y[1] - y[0]), y[0] * (28.0 - y[2]) - y[1], y[0] * y[1] - 8.0 / 3.0 * y[2]]


def vdp(t, y):
    return [y[1], (1.0 - y[0] ** 2) * y[1] - y[0]]


PROBLEMS = {
    "arenstorf": (arenstorf, Y0_ARENSTORF, T_ARENSTORF),
    "pleiades": (pleiades, Y0_PLEIADES, 3.0),
    "lorenz": (lorenz, [-8.0, 8.0, 27.0], 2.0),
    "vdp": (vdp, [2.0, 0.0], 20.0),
}
STAGES = {"RK45": 6, "DOP853": 12}


def best_of(quick, run):
    best, total, n = float("inf"), 0.0, 0
    while True:
        t0 = time.perf_counter()
        out = run()
        dt = time.perf_counter() - t0
        best, total, n = min(best, dt), total + dt, n + 1
        if quick or (n >= 3 and total >= 0.1) or n >= 200:
            return best, out


def main():
    refs_path, out_path = sys.argv[1], sys.argv[2]
    quick = "--quick" in sys.argv[3:]
    refs = {}
    for line in open(refs_path):
        f = line.strip().split(",")
        refs[f[0]] = np.array([float(v) for v in f[1:]])
    rows = []
    for name, (fun, y0, t_end) in PROBLEMS.items():
        ref = refs[name]
        acc = solve_ivp(fun, (0.0, t_end), y0, method="DOP853", rtol=1e-14, atol=1e-14)
        print(f"scipy DOP853 at 1e-14 on {name}: |y - reference| = "
              f"{np.max(np.abs(acc.y[:, -1] - ref)):.2e}", file=sys.stderr)
        for k in range(4, 13):
            tol = 10.0 ** -k
            for method in ("DOP853", "RK45"):
                wall, sol = best_of(quick, lambda: solve_ivp(
                    fun, (0.0, t_end), y0, method=method, rtol=tol, atol=tol))
                if not sol.success:
                    print(f"{name} {method} {tol}: {sol.message}", file=sys.stderr)
                    continue
                err = float(np.max(np.abs(sol.y[:, -1] - ref)))
                accepted = len(sol.t) - 1
                rejected = (sol.nfev - 2) // STAGES[method] - accepted
                rows.append(f"{name},scipy {method},{tol!r},{err!r},{sol.nfev},{accepted},"
                            f"{rejected},{wall!r}")
    with open(out_path, "w") as f:
        f.write(f"# scipy {scipy.__version__}, numpy {np.__version__}, python "
                f"{sys.version.split()[0]}\n")
        f.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
