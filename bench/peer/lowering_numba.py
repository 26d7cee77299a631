#!/usr/bin/env python3
"""The thesis-ss5 reference lowering as a plain Python/numba program.

A peer for the performance comparison in docs/performance.md ("Against a
Python peer"), written as an engineer would write it with numpy and numba:
the same physics as `liftsim run thesis-ss5` at reduced dimension (a 1-D
vertical payload under a crane tip that only heaves), read from the same
scenario file. See bench/peer/README.md for what it leaves out.

    python3 bench/peer/lowering_numba.py [--scenario FILE] [--duration S] [--json]

Prints the compile time (numba JIT of the step loop and the tip
precomputation, measured on a short warm-up call), the run time (the
300 s simulation after compilation, tip precomputation included), each as
wall clock and as this process's CPU time, and the tension statistics
(over every step, as liftsim's metrics).
"""

import argparse
import json
import math
import os
import sys
import time
import tomllib

import numpy as np
from numba import njit

G = 9.80665  # standard gravity, as liftsim's scenario builder uses
REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


# ---------------------------------------------------------------- scenario


def load_scenario(path):
    with open(path, "rb") as f:
        s = tomllib.load(f)
    return s


def pm_realisation(sea, rng):
    """Pierson-Moskowitz, random frequency within each of N equal bins on
    [0.5, 3] wp, amplitude sqrt(2 E_i) with E_i the bin's exact variance."""
    hs, wp, n = sea["hs_m"], sea["wp_rad_s"], sea["components"]
    wmin = sea.get("omega_min_rad_s", 0.5 * wp)
    wmax = sea.get("omega_max_rad_s", 3.0 * wp)
    dw = (wmax - wmin) / n
    cum = lambda w: hs * hs / 16.0 * math.exp(-1.25 * (wp / w) ** 4)
    omega = np.empty(n)
    amp = np.empty(n)
    phase = np.empty(n)
    for i in range(n):
        lo, hi = wmin + i * dw, wmin + (i + 1) * dw
        omega[i] = wmin + (i + rng.random()) * dw
        amp[i] = math.sqrt(2.0 * (cum(hi) - cum(lo)))
        phase[i] = 2.0 * math.pi * rng.random()
    k = omega**2 / G  # deep water
    return omega, amp, phase, k


def rao_at(table, dof, heading_deg, omega):
    """Complex RAO of one DOF at a heading (linear between the two nearest
    tabulated headings) and at the given frequencies (linear in omega on the
    real and imaginary parts, zero above the table)."""
    hs = np.asarray(table["heading_deg"])
    ws = np.asarray(table["omega_rad_s"])
    re = np.asarray(table["rao"][dof]["re"])
    im = np.asarray(table["rao"][dof]["im"])
    h = heading_deg % 360.0
    j = int(np.searchsorted(hs, h, side="right") - 1)
    j1 = (j + 1) % len(hs)
    span = (hs[j1] - hs[j]) % 360.0 or 360.0
    f = ((h - hs[j]) % 360.0) / span
    row_re = (1 - f) * re[j] + f * re[j1]
    row_im = (1 - f) * im[j] + f * im[j1]
    return np.interp(omega, ws, row_re, right=0.0) + 1j * np.interp(omega, ws, row_im, right=0.0)


def reference_plan(op, height):
    """The operator's clearance of the payload bottom above still water as
    straight lines (hold / splash / lower phases) with the speed changes
    ramped at max_accel, centred on the phase boundaries. Returns the
    boundaries' times, the speed jumps (down positive) and ramp lengths."""
    c = op.get("initial_clearance_m", 5.0)
    t = 0.0
    times, speeds = [], []
    for ph in op["phases"]:
        kind = ph["kind"]
        if kind == "hold":
            v, dur = 0.0, ph["duration_s"]
        elif kind == "splash":
            v = ph["speed_m_s"]
            target = -(height + ph.get("margin_m", 1.0))
            dur = (c - target) / v
        elif kind == "lower":
            v = ph["speed_m_s"]
            dur = (c + ph["to_depth_m"]) / v
        else:
            raise SystemExit(f"phase kind {kind!r} not in this peer")
        times.append(t)
        speeds.append(v)
        c -= v * dur
        t += dur
    times.append(t)
    speeds.append(0.0)  # hold after the last phase
    ramp = op.get("transitions", "ramp") == "ramp"
    a = op.get("max_accel_m_s2", 0.2)
    tk, dv, tau = [], [], []
    prev = speeds[0]  # t = 0 starts at the first phase's speed
    for k in range(1, len(times)):
        d = speeds[k] - prev
        if d != 0.0:
            tk.append(times[k])
            dv.append(d)
            tau.append(abs(d) / a if ramp else 0.0)
        prev = speeds[k]
    return (op.get("initial_clearance_m", 5.0), speeds[0],
            np.array(tk), np.array(dv), np.array(tau))


# ---------------------------------------------------------------- numba part


@njit(cache=False)
def tip_heave(n_half, half_dt, z_rest, omega, c_re, c_im):
    """Crane-tip NED z and its rate at t = j dt/2, j = 0..n_half-1, from the
    tip's vertical transfer function c = (RAO_3 + RAO_4 r_y - RAO_5 r_x) a e^{i phi}."""
    z = np.empty(n_half)
    w = np.empty(n_half)
    for j in range(n_half):
        t = j * half_dt
        s0 = 0.0
        s1 = 0.0
        for i in range(omega.size):
            ct = math.cos(omega[i] * t)
            st = math.sin(omega[i] * t)
            re = c_re[i] * ct - c_im[i] * st
            im = c_re[i] * st + c_im[i] * ct
            s0 += re
            s1 -= omega[i] * im
        z[j] = z_rest + s0
        w[j] = s1
    return z, w


@njit(cache=False)
def clearance_at(t, c0, v0, tk, dv, tau):
    """Reference clearance (up) and its rate at t."""
    c = c0 - v0 * t
    v = v0
    for k in range(tk.size):
        if tau[k] == 0.0:
            if t > tk[k]:
                c -= dv[k] * (t - tk[k])
                v += dv[k]
        else:
            s = t - (tk[k] - 0.5 * tau[k])
            if s > 0.0:
                if s < tau[k]:
                    c -= dv[k] * s * s / (2.0 * tau[k])
                    v += dv[k] * s / tau[k]
                else:
                    c -= dv[k] * (s - 0.5 * tau[k])
                    v += dv[k]
    return c, -v


@njit(cache=False)
def deriv(y, t, z_tip, w_tip, lref0, t0, lrate, lff, p, amp, omega, kw, psi, out):
    """Right-hand side of the 4-state payload-wire-winch system (NED z down).
    y = [z, w, l, l_dot]; p = packed parameters; wave sums at the payload."""
    m, ea, zeta_w, ld, kv, kp, md, rho, cd, d, ew = (
        p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8], p[9], p[10])
    z, w, l, l_dot = y[0], y[1], y[2], y[3]
    r = 0.5 * d
    # wave elevation at the payload (up) and its rate
    zeta = 0.0
    zeta_dot = 0.0
    cs = np.empty(omega.size)
    sn = np.empty(omega.size)
    for i in range(omega.size):
        th = omega[i] * t + psi[i]
        c = math.cos(th)
        s = math.sin(th)
        cs[i] = c
        sn[i] = s
        zeta += amp[i] * c
        zeta_dot -= amp[i] * omega[i] * s
    # hydrodynamics of the sphere (submergence h of its lowest point)
    h = zeta + z + r
    h_dot = zeta_dot + w
    f_hyd = 0.0
    added = 0.0
    if h > 0.0:
        if h > d:
            h = d
        vol = math.pi / 3.0 * h * h * (3.0 * r - h)
        area = math.pi * h * (d - h) if h <= r else math.pi * r * r
        added = 0.5 * rho * vol
        da_dh = 0.5 * rho * math.pi * h * (d - h)
        # water kinematics at the submerged part's centroid (Wheeler, deep)
        zc = z + 3.0 * (2.0 * r - h) ** 2 / (4.0 * (3.0 * r - h))
        zs = zc + zeta
        w_up = 0.0
        a_up = 0.0
        if zs >= 0.0:
            for i in range(omega.size):
                e = amp[i] * omega[i] * math.exp(-kw[i] * zs)
                w_up -= e * sn[i]
                a_up -= e * omega[i] * cs[i]
        vr = -w_up - w  # NED relative velocity
        f_hyd = (-rho * G * vol
                 + 0.5 * rho * cd * area * abs(vr) * vr
                 + (rho * vol + added) * (-a_up))
        if h_dot > 0.0:
            f_hyd -= da_dh * h_dot * h_dot
    # wire
    k = ea / l
    e = ld + (z - z_tip) - l
    e_dot = (w - w_tip) - l_dot
    ten = 0.0
    if e > 0.0:
        ten = k * e + 2.0 * zeta_w * math.sqrt(k * m) * e_dot
        if ten < 0.0:
            ten = 0.0
    f_w = ten * (1.0 + max(e, 0.0) / (2.0 * l))
    # winch: position loop -> speed loop, load feed-forward
    lref = lref0 + lrate * (t - t0)
    v_ref = lff + kp * (lref - l)
    f_m = kv * (v_ref - l_dot) - f_w
    out[0] = w
    out[1] = (m * G - ten + f_hyd) / (m + added)
    out[2] = l_dot
    out[3] = (f_w + f_m) / md
    return ten


@njit(cache=False)
def simulate(n_steps, dt, rec_every, y0, l0, c0_plan, v0, tk, dv, tau,
             z_tip, w_tip, p, amp, omega, kw, psi):
    """RK4 at dt; control once per step (mode none, position feed-forward,
    reference held to first order); samples every rec_every steps; tension
    statistics over every step."""
    y = y0.copy()
    k1 = np.empty(4)
    k2 = np.empty(4)
    k3 = np.empty(4)
    k4 = np.empty(4)
    tmp = np.empty(4)
    n_rec = n_steps // rec_every + 1
    rec = np.empty((n_rec, 5))
    t_max = -1e300
    t_min = 1e300
    s1 = 0.0
    s2 = 0.0
    c0 = clearance_at(0.0, c0_plan, v0, tk, dv, tau)[0]
    for n in range(n_steps + 1):
        t = n * dt
        c, c_rate = clearance_at(t, c0_plan, v0, tk, dv, tau)
        lref = l0 + (c0 - c)
        lrate = -c_rate
        ten = deriv(y, t, z_tip[2 * n], w_tip[2 * n], lref, t, lrate, lrate,
                    p, amp, omega, kw, psi, k1)
        t_max = max(t_max, ten)
        t_min = min(t_min, ten)
        s1 += ten
        s2 += ten * ten
        if n % rec_every == 0:
            j = n // rec_every
            rec[j, 0] = t
            rec[j, 1] = -y[0]
            rec[j, 2] = ten
            rec[j, 3] = y[2]
            rec[j, 4] = -z_tip[2 * n]
        if n == n_steps:
            break
        for i in range(4):
            tmp[i] = y[i] + 0.5 * dt * k1[i]
        deriv(tmp, t + 0.5 * dt, z_tip[2 * n + 1], w_tip[2 * n + 1], lref, t, lrate,
              lrate, p, amp, omega, kw, psi, k2)
        for i in range(4):
            tmp[i] = y[i] + 0.5 * dt * k2[i]
        deriv(tmp, t + 0.5 * dt, z_tip[2 * n + 1], w_tip[2 * n + 1], lref, t, lrate,
              lrate, p, amp, omega, kw, psi, k3)
        for i in range(4):
            tmp[i] = y[i] + dt * k3[i]
        deriv(tmp, t + dt, z_tip[2 * n + 2], w_tip[2 * n + 2], lref, t, lrate,
              lrate, p, amp, omega, kw, psi, k4)
        for i in range(4):
            y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
    cnt = n_steps + 1
    mean = s1 / cnt
    std = math.sqrt(max(s2 / cnt - mean * mean, 0.0))
    return rec, t_max, t_min, mean, std


# ---------------------------------------------------------------- driver


def setup(scenario_path, duration):
    s = load_scenario(scenario_path)
    sim, sea, ves, wire, winch, pay, op = (
        s["simulation"], s["sea"], s["vessel"], s["wire"], s["winch"], s["payload"],
        s["operation"])
    dt = sim["dt_s"]
    duration = sim["duration_s"] if duration is None else duration
    n_steps = int(round(duration / dt))
    rec_every = max(1, int(round(sim.get("output_interval_s", dt) / dt)))

    rng = np.random.default_rng(sea.get("seed", 0))
    omega, amp, phase, kw = pm_realisation(sea, rng)
    beta = math.radians(sea["heading_deg"])

    rao_path = os.path.join(os.path.dirname(scenario_path), ves["rao_file"])
    with open(rao_path) as f:
        table = json.load(f)
    rel = sea["heading_deg"] - ves.get("heading_deg", 0.0)
    rx, ry, rz = s["crane"]["tip_body_m"]
    h3 = rao_at(table, "heave", rel, omega)
    h4 = rao_at(table, "roll", rel, omega)
    h5 = rao_at(table, "pitch", rel, omega)
    ctip = (h3 + h4 * ry - h5 * rx) * amp * np.exp(1j * phase)

    # tip rest position in NED (vessel at the origin, heading psi0)
    psi0 = math.radians(ves.get("heading_deg", 0.0))
    xp = rx * math.cos(psi0) - ry * math.sin(psi0)
    yp = rx * math.sin(psi0) + ry * math.cos(psi0)
    psi_wave = phase - kw * (xp * math.cos(beta) + yp * math.sin(beta))

    d = pay["diameter_m"]
    m = pay["mass_kg"]
    rho = pay.get("water_density_kg_m3", 1025.0)
    area = math.pi * wire["diameter_m"] ** 2 / 4.0
    ea = wire["e_pa"] * area
    hang_surface = -rz - 0.5 * d
    l_deck = wire["length_at_surface_m"] - hang_surface
    md = winch["drum_inertia_kg_m2"] / winch["drum_radius_m"] ** 2
    p = np.array([m, ea, wire.get("damping_ratio", 0.02), l_deck, winch["kv"], winch["kp"],
                  md, rho, pay.get("cd", 1.0), d, 0.0])

    c0, v0, tk, dv, tau = reference_plan(op, d)
    # start: hanging at rest in equilibrium, bottom c0 above still water
    hang = -rz - c0 - 0.5 * d
    l0 = (hang + l_deck) / (1.0 + m * G / ea)
    return dict(dt=dt, n_steps=n_steps, rec_every=rec_every, omega=omega, amp=amp,
                kw=kw, psi=psi_wave, ctip=ctip, z_rest=rz, p=p, l0=l0, ea=ea,
                l_deck=l_deck, m=m, c0=c0, v0=v0, tk=tk, dv=dv, tau=tau)


def run(cfg, n_steps):
    z_tip, w_tip = tip_heave(2 * n_steps + 1, 0.5 * cfg["dt"], cfg["z_rest"], cfg["omega"],
                             cfg["ctip"].real.copy(), cfg["ctip"].imag.copy())
    l0 = cfg["l0"]
    # equilibrium under the tip at t = 0, moving with it
    z0 = z_tip[0] + (l0 - cfg["l_deck"]) + cfg["m"] * G * l0 / cfg["ea"]
    y0 = np.array([z0, w_tip[0], l0, 0.0])
    return simulate(n_steps, cfg["dt"], cfg["rec_every"], y0, l0, cfg["c0"], cfg["v0"],
                    cfg["tk"], cfg["dv"], cfg["tau"], z_tip, w_tip, cfg["p"], cfg["amp"],
                    cfg["omega"], cfg["kw"], cfg["psi"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default=os.path.join(REPO, "data/scenarios/thesis-ss5.toml"))
    ap.add_argument("--duration", type=float, default=300.0,
                    help="simulated seconds (liftsim: --set simulation.duration_s=300)")
    ap.add_argument("--csv", help="write the samples (t, payload z up, tension, payout, tip z up)")
    ap.add_argument("--json", action="store_true", help="one JSON line instead of text")
    a = ap.parse_args()

    clk = lambda: (time.perf_counter(), time.process_time())
    t0, c0 = clk()
    cfg = setup(a.scenario, a.duration)
    t1, c1 = clk()
    run(cfg, 2)  # JIT-compiles tip_heave, deriv, simulate, clearance_at
    t2, c2 = clk()
    rec, tmax, tmin, tmean, tstd = run(cfg, cfg["n_steps"])
    t3, c3 = clk()
    if a.csv:
        np.savetxt(a.csv, rec, delimiter=",", header="t_s,payload_z_up_m,wire_tension_n,"
                   "winch_payout_m,tip_z_up_m", comments="")
    out = dict(setup_s=t1 - t0, compile_s=t2 - t1, run_s=t3 - t2,
               compile_cpu_s=c2 - c1, run_cpu_s=c3 - c2,
               steps=cfg["n_steps"], samples=len(rec), max_wire_tension_n=tmax,
               min_wire_tension_n=tmin, mean_wire_tension_n=tmean, std_wire_tension_n=tstd)
    if a.json:
        print(json.dumps(out))
    else:
        print(f"setup {out['setup_s']:.3f} s, compile {out['compile_s']:.3f} s "
              f"({out['compile_cpu_s']:.3f} s CPU), run {out['run_s']:.3f} s "
              f"({out['run_cpu_s']:.3f} s CPU; {cfg['n_steps']} steps, {len(rec)} samples)")
        print(f"tension max {tmax/1e3:.1f} kN, min {tmin/1e3:.1f} kN, "
              f"mean {tmean/1e3:.1f} kN, std {tstd/1e3:.1f} kN")


if __name__ == "__main__":
    sys.exit(main())
