// The instructor edition's expected answers, read from the grader's visible cases (see the header).
#include "dynlab/workbook/expected.hpp"

#include <stdexcept>

#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/build.hpp"
#include "dynlab/grader/cases.hpp"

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

std::vector<ExpectedAnswer> expected_answers(const std::string& assignment) {
  const grader::Assignment& a = grader::find_assignment(assignment);
  const std::string path = visible_cases_path(assignment);
  const grader::CaseSet set = grader::read_cases(path);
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
