#!/usr/bin/env bash
# Set-up (missing packages, Release build) and the main job: the paper's
# finite-difference computation (Fig. 2), profiles written to out/fig2.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh" "$here/build"
"$here/build/adlayer" fd --times 0,3,5,10,20 --out "$here/out/fig2" "$@"
