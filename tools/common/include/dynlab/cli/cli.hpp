// What every dynlab executable shares on the command line: --robot and friends, joint vectors as
// numbers or named configurations, one-line errors with exit code 2, --help, --version and shell
// completion.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>

#include "dynlab/model/model.hpp"
#include "dynlab/model/robot_file.hpp"

namespace dynlab::cli {

/// Bad input from the user: printed as one line, exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RobotOptions {
  std::string robot = "puma560";  ///< shipped name, dynlab XML file or URDF
  std::string base_link, tip_link;
  bool strict = false;
  bool verbose = false;  ///< print the robot's data warnings (always with `dynlab show`)
  std::string payload;  ///< "M,X,Y,Z": the toolbox's payload(M, [X Y Z])
};

/// Adds --robot, --base, --tip, --strict, --verbose and --payload to app (or a subcommand).
void add_robot_options(CLI::App& app, RobotOptions& options);

/// One line naming each warning of a loaded robot (the details: `dynlab show`).
std::string warning_summary(const LoadedRobot& loaded);

/// Loads the robot, applies --payload, compiles it. The warning summary goes to stderr (once per
/// process) only with --verbose: otherwise a run's stderr is empty or its one error line.
/// Throws UsageError for anything wrong with the input.
Model load_model(const RobotOptions& options);

/// A joint vector: a named configuration of the robot ("qn") or n numbers ("0,0.5,pi/2,...").
/// Empty text means the robot's qn, else its qz, else zeros.
VecX joint_vector(const Model& model, const std::string& text, const std::string& what);
/// Exactly `size` numbers ("1,2,3").
VecX fixed_vector(const std::string& text, int size, const std::string& what);
/// Rows of joint vectors from a text file (numbers separated by spaces or commas, one row per
/// line, '#' comments) or a JSON file whose "result" (or "q") is an array of rows.
MatX joint_matrix_file(const Model& model, const std::string& path, const std::string& what);

/// The line an error prints: "PROGRAM: error: MESSAGE", or "PROGRAM: FILE:L:C: error: …" when the
/// message is already a located diagnostic (the XML readers'), so that it says "error:" once.
std::string error_line(const std::string& program, const std::string& message);

/// Runs body() with the executable's error policy: UsageError, ModelError, std::invalid_argument
/// and WriteRefused (an output that is not ours to replace) print error_line(program, message)
/// and give 2; other exceptions 1.
int guarded(const std::string& program, const std::function<int()>& body);

/// Parses argv with CLI11: --help and --version ("NAME dynlab 0.1.0", the project's version)
/// print and give 0; a parse error prints one line plus a hint and gives 2; the hidden
/// `--completion bash` prints the bash completion script made from app (cli/completion.hpp).
/// An app without a name takes argv[0]'s file name. Returns -1 when parsing succeeded.
int parse(CLI::App& app, int argc, char** argv);

/// True when stdout is a terminal and NO_COLOR is unset (then ANSI styles may be used).
bool use_color();

}  // namespace dynlab::cli
