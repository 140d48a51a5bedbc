// What automatic framing fits: the world points of a scene's drawn geometry (FitTo::scene) or of
// everything its robots can reach (FitTo::reach). Projected with an image's camera they give the
// drawing's bounding box in the image, e.g. to check that a robot fills its view.
//
// Example:
//   std::vector<Vec3> pts = framing_points(scene, FitTo::scene);
//   for (const Vec3& p : pts) { PixelPoint at = image.project(p); /* ... */ }
#pragma once

#include <vector>

#include "dynlab/render3d/renderer.hpp"
#include "dynlab/render3d/scene.hpp"

namespace dynlab::render3d {

/// The points the preset cameras frame for `fit` (deterministic; tessellates the scene).
std::vector<Vec3> framing_points(const Scene& scene, FitTo fit);

}  // namespace dynlab::render3d
