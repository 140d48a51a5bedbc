#!/usr/bin/env bash
# Gradescope runs this once, as root, while it builds the autograder's image (written by
# `grade package --gradescope @ASSIGNMENT@`). It installs the packages the grader needs (only
# those missing), builds the grader from the sources beside it, and closes what a submission must
# never read (hidden cases, model answers, known wrong variants) to everyone but root: submissions
# run as nobody, inside bubblewrap where the kernel allows it.
# Base image: Ubuntu 24.04 or Debian 12 or newer (CMake 3.25+). DYNLAB_AUTOGRADER_ROOT stands for
# /autograder when this is tried out elsewhere (dynlab's own test does).
set -euo pipefail
root=${DYNLAB_AUTOGRADER_ROOT:-/autograder}
src="$root/source"
export CCACHE_BASEDIR="$src"  # paths relative to the sources: a rebuilt image reuses the cache

packages=(build-essential cmake ninja-build pkg-config libeigen3-dev libpugixml-dev libfmt-dev libcli11-dev
          nlohmann-json3-dev libboost-dev libcairo2-dev libpango1.0-dev libosmesa6-dev fonts-dejavu-core
          bubblewrap unzip libseccomp-dev libarchive-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup.sh: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S "$src" -B "$src/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDYNLAB_TESTS=OFF \
      -DDYNLAB_ROOMS="@ROOMS@" >/dev/null
cmake --build "$src/build" --target grade -- -j "$(nproc)"

# nobody may read the toolchain (headers, archives, the precompiled header), nothing else of it.
chmod -R a+rX "$src"
chmod -R go-rwx "$src/autograder/cases" "$src/autograder/fingerprints" "$src/solutions" "$src/build/solutions" \
                "$src/build/bin"
find "$src/build/lib" -name 'libdynlab_solution_*' -exec chmod go-rwx {} +
echo "setup.sh: the grader for @ASSIGNMENT@ is ready"
