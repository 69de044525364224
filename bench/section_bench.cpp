// section_bench: throughput of the close-fit solver and of one hull's SectionTable, plus the
// panel-refinement convergence study (docs/validation-section.md).
//   section_bench            solves/s at 8..64 panels per half section and the Wigley I table
//   section_bench --study    convergence table (semicircle, B/T = 2 rectangle, triangle)
//   section_bench --table    Wigley I, 42 stations x 40 frequencies, 33 offsets: CPU per cell and per
//                            table, fast and reference methods (issue #17 figures)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <numbers>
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

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--study") == 0) {
    study();
  } else if (argc > 1 && std::strcmp(argv[1], "--table") == 0) {
    table_figures();
  } else {
    throughput();
  }
  return 0;
}
