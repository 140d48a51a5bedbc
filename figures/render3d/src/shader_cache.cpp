// settle_shader_cache: Mesa's shader cache off unless the environment names it (shader_cache.hpp).
#include "shader_cache.hpp"

#include <cstdlib>

namespace dynlab::render3d {

void settle_shader_cache() {
  if (std::getenv("MESA_SHADER_CACHE_DISABLE") || std::getenv("MESA_SHADER_CACHE_DIR")) return;
  ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
}

}  // namespace dynlab::render3d
