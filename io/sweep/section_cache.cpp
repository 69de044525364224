#include "io/sweep/section_cache.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/strip/hull_section_table.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "io/hash/sha256.hpp"
#include "io/store/schema.hpp"

namespace seasweep::io {
namespace {

constexpr const char* kMagic = "SEASWEEP-SECTION-CELLS 1";
constexpr const char* kRebuild =
    "rebuild it with `seasweep sections CONFIG --cache DIR` (the sweep's config)";

// Native doubles and counts, appended to / read from a byte string. The cache is a scratch file of
// one machine (or one cluster of the same architecture), like the HDF5 store's native types.
class Writer {
 public:
  void number(double x) { raw(&x, sizeof x); }
  void count(std::size_t n) {
    const std::uint64_t v = n;
    raw(&v, sizeof v);
  }
  void complex(std::complex<double> c) {
    number(c.real());
    number(c.imag());
  }
  void point(engine::Point2 p) {
    number(p.y);
    number(p.z);
  }
  void vector(const Eigen::VectorXcd& v) {
    count(static_cast<std::size_t>(v.size()));
    for (Eigen::Index i = 0; i < v.size(); ++i) complex(v[i]);
  }
  void doubles(const std::vector<double>& v) {
    count(v.size());
    for (double x : v) number(x);
  }
  void panels(const std::vector<engine::Panel>& v) {
    count(v.size());
    for (const engine::Panel& p : v) {
      point(p.start);
      point(p.end);
      point(p.mid);
      number(p.length);
      point(p.tangent);
      point(p.normal);
    }
  }
  const std::string& bytes() const { return bytes_; }

 private:
  void raw(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  std::string bytes_;
};

class Reader {
 public:
  Reader(const std::string& bytes, std::string path) : bytes_(bytes), path_(std::move(path)) {}
  double number() {
    double x;
    raw(&x, sizeof x);
    return x;
  }
  std::size_t count() {
    std::uint64_t v;
    raw(&v, sizeof v);
    if (v > bytes_.size()) damaged();  // no count can exceed the bytes that would hold its items
    return static_cast<std::size_t>(v);
  }
  std::complex<double> complex() {
    const double re = number();
    return {re, number()};
  }
  engine::Point2 point() {
    const double y = number();
    return {y, number()};
  }
  Eigen::VectorXcd vector() {
    Eigen::VectorXcd v(static_cast<Eigen::Index>(count()));
    for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = complex();
    return v;
  }
  std::vector<double> doubles() {
    std::vector<double> v(count());
    for (double& x : v) x = number();
    return v;
  }
  std::vector<engine::Panel> panels() {
    std::vector<engine::Panel> v(count());
    for (engine::Panel& p : v) {
      p.start = point();
      p.end = point();
      p.mid = point();
      p.length = number();
      p.tangent = point();
      p.normal = point();
    }
    return v;
  }
  bool done() const { return at_ == bytes_.size(); }
  [[noreturn]] void damaged() const {
    throw ConfigError(path_ +
                      ": the section cache is damaged (its data end early or do not match their checksum); " +
                      kRebuild);
  }

 private:
  void raw(void* p, std::size_t n) {
    if (bytes_.size() - at_ < n) damaged();
    std::memcpy(p, bytes_.data() + at_, n);
    at_ += n;
  }
  const std::string& bytes_;
  std::string path_;
  std::size_t at_ = 0;
};

void write_cell(Writer& w, const engine::SectionCell& c) {
  const engine::SectionSolution& s = c.solution;
  w.number(s.omega);
  w.number(s.wavenumber);
  for (double x :
       {s.coefficients.a22, s.coefficients.a33, s.coefficients.a44, s.coefficients.a24, s.coefficients.a42,
        s.coefficients.b22, s.coefficients.b33, s.coefficients.b44, s.coefficients.b24, s.coefficients.b42})
    w.number(x);
  w.panels(s.panels);
  w.panels(s.lid);
  w.number(s.lid_depth);
  for (const Eigen::VectorXcd* v :
       {&s.psi_sway, &s.psi_heave, &s.psi_roll, &s.sigma_sway, &s.sigma_heave, &s.sigma_roll})
    w.vector(*v);
  w.complex(s.wave_sway);
  w.complex(s.wave_heave);
  w.complex(s.wave_roll);
  w.number(s.condition_symmetric);
  w.number(s.condition_antisymmetric);
  w.doubles(s.rule.nodes);
  w.doubles(s.rule.weights);
  w.count(static_cast<std::size_t>(s.method));
  w.count(c.offset_potentials.size());
  for (const engine::ModePotentials& m : c.offset_potentials) {
    w.complex(m.sway);
    w.complex(m.heave);
    w.complex(m.roll);
  }
}

engine::SectionCell read_cell(Reader& r) {
  engine::SectionCell c;
  engine::SectionSolution& s = c.solution;
  s.omega = r.number();
  s.wavenumber = r.number();
  for (double* x : {&s.coefficients.a22, &s.coefficients.a33, &s.coefficients.a44, &s.coefficients.a24,
                    &s.coefficients.a42, &s.coefficients.b22, &s.coefficients.b33, &s.coefficients.b44,
                    &s.coefficients.b24, &s.coefficients.b42})
    *x = r.number();
  s.panels = r.panels();
  s.lid = r.panels();
  s.lid_depth = r.number();
  for (Eigen::VectorXcd* v :
       {&s.psi_sway, &s.psi_heave, &s.psi_roll, &s.sigma_sway, &s.sigma_heave, &s.sigma_roll})
    *v = r.vector();
  s.wave_sway = r.complex();
  s.wave_heave = r.complex();
  s.wave_roll = r.complex();
  s.condition_symmetric = r.number();
  s.condition_antisymmetric = r.number();
  s.rule.nodes = r.doubles();
  s.rule.weights = r.doubles();
  const std::size_t method = r.count();
  if (method > static_cast<std::size_t>(engine::CloseFitMethod::fast)) r.damaged();
  s.method = static_cast<engine::CloseFitMethod>(method);
  c.offset_potentials.resize(r.count());
  for (engine::ModePotentials& m : c.offset_potentials) {
    m.sway = r.complex();
    m.heave = r.complex();
    m.roll = r.complex();
  }
  return c;
}

std::string header_value(std::istream& in, const std::string& name, const std::string& path) {
  std::string line;
  if (!std::getline(in, line) || line.rfind(name + " ", 0) != 0) {
    throw ConfigError(path + ": not a SeaSweep section cache (no '" + name + "' line in its header); " +
                      kRebuild);
  }
  return line.substr(name.size() + 1);
}

}  // namespace

std::string section_cache_key(const engine::ShipModel& ship, const std::string& hull_sha256,
                              const engine::CloseFitOptions& options) {
  // The input section_table_builder() gives the solver (engine/condition/prepared_hull.cpp).
  const engine::SectionTableInput in = engine::section_table_input(
      ship.hull, engine::section_frequency_grid(ship.hull, ship.options.frequency_grid),
      ship.options.irregular_frequencies, options);
  Writer w;
  w.count(in.contours.size());
  for (std::size_t i = 0; i < in.contours.size(); ++i) {
    w.count(static_cast<std::size_t>(in.kinds[i]));
    w.count(in.contours[i].size());
    for (const engine::Point2& p : in.contours[i]) w.point(p);
  }
  w.doubles(in.omegas);
  w.number(in.density);
  w.number(in.gravity);
  const engine::CloseFitOptions& o = in.options;
  w.count(static_cast<std::size_t>(o.method));
  w.count(static_cast<std::size_t>(o.panels_per_segment));
  w.count(static_cast<std::size_t>(o.spacing));
  w.count(static_cast<std::size_t>(o.irregular));
  w.number(o.lid.omega_max);
  w.number(o.lid.depth);
  w.number(o.lid.max_depth_fraction);
  w.count(static_cast<std::size_t>(o.lid.panels));
  w.count(static_cast<std::size_t>(o.gauss_points));
  return sha256_hex(std::string(kMagic) + "\n" + SEASWEEP_VERSION + "\n" + hull_sha256 + "\n" +
                    sha256_hex(w.bytes()));
}

std::string section_cache_path(const std::string& dir, const std::string& hull_name) {
  return (std::filesystem::path(dir) / (group_name(hull_name) + ".sections")).string();
}

void write_section_cache(const std::string& path, const std::string& hull_name, const std::string& key,
                         const std::vector<engine::SectionCell>& cells) {
  Writer w;
  for (const engine::SectionCell& c : cells) write_cell(w, c);
  AtomicFile out(path);
  out.stream() << kMagic << "\nhull " << hull_name << "\nkey " << key << "\ncells " << cells.size()
               << "\nbytes " << w.bytes().size() << "\nsha256 " << sha256_hex(w.bytes()) << "\n";
  out.stream().write(w.bytes().data(), static_cast<std::streamsize>(w.bytes().size()));
  out.commit();
}

std::vector<engine::SectionCell> read_section_cache(const std::string& path, const std::string& hull_name,
                                                    const std::string& key, std::size_t count) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ConfigError(path + ": no section cache for hull '" + hull_name + "' (" + std::strerror(errno) +
                      "); build it with " + "`seasweep sections CONFIG --cache DIR` first");
  }
  std::string magic;
  std::getline(in, magic);
  if (magic != kMagic)
    throw ConfigError(path + ": not a SeaSweep section cache (it does not start with '" + kMagic + "'); " +
                      kRebuild);
  const std::string hull = header_value(in, "hull", path);
  const std::string stored_key = header_value(in, "key", path);
  const std::string cells = header_value(in, "cells", path);
  const std::string bytes = header_value(in, "bytes", path);
  const std::string digest = header_value(in, "sha256", path);
  if (hull != hull_name || stored_key != key) {
    throw ConfigError(path + ": this section cache was built for hull '" + hull + "' with key " +
                      stored_key.substr(0, 16) + "..., but this sweep's hull '" + hull_name + "' needs key " +
                      key.substr(0, 16) +
                      "... (the hull file, the [numerics] or the program version differ); " + kRebuild);
  }
  std::string payload((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Reader r(payload, path);
  if (cells != std::to_string(count) || bytes != std::to_string(payload.size()) ||
      sha256_hex(payload) != digest)
    r.damaged();
  std::vector<engine::SectionCell> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) out.push_back(read_cell(r));
  if (!r.done()) r.damaged();
  return out;
}

}  // namespace seasweep::io
