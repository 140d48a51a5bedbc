// The harness: the small program that the grader builds around a submission. It reads one case
// (JSON) on stdin, calls the student's function through an adapter, and writes the outputs as
// JSON, with the run's token, to file descriptor 3 — a pipe only the grader reads. The grader,
// not the harness and never the submission, decides and writes the results.
#pragma once

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "dynlab/model/model.hpp"
#include "dynlab/util/eigen_json.hpp"

namespace dynlab::harness {

using json = nlohmann::json;

/// An adapter: decodes a case's inputs, calls the student's function(s), encodes the outputs.
using Adapter = std::function<json(const json& inputs)>;

/// The adapters of the assignment this harness is built for, by case function name.
/// Each assignment's adapter file defines it.
const std::map<std::string, Adapter>& adapters();

// Decoding and encoding helpers shared by the adapters: names for dynlab's one Eigen<->JSON codec
// (dynlab/util/eigen_json.hpp), which adapters may also call directly for other fixed sizes.
// Inputs of a wrong size or non-finite are refused; non-finite outputs are written as null.
VecX vec(const json& j);
Vec3 vec3(const json& j);
Mat3 mat3(const json& j);  ///< from [[row], [row], [row]]
MatX mat(const json& j);   ///< from rows
json to_json(const VecX& v);
json to_json(const MatX& m);  ///< rows
json to_json(const std::vector<Vec3>& per_link);  ///< one [x y z] row per link
/// Whether the seccomp filter of seal.cpp is in force (main refuses to run a case without it).
bool sealed();
/// With --cases (argv[1]): serves the cases on stdin, one forked child per case; returns true in
/// each child and never returns in the server (case_server.cpp). False without --cases.
bool serve_cases(int argc, char** argv);
/// The shipped robot named in inputs["robot"], loaded once.
const Model& robot_model(const json& inputs);

}  // namespace dynlab::harness
