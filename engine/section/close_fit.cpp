#include "engine/section/close_fit.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Half of Capytaine's deepest lid: the thin layer's own irregular frequency then lies well above
// omega_max (condition number below 30 up to omega_max; the deepest lid gave 44-99 near omega_max and a
// 9 % error in b33 of the semicircle at KR = 2.5, docs/theory/frank-close-fit.md §6).
constexpr double kLidDepthFraction = 0.5;
// Lid panels of about twice the mean hull panel and at most twice the lid depth (the lid only has
// to suppress the interior mode; finer lids change a33, b33 by < 0.1 %).
constexpr double kLidPanelToHullPanel = 2.0;
constexpr double kLidPanelToDepth = 2.0;
constexpr int kMaximumLidPanels = 64;

Point2 mirror(Point2 p) { return {-p.y, p.z}; }

double roll_normal(const Panel& p) {
  return p.mid.y * p.normal.z - p.mid.z * p.normal.y;
}  // n4 = y n3 - z n2

// Lid depth for this solve, 0 when no lid is used.
double lid_depth_for(SectionKind kind, const ContourParticulars& particulars, double omega, double gravity,
                     const CloseFitOptions& options) {
  if (options.irregular != IrregularFrequencyMode::lid || kind != SectionKind::surface_piercing ||
      !std::isfinite(omega)) {
    return 0.0;
  }
  double depth = options.lid.depth;
  if (depth <= 0.0) {
    const double omega_max = options.lid.omega_max > 0.0 ? options.lid.omega_max : omega;
    const double deepest = automatic_lid_depth(2.0 * particulars.waterline_half_beam, omega_max, gravity);
    if (!std::isfinite(deepest)) return 0.0;  // no irregular frequency below omega_max: no lid
    depth = std::min(kLidDepthFraction * deepest, options.lid.max_depth_fraction * particulars.draft);
  }
  return depth;
}

int lid_panel_count(const std::vector<Panel>& hull, const HalfContour& contour, double depth,
                    const LidOptions& options) {
  if (options.panels > 0) return options.panels;
  double mean = 0.0;
  for (const Panel& p : hull) mean += p.length;
  mean /= static_cast<double>(hull.size());
  const double target = std::min(kLidPanelToHullPanel * mean, kLidPanelToDepth * depth);
  const std::vector<Panel> probe = lid_panels(contour, depth, 1);
  return std::clamp(static_cast<int>(std::ceil(probe.front().length / target)), kMinimumLidPanels,
                    kMaximumLidPanels);
}

void validate(double omega, double density, double gravity, const CloseFitOptions& options) {
  if (!(omega > 0.0) || std::isnan(omega))
    throw ModelError("omega", "must be > 0 rad/s, got " + std::to_string(omega));
  if (!(density > 0.0) || !std::isfinite(density))
    throw ModelError("density", "must be > 0, got " + std::to_string(density));
  if (!(gravity > 0.0) || !std::isfinite(gravity))
    throw ModelError("gravity", "must be > 0, got " + std::to_string(gravity));
  if (options.panels_per_segment < 0) throw ModelError("panels_per_segment", "must be >= 0 (0 = automatic)");
  if (options.gauss_points < 1 || options.gauss_points > 16)
    throw ModelError("gauss_points", "must be in 1..16");
  if (!(options.lid.max_depth_fraction > 0.0 && options.lid.max_depth_fraction < 1.0)) {
    throw ModelError("lid.max_depth_fraction", "must lie in (0, 1)");
  }
}

// Per-thread matrices reused across solves: a fresh 100 kB allocation per matrix and solve goes
// through mmap and page faults, which cost a third of the solve time (measured with time -v).
struct Workspace {
  Eigen::MatrixXcd a_sym, a_anti, p_sym, p_anti;
};

Workspace& workspace() {
  thread_local Workspace w;
  return w;
}

template <typename Lu>
double condition_estimate(const Lu& lu) {
  const double rcond = lu.rcond();
  return rcond > 0.0 ? 1.0 / rcond : std::numeric_limits<double>::infinity();
}

}  // namespace

int effective_panels_per_segment(const HalfContour& contour, const CloseFitOptions& options) {
  if (options.panels_per_segment > 0) return options.panels_per_segment;
  const int segments = std::max(1, static_cast<int>(contour.size()) - 1);
  return std::max(1, (kDefaultMinimumPanels + segments - 1) / segments);
}

ModePotentials SectionSolution::potential_at(Point2 point) const {
  ModePotentials out;
  const std::size_t nh = panels.size();
  for (std::size_t j = 0; j < nh + lid.size(); ++j) {
    const Panel& panel = j < nh ? panels[j] : lid[j - nh];
    const cd direct = source_panel_potential(panel, point, wavenumber, rule);
    const cd mirrored = source_panel_potential(panel, mirror(point), wavenumber, rule);
    const Eigen::Index jj = static_cast<Eigen::Index>(j);
    out.heave += sigma_heave[jj] * (direct + mirrored);
    out.sway += sigma_sway[jj] * (direct - mirrored);
    out.roll += sigma_roll[jj] * (direct - mirrored);
  }
  out.heave /= kTwoPi;
  out.sway /= kTwoPi;
  out.roll /= kTwoPi;
  return out;
}

SectionSolution solve_section(const HalfContour& contour, SectionKind kind, double omega, double density,
                              double gravity, const CloseFitOptions& options) {
  validate(omega, density, gravity, options);
  const ContourParticulars particulars = contour_particulars(contour, kind);
  SectionSolution s;
  s.omega = omega;
  s.wavenumber = omega * omega / gravity;
  s.rule = gauss_legendre(options.gauss_points);
  s.panels = hull_panels(contour, kind, effective_panels_per_segment(contour, options), options.spacing);
  s.lid_depth = lid_depth_for(kind, particulars, omega, gravity, options);
  if (s.lid_depth > 0.0)
    s.lid = lid_panels(contour, s.lid_depth, lid_panel_count(s.panels, contour, s.lid_depth, options.lid));

  const Eigen::Index nh = static_cast<Eigen::Index>(s.panels.size());
  const Eigen::Index n = nh + static_cast<Eigen::Index>(s.lid.size());
  const auto panel = [&](Eigen::Index j) -> const Panel& {
    return j < nh ? s.panels[static_cast<std::size_t>(j)] : s.lid[static_cast<std::size_t>(j - nh)];
  };

  // frank-close-fit.md §4: normal-velocity influence A (collocation at midpoints, self term 1/2)
  // and potential influence P for the symmetric (eps = +1) and antisymmetric (eps = -1) systems.
  Workspace& ws = workspace();
  Eigen::MatrixXcd& a_sym = ws.a_sym;
  Eigen::MatrixXcd& a_anti = ws.a_anti;
  Eigen::MatrixXcd& p_sym = ws.p_sym;
  Eigen::MatrixXcd& p_anti = ws.p_anti;
  a_sym.resize(n, n), a_anti.resize(n, n), p_sym.resize(nh, n), p_anti.resize(nh, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Panel& field = panel(i);
    const Point2 m = field.mid;
    const Point2 mm = mirror(m);
    const Point2 mn{-field.normal.y, field.normal.z};
    for (Eigen::Index j = 0; j < n; ++j) {
      const Panel& source = panel(j);
      const SourceIntegral direct = source_panel_integral(source, m, s.wavenumber, s.rule, i == j);
      const SourceIntegral mirrored = source_panel_integral(source, mm, s.wavenumber, s.rule);
      const cd d1 = field.normal.y * direct.dy + field.normal.z * direct.dz;
      const cd d2 = mn.y * mirrored.dy + mn.z * mirrored.dz;
      const double diagonal = i == j ? 0.5 : 0.0;
      a_sym(i, j) = diagonal + (d1 + d2) / kTwoPi;
      a_anti(i, j) = diagonal + (d1 - d2) / kTwoPi;
      if (i < nh) {
        p_sym(i, j) = (direct.value + mirrored.value) / kTwoPi;
        p_anti(i, j) = (direct.value - mirrored.value) / kTwoPi;
      }
    }
  }

  // Right-hand sides: n_k on the hull, zero normal velocity on the lid (frank-close-fit.md §6).
  Eigen::VectorXcd rhs_heave = Eigen::VectorXcd::Zero(n);
  Eigen::MatrixXcd rhs_anti = Eigen::MatrixXcd::Zero(n, 2);
  for (Eigen::Index i = 0; i < nh; ++i) {
    const Panel& p = s.panels[static_cast<std::size_t>(i)];
    rhs_heave[i] = p.normal.z;
    rhs_anti(i, 0) = p.normal.y;
    rhs_anti(i, 1) = roll_normal(p);
  }
  // In-place factorisations (A is not needed afterwards).
  const Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXcd>> lu_sym(a_sym);
  const Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXcd>> lu_anti(a_anti);
  s.condition_symmetric = condition_estimate(lu_sym);
  s.condition_antisymmetric = condition_estimate(lu_anti);
  s.sigma_heave = lu_sym.solve(rhs_heave);
  const Eigen::MatrixXcd sigma_anti = lu_anti.solve(rhs_anti);
  s.sigma_sway = sigma_anti.col(0);
  s.sigma_roll = sigma_anti.col(1);
  s.psi_heave = p_sym * s.sigma_heave;
  s.psi_sway = p_anti * s.sigma_sway;
  s.psi_roll = p_anti * s.sigma_roll;
  for (const Eigen::VectorXcd* v : {&s.psi_heave, &s.psi_sway, &s.psi_roll}) {
    if (!v->allFinite())
      throw NumericalError("close-fit solve produced non-finite potentials at omega = " +
                           std::to_string(omega));
  }

  // frank-close-fit.md §5: rho int_C psi_k n_j dl = -a_jk + (i/omega) b_jk, both halves counted.
  cd i33 = 0.0, i22 = 0.0, i44 = 0.0, i24 = 0.0, i42 = 0.0;
  for (Eigen::Index i = 0; i < nh; ++i) {
    const Panel& p = s.panels[static_cast<std::size_t>(i)];
    const double w = 2.0 * p.length;
    const double n4 = roll_normal(p);
    i33 += w * s.psi_heave[i] * p.normal.z;
    i22 += w * s.psi_sway[i] * p.normal.y;
    i44 += w * s.psi_roll[i] * n4;
    i24 += w * s.psi_roll[i] * p.normal.y;
    i42 += w * s.psi_sway[i] * n4;
  }
  const bool limit = !std::isfinite(omega);
  const auto added = [&](cd v) { return -density * v.real(); };
  const auto damping = [&](cd v) { return limit ? 0.0 : density * omega * v.imag(); };
  SectionCoefficients& c = s.coefficients;
  c.a22 = added(i22), c.a33 = added(i33), c.a44 = added(i44), c.a24 = added(i24), c.a42 = added(i42);
  c.b22 = damping(i22), c.b33 = damping(i33), c.b44 = damping(i44), c.b24 = damping(i24),
  c.b42 = damping(i42);

  // Far-field amplitudes Q_k = i sum_j sigma_j int e^{K zeta}(e^{i K eta} + eps e^{-i K eta}) ds.
  if (!limit) {
    cd q_heave = 0.0, q_sway = 0.0, q_roll = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      const cd plus = far_field_integral(panel(j), s.wavenumber, 1.0);
      const cd minus = far_field_integral(panel(j), s.wavenumber, -1.0);
      q_heave += s.sigma_heave[j] * (plus + minus);
      q_sway += s.sigma_sway[j] * (plus - minus);
      q_roll += s.sigma_roll[j] * (plus - minus);
    }
    const cd factor = cd{0.0, 1.0} * s.wavenumber;  // i * omega^2/g
    s.wave_heave = factor * q_heave;
    s.wave_sway = factor * q_sway;
    s.wave_roll = factor * q_roll;
  }
  return s;
}

}  // namespace seasweep::engine
