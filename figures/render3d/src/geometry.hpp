// Private: a Scene tessellated into world-space triangles, grouped by how they are drawn
// (opaque and shadow-casting, on top, translucent one group per ghost / ellipsoid).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dynlab/render3d/scene.hpp"

namespace dynlab::render3d::detail {

struct Vertex {
  float p[3];
  float n[3];
  std::uint8_t c[4];
};

struct Group {
  std::vector<Vertex> vertices;  // triangles
  bool translucent = false;      // depth pre-pass, then blended, sorted back to front
  bool on_top = false;           // drawn after clearing depth
  bool casts_shadow = true;
  bool xray = false;             // parts hidden behind other geometry show through, faintly
};

/// A named point that must be visible for the view to count as showing the robot.
struct LinkPoint {
  std::string name;
  Vec3 point;
};

struct BuiltScene {
  std::vector<Group> groups;  // [0] opaque, [1] on top, [2] overlays (x-ray), then translucent
  double scale = 1;           // the scene's size: the largest robot reach (m)
  bool has_ground = false;
  double ground_z = 0;
  Vec3 ground_centre = Vec3::Zero();
  double ground_radius = 1;
  double grid_step = 0.1;
  std::vector<Vec3> fit_reach;  // framing points for FitTo::reach (envelopes + geometry)
  std::vector<Vec3> fit_scene;  // framing points for FitTo::scene (geometry)
  std::vector<LinkPoint> link_points;
  Bounds bounds;                // of all geometry and envelopes
};

/// Tessellates the scene (deterministic: the same scene gives the same triangles).
BuiltScene build_scene(const Scene& scene);

}  // namespace dynlab::render3d::detail
