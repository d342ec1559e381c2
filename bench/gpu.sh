#!/usr/bin/env bash
# One short GPU lease: build the CUDA backend, run its tests, time Table 3 (GPU against CPU).
# Usage: OUT=/some/dir bash bench/gpu.sh   (results: $OUT/gpu_results.txt; default OUT=build/gpu-out)
# Needs: CMake >= 3.25, a C++20 compiler, the build deps of fascia, CUDA at /usr/local/cuda.
# Exits non-zero when the build, a device test or the GPU-vs-CPU check fails, or when the
# device tests were skipped (no usable device).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
OUT=${OUT:-$ROOT/build/gpu-out}
mkdir -p "$OUT"
RESULTS=$OUT/gpu_results.txt
: > "$RESULTS"
exec > >(tee -a "$RESULTS") 2>&1
TEE_PID=$!
# On exit, close the pipe and let tee finish writing the results file.
trap 'rc=$?; exec >&- 2>&-; wait "$TEE_PID" 2>/dev/null || true; exit $rc' EXIT
BUILD=$ROOT/build/gpu
JOBS=$(nproc 2>/dev/null || echo 8)
START=$(date +%s)
stamp() { echo "== [$(( $(date +%s) - START )) s] $*"; }

stamp "fascia CUDA backend check, $(date -u +%FT%TZ), commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
nvidia-smi || { echo "nvidia-smi failed: no usable NVIDIA driver/device"; exit 1; }
export PATH=/usr/local/cuda/bin:$PATH
nvcc --version | tail -2

# Architecture: the device's compute capability (e.g. 9.0 -> 90), else CMake's "native", else 90.
ARCH=$(nvidia-smi --query-gpu=compute_cap --format=csv,noheader 2>/dev/null | head -1 | tr -d ' .' || true)
[[ "$ARCH" =~ ^[0-9]+$ ]] || ARCH=native
GEN=()
command -v ninja >/dev/null && GEN=(-G Ninja)
configure() {
  rm -rf "$BUILD"
  cmake -S "$ROOT" -B "$BUILD" "${GEN[@]}" -DCMAKE_BUILD_TYPE=Release -DFASCIA_CUDA=ON \
    -DCMAKE_CUDA_COMPILER=/usr/local/cuda/bin/nvcc -DCMAKE_CUDA_ARCHITECTURES="$1" \
    -DFASCIA_BUILD_TESTS=ON -DFASCIA_BUILD_BENCHMARKS=ON
}
stamp "configure (CUDA architectures $ARCH)"
configure "$ARCH" || { stamp "configure with $ARCH failed, retrying with 90"; ARCH=90; configure 90; }
stamp "build test_gpu gpu_bench with $JOBS jobs"
cmake --build "$BUILD" -j "$JOBS" --target test_gpu gpu_bench

stamp "tests (CPU checks of the device math and scheme, then the device against the CPU)"
TEST_LOG=$OUT/test_gpu.log
set +e
"$BUILD/test_gpu" --gtest_color=no 2>&1 | tee "$TEST_LOG"
TEST_RC=${PIPESTATUS[0]}
set -e
if [[ $TEST_RC -ne 0 ]]; then stamp "FAILED: test_gpu exited with $TEST_RC"; exit 1; fi
if grep -q '^\[  SKIPPED \]' "$TEST_LOG"; then
  stamp "FAILED: device tests were skipped on a GPU machine:"; grep -A1 'Skipped' "$TEST_LOG" || true; exit 1
fi

stamp "benchmark (Table 3: ms per step, GPU and CPU on this machine)"
timeout 300 "$BUILD/gpu_bench" --steps 20 --cpu-seconds 4 --out "$OUT/gpu_table.txt"
stamp "done: results in $RESULTS"
