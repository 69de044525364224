// The motions at points, the relative motion and the added resistance as a sweep stores them
// (docs/store-schema.md): read back from a store written by a sweep and checked against the stored
// six motions by the closed form of rigid-body kinematics (docs/theory/point-motion.md §1-2),
// against the long-wave limit, and against the engine's added-resistance function; and a resumed
// store with points against an uninterrupted one.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <atomic>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "engine/condition/prepared_hull.hpp"
#include "engine/condition/solve_condition.hpp"
#include "engine/strip/added_resistance.hpp"
#include "io/config/sweep_config.hpp"
#include "io/errors.hpp"
#include "io/operability/criteria.hpp"
#include "io/operability/operability.hpp"
#include "io/store/reader.hpp"
#include "io/sweep/sweep_runner.hpp"
#include "tests/store_fixture/store_test_support.hpp"

namespace seasweep::io {
namespace {

using cd = std::complex<double>;
using Vector3cd = Eigen::Matrix<cd, 3, 1>;

// The closed form and the store both multiply a few doubles: agreement to round-off.
constexpr double kRoundOff = 1e-12;
// Long waves: the ship follows the wave, the terms k x of the wave and of heave, pitch and roll
// cancel, and the relative motion is O(k T) + O((k Lpp)^2) (docs/theory/point-motion.md §4): below (k Lpp)^2
// at lambda/Lpp = 100, and smaller there than at lambda/Lpp = 50. (It falls by 2.3-2.7 in head and bow seas,
// and in beam seas by 2.7-3.4 at Fn 0 but 1.4-1.6 at Fn 0.2, where it is 5e-5 of the wave.)
constexpr double kLongWaveRatio = 100.0;
constexpr double kHalfLongWaveRatio = 50.0;
constexpr double kMinimumFallOnDoubling = 1.2;

const char* kPoints = R"(
[[points]]
name = "bridge"
x_from_fp_m = 0.9
y_m = 0.1
z_m = 0.3
roles = ["motion"]

[[points]]
name = "bow keel"
x_from_fp_m = 0.15
y_m = 0.0
z_m = -0.18
roles = ["motion", "relative"]

[[points]]
name = "deck edge"
x_from_fp_m = 0.3
y_m = 0.14
z_m = 0.1
roles = ["relative"]
)";

std::string write_config(const testing::TempDir& dir, const std::string& points = kPoints,
                         const std::string& name = "points.toml") {
  const std::string path = dir.file(name);
  std::ofstream(path)
      << "[sweep]\nhulls = [\"" SEASWEEP_SOURCE_DIR
         "/configs/hulls/wigley-1-41.toml\"]\nstore = \"points.h5\"\n\n"
         "[conditions]\nheadings_deg = [180.0, 135.0, 90.0]\nfroude_numbers = [0.0, 0.2]\nwave_steepness = "
         "[50.0]\n"
         "wavelength_ratios = [0.5, 1.0, 1.25, 2.0, 50.0, 100.0]\n\n[numerics]\nfrequency_count = 16\n"
      << points;
  return path;
}

std::string sweep(const SweepConfig& config, const std::string& store,
                  const std::atomic<bool>* stop = nullptr,
                  std::function<void(std::size_t, std::size_t)> progress = {}, bool resume = false) {
  SweepRequest request;
  request.store = store;
  request.threads = 1;
  request.stop = stop;
  request.progress = std::move(progress);
  request.resume = resume;
  run_sweep_to_store(config, request);
  return store;
}

double attribute(const HullInfo& h, const std::string& name) {
  for (const NumericAttribute& a : h.attributes)
    if (a.name == name) return a.value;
  ADD_FAILURE() << "no attribute " << name;
  return std::nan("");
}

void expect_close(cd a, cd b, const std::string& what) {
  EXPECT_LE(std::abs(a - b), kRoundOff * (1.0 + std::abs(b))) << what << ": " << a << " vs " << b;
}

class StoredPointOutputs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir = new testing::TempDir;
    config = new SweepConfig(read_sweep_config(write_config(*dir)));
    store = new std::string(sweep(*config, dir->file("whole.h5")));
  }
  static void TearDownTestSuite() {
    delete store;
    delete config;
    delete dir;
  }
  static testing::TempDir* dir;
  static SweepConfig* config;
  static std::string* store;
};
testing::TempDir* StoredPointOutputs::dir = nullptr;
SweepConfig* StoredPointOutputs::config = nullptr;
std::string* StoredPointOutputs::store = nullptr;

TEST_F(StoredPointOutputs, ThePointCoordinatesAreStoredInTheProgramFrameWithTheirRoles) {
  const StoreReader r(*store);
  const HullInfo& h = r.spec().hulls.at(0);
  const double origin = attribute(h, "origin_from_fp");
  EXPECT_EQ(h.point_name, (std::vector<std::string>{"bridge", "bow keel", "deck edge"}));
  EXPECT_EQ(h.point_roles, (std::vector<std::string>{"motion", "motion relative", "relative"}));
  EXPECT_EQ(h.point_x, (std::vector<double>{0.9 - origin, 0.15 - origin, 0.3 - origin}));
  EXPECT_EQ(h.point_y, (std::vector<double>{0.1, 0.0, 0.14}));
  EXPECT_EQ(h.point_z, (std::vector<double>{0.3, -0.18, 0.1}));
}

TEST_F(StoredPointOutputs, StoredPointMotionsAreTheRigidBodyKinematicsOfTheStoredSixMotions) {
  const StoreReader r(*store);
  const HullInfo& h = r.spec().hulls.at(0);
  const std::size_t nw = r.spec().wavelength_ratios.size(), np = h.point_name.size();
  std::size_t checked = 0;
  for (std::size_t id = 0; id < r.grid().size(); ++id) {
    const StoredCondition c = r.condition(id);
    ASSERT_TRUE(c.done);
    ASSERT_GT(static_cast<int>(c.status), 0) << c.message;
    ASSERT_EQ(c.point_motion.size(), nw * np * 9);
    for (std::size_t w = 0; w < nw; ++w) {
      const cd* m = &c.motion[w * 6];
      const double k = c.wavenumber[w], we = c.encounter_frequency[w];
      // X = xi + theta x r with theta = k times the stored rotations (per wave slope), written out
      // (Eigen's cross() conjugates complex results).
      const cd t4 = k * m[3], t5 = k * m[4], t6 = k * m[5];
      for (std::size_t p = 0; p < np; ++p) {
        const cd* stored = &c.point_motion[(w * np + p) * 9];
        if (h.point_roles[p].find("motion") == std::string::npos) {
          for (int i = 0; i < 9; ++i) EXPECT_TRUE(std::isnan(stored[i].real())) << h.point_name[p];
          continue;
        }
        const double px = h.point_x[p], py = h.point_y[p], pz = h.point_z[p];
        const Vector3cd x(m[0] + t5 * pz - t6 * py, m[1] + t6 * px - t4 * pz, m[2] + t4 * py - t5 * px);
        for (int i = 0; i < 3; ++i) {
          const std::string what =
              h.point_name[p] + " condition " + std::to_string(id) + " w " + std::to_string(w);
          expect_close(stored[i], x(i), what + " displacement");
          expect_close(stored[3 + i], cd(0.0, we) * x(i), what + " velocity");
          expect_close(stored[6 + i], -we * we * x(i), what + " acceleration");
        }
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, r.grid().size() * nw * 2);
}

TEST_F(StoredPointOutputs, StoredRelativeMotionIsTheIncidentWaveMinusTheStoredVerticalMotion) {
  const StoreReader r(*store);
  const HullInfo& h = r.spec().hulls.at(0);
  const std::size_t nw = r.spec().wavelength_ratios.size(), np = h.point_name.size();
  for (std::size_t id = 0; id < r.grid().size(); ++id) {
    const StoredCondition c = r.condition(id);
    const double mu = c.condition.heading_deg * std::numbers::pi / 180.0;
    for (std::size_t w = 0; w < nw; ++w) {
      const cd* m = &c.motion[w * 6];
      const double k = c.wavenumber[w];
      for (std::size_t p = 0; p < np; ++p) {
        const cd stored = c.relative_motion[w * np + p];
        if (h.point_roles[p].find("relative") == std::string::npos) {
          EXPECT_TRUE(std::isnan(stored.real())) << h.point_name[p];
          continue;
        }
        // The wave travels along (cos mu, sin mu) reversed in the program frame (docs/conventions.md):
        // zeta = exp(i k (x cos mu + y sin mu)); X_z = heave + roll y - pitch x.
        const double x = h.point_x[p], y = h.point_y[p];
        const cd zeta = std::exp(cd(0.0, k * (x * std::cos(mu) + y * std::sin(mu))));
        expect_close(stored, zeta - (m[2] + k * m[3] * y - k * m[4] * x),
                     h.point_name[p] + " condition " + std::to_string(id));
      }
    }
  }
}

TEST_F(StoredPointOutputs, StoredRelativeMotionVanishesInLongWaves) {
  const StoreReader r(*store);
  const HullInfo& h = r.spec().hulls.at(0);
  const std::vector<double>& ratios = r.spec().wavelength_ratios;
  const std::size_t np = h.point_name.size(), w = ratios.size() - 1;
  ASSERT_EQ(ratios[w], kLongWaveRatio);
  ASSERT_EQ(ratios[w - 1], kHalfLongWaveRatio);
  const double lpp = attribute(h, "Lpp");
  for (std::size_t id = 0; id < r.grid().size(); ++id) {
    const StoredCondition c = r.condition(id);
    const double k_lpp = c.wavenumber[w] * lpp;
    for (std::size_t p = 0; p < np; ++p) {
      if (h.point_roles[p].find("relative") == std::string::npos) continue;
      const double rel = std::abs(c.relative_motion[w * np + p]),
                   half = std::abs(c.relative_motion[(w - 1) * np + p]);
      const std::string what = h.point_name[p] + " heading " + std::to_string(c.condition.heading_deg) +
                               " Fn " + std::to_string(c.condition.froude_number);
      EXPECT_LT(rel, k_lpp * k_lpp) << what;
      EXPECT_GT(half / rel, kMinimumFallOnDoubling) << what;
    }
  }
}

TEST_F(StoredPointOutputs, StoredAddedResistanceIsTheGerritsmaBeukelmanFunctionOfTheSameWavelengths) {
  const StoreReader r(*store);
  const std::vector<engine::ShipModel> ships = sweep_ships(*config);
  const engine::PreparedHull hull = engine::prepare_hull(ships[0], config->section_options);
  const std::vector<double> drafts = engine::sectional_mean_drafts(ships[0].hull);
  std::size_t finite = 0;
  for (std::size_t id = 0; id < r.grid().size(); ++id) {
    const StoredCondition c = r.condition(id);
    std::vector<std::string> warnings;
    std::vector<engine::WavelengthState> states = engine::assemble_wavelengths(
        hull.model, hull.table, c.condition, r.spec().wavelength_ratios,
        {config->solve_options.low_encounter_frequency, config->solve_options.minimum_encounter_frequency},
        warnings);
    ASSERT_EQ(c.added_resistance.size(), states.size());
    for (std::size_t w = 0; w < states.size(); ++w) {
      if (states[w].computed) engine::solve_vertical(states[w]);
      const double expected = engine::gerritsma_beukelman(states[w], hull.model, drafts).coefficient;
      if (std::isnan(expected)) {
        EXPECT_TRUE(std::isnan(c.added_resistance[w])) << id << " " << w;
      } else {
        EXPECT_NEAR(c.added_resistance[w], expected, kRoundOff * std::abs(expected)) << id << " " << w;
        ++finite;
      }
    }
  }
  EXPECT_GT(finite, 0u);
}

TEST_F(StoredPointOutputs, AResumedStoreWithPointsEqualsTheUninterruptedOne) {
  std::atomic<bool> stop{false};
  const std::string resumed = dir->file("resumed.h5");
  sweep(*config, resumed, &stop, [&](std::size_t done, std::size_t) {
    if (done >= 2) stop = true;
  });
  {
    const StoreReader partial(resumed);
    ASSERT_LT(partial.summary().done, partial.grid().size());
  }
  sweep(*config, resumed, nullptr, {}, true);
  const StoreReader a(*store), b(resumed);
  EXPECT_EQ(a.spec().hulls, b.spec().hulls);
  for (std::size_t id = 0; id < a.grid().size(); ++id) {
    for (const char* v : {"point_motion", "relative_motion", "added_resistance", "motion"}) {
      const std::vector<double> x = a.values(v, id), y = b.values(v, id);
      ASSERT_EQ(x.size(), y.size());
      for (std::size_t i = 0; i < x.size(); ++i) {
        EXPECT_TRUE(x[i] == y[i] || (std::isnan(x[i]) && std::isnan(y[i]))) << v << " " << id << " " << i;
      }
    }
  }
}

// Criteria on the three points, from the criteria file's [[points]] (`own_points`) or as
// `stored_point`s.
Criteria point_criteria(bool own_points) {
  const std::string suffix = own_points ? "_file" : "";
  std::string text = "schema = \"seasweep-criteria-1\"\nname = \"points\"\n";
  if (own_points) {
    text +=
        "[[points]]\nname = \"bridge_file\"\nx_from_fp_m = 0.9\ny_m = 0.1\nz_m = 0.3\n"
        "[[points]]\nname = \"bow keel_file\"\nx_from_fp_m = 0.15\ny_m = 0.0\nz_m = -0.18\n"
        "[[points]]\nname = \"deck edge_file\"\nx_from_fp_m = 0.3\ny_m = 0.14\nz_m = 0.1\n";
  }
  for (const auto& [quantity, point] :
       std::vector<std::pair<std::string, std::string>>{{"rms_vertical_acceleration_g", "bridge"},
                                                        {"rms_lateral_acceleration_g", "bridge"},
                                                        {"rms_vertical_acceleration_g", "bow keel"},
                                                        {"slamming_probability", "bow keel"},
                                                        {"deck_wetness_probability", "deck edge"}}) {
    text += "[[criteria]]\nquantity = \"" + quantity + "\"\n" + (own_points ? "point" : "stored_point") +
            " = \"" + point + suffix + "\"\nlimit = 0.5\n";
  }
  return parse_criteria(text, "points-criteria.toml");
}

TEST_F(StoredPointOutputs, OperabilityReadsAStoredPointAsTheSamePointGivenInTheCriteriaFile) {
  const StoreReader r(*store);
  for (double spreading :
       {0.0, 2.0}) {  // spreading: the port images of 135 deg, where the deck edge is mirrored
    OperabilityRequest request;
    request.seas = {{engine::SpectrumKind::jonswap, 0.05, 1.4, 3.3}};
    request.weights = {1.0};
    request.spreading = spreading;
    const OperabilityResult stored = evaluate_operability(r, *store, point_criteria(false), request);
    const OperabilityResult file = evaluate_operability(r, *store, point_criteria(true), request);
    ASSERT_EQ(stored.rows.size(), file.rows.size());
    std::size_t positive = 0;
    for (std::size_t i = 0; i < stored.rows.size(); ++i) {
      ASSERT_EQ(stored.rows[i].values.size(), 1u);
      for (std::size_t k = 0; k < stored.rows[i].values[0].size(); ++k) {
        const double a = stored.rows[i].values[0][k].value, b = file.rows[i].values[0][k].value;
        EXPECT_NEAR(a, b, kRoundOff * b) << "spreading " << spreading << " row " << i << " criterion " << k;
        positive += b > 0.0 ? 1 : 0;  // lateral acceleration is 0 in head seas
      }
    }
    EXPECT_GT(positive, stored.rows.size() * 3);
  }
}

TEST_F(StoredPointOutputs, OperabilityRefusesAnUnknownPointOrAStoredPointWithoutTheRole) {
  const StoreReader r(*store);
  OperabilityRequest request;
  request.seas = {{engine::SpectrumKind::jonswap, 0.05, 1.4, 3.3}};
  request.weights = {1.0};
  auto error_of = [&](const std::string& quantity, const std::string& point) {
    const Criteria c =
        parse_criteria("schema = \"seasweep-criteria-1\"\nname = \"x\"\n[[criteria]]\nquantity = \"" +
                           quantity + "\"\nstored_point = \"" + point + "\"\nlimit = 0.5\n",
                       "x.toml");
    try {
      evaluate_operability(r, *store, c, request);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string unknown = error_of("rms_vertical_acceleration_g", "mast");
  EXPECT_NE(unknown.find("x.toml: criterion rms_vertical_acceleration_g@mast: stored_point \"mast\" is not a "
                         "point stored for "
                         "hull 'wigley-1-41' (stored: bridge, bow keel, deck edge)"),
            std::string::npos)
      << unknown;
  const std::string role = error_of("slamming_probability", "bridge");
  EXPECT_NE(role.find("needs the stored point's relative role, but hull 'wigley-1-41' stores \"bridge\" with "
                      "roles \"motion\""),
            std::string::npos)
      << role;
  const std::string motion = error_of("rms_vertical_acceleration_g", "deck edge");
  EXPECT_NE(motion.find("needs the stored point's motion role"), std::string::npos) << motion;
}

TEST_F(StoredPointOutputs, AResumeWithMovedPointsIsRefusedEvenWithForce) {
  std::string moved = kPoints;
  moved.replace(moved.find("x_from_fp_m = 0.9"), 17, "x_from_fp_m = 1.0");
  const SweepConfig other = read_sweep_config(write_config(*dir, moved, "moved.toml"));
  const std::string copy = dir->file("copy.h5");
  std::filesystem::copy_file(*store, copy);
  SweepRequest request;
  request.store = copy;
  request.resume = true;
  request.force = true;
  try {
    run_sweep_to_store(other, request);
    ADD_FAILURE() << "the resume with a moved point was accepted";
  } catch (const StoreError& e) {
    EXPECT_NE(
        std::string(e.what()).find("hull 'wigley-1-41': the config's [[points]] differ from the store's"),
        std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace seasweep::io
