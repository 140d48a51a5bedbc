// The workbook's one spelling of each unit (issue 15's unit style: "N·m", never "N m"; "rad/s²"),
// so that a chapter writes units::torque rather than typing the unit into its prose.
#pragma once

#include <string>

namespace dynlab::workbook::units {

inline const std::string torque = "N·m";           ///< joint torque, moment
inline const std::string angular_acc = "rad/s²";   ///< angular acceleration
inline const std::string inertia = "kg·m²";        ///< moment of inertia

/// "31.6399 N·m": a printed value and its unit, one space apart.
inline std::string with_unit(const std::string& value, const std::string& unit) { return value + " " + unit; }

}  // namespace dynlab::workbook::units
