#!/usr/bin/env bash
# Every GPU benchmark in one device call (GPU machines are scarce): the env benchmark
# (bench/run_gpu.sh with a shorter budget) and the imitation-training throughput
# (bench/bench_train.py, cpu and gpu model presets). Results under $OUT:
# bench_env.{json,md}, bench_log.txt, bench_train.{json,md}, bench_train_log.txt.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
OUT="${OUT:-./bench_out}"
mkdir -p "$OUT"
export OUT
TABLE_BUDGET_S="${TABLE_BUDGET_S:-240}" HARD_LIMIT_S="${HARD_LIMIT_S:-320}" bash bench/run_gpu.sh
env_rc=$?
export PYTHONPATH="/tmp/site:$PWD" PYTHONUNBUFFERED=1
timeout -k 10 150 python3 bench/bench_train.py --presets cpu,gpu --steps 20 --out "$OUT" \
  2>&1 | tee "$OUT/bench_train_log.txt"
train_rc=${PIPESTATUS[0]}
echo "== env bench exit $env_rc, train bench exit $train_rc"
[ "$env_rc" -eq 0 ] && [ "$train_rc" -eq 0 ]
