#!/usr/bin/env bash
# Every GPU benchmark in one device call (GPU machines are scarce): the env benchmark
# (bench/run_gpu.sh with a shorter budget), the imitation-training throughput
# (bench/bench_train.py, cpu and gpu model presets) and, with QUICK=1, a shortened pass of all
# three plus the closed-loop evaluation of 821 episodes (bench/run_gpu_eval.sh without its
# generation part) in under 8 minutes. Results under $OUT: bench_env.{json,md},
# bench_log.txt, bench_train.{json,md}, bench_train_log.txt (QUICK: also bench_eval.*).
#
# PENDING=1 (about 8 minutes): the gpu-preset train step, then the env table up to batch 8192.
# ONECALL=1 (at most 9.5 minutes): env table (2 batches), train step, then generation.
#
# SHORT=1 (for a nearly spent device budget, about 6 minutes): the same three, most wanted
# first -- the 821-episode evaluation, then the gpu-preset train step, then a two-batch env
# table -- each with a smaller limit, so a cut still returns the earlier ones.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
OUT="${OUT:-./bench_out}"
mkdir -p "$OUT"
export OUT

# The imitation train step (bench/bench_train.py) cut at $1 seconds: presets $2, $3 timed
# steps; sets train_rc. (gpu_setup.sh installs the wheels once per machine.)
train_bench() {
  source bench/gpu_setup.sh
  timeout -k 10 "$1" python3 bench/bench_train.py --presets "$2" --steps "$3" --out "$OUT" \
    2>&1 | tee "$OUT/bench_train_log.txt"
  train_rc=${PIPESTATUS[0]}
}

if [ -n "${ONECALL:-}" ]; then
  # ONECALL=1 (at most 9.5 minutes): the three unmeasured figures in one call, each cut to
  # its own limit so a slow one cannot eat the others: a two-batch env table, the gpu-preset
  # train step, then ALFRED-size generation (its rate survives a cut: see run_gpu_gen.sh).
  # (limits: ENV_LIMIT_S, TRAIN_LIMIT_S, GEN_LIMIT_S, in seconds)
  env_s="${ENV_LIMIT_S:-130}"
  BATCHES=1024,4096 TABLE_BUDGET_S=$(( env_s * 6 / 10 )) HARD_LIMIT_S="$env_s" \
    PROFILE_BATCH=4096 bash bench/run_gpu.sh
  env_rc=$?
  train_bench "${TRAIN_LIMIT_S:-130}" gpu 5
  GEN_LIMIT_S="${GEN_LIMIT_S:-250}" bash bench/run_gpu_gen.sh
  gen_rc=$?
  echo "== env bench exit $env_rc, train bench exit $train_rc, generation exit $gen_rc"
  [ "$env_rc" -eq 0 ] && [ "$train_rc" -eq 0 ] && [ "$gen_rc" -eq 0 ]
  exit
fi
if [ -n "${PENDING:-}" ]; then
  # PENDING=1 (about 8 minutes): the two figures still unmeasured after the evaluation landed,
  # the gpu-preset train step (its compile alone passed 50 s) and then the env table.
  train_bench "${TRAIN_LIMIT_S:-200}" gpu 10
  BATCHES=1024,4096,8192 TABLE_BUDGET_S=150 HARD_LIMIT_S=230 PROFILE_BATCH=4096 \
    bash bench/run_gpu.sh
  env_rc=$?
  echo "== train bench exit $train_rc, env bench exit $env_rc"
  [ "$env_rc" -eq 0 ] && [ "$train_rc" -eq 0 ]
  exit
fi
if [ -n "${SHORT:-}" ]; then
  SKIP_GEN=1 EVAL_LIMIT_S=170 SPAN_STEPS=0 bash bench/run_gpu_eval.sh
  eval_rc=$?
  train_bench 80 gpu 5
  BATCHES=1024,4096 TABLE_BUDGET_S=60 HARD_LIMIT_S=90 PROFILE_BATCH=1024 bash bench/run_gpu.sh
  env_rc=$?
  echo "== eval bench exit $eval_rc, train bench exit $train_rc, env bench exit $env_rc"
  [ "$env_rc" -eq 0 ] && [ "$train_rc" -eq 0 ] && [ "$eval_rc" -eq 0 ]
  exit
fi
if [ -n "${QUICK:-}" ]; then
  BATCHES=1024,4096,8192 TABLE_BUDGET_S=110 HARD_LIMIT_S=170 PROFILE_BATCH=4096 \
    bash bench/run_gpu.sh
  env_rc=$?
  train_bench 100 gpu 10
else
  TABLE_BUDGET_S="${TABLE_BUDGET_S:-240}" HARD_LIMIT_S="${HARD_LIMIT_S:-320}" bash bench/run_gpu.sh
  env_rc=$?
  train_bench 150 cpu,gpu 20
fi
eval_rc=0
if [ -n "${QUICK:-}" ]; then
  SKIP_GEN=1 EVAL_LIMIT_S=190 SPAN_STEPS=0 bash bench/run_gpu_eval.sh
  eval_rc=$?
fi
echo "== env bench exit $env_rc, train bench exit $train_rc, eval bench exit $eval_rc"
[ "$env_rc" -eq 0 ] && [ "$train_rc" -eq 0 ] && [ "$eval_rc" -eq 0 ]
