// The one offscreen renderer of a grading process's report pictures (robot_picture.cpp), shared by
// the still pictures and the motion's frames: one OSMesa context, its shaders compiled once.
#pragma once

#if DYNLAB_GRADER_HAVE_RENDER3D
#include "dynlab/render3d/renderer.hpp"

namespace dynlab::grader {

/// Made on first use, on the calling thread. Throws render3d::RenderError without OSMesa.
render3d::Renderer& report_renderer();

}  // namespace dynlab::grader
#endif
