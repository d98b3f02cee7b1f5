#!/usr/bin/python3
"""Amplification per step of the time schemes for an undamped oscillation y' = i w y (the acoustic
mode of still water), at w dt = z: |g| - 1 of the largest root (the physical mode or a parasitic one)
and the phase error of the physical mode.

predictor_corrector (midpoint): y1 = y + z (y + z/2 y), g = 1 + z + z^2/2.
velocity_verlet evaluates once per step, at the predicted state, and reuses that rate at the next
step's start: f_n = i w y*_n, y_{n+1} = y_n + dt/2 (f_n + f_{n+1}), y*_{n+1} from a predictor:
  Euler:            y*_{n+1} = y_n + dt f_n                (2 x 2; velocity_verlet)
  Adams-Bashforth:  y*_{n+1} = y_n + dt (3/2 f_n - 1/2 f_{n-1})  (3 x 3; velocity_verlet_ab2)
"""
import cmath

import numpy as np


def pc(z):
    return 1 + z + z * z / 2


def recurrence(step, size, z):
    """The matrix of a linear one-step map on `size` numbers, its roots, the physical one."""
    cols = [step(np.eye(size, dtype=complex)[:, k], z) for k in range(size)]
    roots = np.linalg.eigvals(np.array(cols).T)
    physical = min(roots, key=lambda g: abs(g - cmath.exp(z)))
    return max(abs(roots)), physical


def euler_predictor(s, z):
    y, f = s
    fn = z * (y + f)
    return np.array([y + (f + fn) / 2, fn])


def adams_bashforth_predictor(s, z):
    y, f, fp = s
    fn = z * (y + 1.5 * f - 0.5 * fp)
    return np.array([y + (f + fn) / 2, fn, f])


print("w dt   predictor_corrector      velocity Verlet, Euler      velocity Verlet, Adams-Bashforth")
print("       |g|-1      phase         |g|-1      phase            |g|-1      phase")
for w in (0.05, 0.1, 0.2, 0.3, 0.4):
    z = 1j * w
    p = pc(z)
    e, ge = recurrence(euler_predictor, 2, z)
    a, ga = recurrence(adams_bashforth_predictor, 3, z)
    print(f"{w:4.2f}   {abs(p) - 1:9.2e}  {cmath.phase(p) - w:9.2e}     {e - 1:9.2e}  {cmath.phase(ge) - w:9.2e}"
          f"        {a - 1:9.2e}  {cmath.phase(ga) - w:9.2e}")
