// The row pool behind ISODATA's cluster statistics (isodata_detail.hpp, RowPool).
#include <algorithm>
#include <memory>

#include "isodata_detail.hpp"

namespace keyscope::extract::detail {

int RowPool::acquire() {
  if (!free_.empty()) {
    const int index = free_.back();
    free_.pop_back();
    return index;
  }
  if (count_ == capacity_) {  // first use (or, past the caller's bound, more rows)
    const std::size_t capacity = std::max({capacity_ * 2, first_capacity_, std::size_t{1}});
    auto grown = std::make_unique_for_overwrite<double[]>(capacity * width_);
    if (count_ > 0) std::copy_n(rows_.get(), count_ * width_, grown.get());
    rows_ = std::move(grown);
    capacity_ = capacity;
  }
  return static_cast<int>(count_++);
}

void RowPool::release(int row) { free_.push_back(row); }

}  // namespace keyscope::extract::detail
