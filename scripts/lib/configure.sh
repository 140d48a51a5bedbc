# Shared by scripts/main and scripts/test: configure (once) and build with the right preset.
# CI (CI=true) uses the "ci" preset, which turns warnings into errors.
if [[ "${CI:-}" == "true" ]]; then DYNLAB_PRESET=ci; else DYNLAB_PRESET=default; fi

dynlab_configure_and_build() {
  if [[ ! -f build/CMakeCache.txt ]] || ! grep -q "DYNLAB_PRESET:STRING=$DYNLAB_PRESET" build/CMakeCache.txt; then
    cmake --preset "$DYNLAB_PRESET" -DDYNLAB_PRESET="$DYNLAB_PRESET" >/dev/null
  fi
  cmake --build --preset "$DYNLAB_PRESET"
}
