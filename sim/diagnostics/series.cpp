#include "sim/diagnostics/series.hpp"

#include <stdexcept>

namespace riser {

std::size_t SeriesTable::add_column(std::string name, std::string unit, std::string description) {
  columns_.push_back({std::move(name), std::move(unit), std::move(description), {}});
  return columns_.size() - 1;
}

std::size_t SeriesTable::add_matrix(std::string name, std::string unit, std::string description,
                                    std::string axis_name, std::string axis_unit,
                                    std::vector<double> axis) {
  matrices_.push_back({std::move(name),
                       std::move(unit),
                       std::move(description),
                       std::move(axis_name),
                       std::move(axis_unit),
                       std::move(axis),
                       {}});
  return matrices_.size() - 1;
}

void SeriesTable::begin_record(double time_s) {
  time_.push_back(time_s);
  for (SeriesColumn& column : columns_)
    column.values.push_back(0.0);
  for (SeriesMatrix& matrix : matrices_)
    matrix.values.resize(matrix.values.size() + matrix.axis.size(), 0.0);
}

void SeriesTable::set(std::size_t column, double value) {
  columns_.at(column).values.back() = value;
}

void SeriesTable::set_row(std::size_t matrix, std::span<const double> row) {
  SeriesMatrix& m = matrices_.at(matrix);
  if (row.size() != m.axis.size()) throw std::logic_error("series: row length differs from axis");
  std::copy(row.begin(), row.end(), m.values.end() - static_cast<std::ptrdiff_t>(row.size()));
}

}  // namespace riser
