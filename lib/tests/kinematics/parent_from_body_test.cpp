// The one joint-transform step is what model.hpp defines: X_tree * motion(q + offset).
#include <catch2/catch.hpp>

#include "dynlab/kinematics/parent_from_body.hpp"
#include "test_support.hpp"

using namespace dynlab;

TEST_CASE("parent_from_body is X_tree * joint_motion(q + offset) on every model", "[fkine]") {
  for (const char* name : {"puma560", "puma560akb", "stanford", "twolink"}) {
    INFO(name);
    const Model& m = test::model(name);
    const VecX q = test::random_q(m, 3);
    for (int i = 0; i < m.n(); ++i) {
      INFO("body " << i);
      const Body& b = m.body(i);
      const Transform expected = b.X_tree * joint_motion(b.type, q(i) + b.offset);
      const Transform X = parent_from_body(b, q(i));
      CHECK_CLOSE(X.matrix(), expected.matrix(), (test::Tolerance{1e-15, 0}));
      Transform in_place;
      parent_from_body(b, joint_angle(b, q(i)), in_place);
      CHECK_CLOSE(in_place.matrix(), X.matrix(), (test::Tolerance{0, 0}));
      // All joints at once (sin_cos instead of libm): the same to rounding.
      JointAngles all;
      joint_angles(m, q, all);
      Transform from_all;
      parent_from_body(b, all[i], from_all);
      CHECK(all[i].theta == joint_angle(b, q(i)).theta);
      CHECK_CLOSE(from_all.matrix(), X.matrix(), (test::Tolerance{1e-15, 0}));
    }
  }
}
