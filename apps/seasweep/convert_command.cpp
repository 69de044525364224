// seasweep convert FILE --to toml|deck [--out FILE] [--units ...]
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "apps/seasweep/commands.hpp"
#include "io/config/hull_toml.hpp"
#include "io/deck/deck_convert.hpp"
#include "io/deck/deck_writer.hpp"
#include "io/errors.hpp"
#include "io/hull_file.hpp"

namespace seasweep::apps {
namespace {

struct ConvertOptions {
  std::string file;
  std::string to;
  std::string out;
  std::string units = "meters-newton";
  std::optional<double> water_density;
};

io::DeckUnits deck_units(const std::string& name) {
  if (name == "feet-tons") return io::DeckUnits::kFeetTons;
  if (name == "meters-kn") return io::DeckUnits::kMetersKilonewtons;
  return io::DeckUnits::kMetersNewtons;
}

// The output path of ship i: `out` itself for the first, "<stem>-<i+1><ext>" for later ones.
std::string nth_path(const std::string& out, std::size_t i) {
  if (i == 0) return out;
  std::filesystem::path p(out);
  return (p.parent_path() / (p.stem().string() + "-" + std::to_string(i + 1) + p.extension().string()))
      .string();
}

void write_output(const std::string& path, const std::string& text) {
  if (path.empty()) {
    std::cout << text;
    return;
  }
  // Write beside the target and rename, so that a failed write never leaves half a file.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    f.flush();
    if (!f) {
      std::filesystem::remove(tmp);
      throw io::ConfigError(path +
                            ": cannot write the file (is the directory writable, and is there space?)");
    }
  }
  std::filesystem::rename(tmp, path);
  std::cerr << "wrote " << path << "\n";
}

void run(const ConvertOptions& o) {
  const auto ships = io::load_hull_file(o.file, o.water_density);
  if (o.to == "toml") {
    if (ships.size() > 1 && o.out.empty()) {
      throw io::ConfigError(o.file + ": holds " + std::to_string(ships.size()) +
                            " ships; give --out FILE (ship N > 1 goes to FILE-N)");
    }
    for (std::size_t i = 0; i < ships.size(); ++i)
      write_output(o.out.empty() ? "" : nth_path(o.out, i), io::write_hull_toml(ships[i]));
    return;
  }
  io::Deck deck;
  deck.name1 = "SEASWEEP";
  for (const io::LoadedShip& s : ships)
    deck.ships.push_back(io::deck_ship_from_model(s, deck_units(o.units), o.file));
  write_output(o.out, io::write_deck(deck));
}

}  // namespace

void add_convert_command(CLI::App& app) {
  auto opts = std::make_shared<ConvertOptions>();
  CLI::App* cmd = app.add_subcommand("convert", "Convert between SMP card decks and TOML hull files");
  cmd->add_option("file", opts->file, "SMP card deck or TOML hull file")->required();
  cmd->add_option("--to", opts->to, "Output format")->required()->check(CLI::IsMember({"toml", "deck"}));
  cmd->add_option("-o,--out", opts->out, "Output file (default: standard output)");
  cmd->add_option("--units", opts->units, "Deck unit system (Data Card Set 4) when writing a deck")
      ->check(CLI::IsMember({"feet-tons", "meters-newton", "meters-kn"}))
      ->capture_default_str();
  cmd->add_option("--water-density", opts->water_density,
                  "Water density in kg/m^3 (decks carry none: default 1025)");
  cmd->footer(
      "Examples:\n"
      "  seasweep convert configs/decks/series60-cb070.dck --to toml --out series60.toml\n"
      "  seasweep convert configs/hulls/wigley-1.toml --to deck --units feet-tons --out wigley-1.dck");
  cmd->callback([opts] { run(*opts); });
}

}  // namespace seasweep::apps
