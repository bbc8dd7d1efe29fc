#!/usr/bin/env bash
# ASan + UBSan: configures build-asan/ with ADL_SANITIZE=ON (-O1 -g, -fno-sanitize-recover=
# undefined: any undefined behaviour fails its test), builds it and runs the test suite under
# the sanitizers, with scripts/sanitizers.supp for the leaks inside libOSMesa/llvmpipe and
# libdbus (not ours). See docs/testing.md.
# Usage: scripts/sanitize.sh                 the whole suite
#        scripts/sanitize.sh --core          the quick subset of .ci/run (core tests only)
#        scripts/sanitize.sh [ctest args]    e.g. -R Fd
# ADL_ASAN_BUILD=DIR builds elsewhere (default build-asan/).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ADL_ASAN_BUILD:-$here/build-asan}"
jobs="$(nproc)"
# The core subset: tests/solver, the fd/grid step budget and three SPH files (kernel, the
# implicit drift's banded Jacobian, snapshots); none of them needs the adlayer binary.
core_targets=(test_banded_lu test_fd test_fd_thermal test_params test_rkl2 test_snapshot
              test_thermal test_units test_step_budget test_sph_kernel test_sph_implicit
              test_sph_snapshot)
targets=()
if [ "${1:-}" = "--core" ]; then
  shift
  targets=("${core_targets[@]}")
  label="/($(IFS='|'; echo "${core_targets[*]}"))$"  # the tests' labels are folder/executable
  set -- -L "$label" "$@"
fi
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Debug -DADL_SANITIZE=ON "${launcher[@]}" >/dev/null
if ((${#targets[@]})); then
  cmake --build "$build" -j"$jobs" --target "${targets[@]}"
else
  cmake --build "$build" -j"$jobs"
fi
export ASAN_OPTIONS="detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1"
export LSAN_OPTIONS="suppressions=$here/scripts/sanitizers.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd "$build" && ctest --output-on-failure -j"$jobs" --timeout 1800 "$@"
