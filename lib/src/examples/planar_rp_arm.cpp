// The planar RP arm of the Lagrange lesson (planar_rp_arm.hpp).
#include "dynlab/examples/planar_rp_arm.hpp"

#include <cmath>

#include "dynlab/dynamics/planar_2r.hpp"
#include "dynlab/model/robot_file.hpp"

namespace dynlab::examples {

const PlanarRpArm& planar_rp_arm() {
  static const PlanarRpArm example = [] {
    const Planar2rParameters two = planar_2r_parameters(Model(load_robot("twolink").robot));
    PlanarRpArm e;
    e.parameters = {two.m1, two.m2, two.lc1, 0.02, 0.01, two.g};  // kg, kg, m, kg m², kg m², m/s²
    e.q = Eigen::Vector2d(M_PI / 6, two.l1 / 2);
    e.provenance = {Source::ours,
                    "the lecture derives no RP arm: twolink's masses, lc1 and g, small inertias and the slide "
                    "half a link out are the courseware's choice"};
    return e;
  }();
  return example;
}

}  // namespace dynlab::examples
