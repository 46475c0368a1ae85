// SPDX-License-Identifier: GPL-2.0-or-later
// OSMesa backend. GL state per draw (README.md explains why):
//   depth test off, no culling, blend on with glBlendFunc(GL_ZERO, GL_SRC_COLOR) (dst *= src),
//   target = RG32F colour texture cleared to (1, 1): R = transmission product, G = 1 − coverage
//   (the shader outputs (1 − a·w, 0), so any covering fragment zeroes G).
// Supersampled pages larger than the tile limit are drawn tile by tile with a crop matrix applied
// after the projection; each tile is read back and box-filtered on the CPU (resolve_samples).
#include "pipeline/render/gl_renderer.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <cstdlib>
#include <future>
#include <memory>
#include <mutex>
#include <string>

#include "common/parallel/parallel_for.h"

namespace ae::render::detail {
namespace {

// Every GL entry point we call, loaded through OSMesaGetProcAddress (we link libOSMesa only).
#define AE_GL_FUNCTIONS(X)                                                                               \
  X(GetError) X(GetIntegerv) X(Viewport) X(ClearColor) X(Clear) X(Enable) X(Disable) X(BlendFunc)          \
  X(BlendEquation) X(DrawElements) X(ReadPixels) X(PixelStorei) X(Finish) X(ReadBuffer)                   \
  X(GenTextures) X(DeleteTextures) X(BindTexture) X(TexImage2D) X(TexParameteri)                         \
  X(GenFramebuffers) X(DeleteFramebuffers) X(BindFramebuffer) X(FramebufferTexture2D)                   \
  X(CheckFramebufferStatus) X(DrawBuffers)                                                               \
  X(GenBuffers) X(DeleteBuffers) X(BindBuffer) X(BufferData)                                             \
  X(GenVertexArrays) X(DeleteVertexArrays) X(BindVertexArray) X(EnableVertexAttribArray)                \
  X(VertexAttribPointer)                                                                                 \
  X(CreateShader) X(DeleteShader) X(ShaderSource) X(CompileShader) X(GetShaderiv) X(GetShaderInfoLog)    \
  X(CreateProgram) X(AttachShader) X(LinkProgram) X(GetProgramiv) X(GetProgramInfoLog) X(UseProgram)     \
  X(GetUniformLocation) X(UniformMatrix4fv) X(Uniform3f) X(Uniform1f) X(Uniform1i)

struct Gl {
// `name` is the member's declarator here, which parentheses would not make clearer.
#define AE_GL_DECLARE(name) decltype(&::gl##name) name = nullptr;  // NOLINT(bugprone-macro-parentheses)
  AE_GL_FUNCTIONS(AE_GL_DECLARE)
#undef AE_GL_DECLARE
};

constexpr const char* kVertexShader = R"(#version 450 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_nrm;
uniform mat4 u_vp;
out vec3 v_pos;
out vec3 v_nrm;
void main() {
  v_pos = a_pos;
  v_nrm = a_nrm;
  gl_Position = u_vp * vec4(a_pos, 1.0);
}
)";

// Mirrors fragment_factor() in shading.h.
constexpr const char* kFragmentShader = R"(#version 450 core
in vec3 v_pos;
in vec3 v_nrm;
uniform vec3 u_eye;
uniform vec3 u_to_eye;
uniform int u_perspective;
uniform float u_opacity;
uniform float u_wmin;
uniform float u_k;
layout(location = 0) out vec4 o_factor;
void main() {
  vec3 v = u_perspective != 0 ? normalize(u_eye - v_pos) : u_to_eye;
  float nl = length(v_nrm);
  float c = nl > 1e-20 ? clamp(abs(dot(v_nrm, v)) / nl, 0.0, 1.0) : 0.0;
  float g = 1.0 - c;
  float p = g > 0.0 ? pow(g, u_k) : (u_k == 0.0 ? 1.0 : 0.0);
  float w = u_wmin + (1.0 - u_wmin) * p;
  o_factor = vec4(1.0 - u_opacity * w, 0.0, 1.0, 1.0);
}
)";

// Supersampled tile side limit. Smaller than GL allows (16384) on purpose: a tile needs two RG32F
// buffers (texture and read-back) and first-touching fresh memory costs ~3 ms/MB here, so an A4
// page at 300 dpi × 2 is drawn as 2 × 2 tiles (2 × 70 MB) rather than one (2 × 278 MB).
constexpr int kTileCap = 4096;
constexpr int kPad = 16;        // discarded border samples around each tile
// Output rows read back and resolved at a time. A band's samples (A4 tile, s = 2: 2276 x 256 RG32F,
// 4.7 MB) stay in cache between the copy and the box filter, and the read-back buffer is a band,
// not a tile (55 MB of fresh memory). 128 rows still give each core 64 rows (parallel_chunks).
constexpr int kBandRows = 128;

struct Context {
  OSMesaContext ctx = nullptr;
  std::vector<float> dummy = std::vector<float>(16 * 16 * 4);  // default framebuffer, unused
  Gl gl;
  GLuint program = 0, fbo = 0, tex = 0;
  int tex_w = 0, tex_h = 0;
  // Read-back buffer of one band, kept between calls.
  std::unique_ptr<float[]> readback;
  std::size_t readback_size = 0;

  /// A buffer of at least n floats, its pages touched in parallel when it grows.
  float* readback_buffer(std::size_t n) {
    if (n > readback_size) {
      readback.reset();
      readback.reset(new float[n]);  // uninitialised on purpose
      readback_size = n;
      float* p = readback.get();
      const auto pages = static_cast<int>((n * sizeof(float) + 4095) / 4096);
      parallel_chunks(pages, [p, n](int begin, int end) {
        for (std::size_t i = std::size_t(begin) * 1024; i < std::min(n, std::size_t(end) * 1024); i += 1024) p[i] = 0;
      });
    }
    return readback.get();
  }
  int max_side = 0;
  GLint loc_vp = -1, loc_eye = -1, loc_to_eye = -1, loc_persp = -1, loc_opacity = -1, loc_wmin = -1, loc_k = -1;
};

std::mutex g_mutex;
Context* g_context = nullptr;  // process lifetime (never destroyed: Mesa's own exit handlers run late)

Status load_functions(Gl& gl) {
#define AE_GL_LOAD(name)                                                                  \
  gl.name = reinterpret_cast<decltype(gl.name)>(OSMesaGetProcAddress("gl" #name));       \
  if (gl.name == nullptr) return fail("failed to load gl" #name " through OSMesaGetProcAddress");
  AE_GL_FUNCTIONS(AE_GL_LOAD)
#undef AE_GL_LOAD
  return ok();
}

Result<GLuint> compile(const Gl& gl, GLenum type, const char* source, const char* what) {
  const GLuint shader = gl.CreateShader(type);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint okay = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &okay);
  if (okay == 0) {
    std::string log(4096, '\0');
    GLsizei n = 0;
    gl.GetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), &n, log.data());
    log.resize(static_cast<std::size_t>(std::max<GLsizei>(n, 0)));
    gl.DeleteShader(shader);
    return fail(std::string("failed to compile the ") + what + " shader: " + log);
  }
  return shader;
}

Status build_program(Context& c) {
  const Gl& gl = c.gl;
  Result<GLuint> vs = compile(gl, GL_VERTEX_SHADER, kVertexShader, "vertex");
  if (!vs) return vs.error();
  Result<GLuint> fs = compile(gl, GL_FRAGMENT_SHADER, kFragmentShader, "fragment");
  if (!fs) return fs.error();
  c.program = gl.CreateProgram();
  gl.AttachShader(c.program, *vs);
  gl.AttachShader(c.program, *fs);
  gl.LinkProgram(c.program);
  gl.DeleteShader(*vs);
  gl.DeleteShader(*fs);
  GLint okay = 0;
  gl.GetProgramiv(c.program, GL_LINK_STATUS, &okay);
  if (okay == 0) {
    std::string log(4096, '\0');
    GLsizei n = 0;
    gl.GetProgramInfoLog(c.program, static_cast<GLsizei>(log.size()), &n, log.data());
    log.resize(static_cast<std::size_t>(std::max<GLsizei>(n, 0)));
    return fail("failed to link the x-ray shader program: " + log);
  }
  c.loc_vp = gl.GetUniformLocation(c.program, "u_vp");
  c.loc_eye = gl.GetUniformLocation(c.program, "u_eye");
  c.loc_to_eye = gl.GetUniformLocation(c.program, "u_to_eye");
  c.loc_persp = gl.GetUniformLocation(c.program, "u_perspective");
  c.loc_opacity = gl.GetUniformLocation(c.program, "u_opacity");
  c.loc_wmin = gl.GetUniformLocation(c.program, "u_wmin");
  c.loc_k = gl.GetUniformLocation(c.program, "u_k");
  return ok();
}

bool make_current(Context& c) {
  return OSMesaMakeCurrent(c.ctx, c.dummy.data(), GL_FLOAT, 16, 16) != 0;
}

/// Create the process-wide context (caller holds g_mutex).
Result<Context*> context() {
  if (g_context != nullptr) {
    if (!make_current(*g_context)) return fail("failed to make the osmesa context current");
    return g_context;
  }
  // llvmpipe reads these when its screen is created: as many threads as our own pools may use
  // (parallel::worker_limit(): AE_THREADS or every core) unless the user chose.
  const std::string cores = std::to_string(parallel::worker_limit());
  setenv("LP_NUM_THREADS", cores.c_str(), 0);
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);

  auto c = std::make_unique<Context>();
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                         OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
  c->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (c->ctx == nullptr) return fail("failed to create an osmesa gl 4.5 core context");
  if (!make_current(*c)) {
    OSMesaDestroyContext(c->ctx);
    return fail("failed to make the osmesa context current");
  }
  if (Status s = load_functions(c->gl); !s) {
    OSMesaDestroyContext(c->ctx);
    return s.error();
  }
  if (Status s = build_program(*c); !s) {
    OSMesaDestroyContext(c->ctx);
    return s.error();
  }
  const Gl& gl = c->gl;
  GLint max_tex = 0, max_vp[2] = {0, 0};
  gl.GetIntegerv(GL_MAX_TEXTURE_SIZE, &max_tex);
  gl.GetIntegerv(GL_MAX_VIEWPORT_DIMS, max_vp);
  c->max_side = std::min({kTileCap, static_cast<int>(max_tex), static_cast<int>(max_vp[0]), static_cast<int>(max_vp[1])});
  gl.GenFramebuffers(1, &c->fbo);
  gl.GenTextures(1, &c->tex);
  if (gl.GetError() != GL_NO_ERROR || c->max_side < 64) {
    OSMesaDestroyContext(c->ctx);
    return fail("failed to set up the osmesa render target");
  }
  g_context = c.release();
  return g_context;
}

Status ensure_target(Context& c, int w, int h) {
  const Gl& gl = c.gl;
  if (w > c.tex_w || h > c.tex_h) {
    c.tex_w = std::max(w, c.tex_w);
    c.tex_h = std::max(h, c.tex_h);
    gl.BindTexture(GL_TEXTURE_2D, c.tex);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RG32F, c.tex_w, c.tex_h, 0, GL_RG, GL_FLOAT, nullptr);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.BindFramebuffer(GL_FRAMEBUFFER, c.fbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, c.tex, 0);
    const GLenum draw = GL_COLOR_ATTACHMENT0;
    gl.DrawBuffers(1, &draw);
    gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      return fail("failed to set up a " + std::to_string(c.tex_w) + " x " + std::to_string(c.tex_h) +
                  " rg32f render target");
  }
  gl.BindFramebuffer(GL_FRAMEBUFFER, c.fbo);
  return ok();
}

/// Tiles of output pixels whose supersampled size fits max_side.
std::vector<PixelRect> plan_tiles(int width, int height, int s, int max_side) {
  const int max_out = std::max(1, max_side / s);
  const int nx = (width + max_out - 1) / max_out, ny = (height + max_out - 1) / max_out;
  const int tw = (width + nx - 1) / nx, th = (height + ny - 1) / ny;
  std::vector<PixelRect> tiles;
  for (int y = 0; y < height; y += th)
    for (int x = 0; x < width; x += tw) tiles.push_back({x, y, std::min(tw, width - x), std::min(th, height - y)});
  return tiles;
}

/// Clip-space crop: maps the supersampled region [x0, x0 + w) × [y0, y0 + h) (rows top-down) of the
/// full ws × hs sample image onto [-1, 1]², so a tile is drawn with the page's own projection.
std::array<float, 16> tile_matrix(const std::array<double, 16>& vp, int x0, int y0, int w, int h, int ws, int hs) {
  const double sx = static_cast<double>(ws) / w, sy = static_cast<double>(hs) / h;
  const double cx = (2.0 * x0 + w) / ws - 1.0;
  const double cy = 1.0 - (2.0 * y0 + h) / hs;  // NDC +y is the top row
  std::array<float, 16> out{};
  for (std::size_t c = 0; c < 4; ++c) {
    const double x = vp[c * 4 + 0], y = vp[c * 4 + 1], z = vp[c * 4 + 2], wc = vp[c * 4 + 3];
    out[c * 4 + 0] = static_cast<float>(sx * (x - cx * wc));
    out[c * 4 + 1] = static_cast<float>(sy * (y - cy * wc));
    out[c * 4 + 2] = static_cast<float>(z);
    out[c * 4 + 3] = static_cast<float>(wc);
  }
  return out;
}

/// Size the render target and the read-back buffer for the largest tile (allocations are kept).
Status prepare_buffers(Context& c, const std::vector<PixelRect>& tiles, int s) {
  int tile_w = 0, tile_h = 0;
  for (const PixelRect& t : tiles) tile_w = std::max(tile_w, t.width), tile_h = std::max(tile_h, t.height);
  const int w = tile_w * s + 2 * kPad, h = tile_h * s + 2 * kPad;
  c.readback_buffer(2 * static_cast<std::size_t>(w) * static_cast<std::size_t>(std::min(tile_h, kBandRows) * s));
  return ensure_target(c, w, h);
}

Result<LayerImage> render_one(Context& c, const LayerGeometry& g, const camera::Camera& camera,
                              const RenderOptions& o, const std::vector<PixelRect>& tiles) {
  const Gl& gl = c.gl;
  // Not zero-filled: the tiles write every pixel, and the first touch of the pages then happens in
  // the parallel resolve rather than serially here.
  LayerImage image{cv::Mat(o.height, o.width, CV_32FC1), cv::Mat(o.height, o.width, CV_8UC1)};
  GLuint vao = 0, buffers[2] = {0, 0};
  gl.GenVertexArrays(1, &vao);
  gl.GenBuffers(2, buffers);
  gl.BindVertexArray(vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.vertices.size() * sizeof(float)), g.vertices.data(),
                GL_STATIC_DRAW);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.indices.size() * sizeof(std::uint32_t)),
                g.indices.data(), GL_STATIC_DRAW);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                         reinterpret_cast<const void*>(3 * sizeof(float)));  // NOLINT: GL buffer offset
  auto release = [&] {
    gl.BindVertexArray(0);
    gl.DeleteBuffers(2, buffers);
    gl.DeleteVertexArrays(1, &vao);
  };

  const std::array<double, 16> vp = camera.view_projection_d();
  const int s = o.supersample;
  for (const PixelRect& t : tiles) {
    // Each tile is drawn with kPad extra samples on every side, which are discarded: llvmpipe clips
    // triangles that cross the viewport edge, and the clipped pieces may miss or double a sample
    // right at the clip boundary.
    const int w = t.width * s + 2 * kPad, h = t.height * s + 2 * kPad;
    gl.Viewport(0, 0, w, h);
    gl.ClearColor(1, 1, 1, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    const std::array<float, 16> m =
        tile_matrix(vp, t.x0 * s - kPad, t.y0 * s - kPad, w, h, o.width * s, o.height * s);
    gl.UniformMatrix4fv(c.loc_vp, 1, GL_FALSE, m.data());
    if (!g.indices.empty())
      gl.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(g.indices.size()), GL_UNSIGNED_INT, nullptr);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    for (int band = 0; band < t.height; band += kBandRows) {
      const int band_rows = std::min(kBandRows, t.height - band);
      const int samples = band_rows * s;
      // GL rows count bottom-up: output row `band` starts at sample row kPad + band * s from the
      // top, so the band's lowest GL row is h - kPad - band * s - samples.
      float* readback = c.readback_buffer(2 * static_cast<std::size_t>(w) * static_cast<std::size_t>(samples));
      gl.ReadPixels(0, h - kPad - band * s - samples, w, samples, GL_RG, GL_FLOAT, readback);
      if (const GLenum e = gl.GetError(); e != GL_NO_ERROR) {
        release();
        return fail("failed to draw a " + std::to_string(w) + " x " + std::to_string(h) + " tile: gl error " +
                    std::to_string(e));
      }
      // The band's top sample row is its last buffer row.
      const float* top_left = readback + 2 * (static_cast<std::ptrdiff_t>(samples - 1) * w + kPad);
      parallel_chunks(band_rows, [&](int begin, int end) {
        const PixelRect rows{t.x0, t.y0 + band + begin, t.width, end - begin};
        resolve_samples(top_left - 2 * static_cast<std::ptrdiff_t>(begin) * s * w, -static_cast<std::ptrdiff_t>(w), s,
                        rows, image.density, image.mask);
      });
    }
  }
  release();
  return image;
}

std::future<void> g_warm_up;  // joined by its destructor at exit at the latest

}  // namespace

void warm_up_gl_async(int width, int height, int supersample) {
  const std::lock_guard<std::mutex> lock(g_mutex);
  if (g_context != nullptr || g_warm_up.valid()) return;
  g_warm_up = std::async(std::launch::async, [width, height, supersample] {
    // One small triangle through the real path: creates the context, compiles the programs and lets
    // llvmpipe JIT the blend and read-back variants this state needs.
    LayerGeometry g;
    g.vertices = {-1, 0, -1, 0, 1, 0, 1, 0, -1, 0, 1, 0, 0, 0, 1, 0, 1, 0};
    g.indices = {0, 1, 2};
    RenderOptions o;
    o.width = o.height = 8;
    camera::Camera camera;
    camera.ortho_half_height = 1;
    (void)render_layers_gl({g}, camera, o);  // a failure shows again, with its message, on the real call
    // Allocate (and first-touch) the page's buffers now, as the real call would.
    if (width > 0 && height > 0 && supersample >= 1 && supersample <= 8) {
      const std::lock_guard<std::mutex> relock(g_mutex);
      if (g_context != nullptr && make_current(*g_context)) {
        (void)prepare_buffers(*g_context, plan_tiles(width, height, supersample, g_context->max_side - 2 * kPad),
                              supersample);
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
      }
    }
  });
}

void release_gl_buffers() {
  wait_for_gl_warm_up();  // it may be allocating them right now
  const std::lock_guard<std::mutex> lock(g_mutex);
  if (g_context == nullptr || !make_current(*g_context)) return;
  Context& c = *g_context;
  c.readback.reset();
  c.readback_size = 0;
  if (c.tex_w > 0) {
    c.gl.BindTexture(GL_TEXTURE_2D, c.tex);
    c.gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RG32F, 1, 1, 0, GL_RG, GL_FLOAT, nullptr);  // storage freed
    c.tex_w = c.tex_h = 0;  // the next ensure_target makes it again
  }
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
}

void wait_for_gl_warm_up() {
  // Only the thread that started the warm-up reads or replaces g_warm_up; the worker takes
  // g_mutex, so waiting must not hold it.
  if (g_warm_up.valid()) g_warm_up.wait();
}

Result<std::vector<LayerImage>> render_layers_gl(const std::vector<LayerGeometry>& layers, const camera::Camera& camera,
                                                 const RenderOptions& options) {
  const std::lock_guard<std::mutex> lock(g_mutex);
  Result<Context*> ctx = context();
  if (!ctx) return ctx.error();
  Context& c = **ctx;
  const Gl& gl = c.gl;

  const std::vector<PixelRect> tiles =
      plan_tiles(options.width, options.height, options.supersample, c.max_side - 2 * kPad);
  std::vector<LayerImage> out;
  Status target = prepare_buffers(c, tiles, options.supersample);
  if (target) {
    gl.UseProgram(c.program);
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_CULL_FACE);
    gl.Disable(GL_SCISSOR_TEST);
    gl.Enable(GL_BLEND);
    gl.BlendEquation(GL_FUNC_ADD);
    gl.BlendFunc(GL_ZERO, GL_SRC_COLOR);  // dst = dst * src
    const camera::Vec3d f = camera.forward();
    gl.Uniform3f(c.loc_eye, static_cast<float>(camera.eye[0]), static_cast<float>(camera.eye[1]),
                 static_cast<float>(camera.eye[2]));
    gl.Uniform3f(c.loc_to_eye, static_cast<float>(-f[0]), static_cast<float>(-f[1]), static_cast<float>(-f[2]));
    gl.Uniform1i(c.loc_persp, camera.projection == camera::Projection::perspective ? 1 : 0);
    gl.Uniform1f(c.loc_opacity, static_cast<float>(options.shading.opacity));
    gl.Uniform1f(c.loc_wmin, static_cast<float>(options.shading.edge_weight_min));
    gl.Uniform1f(c.loc_k, static_cast<float>(options.shading.edge_exponent));
    for (std::size_t i = 0; i < layers.size() && target; ++i) {
      Result<LayerImage> img = render_one(c, layers[i], camera, options, tiles);
      if (!img) target = img.error().context("failed to render layer " + std::to_string(i));
      else out.push_back(std::move(*img));
    }
  }
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);  // release, so another thread may take the context next
  if (!target) return target.error();
  return out;
}

}  // namespace ae::render::detail
