#!/usr/bin/env bash
# The HouseEnv benchmark on a CUDA machine (bench/bench_env.py): the table of both modes
# (physics, render) at batch 1024, 4096, 8192 and 16384, then the per-part profile at 4096.
#
#   bash bench/run_gpu.sh [OUT_DIR]          # default OUT_DIR: bench_out/env
#
# Needs the package and a CUDA build of jax (pip install -e . "jax[cuda12]>=0.10.2,<0.13";
# see bench/gpu_setup.sh). Writes bench_env.json, bench_env.md and bench_log.txt (everything
# printed) to OUT_DIR. Results are written after every measurement, so a run that is cut or
# fails part-way keeps what it measured.
#
# Overrides (environment):
#   BATCHES          comma-separated batch sizes (default 1024,4096,8192,16384)
#   STEPS            env steps per timed run (default 20)
#   SCENES           different houses in the batch (default 16)
#   PROFILE_BATCH    batch of the per-part profile (default 4096)
#   TABLE_BUDGET_S   stop starting larger batch sizes after this many seconds (default: none)
#   HARD_LIMIT_S     cut the whole Python run after this many seconds (default: none)
#   COMPILE_CACHE    JAX persistent compilation cache (default OUT_DIR/jax_cache; '' turns it
#                    off). A second run into the same OUT_DIR reports cache loads as compile_s
#   EXTRA_ARGS       more bench_env.py flags, e.g. --profile-gather
#   PYTHON, WHEEL_DIR, ALLOW_CPU, MUJOCO_GL: see bench/gpu_setup.sh
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-$REPO/bench_out/env}"
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"
cd "$REPO"

BATCHES="${BATCHES:-1024,4096,8192,16384}"
STEPS="${STEPS:-20}"
SCENES="${SCENES:-16}"
PROFILE_BATCH="${PROFILE_BATCH:-4096}"
TABLE_BUDGET_S="${TABLE_BUDGET_S:-}"
HARD_LIMIT_S="${HARD_LIMIT_S:-}"
COMPILE_CACHE="${COMPILE_CACHE-$OUT/jax_cache}"
EXTRA_ARGS="${EXTRA_ARGS:-}"

source bench/gpu_setup.sh

args=(--batch-sizes "$BATCHES" --modes physics,render --steps "$STEPS" --scenes "$SCENES"
      --profile-parts --profile-batch "$PROFILE_BATCH" --out "$OUT")
if [ -n "$TABLE_BUDGET_S" ]; then
  args+=(--time-budget-s "$TABLE_BUDGET_S")
fi
if [ -n "$COMPILE_CACHE" ]; then
  args+=(--compile-cache "$COMPILE_CACHE")
fi
# shellcheck disable=SC2206  # EXTRA_ARGS is a list of flags
args+=($EXTRA_ARGS)

t0=$(date +%s)
{
  echo "== $(date -u +%FT%TZ) bench_env.py: batches $BATCHES, steps $STEPS, profile at $PROFILE_BATCH"
  bench_device_info
  rc=0
  run_limited "$HARD_LIMIT_S" "$PYTHON" bench/bench_env.py "${args[@]}" || rc=$?
  echo "== done in $(( $(date +%s) - t0 ))s (exit $rc); results in $OUT"
  exit "$rc"
} 2>&1 | tee "$OUT/bench_log.txt"
