#!/usr/bin/env bash
# Closed-loop evaluation throughput on a CUDA machine (bench/bench_eval.py): 821 episodes
# (ALFRED's valid_unseen size, tiled from a small episode store's valid_unseen split) with the
# replay agent and an untrained paper-size model (gpu preset), with the model's per-span step
# latency; then expert generation of 2,048 train episodes at batch 1024 (bench/run_gpu_gen.sh).
#
#   bash bench/run_gpu_eval.sh [OUT_DIR]     # default OUT_DIR: bench_out/eval
#
# Needs the package and a CUDA build of jax (see bench/gpu_setup.sh). Unless EVAL_DATA names
# a store, the episode store is made first in OUT_DIR/eval_store (python -m
# lacma_mjx.data.generate --out OUT_DIR/eval_store --eval 24 --camera 64: the small preset
# with 24 episodes per evaluation split; resumed or reused when already there). Writes to
# OUT_DIR: bench_eval.{json,md}, bench_eval_log.txt, eval_store_log.txt and, from the
# generation part, the files listed in bench/run_gpu_gen.sh (gen_log.txt, gen_manifest.json,
# gen_failures.jsonl, ...).
#
# Overrides (environment):
#   EVAL_DATA     an existing episode store to evaluate (default: make OUT_DIR/eval_store)
#   EVAL_BATCH    envs per evaluation chunk (default 821)
#   SPAN_STEPS    steps of the per-span latency loop (default 130; 0 skips it)
#   EVAL_LIMIT_S  cut the evaluation after this many seconds (default: none)
#   SKIP_GEN=1    leave out the generation part
#   GEN_TRAIN     train episodes of the generation part (default 2048); GEN_BATCH, GEN_SLOTS,
#                 GEN_LIMIT_S, WARM as in bench/run_gpu_gen.sh
#   PYTHON, WHEEL_DIR, ALLOW_CPU, MUJOCO_GL: see bench/gpu_setup.sh
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-$REPO/bench_out/eval}"
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"
EVAL_DATA="${EVAL_DATA:-}"
if [ -n "$EVAL_DATA" ]; then
  EVAL_DATA="$(cd "$EVAL_DATA" && pwd)"
fi
cd "$REPO"

EVAL_BATCH="${EVAL_BATCH:-821}"
SPAN_STEPS="${SPAN_STEPS:-130}"
EVAL_LIMIT_S="${EVAL_LIMIT_S:-}"

source bench/gpu_setup.sh
bench_device_info | tee "$OUT/eval_device.txt"

if [ -z "$EVAL_DATA" ]; then
  EVAL_DATA="$OUT/eval_store"
  echo "== making the episode store $EVAL_DATA"
  rc=0
  "$PYTHON" -m lacma_mjx.data.generate --out "$EVAL_DATA" --eval 24 --camera 64 --no-progress \
    > "$OUT/eval_store_log.txt" 2>&1 || rc=$?
  if [ "$rc" -ne 0 ]; then
    tail -n 20 "$OUT/eval_store_log.txt"
    echo "== making the episode store failed (exit $rc); see $OUT/eval_store_log.txt"
    exit "$rc"
  fi
fi

eval_rc=0
run_limited "$EVAL_LIMIT_S" "$PYTHON" bench/bench_eval.py --data "$EVAL_DATA" \
  --episodes 821 --batch "$EVAL_BATCH" --preset gpu --model-steps 64 \
  --span-steps "$SPAN_STEPS" --out "$OUT" 2>&1 | tee "$OUT/bench_eval_log.txt" || eval_rc=$?

gen_rc=0
if [ -z "${SKIP_GEN:-}" ]; then
  GEN_TRAIN="${GEN_TRAIN:-2048}" bash bench/run_gpu_gen.sh "$OUT" || gen_rc=$?
fi
echo "== eval bench exit $eval_rc, generation exit $gen_rc"
[ "$eval_rc" -eq 0 ] && [ "$gen_rc" -eq 0 ]
