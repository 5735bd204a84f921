// Debugging output of the segmented cloud. Kept apart from the pipeline so only this file
// compiles PCL's I/O headers.
#include <stdexcept>

#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "faultline/perception/perception.h"

namespace faultline::perception {

void SavePcd(const std::string& path, const PerceptionDebug& debug) {
  pcl::PointCloud<pcl::PointXYZRGBL> cloud;
  cloud.reserve(debug.cloud.size());
  for (const LabelledPoint& lp : debug.cloud) {
    pcl::PointXYZRGBL q;
    q.x = lp.p_W.x(), q.y = lp.p_W.y(), q.z = lp.p_W.z();
    q.r = lp.r, q.g = lp.g, q.b = lp.b;
    // PCD labels are unsigned: planes and noise are written as the two largest values.
    q.label = static_cast<std::uint32_t>(lp.label);
    cloud.push_back(q);
  }
  if (cloud.empty() || pcl::io::savePCDFileBinary(path, cloud) != 0) {
    // PCL refuses to write an empty cloud; an empty scene still gets a valid file.
    if (!cloud.empty()) throw std::runtime_error("cannot write PCD file '" + path + "'");
    pcl::PCDWriter writer;
    if (writer.writeASCII(path, cloud) != 0) {
      throw std::runtime_error("cannot write PCD file '" + path + "'");
    }
  }
}

}  // namespace faultline::perception
