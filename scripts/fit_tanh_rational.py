#!/usr/bin/env python3
"""Derives the tanh rational approximation of src/net/activation-inl.h (TanhRational).

tanh(x) ~ x P(x^2) / Q(x^2), deg P = 6, deg Q = 3, Q(0) = 1, fitted by Sanathanan-Koerner
iteration (linearised least squares, reweighted by the previous denominator) on the relative
error over 600 Chebyshev points of (0, 9.1]. Needs mpmath (python3-mpmath). Prints the
coefficients and the exact-arithmetic maximum relative error (7.1e-8).
"""
import mpmath as mp

mp.mp.dps = 40
NP, NQ, HI = 6, 3, mp.mpf("9.1")
xs = [HI * (1 - mp.cos(mp.pi * (i + 0.5) / 600)) / 2 for i in range(600)]
ts = [mp.tanh(x) for x in xs]
qprev = [mp.mpf(1)] * len(xs)
for _ in range(12):
    A = mp.matrix(len(xs), NP + NQ)
    b = mp.matrix(len(xs), 1)
    for i, (x, t) in enumerate(zip(xs, ts)):
        u, w = x * x, 1 / (t * qprev[i])
        for k in range(NP):
            A[i, k] = x * u**k * w
        for k in range(NQ):
            A[i, NP + k] = -t * u**(k + 1) * w
        b[i] = t * w
    sol, _ = mp.qr_solve(A, b)
    P = [sol[k] for k in range(NP)]
    Q = [mp.mpf(1)] + [sol[NP + k] for k in range(NQ)]
    qprev = [sum(Q[k] * (x * x)**k for k in range(NQ + 1)) for x in xs]
err = max(abs(x * sum(P[k] * (x * x)**k for k in range(NP)) / q - t) / t
          for x, t, q in zip(xs, ts, qprev))
print("max relative error", mp.nstr(err, 5))
print("P (x^0..):", [mp.nstr(c, 20) for c in P])
print("Q (x^0..):", [mp.nstr(c, 20) for c in Q])
