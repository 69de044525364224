#pragma once
// Where the sweep hands finished conditions: the one serial writer (io/store implements it).
#include "engine/strip/condition_result.hpp"

namespace seasweep::engine {

class ResultSink {
 public:
  virtual ~ResultSink() = default;
  // Called from one thread at a time, in any order of condition ids. `hull_index` is the hull's
  // position in the sweep. Must not return before the result is committed (or throw).
  virtual void write(std::size_t hull_index, const ConditionResult& result) = 0;
};

}  // namespace seasweep::engine
