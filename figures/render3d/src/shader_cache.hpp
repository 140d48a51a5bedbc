// Private: whether Mesa keeps its shader cache, decided once, before the first context.
#pragma once

namespace dynlab::render3d {

/// Mesa writes compiled shaders under ~/.cache unless told otherwise. dynlab leaves no trace
/// there: the cache is switched off (MESA_SHADER_CACHE_DISABLE=true) unless the environment
/// already decides it, by MESA_SHADER_CACHE_DISABLE itself or by naming a folder for it in
/// MESA_SHADER_CACHE_DIR (the test suite names one in the build tree, so that each rendering
/// test process takes the shaders the first one compiled). Call before OSMesa makes a context.
void settle_shader_cache();

}  // namespace dynlab::render3d
