#!/usr/bin/env python3
"""thermo.csv of `sdpd run` on 2 and 4 MPI ranks against 1 rank, cell by cell.

usage: thermo_agreement.py MPIRUN SDPD WORKDIR SOURCE_DIR

The decomposition changes the order of the pair sums and of the sums over particles, so the runs
agree to round-off, not bit for bit. Each column's difference is measured against a scale:
  - kT, kinetic_energy, density_*, max_speed, pressure, time: the value itself (relative),
  - px, py, pz: 2 E / max|v| of the row (E the kinetic energy; M max|v| for equal speeds): the
    momentum is round-off around zero in most cases,
  - sigma_*, N1, N2: the largest |sigma| component of the row, |pressure| included.
It prints the number of cells whose printed digits differ and each column's largest scaled
difference, and fails if one exceeds BOUND (docs/parallel.md gives the measured values).
"""
import csv
import math
import pathlib
import subprocess
import sys

MPIRUN, SDPD, WORK, SOURCE = sys.argv[1], sys.argv[2], pathlib.Path(sys.argv[3]), pathlib.Path(sys.argv[4])
BOUND = 1e-10
CASES = {
    "poiseuille_2d": [str(SOURCE / "examples/poiseuille_2d/case.toml"), "--set", "time.steps=2000",
                      "--set", "output.thermo_every=100"],
    "noise_3d": [str(SOURCE / "bench/cases/sdpd_noise.toml"), "--set", "system.box=[0.8,0.8,0.8]",
                 "--set", "time.steps=200", "--set", "output.thermo_every=10"],
}
STRESS = {"sigma_xy", "sigma_xz", "sigma_yz", "sigma_yx", "sigma_zx", "sigma_zy", "N1", "N2"}
MOMENTUM = {"px", "py", "pz"}


def run(name, args, ranks):
    out = WORK / f"{name}_np{ranks}"
    subprocess.run([MPIRUN, "-np", str(ranks), "--oversubscribe", SDPD, "run", *args, "--out", str(out), "--no-progress"],
                   check=True, stdout=subprocess.DEVNULL)
    with open(out / "thermo.csv") as f:
        return list(csv.DictReader(f))


def momentum_scale(row):
    e, vmax = float(row["kinetic_energy"]), float(row["max_speed"])
    return 2 * e / vmax if vmax > 0 else 0.0


def scale(column, row):
    if column in MOMENTUM:
        return momentum_scale(row)
    if column in STRESS:
        return max(abs(float(row[c])) for c in STRESS | {"pressure"})
    return abs(float(row[column]))


def compare(name, reference, other, ranks):
    worst, differing, cells = {}, 0, 0
    assert len(reference) == len(other), f"{name}: {len(other)} rows on {ranks} ranks, {len(reference)} on 1"
    for a, b in zip(reference, other):
        for column in a:
            if column == "step":
                continue
            cells += 1
            differing += a[column] != b[column]
            s = scale(column, a)
            d = abs(float(a[column]) - float(b[column]))
            worst[column] = max(worst.get(column, 0.0), d / s if s > 0 else d)
    print(f"{name}, {ranks} ranks: {differing} of {cells} cells print other digits than on 1 rank")
    for column, w in worst.items():
        if w > 0:
            print(f"  {column:<15} {w:.2e}")
    return [f"{name}, {ranks} ranks: {c} differs by {w:.2e} of its scale (bound {BOUND:.0e})"
            for c, w in worst.items() if not w <= BOUND]


def main():
    WORK.mkdir(parents=True, exist_ok=True)
    failures = []
    for name, args in CASES.items():
        reference = run(name, args, 1)
        for ranks in (2, 4):
            failures += compare(name, reference, run(name, args, ranks), ranks)
    for f in failures:
        print(f"FAIL {f}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
