#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite except the `long` tier (ctest -LE long).
# TEST_LABELS=... selects a tier (e.g. unit|mpi); SISPH_SANITIZE=1 builds build-asan with
# AddressSanitizer + UBSan and runs the unit and MPI tiers there (but the 4-rank runs of
# test_rank_invariance and test_checkpoint, and their two long runs). ctest runs as many tests at once
# as there are cores; an MPI test reserves one core per rank (PROCESSORS).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
export OMPI_MCA_rmaps_base_oversubscribe=1
if [ "${SISPH_SANITIZE:-0}" = 1 ]; then
  BUILD_DIR=build-asan BUILD_TYPE=RelWithDebInfo CMAKE_ARGS="-DSISPH_SANITIZE=ON" \
    SISPH_SKIP_PYTHON=1 bash scripts/setup.sh
  cd build-asan
  # The 4-rank runs of the two longest MPI tests, and their runs to t = 0.3 s and 200 steps at
  # another rank count (the accuracy of long runs, not new code paths: ten times slower under the
  # sanitizers), are left to the main build; the 1- and 2-rank runs of the others already take the
  # halo, migration, re-partition and checkpoint paths through the sanitizers. GTEST_FILTER is
  # the default filter of every test run without --gtest_filter of its own. The dry contact's
  # long integrations (a girder resting 2.5 s, the incline, 1000 collisions: seconds in the main
  # build, minutes here) are the main build's too; the sanitizers see the same contact code in
  # the impacts, the oblique impact and the history tests.
  GTEST_FILTER="-RankInvariance.FullRunFrontAndPressure:Checkpoint.RestartAtAnotherRankCount*:ContactResting.*:ContactFriction.*:ContactEnergy.*" \
    ASAN_OPTIONS=detect_leaks=0 ctest --output-on-failure -j "$(nproc)" -L "unit|mpi" \
    -E "^test_(rank_invariance|checkpoint)_np4$"
  exit 0
fi
bash scripts/setup.sh
cd build
if [ -n "${TEST_LABELS:-}" ]; then
  ctest --output-on-failure -j "$(nproc)" -L "$TEST_LABELS"
else
  ctest --output-on-failure -j "$(nproc)" -LE long
fi
