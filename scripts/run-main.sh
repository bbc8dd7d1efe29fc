#!/usr/bin/env bash
# Set-up (missing packages, Release build) and the main job: the paper's figures.
# Fig. 2 (finite differences) profiles and frames in out/fig2/, the paper's Figs. 1-3 as
# PNG in out/figures/.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh" "$here/build"
"$here/build/adlayer" fd --times 0,3,5,10,20 --out "$here/out/fig2" --frames "$here/out/fig2/frames" "$@"
"$here/build/adlayer" figures --out "$here/out/figures"
"$here/build/adlayer" run "$here/scenes/fig3.lua" --out "$here/out/figures"  # Fig. 3, two-fluid SPH
