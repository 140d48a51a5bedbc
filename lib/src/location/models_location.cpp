// The fallback models folder of this build (see models_location.hpp).
#include "models_location.hpp"

namespace dynlab::detail {

const char* fallback_models_dir() { return DYNLAB_FALLBACK_MODELS_DIR; }

}  // namespace dynlab::detail
