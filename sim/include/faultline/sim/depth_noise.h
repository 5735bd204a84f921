#pragma once
/// @file
/// Depth noise of a structured-light RGB-D sensor (Kinect / PrimeSense class), applied to
/// an ideal rendered depth image:
///  1. axial noise growing with distance: sigma_z(z) = sigma_0_m + sigma_quad_per_m * z^2
///     (the quadratic law of Khoshelham & Elberink 2012 and Nguyen et al. 2012);
///  2. quantisation in disparity: the sensor measures disparity d = fx * baseline / z in
///     steps of `disparity_step_px`, so depth comes back on the grid z = fx * b / (k * step)
///     whose spacing grows as z^2;
///  3. dropouts at depth edges: a pixel whose 4-neighbourhood spans a depth jump larger
///     than `edge_jump_m` (the projector's shadow and mixed pixels) returns no depth
///     with probability `edge_dropout_prob`; elsewhere with probability `dropout_prob`.
/// Each pixel draws from its own counter-based stream (SplitMix64 of the seed and the pixel
/// index) and takes its Gaussian from a 2^16-entry inverse-CDF table (largest draw 4.32
/// sigma), so a seed gives the same image with every standard library and a pixel's noise
/// does not depend on the others.

#include <cstdint>
#include <vector>

#include "faultline/sim/camera.h"

namespace faultline::sim {

/// Noise model parameters; the defaults approximate a Kinect v1 at VGA.
struct DepthNoiseParams {
  double sigma_0_m = 0.0005;         ///< distance-independent axial noise [m]
  double sigma_quad_per_m = 0.0019;  ///< quadratic growth: sigma_z adds this * z^2 [1/m]
  double baseline_m = 0.075;         ///< projector-camera baseline [m]
  double disparity_step_px = 0.125;  ///< disparity resolution (1/8 px sub-pixel) [px]
  double edge_jump_m = 0.02;         ///< neighbour depth jump that marks an edge [m]
  double edge_dropout_prob = 0.5;    ///< probability of no return at an edge pixel
  double dropout_prob = 0.001;       ///< probability of no return elsewhere
};

/// Validates `params` (non-negative sigmas and thresholds, positive baseline and step,
/// probabilities in [0, 1]); throws std::invalid_argument naming the bad field.
void ValidateDepthNoiseParams(const DepthNoiseParams& params);

/// Scratch memory of ApplyDepthNoise: a copy of the clean depth image, on which edges are
/// judged, and the depth of each disparity step count (a pure function of fx, the baseline
/// and the step, rebuilt when they change). Keep one next to the frames it noises and pass
/// it to every call: once it has held a frame of the size, no call allocates (a fresh
/// megabyte per frame would come from mmap and fault in every page). What it carries from
/// one call to the next depends on the parameters alone, never on a frame.
struct DepthNoiseWorkspace {
  std::vector<float> ideal_depth_m;
  double step_depth_key = 0.0;        ///< the fx * baseline / step the table below is for
  std::vector<float> depth_of_steps;  ///< [k] = float(fx * baseline / (k * step))
};

/// Perturbs `frame->depth_m` in place with the noise model, drawing from a stream seeded
/// with `seed` (derive it from the episode seed and the tick), using `workspace` as
/// scratch. Pixels without a return stay 0. Throws std::invalid_argument for bad params, a
/// grid_stride below 1, or a frame whose depth size does not match its width and height.
///
/// `grid_stride` > 1 measures only the pixels (u, v) with u and v multiples of it, for a
/// reader that looks at that grid alone (perception with the same pixel_stride): each of
/// them comes out bit for bit as in the whole image (every pixel has its own stream, and
/// its edge test reads the clean neighbours), and every pixel off the grid loses its
/// return (0). The work and the memory traffic shrink by about grid_stride^2, and the
/// workspace's copy of the clean image is not needed (the grid's neighbours are off it).
void ApplyDepthNoise(const DepthNoiseParams& params, std::uint64_t seed, CameraFrame* frame,
                     DepthNoiseWorkspace* workspace, int grid_stride = 1);

/// Convenience form with a workspace of its own, allocated for this call.
void ApplyDepthNoise(const DepthNoiseParams& params, std::uint64_t seed, CameraFrame* frame);

}  // namespace faultline::sim
