"""ctest XdmfSidecars.*: the XDMF sidecars (fd.xmf, grid.xmf, sph.xmf) of the binary's HDF5
files are valid XDMF 2 (xmllint against tests/xdmf/Xdmf.dtd) and read back: every HDF DataItem
names a dataset of the HDF5 file next to it with the stated dimensions, number type and
precision; each grid's fields have as many values as its points; the temporal collection's
times are the time groups' t_tilde, in increasing order; every dataset of a time group of the
grid's length is a field. Negative controls: a sidecar with a wrong path, a wrong dimension
or an unknown topology is caught. Usage: test_xdmf.py ADLAYER_BINARY SOURCE_DIR WORK_DIR.
Exits 77 (skipped) without h5py/numpy or xmllint."""
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

try:
    import h5py
    import numpy as np  # noqa: F401
except ImportError as e:
    print(f"SKIPPED: {e.name} is missing (Debian: python3-numpy python3-h5py)")
    sys.exit(77)
if shutil.which("xmllint") is None:
    print("SKIPPED: xmllint is missing (Debian: libxml2-utils)")
    sys.exit(77)

binary, source, work = sys.argv[1:4]
dtd = os.path.join(source, "tests", "xdmf", "Xdmf.dtd")
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def xmllint(path):
    r = subprocess.run(["xmllint", "--noout", "--dtdvalid", dtd, path], capture_output=True, text=True)
    return r.returncode, r.stderr


def problems(xmf):
    """Everything wrong with a sidecar as read back against its HDF5 file (empty: none)."""
    out = []
    root = ET.parse(xmf).getroot()
    folder = os.path.dirname(xmf)
    h5files = {}

    def dataset(item):
        name, path = item.text.strip().split(":", 1)
        f = h5files.setdefault(name, h5py.File(os.path.join(folder, name), "r"))
        return f, path

    for item in root.iter("DataItem"):
        dims = tuple(int(d) for d in item.get("Dimensions").split())
        if item.get("Format") == "HDF":
            f, path = dataset(item)
            if path not in f:
                out.append(f"{path}: not in the HDF5 file")
                continue
            d = f[path]
            if d.shape != dims:
                out.append(f"{path}: Dimensions {dims}, the dataset {d.shape}")
            kind = "Int" if d.dtype.kind in "iu" else "Float"
            if item.get("NumberType") != kind or int(item.get("Precision")) != d.dtype.itemsize:
                out.append(f"{path}: {item.get('NumberType')}/{item.get('Precision')} for {d.dtype}")
        else:
            if len(item.text.split()) != int(np.prod(dims)):
                out.append(f"inline DataItem of {len(item.text.split())} values, Dimensions {dims}")
    for grid in root.iter("Grid"):
        if grid.get("GridType", "Uniform") != "Uniform":
            continue
        topo = grid.find("Topology")
        points = (int(topo.get("NumberOfElements")) if topo.get("TopologyType") == "Polyvertex" else
                  int(np.prod([int(d) for d in topo.get("Dimensions").split()])))
        geometry = grid.find("Geometry").findall("DataItem")
        fields = {a.get("Name"): a.find("DataItem") for a in grid.findall("Attribute")}
        for name, item in fields.items():
            if int(np.prod([int(d) for d in item.get("Dimensions").split()])) != points:
                out.append(f"{grid.get('Name')}/{name}: not {points} values")
        f, coord = dataset(geometry[0])
        group = f[coord.rsplit("/", 1)[0]]
        for name, d in group.items():
            if name != "z_tilde" and d.shape == (points,) and name not in fields:
                out.append(f"{group.name}/{name} is not a field of the sidecar")
    temporal = [g for g in root.iter("Grid") if g.get("CollectionType") == "Temporal"]
    if len(temporal) != 1:
        out.append(f"{len(temporal)} temporal collections, not 1")
    else:
        steps = list(temporal[0])
        times = [float(s.find("Time").get("Value")) for s in steps]
        if times != sorted(times) or len(set(times)) != len(times):
            out.append(f"times {times} do not increase")
        for s, t in zip(steps, times):
            item = s.find(".//Geometry/DataItem")
            f, coord = dataset(item)
            group = coord.split("/")[1] + "/" + coord.split("/")[2]  # profiles/t_0000 or particles/t_0000
            if abs(f[group].attrs["t_tilde"] - t) > 1e-15 * max(1.0, abs(t)):
                out.append(f"{group}: Time {t}, t_tilde {f[group].attrs['t_tilde']}")
    for f in h5files.values():
        f.close()
    return out


def run(*args):
    r = subprocess.run([binary, *args], capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        sys.exit(f"adlayer {' '.join(args)} failed ({r.returncode}): {r.stdout}{r.stderr}")


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
run("fd", "--times", "0.5,2,10,20", "--set", "fd_points=120", "--out", work)
run("grid", "--times", "0.05,0.1", "--set", "grid_points=60", "--out", work)
run("sph", "--times", "0.1,0.3", "--set", "sph_particles=100", "--set", "energy_equation=true", "--out", work)

for name, steps, grids in (("fd", 4, 4), ("grid", 2, 2), ("sph", 2, 4)):
    xmf = os.path.join(work, name + ".xmf")
    check(os.path.exists(xmf), f"{name}.xmf written next to {name}.h5")
    rc, err = xmllint(xmf)
    check(rc == 0, f"xmllint --dtdvalid Xdmf.dtd {name}.xmf: {rc} {err.strip()[:300]}")
    found = problems(xmf)
    check(not found, f"{name}.xmf reads back against {name}.h5: {found[:5]}")
    root = ET.parse(xmf).getroot()
    temporal = next(g for g in root.iter("Grid") if g.get("CollectionType") == "Temporal")
    uniform = [g for g in root.iter("Grid") if g.get("GridType") == "Uniform"]
    check(len(temporal) == steps and len(uniform) == grids,
          f"{name}.xmf: {len(temporal)} time steps (want {steps}), {len(uniform)} grids (want {grids})")
    fields = {a.get("Name") for a in uniform[0].findall("Attribute")}
    want = {"B_tilde", "rho_tilde", "vd_tilde"} | ({"flag", "id", "T_K"} if name == "sph" else set())
    check(want <= fields, f"{name}.xmf fields include {sorted(want)}: {sorted(fields)}")

# negative controls: the checks above can fail
fd = open(os.path.join(work, "fd.xmf")).read()
for label, bad, catch in (
        ("a path not in the file", fd.replace("/t_0001/B_tilde", "/t_0001/B_missing", 1), "problems"),
        ("a wrong dimension", fd.replace('Dimensions="120"', 'Dimensions="119"', 1), "problems"),
        ("an unknown topology", fd.replace("3DRectMesh", "3DBogusMesh", 1), "xmllint"),
        ("times out of order", fd.replace('<Time Value="2"/>', '<Time Value="30"/>', 1), "problems")):
    path = os.path.join(work, "bad.xmf")
    with open(path, "w") as f:
        f.write(bad)
    caught = xmllint(path)[0] != 0 if catch == "xmllint" else bool(problems(path))
    check(bad != fd and caught, f"a sidecar with {label} is caught ({catch})")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
