#pragma once
/// @file frame_scale.h
/// The writers' map from the stages' frame back to the input's coordinates
/// (Polygon::frame_exponent): numbers times a power of two, exact for doubles in their normal range.
#include <cmath>

namespace guardspeed {

/// Every number in `j` (a number, or nested arrays of numbers) times 2^k.
template <class Json>
void scale_numbers(Json& j, int k) {
  if (j.is_number()) j = std::ldexp(j.template get<double>(), k);
  else if (j.is_array())
    for (auto& v : j) scale_numbers(v, k);
}

}  // namespace guardspeed
