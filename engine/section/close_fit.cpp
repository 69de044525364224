#include "engine/section/close_fit.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <tuple>

#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Half of Capytaine's deepest lid: the thin layer's own irregular frequency then lies well above
// omega_max (condition number below 30 up to omega_max; the deepest lid gave 44-99 near omega_max and a
// 9 % error in b33 of the semicircle at KR = 2.5, docs/theory/frank-close-fit.md §6).
constexpr double kLidDepthFraction = 0.5;
// Lid panels of at most five lid depths: the lid only has to suppress the interior mode. Longer
// panels leave it near-singular (Wigley I mid-ship: condition 7600 at 7 depths), finer lids move b33 of
// the semicircle at KR = 2.5 away from Ursell's value (docs/validation-section.md §1).
constexpr double kLidPanelToDepth = 5.0;
constexpr int kMaximumLidPanels = 64;

Point2 mirror(Point2 p) { return {-p.y, p.z}; }

// 1/z written out: std::complex division goes through the NaN-safe __divdc3 (3 % of a cell).
cd inverse(cd z) {
  const double scale = 1.0 / std::norm(z);
  return {z.real() * scale, -z.imag() * scale};
}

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

int lid_panel_count(const HalfContour& contour, double depth, const LidOptions& options) {
  if (options.panels > 0) return options.panels;
  const double target = kLidPanelToDepth * depth;
  const std::vector<Panel> probe = lid_panels(contour, depth, 1);
  return std::clamp(static_cast<int>(std::ceil(probe.front().length / target)), kMinimumLidPanels,
                    kMaximumLidPanels);
}

void validate_omega(double omega) {
  if (!(omega > 0.0) || std::isnan(omega))
    throw ModelError("omega", "must be > 0 rad/s, got " + std::to_string(omega));
}

void validate(double density, double gravity, const CloseFitOptions& options) {
  if (!(density > 0.0) || !std::isfinite(density))
    throw ModelError("density", "must be > 0, got " + std::to_string(density));
  if (!(gravity > 0.0) || !std::isfinite(gravity))
    throw ModelError("gravity", "must be > 0, got " + std::to_string(gravity));
  if (options.panels_per_segment < 0) throw ModelError("panels_per_segment", "must be >= 0 (0 = automatic)");
  if (options.hull_panel_target < 0) throw ModelError("hull_panel_target", "must be >= 0 (0 = default)");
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
  std::vector<WaveEnd> ends;                           // CloseFitSection: per vertex
  std::vector<SourceIntegral> row_direct, row_mirror;  // CloseFitSection: per panel
  std::vector<std::complex<double>> vertex_factor;     // CloseFitSection: e^{K zeta - i K eta} per vertex
  // CloseFitSection, per panel and sigma = -1, +1: 1/c_w and exponential_segment(c_w, l).
  std::vector<std::array<std::complex<double>, 2>> inv_c_w, segment;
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

std::vector<int> effective_panels_per_segment(const HalfContour& contour, SectionKind kind,
                                              const CloseFitOptions& options) {
  if (options.panels_per_segment > 0)
    return std::vector<int>(contour.size() > 0 ? contour.size() - 1 : 0, options.panels_per_segment);
  return panels_per_segment_for_total(
      contour, kind, options.hull_panel_target > 0 ? options.hull_panel_target : kDefaultHullPanels);
}

ModePotentials SectionSolution::potential_at(Point2 point) const {
  ModePotentials out;
  const std::size_t nh = panels.size();
  for (std::size_t j = 0; j < nh + lid.size(); ++j) {
    const Panel& panel = j < nh ? panels[j] : lid[j - nh];
    const bool exact = method == CloseFitMethod::fast;
    const cd direct = exact ? exact_panel_potential(panel, point, wavenumber)
                            : source_panel_potential(panel, point, wavenumber, rule);
    const cd mirrored = exact ? exact_panel_potential(panel, mirror(point), wavenumber)
                              : source_panel_potential(panel, mirror(point), wavenumber, rule);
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

namespace {

// The steps after the influence matrices, shared by both methods: right-hand sides, the two LU
// factorisations, potentials, coefficients and far-field amplitudes. a_sym, a_anti are n x n,
// p_sym, p_anti nh x n (n = hull + lid panels of s); the matrices are overwritten.
void finish_solution(SectionSolution& s, Eigen::MatrixXcd& a_sym, Eigen::MatrixXcd& a_anti,
                     const Eigen::MatrixXcd& p_sym, const Eigen::MatrixXcd& p_anti, double density) {
  const double omega = s.omega;
  const Eigen::Index nh = static_cast<Eigen::Index>(s.panels.size());
  const Eigen::Index n = nh + static_cast<Eigen::Index>(s.lid.size());
  const auto panel = [&](Eigen::Index j) -> const Panel& {
    return j < nh ? s.panels[static_cast<std::size_t>(j)] : s.lid[static_cast<std::size_t>(j - nh)];
  };
  // Right-hand sides: n_k on the hull, zero normal velocity on the lid (docs/theory/frank-close-fit.md §6).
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

  // docs/theory/frank-close-fit.md §5: rho int_C psi_k n_j dl = -a_jk + (i/omega) b_jk, both halves counted.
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
}

SectionSolution solve_reference(const HalfContour& contour, SectionKind kind, double omega, double density,
                                double gravity, const CloseFitOptions& options) {
  const ContourParticulars particulars = contour_particulars(contour, kind);
  SectionSolution s;
  s.omega = omega;
  s.wavenumber = omega * omega / gravity;
  s.rule = gauss_legendre(options.gauss_points);
  s.method = CloseFitMethod::reference;
  s.panels =
      hull_panels(contour, kind, effective_panels_per_segment(contour, kind, options), options.spacing);
  s.lid_depth = lid_depth_for(kind, particulars, omega, gravity, options);
  if (s.lid_depth > 0.0)
    s.lid = lid_panels(contour, s.lid_depth, lid_panel_count(contour, s.lid_depth, options.lid));

  const Eigen::Index nh = static_cast<Eigen::Index>(s.panels.size());
  const Eigen::Index n = nh + static_cast<Eigen::Index>(s.lid.size());
  const auto panel = [&](Eigen::Index j) -> const Panel& {
    return j < nh ? s.panels[static_cast<std::size_t>(j)] : s.lid[static_cast<std::size_t>(j - nh)];
  };

  // docs/theory/frank-close-fit.md §4: normal-velocity influence A (collocation at midpoints, self term 1/2)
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
  finish_solution(s, a_sym, a_anti, p_sym, p_anti, density);
  return s;
}

double sign_of(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

// w_hat = w/K = (z + zeta) + i|y - eta| of field point p and source point q, and its log (the cut
// from above: Im w_hat = +0 when y = eta; log 0 is never used).
cd w_hat_of(Point2 p, Point2 q) { return {p.z + q.z, std::abs(p.y - q.y)}; }
cd log_or_zero(cd w) { return w == 0.0 ? cd{0.0, 0.0} : std::log(w); }

}  // namespace

CloseFitSection::Field CloseFitSection::make_field(Point2 point) const {
  Field f;
  f.point = point;
  f.w_hat.reserve(vertices_.size());
  f.log_w_hat.reserve(vertices_.size());
  f.sigma.reserve(vertices_.size());
  for (const Point2& v : vertices_) {
    const cd w = w_hat_of(point, v);
    f.w_hat.push_back(w);
    f.log_w_hat.push_back(log_or_zero(w));
    f.sigma.push_back(static_cast<signed char>(sign_of(point.y - v.y)));
  }
  const std::size_t n = hull_.size() + lid_.size();
  for (std::size_t j = 0; j < n; ++j) {
    if (f.sigma[start_vertex_[j]] * f.sigma[end_vertex_[j]] >= 0) continue;
    const Panel& p = j < hull_.size() ? hull_[j] : lid_[j - hull_.size()];
    const double s = (point.y - p.start.y) / p.tangent.y;
    const Point2 c{point.y, p.start.z + s * p.tangent.z};
    const cd w = w_hat_of(point, c);
    f.crossings.push_back({static_cast<std::uint32_t>(j), w, log_or_zero(w), s, p.length - s});
  }
  return f;
}

CloseFitSection::CloseFitSection(const HalfContour& contour, SectionKind kind, double density, double gravity,
                                 const CloseFitOptions& options, std::vector<Point2> extra_points)
    : density_(density), gravity_(gravity) {
  validate(density, gravity, options);
  const ContourParticulars particulars = contour_particulars(contour, kind);
  rule_ = gauss_legendre(options.gauss_points);
  hull_ = hull_panels(contour, kind, effective_panels_per_segment(contour, kind, options), options.spacing);
  if (options.irregular == IrregularFrequencyMode::lid && kind == SectionKind::surface_piercing &&
      options.lid.depth <= 0.0 && options.lid.omega_max <= 0.0) {
    throw ModelError("lid.omega_max",
                     "a section solver for all frequencies needs lid.omega_max > 0 or lid.depth > 0");
  }
  lid_depth_ = lid_depth_for(kind, particulars, options.lid.omega_max > 0.0 ? options.lid.omega_max : 1.0,
                             gravity, options);
  if (lid_depth_ > 0.0)
    lid_ = lid_panels(contour, lid_depth_, lid_panel_count(contour, lid_depth_, options.lid));

  const std::size_t nh = hull_.size();
  const std::size_t n = nh + lid_.size();
  const auto panel = [&](std::size_t j) -> const Panel& { return j < nh ? hull_[j] : lid_[j - nh]; };
  // Vertices shared by consecutive panels are evaluated once per field point.
  for (std::size_t j = 0; j < n; ++j) {
    const Panel& p = panel(j);
    if (vertices_.empty() || vertices_.back().y != p.start.y || vertices_.back().z != p.start.z)
      vertices_.push_back(p.start);
    start_vertex_.push_back(static_cast<std::uint32_t>(vertices_.size() - 1));
    vertices_.push_back(p.end);
    end_vertex_.push_back(static_cast<std::uint32_t>(vertices_.size() - 1));
  }
  for (std::size_t i = 0; i < n; ++i) {
    direct_.push_back(make_field(panel(i).mid));
    mirrored_.push_back(make_field(mirror(panel(i).mid)));
  }
  for (const Point2& x : extra_points) {
    extra_.push_back(make_field(x));
    extra_mirrored_.push_back(make_field(mirror(x)));
  }

  // Rankine part ln r1 - ln r3 of every panel pair (docs/theory/frank-close-fit.md §4), the same for all
  // frequencies.
  const Eigen::Index ni = static_cast<Eigen::Index>(n);
  rankine_a_sym_.resize(ni, ni), rankine_a_anti_.resize(ni, ni);
  rankine_p_sym_.resize(static_cast<Eigen::Index>(nh), ni),
      rankine_p_anti_.resize(static_cast<Eigen::Index>(nh), ni);
  const auto rankine = [](const Panel& source, Point2 p, bool self) {
    const LogIntegral direct = log_segment_integral(source, p, self);
    const LogIntegral image = log_segment_integral(source, {p.y, -p.z});
    return LogIntegral{direct.value - image.value, direct.dy - image.dy, direct.dz + image.dz};
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Panel& field = panel(i);
    const Point2 mn{-field.normal.y, field.normal.z};
    for (std::size_t j = 0; j < n; ++j) {
      const LogIntegral d = rankine(panel(j), field.mid, i == j);
      const LogIntegral m = rankine(panel(j), mirror(field.mid), false);
      const double d1 = field.normal.y * d.dy + field.normal.z * d.dz;
      const double d2 = mn.y * m.dy + mn.z * m.dz;
      const double diagonal = i == j ? 0.5 : 0.0;
      const Eigen::Index r = static_cast<Eigen::Index>(i), c = static_cast<Eigen::Index>(j);
      rankine_a_sym_(r, c) = diagonal + (d1 + d2) / kTwoPi;
      rankine_a_anti_(r, c) = diagonal + (d1 - d2) / kTwoPi;
      if (i < nh) {
        rankine_p_sym_(r, c) = (d.value + m.value) / kTwoPi;
        rankine_p_anti_(r, c) = (d.value - m.value) / kTwoPi;
      }
    }
  }
  const Eigen::Index nx = static_cast<Eigen::Index>(extra_points.size());
  rankine_x_sym_.resize(nx, ni), rankine_x_anti_.resize(nx, ni);
  for (Eigen::Index x = 0; x < nx; ++x) {
    const Point2 point = extra_points[static_cast<std::size_t>(x)];
    for (std::size_t j = 0; j < n; ++j) {
      const double d = rankine(panel(j), point, false).value;
      const double m = rankine(panel(j), mirror(point), false).value;
      rankine_x_sym_(x, static_cast<Eigen::Index>(j)) = (d + m) / kTwoPi;
      rankine_x_anti_(x, static_cast<Eigen::Index>(j)) = (d - m) / kTwoPi;
    }
  }
}

void CloseFitSection::wave_row(const Field& field, double k, bool value_only,
                               std::vector<SourceIntegral>& out) const {
  Workspace& ws = workspace();
  const std::size_t nh = hull_.size();
  const std::size_t n = nh + lid_.size();
  const double log_k = std::log(k);
  // e^w = e^{K(z + zeta)} e^{i sigma K (y - eta)}: a field factor times the vertex factor.
  const cd field_factor = std::exp(k * cd{field.point.z, field.point.y});
  std::vector<WaveEnd>& ends = ws.ends;
  ends.resize(vertices_.size());
  for (std::size_t v = 0; v < vertices_.size(); ++v) {
    const cd e = field_factor * ws.vertex_factor[v];  // sigma < 0: the conjugate phase
    ends[v] = wave_end(k, log_k, field.w_hat[v], field.log_w_hat[v], field.sigma[v] >= 0 ? e : std::conj(e));
  }
  out.assign(n, SourceIntegral{});
  std::size_t next_crossing = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const Panel& p = j < nh ? hull_[j] : lid_[j - nh];
    const WaveEnd& ea = ends[start_vertex_[j]];
    const WaveEnd& eb = ends[end_vertex_[j]];
    const double sa = field.sigma[start_vertex_[j]];
    const double sb = field.sigma[end_vertex_[j]];
    if (next_crossing < field.crossings.size() && field.crossings[next_crossing].panel == j) {
      const Crossing& c = field.crossings[next_crossing++];
      const WaveEnd ec = wave_end(k, log_k, c.w_hat, c.log_w_hat, std::exp(k * c.w_hat));
      for (const auto& [e0, e1, sigma, length] :
           {std::tuple{&ea, &ec, sa, c.length0}, std::tuple{&ec, &eb, sb, c.length1}}) {
        if (length <= 0.0) continue;
        const cd c_w = k * cd{p.tangent.z, -sigma * p.tangent.y};
        add_wave_piece(out[j], *e0, *e1, inverse(c_w), exponential_segment(c_w, length), sigma, k,
                       value_only);
      }
      continue;
    }
    const double sigma = sa != 0.0 ? sa : sb;
    if (sigma == 0.0) {  // a vertical panel below the field point: X = 0 along it
      const cd c_w = k * cd{p.tangent.z, 0.0};
      add_wave_piece(out[j], ea, eb, inverse(c_w), exponential_segment(c_w, p.length), sigma, k, value_only);
      continue;
    }
    const std::size_t side = sigma > 0.0 ? 1 : 0;
    add_wave_piece(out[j], ea, eb, ws.inv_c_w[j][side], ws.segment[j][side], sigma, k, value_only);
  }
}

SectionSolution CloseFitSection::solve(double omega, std::vector<ModePotentials>* extra_potentials) const {
  validate_omega(omega);
  SectionSolution s;
  s.omega = omega;
  s.wavenumber = omega * omega / gravity_;
  s.rule = rule_;
  s.method = CloseFitMethod::fast;
  s.panels = hull_;
  const bool limit = !std::isfinite(omega);
  if (!limit) {  // the high-frequency limit has no lid (solve_section: no irregular frequency at infinity)
    s.lid = lid_;
    s.lid_depth = lid_depth_;
  }
  const double k = s.wavenumber;
  const Eigen::Index nh = static_cast<Eigen::Index>(hull_.size());
  const Eigen::Index n = nh + static_cast<Eigen::Index>(s.lid.size());
  Workspace& ws = workspace();
  Eigen::MatrixXcd& a_sym = ws.a_sym;
  Eigen::MatrixXcd& a_anti = ws.a_anti;
  Eigen::MatrixXcd& p_sym = ws.p_sym;
  Eigen::MatrixXcd& p_anti = ws.p_anti;
  a_sym = rankine_a_sym_.topLeftCorner(n, n).cast<cd>();
  a_anti = rankine_a_anti_.topLeftCorner(n, n).cast<cd>();
  p_sym = rankine_p_sym_.leftCols(n).cast<cd>();
  p_anti = rankine_p_anti_.leftCols(n).cast<cd>();
  if (!limit) {
    ws.vertex_factor.resize(vertices_.size());
    for (std::size_t v = 0; v < vertices_.size(); ++v)
      ws.vertex_factor[v] = std::exp(k * cd{vertices_[v].z, -vertices_[v].y});
    ws.inv_c_w.resize(static_cast<std::size_t>(n));
    ws.segment.resize(static_cast<std::size_t>(n));
    for (std::size_t j = 0; j < static_cast<std::size_t>(n); ++j) {
      const Panel& p = j < hull_.size() ? hull_[j] : lid_[j - hull_.size()];
      for (const double sigma : {-1.0, 1.0}) {
        const cd c_w = k * cd{p.tangent.z, -sigma * p.tangent.y};
        ws.inv_c_w[j][sigma > 0.0 ? 1 : 0] = inverse(c_w);
        ws.segment[j][sigma > 0.0 ? 1 : 0] = exponential_segment(c_w, p.length);
      }
    }
    std::vector<SourceIntegral>& direct = ws.row_direct;
    std::vector<SourceIntegral>& mirrored = ws.row_mirror;
    for (Eigen::Index i = 0; i < n; ++i) {
      const std::size_t row = static_cast<std::size_t>(i);
      const Panel& field = i < nh ? hull_[row] : lid_[row - hull_.size()];
      wave_row(direct_[row], k, false, direct);
      wave_row(mirrored_[row], k, false, mirrored);
      for (Eigen::Index j = 0; j < n; ++j) {
        const SourceIntegral& d = direct[static_cast<std::size_t>(j)];
        const SourceIntegral& m = mirrored[static_cast<std::size_t>(j)];
        const cd d1 = field.normal.y * d.dy + field.normal.z * d.dz;
        const cd d2 = -field.normal.y * m.dy + field.normal.z * m.dz;
        a_sym(i, j) += (d1 + d2) / kTwoPi;
        a_anti(i, j) += (d1 - d2) / kTwoPi;
        if (i < nh) {
          p_sym(i, j) += (d.value + m.value) / kTwoPi;
          p_anti(i, j) += (d.value - m.value) / kTwoPi;
        }
      }
    }
  }
  finish_solution(s, a_sym, a_anti, p_sym, p_anti, density_);
  if (extra_potentials != nullptr) {
    extra_potentials->assign(extra_.size(), ModePotentials{});
    std::vector<SourceIntegral>& direct = ws.row_direct;
    std::vector<SourceIntegral>& mirrored = ws.row_mirror;
    for (std::size_t x = 0; x < extra_.size(); ++x) {
      const Eigen::Index r = static_cast<Eigen::Index>(x);
      if (!limit) {
        wave_row(extra_[x], k, true, direct);
        wave_row(extra_mirrored_[x], k, true, mirrored);
      }
      ModePotentials& out = (*extra_potentials)[x];
      for (Eigen::Index j = 0; j < n; ++j) {
        cd plus = rankine_x_sym_(r, j), minus = rankine_x_anti_(r, j);
        if (!limit) {
          const std::size_t jj = static_cast<std::size_t>(j);
          plus += (direct[jj].value + mirrored[jj].value) / kTwoPi;
          minus += (direct[jj].value - mirrored[jj].value) / kTwoPi;
        }
        out.heave += s.sigma_heave[j] * plus;
        out.sway += s.sigma_sway[j] * minus;
        out.roll += s.sigma_roll[j] * minus;
      }
    }
  }
  return s;
}

SectionSolution solve_section(const HalfContour& contour, SectionKind kind, double omega, double density,
                              double gravity, const CloseFitOptions& options) {
  validate_omega(omega);
  validate(density, gravity, options);
  if (options.method == CloseFitMethod::reference)
    return solve_reference(contour, kind, omega, density, gravity, options);
  CloseFitOptions fixed = options;
  if (fixed.lid.depth <= 0.0 && fixed.lid.omega_max <= 0.0) {
    // The lid of this one solve serves omega itself; none at the high-frequency limit.
    if (std::isfinite(omega)) {
      fixed.lid.omega_max = omega;
    } else if (fixed.irregular == IrregularFrequencyMode::lid) {
      fixed.irregular = IrregularFrequencyMode::none;
    }
  }
  return CloseFitSection(contour, kind, density, gravity, fixed).solve(omega);
}

}  // namespace seasweep::engine
