#pragma once
/// @file
/// Where the bundled data lives (scenarios, isolator parameters, robot models): in an
/// installed tree, `<prefix>/share/faultline/` next to the program's `<prefix>/bin/`; in a
/// build tree, the source tree the program was configured from.

#include <string>

namespace faultline::common {

/// The folder holding `scenarios/` (and `robots/urdf/` in a full build): the install
/// prefix's share/faultline when the running program sits in <prefix>/bin and that folder
/// exists, else the source tree. No trailing slash.
std::string BundledDataDir();

/// The bundled default isolator parameters: BundledDataDir() + "/scenarios/params/default.yaml".
std::string DefaultParamsPath();

}  // namespace faultline::common
