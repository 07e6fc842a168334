#pragma once

// The cluster measure of the diagnostics. A gas cell is a cluster cell when particles cover at
// least a threshold fraction of its area (1 - eps_2d, eq 22); a cluster is a 4-connected group
// of cluster cells. Why this measure: the paper identifies clusters by eye as "local regions of
// higher particle concentration" (section 5); a threshold on the local solids fraction, as in
// Sharma et al. (2000, Powder Technol. 111), makes that countable. The threshold is fixed (not
// relative to the instantaneous mean) so that runs are measured on one scale, and taken on the
// area basis, which is what the snapshots show. The default 0.2 is about three times the mean
// area fraction of the reference run once its riser holds 5000-6000 particles (0.07), and far
// below a packed monolayer (0.91); at 0.1, a third of the elastic run's particles sat in
// "clusters" that its snapshots do not show (docs/coupling.md).

#include <cstdint>
#include <vector>

namespace riser {

struct ClusterCells {
  std::vector<std::int32_t> label;  // per cell: -1 outside clusters, else the cluster's number
  std::int32_t count = 0;
};

// Labels the clusters of an nx x ny row-major field of solids area fractions.
ClusterCells label_clusters(const std::vector<double>& solids_fraction, std::int32_t nx,
                            std::int32_t ny, double threshold);

}  // namespace riser
