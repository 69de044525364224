#include "engine/roll/viscous_roll_damping.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/errors.hpp"
#include "engine/roll/bilge_keel_damping.hpp"
#include "engine/roll/eddy_damping.hpp"
#include "engine/roll/equivalent_linearisation.hpp"
#include "engine/roll/friction_damping.hpp"
#include "engine/roll/lift_damping.hpp"

namespace seasweep::engine {
namespace {

// Set 33 percentages are punched to a few digits; a set may miss 100 by this many percentage
// points before it is taken as an input error. Within it the set is renormalised to 100.
constexpr double kPercentageSumTolerance = 1.0;
// Relative amplitude step of the central difference behind the local linear/quadratic split:
// truncation ~1e-8 relative, round-off ~1e-12.
constexpr double kSplitRelativeStep = 1e-4;
// Step (rad) of the one-sided difference at zero amplitude.
constexpr double kSplitZeroAmplitudeStep = 1e-6;

RollDampingComponent component(std::string name, std::size_t n) {
  return {std::move(name), std::vector<double>(n, 0.0), 0.0};
}

void close(RollDampingComponent& c) {
  c.total = std::accumulate(c.per_strip.begin(), c.per_strip.end(), 0.0);
}

std::vector<double> strip_sums(const std::vector<RollDampingComponent>& cs, std::size_t n) {
  std::vector<double> out(n, 0.0);
  for (const auto& c : cs)
    for (std::size_t k = 0; k < n; ++k) out[k] += c.per_strip[k];
  return out;
}

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

// Per-strip fractions of Set 33 for one Froude number, renormalised to sum to 1.
std::vector<double> percentage_fractions(const RollDampingInput& in, std::size_t froude, bool quadratic) {
  std::vector<double> f(in.percentages.size());
  for (std::size_t k = 0; k < f.size(); ++k) {
    const RollDampingPair& p = in.percentages[k][froude];
    f[k] = quadratic ? p.quadratic : p.linear;
  }
  const double total = sum(f);
  if (total == 0.0) return f;
  for (double& x : f) x /= total;
  return f;
}

// The bilge-keel damping of one strip, normal force and hull pressure (zero where it has no keel);
// the keel's radius is Ikeda's mid-bilge r where the input gives none.
BilgeKeelDampingPerLength strip_keel_damping(const RollSection& s, double og, const RollDampingCondition& c,
                                             double density) {
  if (s.keel_length <= 0.0) return {};
  const double radius = s.keel_radius > 0.0 ? s.keel_radius : ikeda_bilge_keel_radius(s.shape, og);
  const BilgeKeelDampingPerLength bk =
      ikeda_bilge_keel_damping_per_length({s.shape, og, s.keel_width, radius}, c.omega, c.amplitude, density);
  return {s.keel_length * bk.normal_force, s.keel_length * bk.hull_pressure};
}

// The components in output order, the two bilge-keel ones last when the hull has keels, with totals.
std::vector<RollDampingComponent> closed_components(std::vector<RollDampingComponent> out, bool bilge_keels,
                                                    RollDampingComponent keel_normal,
                                                    RollDampingComponent keel_pressure) {
  if (bilge_keels) {
    out.push_back(std::move(keel_normal));
    out.push_back(std::move(keel_pressure));
  }
  for (auto& x : out) close(x);
  return out;
}

}  // namespace

ViscousRollDampingModel::ViscousRollDampingModel(const Hull& hull, const RollDampingInput& input,
                                                 double roll_axis_z)
    : input_(input), og_(-roll_axis_z), density_(hull.water_density()), lpp_(hull.lpp()), beam_(hull.beam()) {
  const bool needs_sections = input.model == RollDampingModel::smp_option1 ||
                              input.model == RollDampingModel::ikeda ||
                              (input.model == RollDampingModel::smp_option2 && input.option2_method == 2);
  if (needs_sections) {
    if (!(input.kinematic_viscosity > 0.0)) throw ModelError("kinematic_viscosity", "must be > 0 (VNY)");
    sections_ = roll_sections(hull, input);
  } else {
    sections_ = roll_sections(hull, RollDampingInput{});  // geometry only: the strip count and lengths
  }
  if (input.model == RollDampingModel::smp_option2) {
    if (input.totals_per_froude.empty()) throw ModelError("totals_per_froude", "IDAMP = 2 needs Set 32");
    if (input.option2_method == 1) {
      if (input.percentages.size() != sections_.size()) {
        throw ModelError("percentages", "IPRCNT = 1 needs one Set 33 row per interior station (" +
                                            std::to_string(sections_.size()) + ")");
      }
      for (const auto& row : input.percentages) {
        if (row.size() != input.totals_per_froude.size()) {
          throw ModelError("percentages", "each Set 33 row needs one pair per Froude number of Set 32");
        }
      }
      for (std::size_t j = 0; j < input.totals_per_froude.size(); ++j) {
        for (const bool quadratic : {false, true}) {
          double s = 0.0;
          for (const auto& row : input.percentages) s += quadratic ? row[j].quadratic : row[j].linear;
          const double total =
              quadratic ? input.totals_per_froude[j].quadratic : input.totals_per_froude[j].linear;
          if (total != 0.0 && std::abs(s - 100.0) > kPercentageSumTolerance) {
            throw ModelError("percentages", std::string(quadratic ? "PB3" : "PB2") + " of Froude number " +
                                                std::to_string(j + 1) + " sums to " + std::to_string(s) +
                                                " %; expected 100");
          }
        }
      }
    }
  }
  // Whole-hull particulars of the strip model.
  double volume = 0.0, wetted = 0.0, covered = 0.0, fullest = -1.0;
  for (const RollSection& s : sections_) {
    volume += s.area * s.strip_length;
    wetted += s.wetted_girth * s.strip_length;
    covered += s.strip_length;
    draft_ = std::max(draft_, s.shape.draft);
    if (s.area > fullest) {
      fullest = s.area;
      midship_coefficient_ = s.shape.area_coefficient;
    }
  }
  if (lpp_ > 0.0 && beam_ > 0.0 && draft_ > 0.0) block_coefficient_ = volume / (lpp_ * beam_ * draft_);
  if (covered > 0.0) {
    // Kato's r_f with the strip model's mean girth for S_f / L (docs/theory/roll-damping.md).
    friction_radius_ = kato_friction_radius({wetted, covered, block_coefficient_, og_});
  }
}

std::vector<RollDampingComponent> ViscousRollDampingModel::option1_components(
    const RollDampingCondition& c) const {
  const std::size_t n = sections_.size();
  const bool laminar = input_.flow == FlowRegime::laminar;
  auto friction = component(laminar ? "friction (Kato 1957, laminar)" : "friction (Kato 1958, turbulent)", n);
  auto eddy = component("eddy (Ikeda 1978, used for Tanaka's)", n);
  auto keel_normal = component("bilge keel normal force (Ikeda C_D, used for Kato's)", n);
  auto keel_pressure = component("bilge keel hull pressure (Ikeda, with Kato's bilge keels)", n);
  for (std::size_t k = 0; k < n; ++k) {
    const RollSection& s = sections_[k];
    friction.per_strip[k] =
        kato_friction_damping(s.wetted_girth * s.strip_length, friction_radius_, c.omega, c.amplitude,
                              input_.kinematic_viscosity, input_.flow, density_);
    if (!s.surface_piercing || s.shape.beam <= 0.0) continue;
    eddy.per_strip[k] =
        s.strip_length * ikeda_eddy_damping_per_length(s.shape, og_, c.omega, c.amplitude, density_);
    const BilgeKeelDampingPerLength keel = strip_keel_damping(s, og_, c, density_);
    keel_normal.per_strip[k] = keel.normal_force;
    keel_pressure.per_strip[k] = keel.hull_pressure;
  }
  return closed_components({friction, eddy}, input_.bilge_keels, keel_normal, keel_pressure);
}

std::vector<RollDampingComponent> ViscousRollDampingModel::ikeda_components(
    const RollDampingCondition& c) const {
  const std::size_t n = sections_.size();
  const double length = input_.submerged_length > 0.0 ? input_.submerged_length : lpp_;
  auto friction = component("friction (Ikeda, with speed correction)", n);
  auto eddy = component("eddy (Ikeda 1978, with speed correction)", n);
  auto lift = component("hull lift (Ikeda, Himeno & Tanaka 1978)", n);
  auto keel_normal = component("bilge keel normal force (Ikeda)", n);
  auto keel_pressure = component("bilge keel hull pressure (Ikeda)", n);
  const double friction_speed = ikeda_friction_speed_factor(c.speed, c.omega, length);
  const double eddy_speed = ikeda_eddy_speed_factor(c.speed, c.omega, length);
  double draft_length = 0.0;
  for (const RollSection& s : sections_) draft_length += s.shape.draft * s.strip_length;
  const double lift_total =
      c.speed > 0.0
          ? ikeda_hull_lift_damping({length, beam_, draft_, midship_coefficient_, og_}, c.speed, density_)
          : 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const RollSection& s = sections_[k];
    friction.per_strip[k] =
        friction_speed * ikeda_friction_damping(s.wetted_girth * s.strip_length, friction_radius_, c.omega,
                                                c.amplitude, input_.kinematic_viscosity, density_);
    // The lift acts on the lateral area L d: spread in proportion to d dx.
    if (draft_length > 0.0) lift.per_strip[k] = lift_total * s.shape.draft * s.strip_length / draft_length;
    if (!s.surface_piercing || s.shape.beam <= 0.0) continue;
    eddy.per_strip[k] = eddy_speed * s.strip_length *
                        ikeda_eddy_damping_per_length(s.shape, og_, c.omega, c.amplitude, density_);
    const BilgeKeelDampingPerLength keel = strip_keel_damping(s, og_, c, density_);
    keel_normal.per_strip[k] = keel.normal_force;
    keel_pressure.per_strip[k] = keel.hull_pressure;
  }
  return closed_components({friction, eddy, lift}, input_.bilge_keels, keel_normal, keel_pressure);
}

std::vector<RollDampingComponent> ViscousRollDampingModel::modelled_components(
    const RollDampingCondition& c) const {
  return input_.model == RollDampingModel::ikeda ? ikeda_components(c) : option1_components(c);
}

ViscousRollDamping ViscousRollDampingModel::option2(const RollDampingCondition& c) const {
  const std::size_t n = sections_.size();
  if (c.froude_index >= input_.totals_per_froude.size()) {
    throw ModelError("totals_per_froude",
                     "no Set 32 pair for Froude number " + std::to_string(c.froude_index + 1));
  }
  const RollDampingPair& totals = input_.totals_per_froude[c.froude_index];
  std::vector<double> linear_fraction, quadratic_fraction;
  std::string spread;
  std::vector<double> option1;
  double option1_total = 0.0;
  if (input_.option2_method == 2) {
    option1 = strip_sums(option1_components(c), n);
    option1_total = sum(option1);
  }
  if (input_.option2_method == 1) {
    linear_fraction = percentage_fractions(input_, c.froude_index, false);
    quadratic_fraction = percentage_fractions(input_, c.froude_index, true);
    spread = "Set 33 percentages";
  } else if (option1_total > 0.0) {
    linear_fraction.resize(n);
    for (std::size_t k = 0; k < n; ++k) linear_fraction[k] = option1[k] / option1_total;
    quadratic_fraction = linear_fraction;
    spread = "Option 1 percentages";
  } else {
    // IPRCNT unset (a motions-only deck), or an Option 1 damping of zero to take fractions of.
    double length = 0.0;
    for (const RollSection& s : sections_) length += s.strip_length;
    linear_fraction.resize(n);
    for (std::size_t k = 0; k < n; ++k) linear_fraction[k] = sections_[k].strip_length / length;
    quadratic_fraction = linear_fraction;
    spread = "strip length";
  }
  const double factor = kQuadraticEquivalenceFactor * c.omega * c.amplitude;
  auto linear = component("linear B2 (Set 32, spread by " + spread + ")", n);
  auto quadratic = component("quadratic B3 (Set 32, linearised, spread by " + spread + ")", n);
  ViscousRollDamping out;
  out.linear_per_strip.resize(n);
  out.quadratic_per_strip.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    out.linear_per_strip[k] = totals.linear * linear_fraction[k];
    out.quadratic_per_strip[k] = totals.quadratic * quadratic_fraction[k];
    linear.per_strip[k] = out.linear_per_strip[k];
    quadratic.per_strip[k] = factor * out.quadratic_per_strip[k];
  }
  close(linear);
  close(quadratic);
  out.components = {linear, quadratic};
  out.per_strip = strip_sums(out.components, n);
  out.total = sum(out.per_strip);
  out.linear = sum(out.linear_per_strip);
  out.quadratic = sum(out.quadratic_per_strip);
  return out;
}

ViscousRollDamping ViscousRollDampingModel::evaluate(const RollDampingCondition& c) const {
  const std::size_t n = sections_.size();
  if (!(c.omega > 0.0) || c.amplitude < 0.0 || c.speed < 0.0) {
    throw ModelError("roll damping condition", "needs omega > 0, amplitude >= 0 and speed >= 0");
  }
  if (input_.model == RollDampingModel::smp_option2) return option2(c);
  ViscousRollDamping out;
  if (input_.model == RollDampingModel::none) {
    out.per_strip.assign(n, 0.0);
    out.linear_per_strip.assign(n, 0.0);
    out.quadratic_per_strip.assign(n, 0.0);
    return out;
  }
  out.components = modelled_components(c);
  out.per_strip = strip_sums(out.components, n);
  out.total = sum(out.per_strip);
  // The local split from dB_eq/dphi_a (central difference; one-sided at phi_a = 0).
  const double step = c.amplitude > 0.0 ? kSplitRelativeStep * c.amplitude : kSplitZeroAmplitudeStep;
  RollDampingCondition lower = c, upper = c;
  lower.amplitude = std::max(0.0, c.amplitude - step);
  upper.amplitude = c.amplitude + step;
  const std::vector<double> b_lower = strip_sums(modelled_components(lower), n);
  const std::vector<double> b_upper = strip_sums(modelled_components(upper), n);
  const double factor = kQuadraticEquivalenceFactor * c.omega;
  out.linear_per_strip.resize(n);
  out.quadratic_per_strip.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double slope = (b_upper[k] - b_lower[k]) / (upper.amplitude - lower.amplitude);
    out.quadratic_per_strip[k] = slope / factor;
    out.linear_per_strip[k] = out.per_strip[k] - c.amplitude * slope;
  }
  out.linear = sum(out.linear_per_strip);
  out.quadratic = sum(out.quadratic_per_strip);
  return out;
}

}  // namespace seasweep::engine
