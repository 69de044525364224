// The safety net of issue #17 item 3: the benchmark sweep (tests/data/benchmark-reference/, with
// loads, pressures and coefficients) still gives the store made before the speed work, to 0.5 % of
// each variable's scale; and one and two threads give byte-identical stores.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "io/config/sweep_config.hpp"
#include "io/store/reader.hpp"
#include "io/store/schema.hpp"
#include "io/sweep/sweep_runner.hpp"

namespace seasweep::io {
namespace {

namespace fs = std::filesystem;

const fs::path kFolder = fs::path(SEASWEEP_SOURCE_DIR) / "tests" / "data" / "benchmark-reference";

// Issue #17 item 3: every transfer function and load within 0.5 % of its scale (below).
constexpr double kReferenceAgreement = 0.005;

// The sweep of the reference config into a fresh store in the temp folder, on `threads` threads.
std::string run_reference_config(int threads) {
  const SweepConfig config = read_sweep_config((kFolder / "benchmark-reference.toml").string());
  SweepRequest request;
  request.store = (fs::temp_directory_path() / ("seasweep-benchmark-reference-" + std::to_string(::getpid()) +
                                                "-" + std::to_string(threads) + ".h5"))
                      .string();
  request.overwrite = true;
  request.threads = threads;
  run_sweep_to_store(config, request);
  return request.store;
}

// The stores of one and two threads, made once for all tests.
class BenchmarkReference : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    one_ = new std::string(run_reference_config(1));
    two_ = new std::string(run_reference_config(2));
  }
  static void TearDownTestSuite() {
    fs::remove(*one_);
    fs::remove(*two_);
    delete one_;
    delete two_;
  }
  static std::string* one_;
  static std::string* two_;
};
std::string* BenchmarkReference::one_ = nullptr;
std::string* BenchmarkReference::two_ = nullptr;

// How a compared variable's values of one condition are laid out: [wavelength][m][complex], with
// `inner` values m per wavelength. Each m belongs to a component with its own scale: the DOF of a
// motion or force, the load component, one for all pressures; a 6x6 matrix entry (i, j) has the
// scale sqrt(S_ii S_jj) of its diagonal entries' largest values (the entries mix units).
struct Layout {
  std::string variable;
  std::size_t inner = 0;
  bool is_complex = true;
  enum class Component { dof, load, single, matrix } component = Component::dof;
};

std::size_t component_of(const Layout& l, std::size_t m) {
  switch (l.component) {
    case Layout::Component::load:
      return m % 5;
    case Layout::Component::single:
      return 0;
    default:
      return m;
  }
}

std::string describe(const Layout& l, std::size_t m) {
  static const char* dof[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  static const char* load[] = {"V2", "V3", "V4", "V5", "V6"};
  switch (l.component) {
    case Layout::Component::dof:
      return dof[m];
    case Layout::Component::load:
      return std::string(load[m % 5]) + " at cut " + std::to_string(m / 5 + 1);
    case Layout::Component::single:
      return "point " + std::to_string(m + 1);
    case Layout::Component::matrix:
      return std::string(dof[m / 6]) + "-" + dof[m % 6];
  }
  return {};
}

std::vector<Layout> compared_layouts(const StoreSpec& spec) {
  const std::size_t cuts = spec.hulls.front().cut_x.size(),
                    points = spec.hulls.front().pressure_point_x.size();
  return {{"motion", 6, true, Layout::Component::dof},
          {"excitation", 6, true, Layout::Component::dof},
          {"sectional_load", cuts * 5, true, Layout::Component::load},
          {"pressure", points, true, Layout::Component::single},
          {"added_mass", 36, false, Layout::Component::matrix},
          {"damping", 36, false, Layout::Component::matrix}};
}

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", x);
  return text;
}

double magnitude(const std::vector<double>& v, std::size_t i, bool is_complex) {
  return is_complex ? std::hypot(v[2 * i], v[2 * i + 1]) : std::abs(v[i]);
}

double difference(const std::vector<double>& a, const std::vector<double>& b, std::size_t i,
                  bool is_complex) {
  return is_complex ? std::hypot(a[2 * i] - b[2 * i], a[2 * i + 1] - b[2 * i + 1]) : std::abs(a[i] - b[i]);
}

TEST_F(BenchmarkReference, TheStoreReproducesTheReferenceStoreInEveryTransferFunctionAndLoad) {
  const StoreReader reference((kFolder / "benchmark-reference.h5").string());
  const StoreReader now(*two_);
  const StoreSpec& spec = reference.spec();
  ASSERT_EQ(now.spec().headings_deg, spec.headings_deg);
  ASSERT_EQ(now.spec().froude_numbers, spec.froude_numbers);
  ASSERT_EQ(now.spec().wavelength_ratios, spec.wavelength_ratios);
  ASSERT_TRUE(spec.loads && spec.pressures && spec.coefficients);
  const std::size_t conditions = reference.grid().size(), wavelengths = spec.wavelength_ratios.size();
  const std::vector<std::int8_t> status_ref = reference.status(), status_now = now.status();
  for (std::size_t id = 0; id < conditions; ++id) {
    ASSERT_GT(status_ref[id], 0) << condition_label(spec, id);
    EXPECT_GT(status_now[id], 0) << condition_label(spec, id) << ": " << now.text("message", id);
  }
  // With irregular_frequencies = "lid" (the benchmark's treatment) the lid removes the irregular
  // frequencies from both solutions (docs/validation-section.md), so no wavelength is excluded.
  for (const Layout& layout : compared_layouts(spec)) {
    std::vector<std::vector<double>> ref(conditions), got(conditions);
    for (std::size_t id = 0; id < conditions; ++id) {
      ref[id] = reference.values(layout.variable, id);
      got[id] = now.values(layout.variable, id);
      ASSERT_EQ(got[id].size(), ref[id].size()) << layout.variable;
      ASSERT_EQ(ref[id].size(), wavelengths * layout.inner * (layout.is_complex ? 2 : 1)) << layout.variable;
    }
    std::map<std::size_t, double> largest;  // per component
    for (std::size_t id = 0; id < conditions; ++id)
      for (std::size_t i = 0; i < wavelengths * layout.inner; ++i) {
        double& s = largest[component_of(layout, i % layout.inner)];
        s = std::max(s, magnitude(ref[id], i, layout.is_complex));
      }
    const auto scale = [&](std::size_t m) {
      return layout.component == Layout::Component::matrix
                 ? std::sqrt(largest[(m / 6) * 7] * largest[(m % 6) * 7])
                 : largest[component_of(layout, m)];
    };
    std::map<std::size_t, double> worst;  // relative to the scale, per component
    std::size_t failures = 0;
    for (std::size_t id = 0; id < conditions; ++id) {
      for (std::size_t w = 0; w < wavelengths; ++w) {
        for (std::size_t m = 0; m < layout.inner; ++m) {
          const std::size_t i = w * layout.inner + m;
          const double d = difference(got[id], ref[id], i, layout.is_complex), s = scale(m);
          const double relative = s > 0.0 ? d / s : (d > 0.0 || std::isnan(d) ? INFINITY : 0.0);
          double& wc = worst[layout.component == Layout::Component::matrix ? m : component_of(layout, m)];
          wc = std::max(wc, std::isnan(relative) ? INFINITY : relative);
          if (!(relative <= kReferenceAgreement) && ++failures <= 10) {
            ADD_FAILURE() << layout.variable << " " << describe(layout, m) << ", "
                          << condition_label(spec, id) << ", lambda/L " << number(spec.wavelength_ratios[w])
                          << ": |now - reference| = " << number(d) << ", scale " << number(s) << " ("
                          << number(100.0 * relative) << " %)";
          }
        }
      }
    }
    EXPECT_EQ(failures, 0u) << layout.variable << ": " << failures << " values beyond "
                            << 100.0 * kReferenceAgreement << " % of their scale";
    double all = 0.0;
    std::string where;
    for (const auto& [m, r] : worst)
      if (r >= all) {
        all = r;
        where = describe(layout, m);
      }
    std::printf("%-11s largest difference %.2e of the scale (%s)\n", layout.variable.c_str(), all,
                where.c_str());
  }
}

TEST_F(BenchmarkReference, OneAndTwoThreadsGiveByteIdenticalStores) {
  const StoreReader a(*one_), b(*two_);
  const StoreSpec& spec = a.spec();
  std::size_t compared = 0;
  for (const VariableDescriptor& v : condition_variables()) {
    if (!v.is_enabled(spec)) continue;
    for (std::size_t id = 0; id < a.grid().size(); ++id) {
      if (v.values) {
        const std::vector<double> x = a.values(v.name, id), y = b.values(v.name, id);
        ASSERT_EQ(x.size(), y.size()) << v.name;
        EXPECT_EQ(std::memcmp(x.data(), y.data(), x.size() * sizeof(double)), 0)
            << v.name << " differs between 1 and 2 threads at " << condition_label(spec, id);
      } else {
        EXPECT_EQ(a.text(v.name, id), b.text(v.name, id)) << v.name << " at " << condition_label(spec, id);
      }
      ++compared;
    }
  }
  EXPECT_GT(compared, 0u);
}

}  // namespace
}  // namespace seasweep::io
