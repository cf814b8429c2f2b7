#!/usr/bin/env bash
# Installs every Debian package aprl needs (build, tests, benchmarks). Idempotent: when all packages are
# present it only checks and returns, without touching the network.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev            # network layers
  libdnnl-dev              # oneDNN matmul: agent.matmul = onednn / onednn_bf16 (issue 18)
  ocl-icd-opencl-dev       # only a recommends of libdnnl-dev, but its CMake package requires OpenCL
  libmujoco-dev libqhull-dev  # physics (MuJoCo 2.2.2; its CMake package names the qhull headers)
  libtomlplusplus-dev      # configs
  libcli11-dev             # command line
  nlohmann-json3-dev       # summary.json, safetensors headers
  libgtest-dev libgmock-dev googletest
  libbenchmark-dev
  python3 python3-numpy python3-torch   # bench/compare/droq_torch.py
  libopenblas0-pthread     # the BLAS Debian's torch should run on (the reference BLAS is ~20x slower)
  libosmesa6-dev ffmpeg    # videos: offscreen software OpenGL for MuJoCo, H.264 encoding (and ffprobe in tests)
  python3-matplotlib       # aprl report: tools/plot_runs.py
  slurm-wlm munge          # aprl sweep --slurm, and the single-node Slurm of its test
  clang libclang-rt-14-dev # the libFuzzer target of the Go1 state decoder
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install_deps: installing ${missing[*]}"
sudo_cmd=""
if [ "$(id -u)" -ne 0 ]; then sudo_cmd="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo_cmd apt-get update -qq
$sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
