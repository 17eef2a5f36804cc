#!/usr/bin/env python3
"""Independent derivation of the carrier's equations of motion (Lagrange's
equations, done symbolically with sympy) and a full reference passage.

This is the second derivation behind tests/dynamics/lagrange_reference_test.cpp:
the C++ model uses Newton-Euler with global Jacobians in the accompanying frame
K0 and automatic differentiation; here the Lagrangian is written in the
inertial wheel frame W from the positions and rotation matrices alone,
d/dt dL/dq' - dL/dq = Q is formed symbolically, and the passage is integrated
with classical RK4 at a fixed step of 1e-4 s (events located by bisection on
the step length). Only the model's *definition* is shared with the C++ code
(docs/conventions.md): R_W1 = Rz(theta) Ry(phi) Rz(beta), R_W2 = R_W1 Rx(chi),
the path (phases, Omega = v/R switched on/off, quintic lift ramp), the rings'
shapes on the wheel (an insert cone, a cushion torus about the wheel axis,
written here in W from the positions alone) and the force laws (linear here,
so that two-point tables reproduce them exactly).

Run offline (python3 with sympy; ~1-2 min):
    python3 tests/dynamics/reference/lagrange_reference.py > tests/dynamics/reference/lagrange_passage.csv
The parameters below are duplicated in the C++ test; change both together.
"""
import math
import sys

import sympy as sp

# ---- the carrier and the installation (SI) ---------------------------------
P = dict(
    m1=14.0, p_AG1=(0.06, 0.01, -0.10),
    I1=((0.14, 0.005, 0.01), (0.005, 0.16, 0.0), (0.01, 0.0, 0.06)),
    p_AC=(0.10, 0.0, -0.22),
    m2=469.13, p_CG2=(-0.10, 0.06, -1.90),
    I2=((150.0, 3.0, -5.0), (3.0, 170.0, 8.0), (-5.0, 8.0, 160.0)),
    lever=0.18, contact_height=-0.90,
    g=9.81,
    v=2.6, R=2.4, wrap=math.pi, L1=1.0, L3=2.0, lift=0.006, ramp=0.3,
    k_t=2.4e4, c_t=300.0, k_r=6.0e3, c_r=100.0, c_s=150.0,
    k_liner=5000.0,                       # M = -k phi
    # The rings are fixed to the wheel (core/ring_placement.h), placed so that in
    # the nominal state (A at R + lift, beta = chi = 0) the head touches the insert
    # at phi_hd (its normal along the head's path) and the arm the cushion at
    # phi_gr at the tube's height.
    phi_hd=math.radians(-11.0), k_hd=3.0e4 / 0.18 ** 2,  # insert F = k d along its normal (N/m)
    phi_gr=math.radians(2.0), reach=0.12,  # cushion: a torus of reach (cushion + arm radius) about the tube centre
    k_gr=2.0e5, fv_ratio=-0.3, fv_per_offset=10.0,  # F_h = k d, F_v = (ratio + fv_per_offset o) F_h
    q0=(0.15, 0.0, 0.02), dt=1e-4, dt_out=0.01,
)


def rx(a):
    return sp.Matrix([[1, 0, 0], [0, sp.cos(a), -sp.sin(a)], [0, sp.sin(a), sp.cos(a)]])


def ry(a):
    return sp.Matrix([[sp.cos(a), 0, sp.sin(a)], [0, 1, 0], [-sp.sin(a), 0, sp.cos(a)]])


def rz(a):
    return sp.Matrix([[sp.cos(a), -sp.sin(a), 0], [sp.sin(a), sp.cos(a), 0], [0, 0, 1]])


def vee(m):
    return sp.Matrix([m[2, 1], m[0, 2], m[1, 0]])


def derive():
    t = sp.symbols('t')
    phi, beta, chi = [sp.Function(n)(t) for n in ('phi', 'beta', 'chi')]
    X, Y, th = [sp.Function(n)(t) for n in ('X', 'Y', 'theta')]  # A in W and K0's angle
    q = [phi, beta, chi]
    p_AG1 = sp.Matrix(P['p_AG1']); p_AC = sp.Matrix(P['p_AC']); p_CG2 = sp.Matrix(P['p_CG2'])
    L_AC = math.sqrt(sum(c * c for c in P['p_AC']))
    p_CH = sp.Matrix([P['lever'] / L_AC * c - c for c in P['p_AC']])
    p_CP = sp.Matrix([0.0, 0.0, P['contact_height'] - P['p_AC'][2]])
    I1 = sp.Matrix(P['I1']); I2 = sp.Matrix(P['I2'])
    R_W0 = rz(th)
    R_W1 = R_W0 * ry(phi) * rz(beta)
    R_W2 = R_W1 * rx(chi)
    p_A = sp.Matrix([X, Y, 0])
    p_G1 = p_A + R_W1 * p_AG1
    p_C = p_A + R_W1 * p_AC
    p_G2 = p_C + R_W2 * p_CG2
    p_H = p_C + R_W2 * p_CH
    p_P = p_C + R_W2 * p_CP
    w1_b = vee(R_W1.T * R_W1.diff(t))  # body axes
    w2_b = vee(R_W2.T * R_W2.diff(t))
    v1 = p_G1.diff(t); v2 = p_G2.diff(t)
    T = (sp.Rational(1, 2) * P['m1'] * v1.dot(v1) + sp.Rational(1, 2) * P['m2'] * v2.dot(v2)
         + sp.Rational(1, 2) * (w1_b.T * I1 * w1_b)[0] + sp.Rational(1, 2) * (w2_b.T * I2 * w2_b)[0])
    V = P['g'] * (P['m1'] * p_G1[2] + P['m2'] * p_G2[2])
    L = T - V
    qd = [x.diff(t) for x in q]
    qdd = [x.diff(t, 2) for x in q]
    eqs = [sp.diff(sp.diff(L, qd[k]), t) - sp.diff(L, q[k]) for k in range(3)]
    # Replace the functions of t by plain symbols.
    s_q = sp.symbols('q0:3'); s_qd = sp.symbols('qd0:3'); s_qdd = sp.symbols('qdd0:3')
    s_path = sp.symbols('Xdd Ydd th thd thdd Xd Yd')
    rep = {}
    for k in range(3):
        rep[qdd[k]] = s_qdd[k]
    rep[X.diff(t, 2)] = s_path[0]; rep[Y.diff(t, 2)] = s_path[1]; rep[th.diff(t, 2)] = s_path[4]
    rep2 = {}
    for k in range(3):
        rep2[qd[k]] = s_qd[k]
    rep2[th.diff(t)] = s_path[3]
    rep2[X.diff(t)] = s_path[5]
    rep2[Y.diff(t)] = s_path[6]
    rep3 = {q[k]: s_q[k] for k in range(3)}
    rep3[th] = s_path[2]
    def plain(e):
        e = e.subs(rep).subs(rep2).subs(rep3)
        return e
    eqs = [plain(e) for e in eqs]
    for e in eqs:
        assert not e.has(X) and not e.has(Y), 'A enters only through its velocity and acceleration'
    Mmat = sp.Matrix(3, 3, lambda i, j: sp.diff(eqs[i], s_qdd[j]))
    rest = sp.Matrix([eqs[i].subs({s: 0 for s in s_qdd}) for i in range(3)])
    # Jacobians for the generalized forces (W axes), angular velocity Jacobians.
    w1_W = R_W1 * w1_b; w2_W = R_W2 * w2_b
    def jac(vec):
        return sp.Matrix(3, 3, lambda i, j: plain(sp.diff(vec[i], qd[j])))
    J_w1 = jac(w1_W)
    J_H = jac(p_H.diff(t)); J_P = jac(p_P.diff(t))
    geo = [plain(e) for e in list(R_W0[:, 0]) + list(R_W0[:, 1]) + list(R_W1[:, 2])
           + list(p_H - p_A) + list(p_P - p_A)]
    args = list(s_q) + list(s_qd) + list(s_path)
    f_M = sp.lambdify(args, Mmat.tolist(), 'math', cse=True)
    f_rest = sp.lambdify(args, list(rest), 'math', cse=True)
    f_jw1 = sp.lambdify(args, J_w1.tolist(), 'math', cse=True)
    f_jH = sp.lambdify(args, J_H.tolist(), 'math', cse=True)
    f_jP = sp.lambdify(args, J_P.tolist(), 'math', cse=True)
    f_geo = sp.lambdify(args, geo, 'math', cse=True)
    return f_M, f_rest, f_jw1, f_jH, f_jP, f_geo


def smoothstep(u):
    return (u ** 3 * (10 - 15 * u + 6 * u * u), 30 * u * u * (1 - 2 * u + u * u), 60 * u * (1 - 3 * u + 2 * u * u))


def path_segments():
    v = P['v']; R = P['R']
    t1 = P['L1'] / v; t2 = t1 + R * P['wrap'] / v; t3 = t2 + P['L3'] / v; tr = P['ramp'] / v
    return [(1, 'none', 0.0, t1), (2, 'up', t1, t1 + tr), (2, 'hold', t1 + tr, t2 - tr),
            (2, 'down', t2 - tr, t2), (3, 'none', t2, t3)]


def path_state(seg, t):
    """(Xdd, Ydd, theta, theta_dot, theta_ddot, Xd, Yd) in W, lift as in bull_wheel_path.h."""
    phase, lift, t0, t1 = seg
    v = P['v']; R = P['R']
    s = v * t
    if phase == 1 or phase == 3:
        theta = 0.0 if phase == 1 else P['wrap']
        return (0.0, 0.0, theta, 0.0, 0.0, -v * math.sin(theta), v * math.cos(theta))
    Om = v / R
    theta = (s - P['L1']) / R
    l = ld = ldd = 0.0
    if lift == 'up' or lift == 'down':
        up = lift == 'up'
        u = (s - P['L1']) / P['ramp'] if up else (P['L1'] + R * P['wrap'] - s) / P['ramp']
        h, dh, d2h = smoothstep(u)
        du = (v if up else -v) / P['ramp']
        l = P['lift'] * h; ld = P['lift'] * dh * du; ldd = P['lift'] * d2h * du * du
    elif lift == 'hold':
        l = P['lift']
    r = R + l
    # A = r (cos th, sin th): second derivative in W.
    c, sn = math.cos(theta), math.sin(theta)
    ar = ldd - r * Om * Om
    at = 2 * ld * Om
    vr = ld
    vt = r * Om
    return (ar * c - at * sn, ar * sn + at * c, theta, Om, 0.0, vr * c - vt * sn, vr * sn + vt * c)


def A_position(seg, t):
    """A in W on the wheel (phase 2), with the lift as in path_state."""
    phase, lift, t0, t1 = seg
    v = P['v']; R = P['R']
    s = v * t
    theta = (s - P['L1']) / R
    l = 0.0
    if lift == 'up' or lift == 'down':
        up = lift == 'up'
        u = (s - P['L1']) / P['ramp'] if up else (P['L1'] + R * P['wrap'] - s) / P['ramp']
        l = P['lift'] * smoothstep(u)[0]
    elif lift == 'hold':
        l = P['lift']
    return ((R + l) * math.cos(theta), (R + l) * math.sin(theta))


def ring_places():
    """The insert's point S, normal n and the tube centre, in (r, z), from the nominal state."""
    L_AC = math.sqrt(sum(c * c for c in P['p_AC']))
    hx, hz = (P['lever'] / L_AC * P['p_AC'][0], P['lever'] / L_AC * P['p_AC'][2])
    rA = P['R'] + P['lift']
    c, s = math.cos(P['phi_hd']), math.sin(P['phi_hd'])
    x, z = c * hx + s * hz, -s * hx + c * hz
    a = math.atan2(x, -z)
    S = (rA + x, z); n = (-math.cos(a), -math.sin(a))
    c, s = math.cos(P['phi_gr']), math.sin(P['phi_gr'])
    px, pz = P['p_AC'][0], P['contact_height']
    x, z = c * px + s * pz, -s * px + c * pz
    tube = (rA + x - P['reach'], z)
    return S, n, tube


def radial(seg, t, p_rel):
    """(r, z) and the outward horizontal unit vector (W) of the point A + p_rel."""
    A = A_position(seg, t)
    X, Y = A[0] + p_rel[0], A[1] + p_rel[1]
    r = math.hypot(X, Y)
    return r, p_rel[2], (X / r, Y / r, 0.0)


def ring_depths(seg, t, pH, pP):
    S, n, tube = ring_places()
    r, z, _ = radial(seg, t, pH)
    d_hd = n[0] * (S[0] - r) + n[1] * (S[1] - z)
    r, z, _ = radial(seg, t, pP)
    o = z - tube[1]
    d_gr = (math.sqrt(P['reach'] ** 2 - o * o) if abs(o) < P['reach'] else 0.0) - (r - tube[0])
    return d_hd, d_gr, o


def main():
    f_M, f_rest, f_jw1, f_jH, f_jP, f_geo = derive()
    S, n_hd, tube = ring_places()

    def solve3(M, b):
        a = [list(M[i]) + [b[i]] for i in range(3)]
        for i in range(3):
            piv = max(range(i, 3), key=lambda r: abs(a[r][i]))
            a[i], a[piv] = a[piv], a[i]
            for r in range(i + 1, 3):
                f = a[r][i] / a[i][i]
                for c in range(i, 4):
                    a[r][c] -= f * a[i][c]
        x = [0.0] * 3
        for i in (2, 1, 0):
            x[i] = (a[i][3] - sum(a[i][c] * x[c] for c in range(i + 1, 3))) / a[i][i]
        return x

    def events(seg, t, y):
        if seg[0] != 2:
            return (-1.0, -1.0)
        geo = f_geo(*(list(y) + list(path_state(seg, t))))
        d_hd, d_gr, _ = ring_depths(seg, t, geo[9:12], geo[12:15])
        return (d_hd, d_gr)

    def rhs(seg, contact, t, y):
        ps = path_state(seg, t)
        args = list(y) + list(ps)
        M = f_M(*args)
        rest = f_rest(*args)
        M = [[float(M[i][j]) for j in range(3)] for i in range(3)]
        Q = [-float(rest[i]) for i in range(3)]
        phi, beta, chi, phid, betad, chid = y
        geo = f_geo(*args)
        x0 = geo[0:3]; y0 = geo[3:6]; z1 = geo[6:9]; pH = geo[9:12]; pP = geo[12:15]
        z0 = (0.0, 0.0, 1.0)
        moment = [0.0, 0.0, 0.0]
        if seg[0] == 2:
            my = -P['k_liner'] * phi - P['c_s'] * phid
            tz = -P['k_t'] * beta - P['c_t'] * betad
        else:
            my = 0.0
            tz = -P['k_r'] * beta - P['c_r'] * betad
        for i in range(3):
            moment[i] = my * y0[i] + tz * z1[i]
        Jw1 = f_jw1(*args)
        for k in range(3):
            Q[k] += sum(moment[i] * float(Jw1[i][k]) for i in range(3))
        if seg[0] == 2 and (contact[0] or contact[1]):
            d_hd, d_gr, o = ring_depths(seg, t, pH, pP)
        if seg[0] == 2 and contact[0]:
            _, _, e_r = radial(seg, t, pH)
            f = P['k_hd'] * d_hd
            F = [f * (n_hd[0] * e_r[i] + n_hd[1] * z0[i]) for i in range(3)]
            JH = f_jH(*args)
            for k in range(3):
                Q[k] += sum(F[i] * float(JH[i][k]) for i in range(3))
        if seg[0] == 2 and contact[1]:
            _, _, e_r = radial(seg, t, pP)
            fh = P['k_gr'] * d_gr
            fv = (P['fv_ratio'] + P['fv_per_offset'] * o) * fh
            F = [fh * e_r[i] + fv * z0[i] for i in range(3)]
            JP = f_jP(*args)
            for k in range(3):
                Q[k] += sum(F[i] * float(JP[i][k]) for i in range(3))
        qdd = solve3(M, Q)
        return [phid, betad, chid] + qdd

    def rk4(seg, contact, t, y, h):
        k1 = rhs(seg, contact, t, y)
        k2 = rhs(seg, contact, t + h / 2, [y[i] + h / 2 * k1[i] for i in range(6)])
        k3 = rhs(seg, contact, t + h / 2, [y[i] + h / 2 * k2[i] for i in range(6)])
        k4 = rhs(seg, contact, t + h, [y[i] + h * k3[i] for i in range(6)])
        return [y[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) for i in range(6)]

    q0 = P['q0']
    y = [q0[0], q0[1], q0[2], 0.0, 0.0, 0.0]
    print('# Lagrange reference passage (tests/dynamics/reference/lagrange_reference.py); RK4 dt = %g s' % P['dt'])
    print('t_s,phi_rad,beta_rad,chi_rad,phi_dot_rad_s,beta_dot_rad_s,chi_dot_rad_s,hold_down,guide_ring')
    next_out = 0
    events_log = []
    for seg in path_segments():
        t = seg[2]
        g = events(seg, t, y)
        contact = [g[0] > 0, g[1] > 0]
        while t < seg[3] - 1e-13:
            h = min(P['dt'], seg[3] - t)
            # Output samples at k * dt_out inside [t, t + h): reached exactly by shortening the step.
            t_out = next_out * P['dt_out']
            if t_out < t + h - 1e-13 and t_out >= t - 1e-13:
                if t_out > t + 1e-13:
                    h = t_out - t
                else:
                    print('%.10f,%.15e,%.15e,%.15e,%.15e,%.15e,%.15e,%d,%d' % (t, *y, contact[0], contact[1]))
                    next_out += 1
                    continue
            y_new = rk4(seg, contact, t, y, h)
            g_new = events(seg, t + h, y_new)
            switched = [(contact[i] and g_new[i] < 0) or (not contact[i] and g_new[i] > 0) for i in range(2)]
            if any(switched):
                lo, hi = 0.0, h
                while hi - lo > 1e-11:
                    mid = 0.5 * (lo + hi)
                    gm = events(seg, t + mid, rk4(seg, contact, t, y, mid))
                    sw = [(contact[i] and gm[i] < 0) or (not contact[i] and gm[i] > 0) for i in range(2)]
                    if any(sw):
                        hi = mid
                    else:
                        lo = mid
                y = rk4(seg, contact, t, y, hi)
                t += hi
                gm = events(seg, t, y)
                for i in range(2):
                    if (contact[i] and gm[i] < 0) or (not contact[i] and gm[i] > 0):
                        contact[i] = not contact[i]
                        events_log.append((t, i, contact[i]))
                continue
            y = y_new
            t += h
    while next_out * P['dt_out'] <= path_segments()[-1][3] + 1e-12:
        next_out += 1
    print('%.10f,%.15e,%.15e,%.15e,%.15e,%.15e,%.15e,%d,%d' % (t, *y, contact[0], contact[1]))
    for e in events_log:
        print('# event t_s=%.10f ring=%s on=%d' % (e[0], 'hold_down' if e[1] == 0 else 'guide_ring', e[2]))


if __name__ == '__main__':
    main()
