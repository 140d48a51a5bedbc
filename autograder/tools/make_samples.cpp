// make-samples: writes the sample submissions the tests and the README's main command grade.
// A sample that is the model answer with a mistake is stored as its one change against
// solutions/ (autograder/samples/<assignment>/<name>.change); one written from scratch is a
// folder. Both are written to --out/<assignment>/<name>/.
#include <filesystem>
#include <iostream>

#include "dynlab/cli/cli.hpp"
#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/build.hpp"
#include "dynlab/grader/fingerprints.hpp"
#include "dynlab/util/files.hpp"

namespace fs = std::filesystem;
using namespace dynlab;
using namespace dynlab::grader;

namespace {

/// A folder sample: its regular files as they are (no link followed: a sample is ours).
void copy_folder_sample(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  for (const fs::directory_entry& e : fs::directory_iterator(from))
    if (e.is_regular_file() && !e.is_symlink())
      write_file_atomically((to / e.path().filename()).string(), read_file(e.path().string()));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("make-samples: writes the sample submissions (autograder/samples: .change files applied to the\n"
               "model answer, and folders) to --out/<assignment>/<name>/.",
               "make-samples");
  std::string out;
  app.add_option("--out", out, "the folder to write them to")->required();
  if (const int code = cli::parse(app, argc, argv); code >= 0) return code;
  return cli::guarded("make-samples", [&] {
    const fs::path samples = fs::path(toolchain().cases_dir).parent_path() / "samples";
    int written = 0;
    for (const Assignment& a : assignments()) {
      const fs::path dir = samples / a.name;
      if (!fs::is_directory(dir)) continue;
      for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
        const fs::path to = fs::path(out) / a.name / e.path().stem();
        if (e.path().extension() == ".change")
          write_changed_solution(a, e.path().string(), to.string());
        else if (e.is_directory() && !e.is_symlink())
          copy_folder_sample(e.path(), to);
        else
          continue;
        ++written;
      }
    }
    std::cout << "make-samples: " << written << " samples in " << out << "\n";
    return 0;
  });
}
