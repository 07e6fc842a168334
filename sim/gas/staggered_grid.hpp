#pragma once

// The uniform staggered (MAC) grid of the gas (paper section 4, Fig. 3): pressure and porosity
// at cell centres, u on the faces between horizontal neighbours, v on the faces between
// vertical neighbours. Each location has its own index type, converted only explicitly, and
// fields are indexed only by their location's type, so that p[u_face] does not compile
// (after Aphros' IdxCell / IdxFace).

#include <algorithm>
#include <cstdint>
#include <vector>

namespace riser {

template <typename Location>
struct GridIndex {
  std::int32_t value = 0;

  constexpr GridIndex() = default;
  constexpr explicit GridIndex(std::int32_t v) : value(v) {}
  friend constexpr bool operator==(GridIndex, GridIndex) = default;
  friend constexpr auto operator<=>(GridIndex, GridIndex) = default;
};

struct CellLocation {};
struct UFaceLocation {};
struct VFaceLocation {};

using CellIdx = GridIndex<CellLocation>;
using UFaceIdx = GridIndex<UFaceLocation>;  // faces x = i dx, i in [0, nx], rows j in [0, ny)
using VFaceIdx = GridIndex<VFaceLocation>;  // faces y = j dy, j in [0, ny], columns i in [0, nx)

template <typename Index, typename T = double>
class Field {
 public:
  Field() = default;
  Field(std::size_t size, T value) : values_(size, value) {}

  T& operator[](Index index) { return values_[static_cast<std::size_t>(index.value)]; }
  const T& operator[](Index index) const { return values_[static_cast<std::size_t>(index.value)]; }
  std::size_t size() const { return values_.size(); }
  std::vector<T>& values() { return values_; }
  const std::vector<T>& values() const { return values_; }

 private:
  std::vector<T> values_;
};

using CellField = Field<CellIdx>;
using UFaceField = Field<UFaceIdx>;
using VFaceField = Field<VFaceIdx>;

// k taken onto [0, n) along an axis of period n.
inline std::int32_t periodic_index(std::int32_t k, std::int32_t n) {
  const std::int32_t r = k % n;
  return r < 0 ? r + n : r;
}

// Periodicity belongs to the grid: the neighbour of a cell across a periodic side is its
// partner on the other side, and faces addressed past a periodic side wrap to the stored ones.
class StaggeredGrid {
 public:
  StaggeredGrid(std::int32_t nx, std::int32_t ny, double width_m, double height_m,
                bool periodic_x = false, bool periodic_y = false)
      : nx_(nx),
        ny_(ny),
        dx_(width_m / nx),
        dy_(height_m / ny),
        periodic_x_(periodic_x),
        periodic_y_(periodic_y) {}

  std::int32_t nx() const { return nx_; }
  std::int32_t ny() const { return ny_; }
  double dx() const { return dx_; }
  double dy() const { return dy_; }
  bool periodic_x() const { return periodic_x_; }
  bool periodic_y() const { return periodic_y_; }

  std::int32_t cell_count() const { return nx_ * ny_; }
  std::int32_t u_face_count() const { return (nx_ + 1) * ny_; }
  std::int32_t v_face_count() const { return nx_ * (ny_ + 1); }
  // Distinct u faces in a row (face nx repeats face 0 when x is periodic), distinct v faces in a
  // column.
  std::int32_t u_columns() const { return periodic_x_ ? nx_ : nx_ + 1; }
  std::int32_t v_rows() const { return periodic_y_ ? ny_ : ny_ + 1; }

  CellIdx cell(std::int32_t i, std::int32_t j) const { return CellIdx(j * nx_ + i); }
  UFaceIdx u_face(std::int32_t i, std::int32_t j) const { return UFaceIdx(j * (nx_ + 1) + i); }
  VFaceIdx v_face(std::int32_t i, std::int32_t j) const { return VFaceIdx(j * nx_ + i); }

  // The cell at (i, j), which may lie one or more cells outside the grid: across a periodic side
  // its partner, across any other side the nearest cell (a zero normal gradient).
  CellIdx neighbour_cell(std::int32_t i, std::int32_t j) const {
    if (i < 0 || i >= nx_) i = periodic_x_ ? periodic_index(i, nx_) : std::clamp(i, 0, nx_ - 1);
    if (j < 0 || j >= ny_) j = periodic_y_ ? periodic_index(j, ny_) : std::clamp(j, 0, ny_ - 1);
    return cell(i, j);
  }
  // Faces addressed along a periodic axis by any index: u faces wrap in x onto [0, nx) and in y
  // onto [0, ny); v faces wrap in x onto [0, nx) and in y onto [0, ny). Non-periodic indices
  // pass through.
  UFaceIdx u_face_at(std::int32_t i, std::int32_t j) const {
    return u_face(periodic_x_ ? periodic_index(i, nx_) : i,
                  periodic_y_ ? periodic_index(j, ny_) : j);
  }
  VFaceIdx v_face_at(std::int32_t i, std::int32_t j) const {
    return v_face(periodic_x_ ? periodic_index(i, nx_) : i,
                  periodic_y_ ? periodic_index(j, ny_) : j);
  }
  // A cell column (row) index wrapped when the axis is periodic.
  std::int32_t column_at(std::int32_t i) const { return periodic_x_ ? periodic_index(i, nx_) : i; }
  std::int32_t row_at(std::int32_t j) const { return periodic_y_ ? periodic_index(j, ny_) : j; }

  // The faces of a cell: west and east u faces, south and north v faces.
  UFaceIdx west(std::int32_t i, std::int32_t j) const { return u_face(i, j); }
  UFaceIdx east(std::int32_t i, std::int32_t j) const { return u_face(i + 1, j); }
  VFaceIdx south(std::int32_t i, std::int32_t j) const { return v_face(i, j); }
  VFaceIdx north(std::int32_t i, std::int32_t j) const { return v_face(i, j + 1); }

  // Along a periodic axis the last face of a row (column) is the first one again: stored twice
  // so that every cell has its own east (north) face, it follows its partner.
  void follow_periodic_duplicates(UFaceField& u) const {
    if (!periodic_x_) return;
    for (std::int32_t j = 0; j < ny_; ++j)
      u[u_face(nx_, j)] = u[u_face(0, j)];
  }
  void follow_periodic_duplicates(VFaceField& v) const {
    if (!periodic_y_) return;
    for (std::int32_t i = 0; i < nx_; ++i)
      v[v_face(i, ny_)] = v[v_face(i, 0)];
  }

  CellField cell_field(double value = 0.0) const {
    return CellField(static_cast<std::size_t>(cell_count()), value);
  }
  UFaceField u_field(double value = 0.0) const {
    return UFaceField(static_cast<std::size_t>(u_face_count()), value);
  }
  VFaceField v_field(double value = 0.0) const {
    return VFaceField(static_cast<std::size_t>(v_face_count()), value);
  }

 private:
  std::int32_t nx_;
  std::int32_t ny_;
  double dx_;
  double dy_;
  bool periodic_x_;
  bool periodic_y_;
};

}  // namespace riser
