#pragma once
/// @file set_cover.h
/// The integer program of the static cover: choose the fewest columns (guard candidates) so
/// that every row (witness) holds a chosen column. Solved by COIN-OR CBC (branch and cut).
#include <vector>

namespace guardspeed::cover {

struct SetCoverResult {
  std::vector<int> chosen;  ///< ascending column indices
  bool optimal = false;     ///< CBC proved no smaller choice covers the rows
};

/// Minimum set cover. `rows[i]` lists the columns that cover row i (each non-empty); `start`,
/// when it covers every row (and keeps to `packing`), is handed to CBC as a first solution. Stops
/// after `seconds` and then returns the best cover found (or `start` when CBC found none).
/// `costs` (one per column, positive; empty: all 1) weigh the columns. `packing` lists groups of
/// columns of which at most one may be chosen (mixed plans: offered mobile cells that overlap).
/// @throws Error when a row is empty.
SetCoverResult solve_set_cover(int columns, const std::vector<std::vector<int>>& rows,
                               const std::vector<int>& start, double seconds, const std::vector<double>& costs = {},
                               const std::vector<std::vector<int>>& packing = {});

}  // namespace guardspeed::cover
