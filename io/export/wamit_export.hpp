#pragma once
// `seasweep export --format wamit`: the zero-speed results of a hull as WAMIT numeric output
// files (WAMIT v7 manual, chapter 5), which HydroDyn, BEMRosetta, OrcaFlex and WEC-Sim tools read:
//   .1   PER I J Abar(I,J) Bbar(I,J)              added mass and potential damping
//   .3   PER BETA I Mod Pha Re Im                 wave exciting force (diffraction + Froude-Krylov)
//   .4   PER BETA I Mod Pha Re Im                 motions (RAOs)
//   .hst I J Cbar(I,J)                            hydrostatic and gravitational restoring
// No header lines; WAMIT's axes (x forward, y port, z up) and wave heading; phases are leads in
// degrees relative to the incident wave elevation at the origin; nondimensional with ULEN = 1 m:
// Abar = A/rho, Bbar = B/(rho omega), Xbar = X/(rho g A), Cbar = C/(rho g), RAOs per A (rotations
// per A/ULEN). Rows by descending period, then ascending heading, then mode. Strip theory has no
// zero- or infinite-frequency added mass, so the PER = -1 and PER = 0 rows are not written. The
// derivation of the conversion is in docs/exports.md ("wamit").
#include <optional>
#include <string>
#include <vector>

#include "io/store/reader.hpp"

namespace seasweep::io {

struct WamitExportOptions {
  std::string hull;  // empty: every hull
  // lambda/H of the conditions exported (the roll RAOs depend on it through the viscous roll
  // damping); empty: the first steepness of the store with data at Fn = 0.
  std::optional<double> wave_steepness;
};

// The four files of one hull, as text.
struct WamitFileSet {
  std::string hull;
  std::string stem;             // group_name(hull): the file stem
  double water_density = 0.0;   // kg m-3, the normalisation's rho
  double gravity = 0.0;         // m s-2
  double origin_from_fp = 0.0;  // m: WAMIT's origin is SeaSweep's (waterline, below the CG)
  double wave_steepness = 0.0;  // lambda/H of the conditions exported
  std::size_t periods = 0, headings = 0;
  std::string added_mass_damping;  // .1
  std::string excitation;          // .3
  std::string motions;             // .4
  std::string restoring;           // .hst
};

// The file sets of the selected hulls. A store without coefficients, without a Froude number 0,
// or without committed data at Fn = 0 is a StoreError naming the store and what is missing;
// `notes` gets the headings and wavelengths left out and why.
std::vector<WamitFileSet> make_wamit_files(const StoreReader& reader, const std::string& store_path,
                                           const WamitExportOptions& options,
                                           std::vector<std::string>& notes);

}  // namespace seasweep::io
