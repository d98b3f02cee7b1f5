#!/usr/bin/python3
"""Amplification per step of the two time schemes for an undamped oscillation y' = i w y (the
acoustic mode of still water), at w dt = z: |g| - 1 and the phase error of the physical mode.

predictor-corrector (midpoint): y1 = y + z (y + z/2 y)  ->  g = 1 + z + z^2/2
velocity Verlet on (v, rho) (predict-evaluate-correct with the last step's rate reused):
    state (y_n, y*_n), rate f_n = i w y*_n; y*_{n+1} = y_n + dt f_n; y_{n+1} = y_n + dt/2 (f_n + f_{n+1})
    a 2 x 2 recurrence; its larger eigenvalue is the physical mode."""
import cmath
import math


def pc(z):
    return 1 + z + z * z / 2


def vv(z):
    # [y, ys]_{n+1} = M [y, ys]_n with M = [[1 + z/2, z/2 + z^2/2], [1, z]]
    a, b, c, d = 1 + z / 2, z / 2 + z * z / 2, 1, z
    tr, det = a + d, a * d - b * c
    disc = cmath.sqrt(tr * tr / 4 - det)
    return max(tr / 2 + disc, tr / 2 - disc, key=abs)


print("w dt   velocity Verlet |g|-1, phase error   predictor-corrector |g|-1, phase error")
for w in (0.05, 0.1, 0.2, 0.3, 0.4):
    z = 1j * w
    g, p = vv(z), pc(z)
    print(f"{w:4.2f}   {abs(g) - 1:9.2e}  {cmath.phase(g) - w:9.2e}        {abs(p) - 1:9.2e}  {cmath.phase(p) - w:9.2e}")
