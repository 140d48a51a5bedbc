// The workbook's chapters, in the lecture's order, and its appendix. Each chapter's prose binds
// to the computed numbers (numbers.hpp) and the worked examples; none types a number.
#pragma once

#include <vector>

#include "../writer.hpp"
#include "dynlab/workbook/class_answers.hpp"

namespace dynlab::workbook {

Chapter rigid_body_chapter(const Numbers& n);
Chapter inertia_tensors_chapter(const Numbers& n);
Chapter newton_euler_chapter(const Numbers& n);
Chapter equations_of_motion_chapter(const Numbers& n);
Chapter lagrange_chapter(const Numbers& n);
Chapter statics_chapter(const Numbers& n);
Chapter toolbox_dynamics_chapter(const Numbers& n);
Chapter trajectory_torques_chapter(const Numbers& n);
Chapter ethics_chapter(const Numbers& n);

/// Every chapter, in order.
std::vector<Chapter> chapters(const Numbers& n);

/// The appendix: the models' parameters and the notation.
void write_appendix(Writer& w);

/// The instructor edition's appendix `letter` ("B"): every roster student's answers, a table per
/// varied example (dynlab/workbook/class_answers.hpp).
void write_class_answers(Writer& w, const std::vector<ClassAnswerTable>& tables, const std::string& letter);

}  // namespace dynlab::workbook
