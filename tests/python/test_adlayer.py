"""ctest PythonReader.*: python/adlayer.py on files the adlayer binary writes, checked against the
CSVs the same run writes (docs/python.md). Usage: test_adlayer.py ADLAYER_BINARY SOURCE_DIR WORK_DIR.
Exits 77 (ctest: skipped) with a message when numpy or h5py is missing."""
import math
import os
import shutil
import subprocess
import sys

try:
    import numpy as np
    import h5py  # noqa: F401
except ImportError as e:
    print(f"SKIPPED: {e.name} is missing (Debian: python3-numpy python3-h5py)")
    sys.exit(77)

binary, source, work = sys.argv[1:4]
sys.path.insert(0, os.path.join(source, "python"))
import adlayer  # noqa: E402

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def close(a, b, rtol, what):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    ok = a.shape == b.shape and np.allclose(a, b, rtol=rtol, atol=0.0)
    worst = float(np.max(np.abs(a - b) / np.maximum(np.abs(b), 1e-300))) if a.shape == b.shape else math.inf
    check(ok, f"{what} (shapes {a.shape} {b.shape}, worst relative difference {worst:.2e}, tolerance {rtol:g})")


def run(*args):
    r = subprocess.run([binary, *args], capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        sys.exit(f"adlayer {' '.join(args)} failed ({r.returncode}): {r.stdout}{r.stderr}")


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
run("fd", "--times", "0,1,5", "--set", "fd_points=300", "--out", work)
run("sph", "--times", "0.2,0.5", "--set", "sph_particles=200", "--out", work)
run("grid", "--times", "0.05,0.1", "--set", "grid_points=60", "--out", work)
with open(os.path.join(work, "snap.lua"), "w") as f:
    f.write("set('fd_points', 300)\nsolver('fd')\nadvance_to(1)\nsnapshot('snap.h5')\n"
            "set('sph_particles', 200)\nsolver('sph')\nadvance_to(0.2)\nsnapshot('snap_sph.h5')\n")
run("run", os.path.join(work, "snap.lua"), "--out", work)
# the CSV is written with 10 significant digits: that is the tolerance of every comparison
RTOL = 1e-9

# fd.h5 against fd_t1.csv: the SI values through to_si against the CSV's physical columns
fd = adlayer.load(os.path.join(work, "fd.h5"))
check(fd.kind == "profiles" and fd.solver == "fd", f"fd.h5 is fd profiles ({fd.kind}, {fd.solver})")
check(list(fd.times()) == [0.0, 1.0, 5.0], f"times(fd.h5) = {list(fd.times())}")
csv = np.genfromtxt(os.path.join(work, "fd_t1.csv"), delimiter=",", names=True, skip_header=1)
frame = fd.frames[1]
close(frame["B_tilde"].si(), csv["B_nT"] * 1e-9, RTOL, "fd.h5 B_tilde * to_si = fd_t1.csv B_nT * 1e-9")
close(frame["z_tilde"].si(), csv["z_AU"] * adlayer.AU, RTOL, "fd.h5 z_tilde * to_si = z_AU * AU")
close(frame["rho_tilde"].si(), csv["rho_kg_m3"], RTOL, "fd.h5 rho_tilde * to_si = rho_kg_m3")
close(frame["vd_tilde"].data, csv["vd_tilde"], RTOL, "fd.h5 vd_tilde = fd_t1.csv vd_tilde")
check(frame["B_tilde"].si_unit == "T", f"B_tilde si_unit {frame['B_tilde'].si_unit!r}")
check(fd.parameters.get("alpha0") == 1.0, f"parameters alpha0 = {fd.parameters.get('alpha0')}")
check("fd --times 0,1,5" in fd.provenance.get("command_line", ""), "provenance holds the command line")

# the CSV through load(): units from the fd.h5 next to it
fd_csv = adlayer.load(os.path.join(work, "fd_t1.csv"))
close(fd_csv.frames[0]["B_tilde"].si(), frame["B_tilde"].si(), RTOL, "load(fd_t1.csv) B in T = fd.h5's")
check(fd_csv.frames[0]["B_nT"].si_unit == "T", "B_nT has si_unit T")
summary = adlayer.load(os.path.join(work, "fd_summary.csv"))
close(summary.summary["B_c"].data, fd.summary["B_c"].data, RTOL, "fd_summary.csv B_c = fd.h5 /summary/B_c")
close(summary.times(), fd.times(), 0, "times(fd_summary.csv) = times(fd.h5)")

# sph.h5 against sph_<species>_t0.5.csv: every column, ids and flags exactly
sph = adlayer.load(os.path.join(work, "sph.h5"))
check(sph.kind == "particles" and list(sph.times()) == [0.2, 0.5], f"sph.h5 particles at {list(sph.times())}")
for species in ("ions", "neutrals"):
    path = os.path.join(work, f"sph_{species}_t0.5.csv")
    c = np.genfromtxt(path, delimiter=",", names=True, skip_header=1)
    s = sph.frames[1].species[species]
    for name in ("z_tilde", "rho_tilde", "B_tilde", "vd_tilde", "v_tilde", "mass", "h", "rho_i"):
        close(s[name].data, c[name], RTOL, f"sph.h5 {species}/{name} = {os.path.basename(path)}")
    check(np.array_equal(s["id"].data, c["id"].astype(np.int64)) and s["id"].data.dtype.kind == "i",
          f"{species} ids equal and integer ({s['id'].data.dtype})")
    check(np.array_equal(s["flag"].data, c["flag"].astype(np.int64)), f"{species} flags equal")
    check(s["flag"].attrs.get("flag_meanings") == "cloud boundary bared envelope", "flag_meanings")
    # the same parameters, the same tilde units: sph.h5's factors are fd.h5's
    close([s["z_tilde"].to_si, s["B_tilde"].to_si], [frame["z_tilde"].to_si, frame["B_tilde"].to_si],
          1e-15, f"{species} to_si of z and B = fd.h5's")
ions_csv = adlayer.load(os.path.join(work, "sph_ions_t0.5.csv"))
check(ions_csv.frames[0]["ions"]["B_tilde"].si_unit == "T", "load(sph_ions_t0.5.csv) B_tilde has si_unit T")

# to_splash(sph.h5) writes what adlayer sph wrote to splash/ (the same numbers, 10 digits)
conv = adlayer.to_splash(os.path.join(work, "sph.h5"), os.path.join(work, "splash_from_h5"))
check([os.path.basename(c) for c in conv] == ["sph_0000.csv", "sph_0001.csv"], f"to_splash wrote {conv}")
for c in conv:
    mine = np.genfromtxt(c, delimiter=",", names=True, skip_header=1)
    theirs = np.genfromtxt(os.path.join(work, "splash", os.path.basename(c)), delimiter=",", names=True, skip_header=1)
    for name in mine.dtype.names:
        close(mine[name], theirs[name], RTOL, f"to_splash {os.path.basename(c)} {name} = adlayer sph's")

# a snapshot: the state with units
snap = adlayer.load(os.path.join(work, "snap.h5"))
check(snap.kind == "snapshot" and snap.solver == "fd", f"snap.h5 is an fd snapshot ({snap.kind})")
close(snap.times(), [1.0], 1e-12, "times(snap.h5) = [1]")
check(snap.state["phi"].si_unit == "T m^3/kg" and len(snap.state["phi"]) == 300, "phi: 300 values in T m^3/kg")
# phi = B~/rho~: the snapshot's phi equals B/rho of fd.h5 at t~ = 1 (same run, same parameters)
close(snap.state["phi"].data, frame["B_tilde"].data / frame["rho_tilde"].data, 1e-9, "snapshot phi = B~/rho~")

# grid.h5 against grid_t0.1.csv
grid = adlayer.load(os.path.join(work, "grid.h5"))
gcsv = np.genfromtxt(os.path.join(work, "grid_t0.1.csv"), delimiter=",", names=True, skip_header=1)
check(grid.solver == "grid" and list(grid.times()) == [0.05, 0.1], f"grid.h5 times {list(grid.times())}")
close(grid.frames[1]["B_tilde"].si(), gcsv["B_nT"] * 1e-9, RTOL, "grid.h5 B_tilde * to_si = grid_t0.1.csv B_nT * 1e-9")

# an sph snapshot: its time, its arrays in code units with their SI factors, as splash files
ssph = adlayer.load(os.path.join(work, "snap_sph.h5"))
close(ssph.times(), [0.2], 1e-12, "times(snap_sph.h5) = [0.2]")
check(ssph.state["n_z"].si_unit == "m" and ssph.state["n_id"].data.dtype.kind == "i", "n_z in m, n_id integers")
conv = adlayer.to_splash(os.path.join(work, "snap_sph.h5"), os.path.join(work, "splash_from_snapshot"))
sp = np.genfromtxt(conv[0], delimiter=",", names=True, skip_header=1)
nn = len(ssph.state["n_z"])
close(sp["x"][:nn], ssph.state["n_z"].data, RTOL, "to_splash(snapshot) x of the neutrals = n_z")
check(np.array_equal(sp["itype"], np.r_[np.ones(nn), 2 * np.ones(len(ssph.state["i_z"]))]), "itype 1 then 2")
try:
    adlayer.to_splash(os.path.join(work, "fd.h5"), os.path.join(work, "nothing"))
    check(False, "to_splash(fd.h5) is refused")
except ValueError as e:
    check("splash shows SPH particles" in str(e), f"to_splash(fd.h5) is refused: {e}")

# not an adlayer file: a clear error naming it
bogus = os.path.join(work, "bogus.txt")
with open(bogus, "w") as f:
    f.write("hello\n")
try:
    adlayer.load(bogus)
    check(False, "a text file is refused")
except ValueError as e:
    check(bogus in str(e), f"a text file is refused naming it: {e}")

# quicklook: a PNG with something drawn (more than one colour in the plot area)
try:
    import matplotlib  # noqa: F401
    for src in ("fd.h5", "sph.h5", "snap.h5", "sph_summary.csv"):
        png = adlayer.quicklook(os.path.join(work, src), os.path.join(work, src + ".png"))
        img = matplotlib.pyplot.imread(png)
        colours = len(np.unique(img.reshape(-1, img.shape[-1]), axis=0))
        check(colours > 10, f"quicklook({src}) draws something ({colours} colours)")
except ImportError:
    print("matplotlib missing: quicklook not checked")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
