// Collapse remedies (sim/models/collision/inelastic_collapse.hpp).

#include "sim/models/collision/inelastic_collapse.hpp"

#include <gtest/gtest.h>

namespace riser {
namespace {

TEST(EffectiveRestitution, TcModelIsElasticWithinTheContactDurationOfEitherPartner) {
  const CollapseRemedy tc{CollapseRemedyKind::tc_model, 1e-5, 0.0};
  EXPECT_EQ(effective_restitution(tc, 0.9, 2e-5, 3e-5, 1.0), 0.9);
  EXPECT_EQ(effective_restitution(tc, 0.9, 0.5e-5, 3e-5, 1.0), 1.0);
  EXPECT_EQ(effective_restitution(tc, 0.9, 3e-5, 0.5e-5, 1.0), 1.0);
}

TEST(EffectiveRestitution, ThresholdIsElasticBelowTheApproachSpeed) {
  const CollapseRemedy threshold{CollapseRemedyKind::restitution_threshold, 0.0, 1e-3};
  EXPECT_EQ(effective_restitution(threshold, 0.5, 0.0, 0.0, 0.9e-3), 1.0);
  EXPECT_EQ(effective_restitution(threshold, 0.5, 0.0, 0.0, 1.1e-3), 0.5);
}

TEST(EffectiveRestitution, NoneKeepsTheRestitution) {
  const CollapseRemedy none{CollapseRemedyKind::none, 1e-5, 1e-3};
  EXPECT_EQ(effective_restitution(none, 0.9, 0.0, 0.0, 0.0), 0.9);
}

}  // namespace
}  // namespace riser
