#pragma once
// Shared by the pipeline and the image writers: one definition of a well-formed frame.

#include "faultline/perception/perception.h"

namespace faultline::perception::internal {

/// Throws std::invalid_argument unless the frame's sizes, intrinsics and pose are valid.
void ValidateFrame(const RgbdFrame& frame);

}  // namespace faultline::perception::internal
