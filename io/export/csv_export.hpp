#pragma once
// `seasweep export --format csv`: the store as one tidy CSV table, one row per complex value of
// every committed condition with data (docs/exports.md, "csv"). Values keep the store's frame
// (program frame) and normalisation; quantities the store does not hold are left out.
#include <cstddef>
#include <ostream>
#include <string>

#include "io/store/reader.hpp"

namespace seasweep::io {

// The column line (no newline): hull,heading_deg,froude_number,wave_steepness,wavelength_ratio,
// wave_frequency,encounter_frequency,low_encounter_frequency,quantity,component,location,x,unit,
// amplitude,phase_lag_deg,real,imag,status.
extern const char* const kCsvExportColumns;

struct CsvExportOptions {
  std::string hull;   // empty: every hull
  int precision = 0;  // significant digits of the values; 0: the shortest text that reads back exactly
};

struct CsvExportSummary {
  std::size_t conditions = 0;  // conditions written
  std::size_t failed = 0;      // committed with a failure status: no data, left out
  std::size_t pending = 0;     // not committed: left out
  std::size_t rows = 0;        // data rows (without the column line)
};

// Writes the column line and the rows; `store_path` names the store in errors. Row order:
// condition id, then quantity (motion, excitation, load, pressure), then wavelength ratio, then
// component (and cut or pressure point).
CsvExportSummary write_csv_export(const StoreReader& reader, const std::string& store_path, std::ostream& out,
                                  const CsvExportOptions& options);

}  // namespace seasweep::io
