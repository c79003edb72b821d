#!/usr/bin/python3
"""Shear response of the projected Morris Laplacian (src/hydrolink/sph/forces/morris_laplacian.hpp)
on particle neighbourhoods, and of the same operator with pair weights that make the
neighbourhood's fourth moment isotropic (docs/validation.md, "Viscosity": why plane Couette is
28 % short, and what would fix it). Needs NumPy: /usr/bin/python3 docs/viscosity_lattice_isotropy.py

A pair adds c_ij (v_ij . x_ij) x_ij, c_ij = V_j g(r) / (r^2 + 0.01 h^2) (the dimension factor
aside), so for a velocity gradient with strain E the stress is T : E with the moment
T = sum_j c_j x_j x_j x_j x_j. The continuum's T is isotropic, and the factor 2 (d + 2) makes the
response exactly nu for every traceless E. The printed response is (E : T : E) over that
isotropic value, for a lattice-aligned shear (xz), a shear at 45 degrees to the axes (xx - zz)
and another aligned one (xy): 1 is the continuum.

The correction weighs each pair by w_i(e) = s_i (1 + lambda h_i(e) / S_i), e the pair's
direction, where h_i(e) = e e e e : H_i is the harmonic (traceless, l = 4) part of T_i,
S_i = T_aabb its full trace, and s_i keeps that trace. A planar free surface or wall adds no l = 4
part to T (T is even in e), so only the lattice's anisotropy is corrected. lambda is derived once
from the kernel on the rest lattice, as the value that makes that lattice's response isotropic.
The pair weight (w_i + w_j) / 2 is symmetric and the force stays along x_ij, so momentum and
angular momentum stay exact and the implicit solve's matrix stays symmetric.
"""
import itertools

import numpy as np

RADIUS = 1.0
SPACING = 2.0 * RADIUS
SUPPORT = 4.0 * RADIUS  # kernel support, model.hpp
EPS = 0.01 * SUPPORT**2
STRAINS = {
    "xz": np.array([[0, 0, 1], [0, 0, 0], [1, 0, 0]]) / 2.0,
    "xx-zz": np.diag([1.0, 0.0, -1.0]) / 2.0,
    "xy": np.array([[0, 1, 0], [1, 0, 0], [0, 0, 0]]) / 2.0,
}


def gradient_factor(r):  # the cubic spline's (dW/dr) / r, kernel.hpp
    q = r / SUPPORT
    scale = 48.0 / (np.pi * SUPPORT**3) / (SUPPORT * r)
    return np.where(q <= 0.5, q * (3 * q - 2), -((1 - q) ** 2)) * scale


def neighbourhood(jitter=0.0, rotation=None, rng=None):
    """Offsets x_j and weights c_j of a particle's neighbours on a (rotated, jittered) lattice."""
    grid = SPACING * np.array(list(itertools.product(range(-4, 5), repeat=3)), float)
    if jitter:
        grid += rng.normal(scale=jitter * SPACING, size=grid.shape)
    if rotation is not None:
        grid = grid @ rotation.T
    x = grid - grid[len(grid) // 2]
    r = np.linalg.norm(x, axis=1)
    x, r = x[(r > 0) & (r < SUPPORT)], r[(r > 0) & (r < SUPPORT)]
    return x, -(SPACING**3) * gradient_factor(r) / (r**2 + EPS)


def response(x, c, w):
    s0 = np.sum(c * np.sum(x * x, 1) ** 2)
    out = []
    for e in STRAINS.values():
        stress = np.einsum("n,na,nb->ab", c * w * np.einsum("na,ab,nb->n", x, e, x), x, x)
        out.append(np.sum(stress * e) / (s0 * 2.0 / 15.0 * np.sum(e * e)))
    return np.array(out)


def weights(x, c, lam):
    u = x / np.linalg.norm(x, axis=1)[:, None]
    t = np.einsum("n,na,nb,nc,nd->abcd", c, x, x, x, x)
    t2 = np.einsum("abcc->ab", t)
    s = np.trace(t2)
    # e e e e : T minus its l = 2 and l = 0 parts (the harmonic decomposition of a quartic)
    h = np.einsum("abcd,na,nb,nc,nd->n", t, u, u, u, u)
    h += -6.0 / 7.0 * np.einsum("ab,na,nb->n", t2, u, u) + 3.0 / 35.0 * s
    h_squared = np.sum(c * np.sum(x * x, 1) ** 2 * h)  # H : H = T : H
    return (1.0 + lam * h / s) * s / (s + lam * h_squared / s)


def rotation(a, b, g):
    def about(axis, angle):
        m = np.eye(3)
        i, j = [k for k in range(3) if k != axis]
        m[i, i] = m[j, j] = np.cos(angle)
        m[i, j], m[j, i] = -np.sin(angle), np.sin(angle)
        return m

    return about(0, a) @ about(1, b) @ about(2, g)


def main():
    x, c = neighbourhood()
    low, high = -60.0, 0.0  # bisect lambda: aligned and 45-degree shear respond alike
    gap = lambda lam: (lambda r: r[0] - r[1])(response(x, c, weights(x, c, lam)))
    for _ in range(60):
        mid = 0.5 * (low + high)
        low, high = (low, mid) if gap(low) * gap(mid) <= 0 else (mid, high)
    lam = 0.5 * (low + high)
    w = weights(x, c, lam)
    print(f"rest lattice, support {SUPPORT / SPACING:.0f} spacings: lambda = {lam:.3f} "
          f"(the continuum's first-order value would be -315/8); pair weights "
          f"{w.min():.3f} to {w.max():.3f}")
    print("response (1 = continuum)      plain: " + " ".join(STRAINS) +
          "        corrected: mean (std over 20 particles)")
    rng = np.random.default_rng(1)
    for jitter in (0.0, 0.05, 0.1, 0.2, 0.3):
        for name, rot in (("axes", None), ("rotated", rotation(0.35, 0.6, 0.17))):
            runs = [neighbourhood(jitter, rot, rng) for _ in range(20 if jitter else 1)]
            plain = np.mean([response(x, c, np.ones(len(x))) for x, c in runs], 0)
            fixed = np.array([response(x, c, weights(x, c, lam)) for x, c in runs])
            print(f"  jitter {jitter:4.2f} spacings, {name:7s}  "
                  + " ".join(f"{v:5.3f}" for v in plain) + "    "
                  + " ".join(f"{m:5.3f} ({s:.3f})" for m, s in zip(fixed.mean(0), fixed.std(0))))


if __name__ == "__main__":
    main()
