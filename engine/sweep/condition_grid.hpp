#pragma once
// Condition ids: the unit of work and of distribution. An id is the row-major position of
// (hull, heading, Froude number, wave steepness) in the sweep's matrix, so it is stable across
// runs, thread counts and shards.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace seasweep::engine {

struct ConditionIndex {
  std::size_t hull = 0;
  std::size_t heading = 0;
  std::size_t froude = 0;
  std::size_t steepness = 0;
  friend bool operator==(const ConditionIndex&, const ConditionIndex&) = default;
};

class ConditionGrid {
 public:
  ConditionGrid(std::size_t hulls, std::size_t headings, std::size_t froude_numbers, std::size_t steepnesses)
      : hulls_(hulls), headings_(headings), froude_(froude_numbers), steepness_(steepnesses) {}

  std::size_t hulls() const { return hulls_; }
  std::size_t headings() const { return headings_; }
  std::size_t froude_numbers() const { return froude_; }
  std::size_t steepnesses() const { return steepness_; }
  std::size_t per_hull() const { return headings_ * froude_ * steepness_; }
  std::size_t size() const { return hulls_ * per_hull(); }

  std::size_t id(const ConditionIndex& i) const {
    return ((i.hull * headings_ + i.heading) * froude_ + i.froude) * steepness_ + i.steepness;
  }
  ConditionIndex index(std::size_t id) const {
    if (id >= size())
      throw std::out_of_range("condition id " + std::to_string(id) + " >= " + std::to_string(size()));
    ConditionIndex i;
    i.steepness = id % steepness_;
    id /= steepness_;
    i.froude = id % froude_;
    id /= froude_;
    i.heading = id % headings_;
    i.hull = id / headings_;
    return i;
  }

 private:
  std::size_t hulls_, headings_, froude_, steepness_;
};

}  // namespace seasweep::engine
