#pragma once
/// @file
/// Conditional Euclidean clustering on a uniform grid: exactly the clusters of
/// pcl::ConditionalEuclideanClustering with its default kd-tree search, in the same order and
/// with the same order of points inside each cluster, without the kd-tree.
///
/// PCL grows a cluster from the first unprocessed index: for each of its points in turn, the
/// neighbours within the tolerance (FLANN's exact radius search: squared distance summed in
/// float, x then y then z, strictly below float(tolerance^2)), sorted by that squared distance
/// and then by position in the index list, the first of them (the point itself) skipped; an
/// unprocessed neighbour joins when the condition holds between the two points. Here the
/// neighbours come from the 27 grid cells around the point instead of a kd-tree: the same set,
/// sorted the same way, so every decision is PCL's. The grid's cells are a hair wider than the
/// tolerance, so a pair that float rounding puts inside it is never two cells apart.
///
/// Perception's own detail (not a public header): tests/perception checks it against PCL.

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/PointIndices.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace faultline::perception::internal {

/// Scratch of ChromaGridClusters; keeps its capacity from call to call.
struct GridClusterWorkspace {
  struct Cell {
    std::int64_t x = 0, y = 0, z = 0;
    int head = -1;  ///< first position in the cell (next[] chains the rest); -1: empty slot
  };
  std::vector<float> xyz;     ///< 3 per position in the index list
  std::vector<std::int64_t> cell_of;  ///< 3 per position
  std::vector<int> next;      ///< per position: the next position in its cell, or -1
  std::vector<Cell> table;    ///< open addressing, a power of two long
  std::vector<char> processed;  ///< per position
  std::vector<std::pair<float, int>> neighbours;  ///< (squared distance, position)
  std::vector<std::pair<float, int>> joining;     ///< the neighbours that join, as above
  std::vector<int> cluster;   ///< positions
};

/// The clusters of the points `indices` of `cloud` (see the file comment), those with at
/// least `min_size` and at most `max_size` points; `condition(a, b)`, given the two points'
/// indices into `cloud`, decides whether neighbour b joins a's cluster and must be symmetric
/// for the clusters not to depend on the order of the points (PCL's requirement too).
/// Indices are into `cloud`.
template <class PointT, class Condition>
void ChromaGridClusters(const pcl::PointCloud<PointT>& cloud, const std::vector<int>& indices, float tolerance,
                        int min_size, int max_size, const Condition& condition, GridClusterWorkspace* ws,
                        std::vector<pcl::PointIndices>* clusters) {
  clusters->clear();
  const int n = static_cast<int>(indices.size());
  if (n == 0) return;
  // PCL's radius: the float tolerance squared in double, then rounded to float.
  const auto r2 = static_cast<float>(static_cast<double>(tolerance) * static_cast<double>(tolerance));
  // A pair with float squared distance below r2 is at most tolerance * (1 + 1e-6) apart.
  const double cell_size = static_cast<double>(tolerance) * (1.0 + 1e-5);
  ws->xyz.resize(3 * static_cast<std::size_t>(n));
  ws->cell_of.resize(3 * static_cast<std::size_t>(n));
  ws->next.assign(static_cast<std::size_t>(n), -1);
  std::size_t capacity = 16;
  while (capacity < 2 * static_cast<std::size_t>(n)) capacity *= 2;
  ws->table.assign(capacity, GridClusterWorkspace::Cell{});
  const std::size_t mask = capacity - 1;
  auto slot_of = [&](std::int64_t x, std::int64_t y, std::int64_t z) {
    std::uint64_t h = static_cast<std::uint64_t>(x) * 0x9e3779b97f4a7c15ULL;
    h ^= static_cast<std::uint64_t>(y) * 0xc2b2ae3d27d4eb4fULL;
    h ^= static_cast<std::uint64_t>(z) * 0x165667b19e3779f9ULL;
    h ^= h >> 29;
    std::size_t s = static_cast<std::size_t>(h) & mask;
    while (ws->table[s].head >= 0 && (ws->table[s].x != x || ws->table[s].y != y || ws->table[s].z != z)) {
      s = (s + 1) & mask;
    }
    return s;
  };
  for (int i = 0; i < n; ++i) {
    const PointT& p = cloud[static_cast<std::size_t>(indices[static_cast<std::size_t>(i)])];
    float* q = &ws->xyz[3 * static_cast<std::size_t>(i)];
    q[0] = p.x, q[1] = p.y, q[2] = p.z;
    std::int64_t* c = &ws->cell_of[3 * static_cast<std::size_t>(i)];
    for (int a = 0; a < 3; ++a) c[a] = static_cast<std::int64_t>(std::floor(static_cast<double>(q[a]) / cell_size));
    GridClusterWorkspace::Cell& cell = ws->table[slot_of(c[0], c[1], c[2])];
    if (cell.head < 0) cell.x = c[0], cell.y = c[1], cell.z = c[2];
    ws->next[static_cast<std::size_t>(i)] = cell.head;
    cell.head = i;
  }
  ws->processed.assign(static_cast<std::size_t>(n), 0);
  for (int seed = 0; seed < n; ++seed) {
    if (ws->processed[static_cast<std::size_t>(seed)]) continue;
    ws->cluster.clear();
    ws->cluster.push_back(seed);
    ws->processed[static_cast<std::size_t>(seed)] = 1;
    for (std::size_t k = 0; k < ws->cluster.size(); ++k) {
      const int query = ws->cluster[k];
      const float* a = &ws->xyz[3 * static_cast<std::size_t>(query)];
      const std::int64_t* c = &ws->cell_of[3 * static_cast<std::size_t>(query)];
      ws->neighbours.clear();
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        for (std::int64_t dy = -1; dy <= 1; ++dy) {
          for (std::int64_t dz = -1; dz <= 1; ++dz) {
            const GridClusterWorkspace::Cell& cell = ws->table[slot_of(c[0] + dx, c[1] + dy, c[2] + dz)];
            for (int j = cell.head; j >= 0; j = ws->next[static_cast<std::size_t>(j)]) {
              const float* b = &ws->xyz[3 * static_cast<std::size_t>(j)];
              // FLANN's L2_Simple, term by term.
              float d2 = 0.f, diff = a[0] - b[0];
              d2 += diff * diff;
              diff = a[1] - b[1];
              d2 += diff * diff;
              diff = a[2] - b[2];
              d2 += diff * diff;
              if (d2 < r2) ws->neighbours.emplace_back(d2, j);
            }
          }
        }
      }
      // PCL walks the neighbours in sorted order, skipping the first (taken for the point
      // itself), and adds each unprocessed one the condition accepts. Only what it adds
      // changes what it checks later, and each neighbour comes once, so the same points join
      // in the same order when the first is set aside, the rest filtered, and only the
      // joining ones sorted (in a dense cluster most neighbours are already processed).
      const auto first = std::min_element(ws->neighbours.begin(), ws->neighbours.end());
      const int query_index = indices[static_cast<std::size_t>(query)];
      ws->joining.clear();
      for (auto it = ws->neighbours.begin(); it != ws->neighbours.end(); ++it) {
        const int j = it->second;
        if (it == first || ws->processed[static_cast<std::size_t>(j)]) continue;
        if (condition(query_index, indices[static_cast<std::size_t>(j)])) {
          ws->joining.push_back(*it);
        }
      }
      std::sort(ws->joining.begin(), ws->joining.end());
      for (const auto& [d2, j] : ws->joining) {
        ws->cluster.push_back(j);
        ws->processed[static_cast<std::size_t>(j)] = 1;
      }
    }
    const int size = static_cast<int>(ws->cluster.size());
    if (size < min_size || size > max_size) continue;
    pcl::PointIndices& out = clusters->emplace_back();
    out.indices.reserve(ws->cluster.size());
    for (const int j : ws->cluster) out.indices.push_back(indices[static_cast<std::size_t>(j)]);
  }
}

}  // namespace faultline::perception::internal
