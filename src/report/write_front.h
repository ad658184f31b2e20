#pragma once
/// @file write_front.h
/// The guards-versus-speed front as CSV, JSON and an SVG plot.
#include <ostream>
#include <string>
#include <vector>

#include "merge/guard_front.h"

namespace guardspeed {

void write_front_csv(const std::vector<FrontPoint>& front, std::ostream& out);
void write_front_json(const std::string& input, const std::vector<FrontPoint>& front, int partition_guards,
                      double partition_ratio, std::ostream& out);
/// A step plot: guards (x) against proved V_g*/V_e (y), with the partition's own plan marked.
void write_front_svg(const std::string& input, const std::vector<FrontPoint>& front, int partition_guards,
                     double partition_ratio, std::ostream& out);

}  // namespace guardspeed
