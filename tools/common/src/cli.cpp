#include "dynlab/cli/cli.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "dynlab/cli/completion.hpp"
#include "dynlab/cli/input_policy.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/util/eigen_json.hpp"
#include "dynlab/util/files.hpp"
#include "dynlab/util/numbers.hpp"
#include "dynlab/version.hpp"

namespace dynlab::cli {

void add_robot_options(CLI::App& app, RobotOptions& options) {
  app.add_option("--robot", options.robot,
                 "shipped model (puma560, puma560akb, twolink, stanford, ...), a dynlab .xml file "
                 "or a .urdf")
      ->capture_default_str();
  app.add_option("--base", options.base_link, "URDF: the chain's first link (default: the root)");
  app.add_option("--tip", options.tip_link,
                 "URDF: the chain's last link (default: the end of the longest path)");
  app.add_flag("--strict", options.strict,
               "treat physically unrealisable parameters (warnings) as errors");
  app.add_flag("--verbose", options.verbose,
               "print the robot's data warnings on stderr. The published Puma 560 data has two (link 1: "
               "zero mass with inertia; link 3: a tensor breaking the triangle inequality), used as given as "
               "the toolbox does; other runs stay quiet about them (dynlab show always lists them)");
  app.add_option("--payload", options.payload,
                 "M,X,Y,Z: replace the last link's mass and COM, as the toolbox's payload(M, [X Y Z])");
}

std::string warning_summary(const LoadedRobot& loaded) {
  std::string s = "warning: " + loaded.robot.name + ": physically unrealisable data, used as given as the toolbox does (--strict refuses it):";
  for (const Diagnostic& d : loaded.warnings) {
    std::string m = d.message.substr(0, d.message.find(':'));
    s += " " + (d.link.empty() ? std::string() : d.link + ": ") + m + ";";
  }
  s.back() = '.';
  return s;
}

Model load_model(const RobotOptions& options) {
  const bool urdf = options.robot.size() >= 5 && options.robot.compare(options.robot.size() - 5, 5, ".urdf") == 0;
  if (!urdf && !(options.base_link.empty() && options.tip_link.empty()))
    throw UsageError("--base and --tip choose a chain in a .urdf robot; " + options.robot + " is not one");
  LoadedRobot loaded;
  try {
    loaded = load_robot(options.robot, LoadOptions{options.strict, options.base_link, options.tip_link});
  } catch (const ModelError& e) {
    throw UsageError(e.what());
  }
  static bool warned = false;
  if (options.verbose && !warned && !loaded.warnings.empty()) {
    std::cerr << warning_summary(loaded) << "\n";
    warned = true;
  }
  if (!options.payload.empty()) {
    const VecX p = fixed_vector(options.payload, 4, "--payload");
    if (p(0) < 0) throw UsageError("--payload: the mass must not be negative");
    loaded.robot = with_payload(std::move(loaded.robot), p(0), Vec3(p(1), p(2), p(3)));
  }
  try {
    return Model(std::move(loaded.robot));
  } catch (const ModelError& e) {
    throw UsageError(e.what());
  }
}

namespace {

VecX numbers_or_throw(const std::string& text, const std::string& what) {
  require_no_empty_field(text, what);
  const auto values = parse_number_list(text);
  if (!values || values->empty())
    throw UsageError(fmt::format("{}: \"{}\" is not a list of finite numbers", what, text));
  const VecX v = Eigen::Map<const VecX>(values->data(), static_cast<Eigen::Index>(values->size()));
  note_input(what, v);
  return v;
}

/// nlohmann's message without its "[json.exception.parse_error.101] " prefix.
std::string json_reason(const nlohmann::json::exception& e) {
  const std::string m = e.what();
  const auto end = m.find("] ");
  return end == std::string::npos ? m : m.substr(end + 2);
}

nlohmann::json parse_json_or_throw(const std::string& text, const std::string& path, const std::string& what) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::out_of_range& e) {  // 1e400: a number no double holds
    throw UsageError(fmt::format("{}: {}: a number is too large to be a finite double ({})", what, path, json_reason(e)));
  } catch (const nlohmann::json::exception& e) {
    throw UsageError(fmt::format("{}: {}: not valid JSON: {}", what, path, json_reason(e)));
  }
}

}  // namespace

VecX fixed_vector(const std::string& text, int size, const std::string& what) {
  const VecX v = numbers_or_throw(text, what);
  if (v.size() != size)
    throw UsageError(fmt::format("{} needs {} values, got {}", what, size, v.size()));
  return v;
}

VecX joint_vector(const Model& model, const std::string& text, const std::string& what) {
  if (text.empty()) {  // the lecture's default pose where the robot has one
    for (const char* name : {"qn", "qz"})
      if (const VecX* named = model.robot().configuration(name)) return *named;
    return VecX::Zero(model.n());
  }
  if (const VecX* named = model.robot().configuration(text)) return *named;
  const bool looks_named = std::isalpha(static_cast<unsigned char>(text[0])) &&
                           text.find_first_of(", ") == std::string::npos && !parse_number(text);
  if (looks_named) {
    std::string known;
    for (const auto& c : model.robot().configurations) known += (known.empty() ? "" : ", ") + c.name;
    throw UsageError(fmt::format("{}: {} has no configuration named '{}' (it has: {})", what,
                                 model.robot().name, text, known.empty() ? "none" : known));
  }
  const VecX v = numbers_or_throw(text, what);
  if (v.size() != model.n())
    throw UsageError(fmt::format("{} has {} values; {} has {} joints", what, v.size(),
                                 model.robot().name, model.n()));
  return v;
}

namespace {

/// The rows of a JSON q-file: {"q": rows}, {"result": rows} or rows.
std::vector<VecX> json_rows_of(const std::string& path, const std::string& what) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const std::runtime_error& e) {
    throw UsageError(what + ": " + e.what());
  }
  const nlohmann::json j = parse_json_or_throw(text, path, what);
  const nlohmann::json& m = j.is_object() ? (j.contains("q") ? j["q"] : j["result"]) : j;
  if (!m.is_array()) throw UsageError(what + ": " + path + ": expected an array of rows");
  if (m.size() > static_cast<std::size_t>(max_samples))
    throw UsageError(fmt::format("{}: {} has {} rows: at most {} are computed", what, path, m.size(), max_samples));
  std::vector<VecX> rows;
  for (const auto& r : m) {
    if (!r.is_array()) throw UsageError(what + ": " + path + ": expected an array of rows");
    try {
      rows.push_back(vector_from_json<VecX>(r, "row " + std::to_string(rows.size() + 1)));
    } catch (const std::exception& e) {
      throw UsageError(what + ": " + path + ": " + e.what());
    }
  }
  return rows;
}

/// The rows of a text q-file, counted as they are read: reading stops at the first row beyond
/// max_samples. Returns nullopt when the file's first text is '{' or '[' (it is JSON).
std::optional<std::vector<VecX>> text_rows_of(const std::string& path, const std::string& what) {
  std::vector<VecX> rows;
  bool json = false;
  int number = 0;
  const auto row = [&](const std::string& raw) {
    ++number;
    const std::string line = raw.substr(0, raw.find('#'));
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) return true;
    if (rows.empty() && (line[first] == '{' || line[first] == '[')) {
      json = true;
      return false;
    }
    if (rows.size() == static_cast<std::size_t>(max_samples))
      throw UsageError(fmt::format("{}: {} has more than {} rows: at most {} are computed", what, path, max_samples,
                                   max_samples));
    require_no_empty_field(line, fmt::format("{}: {}:{}", what, path, number));
    const auto values = parse_number_list(line);
    if (!values) throw UsageError(fmt::format("{}: {}:{}: not a list of finite numbers", what, path, number));
    rows.push_back(Eigen::Map<const VecX>(values->data(), static_cast<Eigen::Index>(values->size())));
    return true;
  };
  try {
    for_each_line(path, row);
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const UsageError*>(&e)) throw;
    throw UsageError(what + ": " + e.what());
  }
  if (json) return std::nullopt;
  return rows;
}

}  // namespace

MatX joint_matrix_file(const Model& model, const std::string& path, const std::string& what) {
  std::optional<std::vector<VecX>> text_rows = text_rows_of(path, what);
  const std::vector<VecX> rows = text_rows ? std::move(*text_rows) : json_rows_of(path, what);
  if (rows.empty()) throw UsageError(what + ": " + path + " has no rows");
  MatX m(static_cast<Eigen::Index>(rows.size()), model.n());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k].size() != model.n())
      throw UsageError(fmt::format("{}: {}: row {} has {} values; {} has {} joints", what, path,
                                   k + 1, rows[k].size(), model.robot().name, model.n()));
    if (!rows[k].allFinite())
      throw UsageError(fmt::format("{}: {}: row {} has a non-finite value", what, path, k + 1));
    m.row(static_cast<Eigen::Index>(k)) = rows[k].transpose();
  }
  note_input(what, m);
  return m;
}

namespace {

/// True when `message` already reads as a compiler-style diagnostic, "FILE:LINE:COLUMN: error: …"
/// (the XML readers' errors), which must not get a second "error:".
bool is_located_diagnostic(const std::string& message) {
  const std::size_t error = message.find(": error: ");
  if (error == std::string::npos || error == 0) return false;
  const std::size_t column = message.rfind(':', error - 1);
  if (column == std::string::npos || column == 0) return false;
  const std::size_t line = message.rfind(':', column - 1);
  const auto digits = [&](std::size_t from, std::size_t to) {
    return to > from && std::all_of(message.begin() + static_cast<std::ptrdiff_t>(from),
                                    message.begin() + static_cast<std::ptrdiff_t>(to),
                                    [](char c) { return c >= '0' && c <= '9'; });
  };
  return line != std::string::npos && digits(line + 1, column) && digits(column + 1, error);
}

}  // namespace

std::string error_line(const std::string& program, const std::string& message) {
  return program + (is_located_diagnostic(message) ? ": " : ": error: ") + message;
}

namespace {

void report_error(const std::string& program, const std::string& message) {
  std::cerr << error_line(program, message) << "\n";
}

}  // namespace

int guarded(const std::string& program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    report_error(program, e.what());
    return 2;
  } catch (const ModelError& e) {
    report_error(program, e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    report_error(program, e.what());
    return 2;
  } catch (const WriteRefused& e) {  // a link, a FIFO, a read-only file ... named as the output
    report_error(program, e.what());
    return 2;
  } catch (const std::exception& e) {
    report_error(program, e.what());
    return 1;
  }
}

namespace {

/// The name a program shows in --help, --version and its messages: the one it was given, else
/// the file name it was run by (never the whole path).
void name_program(CLI::App& app, const char* argv0) {
  if (app.get_name().empty() && argv0) app.name(std::filesystem::path(argv0).filename().string());
}

/// `PROGRAM --completion bash`: hidden (no user types it; the build installs its output).
int completion(const CLI::App& app, const std::string& shell) {
  if (shell != "bash") {
    std::cerr << app.get_name() << ": error: --completion: \"" << shell << "\" is not a known shell (known: bash)\n";
    return 2;
  }
  std::cout << bash_completion(app);
  return 0;
}

}  // namespace

int parse(CLI::App& app, int argc, char** argv) {
  name_program(app, argc > 0 ? argv[0] : nullptr);
  app.set_version_flag("--version", version_line(app.get_name()));
  if (argc == 3 && std::string(argv[1]) == "--completion") return completion(app, argv[2]);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << app.get_name() << ": error: " << e.what() << " (see " << app.get_name()
              << " --help)\n";
    return 2;
  }
  try {
    refuse_empty_values(app);
  } catch (const UsageError& e) {
    std::cerr << app.get_name() << ": error: " << e.what() << "\n";
    return 2;
  }
  return -1;
}

bool use_color() {
  const char* no_color = std::getenv("NO_COLOR");
  return ::isatty(STDOUT_FILENO) && !(no_color && *no_color);
}

}  // namespace dynlab::cli
