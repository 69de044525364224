// seasweep operability STORE --criteria FILE --hs H... --tp T... [--spectrum jonswap|bretschneider]
// [--gamma G] [--spreading S] [--out-csv FILE] [--plot FILE.svg] [--plot-hull NAME] [--no-store]
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "apps/seasweep/commands.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "io/operability/criteria.hpp"
#include "io/operability/operability.hpp"
#include "io/operability/operability_svg.hpp"
#include "io/store/operability_writer.hpp"
#include "io/store/reader.hpp"

namespace seasweep::apps {
namespace {

struct OperabilityCliOptions {
  std::string store, criteria, spectrum = "jonswap", out_csv, plot, plot_hull, scatter;
  std::vector<double> hs, tp;
  double gamma = 3.3, spreading = 0.0, plot_steepness = std::nan("");
  bool no_store = false;
};

std::string g(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::string limit_text(const io::Criterion& k) {
  std::string s = k.label() + " <= " + g(k.limit);
  if (k.quantity == io::CriterionQuantity::slamming_probability ||
      k.quantity == io::CriterionQuantity::slamming_per_hour)
    s += k.threshold_velocity >= 0.0 ? ", threshold velocity " + g(k.threshold_velocity) + " m/s"
                                     : ", threshold velocity 0.093 sqrt(g Lpp)";
  return s;
}

// A scatter table: a CSV with the columns hs_m, tp_s and probability (any order, others ignored);
// the probabilities (or counts) are normalised by their sum.
std::vector<std::array<double, 3>> read_scatter(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw io::ConfigError(path + ": cannot read the scatter table");
  std::string line;
  std::vector<std::string> header;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream ss(l);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      const auto b = cell.find_first_not_of(" \t\r"), e = cell.find_last_not_of(" \t\r");
      out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    return out;
  };
  std::size_t n = 0;
  while (header.empty() && std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") != std::string::npos && line[line.find_first_not_of(" \t")] != '#')
      header = split(line);
  }
  std::array<int, 3> col{-1, -1, -1};
  const std::array<const char*, 3> names{"hs_m", "tp_s", "probability"};
  for (std::size_t i = 0; i < header.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k)
      if (header[i] == names[k]) col[k] = static_cast<int>(i);
  for (std::size_t k = 0; k < 3; ++k)
    if (col[k] < 0)
      throw io::ConfigError(path + ":" + std::to_string(n) + ": the header has no column '" + names[k] +
                            "' (expected hs_m, tp_s, probability)");
  std::vector<std::array<double, 3>> rows;
  double total = 0.0;
  while (std::getline(in, line)) {
    ++n;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto cells = split(line);
    std::array<double, 3> r{};
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t c = static_cast<std::size_t>(col[k]);
      std::size_t used = 0;
      bool ok = c < cells.size() && !cells[c].empty();
      if (ok) {
        try {
          r[k] = std::stod(cells[c], &used);
        } catch (const std::exception&) {
          ok = false;
        }
      }
      ok = ok && used == cells[c].size() && (k == 2 ? r[k] >= 0.0 : r[k] > 0.0);
      if (!ok)
        throw io::ConfigError(path + ":" + std::to_string(n) + ": " + names[k] + ": \"" +
                              (c < cells.size() ? cells[c] : std::string()) + "\" is not a " +
                              (k == 2 ? "number >= 0" : "positive number"));
    }
    total += r[2];
    rows.push_back(r);
  }
  if (rows.empty() || !(total > 0.0))
    throw io::ConfigError(path + ": no sea state with a positive probability");
  for (auto& r : rows) r[2] /= total;
  return rows;
}

void run_operability(const OperabilityCliOptions& o) {
  const io::Criteria criteria = io::load_criteria(o.criteria);
  if (o.spectrum != "jonswap" && o.spectrum != "bretschneider")
    throw io::ConfigError("--spectrum " + o.spectrum + ": expected jonswap or bretschneider");
  if (o.spectrum == "jonswap" && o.gamma < 1.0)
    throw io::ConfigError("--gamma " + g(o.gamma) + ": the JONSWAP peak enhancement must be at least 1");
  if (o.spreading < 0.0)
    throw io::ConfigError("--spreading " + g(o.spreading) + ": the exponent s must be >= 0");
  io::OperabilityRequest req;
  req.spreading = o.spreading;
  std::vector<std::array<double, 3>> seas;
  if (!o.scatter.empty()) {
    if (!o.hs.empty() || !o.tp.empty())
      throw io::ConfigError("give either --scatter or --hs and --tp, not both");
    seas = read_scatter(o.scatter);
  } else {
    if (o.hs.empty() || o.tp.empty())
      throw io::ConfigError("give the sea states: --hs and --tp, or --scatter FILE.csv");
    for (double h : o.hs)
      for (double t : o.tp) {
        if (!(h > 0.0) || !(t > 0.0)) throw io::ConfigError("--hs and --tp must be positive");
        seas.push_back({h, t, 1.0 / static_cast<double>(o.hs.size() * o.tp.size())});
      }
  }
  for (const auto& [h, t, w] : seas) {
    engine::SeaState sea;
    sea.kind = o.spectrum == "jonswap" ? engine::SpectrumKind::jonswap : engine::SpectrumKind::bretschneider;
    sea.hs = h, sea.tp = t, sea.gamma = o.gamma;
    req.seas.push_back(sea);
    req.weights.push_back(w);
  }

  io::OperabilityResult res;
  io::StoreSpec spec;
  {
    const io::StoreReader reader(o.store);
    spec = reader.spec();
    if (!o.plot_hull.empty()) {
      bool found = false;
      for (const io::HullInfo& h : spec.hulls) found = found || h.name == o.plot_hull;
      if (!found)
        throw io::ConfigError(o.store + ": --plot-hull " + o.plot_hull + ": no such hull in the store");
    }
    res = io::evaluate_operability(reader, o.store, criteria, req);
  }
  const std::size_t nc = criteria.criteria.size(), ns = req.seas.size();

  // Summary on stdout.
  std::cout << "operability index (" << criteria.name << "): fraction of the " << ns
            << " sea state(s) in which every criterion holds\n";
  std::printf("%-18s %6s %7s %8s %8s  %s\n", "hull", "Fn", "lam/H", "heading", "index", "limiting criterion");
  for (const io::OperabilityRow& r : res.rows) {
    std::string why = r.limiting >= 0 ? criteria.criteria[static_cast<std::size_t>(r.limiting)].label() : "";
    if (!r.note.empty()) why += (why.empty() ? "" : " ") + ("[" + r.note + "]");
    std::printf("%-18s %6.3g %7.3g %8.4g %8s  %s\n", spec.hulls[r.hull].name.c_str(),
                spec.froude_numbers[r.froude], spec.wave_steepness[r.steepness], spec.headings_deg[r.heading],
                std::isnan(r.index) ? "n/a" : g(r.index).c_str(), why.c_str());
  }
  std::cout.flush();

  if (!o.out_csv.empty()) {
    std::ostringstream c;
    c << "hull,heading_deg,froude_number,speed_m_s,wave_steepness,spectrum,gamma,spreading_s,hs_m,tp_s,sea_"
         "weight";
    for (const io::Criterion& k : criteria.criteria) c << "," << k.label();
    c << ",all_pass,operability_index,limiting_criterion\n";
    for (const io::OperabilityRow& r : res.rows) {
      for (std::size_t q = 0; q < ns; ++q) {
        c << spec.hulls[r.hull].name << "," << g(spec.headings_deg[r.heading]) << ","
          << g(spec.froude_numbers[r.froude]) << "," << g(r.speed) << ","
          << g(spec.wave_steepness[r.steepness]) << "," << o.spectrum << ","
          << (o.spectrum == "jonswap" ? g(o.gamma) : "") << "," << g(o.spreading) << "," << g(req.seas[q].hs)
          << "," << g(req.seas[q].tp) << "," << g(req.weights[q]);
        bool all = !r.values.empty();
        for (std::size_t k = 0; k < nc; ++k) {
          if (r.values.empty()) {
            c << ",";
          } else {
            c << "," << g(r.values[q][k].value);
            all = all && r.values[q][k].pass;
          }
        }
        c << ","
          << (r.values.empty() ? ""
              : all            ? "1"
                               : "0")
          << "," << (std::isnan(r.index) ? "" : g(r.index)) << ","
          << (r.limiting >= 0 ? criteria.criteria[static_cast<std::size_t>(r.limiting)].label() : "") << "\n";
      }
    }
    io::write_file_atomically(o.out_csv, c.str());
    std::cerr << "wrote " << o.out_csv << "\n";
  }

  if (!o.plot.empty()) {
    std::size_t hull = 0, steep = 0;
    for (std::size_t i = 0; i < spec.hulls.size(); ++i)
      if (spec.hulls[i].name == o.plot_hull) hull = i;
    if (!std::isnan(o.plot_steepness)) {
      bool found = false;
      for (std::size_t i = 0; i < spec.wave_steepness.size(); ++i)
        if (std::abs(spec.wave_steepness[i] - o.plot_steepness) < 1e-9) steep = i, found = true;
      if (!found)
        throw io::ConfigError("--plot-steepness " + g(o.plot_steepness) +
                              ": not on the store's wave_steepness axis");
    }
    io::OperabilityPolar p;
    p.headings_deg = spec.headings_deg;
    p.index.assign(spec.headings_deg.size(), std::vector<double>(spec.froude_numbers.size(), std::nan("")));
    p.limiting.assign(spec.headings_deg.size(), std::vector<int>(spec.froude_numbers.size(), 0));
    double lpp = 0.0;
    for (const io::NumericAttribute& a : spec.hulls[hull].attributes)
      if (a.name == "Lpp") lpp = a.value;
    for (std::size_t f = 0; f < spec.froude_numbers.size(); ++f) {
      const double v = spec.froude_numbers[f] * std::sqrt(spec.gravity * lpp);
      char b[96];
      std::snprintf(b, sizeof b, "Fn %g, %.3g m/s (%.3g kn)", spec.froude_numbers[f], v, v * 3600.0 / 1852.0);
      p.ring_labels.push_back(b);
    }
    for (const io::OperabilityRow& r : res.rows) {
      if (r.hull != hull || r.steepness != steep) continue;
      p.index[r.heading][r.froude] = r.index;
      p.limiting[r.heading][r.froude] = r.limiting + 1;
    }
    for (const io::Criterion& k : criteria.criteria) p.criteria.push_back(limit_text(k));
    p.title = "Operability: " + spec.hulls[hull].name + ", criteria " + criteria.name;
    std::string sea_text = ns == 1
                               ? "Hs " + g(req.seas[0].hs) + " m, Tp " + g(req.seas[0].tp) + " s"
                               : std::to_string(ns) + " sea states (" +
                                     (o.scatter.empty() ? "Hs x Tp, equal weights" : "scatter table") + ")";
    p.subtitle =
        (o.spectrum == "jonswap" ? "JONSWAP (gamma " + g(o.gamma) + ")" : std::string("Bretschneider")) +
        ", " + sea_text + ", " +
        (o.spreading > 0 ? "cos^" + g(2 * o.spreading) + " spreading" : "long-crested") + ", lambda/H " +
        g(spec.wave_steepness[steep]) + "; port half mirrored";
    io::write_file_atomically(o.plot, io::operability_polar_svg(p));
    std::cerr << "wrote " << o.plot << "\n";
  }

  if (!o.no_store) {
    io::OperabilityTable t;
    t.name = criteria.name;
    t.criteria_file = o.criteria;
    t.criteria_source = criteria.source;
    t.spectrum = o.spectrum;
    t.gamma = o.spectrum == "jonswap" ? o.gamma : std::nan("");
    t.spreading = o.spreading;
    for (const io::Criterion& k : criteria.criteria)
      t.criteria.push_back(k.label()), t.limits.push_back(k.limit);
    for (std::size_t q = 0; q < ns; ++q) t.hs.push_back(req.seas[q].hs), t.tp.push_back(req.seas[q].tp);
    t.weight = req.weights;
    // Rows come in (hull, Froude, steepness, heading) order; the store's is (hull, heading, Froude,
    // steepness).
    const std::size_t nh = spec.headings_deg.size(), nf = spec.froude_numbers.size(),
                      nl = spec.wave_steepness.size();
    const std::size_t n = spec.hulls.size() * nh * nf * nl;
    t.index.assign(n, std::nan(""));
    t.limiting.assign(n, -1.0);
    t.value.assign(n * ns * nc, std::nan(""));
    for (const io::OperabilityRow& r : res.rows) {
      const std::size_t i = ((r.hull * nh + r.heading) * nf + r.froude) * nl + r.steepness;
      t.index[i] = r.index;
      t.limiting[i] = r.limiting;
      for (std::size_t q = 0; q < r.values.size(); ++q)
        for (std::size_t k = 0; k < nc; ++k) t.value[(i * ns + q) * nc + k] = r.values[q][k].value;
    }
    io::write_operability(o.store, t);
    std::cerr << "wrote group /operability/" << criteria.name << " to " << o.store << "\n";
  }
}

}  // namespace

void add_operability_command(CLI::App& app) {
  auto opts = std::make_shared<OperabilityCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "operability", "Seakeeping criteria in irregular seas and the operability index per heading and speed");
  cmd->add_option("store", opts->store, "Store written by `seasweep sweep`")->required();
  cmd->add_option("--criteria", opts->criteria, "Criteria TOML file (configs/criteria/)")->required();
  cmd->add_option("--hs", opts->hs, "Significant wave heights [m]");
  cmd->add_option("--tp", opts->tp, "Peak periods [s]; every Hs x Tp pair is a sea state of equal weight");
  cmd->add_option("--scatter", opts->scatter,
                  "Instead of --hs/--tp: CSV with columns hs_m, tp_s, probability (normalised by their sum)");
  cmd->add_option("--spectrum", opts->spectrum, "jonswap or bretschneider")->capture_default_str();
  cmd->add_option("--gamma", opts->gamma, "JONSWAP peak enhancement")->capture_default_str();
  cmd->add_option("--spreading", opts->spreading, "cos^2s spreading exponent s; 0: long-crested")
      ->capture_default_str();
  cmd->add_option("--out-csv", opts->out_csv, "Table of every criterion value per condition and sea state");
  cmd->add_option("--plot", opts->plot, "Polar diagram of the operability index (SVG)");
  cmd->add_option("--plot-hull", opts->plot_hull, "Hull of the diagram (default: the first)");
  cmd->add_option("--plot-steepness", opts->plot_steepness,
                  "Wave steepness of the diagram (default: the first)");
  cmd->add_flag("--no-store", opts->no_store, "Do not write /operability/<name> into the store");
  cmd->footer(
      "Example:\n  seasweep operability configs/sweeps/quickstart.h5 --criteria "
      "configs/criteria/nordforsk-1987-merchant.toml "
      "--spectrum jonswap --hs 0.1 --tp 1.4 --out-csv op.csv --plot op.svg\n"
      "The index is the weighted fraction of the sea states in which every criterion holds "
      "(docs/user-guide.md).");
  cmd->callback([opts] { run_operability(*opts); });
}

}  // namespace seasweep::apps
