// seasweep hydrostatics FILE [--json]
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "apps/seasweep/commands.hpp"
#include "apps/seasweep/json.hpp"
#include "engine/hull/form_coefficients.hpp"
#include "engine/hull/hydrostatics.hpp"
#include "io/hull_extent.hpp"
#include "io/hull_file.hpp"

namespace seasweep::apps {
namespace {

struct HydrostaticsOptions {
  std::string file;
  bool json = false;
  std::optional<double> water_density;
};

struct Row {
  const char* key;
  const char* label;
  const char* unit;
  double value;
  bool position = false;  // an x position, printed as 0 when within kZeroPosition * Lpp of it
};

// Positions closer to the origin than this fraction of Lpp are summation round-off of
// quantities that are zero by symmetry (a box's LCB at its LCG gives 1e-14 Lpp); the text
// output prints them as 0. --json keeps the computed values.
constexpr double kZeroPosition = 1e-6;

std::vector<Row> rows(const engine::Hydrostatics& h, const engine::FormCoefficients& c) {
  return {{"volume", "displaced volume", "m^3", h.volume},
          {"displacement_mass", "displacement (rho V)", "kg", h.displacement_mass},
          {"lcb", "LCB (x aft of origin)", "m", h.lcb, true},
          {"kb", "KB", "m", h.kb},
          {"waterplane_area", "waterplane area", "m^2", h.waterplane_area},
          {"lcf", "LCF (x aft of origin)", "m", h.lcf, true},
          {"bm_t", "BM transverse", "m", h.bm_t},
          {"bm_l", "BM longitudinal", "m", h.bm_l},
          {"gm_t", "GM transverse", "m", h.gm_t},
          {"gm_l", "GM longitudinal", "m", h.gm_l},
          {"c33", "C33", "N/m", h.c33},
          {"c35", "C35 = C53", "N", h.c35},
          {"c55", "C55", "N m", h.c55},
          {"c44", "C44", "N m", h.c44},
          {"mass", "mass", "kg", h.mass},
          {"lcg", "LCG (x aft of origin)", "m", h.lcg, true},
          {"zg", "zG (above waterline)", "m", h.zg},
          {"draft", "draft", "m", h.draft},
          {"origin_from_fp", "origin aft of FP", "m", h.origin_from_fp, true},
          {"block_coefficient", "CB = V / (L B T)", "", c.block},
          {"prismatic_coefficient", "CP = V / (A_M L)", "", c.prismatic},
          {"midship_coefficient", "CM = A_M / (B T)", "", c.midship},
          {"waterplane_coefficient", "CWP = A_WP / (L B)", "", c.waterplane},
          {"max_section_area", "A_M (largest section)", "m^2", c.section_area}};
}

void run(const HydrostaticsOptions& o) {
  const auto ships = io::load_hull_file(o.file, o.water_density);
  Json all = Json::array();
  for (const io::LoadedShip& ship : ships) {
    const engine::ShipModel& m = ship.model;
    const engine::Hydrostatics h = engine::compute_hydrostatics(m.hull, m.mass, m.model);
    const engine::FormCoefficients c = engine::compute_form_coefficients(m.hull);
    for (const std::string& w : h.warnings)
      std::cerr << o.file << ": warning: " << m.hull.name() << ": " << w << "\n";
    for (const std::string& w : io::hull_extent_warnings(m.hull))
      std::cerr << o.file << ": warning: " << m.hull.name() << ": " << w << "\n";
    if (o.json) {
      Json j = {
          {"name", m.hull.name()}, {"water_density", m.hull.water_density()}, {"gravity", m.hull.gravity()}};
      for (const Row& r : rows(h, c)) j[r.key] = r.value;
      all.push_back(std::move(j));
    } else {
      std::printf("%s%s\n", m.hull.name().c_str(), m.title.empty() ? "" : ("  (" + m.title + ")").c_str());
      std::printf("  Lpp %.6g m, beam %.6g m, water density %.6g kg/m^3, g %.6g m/s^2\n", m.hull.lpp(),
                  m.hull.beam(), m.hull.water_density(), m.hull.gravity());
      std::printf("  %zu stations, %zu strips\n", m.hull.stations().size(), m.hull.strips().size());
      for (const Row& r : rows(h, c)) {
        const bool zero = r.position && std::abs(r.value) < kZeroPosition * m.hull.lpp();
        std::printf("  %-26s %16.8g %s\n", r.label, zero ? 0.0 : r.value, r.unit);
      }
    }
  }
  if (o.json) print_json(std::cout, all.size() == 1 ? all[0] : all);
}

}  // namespace

void add_hydrostatics_command(CLI::App& app) {
  auto opts = std::make_shared<HydrostaticsOptions>();
  CLI::App* cmd =
      app.add_subcommand("hydrostatics", "Print the hydrostatics and mass properties of a hull file");
  cmd->add_option("file", opts->file, "SMP card deck or TOML hull file")->required();
  cmd->add_flag("--json", opts->json, "Print JSON (SI units; x positions aft of the origin)");
  cmd->add_option("--water-density", opts->water_density,
                  "Water density in kg/m^3 (default: the file's, or 1025)");
  cmd->footer(
      "Example:\n  seasweep hydrostatics configs/hulls/wigley-1.toml\n  seasweep hydrostatics "
      "configs/decks/box-barge.dck --json");
  cmd->callback([opts] { run(*opts); });
}

}  // namespace seasweep::apps
