#include "sim/diagnostics/cluster_measure.hpp"

#include <array>

namespace riser {

ClusterCells label_clusters(const std::vector<double>& solids_fraction, std::int32_t nx,
                            std::int32_t ny, double threshold) {
  ClusterCells cells;
  cells.label.assign(solids_fraction.size(), -1);
  std::vector<std::int32_t> stack;
  const auto in_cluster = [&](std::int32_t k) {
    return solids_fraction[static_cast<std::size_t>(k)] >= threshold &&
           cells.label[static_cast<std::size_t>(k)] < 0;
  };
  for (std::int32_t start = 0; start < nx * ny; ++start) {
    if (!in_cluster(start)) continue;
    const std::int32_t id = cells.count++;
    cells.label[static_cast<std::size_t>(start)] = id;
    stack.push_back(start);
    while (!stack.empty()) {
      const std::int32_t k = stack.back();
      stack.pop_back();
      const std::int32_t i = k % nx;
      const std::int32_t j = k / nx;
      const std::array<std::array<std::int32_t, 2>, 4> neighbours{
          {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}}};
      for (const auto& [ni, nj] : neighbours) {
        if (ni < 0 || ni >= nx || nj < 0 || nj >= ny) continue;
        const std::int32_t q = nj * nx + ni;
        if (!in_cluster(q)) continue;
        cells.label[static_cast<std::size_t>(q)] = id;
        stack.push_back(q);
      }
    }
  }
  return cells;
}

}  // namespace riser
