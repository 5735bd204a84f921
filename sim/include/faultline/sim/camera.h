#pragma once
/// @file
/// Off-screen RGB-D camera: draws a RenderScene with OSMesa (Mesa llvmpipe, no display,
/// no GPU) and returns colour plus metric depth.
///
/// Camera frame C (OpenCV convention): +Z is the optical axis (forward), +X points right
/// in the image, +Y points down. Pixel (u, v) is column u, row v, row 0 at the top; integer
/// pixel coordinates are pixel centres, so a point p_C projects to
///   u = fx * x / z + cx,   v = fy * y / z + cy.
/// Depth is the camera Z of the surface seen through the pixel centre (not the ray length).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "faultline/sim/camera_params.h"
#include "faultline/sim/render_scene.h"

namespace faultline::sim {

/// Pinhole intrinsics in pixels (OpenCV convention, no distortion).
struct CameraIntrinsics {
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
};

/// Pixel coordinates (u, v) of camera-frame point p_C by the pinhole model,
///   u = fx * x / z + cx,   v = fy * y / z + cy
/// (column u, row v; integer values are pixel centres, so the image spans
/// [-0.5, width - 0.5] x [-0.5, height - 0.5]). Meaningful only in front of the camera,
/// p_C.z() > 0, which the caller checks.
Eigen::Vector2d Project(const CameraIntrinsics& k, const Eigen::Vector3d& p_C);

/// Pixel labels (CameraFrame::labels): whose surface is the nearest along a pixel's ray.
/// Ground truth of the simulator, for scoring (a vision fault's manifestation); the robot's
/// perception never sees them.
inline constexpr std::uint8_t kLabelNothing = 0;  ///< no surface before the far plane
inline constexpr std::uint8_t kLabelRobot = 1;    ///< a robot link
inline constexpr std::uint8_t kLabelStatic = 2;   ///< ground, table, markers
inline constexpr std::uint8_t kLabelFirstObject = 3;  ///< object k is kLabelFirstObject + k
/// Objects a frame can label: one byte per pixel.
inline constexpr int kMaxLabelledObjects = 256 - kLabelFirstObject;

/// The label of object `object`'s pixels. Throws std::invalid_argument for an index
/// outside [0, kMaxLabelledObjects).
std::uint8_t ObjectLabel(int object);
/// The label of `prim`'s pixels (ObjectLabel for an object's).
std::uint8_t PixelLabel(const RenderPrimitive& prim);

/// One rendered RGB-D image.
struct CameraFrame {
  int width = 0;
  int height = 0;
  /// Colour, 8-bit RGB, row-major, top row first: 3 * width * height bytes.
  std::vector<std::uint8_t> rgb8;
  /// Camera Z of the surface seen through each pixel [m]; 0 means no return (nothing
  /// closer than the far plane, the self filter's pixels, or a dropout of the noise model).
  /// width * height values.
  std::vector<float> depth_m;
  /// Per pixel, the label of the nearest surface (kLabelNothing, ...); width * height
  /// values, written in the same pass as the colour.
  std::vector<std::uint8_t> labels;
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  ///< camera C in world W
};

/// Pinhole intrinsics of a `params.width` x `params.height` image with vertical field of
/// view `params.fov_deg` and square pixels, principal point at the image centre.
/// Throws std::invalid_argument when the parameters are not a valid camera.
CameraIntrinsics IntrinsicsFromParams(const CameraParams& params);

/// A robot self filter, as robots do with their URDF (ROS robot_self_filter), drawn by
/// Render() in the colour pass. `hull` (the robot's links, usually inflated) is drawn after
/// the scene into neither colour nor depth; a pixel loses its depth return when a hull
/// surface lies along its ray no more than `margin_m` behind the scene's nearest surface
/// (camera Z: hull_z <= scene_z + margin_m), or when the hull is there and the scene has
/// nothing before the far plane. The comparison runs per fragment on the GPU's depth values
/// (24-bit window depth, the hull's shifted by the margin in camera Z in single precision):
/// it agrees with the same test on the linear depths of two separate renders except where
/// hull_z - margin_m and scene_z are within the depth buffer's resolution, about 5 um at 2 m.
struct SelfFilter {
  const RenderScene* hull = nullptr;
  double margin_m = 0.0;
};

/// The camera Z of a scene's nearest surface along single pixel rays, by ray casting: for
/// questions about a few pixels ("is the arm in front of this object's centre?") without
/// rendering the scene. Surfaces are those Camera::Render draws: boxes, planes and meshes
/// exactly, cylinders as their 48-sided prisms, spheres as true spheres (their tessellation
/// lies within r (1 - cos(pi / 48)) = 0.2% of r inside); the nearest one at or beyond the
/// near plane and at or before the far plane, as the clipped render shows it. It agrees with
/// Render()'s depth at a pixel centre except within the rasteriser's rounding of an edge
/// (1/256 px) and the depth buffer's resolution (24 bits of window depth, about 5 um at 2 m).
class SceneRays {
 public:
  /// Casts against `scene` seen from X_WC through `k`, clipped to [near_m, far_m]; keeps
  /// what it needs of the scene (a copy: the scene may change afterwards), reusing its
  /// memory. Without a call, no pixel has a surface.
  void Set(const RenderScene& scene, const Eigen::Isometry3d& X_WC, const CameraIntrinsics& k, double near_m,
           double far_m);
  /// Camera Z [m] of the nearest surface through pixel (u, v) (integer values are pixel
  /// centres), 0 when the ray meets none within the clip range.
  float DepthAt(double u, double v) const;

 private:
  struct Shape {
    PrimitiveShape shape = PrimitiveShape::kBox;
    Eigen::Isometry3d X_GC = Eigen::Isometry3d::Identity();
    Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
    std::size_t first_triangle = 0, triangles = 0;  // kMesh: its range of triangles_
  };
  std::vector<Shape> shapes_;
  std::vector<Eigen::Vector3d> triangles_;  // kMesh triangles in G, scaled, 3 vertices each
  CameraIntrinsics k_;
  double near_m_ = 0.0, far_m_ = 0.0;
};

namespace internal {
class GlContext;
struct Mesh;
}  // namespace internal

/// Renders RenderScenes from a camera pose. All Cameras of a process share one OSMesa
/// context (one per worker process, created on first use, logged once with its
/// GL_RENDERER), and rendering is serialised across Cameras by its lock. Each Camera owns
/// its scratch memory (the tessellated scene, the colour and depth buffers OSMesa draws
/// into), so rendering reuses memory frame after frame and changes the Camera: the
/// render methods are non-const, and a Camera renders on one thread at a time.
class Camera {
 public:
  /// Validates `params` (size, field of view, 0 < near_m < far_m); throws
  /// std::invalid_argument naming the bad value. Throws std::runtime_error if no OSMesa
  /// context can be created.
  explicit Camera(const CameraParams& params);
  ~Camera();
  Camera(const Camera&) = delete;
  Camera& operator=(const Camera&) = delete;
  Camera(Camera&&) = delete;
  Camera& operator=(Camera&&) = delete;

  /// Renders `scene` seen from camera pose `X_WC` into `frame`, reusing its buffers. With a
  /// `self_filter`, its hull is drawn in the same pass, after the scene, and the pixels it
  /// claims have no depth return (see SelfFilter); colour and labels are the scene's.
  /// Throws std::invalid_argument for a primitive with a negative or non-finite size, a
  /// kMesh whose vertex count is not a multiple of three, or a negative or non-finite margin.
  void Render(const RenderScene& scene, const Eigen::Isometry3d& X_WC, CameraFrame* frame,
              const SelfFilter* self_filter = nullptr);

  /// Convenience form of Render() returning a fresh frame.
  CameraFrame Render(const RenderScene& scene, const Eigen::Isometry3d& X_WC);

  const CameraParams& params() const { return params_; }
  const CameraIntrinsics& intrinsics() const { return intrinsics_; }

  /// GL_RENDERER of the process's context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  static std::string RendererName();

 private:
  // Tessellates `scene` (and the filter's hull) into mesh_ (hull_mesh_), draws them into
  // rgba_buffer_ and reads the depth and the stencil (which the hull marks) into
  // depth_buffer_.
  void Draw(const RenderScene& scene, const Eigen::Isometry3d& X_WC, const SelfFilter* self_filter);
  // Converts depth_buffer_ to metric camera Z, top row first; no return where `filtered`
  // (the self filter's stencil marks).
  void LinearDepth(bool filtered, std::vector<float>* depth_m) const;
  CameraParams params_;
  CameraIntrinsics intrinsics_;
  internal::GlContext* context_;  // process-wide, never owned by a Camera
  // Scratch, reused frame after frame: the scene and the self filter's hull as triangles in
  // W, the client memory OSMesa renders into (RGBA8) and the depth and stencil read back
  // (24-bit depth above 8-bit stencil; bottom row first).
  std::unique_ptr<internal::Mesh> mesh_;
  std::unique_ptr<internal::Mesh> hull_mesh_;
  std::vector<std::uint8_t> rgba_buffer_;
  std::vector<std::uint32_t> depth_buffer_;
};

}  // namespace faultline::sim
