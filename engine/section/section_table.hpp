#pragma once
// Section hydrodynamics of one hull on a frequency grid: built once, read-only afterwards, shared
// by every condition of a sweep. Interpolates in ln(encounter frequency) with cubic Hermite
// polynomials and extrapolates below the grid with the 2-D low-frequency asymptotics.
#include <Eigen/Core>
#include <complex>
#include <cstddef>
#include <memory>
#include <vector>

#include "engine/hull/geometry.hpp"
#include "engine/section/close_fit.hpp"

namespace seasweep::engine {

struct SectionTableInput {
  std::vector<HalfContour> contours;  // one per station, manual order
  std::vector<SectionKind> kinds;     // same size as contours
  std::vector<double> omegas;         // encounter-frequency grid (rad/s), strictly increasing
  double density = 1025.0;            // kg/m^3
  double gravity = 9.80665;           // m/s^2
  // irregular = lid: lid.omega_max defaults to the largest grid frequency (one lid per section for
  // all frequencies); interpolate: cells solved without lid, the bands are replaced by PCHIP.
  CloseFitOptions options;
};

// One solved (section, frequency) cell.
struct SectionCell {
  SectionSolution solution;
  std::vector<ModePotentials> offset_potentials;  // psi_k at the section's offset points
};

// Everything the strip theory reads for one section at one encounter frequency.
struct SectionState {
  double omega = 0.0;
  SectionCoefficients coefficients;                // roll about O
  Eigen::VectorXcd psi_sway, psi_heave, psi_roll;  // at hull panel midpoints
  std::vector<ModePotentials> offset_potentials;   // at the offset points
  std::complex<double> wave_sway, wave_heave, wave_roll;
};

// How a tabulated quantity behaves as omega -> 0 (docs/theory/frank-close-fit.md §9); the extrapolation below
// the grid.
enum class LowFrequencyForm {
  logarithmic,  // f0 + (f1 - f0) ln(omega/omega0) / ln(omega1/omega0): surface-piercing a33 and Re psi3
  quadratic,    // a finite limit approached linearly in K: f0 + (f1 - f0)(omega^2 - omega0^2)/(omega1^2 -
                // omega0^2)
  power1,       // f0 (omega/omega0)^n, vanishing at omega = 0
  power2,
  power4,
  power5,
};

class SectionTable {
 public:
  std::size_t section_count() const { return sections_.size(); }
  const std::vector<double>& omegas() const { return omegas_; }
  const std::vector<Panel>& panels(std::size_t section) const { return sections_.at(section).panels; }
  // The options every cell was solved with (the interpolate remedy solved as none, the lid's
  // omega_max filled in): what a later 2-D solve on the same panels must use.
  const CloseFitOptions& solve_options() const { return solve_options_; }
  // A solved cell without its panels, potentials and source strengths (panels() and at() give the
  // first two): coefficients, wave amplitudes, lid, condition numbers.
  const SectionCell& cell(std::size_t section, std::size_t frequency) const;
  // True where the interpolate remedy replaced the solve by interpolation across an irregular band.
  bool interpolated(std::size_t section, std::size_t frequency) const;

  // State at an encounter frequency 0 < omega < infinity (ModelError otherwise): inside the grid a
  // cubic Hermite interpolant in ln omega with three-point slopes. Below the grid the forms of
  // docs/theory/frank-close-fit.md §9 from the lowest grid frequencies: surface-piercing a33 and Re psi3 grow
  // like ln(1/omega); b33 ~ omega, heave wave amplitude ~ omega^2; sway and roll (and heave of a submerged
  // section) b ~ omega^5, wave amplitudes and Im psi ~ omega^4; the finite limits approached linearly in
  // omega^2. Above the grid everything is held at the last grid frequency. Thread-safe.
  SectionState at(std::size_t section, double omega) const;
  // The same into a caller's state: a state reused for the same section allocates nothing
  // (its vectors already have the section's sizes), which is the condition path's (issue #17).
  void at(std::size_t section, double omega, SectionState& out) const;
  SectionCoefficients coefficients(std::size_t section, double omega) const;

 private:
  friend class SectionTableBuilder;
  struct Section {
    std::vector<Panel> panels;
    std::size_t offsets = 0;
    std::vector<SectionCell> cells;
    std::vector<bool> interpolated;
    // Row-major: at() combines whole frequency rows, so a row is contiguous (issue #17).
    using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    Rows values;                                  // rows = frequencies, columns = packed real quantities
    Rows slopes;                                  // d/d(ln omega)
    std::vector<LowFrequencyForm> low_frequency;  // one per column
  };
  std::vector<double> omegas_;
  std::vector<double> log_omegas_;
  std::vector<Section> sections_;
  CloseFitOptions solve_options_;
};

// Describes the grid of independent (section, frequency) tasks; solve_cell is const and
// thread-safe, so a task graph may call it for every cell in parallel and hand all cells to
// assemble(). With CloseFitMethod::fast the first cell of a section builds the section's
// CloseFitSection (once, whichever thread gets there) and every frequency of the section reuses it.
class SectionTableBuilder {
 public:
  explicit SectionTableBuilder(SectionTableInput input);  // validates; throws ModelError
  std::size_t section_count() const { return input_.contours.size(); }
  std::size_t frequency_count() const { return input_.omegas.size(); }
  SectionCell solve_cell(std::size_t section, std::size_t frequency) const;
  // cells[section * frequency_count() + frequency]
  SectionTable assemble(std::vector<SectionCell> cells) const;

 private:
  SectionTableInput input_;
  CloseFitOptions solve_options_;
  struct Solvers;
  std::shared_ptr<Solvers> solvers_;
};

// Serial convenience: solves every cell in order and assembles the table.
SectionTable build_section_table(SectionTableInput input);

}  // namespace seasweep::engine
