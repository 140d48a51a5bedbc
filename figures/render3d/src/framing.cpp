// The framing points of a scene, as the renderer's automatic framing uses them.
#include "dynlab/render3d/framing.hpp"

#include "geometry.hpp"

namespace dynlab::render3d {

std::vector<Vec3> framing_points(const Scene& scene, FitTo fit) {
  detail::BuiltScene built = detail::build_scene(scene);
  return fit == FitTo::reach ? std::move(built.fit_reach) : std::move(built.fit_scene);
}

}  // namespace dynlab::render3d
