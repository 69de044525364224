// seasweep export STORE --format csv|wamit|rao-table|orcaflex-yaml [--out PATH] [--hull NAME]
// [--wave-steepness V] [--precision D]
// [--froude-number FN]
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "apps/seasweep/commands.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "io/export/csv_export.hpp"
#include "io/export/export_support.hpp"
#include "io/export/orcaflex_yaml_export.hpp"
#include "io/export/rao_table_export.hpp"
#include "io/export/wamit_export.hpp"
#include "io/store/reader.hpp"

namespace seasweep::apps {
namespace {

struct ExportOptions {
  std::string store;
  std::string format;
  std::string out;
  std::string hull;
  std::optional<double> wave_steepness;
  std::optional<double> froude_number;
  int precision = 0;
};

// --out names a directory when it exists as one or ends with '/'; otherwise a file (csv,
// rao-table) or a file stem (wamit).
bool names_directory(const std::string& out) {
  return out.empty() || out.back() == '/' || std::filesystem::is_directory(out);
}

// "--out raos/" asks for a directory: made once the export has its contents.
void make_directory(const std::string& out) {
  if (!out.empty() && out.back() == '/') std::filesystem::create_directories(out);
}

std::string in_directory(const std::string& dir, const std::string& name) {
  return dir.empty() ? name : (std::filesystem::path(dir) / name).string();
}

void print_notes(const std::vector<std::string>& notes) {
  for (const std::string& n : notes) std::cerr << "note: " << n << "\n";
}

void export_csv(const io::StoreReader& reader, const ExportOptions& o) {
  io::CsvExportSummary s;
  if (o.out.empty()) {
    s = io::write_csv_export(reader, o.store, std::cout, {o.hull, o.precision});
    std::cout.flush();
  } else {
    if (std::filesystem::is_directory(o.out)) {
      throw io::ConfigError(o.out + ": is a directory; --out for --format csv names the CSV file");
    }
    io::AtomicFile f(o.out);
    s = io::write_csv_export(reader, o.store, f.stream(), {o.hull, o.precision});
    f.commit();
    std::cerr << "wrote " << o.out << " (" << s.rows << " rows)\n";
  }
  if (s.failed > 0) std::cerr << "note: left out " << s.failed << " failed condition(s) (no data)\n";
  if (s.pending > 0) std::cerr << "note: left out " << s.pending << " condition(s) not computed yet\n";
  if (s.conditions == 0)
    std::cerr << "note: " << o.store
              << " has no committed condition with data: only the column line was written\n";
}

void export_rao_tables(const io::StoreReader& reader, const ExportOptions& o) {
  std::vector<std::string> notes;
  const std::vector<io::RaoTableFile> files =
      io::make_rao_tables(reader, o.store, {o.hull, o.wave_steepness, o.froude_number}, notes);
  print_notes(notes);
  std::vector<std::string> paths;
  if (names_directory(o.out)) {
    make_directory(o.out);
    for (const io::RaoTableFile& f : files) paths.push_back(in_directory(o.out, f.file_name));
  } else if (files.size() == 1) {
    paths.push_back(o.out);
  } else {
    throw io::ConfigError(
        o.out + ": the selection gives " + std::to_string(files.size()) +
        " RAO table files (one per hull, Froude number and wave steepness); give --out an "
        "existing directory, or narrow it with --hull, --froude-number and --wave-steepness");
  }
  // Every file is complete before any is moved into place.
  std::vector<io::AtomicFile> outs;
  for (std::size_t i = 0; i < files.size(); ++i) {
    outs.emplace_back(paths[i]);
    outs.back().stream() << files[i].text;
  }
  for (io::AtomicFile& f : outs) f.commit();
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::cerr << "wrote " << paths[i] << " (" << files[i].tables << " heading"
              << (files[i].tables == 1 ? "" : "s") << ")\n";
  }
}

void export_orcaflex_yaml(const io::StoreReader& reader, const ExportOptions& o) {
  std::vector<std::string> notes;
  const io::OrcaFlexYaml y =
      io::make_orcaflex_yaml(reader, o.store, {o.hull, o.wave_steepness, o.froude_number}, notes);
  print_notes(notes);
  if (o.out.empty()) {
    std::cout << y.text;
    return;
  }
  if (std::filesystem::is_directory(o.out))
    throw io::ConfigError(o.out + ": is a directory; --out for --format orcaflex-yaml names the YAML file");
  io::AtomicFile f(o.out);
  f.stream() << y.text;
  f.commit();
  std::cerr << "wrote " << o.out << " (" << y.vessel_types << " vessel type"
            << (y.vessel_types == 1 ? "" : "s") << ", " << y.tables << " RAO table"
            << (y.tables == 1 ? "" : "s") << ")\n";
}

void export_wamit(const io::StoreReader& reader, const ExportOptions& o) {
  std::vector<std::string> notes;
  const std::vector<io::WamitFileSet> sets =
      io::make_wamit_files(reader, o.store, {o.hull, o.wave_steepness}, notes);
  print_notes(notes);
  std::vector<std::string> stems;
  if (names_directory(o.out)) {
    make_directory(o.out);
    for (const io::WamitFileSet& s : sets) stems.push_back(in_directory(o.out, s.stem));
  } else if (sets.size() == 1) {
    stems.push_back(o.out);
  } else {
    throw io::ConfigError(
        o.out + ": the store has " + std::to_string(sets.size()) +
        " hulls, each written as its own file set named after the hull; give --out an existing "
        "directory, or choose one hull with --hull");
  }
  std::vector<io::AtomicFile> outs;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const std::pair<const char*, const std::string*> files[] = {{".1", &sets[i].added_mass_damping},
                                                                {".3", &sets[i].excitation},
                                                                {".4", &sets[i].motions},
                                                                {".hst", &sets[i].restoring}};
    for (const auto& [ext, text] : files) {
      outs.emplace_back(stems[i] + ext);
      outs.back().stream() << *text;
    }
  }
  for (io::AtomicFile& f : outs) f.commit();
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const io::WamitFileSet& s = sets[i];
    std::cerr << "wrote " << stems[i] << ".1 .3 .4 .hst: hull '" << s.hull << "', " << s.periods
              << " periods, " << s.headings << " heading" << (s.headings == 1 ? "" : "s") << ", lambda/H "
              << io::format_short(s.wave_steepness)
              << "; ULEN = 1 m, rho = " << io::format_short(s.water_density)
              << " kg/m^3, g = " << io::format_short(s.gravity)
              << " m/s^2; origin on the centreline in the waterline, " << io::format_short(s.origin_from_fp)
              << " m aft of the FP\n";
  }
}

void run(const ExportOptions& o) {
  if (o.precision && o.format != "csv") throw io::ConfigError("--precision: applies to --format csv only");
  const io::StoreReader reader(o.store);
  if (o.format == "csv") {
    export_csv(reader, o);
  } else if (o.format == "wamit") {
    export_wamit(reader, o);
  } else if (o.format == "orcaflex-yaml") {
    export_orcaflex_yaml(reader, o);
  } else {
    export_rao_tables(reader, o);
  }
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto opts = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export", "Export a store's results: tidy CSV, WAMIT files (.1 .3 .4 .hst, zero speed) or RAO tables");
  cmd->add_option("store", opts->store, "SeaSweep store (HDF5)")->required();
  cmd->add_option(
         "--format", opts->format,
         "csv: one row per value of every committed condition (program frame, store normalisation); "
         "wamit: .1 .3 .4 .hst per hull for Fn = 0 (needs [outputs] coefficients = true); "
         "rao-table: motion RAO tables per hull, Froude number, steepness and heading (OrcaFlex headers); "
         "orcaflex-yaml: the same RAOs as OrcaFlex vessel types in one YAML file")
      ->required()
      ->check(CLI::IsMember({"csv", "wamit", "rao-table", "orcaflex-yaml"}));
  cmd->add_option(
      "-o,--out", opts->out,
      "csv: the file (default: standard output); wamit: a directory (files <hull>.1 ...) or, for one "
      "hull, a file stem; rao-table: a directory (default: the current one) or, for one table file, "
      "the file; orcaflex-yaml: the file (default: standard output)");
  cmd->add_option("--hull", opts->hull, "Export only this hull (default: every hull of the store)");
  cmd->add_option(
      "--wave-steepness", opts->wave_steepness,
      "wamit, rao-table, orcaflex-yaml: only the conditions at this lambda/H (wamit default: the first "
      "with data at Fn = 0; the others: every one)");
  cmd->add_option("--froude-number", opts->froude_number,
                  "rao-table, orcaflex-yaml: only the conditions at this Froude number (default: every one)");
  cmd->add_option("--precision", opts->precision,
                  "csv: significant digits of the values (default: the shortest text that reads back as "
                  "the stored double; the coordinates are always exact)")
      ->check(CLI::Range(1, 17));
  cmd->footer(
      "Examples:\n"
      "  seasweep export sweep.h5 --format csv --out sweep.csv\n"
      "  seasweep export sweep.h5 --format wamit --hull series60-cb070 --out ship\n"
      "      writes ship.1, .3, .4 and .hst (Fn = 0; WAMIT axes x forward, y port; ULEN = 1 m)\n"
      "  seasweep export sweep.h5 --format rao-table --out raos/\n"
      "      writes raos/<hull>_Fn<Fn>_steepness<lambda/H>.txt, one table per heading\n"
      "  seasweep export sweep.h5 --format orcaflex-yaml --out vessel-types.yml\n"
      "Columns, units, the frame and phase conversions and the limits: docs/exports.md");
  cmd->callback([opts] { run(*opts); });
}

}  // namespace seasweep::apps
