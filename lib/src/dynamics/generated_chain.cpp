// Seeded serial chains of n revolute links (generated_chain.hpp).
#include "dynlab/dynamics/generated_chain.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "dynlab/dynamics/inertia_solids.hpp"

namespace dynlab {

Robot generated_chain(int n, unsigned seed) {
  if (n < 1 || n > max_joints)
    throw std::invalid_argument("generated_chain: n must be 1.." + std::to_string(max_joints));
  std::mt19937 rng(seed);
  auto uniform = [&rng](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  const double twists[3] = {0.0, M_PI / 2, -M_PI / 2};
  const double width = 0.06;  // m, the boxes' cross-section
  Robot robot;
  robot.name = "chain" + std::to_string(n);
  for (int i = 0; i < n; ++i) {
    Link link;
    link.name = "link" + std::to_string(i + 1);
    link.dh.a = uniform(0.1, 0.5);
    link.dh.d = uniform(0.0, 0.2);
    link.dh.alpha = twists[std::uniform_int_distribution<int>(0, 2)(rng)];
    link.dyn.m = uniform(0.5, 5.0);
    const MassProperties box = solid_box(link.dyn.m, link.dh.a, width, width);
    link.dyn.I = box.I_com;
    link.dyn.r = Vec3(-link.dh.a / 2, 0, 0);  // the link's middle, in its distal DH frame
    robot.links.push_back(link);
  }
  robot.configurations.push_back({"qz", VecX::Zero(n)});
  return robot;
}

}  // namespace dynlab
