// The report's pictures, made once per content (issue 20): a 3D render of a pose or a motion is
// kept by a key that names everything it is drawn from (the model's XML, the configurations, the
// marks and the size), so a batch whose students share poses and paths renders each once.
//
// Two levels: this process's memory, and, when set (grade_batch sets it for its graders, which are
// forked processes), a private folder shared by the batch's processes, where the first process to
// need a key renders it under a lock on the key while the others wait and then read it.
//
// Example:
//   const std::vector<unsigned char> png = cached_render("pose|" + key, [&] { return render(...); });
//   RenderCounts n = render_counts();  // n.renders made here, n.reused found in memory or the folder
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace dynlab::grader {

/// The bytes of the picture named by `key`: from memory, from the shared folder, or made by
/// `render` (then kept in both). A file in the folder whose stored key is not `key` (a hash
/// collision) is not used: `render` runs and the result stays in memory only.
std::vector<unsigned char> cached_render(const std::string& key,
                                         const std::function<std::vector<unsigned char>()>& render);

/// This process's count of cached_render calls that rendered and that reused a picture.
struct RenderCounts {
  long renders = 0;
  long reused = 0;
};
RenderCounts render_counts();

/// The folder shared by the processes of one batch (a private scratch folder the caller made and
/// removes); "" for none. Inherited by the processes forked after it is set.
void set_shared_render_folder(const std::string& folder);

/// Text that identifies numbers exactly in a key (hexadecimal floating point, "%a").
std::string exact_key(const std::vector<double>& values);

}  // namespace dynlab::grader
