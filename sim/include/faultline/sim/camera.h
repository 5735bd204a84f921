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
  /// closer than the far plane, or a dropout of the noise model). width * height values.
  std::vector<float> depth_m;
  /// Per pixel, the label of the nearest surface (kLabelNothing, ...); width * height
  /// values. Render() writes it in the same pass as the colour; RenderDepth() does not.
  std::vector<std::uint8_t> labels;
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  ///< camera C in world W
};

/// Pinhole intrinsics of a `params.width` x `params.height` image with vertical field of
/// view `params.fov_deg` and square pixels, principal point at the image centre.
/// Throws std::invalid_argument when the parameters are not a valid camera.
CameraIntrinsics IntrinsicsFromParams(const CameraParams& params);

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

  /// Renders `scene` seen from camera pose `X_WC` into `frame`, reusing its buffers.
  /// Throws std::invalid_argument for a primitive with a negative or non-finite size, or
  /// a kMesh whose vertex count is not a multiple of three.
  void Render(const RenderScene& scene, const Eigen::Isometry3d& X_WC, CameraFrame* frame);

  /// Depth only (no shading, no colour written), as Render()'s depth_m: for masks such as a
  /// robot self filter, where the colour would be thrown away. Draws, clears and reads back
  /// only the pixel rectangle the scene's triangles project into (the whole image when one
  /// of them reaches behind the near plane); every pixel outside it has no return, as it
  /// would in a full render, so the image is the same, at the cost of the rectangle.
  void RenderDepth(const RenderScene& scene, const Eigen::Isometry3d& X_WC,
                   std::vector<float>* depth_m);

  /// Convenience form of Render() returning a fresh frame.
  CameraFrame Render(const RenderScene& scene, const Eigen::Isometry3d& X_WC);

  const CameraParams& params() const { return params_; }
  const CameraIntrinsics& intrinsics() const { return intrinsics_; }

  /// GL_RENDERER of the process's context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  static std::string RendererName();

 private:
  // Pixel rectangle [x0, x1) x [y0, y1), image rows (top row 0).
  struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  };
  // Tessellates `scene` into mesh_, draws it and reads the depth buffer into depth_buffer_
  // (and the colour into rgba_buffer_ when `colour`, always over the whole image); a
  // depth-only draw covers only the rectangle its triangles project into. Returns the
  // rectangle read back.
  PixelRect Draw(const RenderScene& scene, const Eigen::Isometry3d& X_WC, bool colour);
  // The pixels `mesh`'s triangles can cover seen from X_WC (see Draw); empty for no mesh.
  PixelRect CoverRect(const internal::Mesh& mesh, const Eigen::Isometry3d& X_WC) const;
  // Converts depth_buffer_ within `rect` to metric camera Z, top row first; no return
  // outside it.
  void LinearDepth(const PixelRect& rect, std::vector<float>* depth_m) const;
  CameraParams params_;
  CameraIntrinsics intrinsics_;
  internal::GlContext* context_;  // process-wide, never owned by a Camera
  // Scratch, reused frame after frame: the scene as triangles in W, and the client memory
  // OSMesa renders into (RGBA8 and 32-bit depth, bottom row first).
  std::unique_ptr<internal::Mesh> mesh_;
  std::vector<std::uint8_t> rgba_buffer_;
  std::vector<std::uint32_t> depth_buffer_;
};

}  // namespace faultline::sim
