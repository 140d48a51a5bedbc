#!/usr/bin/env bash
# Gradescope runs this once, as root, while it builds the autograder's image (written by
# `grade package --gradescope @ASSIGNMENT@`; the PrairieLearn package's Dockerfile runs it too). It installs the packages the grader needs (only
# those missing), builds the grader from the sources beside it, and closes what a submission must
# never read (hidden cases, model answers, known wrong variants) to everyone but root: submissions
# run as nobody, inside bubblewrap where the kernel allows it.
# Base image: Ubuntu 24.04 or Debian 12 or newer (the CMake that CMakeLists.txt requires; Ubuntu
# 22.04's 3.22 is refused before anything is built). Where the distribution no longer ships OSMesa
# (Mesa 25.1 and later) the grader is built without the 3D renderer and draws the robot in 2D.
# DYNLAB_AUTOGRADER_ROOT stands for /autograder when this is tried out elsewhere (dynlab's own
# test does). Arguments, if any, go to CMake's configure: dynlab's test passes its own build's
# -DDYNLAB_WERROR, so that the image's compiler calls are that build's and ccache answers them
# (CMakeLists.txt's ccache launcher hashes paths relative to the sources).
set -euo pipefail
root=${DYNLAB_AUTOGRADER_ROOT:-/autograder}
src="$root/source"

packages=(build-essential cmake ninja-build pkg-config libeigen3-dev libpugixml-dev libfmt-dev libcli11-dev
          nlohmann-json3-dev libboost-dev libcairo2-dev libpango1.0-dev libosmesa6-dev fonts-dejavu-core
          bubblewrap unzip libseccomp-dev libarchive-dev libssl-dev)

# The CMake CMakeLists.txt asks for, read from it; an older one is refused with a sentence that
# says what to do, not a bare CMake error at configure.
needed=$(sed -n 's/^cmake_minimum_required(VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
check_cmake() {
  command -v cmake >/dev/null || return 0  # not installed yet: the packages below bring it
  local have
  have=$(cmake --version | sed -n '1s/^cmake version \([0-9.]*\).*/\1/p')
  if [[ "$(printf '%s\n%s\n' "$needed" "$have" | sort -V | head -n1)" != "$needed" ]]; then
    echo "setup.sh: this image has CMake $have; the grader needs CMake $needed or newer." >&2
    echo "setup.sh: Ubuntu 22.04 ships 3.22. Choose the Ubuntu 24.04 base image (or Debian 12 or newer)" >&2
    echo "setup.sh: in the autograder's settings and upload the zip again." >&2
    exit 1
  fi
}
check_cmake

# One dpkg-query for all of them (a call costs about 30 ms; there are 20 packages). It fails when
# one is unknown to dpkg, and still lists the others.
installed=$'\n'$({ dpkg-query -W -f='${Package} ${Status}\n' "${packages[@]}" 2>/dev/null || true; } |
                 awk '$3 == "ok" && $4 == "installed" {print $1}')$'\n'
missing=()
for p in "${packages[@]}"; do
  [[ $installed == *$'\n'"$p"$'\n'* ]] || missing+=("$p")
done
render3d=ON
if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  if [[ " ${missing[*]} " == *" libosmesa6-dev "* ]] && ! apt-cache show libosmesa6-dev >/dev/null 2>&1; then
    echo "setup.sh: this distribution has no libosmesa6-dev (Mesa 25.1 and later): the reports draw the robot in 2D"
    missing=("${missing[@]/libosmesa6-dev}")
    render3d=OFF
  fi
  echo "setup.sh: installing ${missing[*]}"
  apt-get install -y -qq --no-install-recommends ${missing[*]}
  check_cmake
fi

cmake -S "$src" -B "$src/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDYNLAB_TESTS=OFF \
      -DDYNLAB_RENDER3D="$render3d" -DDYNLAB_ROOMS="@ROOMS@" "$@" >/dev/null
cmake --build "$src/build" --target grade -- -j "$(nproc)"
# The known mistakes, built and run on every case now: a failing submission is then diagnosed
# from their stored outputs in a second, not after building each variant (26 s against 1.8 s).
if [[ -d "$src/autograder/fingerprints/@ASSIGNMENT@" ]]; then
  "$src/build/bin/grade" --assignment @ASSIGNMENT@ --cases all --quiet \
    --write-variant-outputs "$src/build/known-mistakes.json"
fi

# nobody may read the toolchain (headers, archives, the precompiled header), nothing else of it.
chmod -R a+rX "$src"
chmod -R go-rwx "$src/autograder/cases" "$src/autograder/fingerprints" "$src/solutions" "$src/build/solutions" \
                "$src/build/bin"
[[ -f "$src/build/known-mistakes.json" ]] && chmod go-rwx "$src/build/known-mistakes.json"
find "$src/build/lib" -name 'libdynlab_solution_*' -exec chmod go-rwx {} +
echo "setup.sh: the grader for @ASSIGNMENT@ is ready"
