#pragma once
// What a hull file asks of the classic SMP report (io/report/smp_report.hpp) and of nothing else:
// Data Card Sets 2 (PRNTOP) and 30 (STLD); [options] print and printed_cuts in TOML.
#include <vector>

namespace seasweep::io {

enum class PrintOption { max, min };  // Set 2 PRNTOP: MIN prints the data cards only

struct ReportOptions {
  PrintOption print = PrintOption::max;
  std::vector<int> printed_cuts;  // Set 30: 1-based cut numbers whose loads are printed (empty: none)
  friend bool operator==(const ReportOptions&, const ReportOptions&) = default;
};

}  // namespace seasweep::io
