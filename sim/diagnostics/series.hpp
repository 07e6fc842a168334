#pragma once

// Time series in columns: one value per record of each named column, and matrices with one row
// per record over a fixed axis (heights, histogram bins). Units are SI; counts have unit "1".

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace riser {

struct SeriesColumn {
  std::string name;
  std::string unit;
  std::string description;
  std::vector<double> values;
};

struct SeriesMatrix {
  std::string name;
  std::string unit;
  std::string description;
  std::string axis_name;
  std::string axis_unit;
  std::vector<double> axis;    // bin centres
  std::vector<double> values;  // row-major: record, axis
};

class SeriesTable {
 public:
  std::size_t add_column(std::string name, std::string unit, std::string description);
  std::size_t add_matrix(std::string name, std::string unit, std::string description,
                         std::string axis_name, std::string axis_unit, std::vector<double> axis);

  // Starts a record at time t; every column and matrix must then be set once.
  void begin_record(double time_s);
  void set(std::size_t column, double value);
  void set_row(std::size_t matrix, std::span<const double> row);

  std::size_t records() const { return time_.size(); }
  const std::vector<double>& time() const { return time_; }
  const std::vector<SeriesColumn>& columns() const { return columns_; }
  const std::vector<SeriesMatrix>& matrices() const { return matrices_; }

 private:
  friend class DiagnosticsRecorder;  // restores the records of a checkpoint

  std::vector<double> time_;
  std::vector<SeriesColumn> columns_;
  std::vector<SeriesMatrix> matrices_;
};

}  // namespace riser
