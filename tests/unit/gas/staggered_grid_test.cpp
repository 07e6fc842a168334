// The staggered grid and its typed indices (sim/gas/staggered_grid.hpp).

#include "sim/gas/staggered_grid.hpp"

#include <gtest/gtest.h>

#include <set>
#include <type_traits>

namespace riser {
namespace {

// A field indexed by the wrong location does not compile, and indices do not convert.
template <typename FieldType, typename Index>
concept IndexableBy = requires(FieldType field, Index index) {
  field[index];
};
static_assert(IndexableBy<CellField, CellIdx>);
static_assert(!IndexableBy<CellField, UFaceIdx>);
static_assert(!IndexableBy<UFaceField, VFaceIdx>);
static_assert(!IndexableBy<VFaceField, CellIdx>);
static_assert(!std::is_convertible_v<UFaceIdx, CellIdx>);
static_assert(!std::is_convertible_v<std::int32_t, CellIdx>);

TEST(StaggeredGrid, CountsAndSpacingOfThePapersRiser) {
  const StaggeredGrid grid(22, 44, 0.07, 0.378);
  EXPECT_EQ(grid.cell_count(), 968);
  EXPECT_EQ(grid.u_face_count(), 23 * 44);
  EXPECT_EQ(grid.v_face_count(), 22 * 45);
  EXPECT_DOUBLE_EQ(grid.dx(), 0.07 / 22);
  EXPECT_DOUBLE_EQ(grid.dy(), 0.378 / 44);
}

TEST(StaggeredGrid, IndicesAreDenseAndDistinctPerLocation) {
  const StaggeredGrid grid(5, 3, 1.0, 1.0);
  std::set<std::int32_t> cells;
  std::set<std::int32_t> u_faces;
  std::set<std::int32_t> v_faces;
  for (std::int32_t j = 0; j < 3; ++j) {
    for (std::int32_t i = 0; i < 5; ++i) {
      cells.insert(grid.cell(i, j).value);
      u_faces.insert(grid.west(i, j).value);
      u_faces.insert(grid.east(i, j).value);
      v_faces.insert(grid.south(i, j).value);
      v_faces.insert(grid.north(i, j).value);
    }
  }
  EXPECT_EQ(cells.size(), 15U);
  EXPECT_EQ(*cells.rbegin(), 14);
  EXPECT_EQ(u_faces.size(), static_cast<std::size_t>(grid.u_face_count()));
  EXPECT_EQ(*u_faces.rbegin(), grid.u_face_count() - 1);
  EXPECT_EQ(v_faces.size(), static_cast<std::size_t>(grid.v_face_count()));
  EXPECT_EQ(*v_faces.rbegin(), grid.v_face_count() - 1);
  // Neighbouring cells share a face.
  EXPECT_EQ(grid.east(1, 2), grid.west(2, 2));
  EXPECT_EQ(grid.north(3, 0), grid.south(3, 1));
}

TEST(StaggeredGrid, FieldsHaveTheSizeOfTheirLocation) {
  const StaggeredGrid grid(4, 6, 1.0, 2.0);
  EXPECT_EQ(grid.cell_field().size(), 24U);
  EXPECT_EQ(grid.u_field(1.0).size(), 30U);
  EXPECT_EQ(grid.v_field().size(), 28U);
  UFaceField u = grid.u_field(0.0);
  u[grid.u_face(4, 5)] = 3.0;
  EXPECT_EQ(u.values().back(), 3.0);
}

}  // namespace
}  // namespace riser
