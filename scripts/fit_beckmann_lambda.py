#!/usr/bin/env python3
"""The rational fit behind beckmann_lambda (kernels/lobes/beckmann.h), reproducible.

Beckmann's exact Smith Λ (Walter 2007, eq. 27) is Λ(a) = exp(−a²) K(a) / (2a), with
K(a) = 1/√π − a erfcx(a) and erfcx(a) = exp(a²) erfc(a). K falls smoothly from 1/√π at a = 0 to
0 as 1/(2√π a²), so a rational function of type (m, m + 2) follows it over the whole range.
This fits K on [0, A] in relative error (Sanathanan-Koerner iteration with Lawson weights on
4,000 Chebyshev nodes, mpmath at 40 digits for K), prints the float coefficients of P and of
2Q (the 2 of 2a folded in), and measures Λ and G1 = 1/(1 + Λ) as float32 evaluates them
(Horner, numpy float32) against mpmath on 300,002 points of (0, A], where Λ is normal.
Needs mpmath and numpy:  python3 scripts/fit_beckmann_lambda.py [m] [A]   (defaults 4 10)
"""
import sys

import mpmath as mp
import numpy as np

mp.mp.dps = 40
m = int(sys.argv[1]) if len(sys.argv) > 1 else 4
A = float(sys.argv[2]) if len(sys.argv) > 2 else 10.0
n = m + 2


def K(a):
    a = mp.mpf(a)
    return 1 / mp.sqrt(mp.pi) - a * mp.erfc(a) * mp.exp(a * a)


def lam(a):
    a = mp.mpf(a)
    return (mp.exp(-a * a) / (a * mp.sqrt(mp.pi)) - mp.erfc(a)) / 2


N = 4000
xs = A * (1 - np.cos(np.pi * (np.arange(N) + 0.5) / N)) / 2
ks = np.array([float(K(x)) for x in xs])
w = np.ones(N)
q = np.ones(n + 1)
best = None
for _ in range(60):
    qv = np.polyval(q[::-1], xs)
    scale = w / (ks * qv)
    vp = np.vander(xs, m + 1, increasing=True)
    vq = np.vander(xs, n + 1, increasing=True)[:, 1:]
    sol = np.linalg.lstsq(np.hstack([vp * scale[:, None], -(vq * (ks * scale)[:, None])]), ks * scale, rcond=None)[0]
    p, q = sol[: m + 1], np.concatenate([[1.0], sol[m + 1 :]])
    err = (np.polyval(p[::-1], xs) / np.polyval(q[::-1], xs) - ks) / ks
    if best is None or np.max(np.abs(err)) < best[0]:
        best = (np.max(np.abs(err)), p.copy(), q.copy())
    w = w * np.sqrt(np.abs(err))
    w /= w.max()
e, p, q = best
pf = p.astype(np.float32)
qf = (2 * q).astype(np.float32)
print(f"K on [0, {A}], type ({m}, {n}): max relative error {e:.2e} in double")
print("P:", ", ".join(f"{c:.9g}" for c in pf))
print("2Q:", ", ".join(f"{c:.9g}" for c in qf))


def horner(c, x):
    r = np.float32(c[-1])
    for k in range(len(c) - 2, -1, -1):
        r = np.float32(r * x + np.float32(c[k]))
    return r


worst_l = worst_g = 0.0
for x in np.concatenate([np.geomspace(1e-6, 1, 100001), np.linspace(1, A, 200001)]):
    a = np.float32(x)
    ak = min(a, np.float32(A))
    hi = np.float32(a * a)
    lo = np.float32(float(a) * float(a) - float(hi))  # exact, as fma(a, a, -hi)
    e = np.exp(-hi, dtype=np.float32)
    r = np.float32(horner(pf, ak) / np.float32(a * horner(qf, ak)))
    lf = np.float32(np.float32(e - e * lo) * r)
    lt = lam(float(a))
    if lt < 2**-126:
        break
    gt = 1 / (1 + lt)
    gf = np.float32(1) / (np.float32(1) + lf)
    worst_l = max(worst_l, float(abs((lf - lt) / lt)))
    worst_g = max(worst_g, float(abs((gf - gt) / gt)))
print(f"float32: Λ max relative error {worst_l / 2**-24:.2f} ulp, G1 {worst_g / 2**-24:.2f} ulp, where Λ is normal")
