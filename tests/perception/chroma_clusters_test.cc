// The grid clustering against the implementation it replaces, PCL's
// ConditionalEuclideanClustering with its kd-tree: the same clusters, in the same order, each
// with its points in the same order, on random blobs, on a lattice (where many neighbours
// tie on distance) and on index subsets, with the size filter.
#include "chroma_clusters.h"

#include <gtest/gtest.h>

#include <pcl/segmentation/conditional_euclidean_clustering.h>

#include <cmath>
#include <functional>
#include <string>
#include <memory>
#include <random>
#include <vector>

namespace faultline::perception::internal {
namespace {

using Point = pcl::PointXYZRGB;
using Cloud = pcl::PointCloud<Point>;

bool SameColour(const Point& a, const Point& b) {
  // Perception's condition: chromaticities within 0.08.
  const float sa = static_cast<float>(a.r) + a.g + a.b + 1.f;
  const float sb = static_cast<float>(b.r) + b.g + b.b + 1.f;
  const float dr = a.r / sa - b.r / sb;
  const float dg = a.g / sa - b.g / sb;
  return std::sqrt(dr * dr + dg * dg) < 0.08f;
}

std::vector<pcl::PointIndices> Pcl(const std::shared_ptr<Cloud>& cloud, const std::vector<int>& indices,
                                   float tolerance, int min_size, int max_size) {
  pcl::ConditionalEuclideanClustering<Point> clustering;
  clustering.setInputCloud(cloud);
  clustering.setIndices(std::make_shared<pcl::Indices>(indices));
  clustering.setClusterTolerance(tolerance);
  clustering.setMinClusterSize(min_size);
  clustering.setMaxClusterSize(max_size);
  const std::function<bool(const Point&, const Point&, float)> condition = [](const Point& a, const Point& b, float) {
    return SameColour(a, b);
  };
  clustering.setConditionFunction(condition);
  std::vector<pcl::PointIndices> clusters;
  clustering.segment(clusters);
  return clusters;
}

std::vector<pcl::PointIndices> Grid(const std::shared_ptr<Cloud>& cloud, const std::vector<int>& indices,
                                    float tolerance, int min_size, int max_size, GridClusterWorkspace* ws) {
  std::vector<pcl::PointIndices> clusters;
  ChromaGridClusters(
      *cloud, indices, tolerance, min_size, max_size,
      [&cloud](int a, int b) { return SameColour((*cloud)[static_cast<std::size_t>(a)], (*cloud)[static_cast<std::size_t>(b)]); },
      ws, &clusters);
  return clusters;
}

void ExpectSame(const std::vector<pcl::PointIndices>& pcl_clusters, const std::vector<pcl::PointIndices>& grid,
                const std::string& what) {
  ASSERT_EQ(grid.size(), pcl_clusters.size()) << what;
  for (std::size_t c = 0; c < grid.size(); ++c) {
    EXPECT_EQ(grid[c].indices, pcl_clusters[c].indices) << what << ", cluster " << c;
  }
}

Point Coloured(float x, float y, float z, int palette, std::mt19937* rng) {
  static constexpr int kPalette[4][3] = {{200, 40, 40}, {40, 180, 60}, {60, 60, 200}, {128, 128, 128}};
  std::uniform_int_distribution<int> jitter(-6, 6);
  Point p;
  p.x = x, p.y = y, p.z = z;
  p.r = static_cast<std::uint8_t>(kPalette[palette][0] + jitter(*rng));
  p.g = static_cast<std::uint8_t>(kPalette[palette][1] + jitter(*rng));
  p.b = static_cast<std::uint8_t>(kPalette[palette][2] + jitter(*rng));
  return p;
}

// Blobs of points of a few colours, touching and overlapping, some far from the origin on
// the negative side (the grid's floor), at tolerances from sparse to dense.
TEST(ChromaGridClusters, RandomBlobsClusterAsPclDoes) {
  GridClusterWorkspace ws;  // reused: it carries nothing from one call to the next
  for (int trial = 0; trial < 24; ++trial) {
    std::mt19937 rng(static_cast<unsigned>(1000 + trial));
    auto cloud = std::make_shared<Cloud>();
    std::uniform_real_distribution<float> centre(-0.6f, 0.6f), offset(-0.08f, 0.08f);
    std::uniform_int_distribution<int> colour(0, 3), count(5, 400);
    const float far = trial % 3 == 0 ? -37.3f : 1.9f;
    const int blobs = 2 + trial % 6;
    for (int b = 0; b < blobs; ++b) {
      const float cx = far + centre(rng), cy = centre(rng), cz = 0.5f * centre(rng);
      const int palette = colour(rng);
      for (int i = count(rng); i > 0; --i) {
        cloud->push_back(Coloured(cx + offset(rng), cy + offset(rng), cz + 0.5f * offset(rng), palette, &rng));
      }
    }
    std::vector<int> all(cloud->size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    const float tolerance = 0.005f + 0.0025f * static_cast<float>(trial % 8);
    const std::string what = "trial " + std::to_string(trial);
    ExpectSame(Pcl(cloud, all, tolerance, 1, static_cast<int>(all.size())),
               Grid(cloud, all, tolerance, 1, static_cast<int>(all.size()), &ws), what);
    // Perception's size filter, and a subset of the points (every third dropped).
    ExpectSame(Pcl(cloud, all, tolerance, 25, 300), Grid(cloud, all, tolerance, 25, 300, &ws), what + " filtered");
    std::vector<int> subset;
    for (const int i : all) {
      if (i % 3 != 1) subset.push_back(i);
    }
    ExpectSame(Pcl(cloud, subset, tolerance, 3, 1 << 20), Grid(cloud, subset, tolerance, 3, 1 << 20, &ws),
               what + " subset");
  }
}

// A regular lattice, as a depth image's points on a wall nearly are: many neighbours at
// exactly the same distance, so the order of the ties decides the order of the points.
TEST(ChromaGridClusters, LatticeTiesResolveAsPclDoes) {
  std::mt19937 rng(7);
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 30; ++j) {
      const int palette = (i / 10 + j / 10) % 3;
      cloud->push_back(Coloured(0.01f * static_cast<float>(i), 0.01f * static_cast<float>(j), 0.75f, palette, &rng));
    }
  }
  std::vector<int> all(cloud->size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  GridClusterWorkspace ws;
  for (const float tolerance : {0.0101f, 0.0142f, 0.025f}) {
    ExpectSame(Pcl(cloud, all, tolerance, 1, 1 << 20), Grid(cloud, all, tolerance, 1, 1 << 20, &ws),
               "tolerance " + std::to_string(tolerance));
  }
}

// Pairs just inside the tolerance, at every phase against the grid's cells: each pair is
// one cluster, as PCL finds, wherever the cell boundaries fall between its two points.
TEST(ChromaGridClusters, PairsJustInsideTheToleranceAreFoundAcrossCells) {
  std::mt19937 rng(3);
  auto cloud = std::make_shared<Cloud>();
  const float tolerance = 0.015f;
  for (int k = 0; k < 2000; ++k) {
    // Pairs 10 tolerances apart along y, each spanning 0.9999 tolerance along x or z.
    const float x0 = tolerance * static_cast<float>(k) / 2000.f;
    const float y = 10.f * tolerance * static_cast<float>(k);
    const float span = 0.9999f * tolerance;
    if (k % 2 == 0) {
      cloud->push_back(Coloured(x0, y, 0.f, 1, &rng));
      cloud->push_back(Coloured(x0 + span, y, 0.f, 1, &rng));
    } else {
      cloud->push_back(Coloured(0.f, y, -x0, 2, &rng));
      cloud->push_back(Coloured(0.f, y, -x0 - span, 2, &rng));
    }
  }
  std::vector<int> all(cloud->size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  GridClusterWorkspace ws;
  const std::vector<pcl::PointIndices> grid = Grid(cloud, all, tolerance, 1, 1 << 20, &ws);
  ExpectSame(Pcl(cloud, all, tolerance, 1, 1 << 20), grid, "pairs");
  EXPECT_EQ(grid.size(), 2000u);
}

TEST(ChromaGridClusters, NothingToClusterGivesNoClusters) {
  auto cloud = std::make_shared<Cloud>();
  GridClusterWorkspace ws;
  std::vector<pcl::PointIndices> clusters(2);
  ChromaGridClusters(*cloud, {}, 0.01f, 1, 10, [](int, int) { return true; }, &ws, &clusters);
  EXPECT_TRUE(clusters.empty());
}

}  // namespace
}  // namespace faultline::perception::internal
