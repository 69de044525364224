#include "engine/section/section_table.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <string>

#include "engine/errors.hpp"
#include "engine/section/irregular_frequency.hpp"
#include "engine/section/pchip.hpp"

namespace seasweep::engine {
namespace {

// Packed column layout of one section's interpolation table: 10 coefficients, 3 complex wave
// amplitudes, then the complex potentials per mode at the panels and at the offsets.
constexpr Eigen::Index kCoefficientColumns = 10;
constexpr Eigen::Index kWaveColumns = 6;

Eigen::Index column_count(std::size_t panels, std::size_t offsets) {
  return kCoefficientColumns + kWaveColumns + 6 * static_cast<Eigen::Index>(panels + offsets);
}

// Which symmetry a column belongs to: true = heave (symmetric problem).
std::vector<bool> symmetric_columns(std::size_t panels, std::size_t offsets) {
  std::vector<bool> out(static_cast<std::size_t>(column_count(panels, offsets)), false);
  out[1] = out[6] = true;    // a33, b33
  out[12] = out[13] = true;  // wave_heave
  const std::size_t np = panels, no = offsets;
  const std::size_t base = kCoefficientColumns + kWaveColumns;
  for (std::size_t i = 0; i < np; ++i) out[base + 2 * np + 2 * i] = out[base + 2 * np + 2 * i + 1] = true;
  const std::size_t obase = base + 6 * np;
  for (std::size_t i = 0; i < no; ++i) out[obase + 6 * i + 2] = out[obase + 6 * i + 3] = true;
  return out;
}

Eigen::RowVectorXd pack(const SectionCell& cell, Eigen::Index columns) {
  Eigen::RowVectorXd row(columns);
  const SectionSolution& s = cell.solution;
  const SectionCoefficients& c = s.coefficients;
  const double coefficients[kCoefficientColumns] = {c.a22, c.a33, c.a44, c.a24, c.a42,
                                                    c.b22, c.b33, c.b44, c.b24, c.b42};
  Eigen::Index k = 0;
  for (double v : coefficients) row[k++] = v;
  for (std::complex<double> v : {s.wave_sway, s.wave_heave, s.wave_roll})
    row[k++] = v.real(), row[k++] = v.imag();
  for (const Eigen::VectorXcd* psi : {&s.psi_sway, &s.psi_heave, &s.psi_roll}) {
    for (Eigen::Index i = 0; i < psi->size(); ++i) row[k++] = (*psi)[i].real(), row[k++] = (*psi)[i].imag();
  }
  for (const ModePotentials& p : cell.offset_potentials) {
    for (std::complex<double> v : {p.sway, p.heave, p.roll}) row[k++] = v.real(), row[k++] = v.imag();
  }
  return row;
}

// Fills out from fill(first, n, dst), which writes the interpolated packed columns [first, first + n)
// to dst: straight into out's own storage, so no row and no vector is built per call (issue #17).
template <class Fill>
void unpack_into(const Fill& fill, double omega, std::size_t panels, std::size_t offsets, SectionState& out) {
  out.omega = omega;
  double head[kCoefficientColumns + kWaveColumns];
  fill(0, kCoefficientColumns + kWaveColumns, head);
  Eigen::Index k = 0;
  SectionCoefficients& c = out.coefficients;
  for (double* v : {&c.a22, &c.a33, &c.a44, &c.a24, &c.a42, &c.b22, &c.b33, &c.b44, &c.b24, &c.b42})
    *v = head[k++];
  for (std::complex<double>* v : {&out.wave_sway, &out.wave_heave, &out.wave_roll})
    *v = {head[k], head[k + 1]}, k += 2;
  // (re, im) pairs are the layout of std::complex<double> ([complex.numbers.general]), and
  // ModePotentials is three of them, the packed layout of one offset.
  static_assert(sizeof(ModePotentials) == 6 * sizeof(double));
  const Eigen::Index np = static_cast<Eigen::Index>(panels);
  for (Eigen::VectorXcd* psi : {&out.psi_sway, &out.psi_heave, &out.psi_roll}) {
    psi->resize(np);
    fill(k, 2 * np, reinterpret_cast<double*>(psi->data()));
    k += 2 * np;
  }
  out.offset_potentials.resize(offsets);
  fill(k, 6 * static_cast<Eigen::Index>(offsets), reinterpret_cast<double*>(out.offset_potentials.data()));
}

std::vector<LowFrequencyForm> low_frequency_forms(std::size_t panels, std::size_t offsets, SectionKind kind) {
  using F = LowFrequencyForm;
  const bool piercing = kind == SectionKind::surface_piercing;
  // Heave of a surface-piercing section radiates like a source (net flux B per unit velocity), every
  // other mode, and heave of a submerged section, like a dipole.
  const F heave_added = piercing ? F::logarithmic : F::quadratic,
          heave_damping = piercing ? F::power1 : F::power5;
  const F heave_wave = piercing ? F::power2 : F::power4,
          heave_potential_im = piercing ? F::quadratic : F::power4;
  std::vector<F> out(static_cast<std::size_t>(column_count(panels, offsets)), F::quadratic);
  out[1] = heave_added;
  for (std::size_t k : {5, 7, 8, 9}) out[k] = F::power5;
  out[6] = heave_damping;
  for (std::size_t k : {10, 11, 14, 15}) out[k] = F::power4;
  out[12] = out[13] = heave_wave;
  const std::size_t base = kCoefficientColumns + kWaveColumns, np = panels;
  for (std::size_t i = 0; i < np; ++i) {
    out[base + 2 * i + 1] = out[base + 4 * np + 2 * i + 1] = F::power4;  // Im psi2, Im psi4
    out[base + 2 * np + 2 * i] = heave_added;                            // Re psi3
    out[base + 2 * np + 2 * i + 1] = heave_potential_im;                 // Im psi3
  }
  const std::size_t obase = base + 6 * np;
  for (std::size_t i = 0; i < offsets; ++i) {
    out[obase + 6 * i + 1] = out[obase + 6 * i + 5] = F::power4;
    out[obase + 6 * i + 2] = heave_added;
    out[obase + 6 * i + 3] = heave_potential_im;
  }
  return out;
}

}  // namespace

const SectionCell& SectionTable::cell(std::size_t section, std::size_t frequency) const {
  return sections_.at(section).cells.at(frequency);
}

bool SectionTable::interpolated(std::size_t section, std::size_t frequency) const {
  return sections_.at(section).interpolated.at(frequency);
}

SectionState SectionTable::at(std::size_t section, double omega) const {
  SectionState out;
  at(section, omega, out);
  return out;
}

void SectionTable::at(std::size_t section, double omega, SectionState& out) const {
  const Section& s = sections_.at(section);
  if (!(omega > 0.0) || !std::isfinite(omega)) {
    throw ModelError("encounter frequency",
                     "the 2-D section data need 0 < omega < infinity (a33 grows like ln(1/omega))");
  }
  const double u = std::log(omega);
  const std::size_t nf = omegas_.size();
  // Each element takes the operations it took in a whole interpolated row, so the values are those of
  // the row.
  if (u < log_omegas_.front()) {
    // Below the grid: the omega -> 0 forms of docs/theory/frank-close-fit.md §9, through the lowest grid
    // frequency (and the next one for the two-parameter forms: their local slope, which at Kb = 0.002 is
    // closer to the solves below than the leading-order slope -2 rho B^2 / pi, whose correction is O(1/ln
    // K)).
    const double w0 = omegas_[0], w1 = omegas_[1], r = omega / w0;
    const double q = (omega * omega - w0 * w0) / (w1 * w1 - w0 * w0);
    const double l = (u - log_omegas_[0]) / (log_omegas_[1] - log_omegas_[0]);
    const auto fill = [&s, r, q, l](Eigen::Index first, Eigen::Index n, double* dst) {
      for (Eigen::Index k = first; k < first + n; ++k) {
        double v = s.values(0, k);
        switch (s.low_frequency[static_cast<std::size_t>(k)]) {
          case LowFrequencyForm::logarithmic:
            v += (s.values(1, k) - v) * l;
            break;
          case LowFrequencyForm::quadratic:
            v += (s.values(1, k) - v) * q;
            break;
          case LowFrequencyForm::power1:
            v *= r;
            break;
          case LowFrequencyForm::power2:
            v *= r * r;
            break;
          case LowFrequencyForm::power4:
            v *= (r * r) * (r * r);
            break;
          case LowFrequencyForm::power5:
            v *= (r * r) * (r * r) * r;
            break;
        }
        dst[k - first] = v;
      }
    };
    unpack_into(fill, omega, s.panels.size(), s.offsets, out);
  } else if (u >= log_omegas_.back()) {
    const Eigen::Index last = static_cast<Eigen::Index>(nf - 1);
    const auto fill = [&s, last](Eigen::Index first, Eigen::Index n, double* dst) {
      Eigen::Map<Eigen::RowVectorXd>(dst, n) = s.values.row(last).segment(first, n);
    };
    unpack_into(fill, omega, s.panels.size(), s.offsets, out);
  } else {
    // Cubic Hermite in ln omega (uniform on the default geometric grid; a33 ~ ln omega is then exact).
    const std::size_t i = pchip_interval(log_omegas_, u);
    const auto w = hermite_weights(log_omegas_[i], log_omegas_[i + 1], u);
    const Eigen::Index r = static_cast<Eigen::Index>(i);
    const auto fill = [&s, w, r](Eigen::Index first, Eigen::Index n, double* dst) {
      Eigen::Map<Eigen::RowVectorXd>(dst, n).noalias() =
          w[0] * s.values.row(r).segment(first, n) + w[1] * s.values.row(r + 1).segment(first, n) +
          w[2] * s.slopes.row(r).segment(first, n) + w[3] * s.slopes.row(r + 1).segment(first, n);
    };
    unpack_into(fill, omega, s.panels.size(), s.offsets, out);
  }
}

SectionCoefficients SectionTable::coefficients(std::size_t section, double omega) const {
  return at(section, omega).coefficients;
}

// One CloseFitSection per section, built on first use and freed once every frequency of the section
// is solved (it is a third of a hull's table memory, issue #17); a cell solved again rebuilds it.
struct SectionTableBuilder::Solvers {
  explicit Solvers(std::size_t sections) : lock(sections), solver(sections), solved(sections, 0) {}
  std::vector<std::mutex> lock;
  std::vector<std::shared_ptr<const CloseFitSection>> solver;
  std::vector<std::size_t> solved;  // cells solved with the current solver
};

SectionTableBuilder::SectionTableBuilder(SectionTableInput input) : input_(std::move(input)) {
  if (input_.contours.empty()) throw ModelError("sections", "the table needs at least one section");
  if (input_.kinds.size() != input_.contours.size())
    throw ModelError("section kinds", "need one kind per contour");
  if (input_.omegas.size() < 2) throw ModelError("frequency grid", "needs at least 2 frequencies");
  for (std::size_t i = 0; i < input_.omegas.size(); ++i) {
    if (!(input_.omegas[i] > 0.0) || !std::isfinite(input_.omegas[i]) ||
        (i > 0 && !(input_.omegas[i] > input_.omegas[i - 1]))) {
      throw ModelError("frequency grid", "must be positive, finite and strictly increasing (entry " +
                                             std::to_string(i + 1) + ")");
    }
  }
  for (std::size_t i = 0; i < input_.contours.size(); ++i) {
    try {
      contour_particulars(input_.contours[i], input_.kinds[i]);
    } catch (const ModelError& e) {
      throw ModelError("section " + std::to_string(i + 1), e.what());
    }
  }
  solve_options_ = input_.options;
  if (solve_options_.irregular == IrregularFrequencyMode::lid && solve_options_.lid.omega_max <= 0.0) {
    solve_options_.lid.omega_max = input_.omegas.back();
  }
  if (solve_options_.irregular == IrregularFrequencyMode::interpolate)
    solve_options_.irregular = IrregularFrequencyMode::none;
  solvers_ = std::make_shared<Solvers>(input_.contours.size());
}

SectionCell SectionTableBuilder::solve_cell(std::size_t section, std::size_t frequency) const {
  SectionCell cell;
  const HalfContour& contour = input_.contours.at(section);
  if (solve_options_.method == CloseFitMethod::reference) {
    cell.solution = solve_section(contour, input_.kinds.at(section), input_.omegas.at(frequency),
                                  input_.density, input_.gravity, solve_options_);
    cell.offset_potentials.reserve(contour.size());
    for (const Point2& p : contour) cell.offset_potentials.push_back(cell.solution.potential_at(p));
    return cell;
  }
  const double omega = input_.omegas.at(frequency);
  std::shared_ptr<const CloseFitSection> solver;
  {
    const std::lock_guard<std::mutex> hold(solvers_->lock[section]);
    if (!solvers_->solver[section]) {
      solvers_->solver[section] = std::make_shared<const CloseFitSection>(
          contour, input_.kinds[section], input_.density, input_.gravity, solve_options_, contour);
      solvers_->solved[section] = 0;
    }
    solver = solvers_->solver[section];
  }
  cell.solution = solver->solve(omega, &cell.offset_potentials);
  {
    const std::lock_guard<std::mutex> hold(solvers_->lock[section]);
    if (++solvers_->solved[section] >= frequency_count()) solvers_->solver[section].reset();
  }
  return cell;
}

SectionTable SectionTableBuilder::assemble(std::vector<SectionCell> cells) const {
  const std::size_t ns = section_count();
  const std::size_t nf = frequency_count();
  if (cells.size() != ns * nf)
    throw ModelError("section cells", "expected " + std::to_string(ns * nf) + " cells");
  SectionTable table;
  table.solve_options_ = solve_options_;
  table.omegas_ = input_.omegas;
  for (double w : input_.omegas) table.log_omegas_.push_back(std::log(w));
  std::vector<double> wavenumbers(nf);
  for (std::size_t f = 0; f < nf; ++f) wavenumbers[f] = input_.omegas[f] * input_.omegas[f] / input_.gravity;
  for (std::size_t s = 0; s < ns; ++s) {
    SectionTable::Section section;
    section.cells.assign(std::make_move_iterator(cells.begin() + static_cast<std::ptrdiff_t>(s * nf)),
                         std::make_move_iterator(cells.begin() + static_cast<std::ptrdiff_t>((s + 1) * nf)));
    section.panels = section.cells.front().solution.panels;
    section.offsets = section.cells.front().offset_potentials.size();
    const Eigen::Index columns = column_count(section.panels.size(), section.offsets);
    section.values.resize(static_cast<Eigen::Index>(nf), columns);
    for (std::size_t f = 0; f < nf; ++f)
      section.values.row(static_cast<Eigen::Index>(f)) = pack(section.cells[f], columns);
    section.interpolated.assign(nf, false);

    // SMP's remedy (docs/theory/frank-close-fit.md §6.2): drop the grid points inside each irregular
    // band of the right symmetry and interpolate those columns from the regular neighbours.
    const ContourParticulars particulars = contour_particulars(input_.contours[s], input_.kinds[s]);
    if (input_.options.irregular == IrregularFrequencyMode::interpolate &&
        input_.kinds[s] == SectionKind::surface_piercing) {
      std::vector<double> cond_sym(nf), cond_anti(nf);
      for (std::size_t f = 0; f < nf; ++f) {
        cond_sym[f] = section.cells[f].solution.condition_symmetric;
        cond_anti[f] = section.cells[f].solution.condition_antisymmetric;
      }
      const auto bands = irregular_bands(2.0 * particulars.waterline_half_beam, particulars.draft,
                                         wavenumbers.back(), wavenumbers, cond_sym, cond_anti);
      const std::vector<bool> heave_column = symmetric_columns(section.panels.size(), section.offsets);
      for (bool symmetric : {true, false}) {
        std::vector<bool> bad(nf, false);
        for (const IrregularBand& band : bands) {
          if (band.symmetric != symmetric) continue;
          for (std::size_t f = 0; f < nf; ++f)
            bad[f] = bad[f] || (wavenumbers[f] >= band.k_low && wavenumbers[f] <= band.k_high);
        }
        std::vector<double> good_x;
        std::vector<Eigen::Index> good_rows;
        for (std::size_t f = 0; f < nf; ++f) {
          if (!bad[f]) good_x.push_back(input_.omegas[f]), good_rows.push_back(static_cast<Eigen::Index>(f));
        }
        if (good_x.size() < 2 || good_x.size() == nf) continue;
        for (std::size_t f = 0; f < nf; ++f) section.interpolated[f] = section.interpolated[f] || bad[f];
        for (Eigen::Index c = 0; c < columns; ++c) {
          if (heave_column[static_cast<std::size_t>(c)] != symmetric) continue;
          std::vector<double> y(good_x.size());
          for (std::size_t g = 0; g < good_x.size(); ++g) y[g] = section.values(good_rows[g], c);
          const std::vector<double> d = pchip_slopes(good_x, y);
          for (std::size_t f = 0; f < nf; ++f) {
            if (!bad[f]) continue;
            const double t = std::clamp(input_.omegas[f], good_x.front(), good_x.back());
            const std::size_t i = pchip_interval(good_x, t);
            const auto w = hermite_weights(good_x[i], good_x[i + 1], t);
            section.values(static_cast<Eigen::Index>(f), c) =
                w[0] * y[i] + w[1] * y[i + 1] + w[2] * d[i] + w[3] * d[i + 1];
          }
        }
      }
    }
    section.low_frequency = low_frequency_forms(section.panels.size(), section.offsets, input_.kinds[s]);
    section.slopes.resize(static_cast<Eigen::Index>(nf), columns);
    std::vector<double> y(nf);
    for (Eigen::Index c = 0; c < columns; ++c) {
      for (std::size_t f = 0; f < nf; ++f) y[f] = section.values(static_cast<Eigen::Index>(f), c);
      const std::vector<double> d = parabolic_slopes(table.log_omegas_, y);
      for (std::size_t f = 0; f < nf; ++f) section.slopes(static_cast<Eigen::Index>(f), c) = d[f];
    }
    // The kept cells drop what the table holds once (panels) or packed (potentials), and the source
    // strengths nothing reads: two thirds of a hull's table memory (issue #17).
    for (SectionCell& cell : section.cells) {
      SectionSolution& solution = cell.solution;
      std::vector<Panel>().swap(solution.panels);
      for (Eigen::VectorXcd* v : {&solution.psi_sway, &solution.psi_heave, &solution.psi_roll,
                                  &solution.sigma_sway, &solution.sigma_heave, &solution.sigma_roll})
        v->resize(0);
      std::vector<ModePotentials>().swap(cell.offset_potentials);
    }
    table.sections_.push_back(std::move(section));
  }
  return table;
}

SectionTable build_section_table(SectionTableInput input) {
  const SectionTableBuilder builder(std::move(input));
  std::vector<SectionCell> cells;
  cells.reserve(builder.section_count() * builder.frequency_count());
  for (std::size_t s = 0; s < builder.section_count(); ++s) {
    for (std::size_t f = 0; f < builder.frequency_count(); ++f) cells.push_back(builder.solve_cell(s, f));
  }
  return builder.assemble(std::move(cells));
}

}  // namespace seasweep::engine
