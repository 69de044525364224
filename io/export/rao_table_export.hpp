#pragma once
// `seasweep export --format rao-table`: displacement RAO tables as text, one file per hull,
// Froude number and wave steepness, one table per heading, with the column headers OrcaFlex's
// RAO import recognises (WP, XA, XP, ..., RZP) in OrcaFlex's vessel axes (x forward, y port,
// z up); rotations in deg/m, phases as lags in degrees (docs/exports.md, "rao-table").
#include <optional>
#include <string>
#include <vector>

#include "io/store/reader.hpp"

namespace seasweep::io {

// The column line of each table (no newline).
extern const char* const kRaoTableColumns;

struct RaoTableOptions {
  std::string hull;                      // empty: every hull
  std::optional<double> wave_steepness;  // lambda/H; empty: every steepness of the store
  std::optional<double> froude_number;   // empty: every Froude number of the store
};

struct RaoTableFile {
  std::string hull;
  double froude_number = 0.0;
  double wave_steepness = 0.0;
  std::string
      file_name;  // "<hull group name>_Fn<Fn>_steepness<lambda/H>.txt", numbers in shortest round-trip form
  std::size_t tables = 0;  // headings with data
  std::string text;
};

// The files for every (hull, Froude number, steepness) of the selection that has at least one
// heading with data; `notes` gets the headings and wavelengths left out and why. A selection
// without any committed data is a StoreError naming the store.
std::vector<RaoTableFile> make_rao_tables(const StoreReader& reader, const std::string& store_path,
                                          const RaoTableOptions& options, std::vector<std::string>& notes);

}  // namespace seasweep::io
