// The instructor edition's expected answers, read from the grader's visible cases (see the header).
#include "dynlab/workbook/expected.hpp"

#include <map>
#include <stdexcept>
#include <tuple>

#include "dynlab/examples/worked_examples.hpp"
#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/build.hpp"
#include "dynlab/grader/cases.hpp"
#include "dynlab/grader/student_cases.hpp"

namespace dynlab::workbook {

// number(): the workbook's one number format is defined with the computed numbers (numbers.cpp).

namespace {

CaseValue value_of(const std::string& name, const grader::json& v) {
  CaseValue out;
  out.name = name;
  if (v.is_string()) {
    out.text = v.get<std::string>();
    return out;
  }
  if (v.is_number()) {
    out.values = {v.get<double>()};
    out.rows = out.cols = 1;
    out.text = number(out.values[0]);
    return out;
  }
  if (!v.is_array())
    throw std::runtime_error("case value '" + name +
                             "' is neither a string, a number nor an array");
  const bool matrix = !v.empty() && v[0].is_array();
  if (!matrix) {
    out.rows = 1;
    out.cols = static_cast<int>(v.size());
    out.text = "(";
    for (std::size_t i = 0; i < v.size(); ++i) {
      out.values.push_back(v[i].get<double>());
      out.text += (i ? ", " : "") + number(out.values.back());
    }
    out.text += ")";
    return out;
  }
  out.rows = static_cast<int>(v.size());
  out.cols = static_cast<int>(v[0].size());
  out.text = "[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    out.text += i ? "; " : "";
    for (std::size_t j = 0; j < v[i].size(); ++j) {
      out.values.push_back(v[i][j].get<double>());
      out.text += (j ? " " : "") + number(out.values.back());
    }
  }
  out.text += "]";
  return out;
}

}  // namespace

std::string visible_cases_path(const std::string& assignment) {
  return grader::toolchain().cases_dir + "/" + assignment + "/visible.xml";
}

namespace {

/// The student's visible cases, as make-cases --student writes them; made once per process
/// (both passes of both editions print them).
const grader::CaseSet& student_visible_cases(const grader::Assignment& a, const AnswerKey& key) {
  static std::map<std::tuple<std::string, std::string, unsigned>, grader::CaseSet> made;
  const auto at = std::make_tuple(a.name, key.student, key.seed);
  if (const auto found = made.find(at); found != made.end()) return found->second;
  if (examples::selected_examples().student != key.student)
    throw std::logic_error("the expected answers of student " + key.student +
                           " need that student's examples selected first");
  std::vector<grader::CaseSet> sets = grader::student_case_sets(a, "visible", key.seed);
  if (sets.empty()) throw std::runtime_error("no visible cases of " + a.name + " for student " + key.student);
  return made.emplace(at, std::move(sets.front())).first->second;
}

}  // namespace

std::vector<ExpectedAnswer> expected_answers(const std::string& assignment, const AnswerKey& key) {
  const grader::Assignment& a = grader::find_assignment(assignment);
  const std::string path = key.student.empty()
                               ? visible_cases_path(assignment)
                               : "the visible cases of student " + key.student + " (" + assignment + ")";
  const grader::CaseSet stored = key.student.empty() ? grader::read_cases(path) : grader::CaseSet{};
  const grader::CaseSet& set = key.student.empty() ? stored : student_visible_cases(a, key);
  std::vector<ExpectedAnswer> out;
  for (const grader::FunctionSpec& f : a.functions) {
    const grader::Case* first = nullptr;
    for (const grader::Case& c : set.cases)
      if (c.function == f.name) {
        first = &c;
        break;
      }
    if (!first) throw std::runtime_error(path + ": no visible case of " + f.name);
    ExpectedAnswer answer;
    answer.function = f.name;
    answer.case_id = first->id;
    answer.note = first->note;
    for (const auto& [name, v] : first->inputs.items()) answer.inputs.push_back(value_of(name, v));
    for (const grader::OutputSpec& o : f.outputs) {
      const auto e = first->expected.find(o.name);
      if (e == first->expected.end())
        throw std::runtime_error(path + ": case " + f.name + ":" + first->id +
                                 " has no reference for " + o.name);
      answer.outputs.push_back(value_of(o.name, *e));
    }
    out.push_back(std::move(answer));
  }
  return out;
}

}  // namespace dynlab::workbook
