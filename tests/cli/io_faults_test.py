#!/usr/bin/python3
"""Faults of the output files of `sdpd run` (CTest cli.io_faults).

Usage: io_faults_test.py SDPD WORKDIR

1. A full disk (a file size limit, `ulimit -f`, with SIGXFSZ ignored: writes then fail as on a full
   disk, also for root) while the checkpoint or the trajectory is written: exit code 1 and one line
   "error: FILE: ...: File too large", no crash and no raw HDF5 message; the previous checkpoint is
   unchanged, no checkpoint.h5.tmp is left, and the run continues from that checkpoint.
2. Bytes flipped in a frame of trajectory.h5: the restart says so in a warning, moves the file to
   trajectory.h5.damaged and starts a new trajectory.
3. A restart into a folder whose thermo.csv is not sdpd's is refused before anything is written:
   resolved.toml there is unchanged.
4. `--out ''` is a bad option value: exit code 2 and a message naming --out; a directory that cannot
   be created (a file named snapshots in its place) is named, with its role and the reason.
"""
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

SDPD, WORK = sys.argv[1], sys.argv[2]
CASE = """[system]
dimension = 2
box = [6.0, 6.0]
seed = 3
[fluid]
kT = 0.001
shear_viscosity = 0.5
eos = { type = "tait", sound_speed = 5.0, background_pressure = 1.0 }
[initial]
velocity = "maxwell_boltzmann"
[time]
steps = 20
[output]
thermo_every = 5
checkpoint_every = 10
trajectory_every = 5
"""
CASE_PATH = os.path.join(WORK, "case.toml")

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def sdpd(out, *args, file_limit_kib=None):
    """Runs sdpd run CASE --out OUT ARGS..., with a file size limit if given; returns the result."""
    cmd = [SDPD, "run", CASE_PATH, "--out", out, "--no-progress", *args]
    if file_limit_kib is not None:
        # The shell ignores SIGXFSZ (inherited by sdpd), so that a write past the limit fails with EFBIG.
        cmd = ["bash", "-c", f"trap '' XFSZ; ulimit -f {file_limit_kib}; exec \"$@\"", "bash", *cmd]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=60)


def expect_one_error_line(r, what, file_name):
    check(r.returncode == 1, f"{what}: exit code {r.returncode}, expected 1\n{r.stderr}")
    lines = r.stderr.splitlines()
    check(len(lines) == 1 and lines[0].startswith("error: ") and file_name in lines[0] and "File too large" in lines[0],
          f"{what}: one error line naming {file_name} and the system's message:\n{r.stderr}")
    check("18446744073709551615" not in r.stderr, f"{what}: no raw HDF5 message")


def full_disk():
    out = os.path.join(WORK, "full_disk")
    r = sdpd(out, "--set", "output.trajectory_every=0")
    check(r.returncode == 0, f"first run: exit code {r.returncode}\n{r.stderr}")
    checkpoint = os.path.join(out, "checkpoint.h5")
    with open(checkpoint, "rb") as f:
        before = f.read()
    # The checkpoint of step 30 cannot be written: the limit is below its size.
    r = sdpd(out, "--set", "output.trajectory_every=0", "--set", "time.steps=30", "--restart", checkpoint,
             file_limit_kib=len(before) // 2048)
    expect_one_error_line(r, "checkpoint on a full disk", "checkpoint.h5.tmp")
    with open(checkpoint, "rb") as f:
        check(f.read() == before, "the previous checkpoint is unchanged")
    check(not os.path.exists(checkpoint + ".tmp"), "no partial checkpoint.h5.tmp is left")
    r = sdpd(out, "--set", "output.trajectory_every=0", "--set", "time.steps=30", "--restart", checkpoint)
    check(r.returncode == 0, f"the run continues from the previous checkpoint: exit code {r.returncode}\n{r.stderr}")

    # The trajectory grows past the limit (a frame is 6 kB) before the first checkpoint.
    out = os.path.join(WORK, "full_disk_trajectory")
    r = sdpd(out, "--set", "output.trajectory_every=1", "--set", "output.checkpoint_every=0", file_limit_kib=40)
    expect_one_error_line(r, "trajectory on a full disk", "trajectory.h5")


def damaged_trajectory():
    out = os.path.join(WORK, "damaged_trajectory")
    r = sdpd(out)
    check(r.returncode == 0, f"first run: exit code {r.returncode}\n{r.stderr}")
    h5 = os.path.join(out, "trajectory.h5")
    with h5py.File(h5, "r+") as f:
        value = f["particles/all/position/value"]
        frame = value[1].copy()
        raw = frame.view(np.uint8).reshape(-1)
        raw[100:120] ^= 0xFF  # 20 bytes of the positions of frame 1 (step 5)
        value[1] = frame
    r = sdpd(out, "--set", "time.steps=30", "--restart", os.path.join(out, "checkpoint.h5"))
    check(r.returncode == 0, f"restart: exit code {r.returncode}\n{r.stderr}")
    check(f"warning: {h5}: frame 1 (step 5) does not match its checksum: the file is corrupt; moved to {h5}.damaged"
          in r.stderr, f"restart warns of the damaged frame:\n{r.stderr}")
    check(os.path.exists(h5 + ".damaged"), "the damaged trajectory is kept aside")
    with h5py.File(h5, "r") as f:
        check(list(f["particles/all/position/step"][:]) == [20, 25, 30], "a new trajectory starts at the checkpoint")


def foreign_thermo():
    source = os.path.join(WORK, "damaged_trajectory", "checkpoint.h5")
    out = os.path.join(WORK, "foreign_thermo")
    os.makedirs(out)
    with open(os.path.join(out, "thermo.csv"), "w") as f:
        f.write("time,something_else\n0,1\n")
    resolved = os.path.join(out, "resolved.toml")
    with open(resolved, "w") as f:
        f.write("# not written by this run\n")
    r = sdpd(out, "--set", "time.steps=40", "--restart", source)
    check(r.returncode == 1 and "thermo.csv: its header is not the one this sdpd writes" in r.stderr,
          f"a foreign thermo.csv is refused: exit code {r.returncode}\n{r.stderr}")
    with open(resolved) as f:
        check(f.read() == "# not written by this run\n", "resolved.toml is unchanged by the refused restart")


def directories():
    r = sdpd("")
    check(r.returncode == 2 and r.stderr == "error: --out '': an empty path; give the output directory (default: out)\n",
          f"--out '' is a bad option value: exit code {r.returncode}\n{r.stderr}")
    out = os.path.join(WORK, "snapshots_is_a_file")
    os.makedirs(out)
    snapshots = os.path.join(out, "snapshots")
    open(snapshots, "w").close()
    r = sdpd(out, "--set", "output.snapshot_every=5")
    check(r.returncode == 1 and r.stderr == f"error: {snapshots}: cannot create the snapshot directory: Not a directory\n",
          f"a file in the place of snapshots/ is named: exit code {r.returncode}\n{r.stderr}")


shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
with open(CASE_PATH, "w") as f:
    f.write(CASE)
full_disk()
damaged_trajectory()
foreign_thermo()
directories()
if failures:
    sys.exit(f"{len(failures)} checks failed")
print("all checks passed")
