// The fields of the worked examples a student's variant may change (see variant_fields.hpp).
#include "variant_fields.hpp"

#include <cstring>

namespace dynlab::examples::detail {

namespace {

// Each setter changes one number; what follows from it (the box's corner, R from the turn) is
// derived after the draw, in student_variant.cpp.
const VariantField fields[] = {
    {"statics_arm", "l1", "m", [](Examples& e, double v) { e.statics_arm.l1 = v; }},
    {"statics_arm", "l2", "m", [](Examples& e, double v) { e.statics_arm.l2 = v; }},
    {"statics_arm", "link_mass", "kg", [](Examples& e, double v) { e.statics_arm.link_mass = v; }},
    {"statics_arm", "load_mass", "kg", [](Examples& e, double v) { e.statics_arm.load_mass = v; }},
    {"statics_arm", "theta1", "deg", [](Examples& e, double v) { e.statics_arm.theta(0) = v; }},
    {"statics_arm", "theta2", "deg", [](Examples& e, double v) { e.statics_arm.theta(1) = v; }},
    {"box", "mass", "kg", [](Examples& e, double v) { e.box.mass = v; }},
    {"box", "a", "m", [](Examples& e, double v) { e.box.size.x() = v; }},
    {"box", "b", "m", [](Examples& e, double v) { e.box.size.y() = v; }},
    {"box", "c", "m", [](Examples& e, double v) { e.box.size.z() = v; }},
    {"box", "yaw", "deg", [](Examples& e, double v) { e.box.rpy.z() = v; }},
    {"rotating_body", "Q_x", "m", [](Examples& e, double v) { e.rotating_body.point.position.x() = v; }},
    {"rotating_body", "Q_y", "m", [](Examples& e, double v) { e.rotating_body.point.position.y() = v; }},
    {"rotating_body", "Q_z", "m", [](Examples& e, double v) { e.rotating_body.point.position.z() = v; }},
    {"rotating_body", "yaw", "deg", [](Examples& e, double v) { e.rotating_body.rpy.z() = v; }},
    {"newton_euler_arm", "q1", "deg", [](Examples& e, double v) { e.newton_euler_arm.q(0) = v; }},
    {"newton_euler_arm", "q2", "deg", [](Examples& e, double v) { e.newton_euler_arm.q(1) = v; }},
    {"newton_euler_arm", "q3", "deg", [](Examples& e, double v) { e.newton_euler_arm.q(2) = v; }},
    {"toolbox_session", "payload_mass", "kg", [](Examples& e, double v) { e.toolbox_session.payload_mass = v; }},
    {"toolbox_session", "payload_z", "m", [](Examples& e, double v) { e.toolbox_session.payload_offset.z() = v; }},
    {"lagrange_arm", "m1", "kg", [](Examples& e, double v) { e.lagrange_arm.parameters.m1 = v; }},
    {"lagrange_arm", "m2", "kg", [](Examples& e, double v) { e.lagrange_arm.parameters.m2 = v; }},
    {"lagrange_arm", "l1", "m", [](Examples& e, double v) { e.lagrange_arm.parameters.l1 = v; }},
    {"lagrange_arm", "lc1", "m", [](Examples& e, double v) { e.lagrange_arm.parameters.lc1 = v; }},
    {"lagrange_arm", "lc2", "m", [](Examples& e, double v) { e.lagrange_arm.parameters.lc2 = v; }},
    {"lagrange_arm", "I1", "kg m^2", [](Examples& e, double v) { e.lagrange_arm.parameters.I1 = v; }},
    {"lagrange_arm", "I2", "kg m^2", [](Examples& e, double v) { e.lagrange_arm.parameters.I2 = v; }},
};

}  // namespace

const VariantField* find_variant_field(const std::string& example, const std::string& name) {
  for (const VariantField& f : fields)
    if (example == f.example && name == f.name) return &f;
  return nullptr;
}

}  // namespace dynlab::examples::detail
