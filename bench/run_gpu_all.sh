#!/usr/bin/env bash
# Every GPU benchmark in one go on a CUDA machine, one part after another (a part that fails
# does not stop the others):
#   env    the HouseEnv table and per-part profile (bench/run_gpu.sh)
#   train  one imitation training step, cpu and gpu model presets (bench/bench_train.py)
#   eval   closed-loop evaluation of 821 episodes (bench/run_gpu_eval.sh, without its
#          generation part)
#   gen    ALFRED-size expert generation, 21,000 train episodes (bench/run_gpu_gen.sh)
#
#   bash bench/run_gpu_all.sh [OUT_DIR]      # default OUT_DIR: bench_out/gpu_all
#
# Needs the package and a CUDA build of jax (see bench/gpu_setup.sh). Every part writes to
# OUT_DIR: bench_env.{json,md}, bench_log.txt; bench_train.{json,md}, bench_train_log.txt;
# bench_eval.{json,md}, bench_eval_log.txt (and the episode store eval_store/); gen_log.txt,
# gen_manifest.json, gen_failures.jsonl (and the store gen_data/).
#
# Overrides (environment):
#   PARTS       which parts, in which order (default env,train,eval,gen)
#   QUICK=1     a shorter pass of the same parts: the env table to batch 8192, the gpu-preset
#               train step with 10 timed steps, the evaluation without the per-span latency
#               table, generation of 2,048 train episodes
#   ENV_LIMIT_S, TRAIN_LIMIT_S, EVAL_LIMIT_S, GEN_LIMIT_S   cut a part after this many
#               seconds (default: none); what it measured until then is kept
#   TRAIN_PRESETS, TRAIN_STEPS   the train part's presets and timed steps
#   and each part's own overrides (BATCHES, PROFILE_BATCH, SPAN_STEPS, GEN_BATCH, WARM, ...;
#   see the scripts), PYTHON, WHEEL_DIR, ALLOW_CPU, MUJOCO_GL (bench/gpu_setup.sh)
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-$REPO/bench_out/gpu_all}"
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"
cd "$REPO"

PARTS="${PARTS:-env,train,eval,gen}"
if [ -n "${QUICK:-}" ]; then
  TRAIN_PRESETS="${TRAIN_PRESETS:-gpu}"
  TRAIN_STEPS="${TRAIN_STEPS:-10}"
else
  TRAIN_PRESETS="${TRAIN_PRESETS:-cpu,gpu}"
  TRAIN_STEPS="${TRAIN_STEPS:-20}"
fi

source bench/gpu_setup.sh
bench_device_info | tee "$OUT/device.txt"

part_env() {
  if [ -n "${QUICK:-}" ]; then
    export BATCHES="${BATCHES:-1024,4096,8192}"
  fi
  HARD_LIMIT_S="${ENV_LIMIT_S:-${HARD_LIMIT_S:-}}" bash bench/run_gpu.sh "$OUT"
}

part_train() {
  run_limited "${TRAIN_LIMIT_S:-}" "$PYTHON" bench/bench_train.py --presets "$TRAIN_PRESETS" \
    --steps "$TRAIN_STEPS" --out "$OUT" 2>&1 | tee "$OUT/bench_train_log.txt"
}

part_eval() {
  if [ -n "${QUICK:-}" ]; then
    export SPAN_STEPS="${SPAN_STEPS:-0}"
  fi
  SKIP_GEN=1 EVAL_LIMIT_S="${EVAL_LIMIT_S:-}" bash bench/run_gpu_eval.sh "$OUT"
}

part_gen() {
  if [ -n "${QUICK:-}" ]; then
    export GEN_TRAIN="${GEN_TRAIN:-2048}"
  fi
  GEN_LIMIT_S="${GEN_LIMIT_S:-}" bash bench/run_gpu_gen.sh "$OUT"
}

summary=""
failed=0
IFS=',' read -r -a parts <<< "$PARTS"
for part in "${parts[@]}"; do
  case "$part" in
    env | train | eval | gen) ;;
    *) echo "error: unknown part '$part' in PARTS (expected env, train, eval, gen)" >&2
       exit 2 ;;
  esac
done
for part in "${parts[@]}"; do
  echo "== $(date -u +%FT%TZ) part $part"
  rc=0
  ( "part_$part" ) || rc=$?
  summary+=" $part=$rc"
  if [ "$rc" -ne 0 ]; then
    failed=1
  fi
done
echo "== exit codes:$summary (results in $OUT)" | tee "$OUT/parts.txt"
exit "$failed"
