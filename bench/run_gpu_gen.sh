#!/usr/bin/env bash
# Expert demonstration generation at ALFRED size on a CUDA machine: a train split of 21,000
# episodes (python -m lacma_mjx.data.generate --preset alfred: every training floorplan in one
# batched model, 64x64 camera) in shards of GEN_BATCH expert attempts, stepped in GEN_SLOTS env
# slots (default: the batch). Cold by default: the run compiles everything itself.
#
#   bash bench/run_gpu_gen.sh [OUT_DIR]      # default OUT_DIR: bench_out/gen
#
# Needs the package and a CUDA build of jax (see bench/gpu_setup.sh). Writes to OUT_DIR:
#   gen_log.txt         the progress bar (episodes/s), the summary with the seconds per phase
#                       (tasks, rollout, hash_wait, finish, finish_wait, ...) and the batch's
#                       utilisation, the failures per task type and reason, and the shard files'
#                       modification times (seconds since the epoch), so a cut run still gives
#                       the rate
#   gen_manifest.json, gen_failures.jsonl   the store's manifest and failure records
#   gen_data/           the generated store itself (removed at the start of each run)
#   gen_jax_cache/      the run's compilation cache (emptied at the start of each run)
#
# Overrides (environment):
#   GEN_TRAIN     train episodes (default 21000)
#   GEN_BATCH     expert attempts per shard (default 1024)
#   GEN_SLOTS     env slots stepped together (default: the batch)
#   GEN_LIMIT_S   cut the generation after this many seconds (default: none)
#   WARM=1        first a one-shard run (gen_cold_log.txt, store gen_data_cold/) that fills
#                 the compilation cache, then the full run, which loads the compiled programs
#                 from it: the time of a second run on the same machine
#   COLD_LIMIT_S  cut the WARM=1 one-shard run after this many seconds (default: none)
#   PYTHON, WHEEL_DIR, ALLOW_CPU, MUJOCO_GL: see bench/gpu_setup.sh
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-$REPO/bench_out/gen}"
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"
cd "$REPO"

GEN_TRAIN="${GEN_TRAIN:-21000}"
GEN_BATCH="${GEN_BATCH:-1024}"
GEN_SLOTS="${GEN_SLOTS:-}"
GEN_LIMIT_S="${GEN_LIMIT_S:-}"
COLD_LIMIT_S="${COLD_LIMIT_S:-}"
DATA="$OUT/gen_data"
CACHE="$OUT/gen_jax_cache"

source bench/gpu_setup.sh
bench_device_info | tee "$OUT/gen_device.txt"

gen_args=(--preset alfred --eval 0 --batch "$GEN_BATCH" --camera 64 --compile-cache "$CACHE")
if [ -n "$GEN_SLOTS" ]; then
  gen_args+=(--slots "$GEN_SLOTS")
fi

rm -rf "$CACHE"
if [ -n "${WARM:-}" ]; then
  rm -rf "$OUT/gen_data_cold"
  t0=$(date +%s)
  rc=0
  run_limited "$COLD_LIMIT_S" "$PYTHON" -m lacma_mjx.data.generate "${gen_args[@]}" \
    --train $(( GEN_BATCH * 9 / 10 )) --out "$OUT/gen_data_cold" 2>&1 \
    | tee "$OUT/gen_cold_log.txt" || rc=$?
  echo "== cold one-shard run exit $rc after $(( $(date +%s) - t0 ))s" \
    | tee -a "$OUT/gen_cold_log.txt"
fi

rm -rf "$DATA"
t0=$(date +%s)
rc=0
run_limited "$GEN_LIMIT_S" "$PYTHON" -m lacma_mjx.data.generate "${gen_args[@]}" \
  --train "$GEN_TRAIN" --out "$DATA" 2>&1 | tee "$OUT/gen_log.txt" || rc=$?
echo "== generate exit $rc after $(( $(date +%s) - t0 ))s" | tee -a "$OUT/gen_log.txt"
cp "$DATA/manifest.json" "$OUT/gen_manifest.json" 2>/dev/null || true
cp "$DATA/failures.jsonl" "$OUT/gen_failures.jsonl" 2>/dev/null || true
# failures per task type and reason (the task JSON names its type)
"$PYTHON" - "$DATA/failures.jsonl" <<'PY' 2>&1 | tee -a "$OUT/gen_log.txt" || true
import collections, json, pathlib, sys
p = pathlib.Path(sys.argv[1])
rows = [json.loads(x) for x in p.read_text().splitlines()] if p.exists() else []
c = collections.Counter((r["task"]["task_type"], r["reason"]) for r in rows)
for (t, why), n in sorted(c.items()):
    print(f"failures {t:40s} {n:4d}  {why}")
PY
{ ls -l --time-style=+%s "$DATA/train/" 2>/dev/null || true; } | tee -a "$OUT/gen_log.txt"
exit "$rc"
