#!/usr/bin/env python3
"""Start-up Poiseuille flow of an Oldroyd-B fluid: sdpd's centreline velocity and profiles against the
series of Waters & King (1970).

Usage: plot.py [OUT_DIR]   (default out/waters_king_2d; the folder written by `sdpd run ... --out`)

The centreline velocity is the mean v_x of the two middle lattice rows of every snapshot, the profiles
come from the snapshots nearest to t = 0.25, 0.5 and 1 (in rho L^2/eta0), each against the series at the
same rows. Parameters are read from resolved.toml. Uses python/sdpd_plot (found through the relative path below).
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from sdpd_plot import analytic, channel, out_dir, read_resolved, read_vtp, snapshot_files  # noqa: E402
from sdpd_plot.style import panels, save  # noqa: E402


def main():
    out = out_dir("out/waters_king_2d")
    case = read_resolved(out)
    width = case["system"]["box"][1]
    rho = case["fluid"]["density"]
    eta_s = case["fluid"]["shear_viscosity"]
    eta_p = case["viscoelastic"]["polymer_viscosity"]
    eta0 = eta_s + eta_p
    tau = case["viscoelastic"]["relaxation_time"]
    g = case["body_force"]["acceleration"][0]
    elasticity, beta = tau * eta0 / (rho * width ** 2), eta_s / eta0
    u0, t0 = rho * g * width ** 2 / (8 * eta0), rho * width ** 2 / eta0
    bins = round(width / case["lattice"]["spacing"])
    snaps = snapshot_files(out)
    times, centre, rows = [], [], []
    for t, path in snaps:
        yc, vx = channel.binned_vx(read_vtp(path), width, bins)
        times.append(t / t0)
        centre.append(0.5 * (vx[bins // 2 - 1] + vx[bins // 2]) / u0)
        rows.append((yc, vx / u0))
    times, centre = np.array(times), np.array(centre)
    yc_mid = 0.5 * (rows[0][0][bins // 2 - 1] + rows[0][0][bins // 2]) / width
    fig, (ax, bx) = panels(f"Start-up Poiseuille flow, Oldroyd-B (E = {elasticity:.4g}, β = {beta:.4g})",
                           [("t η₀ / (ρ L²)", "u_centre / U₀"), ("y / L", "u / U₀")])
    tt = np.linspace(0, times.max(), 400)
    ax.plot(tt, [analytic.waters_king(yc_mid, t, elasticity, beta) for t in tt], "k", label="Waters & King")
    ax.plot(times, centre, "o", ms=3, label="sdpd")
    k = int(np.argmax(centre))
    print(f"largest centreline velocity {centre[k]:.4f} U0 at t = {times[k]:.3f} (snapshots every "
          f"{times[1] - times[0]:.3g})")
    ax.legend()
    yy = np.linspace(0, 1, 201)
    for t_want, colour in zip((0.25, 0.5, 1.0), ("tab:blue", "tab:orange", "tab:green")):
        j = int(np.argmin(abs(times - t_want)))
        yc, u = rows[j]
        ref = analytic.waters_king(yc / width, times[j], elasticity, beta)
        err = np.sqrt(np.mean((u - ref) ** 2))
        print(f"t = {times[j]:.4g}: L2 error of the profile / U0 = {err:.4f}")
        bx.plot(yy, analytic.waters_king(yy, times[j], elasticity, beta), color=colour)
        bx.plot(yc / width, u, "o", ms=3, color=colour, label=f"t = {times[j]:.3g} (L2/U₀ {err:.3f})")
    bx.legend()
    save(fig, os.path.join(out, "waters_king_2d.png"))


if __name__ == "__main__":
    main()
