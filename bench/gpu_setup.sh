# Sourced by the bench/run_gpu*.sh scripts, from the repository root: checks that the
# package, mujoco and a CUDA build of jax import and that jax sees a GPU, and sets the
# environment the benchmarks run under. Nothing is installed unless WHEEL_DIR is set.
#
# Prerequisites (once per machine, from the repository root):
#   pip install -e . "jax[cuda12]>=0.10.2,<0.13"     # or jax[cuda13] with a CUDA 13 driver
#
# Environment:
#   PYTHON=...       the interpreter (default: python3, e.g. the virtualenv's)
#   WHEEL_DIR=DIR    offline install for a machine without internet: every wheel in DIR (an
#                    absolute path, or one relative to the repository root) is installed first
#                    with `pip install --no-index --find-links DIR DIR/*.whl`; make DIR on a
#                    machine with internet and the same Python version, e.g.
#                    `pip wheel -w DIR . "jax[cuda12]>=0.10.2,<0.13"`
#   ALLOW_CPU=1      run even though jax sees no GPU (to try a script with small sizes)
#   MUJOCO_GL        MuJoCo's OpenGL backend; set to egl here when unset and the system's EGL
#                    library is installed (Debian/Ubuntu: apt-get install libegl1 libgl1). The
#                    benchmarks themselves render with the JAX ray caster, not MuJoCo's renderer.
#   XLA_PYTHON_CLIENT_MEM_FRACTION  GPU memory jax may take (default here 0.9)

PYTHON="${PYTHON:-python3}"
export PYTHON
export PYTHONPATH="$PWD${PYTHONPATH:+:$PYTHONPATH}"
export PYTHONUNBUFFERED=1
export XLA_PYTHON_CLIENT_MEM_FRACTION="${XLA_PYTHON_CLIENT_MEM_FRACTION:-0.9}"

if [ -z "${LACMA_BENCH_READY:-}" ]; then
  if [ -n "${WHEEL_DIR:-}" ]; then
    echo "== installing the wheels of $WHEEL_DIR (offline)"
    "$PYTHON" -m pip install -q --no-index --find-links "$WHEEL_DIR" "$WHEEL_DIR"/*.whl
  fi
  if [ -z "${MUJOCO_GL:-}" ] && "$PYTHON" -c \
      'import ctypes.util, sys; sys.exit(0 if ctypes.util.find_library("EGL") else 1)'; then
    export MUJOCO_GL=egl
  fi
  if ! "$PYTHON" - <<'PY'
import os, sys
try:
    import lacma_mjx  # noqa: F401  (picks MuJoCo's GL backend before mujoco is imported)
    import jax
    import mujoco
except ImportError as e:
    sys.exit(f"error: {e}. Install the package first, from the repository root: "
             "pip install -e . \"jax[cuda12]>=0.10.2,<0.13\" (or jax[cuda13])")
backend = jax.default_backend()
print(f"== jax {jax.__version__} ({backend}: {jax.devices()[0].device_kind}), "
      f"mujoco {mujoco.__version__}, MUJOCO_GL={os.environ.get('MUJOCO_GL')}")
if backend != "gpu" and not os.environ.get("ALLOW_CPU"):
    sys.exit("error: jax sees no GPU. Install a CUDA build of jax "
             "(pip install -U \"jax[cuda12]>=0.10.2,<0.13\", or jax[cuda13]), "
             "or set ALLOW_CPU=1 to run on the CPU anyway")
PY
  then
    exit 1
  fi
  export LACMA_BENCH_READY=1
fi

# bench_device_info: the GPU as nvidia-smi sees it (name, memory, driver), for the logs
bench_device_info() {
  if command -v nvidia-smi >/dev/null 2>&1; then
    nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv || true
  else
    echo "(nvidia-smi not available)"
  fi
  echo "== CPU cores: $(nproc)"
}

# run_limited SECONDS CMD...: CMD, cut after SECONDS when SECONDS is set and not 0 (the
# benchmarks write their results as they go, so a cut run keeps what it measured)
run_limited() {
  local limit="$1" rc=0
  shift
  if [ -z "$limit" ] || [ "$limit" = 0 ]; then
    "$@" || rc=$?
    return "$rc"
  fi
  timeout -k 10 "$limit" "$@" || rc=$?
  if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
    echo "== cut after ${limit}s; what was measured so far is on disk"
  fi
  return "$rc"
}
