// section_bench: throughput of the close-fit solver and of one hull's SectionTable, plus the
// panel-refinement convergence study (docs/validation-section.md).
//   section_bench            solves/s at 8..64 panels per half section and the Wigley I table
//   section_bench --study    convergence table (semicircle, B/T = 2 rectangle, triangle)
//   section_bench --panels   Ursell / Vugts / rectangle / Wigley errors against hull and lid panels per half
//                            section (docs/validation-section.md §1; run from the source folder)
//   section_bench --cell [R] Wigley I mid-ship (33 offsets), defaults, 40 frequencies of the hull grid, R
//                            times: CPU per cell as the SectionTable solves it (for perf record)
//   section_bench --lid      Wigley I mid-ship: lid panel count against a 64-panel lid
//   (docs/validation-section.md §1) section_bench --table    Wigley I, 42 stations x 40 frequencies, 33
//   offsets: CPU per cell and per
//                            table, fast and reference methods (issue #17 figures)
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "engine/section/close_fit.hpp"
#include "engine/section/frequency_grid.hpp"
#include "engine/section/section_table.hpp"
#include "engine/section/standard_shapes.hpp"

namespace {

using namespace seasweep::engine;
using Clock = std::chrono::steady_clock;
constexpr double kRho = 1025.0;
constexpr double kG = 9.80665;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}
// Process CPU time: on a shared machine the wall clock also counts other processes.
double cpu_seconds_since(std::clock_t start) {
  return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
}

// Wigley I (Journee 1992): y = (B/2)(1-zeta^2)(1-xi^2)(1+0.2 xi^2) + (B/2) zeta^2 (1-zeta^8)(1-xi^2)^4,
// zeta = -z/T, xi = 2x/L; 33 offsets equally spaced in z at each of 81 strip-centre stations.
std::vector<HalfContour> wigley_sections(int stations, int offsets) {
  const double b = 0.3, t = 0.1875;
  std::vector<HalfContour> out;
  for (int s = 0; s < stations; ++s) {
    const double xi = -1.0 + 2.0 * (s + 0.5) / stations;
    HalfContour c;
    for (int k = 0; k < offsets; ++k) {
      const double zeta = static_cast<double>(k) / (offsets - 1);
      const double y = 0.5 * b * (1 - zeta * zeta) * (1 - xi * xi) * (1 + 0.2 * xi * xi) +
                       0.5 * b * zeta * zeta * (1 - std::pow(zeta, 8)) * std::pow(1 - xi * xi, 4);
      c.push_back({y, -zeta * t});
    }
    c.back().y = 0.0;
    out.push_back(c);
  }
  return out;
}

void throughput() {
  std::printf("# 2-D solves per second (semicircle R = 1 m, KR = 1, lid for KR <= 2.5, one thread)\n");
  std::printf("panels_per_half,lid_panels,solves_per_second,ms_per_solve,cpu_ms_per_solve\n");
  for (int panels : {8, 16, 32, 64}) {
    const HalfContour c = semicircle_contour(1.0, panels);
    CloseFitOptions o;
    o.panels_per_segment = 1;
    o.lid.omega_max = std::sqrt(2.5 * kG);
    const int repeats = 2048 / panels;
    std::size_t lid = 0;
    const auto start = Clock::now();
    const std::clock_t cpu_start = std::clock();
    for (int r = 0; r < repeats; ++r)
      lid = solve_section(c, SectionKind::surface_piercing, std::sqrt(kG) * (1.0 + 1e-3 * r), kRho, kG, o)
                .lid.size();
    const double dt = seconds_since(start) / repeats;
    const double cpu = cpu_seconds_since(cpu_start) / repeats;
    std::printf("%d,%zu,%.0f,%.3f,%.3f\n", panels, lid, 1.0 / dt, 1e3 * dt, 1e3 * cpu);
  }
  SectionTableInput input;
  input.contours = wigley_sections(81, 33);
  input.kinds.assign(input.contours.size(), SectionKind::surface_piercing);
  input.omegas = default_frequency_grid(1.0, 12.0, 40);
  input.density = kRho;
  input.gravity = kG;
  const auto start = Clock::now();
  const std::clock_t cpu_start = std::clock();
  const SectionTable table = build_section_table(input);
  const double dt = seconds_since(start);
  const double cpu = cpu_seconds_since(cpu_start);
  std::printf(
      "# Wigley I SectionTable: 81 stations x 40 frequencies (%.2f..%.2f rad/s), 33 offsets, defaults, one "
      "thread\n",
      input.omegas.front(), input.omegas.back());
  std::printf("cells,panels_per_half,lid_panels,seconds,cpu_seconds,cpu_ms_per_cell\n");
  std::printf("%zu,%zu,%zu,%.2f,%.2f,%.3f\n", table.section_count() * table.omegas().size(),
              table.panels(40).size(), table.cell(40, 39).solution.lid.size(), dt, cpu,
              1e3 * cpu / (81.0 * 40.0));
}

// CPU seconds to build the Wigley I table (42 stations x 40 frequencies, 33 offsets, defaults).
void table_figures() {
  SectionTableInput input;
  input.contours = wigley_sections(42, 33);
  input.kinds.assign(input.contours.size(), SectionKind::surface_piercing);
  input.omegas = default_frequency_grid(1.0, 12.0, 40);
  input.density = kRho;
  input.gravity = kG;
  std::printf(
      "# Wigley I SectionTable: 42 stations x 40 frequencies (%.2f..%.2f rad/s), 33 offsets, defaults, one "
      "thread\n",
      input.omegas.front(), input.omegas.back());
  std::printf("method,cells,panels_per_half,lid_panels,cpu_seconds,cpu_ms_per_cell\n");
  for (CloseFitMethod method : {CloseFitMethod::fast, CloseFitMethod::reference}) {
    input.options.method = method;
    const std::clock_t cpu_start = std::clock();
    const SectionTable table = build_section_table(input);
    const double cpu = cpu_seconds_since(cpu_start);
    const double cells = static_cast<double>(table.section_count() * table.omegas().size());
    std::printf("%s,%.0f,%zu,%zu,%.3f,%.4f\n", method == CloseFitMethod::fast ? "fast" : "reference", cells,
                table.panels(20).size(), table.cell(20, 39).solution.lid.size(), cpu, 1e3 * cpu / cells);
  }
}

void cell_figures(int repeats) {
  const HalfContour c = wigley_sections(42, 33)[20];
  const std::vector<double> omegas = hull_frequency_grid(3.0, kG, 40);
  CloseFitOptions o;
  o.lid.omega_max = omegas.back();
  const std::clock_t cpu_start = std::clock();
  const CloseFitSection section(c, SectionKind::surface_piercing, kRho, kG, o, c);
  const double setup = cpu_seconds_since(cpu_start);
  std::vector<ModePotentials> extra;
  double check = 0.0;
  for (int r = 0; r < repeats; ++r)
    for (double w : omegas) check += section.solve(w, &extra).coefficients.a33;
  const double cpu = cpu_seconds_since(cpu_start);
  const SectionSolution last = section.solve(omegas.back());
  std::printf("# Wigley I mid-ship, 33 offsets, defaults: %zu hull + %zu lid panels, %d x 40 frequencies\n",
              last.panels.size(), last.lid.size(), repeats);
  std::printf("setup_ms,cpu_ms_per_cell_incl_setup,checksum\n%.3f,%.4f,%.6g\n", 1e3 * setup,
              1e3 * cpu / (40.0 * repeats), check);
}

// Wigley I mid-ship with the hull grid's lid (omega_max = omega' 20): condition number and deviation
// from a 64-panel lid over a dense scan of omega' 1 ... 20, per lid panel count.
void lid_study() {
  const HalfContour c = wigley_sections(42, 33)[20];
  const double omega_max = hull_frequency_grid(3.0, kG, 40).back();
  const auto section = [&](int lid) {
    CloseFitOptions o;
    o.lid.omega_max = omega_max;
    o.lid.panels = lid;
    return CloseFitSection(c, SectionKind::surface_piercing, kRho, kG, o);
  };
  const CloseFitSection fine = section(64);
  std::vector<double> omegas;
  for (int i = 0; i <= 300; ++i) omegas.push_back(std::sqrt(kG / 3.0) * std::pow(20.0, i / 300.0));
  std::vector<std::array<double, 6>> ref;
  for (double w : omegas) {
    const SectionCoefficients k = fine.solve(w).coefficients;
    ref.push_back({k.a33, k.b33, k.a22, k.b22, k.a44, k.b44});
  }
  std::printf(
      "# Wigley I mid-ship, lid for omega' <= 20: worst deviation from a 64-panel lid over omega' 1..20 "
      "(301 points), %% of each coefficient's largest value; largest condition number\n");
  std::printf("lid_panels,lid_depth,max_condition,a33,b33,a22,b22,a44,b44\n");
  for (int lid : {1, 2, 3, 4, 6, 8, 0}) {
    const CloseFitSection s = section(lid);
    double cond = 0.0, depth = 0.0;
    std::size_t count = 0;
    std::array<double, 6> worst{}, scale{};
    for (std::size_t i = 0; i < omegas.size(); ++i) {
      const SectionSolution x = s.solve(omegas[i]);
      cond = std::max(cond, x.condition());
      depth = x.lid_depth;
      count = x.lid.size();
      const SectionCoefficients& k = x.coefficients;
      const std::array<double, 6> v{k.a33, k.b33, k.a22, k.b22, k.a44, k.b44};
      for (int q = 0; q < 6; ++q) {
        worst[q] = std::max(worst[q], std::abs(v[q] - ref[i][q]));
        scale[q] = std::max(scale[q], std::abs(ref[i][q]));
      }
    }
    std::printf("%zu,%.4f,%.1f", count, depth, cond);
    for (int q = 0; q < 6; ++q) std::printf(",%.3f", 100.0 * worst[q] / scale[q]);
    std::printf("\n");
    std::fflush(stdout);
  }
}

struct Case {
  const char* name;
  HalfContour contour;
  double half_beam;
  double area;
};

void study() {
  const double a8 = 8.0 * 0.5 * std::sin(std::numbers::pi / 16.0) * std::cos(std::numbers::pi / 16.0) *
                    2.0;  // 8-chord quarter polygon x2
  const std::vector<Case> cases = {
      {"semicircle_8_chords", semicircle_contour(1.0, 8), 1.0, a8},
      {"rectangle_BT2", rectangle_contour(2.0, 1.0), 1.0, 2.0},
      {"triangle_BT2", triangle_contour(2.0, 1.0), 1.0, 1.0},
  };
  std::printf(
      "# Convergence with panels per half section (nondimensional a/(rho A), b/(rho A) sqrt(b/g); A = "
      "area)\n");
  std::printf("# error = deviation from the 512-panel value of the same polygon, percent; lid for Kb <= 2\n");
  std::printf("case,spacing,Kb,panels,a33,b33,a22,b22,err_a33,err_b33,err_a22,err_b22\n");
  for (const Case& c : cases) {
    const int segments = static_cast<int>(c.contour.size()) - 1;
    for (PanelSpacing spacing : {PanelSpacing::uniform, PanelSpacing::cosine}) {
      for (double kb : {0.5, 1.0, 1.5}) {
        const double omega = std::sqrt(kb * kG / c.half_beam);
        const auto solve = [&](int total) {
          CloseFitOptions o;
          o.panels_per_segment = total / segments;
          o.spacing = spacing;
          o.lid.omega_max = std::sqrt(2.0 * kG / c.half_beam);
          return solve_section(c.contour, SectionKind::surface_piercing, omega, kRho, kG, o).coefficients;
        };
        const SectionCoefficients ref = solve(512);
        const double na = kRho * c.area, nb = kRho * c.area * std::sqrt(kG / c.half_beam);
        for (int total : {8, 16, 32, 48, 64, 128}) {
          if (total % segments != 0) continue;
          const SectionCoefficients s = solve(total);
          const auto err = [](double v, double r) { return 100.0 * (v - r) / r; };
          std::printf("%s,%s,%.1f,%d,%.4f,%.4f,%.4f,%.4f,%+.2f,%+.2f,%+.2f,%+.2f\n", c.name,
                      spacing == PanelSpacing::uniform ? "uniform" : "cosine", kb, total, s.a33 / na,
                      s.b33 / nb, s.a22 / na, s.b22 / nb, err(s.a33, ref.a33), err(s.b33, ref.b33),
                      err(s.a22, ref.a22), err(s.b22, ref.b22));
        }
      }
    }
  }
}

// Numeric columns of a CSV file with a header (the first column may be text).
std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!cells.empty()) rows.push_back(cells);
  }
  return rows;
}

CloseFitOptions panel_options(int hull, int lid) {
  CloseFitOptions o;
  o.hull_panel_target = hull;
  o.lid.panels = lid;
  return o;
}

// Worst relative error of Ca, Cb, Abar over the Ursell rows (the validation test's quantities).
void ursell_errors(int hull, int lid, const std::vector<std::vector<std::string>>& rows, double* out) {
  const double r = 1.0, g = 9.81, rho = 1025.0, mass = rho * std::numbers::pi * r * r / 2.0;
  CloseFitOptions o = panel_options(hull, lid);
  o.lid.omega_max = std::sqrt(std::stod(rows.back()[0]) * g / r);
  const CloseFitSection section(semicircle_contour(r, 32), SectionKind::surface_piercing, rho, g, o);
  out[0] = out[1] = out[2] = 0.0;
  for (const auto& row : rows) {
    const double kr = std::stod(row[0]);
    const SectionSolution s = section.solve(std::sqrt(kr * g / r));
    out[0] = std::max(out[0], std::abs(s.coefficients.a33 / mass / std::stod(row[2]) - 1.0));
    out[1] =
        std::max(out[1], std::abs(s.coefficients.b33 * std::sqrt(r / g) / mass / std::stod(row[3]) - 1.0));
    out[2] = std::max(out[2], std::abs(s.wave_ratio_heave() / std::stod(row[4]) - 1.0));
  }
}

// Worst distance to the digitised Vugts sway curves over a +-1 % window in omega*, in full scale
// (the validation test's measure).
double vugts_error(int hull, int lid, const std::vector<std::vector<std::string>>& rows) {
  const double r = 1.0, g = 9.81, rho = 1025.0, mass = rho * std::numbers::pi * r * r / 2.0;
  double wmax = 0.0, sa = 0.0, sb = 0.0;
  for (const auto& row : rows) {
    wmax = std::max(wmax, std::stod(row[1]));
    (row[0] == "a22" ? sa : sb) = std::max(row[0] == "a22" ? sa : sb, std::stod(row[2]));
  }
  CloseFitOptions o = panel_options(hull, lid);
  o.lid.omega_max = 1.01 * wmax * std::sqrt(g / r);
  const CloseFitSection section(semicircle_contour(r, 32), SectionKind::surface_piercing, rho, g, o);
  const auto value = [&](bool a, double wstar) {
    const double kr = std::max(wstar * wstar, 1e-4);
    const SectionCoefficients c = section.solve(std::sqrt(kr * g / r)).coefficients;
    return a ? c.a22 / mass : c.b22 * std::sqrt(r / g) / mass;
  };
  double worst = 0.0;
  for (const auto& row : rows) {
    const bool a = row[0] == "a22";
    const double w = std::stod(row[1]), v = std::stod(row[2]);
    const double lo = value(a, 0.99 * w) - v, hi = value(a, 1.01 * w) - v, mid = value(a, w) - v;
    const double d =
        (lo * hi <= 0.0 || lo * mid <= 0.0) ? 0.0 : std::min({std::abs(lo), std::abs(hi), std::abs(mid)});
    worst = std::max(worst, d / (a ? sa : sb));
  }
  return worst;
}

// Worst error of a33, b33, a22, b22, a44, b44 over Kb = 0.25 ... 2 (lid for Kb <= 2) against a
// 256-panel, 32-lid-panel solve of the same polygon, in percent of each coefficient's largest value.
void converged_errors(const HalfContour& contour, double half_beam, int hull, int lid, double* out) {
  const double g = 9.81, rho = 1025.0;
  const auto options = [&](int h, int l) {
    CloseFitOptions o = panel_options(h, l);
    o.lid.omega_max = std::sqrt(2.0 * g / half_beam);
    return o;
  };
  const CloseFitSection fine(contour, SectionKind::surface_piercing, rho, g, options(256, 32));
  const CloseFitSection coarse(contour, SectionKind::surface_piercing, rho, g, options(hull, lid));
  std::vector<std::array<double, 6>> ref, got;
  for (int i = 0; i <= 28; ++i) {
    const double kb = 0.25 + 0.0625 * i;
    const double omega = std::sqrt(kb * g / half_beam);
    for (auto* v : {&ref, &got}) {
      const SectionCoefficients c = (v == &ref ? fine : coarse).solve(omega).coefficients;
      v->push_back({c.a33, c.b33, c.a22, c.b22, c.a44, c.b44});
    }
  }
  for (int k = 0; k < 6; ++k) {
    double scale = 0.0, worst = 0.0;
    for (std::size_t i = 0; i < ref.size(); ++i) scale = std::max(scale, std::abs(ref[i][k]));
    for (std::size_t i = 0; i < ref.size(); ++i) worst = std::max(worst, std::abs(got[i][k] - ref[i][k]));
    out[k] = 100.0 * worst / scale;
  }
}

void panel_study(const std::vector<int>& hulls, const std::vector<int>& lids) {
  const auto ursell = read_csv("tests/data/ursell1949_semicircle_heave/ursell.csv");
  const auto vugts = read_csv("tests/data/vugts1968_semicircle_sway/vugts_sway_theory.csv");
  if (ursell.empty() || vugts.empty()) {
    std::fprintf(stderr, "section_bench --panels: run from the source folder (reads tests/data/)\n");
    return;
  }
  const HalfContour wigley = wigley_sections(42, 33)[20];
  std::printf(
      "# Ursell, Vugts: the validation tests' measures (32-chord semicircle); rectangle B/T = 2 (3 "
      "offsets) and Wigley I mid-ship (33 offsets): worst deviation over Kb 0.25..2 from 256 + 32 "
      "panels, %% of each coefficient's largest value\n");
  std::printf(
      "hull_target,lid,hull_panels_wigley,ursell_ca,ursell_cb,ursell_abar,vugts,"
      "rect_a33,rect_b33,rect_a22,rect_b22,rect_a44,rect_b44,"
      "wig_a33,wig_b33,wig_a22,wig_b22,wig_a44,wig_b44\n");
  for (int hull : hulls) {
    for (int lid : lids) {
      double u[3], r[6], w[6];
      ursell_errors(hull, lid, ursell, u);
      const double v = vugts_error(hull, lid, vugts);
      converged_errors(rectangle_contour(2.0, 1.0), 1.0, hull, lid, r);
      converged_errors(wigley, wigley.front().y, hull, lid, w);
      const CloseFitSection ws(wigley, SectionKind::surface_piercing, kRho, kG, [&] {
        CloseFitOptions o = panel_options(hull, lid);
        o.lid.omega_max = 10.0;
        return o;
      }());
      std::printf(
          "%d,%d,%zu,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f\n", hull,
          lid, ws.panels().size(), 100 * u[0], 100 * u[1], 100 * u[2], 100 * v, r[0], r[1], r[2], r[3], r[4],
          r[5], w[0], w[1], w[2], w[3], w[4], w[5]);
      std::fflush(stdout);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--study") == 0) {
    study();
  } else if (argc > 1 && std::strcmp(argv[1], "--cell") == 0) {
    cell_figures(argc > 2 ? std::atoi(argv[2]) : 10);
  } else if (argc > 1 && std::strcmp(argv[1], "--lid") == 0) {
    lid_study();
  } else if (argc > 1 && std::strcmp(argv[1], "--panels") == 0) {
    // --panels [HULL LID]: one row; default the study's grid (lid 0: the default lid rule).
    if (argc > 3)
      panel_study({std::atoi(argv[2])}, {std::atoi(argv[3])});
    else
      panel_study({24, 32, 40, 48, 64}, {2, 4, 6, 8, 0});
  } else if (argc > 1 && std::strcmp(argv[1], "--table") == 0) {
    table_figures();
  } else {
    throughput();
  }
  return 0;
}
