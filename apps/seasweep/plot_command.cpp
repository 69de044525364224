// seasweep plot body-plan HULL --out FILE.svg [--ship N]
#include <iostream>
#include <memory>

#include "apps/seasweep/commands.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "io/hull_file.hpp"
#include "io/report/body_plan_svg.hpp"

namespace seasweep::apps {
namespace {

struct BodyPlanCliOptions {
  std::string file;
  std::string out;
  std::size_t ship = 1;
};

void run_body_plan(const BodyPlanCliOptions& o) {
  const auto ships = io::load_hull_file(o.file);
  if (o.ship < 1 || o.ship > ships.size()) {
    throw io::ConfigError(o.file + ": --ship " + std::to_string(o.ship) +
                          " is out of range: the file holds " + std::to_string(ships.size()) +
                          (ships.size() == 1 ? " ship" : " ships"));
  }
  const engine::ShipModel& m = ships[o.ship - 1].model;
  io::write_file_atomically(o.out, io::body_plan_svg(m.hull, {.title = m.title}));
  std::cerr << "wrote " << o.out << "\n";
}

}  // namespace

void add_plot_command(CLI::App& app) {
  CLI::App* plot = app.add_subcommand("plot", "Draw a hull as an SVG figure");
  plot->require_subcommand(1);
  plot->footer("Example:\n  seasweep plot body-plan configs/hulls/wigley-1.toml --out wigley-1.svg");

  auto opts = std::make_shared<BodyPlanCliOptions>();
  CLI::App* cmd = plot->add_subcommand(
      "body-plan",
      "Draw the body plan: fore stations right, aft stations left, offset points marked (SMP Figs. 9-11)");
  cmd->add_option("hull", opts->file, "SMP card deck or TOML hull file")->required();
  cmd->add_option("-o,--out", opts->out, "Output SVG file (written whole or not at all)")->required();
  cmd->add_option("--ship", opts->ship, "Ship of a deck holding several (1-based)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->footer(
      "Example:\n  seasweep plot body-plan configs/hulls/wigley-1.toml --out wigley-1.svg\n"
      "  seasweep plot body-plan configs/decks/series60-cb070.dck --ship 1 --out series60.svg\n"
      "Stations forward of midship (x < Lpp/2) are drawn at +y, the others mirrored to -y; "
      "the drawing is true scale, in metres.");
  cmd->callback([opts] { run_body_plan(*opts); });
}

}  // namespace seasweep::apps
