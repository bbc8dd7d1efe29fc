"""Read adlayer's files into numpy arrays with units (docs/python.md, docs/file-format.md).

    import adlayer
    run = adlayer.load("out/fig2/fd.h5")        # fd.h5, grid.h5, sph.h5, a snapshot or a CSV
    run.times()                                 # t~ of every output time, in order
    B = run.frames[-1]["B_tilde"]               # a Quantity: .data, .unit, .si_unit, .to_si
    B.si()                                      # in tesla
    adlayer.quicklook("out/fig2/fd.h5", "fd.png")

Needs numpy; HDF5 files need h5py (Debian python3-h5py); quicklook needs matplotlib.
Run as a script: `python3 python/adlayer.py info FILE`, `... quicklook FILE OUT.png` or
`... splash sph.h5|SNAPSHOT OUT_DIR` (files for splash, docs/splash.md).
"""
from __future__ import annotations

import math
import os
import re
import sys
from dataclasses import dataclass, field

import numpy as np

AU = 1.495978707e11  # m
YR = 3.15576e7  # s (Julian year)
TILDE = "1 (tilde units, eq. 15)"
FLAG_MEANINGS = ["cloud", "boundary", "bared", "envelope"]

# The physical columns of the CSVs (solver/io/csv.cpp): name -> (unit, si_unit, to_si, tilde twin).
_PHYSICAL = {
    "z_AU": ("AU", "m", AU, "z_tilde"),
    "rho_kg_m3": ("kg/m^3", "kg/m^3", 1.0, "rho_tilde"),
    "B_nT": ("nT", "T", 1e-9, "B_tilde"),
    "vd_m_s": ("m/s", "m/s", 1.0, "vd_tilde"),
    "v_m_s": ("m/s", "m/s", 1.0, "v_tilde"),
}
_SI_OF_TILDE = {"z_tilde": "m", "sigma_tilde": "kg/m^2", "rho_tilde": "kg/m^3", "B_tilde": "T",
                "vd_tilde": "m/s", "v_tilde": "m/s", "h": "m", "mass": "kg/m^2"}


@dataclass
class Quantity:
    """An array and what it means: value_SI = data * to_si (to_si is NaN where unknown)."""
    data: np.ndarray
    unit: str = "unknown"
    si_unit: str = "unknown"
    to_si: float = math.nan
    description: str = ""
    attrs: dict = field(default_factory=dict)  # any further attributes (flag_meanings, ...)

    def si(self) -> np.ndarray:
        if self.si_unit == "unknown" or not math.isfinite(self.to_si):
            raise ValueError(f"no SI factor for this quantity ({self.description or self.unit})")
        return self.data * self.to_si

    def __len__(self):
        return len(self.data)

    def __repr__(self):
        return (f"Quantity({len(self.data)} values, unit={self.unit!r}, si_unit={self.si_unit!r}, "
                f"to_si={self.to_si:.6g})")


@dataclass
class Frame:
    """One output time: profile fields by name, or (particles) one dict per species."""
    t_tilde: float
    t_yr: float
    fields: dict = field(default_factory=dict)
    species: dict = field(default_factory=dict)  # "ions"/"neutrals" -> {name: Quantity}
    attrs: dict = field(default_factory=dict)

    def __getitem__(self, name):
        if name in self.fields:
            return self.fields[name]
        if name in self.species:
            return self.species[name]
        raise KeyError(f"{name!r} is not in this frame; it has {sorted(self.fields) + sorted(self.species)}")


@dataclass
class Output:
    """What load() returns for any adlayer file."""
    path: str
    kind: str  # profiles, particles, snapshot, summary
    solver: str = ""
    frames: list = field(default_factory=list)  # Frames in time order
    summary: dict = field(default_factory=dict)  # column -> Quantity
    state: dict = field(default_factory=dict)  # snapshots: array -> Quantity
    scalars: dict = field(default_factory=dict)  # snapshots: /state's scalars
    provenance: dict = field(default_factory=dict)
    parameters: dict = field(default_factory=dict)
    layout_version: int = 1

    def times(self) -> np.ndarray:
        if self.frames:
            return np.array([f.t_tilde for f in self.frames])
        if "t_tilde" in self.summary:
            return np.asarray(self.summary["t_tilde"].data, dtype=float)
        if "t_tilde" in self.scalars:
            return np.array([self.scalars["t_tilde"]])
        if "t_code" in self.scalars and "to_tilde_time" in self.scalars:  # an sph snapshot
            return np.array([self.scalars["t_code"] * self.scalars["to_tilde_time"]])
        return np.array([])


def _text(v):
    if isinstance(v, bytes):
        return v.decode("utf-8", "replace")
    if isinstance(v, np.ndarray) and v.shape == ():
        return _text(v[()])
    if isinstance(v, np.generic):
        return v.item()
    return v


def _attrs(obj) -> dict:
    return {k: _text(v) for k, v in obj.attrs.items()}


def _quantity(ds) -> Quantity:
    a = _attrs(ds)
    q = Quantity(np.asarray(ds[()]), str(a.pop("unit", "unknown")), str(a.pop("si_unit", "unknown")),
                 float(a.pop("to_si", math.nan)), str(a.pop("description", "")), a)
    return q


def _group_quantities(g) -> dict:
    import h5py
    return {k: _quantity(v) for k, v in g.items() if isinstance(v, h5py.Dataset)}


def _time_groups(parent) -> list:
    groups = [g for g in parent.values() if "t_tilde" in g.attrs]
    return sorted(groups, key=lambda g: float(g.attrs["t_tilde"]))  # layout 1 names did not sort


def _load_h5(path: str) -> Output:
    try:
        import h5py
    except ImportError as e:
        raise ImportError("reading adlayer's HDF5 files needs h5py (Debian: python3-h5py)") from e
    with h5py.File(path, "r") as f:
        prov = _attrs(f["/provenance"]) if "provenance" in f else {}
        if prov.get("program") != "adlayer" and "state" not in f:
            raise ValueError(f"{path}: not an adlayer file (no /provenance program = adlayer)")
        kind = prov.get("kind") or ("snapshot" if "state" in f else
                                    "particles" if "snapshots" in f else "profiles")
        out = Output(path, str(kind), str(prov.get("solver", "")), provenance=prov,
                     layout_version=int(prov.get("layout_version", 1)))
        if "parameters" in f:
            out.parameters = _attrs(f["/parameters"])
        if "summary" in f:
            out.summary = _group_quantities(f["/summary"])
        if kind == "snapshot":
            st = f["/state"]
            out.solver = str(_text(st.attrs["solver"]))
            out.scalars = {k: v for k, v in _attrs(st).items() if k not in ("solver", "units")}
            out.state = _group_quantities(st)
        elif kind == "particles":
            parent = f["/particles"] if "particles" in f else f["/snapshots"]
            for g in _time_groups(parent):
                fr = Frame(float(g.attrs["t_tilde"]), float(g.attrs["t_yr"]), attrs=_attrs(g))
                fr.species = {s: _group_quantities(g[s]) for s in ("ions", "neutrals") if s in g}
                out.frames.append(fr)
        else:
            for g in _time_groups(f["/profiles"]):
                out.frames.append(Frame(float(g.attrs["t_tilde"]), float(g.attrs["t_yr"]),
                                        fields=_group_quantities(g), attrs=_attrs(g)))
    return out


def _read_csv(path: str):
    with open(path) as fh:
        first = fh.readline()
        comment = first[1:].strip() if first.startswith("#") else ""
        header = (fh.readline() if comment else first).strip().split(",")
        rows = [line.rstrip("\n").split(",") for line in fh if line.strip()]
    if len(header) < 2:
        raise ValueError(f"{path}: not an adlayer CSV (no header row)")
    cols = {}
    for k, name in enumerate(header):
        values = [r[k] if k < len(r) else "" for r in rows]
        try:
            cols[name] = np.array([float(v) for v in values])
        except ValueError:
            cols[name] = np.array(values)  # a text column (sph_summary.csv's limiter)
    meta = dict(kv.split("=", 1) for kv in comment.split() if "=" in kv)
    return meta, cols


def _sibling_h5(path: str):
    """The run's HDF5 file next to a CSV (fd_t1.csv -> fd.h5, sph_ions_t1.csv -> sph.h5)."""
    m = re.match(r"(fd|grid|sph)_", os.path.basename(path))
    if not m:
        return None
    h5 = os.path.join(os.path.dirname(path) or ".", m.group(1) + ".h5")
    if not os.path.exists(h5):
        return None
    try:
        return _load_h5(h5)
    except (ImportError, ValueError, OSError, KeyError):
        return None


def _csv_quantity(name, data, twin_units: dict, cols: dict) -> Quantity:
    if name in twin_units:  # the run's HDF5 file says what the column means
        u = twin_units[name]
        return Quantity(data, u.unit, u.si_unit, u.to_si, u.description, u.attrs)
    if name in _PHYSICAL:
        unit, si, to_si, _ = _PHYSICAL[name]
        return Quantity(data, unit, si, to_si, f"{name} (CSV)")
    for phys, (_, si, to_si, twin) in _PHYSICAL.items():  # a tilde column with a physical twin
        if twin == name and phys in cols:
            ok = np.abs(data) > 0
            if ok.any():
                ratio = float(np.median(cols[phys][ok] * to_si / data[ok]))
                return Quantity(data, TILDE, si, ratio, f"{name} (CSV; to_si from {phys})")
    if name in ("flag", "id"):
        q = Quantity(data.astype(np.int64), "1", "1", 1.0, name)
        if name == "flag":
            q.attrs["flag_meanings"] = " ".join(FLAG_MEANINGS)
        return q
    if name == "t_yr":
        return Quantity(data, "yr", "s", YR, "output time in years")
    if name == "wall_s":
        return Quantity(data, "s", "s", 1.0, "wall-clock time")
    return Quantity(data, TILDE if name.endswith("_tilde") else "unknown",
                    _SI_OF_TILDE.get(name, "unknown"), math.nan, f"{name} (CSV)")


def _load_csv(path: str) -> Output:
    meta, cols = _read_csv(path)
    sib = _sibling_h5(path)
    base = os.path.basename(path)
    solver = base.split("_", 1)[0]
    if "t_tilde" in meta:  # a profile or particle file of one output time
        t = float(meta["t_tilde"])
        twin = {}
        particles = "flag" in cols and "id" in cols
        species = "ions" if "_ions_" in base else "neutrals"
        if sib is not None:
            near = [fr for fr in sib.frames if math.isclose(fr.t_tilde, t, rel_tol=1e-9, abs_tol=1e-12)]
            if near:
                twin = near[0].species.get(species, {}) if particles else near[0].fields
        q = {n: _csv_quantity(n, d, twin, cols) for n, d in cols.items()}
        fr = Frame(t, float(meta.get("t_yr", "nan")), attrs=meta)
        if particles:
            fr.species = {species: q}
        else:
            fr.fields = q
        out = Output(path, "particles" if particles else "profiles", solver, frames=[fr])
    else:  # a summary: one row per output time
        twin = sib.summary if sib is not None else {}
        out = Output(path, "summary", solver,
                     summary={n: _csv_quantity(n, d, twin, cols) for n, d in cols.items()})
    if sib is not None:
        out.provenance, out.parameters, out.layout_version = sib.provenance, sib.parameters, sib.layout_version
    return out


def load(path: str) -> Output:
    """Any adlayer file: fd.h5, grid.h5, sph.h5, a snapshot, or a profile/particle/summary CSV."""
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{path}: no such file")
    with open(path, "rb") as fh:
        magic = fh.read(8)
    if magic == b"\x89HDF\r\n\x1a\n":
        return _load_h5(path)
    if path.endswith(".csv"):
        return _load_csv(path)
    raise ValueError(f"{path}: not an adlayer file (neither HDF5 nor .csv)")


def times(path) -> np.ndarray:
    """t~ of every output time of a file (a snapshot: its time; a summary: its rows)."""
    return load(path).times()


def quicklook(path, out_png: str) -> str:
    """A quick matplotlib figure of a file: the profiles or particles at every output time,
    a summary's columns against time, or a snapshot's main arrays. Returns out_png."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    run = load(path)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    if run.kind == "profiles":
        for fr in run.frames:
            for ax, name in zip(axes, ("rho_tilde", "B_tilde")):
                ax.plot(fr["z_tilde"].data, fr[name].data, label=f"t~ = {fr.t_tilde:g}")
        for ax, name in zip(axes, ("rho~", "B~")):
            ax.set(xlabel="z~", ylabel=name)
    elif run.kind == "particles":
        for fr in run.frames:
            for ax, species, name in zip(axes, ("neutrals", "ions"), ("rho_tilde", "B_tilde")):
                if species in fr.species:
                    s = fr.species[species]
                    ax.plot(s["z_tilde"].data, s[name].data, ".", ms=2, label=f"t~ = {fr.t_tilde:g}")
        axes[0].set(xlabel="z~", ylabel="neutral rho~")
        axes[1].set(xlabel="z~", ylabel="ion B~")
    elif run.kind == "summary":
        t = run.summary["t_tilde"].data
        numeric = [n for n, q in run.summary.items() if n not in ("t_tilde", "t_yr", "wall_s", "steps")
                   and q.data.dtype.kind == "f"]
        for ax, name in zip(axes, numeric[:2]):
            ax.plot(t, run.summary[name].data, "o-")
            ax.set(xlabel="t~", ylabel=name)
    else:  # snapshot
        st = run.state
        x, ys = (("n_z", ("n_rho", "n_B")) if "n_z" in st else
                 ("z", ("phi", "v")) if "z" in st else (None, ("phi", "phi_prev")))
        for ax, name in zip(axes, ys):
            if name in st:
                xd = st[x].data if x else np.arange(len(st[name].data))
                ax.plot(xd, st[name].data, ".", ms=2)
                ax.set(xlabel=x or "index", ylabel=f"{name} [{st[name].unit}]")
    for ax in axes:
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
    fig.suptitle(f"{os.path.basename(run.path)}: {run.solver} {run.kind}")
    _atomically(out_png, lambda tmp: fig.savefig(tmp, dpi=100, format="png"))
    plt.close(fig)
    return out_png


SPLASH_COLUMNS = ["x", "v", "h", "m", "rho", "B", "vd", "ion_density", "itype", "flag", "id"]
_SPLASH_FROM_TABLE = ["z_tilde", "v_tilde", "h", "mass", "rho_tilde", "B_tilde", "vd_tilde", "rho_i"]
_SPLASH_FROM_STATE = {"neutrals": ["n_z", "n_v", "n_h", "n_mass", "n_rho", "n_B", "n_vd", "n_rho_i"],
                      "ions": ["i_z", "i_v", "i_h", "i_mass", "i_rho_n", "i_B", "i_vd", "i_rho_i"]}


def _atomically(path, write):
    """write(temporary) then rename: a failure leaves the previous file (as adlayer does)."""
    tmp = f"{path}.tmp-{os.getpid()}"
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def _write_text(path, text):
    def write(tmp):
        with open(tmp, "w") as fh:
            fh.write(text)
    _atomically(path, write)


def _write_splash_csv(path, t, note, species_columns):
    lines = [f"# {t:.10e} {note}", ",".join(SPLASH_COLUMNS)]
    for itype, (cols, flag, ids) in enumerate(species_columns, start=1):
        for k in range(len(flag)):
            lines.append(",".join([f"{c[k]:.10g}" for c in cols] + [str(itype), str(int(flag[k])), str(int(ids[k]))]))
    _write_text(path, "\n".join(lines) + "\n")


def to_splash(path, out_dir) -> list:
    """sph.h5 (either layout) or an sph snapshot as splash's csv files in out_dir (the form
    adlayer sph writes to DIR/splash/, docs/splash.md): one sph_<index>.csv per output time,
    neutrals itype 1, ions itype 2. A snapshot's columns stay in the solver's code units.
    Returns the files written."""
    run = load(path)
    os.makedirs(out_dir, exist_ok=True)
    written = []
    if run.kind == "particles":
        width = max(4, len(str(max(len(run.frames) - 1, 0))))
        for k, fr in enumerate(run.frames):
            out = os.path.join(out_dir, f"sph_{k:0{width}d}.csv")
            species = [fr.species[s] for s in ("neutrals", "ions")]
            _write_splash_csv(out, fr.t_tilde, f"t~ (adlayer sph: t_yr={fr.t_yr:.10g}; tilde units, eq. 15; "
                              "itype 1 neutrals, 2 ions)",
                              [([q[n].data for n in _SPLASH_FROM_TABLE], q["flag"].data, q["id"].data)
                               for q in species])
            written.append(out)
    elif run.kind == "snapshot" and run.solver == "sph":
        st = run.state
        out = os.path.join(out_dir, "sph_0000.csv")
        _write_splash_csv(out, float(run.times()[0]), "t~ (adlayer sph snapshot; columns in code units: [l] = 200 AU, "
                          "[t] = 1e3 yr, G = mu0 = 1; itype 1 neutrals, 2 ions)",
                          [([st[n].data for n in _SPLASH_FROM_STATE[s]], st[p + "_flag"].data, st[p + "_id"].data)
                           for s, p in (("neutrals", "n"), ("ions", "i"))])
        written.append(out)
    else:
        raise ValueError(f"{path}: splash shows SPH particles; this is a {run.solver} {run.kind} file")
    _write_text(os.path.join(out_dir, "splash.defaults"),  # as adlayer sph writes it
                "&dataopts\n/\n&plotopts\n iplotpartoftype = T, T,\n imarktype = 1, 4,\n"
                " idefaultcolourtype = 2, 4,\n/\n")
    return written


def _info(path: str) -> None:
    run = load(path)
    print(f"{path}: {run.solver} {run.kind}, layout {run.layout_version}, times {run.times().tolist()}")
    first = run.frames[0] if run.frames else None
    groups = ({"": first.fields} if first and first.fields else first.species if first else
              {"state": run.state} if run.state else {"summary": run.summary})
    for label, qs in groups.items():
        for name, q in qs.items():
            print(f"  {label + '/' if label else ''}{name}: {len(q)} values, {q.unit} "
                  f"(x {q.to_si:.6g} = {q.si_unit}) {q.description}")


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "info":
        _info(sys.argv[2])
    elif len(sys.argv) == 4 and sys.argv[1] == "quicklook":
        print(quicklook(sys.argv[2], sys.argv[3]))
    elif len(sys.argv) == 4 and sys.argv[1] == "splash":
        print("\n".join(to_splash(sys.argv[2], sys.argv[3])))
    else:
        sys.exit("usage: adlayer.py info FILE | quicklook FILE OUT.png | splash SPH_FILE OUT_DIR")
