#pragma once
// Frank close-fit solver for the 2-D radiation problems of one section: heave (symmetric), sway
// and roll (antisymmetric, one factorisation, two right-hand sides) (docs/theory/frank-close-fit.md §4-§6).
#include <Eigen/Core>
#include <array>
#include <complex>
#include <cstdint>
#include <vector>

#include "engine/hull/geometry.hpp"
#include "engine/section/green_function.hpp"
#include "engine/section/irregular_frequency.hpp"
#include "engine/section/panel_geometry.hpp"
#include "engine/section/section_coefficients.hpp"

namespace seasweep::engine {

// With panels_per_segment = 0 the hull gets hull_panel_target panels per half section
// (kDefaultHullPanels if 0): an equal share per offset segment, at least one, the remainder by
// segment length (panels_per_segment_for_total). Chosen from the convergence study in
// docs/validation-section.md §1.
inline constexpr int kDefaultHullPanels = 48;

struct LidOptions {
  // Highest frequency the lid must serve (rad/s); <= 0 means the frequency of the solve itself.
  double omega_max = 0.0;
  // Lid depth below the waterline (m); > 0 fixes it, 0 uses half of
  // automatic_lid_depth(2b, omega_max, g), capped at max_depth_fraction * draft.
  double depth = 0.0;
  double max_depth_fraction = 0.25;
  // Number of lid panels; 0: panels of at most five lid depths, between kMinimumLidPanels and
  // 64 (docs/validation-section.md §1: fewer, longer lid panels disturb the hull solution less).
  int panels = 0;
};
inline constexpr int kMinimumLidPanels = 2;

// How the panel integrals of the wave term are evaluated. Both solve the same discrete equations.
enum class CloseFitMethod {
  reference,  // Gauss-Legendre on sub-panels, everything recomputed per frequency (the first solver)
  fast,       // Frank's closed form, Rankine parts once per section (CloseFitSection)
};

struct CloseFitOptions {
  CloseFitMethod method = CloseFitMethod::fast;
  int panels_per_segment = 0;  // > 0: this many on every offset segment
  int hull_panel_target = 0;   // panels_per_segment = 0: panels per half section (0: default)
  PanelSpacing spacing = PanelSpacing::cosine;  // docs/validation-section.md: halves the error at 48 panels
  // lid: interior lid; none and interpolate: no lid (interpolate is applied by the SectionTable).
  IrregularFrequencyMode irregular = IrregularFrequencyMode::lid;
  LidOptions lid;
  int gauss_points = 4;  // per sub-panel for the bounded wave remainder (docs/theory/frank-close-fit.md §4)
};

// Panels per offset segment that `options` gives for `contour` (0 for dropped segments).
std::vector<int> effective_panels_per_segment(const HalfContour& contour, SectionKind kind,
                                              const CloseFitOptions& options);

// Radiation potentials per unit velocity at one point, modes 2 (sway), 3 (heave), 4 (roll about O).
struct ModePotentials {
  std::complex<double> sway;
  std::complex<double> heave;
  std::complex<double> roll;
};

struct SectionSolution {
  double omega = 0.0;                // encounter frequency (rad/s); +infinity for the high-frequency limit
  double wavenumber = 0.0;           // K = omega^2/g (rad/m)
  SectionCoefficients coefficients;  // roll about O

  std::vector<Panel> panels;  // starboard hull panels (the port half is the mirror image)
  std::vector<Panel> lid;     // interior lid panels, empty without a lid
  double lid_depth = 0.0;     // m; 0 without a lid
  // psi_k at the hull panel midpoints (per unit velocity, docs/theory/frank-close-fit.md §5); port values are
  // psi_k(M m) = eps psi_k(m), eps = +1 heave, -1 sway and roll.
  Eigen::VectorXcd psi_sway, psi_heave, psi_roll;
  // Source strengths on hull panels followed by lid panels.
  Eigen::VectorXcd sigma_sway, sigma_heave, sigma_roll;
  // Complex radiated wave amplitude at y -> +infinity per unit motion amplitude, (omega^2/g) Q_k.
  std::complex<double> wave_sway, wave_heave, wave_roll;
  // Estimated 1-norm condition numbers of the symmetric and antisymmetric systems (Eigen rcond).
  double condition_symmetric = 1.0;
  double condition_antisymmetric = 1.0;
  GaussRule rule;
  CloseFitMethod method = CloseFitMethod::reference;  // the panel integrals potential_at uses

  double condition() const {
    return condition_symmetric > condition_antisymmetric ? condition_symmetric : condition_antisymmetric;
  }
  double wave_ratio_heave() const { return std::abs(wave_heave); }
  double wave_ratio_sway() const { return std::abs(wave_sway); }
  // Potentials per unit velocity at any point in the fluid or on the contour, from the source
  // strengths (used for pressures at offset points). Thread-safe.
  ModePotentials potential_at(Point2 point) const;
};

// One section's solver: the panels, the lid, the Rankine (ln r1 - ln r3) influence of every panel
// pair and the frequency-independent geometry of the wave term, computed once; solve() then costs
// the wave term in Frank's closed form and two LU factorisations (docs/theory/frank-close-fit.md §8).
// The lid is fixed by options.lid (depth, or omega_max > 0). `extra_points` are points (in the
// fluid or on the contour, e.g. the offsets) where solve() also returns the potentials.
class CloseFitSection {
 public:
  // Throws ModelError for an invalid contour or options, or a lid without depth and omega_max.
  CloseFitSection(const HalfContour& contour, SectionKind kind, double density, double gravity,
                  const CloseFitOptions& options, std::vector<Point2> extra_points = {});
  // Same results as solve_section(contour, kind, omega, ...) with method = fast; omega > 0 or
  // +infinity. extra_potentials (if given) receives psi_k at the extra points. Thread-safe.
  SectionSolution solve(double omega, std::vector<ModePotentials>* extra_potentials = nullptr) const;
  const std::vector<Panel>& panels() const { return hull_; }

 private:
  struct Crossing {  // a panel split where it crosses the vertical through a field point
    std::uint32_t panel;
    std::complex<double> w_hat, log_w_hat;
    double length0, length1;  // start -> crossing, crossing -> end
  };
  struct Field {  // a field point: row midpoint, its mirror image, or an extra point
    Point2 point;
    std::vector<std::complex<double>> w_hat, log_w_hat;  // per vertex
    std::vector<signed char> sigma;                      // sgn(y - eta) per vertex
    std::vector<Crossing> crossings;
  };
  Field make_field(Point2 point) const;
  void wave_row(const Field& field, double k, bool value_only, std::vector<SourceIntegral>& out) const;

  double density_, gravity_;
  std::vector<Panel> hull_, lid_;
  double lid_depth_ = 0.0;
  std::vector<Point2> vertices_;
  std::vector<std::uint32_t> start_vertex_, end_vertex_;  // per panel, hull then lid
  std::vector<Field> direct_, mirrored_, extra_, extra_mirrored_;
  // Rankine parts divided by 2 pi: normal-velocity (n x n, with the self term 1/2) and potential
  // (hull rows x n, extra points x n), symmetric (eps = +1) and antisymmetric (eps = -1).
  Eigen::MatrixXd rankine_a_sym_, rankine_a_anti_, rankine_p_sym_, rankine_p_anti_;
  Eigen::MatrixXd rankine_x_sym_, rankine_x_anti_;
  GaussRule rule_;
};

// Solves the three radiation problems of one section at encounter frequency omega (rad/s).
// omega must be > 0 (finite) or +infinity (high-frequency limit, G = ln r1 - ln r3, b = 0).
// As omega -> 0 the results stay finite: a22, a44 tend to their rigid-wall values, a33 grows like
// ln(1/omega) (the physical heave limit), the damping tends to zero. omega = 0 throws ModelError.
// Throws ModelError for an invalid contour or options. Thread-safe. options.method selects the
// integrals; fast builds a CloseFitSection for this one frequency.
SectionSolution solve_section(const HalfContour& contour, SectionKind kind, double omega, double density,
                              double gravity, const CloseFitOptions& options = {});

}  // namespace seasweep::engine
