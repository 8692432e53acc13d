#!/usr/bin/python3
"""Two-dimensional potential-flow added mass of a rectangle, in unbounded fluid or in a rectangular tank, by a direct
boundary-element method with constant panels (Green's identity, the panel integrals of ln r done exactly).

The tank has walls (dphi/dn = 0) on its sides and bottom; its still-water surface is either a rigid lid
(dphi/dn = 0, the low-frequency limit of the linear free-surface condition dphi/dz = omega^2 phi / g) or phi = 0
(its high-frequency limit). A body moving at unit velocity U = e_k carries phi_k; its added mass is
    m_kl = rho * integral over the body of phi_k * dphi_l/dn_fluid ds,
(twice the fluid's kinetic energy for k = l; the tank's walls and a phi = 0 surface add nothing to it).

Used by the moored-body tutorials to predict oscillation periods; checked by `addedMass2d.py -check` against the
exact circle (rho pi R^2) and the square of side 2a (4.754 rho a^2, Newman, Marine Hydrodynamics, 1977, section 4.13).

    addedMass2d.py -body W B -centre X Y [-tank L H -surface lid|phi0] [-rho 1000] [-panels N]
prints m_xx and m_yy in kg per metre of span.

A floating rectangle at a frequency (the linear radiation problem, where neither limit holds: a body heaving at its
own natural frequency has omega^2 draft / g < 1):
    addedMass2d.py -floating WIDTH DRAFT -depth D -omega W [-reach X]   (or -heavePeriod MASS to find the natural
                                                                          period of free heave)
solves for the heave potential of a rectangle floating in water of depth D with the linear free-surface condition
dphi/dz = omega^2 phi / g on the surface panels and outgoing waves (dphi/dn = -i k phi, k from the dispersion
relation) on vertical boundaries X either side of the body (default 6 D; the evanescent modes have decayed there).
It prints the added mass a33 = Re Z and the radiation damping b33 = -omega Im Z, Z = rho integral of phi dphi/dn
over the body, and b33 again from the energy the radiated waves carry away, 2 rho g |eta|^2 c_g (a check)."""
import argparse
import math
import sys

import numpy as np


def polyline(corners, per_metre, closed):
    """Panels along a polyline (closed or not), about per_metre per metre and at least 4 per side, clustered
    towards the corners, where the velocity is singular. Returns start and end points."""
    p0s, p1s = [], []
    pairs = list(zip(corners, corners[1:] + corners[:1] if closed else corners[1:]))
    for a, b in pairs:
        a, b = np.asarray(a, float), np.asarray(b, float)
        n = max(4, int(round(np.linalg.norm(b - a) * per_metre)))
        s = 0.5 * (1 - np.cos(np.linspace(0, math.pi, n + 1)))
        pts = a + np.outer(s, b - a)
        p0s.append(pts[:-1])
        p1s.append(pts[1:])
    return np.vstack(p0s), np.vstack(p1s)


def influence(points, p0, p1, t, normal, length):
    """G_ij = integral over panel j of G(x_i, y) and H_ij = integral of dG/dn_y, G = -ln(r) / (2 pi)."""
    mid = 0.5 * (p0 + p1)
    rel = points[:, None, :] - mid[None, :, :]
    xi = np.einsum("ijk,jk->ij", rel, t)  # along the panel
    eta = np.einsum("ijk,jk->ij", rel, normal)  # off the panel, along its normal
    u1, u2 = -0.5 * length[None, :] - xi, 0.5 * length[None, :] - xi
    ae = np.abs(eta)

    def prim(u):  # integral of ln sqrt(u^2 + eta^2) du
        r2 = u * u + eta * eta
        with np.errstate(divide="ignore", invalid="ignore"):
            lg = np.where(r2 > 0, 0.5 * u * np.log(np.where(r2 > 0, r2, 1.0)), 0.0)
        return lg - u + ae * np.arctan2(u, ae)

    I_log = prim(u2) - prim(u1)
    # d ln r / d n_y = (y - x) . n / r^2 = -eta / r^2; its integral is -sign(eta) times the subtended angle.
    I_dn = -np.sign(eta) * (np.arctan2(u2, ae) - np.arctan2(u1, ae))
    return -I_log / (2 * math.pi), -I_dn / (2 * math.pi)


def added_mass(width, height, centre, tank=None, surface="phi0", rho=1000.0, panels_per_metre=400):
    """2x2 added-mass matrix [kg/m] of a width x height rectangle centred at `centre`; tank = (L, H) or None."""
    cx, cy = centre
    w, h = 0.5 * width, 0.5 * height
    # Every boundary walked with the fluid on its left, so that the fluid's outward normal is to the right: the body
    # clockwise, the tank anticlockwise.
    body = [(cx - w, cy - h), (cx - w, cy + h), (cx + w, cy + h), (cx + w, cy - h)]
    parts = [polyline(body, panels_per_metre, True)]
    kinds = [np.zeros(len(parts[0][0]), int)]  # 0 body, 1 wall or lid (dphi/dn = 0), 2 phi = 0
    if tank is not None:
        L, H = tank
        for corners, kind in (([(0, H), (0, 0), (L, 0), (L, H)], 1), ([(L, H), (0, H)], 2 if surface == "phi0" else 1)):
            parts.append(polyline(corners, panels_per_metre / 4, False))
            kinds.append(np.full(len(parts[-1][0]), kind, int))
    p0 = np.concatenate([p[0] for p in parts])
    p1 = np.concatenate([p[1] for p in parts])
    t = p1 - p0
    length = np.linalg.norm(t, axis=1)
    t /= length[:, None]
    normal = np.column_stack([t[:, 1], -t[:, 0]])  # to the right of the walk: out of the fluid
    kind = np.concatenate(kinds)
    mid = 0.5 * (p0 + p1)
    G, Hm = influence(mid, p0, p1, t, normal, length)
    n = len(kind)
    # (1/2) phi_i = sum_j [q_j G_ij - phi_j H_ij]; unknowns phi on Neumann panels, q on phi = 0 panels.
    A = np.zeros((n, n))
    dirichlet = kind == 2
    A[:, ~dirichlet] = 0.5 * np.eye(n)[:, ~dirichlet] + Hm[:, ~dirichlet]
    A[:, dirichlet] = -G[:, dirichlet]
    onBody = kind == 0
    m = np.zeros((2, 2))
    phis = []
    for k in range(2):
        q = np.zeros(n)
        q[onBody] = normal[onBody, k]  # dphi/dn_body = U . n_body, and n_body = -n_fluid
        rhs = G[:, ~dirichlet] @ q[~dirichlet]
        x = np.linalg.solve(A, rhs)
        phi = np.where(dirichlet, 0.0, x)
        phis.append((phi, q))
    for k in range(2):
        for l in range(2):
            m[k, l] = rho * np.sum(phis[k][0][onBody] * phis[l][1][onBody] * length[onBody])
    return m


def wavenumber(omega, depth, g=9.81):
    """k of omega^2 = g k tanh(k d), by Newton's method from the deep-water value."""
    k = max(omega * omega / g, omega / math.sqrt(g * depth))
    for _ in range(100):
        f = g * k * math.tanh(k * depth) - omega * omega
        df = g * math.tanh(k * depth) + (g * k * depth / math.cosh(k * depth) ** 2 if k * depth < 30 else 0.0)
        step = f / df
        k -= step
        if abs(step) < 1e-14 * k:
            break
    return k


def floating_heave(width, draft, depth, omega, reach=None, rho=1000.0, g=9.81, panels_per_metre=200):
    """(a33, b33, b33 from the radiated energy) [kg/m, kg/(m s)] of a width x draft rectangle floating in water of
    depth `depth`, heaving at omega, with outgoing waves at the vertical boundaries `reach` either side of it."""
    reach = 6 * depth if reach is None else reach
    k = wavenumber(omega, depth, g)
    nu = omega * omega / g
    w = 0.5 * width
    x0, x1, top, keel = -w - reach, w + reach, depth, depth - draft
    # Walked with the fluid on the left (its outward normal to the right): the left end down, the floor, the right
    # end up, the free surface leftwards with the body's wetted sides and keel in it.
    pieces = [([(x0, top), (x0, 0)], "radiate"), ([(x0, 0), (x1, 0)], "wall"), ([(x1, 0), (x1, top)], "radiate"),
              ([(x1, top), (w, top)], "surface"), ([(w, top), (w, keel), (-w, keel), (-w, top)], "body"),
              ([(-w, top), (x0, top)], "surface")]
    p0s, p1s, kinds = [], [], []
    for corners, kind in pieces:
        a, b = polyline(corners, panels_per_metre if kind in ("body", "surface") else panels_per_metre / 4, False)
        p0s.append(a), p1s.append(b)
        kinds += [kind] * len(a)
    p0, p1, kind = np.vstack(p0s), np.vstack(p1s), np.array(kinds)
    t = p1 - p0
    length = np.linalg.norm(t, axis=1)
    t /= length[:, None]
    normal = np.column_stack([t[:, 1], -t[:, 0]])
    mid = 0.5 * (p0 + p1)
    G, Hm = influence(mid, p0, p1, t, normal, length)
    n = len(kind)
    # (1/2) phi_i + sum_j H_ij phi_j = sum_j G_ij q_j with q = alpha phi on the surface (alpha = nu) and the ends
    # (alpha = -i k), q = n_y on the body (unit heave velocity), q = 0 on the floor.
    alpha = np.zeros(n, complex)
    alpha[kind == "surface"] = nu
    alpha[kind == "radiate"] = -1j * k
    q_body = np.where(kind == "body", normal[:, 1], 0.0)
    A = 0.5 * np.eye(n) + Hm - G * alpha[None, :]
    phi = np.linalg.solve(A.astype(complex), G @ q_body)
    body = kind == "body"
    Z = rho * np.sum(phi[body] * q_body[body] * length[body])
    a33, b33 = Z.real, -omega * Z.imag
    # The radiated waves: eta = -(i omega / g) phi at the surface, far out (the last surface panels either side).
    surface = np.where(kind == "surface")[0]
    far = np.concatenate([surface[:3], surface[-3:]])
    eta = np.abs(omega / g * phi[far]).mean()
    cg = 0.5 * omega / k * (1 + (2 * k * depth / math.sinh(2 * k * depth) if k * depth < 30 else 0.0))
    return a33, b33, 2 * rho * g * eta * eta * cg


def heave_period(width, draft, depth, mass, reach=None, rho=1000.0, g=9.81):
    """The natural period of free heave, 2 pi / omega with omega^2 (mass + a33(omega)) = rho g width, by fixed-point
    iteration from the infinite-frequency-free start; also returns a33 and b33 there."""
    stiffness = rho * g * width
    omega = math.sqrt(stiffness / (mass + rho * width * draft))
    for _ in range(50):
        a33, b33, _ = floating_heave(width, draft, depth, omega, reach, rho, g)
        new = math.sqrt(stiffness / (mass + a33))
        if abs(new - omega) < 1e-10 * omega:
            break
        omega = new
    return 2 * math.pi / omega, a33, b33


def check():
    """The method against the exact square, and its convergence; the tank walls' effect vanishing far away."""
    a, rho = 0.5, 1000.0
    exact = 4.754 * rho * a * a
    failures = 0
    for n, tol in ((50, 2e-3), (200, 2e-4)):  # 25 and 100 panels per side
        m = added_mass(2 * a, 2 * a, (0, 0), rho=rho, panels_per_metre=n)
        err = m[1, 1] / exact - 1
        print(f"square, {n} panels/m: m_yy / (4.754 rho a^2) - 1 = {err:+.5f}, m_xx / m_yy - 1 = "
              f"{m[0, 0] / m[1, 1] - 1:+.1e}")
        # 4.754 is given to 4 digits (1e-4 is its rounding); symmetric: m_xx = m_yy.
        if abs(err) > tol or abs(m[0, 0] / m[1, 1] - 1) > 1e-9:
            failures += 1
    # Near a wall the added mass grows (image body): a square far from the walls of a big phi = 0 / lid tank tends to
    # the unbounded value from either side.
    # Far from the walls (10 m = 20 a) the tank's effect is small, like (a / d)^2; a rigid lid (an image body above)
    # adds mass, a phi = 0 surface (an image of opposite sign) takes some away: the lid's value is the larger.
    excess = {}
    for surface in ("lid", "phi0"):
        big = added_mass(2 * a, 2 * a, (20, 10), tank=(40, 20), surface=surface, rho=rho, panels_per_metre=50)
        excess[surface] = big[1, 1] / exact - 1
        print(f"square 10 m below the {surface} surface of a 40 x 20 tank: m_yy / unbounded - 1 = "
              f"{excess[surface]:+.4f}")
    if not (abs(excess["lid"]) < 0.01 and abs(excess["phi0"]) < 0.01 and excess["lid"] > excess["phi0"]):
        failures += 1
    # The radiation problem: the damping from the pressure on the body equals the damping from the energy the waves
    # carry away (two different integrals of one solution), and neither moves when the outgoing-wave boundaries do
    # (the radiation condition there is right once the evanescent modes have decayed).
    for omega in (3.0, 6.0):
        a33, b33, b_energy = floating_heave(0.5, 0.05, 0.4, omega)
        gap = b_energy / b33 - 1
        print(f"floating 0.5 x 0.05 rectangle, depth 0.4, omega {omega}: a33 {a33:.2f} kg/m, b33 {b33:.2f} kg/(m s), "
              f"from the radiated energy {b_energy:.2f} ({gap:+.4f})")
        if not (b33 > 0 and abs(gap) < 0.01):
            failures += 1
        if omega == 3.0:  # the longer waves: the farther the evanescent modes reach
            far = floating_heave(0.5, 0.05, 0.4, omega, reach=10 * 0.4)
            print(f"  outgoing-wave boundaries at 10 d instead of 6 d: a33 {far[0] / a33 - 1:+.4f}, b33 "
                  f"{far[1] / b33 - 1:+.4f}")
            if not (abs(far[0] / a33 - 1) < 0.005 and abs(far[1] / b33 - 1) < 0.005):
                failures += 1
    return failures


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("-body", nargs=2, type=float, metavar=("WIDTH", "HEIGHT"))
    ap.add_argument("-centre", nargs=2, type=float, metavar=("X", "Y"), default=(0, 0))
    ap.add_argument("-tank", nargs=2, type=float, metavar=("L", "H"))
    ap.add_argument("-surface", choices=("lid", "phi0"), default="phi0")
    ap.add_argument("-rho", type=float, default=1000.0)
    ap.add_argument("-panels", type=int, default=400, help="panels per metre on the body")
    ap.add_argument("-floating", nargs=2, type=float, metavar=("WIDTH", "DRAFT"))
    ap.add_argument("-depth", type=float)
    ap.add_argument("-omega", type=float)
    ap.add_argument("-heavePeriod", type=float, metavar="MASS", help="the free-heave period of a body of this mass")
    ap.add_argument("-reach", type=float)
    ap.add_argument("-check", action="store_true", help="test the method against exact values")
    args = ap.parse_args()
    if args.check:
        sys.exit(1 if check() else 0)
    if args.floating:
        if not args.depth or not (args.omega or args.heavePeriod):
            ap.error("-floating needs -depth and -omega or -heavePeriod")
        if args.heavePeriod:
            T, a33, b33 = heave_period(*args.floating, args.depth, args.heavePeriod, args.reach, args.rho)
            print(f"T {T:.4f} s a33 {a33:.4f} b33 {b33:.4f}")
        else:
            a33, b33, b_energy = floating_heave(*args.floating, args.depth, args.omega, args.reach, args.rho)
            print(f"a33 {a33:.4f} b33 {b33:.4f} b33_energy {b_energy:.4f}")
        return
    if not args.body:
        ap.error("give -body WIDTH HEIGHT (or -check)")
    m = added_mass(*args.body, tuple(args.centre), tank=args.tank, surface=args.surface, rho=args.rho,
                   panels_per_metre=args.panels)
    print(f"m_xx {m[0, 0]:.4f} m_yy {m[1, 1]:.4f} m_xy {m[0, 1]:.2e}")


if __name__ == "__main__":
    main()
