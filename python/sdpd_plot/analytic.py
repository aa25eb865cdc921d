"""Series solutions of the start-up channel flows between no-slip plates at y = 0 and y = L
(Morris, Fox & Zhu 1997; Oldroyd-B: Waters & King 1970) and of the start-up of shear in a Lees-Edwards
box; the same series as tests/validation/analytic_flows.hpp. t = inf: steady."""
import math

import numpy as np


def poiseuille(y, t, g, nu, width):
    """v(y,t) = (g/2nu) y(L-y) - sum_n 4gL^2/(nu pi^3 m^3) sin(m pi y/L) exp(-m^2 pi^2 nu t/L^2), m = 2n+1."""
    v = g / (2 * nu) * np.asarray(y) * (width - np.asarray(y))
    if math.isinf(t):
        return v
    for n in range(100000):
        m = 2 * n + 1
        term = 4 * g * width ** 2 / (nu * math.pi ** 3 * m ** 3) * math.exp(-m * m * math.pi ** 2 * nu * t / width ** 2)
        v = v - term * np.sin(m * math.pi * np.asarray(y) / width)
        if term < 1e-15 * g * width ** 2 / nu:
            break
    return v


def couette(y, t, v0, nu, width):
    """v(y,t) = V0 y/L + sum_{n>=1} (2 V0/(n pi)) (-1)^n sin(n pi y/L) exp(-nu n^2 pi^2 t/L^2)."""
    v = v0 * np.asarray(y) / width
    if math.isinf(t):
        return v
    for n in range(1, 100000):
        term = 2 * v0 / (n * math.pi) * math.exp(-nu * n * n * math.pi ** 2 * t / width ** 2)
        v = v + (-1) ** n * term * np.sin(n * math.pi * np.asarray(y) / width)
        if term < 1e-15 * v0:
            break
    return v


def lees_edwards_startup(y, t, rate, nu, height):
    """Steady shear gamma_dot started from rest in a Lees-Edwards box with sliding faces y = 0 = L
    (docs/physics_notes.md): v(y,t) = gamma_dot (y - L/2) + sum_n (gamma_dot L/(n pi)) sin(2 pi n y/L)
    exp(-4 pi^2 n^2 nu t/L^2)."""
    v = rate * (np.asarray(y) - height / 2)
    if math.isinf(t):
        return v
    for n in range(1, 100000):
        term = rate * height / (n * math.pi) * math.exp(-4 * math.pi ** 2 * n * n * nu * t / height ** 2)
        v = v + term * np.sin(2 * math.pi * n * np.asarray(y) / height)
        if term < 1e-15 * abs(rate) * height:
            break
    return v


def waters_king(y, t, elasticity, beta):
    """Start-up Poiseuille flow of an Oldroyd-B fluid in wall units (y/L, t eta0/(rho L^2), u/U0), E = elasticity:
    u = 4y(1-y) - 32 sum_N [sin(n y)/n^3] e^{-a t/(2E)} [cosh(b t/(2E)) + (g/b) sinh(b t/(2E))],
    n = (2N-1) pi, a = 1 + beta E n^2, b = sqrt(a^2 - 4 E n^2), g = 1 + (beta - 2) E n^2 (cos, sin where
    a^2 < 4 E n^2); summed until 32/n^3 < 1e-10 (the slow branch does not decay with n)."""
    y = np.asarray(y, dtype=float)
    u = 4 * y * (1 - y)
    if math.isinf(t):
        return u
    x = t / (2 * elasticity)
    n_index = 1
    while True:
        n = (2 * n_index - 1) * math.pi
        a = 1 + beta * elasticity * n * n
        g = 1 + (beta - 2) * elasticity * n * n
        disc = a * a - 4 * elasticity * n * n
        if disc >= 0:
            b = math.sqrt(disc)
            up, down = math.exp((b - a) * x), math.exp(-(a + b) * x)
            shape = 0.5 * (up + down) + (0.5 * g / b * (up - down) if b > 0 else g * x * math.exp(-a * x))
        else:
            b = math.sqrt(-disc)
            shape = math.exp(-a * x) * (math.cos(b * x) + g / b * math.sin(b * x))
        u = u - 32 / n ** 3 * shape * np.sin(n * y)
        if 32 / n ** 3 < 1e-10:
            return u
        n_index += 1
