// Renderer: one frame is a shadow pass (key light, orthographic depth map), then into a 4x
// multisampled FBO: background gradient, opaque geometry, the ground (grid, shadow, fading out),
// translucent groups back to front (each: depth pre-pass, then blended, so a ghost shows only its
// front surface), markers on top; then a resolve blit and glReadPixels.
#include "dynlab/render3d/renderer.hpp"
#include "dynlab/util/number_format.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "geometry.hpp"
#include "gl.hpp"

namespace dynlab::render3d {
namespace {

using detail::BuiltScene;
using detail::Group;
using detail::Vertex;

constexpr int shadow_size = 2048;

const char* mesh_vs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_colour;
uniform mat4 u_view_proj;
uniform mat4 u_light_vp;
uniform float u_normal_offset;
out vec3 v_pos;
out vec3 v_normal;
out vec4 v_colour;
out vec4 v_light;
void main() {
  v_pos = a_pos;
  v_normal = a_normal;
  v_colour = a_colour;
  v_light = u_light_vp * vec4(a_pos + a_normal * u_normal_offset, 1.0);
  gl_Position = u_view_proj * vec4(a_pos, 1.0);
}
)";

// Shared by the mesh and ground fragment shaders: soft shadow lookup (12-tap Poisson PCF).
const char* shadow_glsl = R"(
uniform sampler2DShadow u_shadow;
uniform float u_shadows_on;
uniform float u_texel;
uniform float u_bias;
const vec2 taps[12] = vec2[](
  vec2(-0.326, -0.406), vec2(-0.840, -0.074), vec2(-0.696, 0.457), vec2(-0.203, 0.621),
  vec2(0.962, -0.195), vec2(0.473, -0.480), vec2(0.519, 0.767), vec2(0.185, -0.893),
  vec2(0.507, 0.064), vec2(0.896, 0.412), vec2(-0.322, -0.933), vec2(-0.792, -0.598));
float lit(vec4 lp, float radius, int count) {
  if (u_shadows_on < 0.5) return 1.0;
  vec3 p = lp.xyz / lp.w * 0.5 + 0.5;
  if (p.x <= 0.0 || p.x >= 1.0 || p.y <= 0.0 || p.y >= 1.0 || p.z >= 1.0) return 1.0;
  float s = 0.0;
  for (int i = 0; i < count; ++i)
    s += texture(u_shadow, vec3(p.xy + taps[i] * radius * u_texel, p.z - u_bias));
  return s / float(count);
}
)";

const char* mesh_fs_body = R"(
in vec3 v_pos;
in vec3 v_normal;
in vec4 v_colour;
in vec4 v_light;
uniform vec3 u_eye;
uniform vec3 u_key;
uniform vec3 u_fill;
uniform float u_alpha_scale;
out vec4 o_colour;
vec3 to_linear(vec3 c) { return pow(c, vec3(2.2)); }
vec3 to_srgb(vec3 c) { return pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2)); }
void main() {
  vec3 n = normalize(v_normal);
  vec3 V = normalize(u_eye - v_pos);
  vec3 albedo = to_linear(v_colour.rgb);
  // Hemispheric ambient: cool sky above, warm bounce from the floor below.
  vec3 sky = vec3(0.78, 0.82, 0.90), floor_bounce = vec3(0.36, 0.34, 0.32);
  vec3 ambient = mix(floor_bounce, sky, 0.5 + 0.5 * n.z);
  float sh = lit(v_light, 2.4, 12);
  float key = max(dot(n, u_key), 0.0) * mix(0.30, 1.0, sh);
  float fill = max(dot(n, u_fill), 0.0);
  vec3 H = normalize(u_key + V);
  float spec = pow(max(dot(n, H), 0.0), 40.0) * 0.30 * sh * step(0.0, dot(n, u_key));
  float rim = pow(1.0 - clamp(dot(n, V), 0.0, 1.0), 3.0) * 0.10;
  vec3 c = albedo * (0.50 * ambient + 0.80 * vec3(1.0, 0.97, 0.92) * key + 0.22 * fill)
         + vec3(spec) + rim * vec3(0.85, 0.90, 1.0);
  o_colour = vec4(to_srgb(c), v_colour.a * u_alpha_scale);
}
)";

const char* ground_vs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_view_proj;
uniform mat4 u_light_vp;
out vec3 v_pos;
out vec4 v_light;
void main() {
  v_pos = a_pos;
  v_light = u_light_vp * vec4(a_pos, 1.0);
  gl_Position = u_view_proj * vec4(a_pos, 1.0);
}
)";

const char* ground_fs_body = R"(
in vec3 v_pos;
in vec4 v_light;
uniform vec3 u_centre;
uniform float u_radius;
uniform float u_step;
uniform float u_grid_on;
uniform vec3 u_ground;
uniform vec3 u_line;
out vec4 o_colour;
void main() {
  float r = length(v_pos.xy - u_centre.xy) / u_radius;
  float alpha = 1.0 - smoothstep(0.30, 1.0, r);
  if (alpha <= 0.0) discard;
  vec2 q = v_pos.xy / u_step;
  vec2 fw = max(fwidth(q), vec2(1e-6));
  vec2 g = abs(fract(q - 0.5) - 0.5) / fw;
  float line = 1.0 - clamp(min(g.x, g.y) - 0.25, 0.0, 1.0);
  line *= clamp(1.0 - (max(fw.x, fw.y) - 0.12) / 0.3, 0.0, 1.0);  // fade where cells get tiny
  vec3 c = mix(u_ground, u_line, line * u_grid_on);
  float sh = lit(v_light, 3.5, 8);
  c *= mix(0.66, 1.0, sh);
  o_colour = vec4(c, alpha);
}
)";

const char* background_vs = R"(#version 330 core
out float v_t;
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  v_t = 0.5 * (p.y + 1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

const char* background_fs = R"(#version 330 core
in float v_t;
uniform vec3 u_top;
uniform vec3 u_bottom;
out vec4 o_colour;
void main() { o_colour = vec4(mix(u_bottom, u_top, clamp(v_t, 0.0, 1.0)), 1.0); }
)";

const char* depth_vs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_view_proj;
void main() { gl_Position = u_view_proj * vec4(a_pos, 1.0); }
)";

const char* depth_fs = R"(#version 330 core
void main() {}
)";

GLuint compile(GLenum kind, const std::string& source, const char* what) {
  const GLuint s = gl::CreateShader(kind);
  const char* src = source.c_str();
  gl::ShaderSource(s, 1, &src, nullptr);
  gl::CompileShader(s);
  GLint ok = 0;
  gl::GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    gl::GetShaderInfoLog(s, sizeof log, nullptr, log);
    gl::DeleteShader(s);
    throw RenderError(fmt::format("render3d: the {} shader does not compile: {}", what, log));
  }
  return s;
}

GLuint link_program(const std::string& vs, const std::string& fs, const char* what) {
  const GLuint v = compile(GL_VERTEX_SHADER, vs, what), f = compile(GL_FRAGMENT_SHADER, fs, what);
  const GLuint p = gl::CreateProgram();
  gl::AttachShader(p, v);
  gl::AttachShader(p, f);
  gl::LinkProgram(p);
  gl::DeleteShader(v);
  gl::DeleteShader(f);
  GLint ok = 0;
  gl::GetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    gl::GetProgramInfoLog(p, sizeof log, nullptr, log);
    gl::DeleteProgram(p);
    throw RenderError(fmt::format("render3d: the {} program does not link: {}", what, log));
  }
  return p;
}

std::array<float, 16> to_gl(const Mat4& m) {
  std::array<float, 16> out{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out[static_cast<std::size_t>(c * 4 + r)] = static_cast<float>(m(r, c));
  return out;
}

void set_mat4(GLuint program, const char* name, const Mat4& m) {
  const auto a = to_gl(m);
  gl::UniformMatrix4fv(gl::GetUniformLocation(program, name), 1, GL_FALSE, a.data());
}
void set_vec3(GLuint program, const char* name, const Vec3& v) {
  gl::Uniform3f(gl::GetUniformLocation(program, name), static_cast<float>(v.x()),
                static_cast<float>(v.y()), static_cast<float>(v.z()));
}
void set_float(GLuint program, const char* name, double v) {
  gl::Uniform1f(gl::GetUniformLocation(program, name), static_cast<float>(v));
}

/// The explicit camera, checked, or the preset framed to the scene.
Camera resolve_camera(const BuiltScene& built, const RenderOptions& o) {
  if (o.camera) {
    const Camera& cam = *o.camera;
    (void)view_matrix(cam);  // throws ViewError on a malformed camera
    if (!cam.orthographic && !(cam.fov_y_deg > 0 && cam.fov_y_deg < 179))
      throw ViewError(fmt::format("camera: fov_y_deg {} is not between 0 and 179 degrees",
                                  cam.fov_y_deg));
    if (cam.orthographic && !(cam.ortho_height > 0))
      throw ViewError(fmt::format("camera: ortho_height {} is not positive", cam.ortho_height));
    std::size_t outside = 0;
    const detail::LinkPoint* first = nullptr;
    PixelPoint first_at;
    for (const detail::LinkPoint& lp : built.link_points) {
      const PixelPoint p = project(cam, o.width, o.height, lp.point);
      if (!p.inside(o.width, o.height)) {
        if (!first) {
          first = &lp;
          first_at = p;
        }
        ++outside;
      }
    }
    if (outside > 0)
      throw ViewError(fmt::format(
          "the model's links would not fit the view: {} of {} link points fall outside the {}x{} "
          "image or behind the camera ({} at world ({}) {}); move the eye back, "
          "aim it at the robot, widen fov_y_deg, or use a ViewPreset",
          outside, built.link_points.size(), o.width, o.height, first->name,
          format_row(first->point, NumberStyle::toolbox(3), ", "),
          first_at.in_front ? fmt::format("lands at pixel ({}, {})", format_number(first_at.x, NumberStyle::decimals(0)),
                                          format_number(first_at.y, NumberStyle::decimals(0)))
                            : std::string("is behind the eye")));
    return cam;
  }
  const std::vector<Vec3>& fit = o.fit == FitTo::reach ? built.fit_reach : built.fit_scene;
  return frame_camera(o.view, fit, o.width, o.height, o.margin, o.orthographic);
}

void check_size(const RenderOptions& o) {
  if (o.width < 1 || o.height < 1)
    throw RenderError(fmt::format("render3d: image size {}x{} is not positive", o.width, o.height));
}

}  // namespace

Camera camera_for(const Scene& scene, const RenderOptions& options) {
  check_size(options);
  return resolve_camera(detail::build_scene(scene), options);
}

struct Renderer::Impl {
  OffscreenContext context;  // first member: destroyed last
  GLuint mesh_program = 0, ground_program = 0, background_program = 0, depth_program = 0;
  GLuint vao = 0, vbo = 0, empty_vao = 0;
  GLuint msaa_fbo = 0, msaa_colour = 0, msaa_depth = 0;
  GLuint resolve_fbo = 0, resolve_colour = 0;
  GLuint shadow_fbo = 0, shadow_tex = 0;
  int fb_width = 0, fb_height = 0, fb_samples = 0;
  GLint max_size = 0, max_samples = 0;

  Impl() {
    const std::string shadow_header = std::string("#version 330 core\n") + shadow_glsl;
    mesh_program = link_program(mesh_vs, shadow_header + mesh_fs_body, "mesh");
    ground_program = link_program(ground_vs, shadow_header + ground_fs_body, "ground");
    background_program = link_program(background_vs, background_fs, "background");
    depth_program = link_program(depth_vs, depth_fs, "depth");

    gl::GenVertexArrays(1, &vao);
    gl::GenVertexArrays(1, &empty_vao);
    gl::GenBuffers(1, &vbo);
    gl::BindVertexArray(vao);
    gl::BindBuffer(GL_ARRAY_BUFFER, vbo);
    gl::EnableVertexAttribArray(0);
    gl::VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                            reinterpret_cast<void*>(offsetof(Vertex, p)));
    gl::EnableVertexAttribArray(1);
    gl::VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                            reinterpret_cast<void*>(offsetof(Vertex, n)));
    gl::EnableVertexAttribArray(2);
    gl::VertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Vertex),
                            reinterpret_cast<void*>(offsetof(Vertex, c)));
    gl::BindVertexArray(0);

    gl::GenTextures(1, &shadow_tex);
    gl::BindTexture(GL_TEXTURE_2D, shadow_tex);
    gl::TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, shadow_size, shadow_size, 0,
                   GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    gl::GenFramebuffers(1, &shadow_fbo);
    gl::BindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
    gl::FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_tex, 0);
    gl::DrawBuffer(GL_NONE);
    gl::ReadBuffer(GL_NONE);
    if (gl::CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("render3d: the shadow framebuffer is incomplete");
    gl::BindFramebuffer(GL_FRAMEBUFFER, 0);

    GLint dims[2] = {0, 0};
    gl::GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    gl::GetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
    max_size = std::min({max_size, dims[0], dims[1]});
    gl::GetIntegerv(GL_MAX_SAMPLES, &max_samples);
    check_gl("setting up");
  }

  ~Impl() {
    context.make_current();
    const GLuint programs[] = {mesh_program, ground_program, background_program, depth_program};
    for (GLuint p : programs) gl::DeleteProgram(p);
    gl::DeleteVertexArrays(1, &vao);
    gl::DeleteVertexArrays(1, &empty_vao);
    gl::DeleteBuffers(1, &vbo);
    release_framebuffers();
    gl::DeleteFramebuffers(1, &shadow_fbo);
    gl::DeleteTextures(1, &shadow_tex);
  }

  static void check_gl(const char* when) {
    const GLenum e = gl::GetError();
    if (e != GL_NO_ERROR) throw RenderError(fmt::format("render3d: GL error 0x{:04x} while {}", e, when));
  }

  void release_framebuffers() {
    gl::DeleteFramebuffers(1, &msaa_fbo);
    gl::DeleteFramebuffers(1, &resolve_fbo);
    gl::DeleteRenderbuffers(1, &msaa_colour);
    gl::DeleteRenderbuffers(1, &msaa_depth);
    gl::DeleteRenderbuffers(1, &resolve_colour);
    msaa_fbo = resolve_fbo = msaa_colour = msaa_depth = resolve_colour = 0;
  }

  void ensure_framebuffers(int w, int h, int samples) {
    if (w == fb_width && h == fb_height && samples == fb_samples && msaa_fbo) return;
    release_framebuffers();
    gl::GenRenderbuffers(1, &msaa_colour);
    gl::BindRenderbuffer(GL_RENDERBUFFER, msaa_colour);
    gl::RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
    gl::GenRenderbuffers(1, &msaa_depth);
    gl::BindRenderbuffer(GL_RENDERBUFFER, msaa_depth);
    gl::RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
    gl::GenFramebuffers(1, &msaa_fbo);
    gl::BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
    gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_colour);
    gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth);
    if (gl::CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError(fmt::format("render3d: a {}x{} framebuffer with {} samples is incomplete", w,
                                    h, samples));
    gl::GenRenderbuffers(1, &resolve_colour);
    gl::BindRenderbuffer(GL_RENDERBUFFER, resolve_colour);
    gl::RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    gl::GenFramebuffers(1, &resolve_fbo);
    gl::BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_colour);
    if (gl::CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError(fmt::format("render3d: a {}x{} resolve framebuffer is incomplete", w, h));
    fb_width = w;
    fb_height = h;
    fb_samples = samples;
    check_gl("allocating framebuffers");
  }

  Image render(const Scene& scene, const RenderOptions& o);
};

Image Renderer::Impl::render(const Scene& scene, const RenderOptions& o) {
  check_size(o);
  if (o.width > max_size || o.height > max_size)
    throw RenderError(fmt::format("render3d: image size {}x{} exceeds the GL limit {}", o.width,
                                  o.height, max_size));
  context.make_current();
  const BuiltScene built = detail::build_scene(scene);
  const Camera cam = resolve_camera(built, o);
  const int w = o.width, h = o.height;
  const double aspect = static_cast<double>(w) / h;

  // Clip planes from everything drawn, the ground disc included.
  const Mat4 V = view_matrix(cam);
  double dmin = 1e300, dmax = -1e300;
  auto depth_of = [&](const Vec3& p) {
    const double d = -(V.block<1, 3>(2, 0).dot(p) + V(2, 3));
    dmin = std::min(dmin, d);
    dmax = std::max(dmax, d);
  };
  if (!built.bounds.empty())
    for (int c = 0; c < 8; ++c)
      depth_of(Vec3(c & 1 ? built.bounds.hi.x() : built.bounds.lo.x(),
                    c & 2 ? built.bounds.hi.y() : built.bounds.lo.y(),
                    c & 4 ? built.bounds.hi.z() : built.bounds.lo.z()));
  const bool ground = o.ground && built.has_ground;
  if (ground)
    for (int c = 0; c < 4; ++c)
      depth_of(Vec3(built.ground_centre.x() + (c & 1 ? 1 : -1) * built.ground_radius,
                    built.ground_centre.y() + (c & 2 ? 1 : -1) * built.ground_radius,
                    built.ground_z));
  if (dmax < dmin) dmin = 0.1, dmax = 10;
  double far_d = cam.far_plane > 0 ? cam.far_plane : std::max(dmax * 1.02 + 0.01 * built.scale, 1e-3);
  double near_d = cam.near_plane > 0 ? cam.near_plane : std::max(dmin * 0.9, far_d * 2e-4);
  if (near_d >= far_d) near_d = far_d * 1e-3;
  const Mat4 VP = projection_matrix(cam, aspect, near_d, far_d) * V;

  // Lights follow the camera: key from above, left and in front; fill from the right.
  const Vec3 back = (cam.eye - cam.target).normalized();
  const Vec3 right = cam.up.cross(back).normalized();
  const Vec3 key = (-0.45 * right + 0.40 * back + 1.0 * Vec3::UnitZ()).normalized();
  const Vec3 fill = (0.8 * right + 0.5 * back - 0.1 * Vec3::UnitZ()).normalized();

  // Vertices: groups, then the ground quad.
  std::vector<Vertex> vertices;
  std::vector<std::pair<GLint, GLsizei>> ranges;
  for (const Group& g : built.groups) {
    ranges.emplace_back(static_cast<GLint>(vertices.size()), static_cast<GLsizei>(g.vertices.size()));
    vertices.insert(vertices.end(), g.vertices.begin(), g.vertices.end());
  }
  const auto ground_first = static_cast<GLint>(vertices.size());
  {
    const double R = built.ground_radius;
    const Vec3 c(built.ground_centre.x(), built.ground_centre.y(), built.ground_z);
    const Vec3 corners[4] = {c + Vec3(-R, -R, 0), c + Vec3(R, -R, 0), c + Vec3(R, R, 0),
                             c + Vec3(-R, R, 0)};
    for (int k : {0, 1, 2, 0, 2, 3}) {
      Vertex v{};
      for (int a = 0; a < 3; ++a) v.p[a] = static_cast<float>(corners[k][a]);
      v.n[2] = 1;
      vertices.push_back(v);
    }
  }
  gl::BindVertexArray(vao);
  gl::BindBuffer(GL_ARRAY_BUFFER, vbo);
  gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
                 vertices.data(), GL_STREAM_DRAW);

  // Shadow pass: opaque casters into an orthographic depth map along -key.
  Mat4 light_vp = Mat4::Identity();
  bool any_caster = false;
  for (std::size_t g = 0; g < built.groups.size(); ++g)
    any_caster = any_caster || (built.groups[g].casts_shadow && !built.groups[g].translucent &&
                                ranges[g].second > 0);
  const bool shadows = o.shadows && any_caster;
  if (shadows) {
    Camera lc;
    const Vec3 centre = built.bounds.centre();
    const double radius = std::max(built.bounds.radius(), 1e-3);
    lc.orthographic = true;
    lc.target = centre;
    lc.eye = centre + key * (3 * radius);
    lc.up = std::abs(key.z()) > 0.99 ? Vec3::UnitY() : Vec3::UnitZ();
    const Mat4 LV = view_matrix(lc);
    // Fit the casters and their shadows on the ground in light space.
    Bounds ls;
    auto add_light = [&](const Vec3& p) {
      ls.add(Vec3(LV.block<1, 3>(0, 0).dot(p) + LV(0, 3), LV.block<1, 3>(1, 0).dot(p) + LV(1, 3),
                  LV.block<1, 3>(2, 0).dot(p) + LV(2, 3)));
    };
    for (int c = 0; c < 8; ++c) {
      const Vec3 p(c & 1 ? built.bounds.hi.x() : built.bounds.lo.x(),
                   c & 2 ? built.bounds.hi.y() : built.bounds.lo.y(),
                   c & 4 ? built.bounds.hi.z() : built.bounds.lo.z());
      add_light(p);
      if (built.has_ground && key.z() > 1e-3) add_light(p - key * ((p.z() - built.ground_z) / key.z()));
    }
    const double half = 0.5 * std::max(ls.hi.x() - ls.lo.x(), ls.hi.y() - ls.lo.y()) * 1.02;
    Mat4 P = Mat4::Zero();
    const double cx = 0.5 * (ls.lo.x() + ls.hi.x()), cy = 0.5 * (ls.lo.y() + ls.hi.y());
    const double zn = -ls.hi.z() - 0.01 * radius, zf = -ls.lo.z() + 0.01 * radius;
    P(0, 0) = 1 / half;
    P(0, 3) = -cx / half;
    P(1, 1) = 1 / half;
    P(1, 3) = -cy / half;
    P(2, 2) = -2 / (zf - zn);
    P(2, 3) = -(zf + zn) / (zf - zn);
    P(3, 3) = 1;
    light_vp = P * LV;

    gl::BindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
    gl::Viewport(0, 0, shadow_size, shadow_size);
    gl::Disable(GL_BLEND);
    gl::Enable(GL_DEPTH_TEST);
    gl::DepthFunc(GL_LESS);
    gl::DepthMask(GL_TRUE);
    gl::Clear(GL_DEPTH_BUFFER_BIT);
    gl::Enable(GL_POLYGON_OFFSET_FILL);
    gl::PolygonOffset(1.5f, 2.0f);
    gl::Enable(GL_CULL_FACE);
    gl::CullFace(GL_FRONT);  // back faces into the map: lit front faces do not shadow themselves
    gl::UseProgram(depth_program);
    set_mat4(depth_program, "u_view_proj", light_vp);
    for (std::size_t g = 0; g < built.groups.size(); ++g)
      if (built.groups[g].casts_shadow && !built.groups[g].translucent && ranges[g].second > 0)
        gl::DrawArrays(GL_TRIANGLES, ranges[g].first, ranges[g].second);
    gl::Disable(GL_POLYGON_OFFSET_FILL);
    gl::CullFace(GL_BACK);
    check_gl("drawing the shadow map");
  }
  const double texel_world = 2.0 * built.bounds.radius() / shadow_size;

  // Main pass.
  const int samples = std::clamp(o.samples, 1, std::max(1, static_cast<int>(max_samples)));
  ensure_framebuffers(w, h, samples);
  gl::BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
  gl::Viewport(0, 0, w, h);
  gl::DepthMask(GL_TRUE);
  gl::ClearColor(1, 1, 1, 1);
  gl::Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  Vec3 bg_top(1, 1, 1), bg_bottom(1, 1, 1), ground_col(0.955, 0.958, 0.962), line_col(0.80, 0.81, 0.83);
  if (o.background == Background::light_gradient) {
    bg_top = Vec3(1.0, 1.0, 1.0);
    bg_bottom = Vec3(0.84, 0.87, 0.91);
    ground_col = Vec3(0.90, 0.91, 0.925);
    line_col = Vec3(0.74, 0.76, 0.79);
  }
  gl::Disable(GL_DEPTH_TEST);
  gl::UseProgram(background_program);
  set_vec3(background_program, "u_top", bg_top);
  set_vec3(background_program, "u_bottom", bg_bottom);
  gl::BindVertexArray(empty_vao);
  gl::DrawArrays(GL_TRIANGLES, 0, 3);
  gl::BindVertexArray(vao);

  gl::ActiveTexture(GL_TEXTURE0);
  gl::BindTexture(GL_TEXTURE_2D, shadow_tex);
  auto setup_lit = [&](GLuint p) {
    gl::UseProgram(p);
    set_mat4(p, "u_view_proj", VP);
    set_mat4(p, "u_light_vp", light_vp);
    gl::Uniform1i(gl::GetUniformLocation(p, "u_shadow"), 0);
    set_float(p, "u_shadows_on", shadows ? 1.0 : 0.0);
    set_float(p, "u_texel", 1.0 / shadow_size);
    set_float(p, "u_bias", 0.0015);
  };
  setup_lit(mesh_program);
  set_vec3(mesh_program, "u_eye", cam.orthographic ? Vec3(cam.eye + back * 1e3 * built.scale) : cam.eye);
  set_vec3(mesh_program, "u_key", key);
  set_vec3(mesh_program, "u_fill", fill);
  set_float(mesh_program, "u_normal_offset", 1.5 * texel_world);
  set_float(mesh_program, "u_alpha_scale", 1.0);

  // Every mesh is closed and wound counter-clockwise seen from outside.
  gl::Enable(GL_CULL_FACE);
  gl::CullFace(GL_BACK);
  gl::FrontFace(GL_CCW);
  gl::Enable(GL_DEPTH_TEST);
  gl::DepthFunc(GL_LESS);
  gl::Disable(GL_BLEND);
  for (std::size_t g : {std::size_t{0}, std::size_t{2}})
    if (ranges[g].second > 0) gl::DrawArrays(GL_TRIANGLES, ranges[g].first, ranges[g].second);

  gl::Enable(GL_BLEND);
  gl::BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (ground) {
    setup_lit(ground_program);
    set_vec3(ground_program, "u_centre", built.ground_centre);
    set_float(ground_program, "u_radius", built.ground_radius);
    set_float(ground_program, "u_step", built.grid_step);
    set_float(ground_program, "u_grid_on", o.grid ? 1.0 : 0.0);
    set_vec3(ground_program, "u_ground", ground_col);
    set_vec3(ground_program, "u_line", line_col);
    gl::DepthMask(GL_FALSE);
    gl::DepthFunc(GL_LEQUAL);
    gl::DrawArrays(GL_TRIANGLES, ground_first, 6);
    gl::DepthMask(GL_TRUE);
  }

  // X-ray: the hidden parts of overlays (arrows inside housings, frames on joint axes), faintly.
  gl::UseProgram(mesh_program);
  if (ranges[2].second > 0) {
    set_float(mesh_program, "u_alpha_scale", 0.3);
    gl::DepthMask(GL_FALSE);
    gl::DepthFunc(GL_GREATER);
    gl::DrawArrays(GL_TRIANGLES, ranges[2].first, ranges[2].second);
    gl::DepthMask(GL_TRUE);
    gl::DepthFunc(GL_LESS);
    set_float(mesh_program, "u_alpha_scale", 1.0);
  }

  // Translucent groups, far to near.
  std::vector<std::size_t> order;
  std::vector<double> dist(built.groups.size(), 0);
  for (std::size_t g = 3; g < built.groups.size(); ++g) {
    if (!built.groups[g].translucent || built.groups[g].vertices.empty()) continue;
    Vec3 c = Vec3::Zero();
    for (const Vertex& v : built.groups[g].vertices) c += Vec3(v.p[0], v.p[1], v.p[2]);
    c /= static_cast<double>(built.groups[g].vertices.size());
    dist[g] = -(V.block<1, 3>(2, 0).dot(c) + V(2, 3));
    order.push_back(g);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return dist[a] > dist[b]; });
  for (std::size_t g : order) {
    gl::ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    gl::DepthFunc(GL_LESS);
    gl::DrawArrays(GL_TRIANGLES, ranges[g].first, ranges[g].second);
    gl::ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl::DepthFunc(GL_LEQUAL);
    gl::DrawArrays(GL_TRIANGLES, ranges[g].first, ranges[g].second);
  }
  gl::DepthFunc(GL_LESS);

  // On top.
  if (ranges[1].second > 0) {
    gl::Clear(GL_DEPTH_BUFFER_BIT);
    gl::Disable(GL_BLEND);
    gl::DrawArrays(GL_TRIANGLES, ranges[1].first, ranges[1].second);
  }
  gl::Disable(GL_CULL_FACE);
  check_gl("drawing the scene");

  // Resolve and read back (GL rows are bottom first).
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo);
  gl::BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
  gl::BlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo);
  gl::PixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<std::uint8_t> bottom_up(static_cast<std::size_t>(w) * h * 4);
  gl::ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  check_gl("reading the image back");
  gl::BindFramebuffer(GL_FRAMEBUFFER, 0);
  std::vector<std::uint8_t> top_down(bottom_up.size());
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  for (int y = 0; y < h; ++y)
    std::copy_n(bottom_up.begin() + static_cast<std::ptrdiff_t>((h - 1 - y) * row), row,
                top_down.begin() + static_cast<std::ptrdiff_t>(y * row));
  Camera used = cam;
  used.near_plane = near_d;
  used.far_plane = far_d;
  return Image(w, h, std::move(top_down), used);
}

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

Image Renderer::render(const Scene& scene, const RenderOptions& options) {
  return impl_->render(scene, options);
}

const OffscreenContext& Renderer::context() const { return impl_->context; }

}  // namespace dynlab::render3d
