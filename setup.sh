#!/usr/bin/env bash
# pbrcheck set-up: installs the Debian packages that are missing, then configures and builds.
#   ./setup.sh                 install what is missing, build into ./build (Release)
#   BUILD_DIR=dir BUILD_TYPE=Debug ./setup.sh
#   PBRCHECK_CMAKE_ARGS="-DPBRCHECK_LONG_TESTS=ON" ./setup.sh
set -euo pipefail
cd "$(dirname "$0")"

packages=(
  # toolchain
  g++ cmake ninja-build pkg-config git
  # sanitizers and fuzzing (CMakePresets.json asan, fuzz): clang, its ASan/UBSan runtimes and
  # libFuzzer, llvm-symbolizer for the reports' stack traces
  clang libclang-rt-14-dev llvm
  # tests and benchmarks; stress-ng loads the machine for bench/bench_ab_power and the A/B tests
  libgtest-dev libgmock-dev libbenchmark-dev stress-ng
  # maths, images, JSON, command line
  libglm-dev libboost-dev libopenimageio-dev openimageio-tools libopenexr-dev
  nlohmann-json3-dev libcli11-dev libtbb-dev libtinygltf-dev libpcg-cpp-dev
  # the bounded reference in SIMD lanes (check/reference_lanes.h)
  libxsimd-dev
  # the results store (--store, docs/STORE.md): SQLite, and PostgreSQL through libpqxx; the
  # server, for the tests that start one
  libsqlite3-dev libpqxx-dev postgresql
  # the fleet on Slurm (deploy/slurm, docs/FLEET.md): its test starts munged, slurmctld, slurmd
  slurm-wlm munge
  # headless OpenGL: libepoxy loads GL and EGL; Mesa gives the surfaceless platform and llvmpipe,
  # and lavapipe (mesa-vulkan-drivers) the Vulkan that zink runs on (--driver zink)
  libepoxy-dev libegl-dev libegl1 libegl-mesa0 libgl1-mesa-dri mesa-vulkan-drivers
  # reports: plots by matplotlib; the browser test opens the report in headless Chromium
  python3 python3-matplotlib chromium fonts-dejavu-core
  # the interactive viewer (pbrcheck view): GLFW, Dear ImGui with its backends, GLX through Mesa;
  # its tests run it under Xvfb
  libglfw3-dev libimgui-dev libglx-mesa0 xvfb xauth
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  "${sudo_cmd[@]}" apt-get update -qq
  # The packages' own services (PostgreSQL, munge, slurmctld, slurmd) are not started: the tests
  # start their own, in temporary folders. A policy-rc.d that refuses (101) does that for the
  # install, where no policy of the machine's is in place.
  policy=/usr/sbin/policy-rc.d
  if [ ! -e "$policy" ]; then
    printf '#!/bin/sh\nexit 101\n' | "${sudo_cmd[@]}" tee "$policy" > /dev/null
    "${sudo_cmd[@]}" chmod 755 "$policy"
    trap '"${sudo_cmd[@]}" rm -f "$policy"' EXIT
  fi
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
  if [ "$(trap -p EXIT)" ]; then "${sudo_cmd[@]}" rm -f "$policy"; trap - EXIT; fi
fi

build_dir=${BUILD_DIR:-build}
# shellcheck disable=SC2086
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" ${PBRCHECK_CMAKE_ARGS:-}
cmake --build "$build_dir" --parallel "$(nproc)"
echo "setup: built $build_dir/pbrcheck"
