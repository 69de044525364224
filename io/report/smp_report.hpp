#pragma once
// The classic SMP printout of `seasweep run FILE --report`: per ship the input echo, the hydrostatics
// and mass properties, then per condition the waves, the motions, the loads at the Data Card Set 30
// (STLD) cuts and the pressures at the Set 29 (STPR) sections, in the deck's own units (Set 4).
// The OCR copy of the manual stops before Section IV, so the layout is SeaSweep's, built from what
// Sections II-III say the printout holds (docs/user-guide.md, "The classic SMP report").
#include <cstddef>
#include <map>
#include <string>

#include "engine/strip/condition_result.hpp"
#include "io/config/sweep_config.hpp"
#include "io/deck/deck_convert.hpp"

namespace seasweep::io {

// The unit words (Data Card Set 4: WORD, WORD2, WORD3) and their SI factors; a TOML hull prints in
// SI as METERS / NEWTON / N-M (masses then in kg).
struct ReportUnits {
  std::string length;  // "FEET"
  std::string force;   // "TONS" (long tons force)
  std::string moment;  // "FT-TONS"
  UnitFactors si;      // SI per deck unit: a deck value is the SI value / si.length, / si.force, ...
};
ReportUnits report_units(UnitSystem units);

// The report of `config`, a single hull file as `seasweep run` builds it (single_file_config), from
// the results of its conditions by condition id (engine::ConditionGrid over config.hulls and
// config.matrix). A condition without a result is printed as not computed in this run; a failed one
// with its status and message. PRNTOP = MIN (options.print) prints the data cards only.
std::string smp_report(const SweepConfig& config,
                       const std::map<std::size_t, engine::ConditionResult>& results);

}  // namespace seasweep::io
