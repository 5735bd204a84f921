// OSMesa RGB-D camera. Fixed-function (compatibility profile) GL: OSMesa's llvmpipe
// supports it everywhere and a few coloured primitives with one directional light need
// nothing more; one small fragment program moves the self filter's hull by its margin.
#include "faultline/sim/camera.h"

#define GL_GLEXT_PROTOTYPES 1  // the GL 2.0 shader entry points, which OSMesa exports
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <mutex>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace faultline::sim {

namespace internal {

// The process's single OSMesa context. Created on first use and kept for the life of the
// process: worker processes render thousands of frames, and creating a context per Camera
// would rebuild llvmpipe's shader caches each time.
class GlContext {
 public:
  static GlContext& Instance() {
    static GlContext context;
    return context;
  }
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  std::mutex& mutex() { return mutex_; }
  OSMesaContext handle() const { return context_; }
  const std::string& renderer() const { return renderer_; }
  // The self filter's fragment program (BuildSelfFilterProgram) and its uniforms.
  GLuint self_filter_program() const { return self_filter_program_; }
  GLint near_location() const { return near_location_; }
  GLint far_location() const { return far_location_; }
  GLint margin_location() const { return margin_location_; }

 private:
  GlContext() {
    // llvmpipe spawns one rasteriser thread per core unless told otherwise; campaigns run
    // one worker per core. 0 rasterises on the calling thread itself: the same pixels as
    // one rasteriser thread, without waking and waiting for it at every frame (which cost a
    // third of the render on a 2-vCPU VM). Must precede the first context creation, which
    // is when Mesa reads it. An explicit setting wins.
    setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
    const int attribs[] = {OSMESA_FORMAT,       OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,   24,
                           OSMESA_STENCIL_BITS, 8,
                           OSMESA_ACCUM_BITS,   0,
                           OSMESA_PROFILE,      OSMESA_COMPAT_PROFILE,
                           0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (context_ == nullptr) {
      throw std::runtime_error("OSMesaCreateContextAttribs failed: no off-screen GL context");
    }
    // A 1x1 binding to query the renderer; every Render() rebinds its own buffer.
    std::uint8_t probe[4] = {};
    if (OSMesaMakeCurrent(context_, probe, GL_UNSIGNED_BYTE, 1, 1) == GL_FALSE) {
      throw std::runtime_error("OSMesaMakeCurrent failed on the probe buffer");
    }
    const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    renderer_ = name != nullptr ? name : "unknown";
    // Logged once per process: a silent fall-back to another rasteriser is a common surprise.
    std::cerr << "faultline camera: GL_RENDERER = " << renderer_
              << " (LP_NUM_THREADS=" << std::getenv("LP_NUM_THREADS") << ")\n";
    BuildSelfFilterProgram();
  }
  ~GlContext() { OSMesaDestroyContext(context_); }

  // The self filter's hull fragments take the window depth of their camera Z moved
  // margin_m towards the camera (at most to the near plane), so that the depth test
  // GL_LEQUAL against the scene's stored depth passes exactly when
  // hull_z - margin_m <= scene_z, window depth being increasing in camera Z:
  //   z = n f / (f - d (f - n)),   d = f / (f - n) * (1 - n / z).
  // Vertices go through the fixed-function stage, as the scene's do, so the hull covers the
  // pixels it would cover alone.
  void BuildSelfFilterProgram() {
    static constexpr const char* kSource = R"(#version 110
uniform float near_m;
uniform float far_m;
uniform float margin_m;
void main() {
  float z = near_m * far_m / (far_m - gl_FragCoord.z * (far_m - near_m));
  float moved = max(z - margin_m, near_m);
  gl_FragDepth = far_m / (far_m - near_m) * (1.0 - near_m / moved);
  gl_FragColor = vec4(0.0);
}
)";
    const GLuint shader = glCreateShader(GL_FRAGMENT_SHADER);
    glShaderSource(shader, 1, &kSource, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) throw std::runtime_error("self filter shader: " + InfoLog(shader, /*program=*/false));
    self_filter_program_ = glCreateProgram();
    glAttachShader(self_filter_program_, shader);
    glLinkProgram(self_filter_program_);
    glDeleteShader(shader);  // freed with the program
    glGetProgramiv(self_filter_program_, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) throw std::runtime_error("self filter program: " + InfoLog(self_filter_program_, true));
    near_location_ = glGetUniformLocation(self_filter_program_, "near_m");
    far_location_ = glGetUniformLocation(self_filter_program_, "far_m");
    margin_location_ = glGetUniformLocation(self_filter_program_, "margin_m");
  }
  static std::string InfoLog(GLuint object, bool program) {
    char log[1024] = {};
    if (program) {
      glGetProgramInfoLog(object, sizeof log, nullptr, log);
    } else {
      glGetShaderInfoLog(object, sizeof log, nullptr, log);
    }
    return log;
  }

  std::mutex mutex_;
  OSMesaContext context_ = nullptr;
  std::string renderer_;
  GLuint self_filter_program_ = 0;
  GLint near_location_ = -1, far_location_ = -1, margin_location_ = -1;
};

// Triangle soup in world coordinates, one normal and colour per vertex. A colour is RGBA:
// the alpha carries the primitive's pixel label (PixelLabel) as label / 255, which the
// lighting leaves alone (the lit alpha is the material's diffuse alpha), so the colour pass
// writes the label buffer too.
struct Mesh {
  std::vector<float> positions;
  std::vector<float> normals;
  std::vector<float> colors;
  float label_alpha = 0.f;  // of the primitive being added

  void Clear() {
    positions.clear();
    normals.clear();
    colors.clear();
  }
  void AddVertex(const Eigen::Isometry3d& X_WG, const Eigen::Vector3d& p_G,
                 const Eigen::Vector3d& n_G, const Eigen::Vector3f& rgb) {
    const Eigen::Vector3d p_W = X_WG * p_G;
    const Eigen::Vector3d n_W = X_WG.linear() * n_G;
    for (int i = 0; i < 3; ++i) {
      positions.push_back(static_cast<float>(p_W[i]));
      normals.push_back(static_cast<float>(n_W[i]));
      colors.push_back(rgb[i]);
    }
    colors.push_back(label_alpha);
  }
  void AddTriangle(const Eigen::Isometry3d& X_WG, const Eigen::Vector3d& a,
                   const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                   const Eigen::Vector3d& n_G, const Eigen::Vector3f& rgb) {
    AddVertex(X_WG, a, n_G, rgb);
    AddVertex(X_WG, b, n_G, rgb);
    AddVertex(X_WG, c, n_G, rgb);
  }
  void AddQuad(const Eigen::Isometry3d& X_WG, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
               const Eigen::Vector3d& c, const Eigen::Vector3d& d, const Eigen::Vector3d& n_G,
               const Eigen::Vector3f& rgb) {
    AddTriangle(X_WG, a, b, c, n_G, rgb);
    AddTriangle(X_WG, a, c, d, n_G, rgb);
  }
};

}  // namespace internal

namespace {

using internal::Mesh;

// Tessellation of curved primitives: 48 sides keep a 2.5 cm radius cylinder within
// r * (1 - cos(pi/48)) = 0.05 mm of the true surface.
constexpr int kRoundSegments = 48;
constexpr int kSphereRings = 24;

void AddBox(const RenderPrimitive& prim, Mesh* mesh) {
  const Eigen::Vector3d h = 0.5 * prim.size_m;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    for (const double sign : {-1.0, 1.0}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      auto corner = [&](double su, double sv) {
        Eigen::Vector3d p;
        p[axis] = sign * h[axis];
        p[u] = su * h[u];
        p[v] = sv * h[v];
        return p;
      };
      mesh->AddQuad(prim.X_WG, corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1), n,
                    prim.rgb);
    }
  }
}

void AddCylinder(const RenderPrimitive& prim, Mesh* mesh) {
  const double r = prim.size_m.x();
  const double hz = 0.5 * prim.size_m.z();
  for (int i = 0; i < kRoundSegments; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / kRoundSegments;
    const double a1 = 2.0 * std::numbers::pi * (i + 1) / kRoundSegments;
    const Eigen::Vector3d d0(std::cos(a0), std::sin(a0), 0.0);
    const Eigen::Vector3d d1(std::cos(a1), std::sin(a1), 0.0);
    const Eigen::Vector3d top(0, 0, hz);
    const Eigen::Vector3d bottom(0, 0, -hz);
    // Smooth side: per-vertex radial normals.
    mesh->AddVertex(prim.X_WG, r * d0 + bottom, d0, prim.rgb);
    mesh->AddVertex(prim.X_WG, r * d1 + bottom, d1, prim.rgb);
    mesh->AddVertex(prim.X_WG, r * d1 + top, d1, prim.rgb);
    mesh->AddVertex(prim.X_WG, r * d0 + bottom, d0, prim.rgb);
    mesh->AddVertex(prim.X_WG, r * d1 + top, d1, prim.rgb);
    mesh->AddVertex(prim.X_WG, r * d0 + top, d0, prim.rgb);
    mesh->AddTriangle(prim.X_WG, top, r * d0 + top, r * d1 + top, Eigen::Vector3d::UnitZ(),
                      prim.rgb);
    mesh->AddTriangle(prim.X_WG, bottom, r * d1 + bottom, r * d0 + bottom,
                      -Eigen::Vector3d::UnitZ(), prim.rgb);
  }
}

void AddSphere(const RenderPrimitive& prim, Mesh* mesh) {
  const double r = prim.size_m.x();
  auto dir = [](int ring, int seg) {
    const double theta = std::numbers::pi * ring / kSphereRings;
    const double phi = 2.0 * std::numbers::pi * seg / kRoundSegments;
    return Eigen::Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                           std::cos(theta));
  };
  for (int ring = 0; ring < kSphereRings; ++ring) {
    for (int seg = 0; seg < kRoundSegments; ++seg) {
      const Eigen::Vector3d a = dir(ring, seg), b = dir(ring + 1, seg);
      const Eigen::Vector3d c = dir(ring + 1, seg + 1), d = dir(ring, seg + 1);
      for (const Eigen::Vector3d* n : {&a, &b, &c, &a, &c, &d}) {
        mesh->AddVertex(prim.X_WG, r * *n, *n, prim.rgb);
      }
    }
  }
}

void AddPlane(const RenderPrimitive& prim, Mesh* mesh) {
  const double hx = prim.size_m.x();
  const double hy = prim.size_m.y();
  mesh->AddQuad(prim.X_WG, {-hx, -hy, 0}, {hx, -hy, 0}, {hx, hy, 0}, {-hx, hy, 0},
                Eigen::Vector3d::UnitZ(), prim.rgb);
}

void AddTriangleSoup(const RenderPrimitive& prim, Mesh* mesh) {
  const auto& v = prim.mesh_vertices;
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
    const Eigen::Vector3d a = v[i].cast<double>().cwiseProduct(prim.size_m);
    const Eigen::Vector3d b = v[i + 1].cast<double>().cwiseProduct(prim.size_m);
    const Eigen::Vector3d c = v[i + 2].cast<double>().cwiseProduct(prim.size_m);
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double norm = n.norm();
    if (norm > 0.0) mesh->AddTriangle(prim.X_WG, a, b, c, n / norm, prim.rgb);
  }
}

void Validate(const RenderPrimitive& prim) {
  if (!prim.size_m.allFinite() || (prim.size_m.array() < 0.0).any()) {
    std::ostringstream msg;
    msg << "render primitive '" << prim.name << "': size_m must be finite and >= 0, got ["
        << prim.size_m.transpose() << "]";
    throw std::invalid_argument(msg.str());
  }
  if (prim.shape == PrimitiveShape::kMesh && prim.mesh_vertices.size() % 3 != 0) {
    throw std::invalid_argument("render primitive '" + prim.name + "': mesh has " +
                                std::to_string(prim.mesh_vertices.size()) +
                                " vertices, not a multiple of 3");
  }
}

void Tessellate(const RenderScene& scene, Mesh* mesh) {
  mesh->Clear();
  for (const RenderPrimitive& prim : scene.primitives) {
    Validate(prim);
    mesh->label_alpha = static_cast<float>(PixelLabel(prim)) / 255.f;
    switch (prim.shape) {
      case PrimitiveShape::kBox: AddBox(prim, mesh); break;
      case PrimitiveShape::kCylinder: AddCylinder(prim, mesh); break;
      case PrimitiveShape::kSphere: AddSphere(prim, mesh); break;
      case PrimitiveShape::kPlane: AddPlane(prim, mesh); break;
      case PrimitiveShape::kMesh: AddTriangleSoup(prim, mesh); break;
    }
  }
}

// GL eye coordinates look down -Z with +Y up; the OpenCV camera frame looks down +Z with
// +Y down: a rotation of pi about X takes one to the other.
Eigen::Matrix4d ViewMatrix(const Eigen::Isometry3d& X_WC) {
  Eigen::Matrix4d cv_to_gl = Eigen::Matrix4d::Identity();
  cv_to_gl(1, 1) = -1.0;
  cv_to_gl(2, 2) = -1.0;
  return cv_to_gl * X_WC.inverse().matrix();
}

}  // namespace

CameraIntrinsics IntrinsicsFromParams(const CameraParams& params) {
  if (params.width <= 0 || params.height <= 0) {
    throw std::invalid_argument("camera: width and height must be positive, got " +
                                std::to_string(params.width) + "x" +
                                std::to_string(params.height));
  }
  if (!(params.fov_deg > 0.0 && params.fov_deg < 180.0)) {
    throw std::invalid_argument("camera: fov_deg must be in (0, 180), got " +
                                std::to_string(params.fov_deg));
  }
  CameraIntrinsics k;
  k.fy = 0.5 * params.height / std::tan(0.5 * params.fov_deg * std::numbers::pi / 180.0);
  k.fx = k.fy;
  // Integer pixel coordinates are pixel centres, so the image centre is at (w-1)/2.
  k.cx = 0.5 * (params.width - 1);
  k.cy = 0.5 * (params.height - 1);
  return k;
}

Eigen::Vector2d Project(const CameraIntrinsics& k, const Eigen::Vector3d& p_C) {
  return Eigen::Vector2d(k.fx * p_C.x() / p_C.z() + k.cx, k.fy * p_C.y() / p_C.z() + k.cy);
}

std::uint8_t ObjectLabel(int object) {
  if (object < 0 || object >= kMaxLabelledObjects) {
    throw std::invalid_argument("object index " + std::to_string(object) + " has no pixel label (objects 0 to " +
                                std::to_string(kMaxLabelledObjects - 1) + ")");
  }
  return static_cast<std::uint8_t>(kLabelFirstObject + object);
}

std::uint8_t PixelLabel(const RenderPrimitive& prim) {
  if (prim.robot_link) return kLabelRobot;
  return prim.object < 0 ? kLabelStatic : ObjectLabel(prim.object);
}

Camera::Camera(const CameraParams& params)
    : params_(params), intrinsics_(IntrinsicsFromParams(params)) {
  if (!(params.near_m > 0.0 && params.far_m > params.near_m && std::isfinite(params.far_m))) {
    throw std::invalid_argument("camera: need 0 < near_m < far_m, got near_m=" +
                                std::to_string(params.near_m) +
                                " far_m=" + std::to_string(params.far_m));
  }
  context_ = &internal::GlContext::Instance();
  mesh_ = std::make_unique<Mesh>();
  hull_mesh_ = std::make_unique<Mesh>();
  const auto pixels = static_cast<std::size_t>(params.width) * params.height;
  rgba_buffer_.resize(4 * pixels);
  depth_buffer_.resize(pixels);
}

Camera::~Camera() = default;

std::string Camera::RendererName() { return internal::GlContext::Instance().renderer(); }

CameraFrame Camera::Render(const RenderScene& scene, const Eigen::Isometry3d& X_WC) {
  CameraFrame frame;
  Render(scene, X_WC, &frame);
  return frame;
}

void Camera::Draw(const RenderScene& scene, const Eigen::Isometry3d& X_WC, const SelfFilter* self_filter) {
  // The meshes' buffers keep their capacity: no allocation once warmed up.
  Mesh& mesh = *mesh_;
  Tessellate(scene, &mesh);
  if (self_filter != nullptr) Tessellate(*self_filter->hull, hull_mesh_.get());

  const int w = params_.width;
  const int h = params_.height;
  const double n = params_.near_m;
  const double f = params_.far_m;
  const auto& k = intrinsics_;
  std::lock_guard<std::mutex> lock(context_->mutex());
  if (OSMesaMakeCurrent(context_->handle(), rgba_buffer_.data(), GL_UNSIGNED_BYTE, w, h) == GL_FALSE) {
    throw std::runtime_error("OSMesaMakeCurrent failed for a " + std::to_string(w) + "x" + std::to_string(h) +
                             " buffer");
  }
  glViewport(0, 0, w, h);
  glClearColor(0.f, 0.f, 0.f, 0.f);  // alpha 0: kLabelNothing
  glClearDepth(1.0);
  glClearStencil(0);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | (self_filter != nullptr ? GL_STENCIL_BUFFER_BIT : 0));
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);

  // Frustum from the intrinsics: the pixel-centre convention puts the image edges half a
  // pixel beyond the outermost centres.
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-(k.cx + 0.5) * n / k.fx, (w - k.cx - 0.5) * n / k.fx, -(h - k.cy - 0.5) * n / k.fy,
            (k.cy + 0.5) * n / k.fy, n, f);
  glMatrixMode(GL_MODELVIEW);
  const Eigen::Matrix4d view = ViewMatrix(X_WC);
  glLoadMatrixd(view.data());  // Eigen is column-major, as GL expects

  // One white directional light from above and slightly behind the camera's usual view,
  // plus ambient, so faces of a box differ in brightness but never go black. Position is
  // given after the view matrix, so it is a world direction.
  const GLfloat light_dir_W[4] = {-0.3f, 0.4f, 1.0f, 0.0f};
  const GLfloat ambient[4] = {0.35f, 0.35f, 0.35f, 1.f};
  const GLfloat diffuse[4] = {0.65f, 0.65f, 0.65f, 1.f};
  const GLfloat black[4] = {0.f, 0.f, 0.f, 1.f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  glLightfv(GL_LIGHT0, GL_POSITION, light_dir_W);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, black);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glShadeModel(GL_SMOOTH);

  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
  glNormalPointer(GL_FLOAT, 0, mesh.normals.data());
  glColorPointer(4, GL_FLOAT, 0, mesh.colors.data());
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(mesh.positions.size() / 3));
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);

  if (self_filter != nullptr) {
    // The hull marks the stencil where its moved depth passes (SelfFilter, GlContext's
    // program) and writes neither colour nor depth, so every hull fragment is tested
    // against the scene alone.
    glDisable(GL_LIGHTING);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glUseProgram(context_->self_filter_program());
    glUniform1f(context_->near_location(), static_cast<GLfloat>(n));
    glUniform1f(context_->far_location(), static_cast<GLfloat>(f));
    glUniform1f(context_->margin_location(), static_cast<GLfloat>(self_filter->margin_m));
    glVertexPointer(3, GL_FLOAT, 0, hull_mesh_->positions.data());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(hull_mesh_->positions.size() / 3));
    glUseProgram(0);
    glDisable(GL_STENCIL_TEST);
  }
  glDisableClientState(GL_VERTEX_ARRAY);

  // Depth and stencil in one read, as the raw integers: the 24 depth bits above the 8
  // stencil bits (reading GL_FLOAT would round d to a float whose spacing near 1 is as
  // coarse as the buffer itself).
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, depth_buffer_.data());
  glFinish();
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) throw std::runtime_error("GL error " + std::to_string(error) + " while rendering");
}

void Camera::LinearDepth(bool filtered, std::vector<float>* depth_m) const {
  const int w = params_.width;
  const int h = params_.height;
  const double n = params_.near_m;
  const double f = params_.far_m;
  depth_m->resize(static_cast<std::size_t>(w) * h);
  // Window depth d = f/(f-n) * (1 - n/z) for camera Z z, so z = n f / (f - d (f - n)).
  // d = 1 is the cleared background: nothing before the far plane, no return.
  constexpr double kDepthScale = 1.0 / std::numeric_limits<std::uint32_t>::max();
  const std::uint32_t marks = filtered ? 0xffu : 0x00u;  // which stencil bits drop a pixel
  for (int row = 0; row < h; ++row) {
    const int gl_row = h - 1 - row;  // GL's rows start at the bottom
    const std::uint32_t* src = depth_buffer_.data() + static_cast<std::size_t>(gl_row) * w;
    float* dst = depth_m->data() + static_cast<std::size_t>(row) * w;
    // Written so that the loop vectorises with the same arithmetic per pixel: raw becomes a
    // double by way of a signed 32-bit value (the conversion the vector unit has; exact), and
    // the background and the self filter's pixels are masked to +0 instead of branched
    // around (the background's z, about f, is finite).
    for (int col = 0; col < w; ++col) {
      // The 24 depth bits as GL_UNSIGNED_INT depth reads them: scaled to 32 bits by
      // replicating the top 8 (d24 * (2^32 - 1) / (2^24 - 1), to the nearest integer).
      const std::uint32_t packed = src[col];
      const std::uint32_t raw = (packed & 0xffffff00u) | (packed >> 24);
      const std::uint32_t stencil = packed & 0xffu;
      const double d = static_cast<double>(static_cast<std::int32_t>(raw ^ 0x80000000u)) + 2147483648.0;
      const auto z = static_cast<float>(n * f / (f - d * kDepthScale * (f - n)));
      const bool kept = (raw != std::numeric_limits<std::uint32_t>::max()) & ((stencil & marks) == 0u);
      const std::uint32_t keep = kept ? ~0u : 0u;
      dst[col] = std::bit_cast<float>(std::bit_cast<std::uint32_t>(z) & keep);
    }
  }
}

void Camera::Render(const RenderScene& scene, const Eigen::Isometry3d& X_WC, CameraFrame* frame,
                    const SelfFilter* self_filter) {
  if (self_filter != nullptr && !(self_filter->margin_m >= 0.0 && std::isfinite(self_filter->margin_m))) {
    throw std::invalid_argument("camera: self filter margin_m must be finite and >= 0, got " +
                                std::to_string(self_filter->margin_m));
  }
  Draw(scene, X_WC, self_filter);
  const int w = params_.width;
  const int h = params_.height;
  frame->width = w;
  frame->height = h;
  frame->intrinsics = intrinsics_;
  frame->X_WC = X_WC;
  frame->rgb8.resize(3 * static_cast<std::size_t>(w) * h);
  frame->labels.resize(static_cast<std::size_t>(w) * h);
  for (int row = 0; row < h; ++row) {
    const std::uint8_t* src = rgba_buffer_.data() + 4 * static_cast<std::size_t>(h - 1 - row) * w;
    std::uint8_t* dst = frame->rgb8.data() + 3 * static_cast<std::size_t>(row) * w;
    std::uint8_t* label = frame->labels.data() + static_cast<std::size_t>(row) * w;
    for (int col = 0; col < w; ++col) {
      for (int c = 0; c < 3; ++c) dst[3 * col + c] = src[4 * col + c];
      label[col] = src[4 * col + 3];
    }
  }
  LinearDepth(self_filter != nullptr, &frame->depth_m);
}

}  // namespace faultline::sim

namespace faultline::sim {

namespace {

// Clips the ray parameter range [t0, t1] to the half-space a t <= b (a = n . d, b = h - n . o);
// false when it empties.
bool ClipHalfSpace(double a, double b, double* t0, double* t1) {
  if (a == 0.0) return b >= 0.0;  // parallel: inside throughout or never
  const double t = b / a;
  if (a > 0.0) {
    *t1 = std::min(*t1, t);
  } else {
    *t0 = std::max(*t0, t);
  }
  return *t0 <= *t1;
}

// The outward normals (x, y) of the tessellated cylinder's sides (AddCylinder: side i is the
// chord between rim angles 2 pi i / n and 2 pi (i + 1) / n), computed once.
const std::array<Eigen::Vector2d, kRoundSegments>& CylinderSideNormals() {
  static const std::array<Eigen::Vector2d, kRoundSegments> normals = [] {
    std::array<Eigen::Vector2d, kRoundSegments> n;
    for (int i = 0; i < kRoundSegments; ++i) {
      const double a = 2.0 * std::numbers::pi * (i + 0.5) / kRoundSegments;
      n[static_cast<std::size_t>(i)] = Eigen::Vector2d(std::cos(a), std::sin(a));
    }
    return n;
  }();
  return normals;
}

// The nearest surface of a convex solid the ray enters at t0 and leaves at t1, at or beyond
// `near_m` (the faces are drawn without culling: clipped at the near plane, the far side
// shows); infinity when neither is.
double NearestOfSolid(double t0, double t1, double near_m) {
  if (t0 >= near_m) return t0;
  if (t1 >= near_m) return t1;
  return std::numeric_limits<double>::infinity();
}

}  // namespace

void SceneRays::Set(const RenderScene& scene, const Eigen::Isometry3d& X_WC, const CameraIntrinsics& k,
                    double near_m, double far_m) {
  shapes_.clear();
  triangles_.clear();
  k_ = k;
  near_m_ = near_m;
  far_m_ = far_m;
  for (const RenderPrimitive& prim : scene.primitives) {
    Validate(prim);
    Shape s;
    s.shape = prim.shape;
    s.X_GC = prim.X_WG.inverse() * X_WC;
    s.size_m = prim.size_m;
    if (prim.shape == PrimitiveShape::kMesh) {
      s.first_triangle = triangles_.size() / 3;
      for (const Eigen::Vector3f& v : prim.mesh_vertices) triangles_.push_back(v.cast<double>().cwiseProduct(prim.size_m));
      s.triangles = prim.mesh_vertices.size() / 3;
    }
    shapes_.push_back(s);
  }
}

float SceneRays::DepthAt(double u, double v) const {
  // The ray through the pixel centre, parametrised by camera Z: p_C = t d_C.
  const Eigen::Vector3d d_C((u - k_.cx) / k_.fx, (v - k_.cy) / k_.fy, 1.0);
  double best = std::numeric_limits<double>::infinity();
  for (const Shape& s : shapes_) {
    const Eigen::Vector3d o = s.X_GC.translation();
    const Eigen::Vector3d d = s.X_GC.linear() * d_C;
    double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
    double t = std::numeric_limits<double>::infinity();
    switch (s.shape) {
      case PrimitiveShape::kBox: {
        bool hit = true;
        for (int i = 0; i < 3 && hit; ++i) {
          const double h = 0.5 * s.size_m[i];
          hit = ClipHalfSpace(d[i], h - o[i], &t0, &t1) && ClipHalfSpace(-d[i], h + o[i], &t0, &t1);
        }
        if (hit) t = NearestOfSolid(t0, t1, near_m_);
        break;
      }
      case PrimitiveShape::kCylinder: {
        // The tessellated prism: kRoundSegments sides, each the chord between two rim
        // vertices, at r cos(pi / kRoundSegments) from the axis; and the two caps.
        const double r = s.size_m.x() * std::cos(std::numbers::pi / kRoundSegments);
        const double hz = 0.5 * s.size_m.z();
        bool hit = ClipHalfSpace(d.z(), hz - o.z(), &t0, &t1) && ClipHalfSpace(-d.z(), hz + o.z(), &t0, &t1);
        for (const Eigen::Vector2d& side : CylinderSideNormals()) {
          const double nx = side.x(), ny = side.y();
          hit = ClipHalfSpace(nx * d.x() + ny * d.y(), r - (nx * o.x() + ny * o.y()), &t0, &t1);
          if (!hit) break;
        }
        if (hit) t = NearestOfSolid(t0, t1, near_m_);
        break;
      }
      case PrimitiveShape::kSphere: {
        const double r = s.size_m.x();
        const double a = d.squaredNorm(), b = o.dot(d), c = o.squaredNorm() - r * r;
        const double disc = b * b - a * c;
        if (disc >= 0.0) t = NearestOfSolid((-b - std::sqrt(disc)) / a, (-b + std::sqrt(disc)) / a, near_m_);
        break;
      }
      case PrimitiveShape::kPlane: {
        if (d.z() != 0.0) {
          const double tp = -o.z() / d.z();
          const Eigen::Vector3d p = o + tp * d;
          if (tp >= near_m_ && std::abs(p.x()) <= s.size_m.x() && std::abs(p.y()) <= s.size_m.y()) t = tp;
        }
        break;
      }
      case PrimitiveShape::kMesh: {
        // Moeller-Trumbore, both faces.
        for (std::size_t j = s.first_triangle; j < s.first_triangle + s.triangles; ++j) {
          const Eigen::Vector3d& a = triangles_[3 * j];
          const Eigen::Vector3d e1 = triangles_[3 * j + 1] - a, e2 = triangles_[3 * j + 2] - a;
          const Eigen::Vector3d pv = d.cross(e2);
          const double det = e1.dot(pv);
          if (det == 0.0) continue;
          const Eigen::Vector3d tv = o - a;
          const double bu = tv.dot(pv) / det;
          if (bu < 0.0 || bu > 1.0) continue;
          const Eigen::Vector3d qv = tv.cross(e1);
          const double bv = d.dot(qv) / det;
          if (bv < 0.0 || bu + bv > 1.0) continue;
          const double tt = e2.dot(qv) / det;
          if (tt >= near_m_) t = std::min(t, tt);
        }
        break;
      }
    }
    best = std::min(best, t);
  }
  return best <= far_m_ ? static_cast<float>(best) : 0.f;
}

}  // namespace faultline::sim
