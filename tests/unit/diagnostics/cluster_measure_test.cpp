// Cluster labelling (sim/diagnostics/cluster_measure.cpp): 4-connected groups of cells at or
// above the threshold, against a hand-drawn field.

#include "sim/diagnostics/cluster_measure.hpp"

#include <gtest/gtest.h>

namespace riser {
namespace {

TEST(ClusterMeasure, FourConnectedGroupsAboveTheThreshold) {
  // 5 x 3, row 0 at the bottom; '#' = 0.3, '.' = 0.05, threshold 0.1:
  //   row 2: # . . # #
  //   row 1: # . # . .
  //   row 0: # . . # .
  const std::vector<double> f = {0.3, 0.05, 0.05, 0.3,  0.05,  //
                                 0.3, 0.05, 0.3,  0.05, 0.05,  //
                                 0.3, 0.05, 0.05, 0.3,  0.3};
  const ClusterCells cells = label_clusters(f, 5, 3, 0.1);
  // Left column; (2,1) alone (diagonal to nothing); (3,0); (3,2)-(4,2).
  EXPECT_EQ(cells.count, 4);
  EXPECT_EQ(cells.label[0], cells.label[5]);
  EXPECT_EQ(cells.label[5], cells.label[10]);
  EXPECT_EQ(cells.label[13], cells.label[14]);
  EXPECT_NE(cells.label[7], cells.label[3]);
  EXPECT_EQ(cells.label[1], -1);
  EXPECT_EQ(label_clusters(f, 5, 3, 0.5).count, 0);
}

}  // namespace
}  // namespace riser
