#!/usr/bin/env bash
# Writes the outputs a behaviour-preserving change must leave byte-identical: the paper's
# SPH run, the fd and grid outputs, every time-step mode and the energy equation of the SPH,
# a restart, and every scene's CSVs. HDF5 files are reduced to their data (h5dump -d of each
# dataset) and the provenance attributes are left out; everything else is compared as bytes.
# Usage: scripts/golden-outputs.sh BUILD_DIR OUT_DIR   then   diff -r OUT_A OUT_B
set -euo pipefail
command -v h5dump >/dev/null || { echo "needs h5dump (Debian hdf5-tools)" >&2; exit 2; }
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$(cd "$1" && pwd)/adlayer"
out="$2"
rm -rf "$out"; mkdir -p "$out"
out="$(cd "$out" && pwd)"
run() { local name="$1"; shift; mkdir -p "$out/$name"; (cd "$out/$name" && "$bin" "$@" > stdout.txt 2>&1) || echo "exit $?" >> "$out/$name/stdout.txt"; }

run fd      fd --times 0,3,5,10,20 --out .
run fd_thermal fd --times 0.5,2 --set energy_equation=true --out .
run grid    grid --times 0.5,1 --out .
run sph_paper sph --times 5.65e4yr --out .
for ts in paper diffusion rkl2 courant; do
  run "sph_$ts" sph --times 0.2 --set sph_particles=400 --set sph_timestep=$ts --out .
done
run sph_eq23   sph --times 0.3 --set sph_particles=400 --set sph_drift_formula=eq23 --out .
run sph_simple sph --times 0.3 --set sph_particles=400 --set sph_integrator=simple --out .
run sph_energy sph --times 0.3 --set sph_particles=400 --set energy_equation=true --out .
run sph_hard   sph --times 0.3 --set sph_particles=2000 --set alpha0=10 --set ion_c=7.5e-17 --out .
run sph_pair   sph --times 0.3 --set sph_particles=400 --set sph_boundary_spacing=edge_pair --set sph_boundary_field=alpha --set sph_edge_ions=freeze --out .
for scene in "$here"/scenes/*.lua; do
  name="scene_$(basename "$scene" .lua)"
  run "$name" run "$scene" --out .
done
# restart: a snapshot mid-run, then continued from it
mkdir -p "$out/restart"
cat > "$out/restart/a.lua" <<'LUA'
set("sph_particles", 400)
solver("sph")
advance_to(0.2)
snapshot("s.h5")
advance_to(0.4)
write_profile("direct.csv")
LUA
cat > "$out/restart/b.lua" <<'LUA'
restore("s.h5")
advance_to(0.4)
write_profile("restarted.csv")
LUA
(cd "$out/restart" && "$bin" run a.lua --out . > a.txt 2>&1 && "$bin" run b.lua --out . > b.txt 2>&1) || echo "restart failed" >> "$out/restart/b.txt"
cmp -s "$out/restart/direct.csv" "$out/restart/restarted.csv" || echo "restart differs" >> "$out/restart/b.txt"

# reduce HDF5 to its datasets' values; drop binary/volatile files
find "$out" -name '*.h5' | while read -r f; do
  h5ls -r "$f" | awk '$2 == "Dataset" && $1 !~ /wall_s$/ {print $1}' | while read -r d; do
    echo "== $d"; h5dump -d "$d" -y -w 0 "$f" | sed -n '/DATA {/,/}/p'
  done > "$f.data.txt"
  rm -f "$f"
done
find "$out" \( -name '*.png' -o -name '*.mp4' \) -exec sh -c 'sha256sum "$1" | cut -d" " -f1 > "$1.sha"; rm "$1"' _ {} \;
# wall times are volatile: the wall_s column of the summaries, times in stdout
find "$out" -name '*_summary.csv' | while read -r f; do
  awk -F, 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == "wall_s") w = i}
           {out = ""; for (i = 1; i <= NF; i++) if (i != w) out = out (out == "" ? "" : ",") $i; print out}' "$f" > "$f.tmp" && mv "$f.tmp" "$f"
done
find "$out" -name 'stdout.txt' -exec sed -i -E 's/[0-9.]+ ?(ms|s)\b/<time>/g' {} \;
echo "golden outputs in $out"
