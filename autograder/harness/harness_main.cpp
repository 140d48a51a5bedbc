// The harness's main: one case in on stdin, one result out on fd 3 (see harness.hpp).
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <string>

#include "exercise.hpp"
#include "harness.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/util/eigen_json.hpp"
#include "dynlab/version.hpp"

namespace dynlab::harness {

// The adapters' names for dynlab's one Eigen<->JSON codec (dynlab/util/eigen_json.hpp). A case's
// inputs are the grader's: one of the wrong size is refused with the codec's message. A
// submission's outputs may hold NaN or infinity: they go out as the text "NaN", "inf" or "-inf",
// which the grader reports as such.
VecX vec(const json& j) { return vector_from_json<VecX>(j, "case input"); }

Vec3 vec3(const json& j) { return vector_from_json<Vec3>(j, "case input"); }

MatX mat(const json& j) { return matrix_from_json<MatX>(j, "case input"); }

Mat3 mat3(const json& j) { return matrix_from_json<Mat3>(j, "case input"); }

json to_json(const VecX& v) { return to_json_vector(v, NonFinite::as_text, "output"); }

json to_json(const MatX& m) { return to_json_rows(m, NonFinite::as_text, "output"); }

json to_json(const std::vector<Vec3>& per_link) {
  json a = json::array();
  for (const Vec3& v : per_link) a.push_back(to_json_vector(v, NonFinite::as_text, "output"));
  return a;
}

const Model& robot_model(const json& inputs) {
  static std::map<std::string, std::unique_ptr<Model>> cache;
  const std::string name = inputs.at("robot").get<std::string>();
  auto& slot = cache[name];
  if (!slot) slot = std::make_unique<Model>(load_robot(name).robot);
  return *slot;
}

}  // namespace dynlab::harness

namespace {

/// Writes the result to fd 3 in one go; nothing else in the process knows the token.
void report(const std::string& token, const nlohmann::json& body) {
  nlohmann::json out = body;
  out["token"] = token;
  const std::string text = out.dump() + "\n";
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t w = ::write(3, text.data() + done, text.size() - done);
    if (w <= 0) return;
    done += static_cast<std::size_t>(w);
  }
}

}  // namespace

int main(int argc, char** argv) {
  using dynlab::harness::json;
  if (dynlab::answered_version(argc, argv)) return 0;
  std::string input((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
  std::fclose(stdin);
  json request;
  try {
    request = json::parse(input);
  } catch (const json::exception& e) {
    std::cerr << "harness: cannot read the case: " << e.what() << "\n";
    return 3;
  }
  const std::string token = request.value("token", "");
  request.erase("token");  // not kept where the submission could look
  input.assign(input.size(), ' ');
  if (!dynlab::harness::sealed()) {
    report(token, {{"status", "error"}, {"message", "the harness could not seal itself (seccomp unavailable)"}});
    return 3;
  }
  const auto& table = dynlab::harness::adapters();
  const std::string function = request.value("function", "");
  const auto it = table.find(function);
  if (it == table.end()) {
    report(token, {{"status", "error"}, {"message", "the harness has no function '" + function + "'"}});
    return 3;
  }
  try {
    const json outputs = it->second(request.at("inputs"));
    report(token, {{"status", "ok"}, {"outputs", outputs}});
  } catch (const dynlab::exercise::NotDoneYet& e) {
    report(token, {{"status", "not_done"}, {"message", e.what()}});
  } catch (const std::exception& e) {
    report(token, {{"status", "exception"}, {"message", e.what()}});
  } catch (...) {
    report(token, {{"status", "exception"}, {"message", "an exception that is not a std::exception"}});
  }
  return 0;
}
