#!/usr/bin/env bash
# One GPU job of a scale's experiments (python -m experiments.run), packed so that it can be
# carried off a machine that is given back afterwards: the runs whose ids match the patterns
# run within MINUTES, then OUT_DIR gets at most four files, written even when a run failed:
#   results.tar.gz   experiments/results/<scale>/ and the per-run timing (the small result
#                    files that the report reads; unpack in the repository root)
#   store.tar.gz     the scale's episode store without its frame cache (manifest + shards:
#                    megabytes), when the store is complete; unpack in the repository root and
#                    the next job skips generation
#   logs.tar.gz      each run's metrics.jsonl / results.md / config.json and evaluation
#                    summaries (no checkpoints, no frames)
#   job_log.txt      everything the job printed
#
#   bash experiments/gpu_job.sh SCALE OUT_DIR MINUTES PATTERN...
#   bash experiments/gpu_job.sh pilot /tmp/out 9 store lacma_s0 'lacma_s0__valid_*' 'replay__valid_*'
#
# Runs of every stage are taken in the plan's order (data, train, ppo, evaluate, analyze).
# A model's checkpoint stays on the machine, so a job should train and evaluate the same
# model. Needs the package and a CUDA build of jax (bench/gpu_setup.sh; ALLOW_CPU=1 runs it
# on the CPU, to try it with a small scale).
set -uo pipefail
if [ "$#" -lt 4 ]; then
  echo "usage: bash experiments/gpu_job.sh SCALE OUT_DIR MINUTES PATTERN..." >&2
  exit 2
fi
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SCALE="$1"
OUT="$2"
MINUTES="$3"
shift 3
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"
cd "$REPO"
source bench/gpu_setup.sh
{
  bench_device_info
  echo "== $(date -u +%FT%TZ) experiments.run --scale $SCALE --budget-minutes $MINUTES --only $*"
  rc=0
  "$PYTHON" -m experiments.run --scale "$SCALE" --stage all --budget-minutes "$MINUTES" \
    --grace-seconds "${GRACE_S:-20}" --only "$@" || rc=$?
  "$PYTHON" -m experiments.run --scale "$SCALE" --stage all --dry-run | cut -c1-60
  echo "== $(date -u +%FT%TZ) experiments.run exit code $rc"
} 2>&1 | tee "$OUT/job_log.txt"

DATA="$("$PYTHON" -c "from experiments.plan import get_scale; print(get_scale('$SCALE').data)")"
RUNS="runs/experiments/$SCALE"
tar -czf "$OUT/results.tar.gz" --ignore-failed-read "experiments/results/$SCALE" \
  "$RUNS/timing" 2>/dev/null
if [ -f "$DATA/manifest.json" ]; then
  tar -czf "$OUT/store.tar.gz" --exclude="$DATA/frames" "$DATA"
fi
if [ -d "$RUNS" ]; then
  find "$RUNS" -type f \( -name metrics.jsonl -o -name results.md -o -name results.json \
    -o -name config.json -o -name '*.md' \) -not -path '*/checkpoints/*' -print0 \
    | tar -czf "$OUT/logs.tar.gz" --null -T -
fi
ls -la "$OUT"
