#include "cover/set_cover.h"

#include <Cbc_C_Interface.h>

#include <algorithm>
#include <memory>
#include <string>

#include "error.h"

namespace guardspeed::cover {

namespace {

SetCoverResult solve_reduced(int columns, const std::vector<std::vector<int>>& rows, const std::vector<int>& start,
                             double seconds, const std::vector<double>& costs,
                             const std::vector<std::vector<int>>& packing);

/// Whether the chosen columns `in` cover every row and keep to every packing group.
bool feasible(const std::vector<std::vector<int>>& rows, const std::vector<std::vector<int>>& packing,
              const std::vector<char>& in) {
  return std::all_of(rows.begin(), rows.end(),
                     [&](const std::vector<int>& r) {
                       return std::any_of(r.begin(), r.end(), [&](int c) { return in[c] != 0; });
                     }) &&
         std::all_of(packing.begin(), packing.end(), [&](const std::vector<int>& g) {
           return std::count_if(g.begin(), g.end(), [&](int c) { return in[c] != 0; }) <= 1;
         });
}

bool subset(const std::vector<int>& a, const std::vector<int>& b) {  // both ascending
  return std::includes(b.begin(), b.end(), a.begin(), a.end());
}

/// The two exact reductions of a set cover: a column whose rows all lie in another column's of
/// no higher cost can be swapped for it (dominated: dropped, the lower index kept of two equal ones),
/// and a row whose columns include all of another row's is covered whenever that one is. A column
/// of a packing group dominates none (swapping it in could break its group).
/// Returns the kept columns (ascending) and, per kept row, its kept columns.
struct Reduced {
  std::vector<int> columns;
  std::vector<int> dominator;  // per column: itself if kept, else a kept column covering its rows
  std::vector<std::vector<int>> rows;
};

Reduced reduce(int columns, const std::vector<std::vector<int>>& rows, const std::vector<double>& cost,
               const std::vector<char>& packed) {
  std::vector<std::vector<int>> by_column(columns);
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (int c : rows[i]) by_column[c].push_back(static_cast<int>(i));
  Reduced out;
  out.dominator.resize(columns);
  std::vector<char> dropped(columns, 0);
  for (int c = 0; c < columns; ++c) {
    out.dominator[c] = c;
    const auto& rc = by_column[c];
    if (rc.empty()) {
      dropped[c] = 1;
      continue;
    }
    // A dominating column covers c's rarest row.
    int rare = rc.front();
    for (int r : rc)
      if (rows[r].size() < rows[rare].size()) rare = r;
    for (int d : rows[rare]) {
      if (d == c || dropped[d] || packed[d]) continue;
      const auto& rd = by_column[d];
      if (cost[d] > cost[c] || rd.size() < rc.size() || (rd.size() == rc.size() && cost[d] == cost[c] && d > c)) continue;
      if (subset(rc, rd)) {
        dropped[c] = 1;
        out.dominator[c] = d;
        break;
      }
    }
  }
  for (int c = 0; c < columns; ++c) {
    int d = c;
    while (dropped[d] && out.dominator[d] != d) d = out.dominator[d];
    out.dominator[c] = d;
    if (!dropped[c]) out.columns.push_back(c);
  }
  std::vector<std::vector<int>> kept(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (int c : rows[i])
      if (!dropped[c]) kept[i].push_back(c);
  // Rows: smallest first; a row is implied when a kept smaller (or equal, earlier) row's columns
  // all lie in it. Such a row holds the smaller row's rarest column.
  std::vector<std::vector<int>> rows_of(columns);
  for (std::size_t i = 0; i < kept.size(); ++i)
    for (int c : kept[i]) rows_of[c].push_back(static_cast<int>(i));
  std::vector<int> order(kept.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return kept[a].size() < kept[b].size(); });
  std::vector<char> implied(kept.size(), 0);
  for (int w : order) {
    if (implied[w] || kept[w].empty()) continue;
    int rare = kept[w].front();
    for (int c : kept[w])
      if (rows_of[c].size() < rows_of[rare].size()) rare = c;
    for (int v : rows_of[rare])
      if (v != w && !implied[v] && kept[v].size() >= kept[w].size() && subset(kept[w], kept[v])) implied[v] = 1;
  }
  for (std::size_t i = 0; i < kept.size(); ++i)
    if (!implied[i]) out.rows.push_back(std::move(kept[i]));
  return out;
}

}  // namespace

SetCoverResult solve_set_cover(int all_columns, const std::vector<std::vector<int>>& all_rows,
                               const std::vector<int>& all_start, double seconds, const std::vector<double>& all_costs,
                               const std::vector<std::vector<int>>& all_packing) {
  for (const auto& r : all_rows)
    if (r.empty()) throw Error("internal error: a witness that no candidate sees");
  const std::vector<double> cost = all_costs.empty() ? std::vector<double>(all_columns, 1.0) : all_costs;
  std::vector<char> packed(all_columns, 0);
  for (const auto& g : all_packing)
    for (int c : g) packed.at(c) = 1;
  // Solve the reduced program over the kept columns, renumbered.
  const Reduced red = reduce(all_columns, all_rows, cost, packed);
  std::vector<int> index_of(all_columns, -1);
  for (std::size_t k = 0; k < red.columns.size(); ++k) index_of[red.columns[k]] = static_cast<int>(k);
  const int columns = static_cast<int>(red.columns.size());
  std::vector<std::vector<int>> rows(red.rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (int c : red.rows[i]) rows[i].push_back(index_of[c]);
  std::vector<int> start;
  for (int c : all_start) start.push_back(index_of[red.dominator[c]]);
  std::sort(start.begin(), start.end());
  start.erase(std::unique(start.begin(), start.end()), start.end());
  std::vector<double> kept_cost;
  for (int c : red.columns) kept_cost.push_back(cost[c]);
  std::vector<std::vector<int>> packing;  // over the kept columns; groups of one say nothing
  for (const auto& g : all_packing) {
    std::vector<int> kept;
    for (int c : g)
      if (index_of[c] >= 0) kept.push_back(index_of[c]);
    if (kept.size() > 1) packing.push_back(std::move(kept));
  }
  SetCoverResult reduced = solve_reduced(columns, rows, start, seconds, kept_cost, packing);
  for (int& c : reduced.chosen) c = red.columns[c];
  std::sort(reduced.chosen.begin(), reduced.chosen.end());
  return reduced;
}

namespace {

SetCoverResult solve_reduced(int columns, const std::vector<std::vector<int>>& rows,
                             const std::vector<int>& start, double seconds, const std::vector<double>& obj,
                             const std::vector<std::vector<int>>& packing) {
  SetCoverResult result;
  if (rows.empty()) {
    result.optimal = true;
    return result;
  }
  // Compressed columns: the cover rows (each >= 1), then the packing rows (each <= 1).
  const int nrows = static_cast<int>(rows.size() + packing.size());
  std::vector<std::vector<int>> by_column(columns);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].empty()) throw Error("internal error: a witness that no candidate sees");
    for (int c : rows[i]) by_column[c].push_back(static_cast<int>(i));
  }
  for (std::size_t i = 0; i < packing.size(); ++i)
    for (int c : packing[i]) by_column[c].push_back(static_cast<int>(rows.size() + i));
  std::vector<CoinBigIndex> col_start(columns + 1, 0);
  std::vector<int> index;
  for (int c = 0; c < columns; ++c) {
    index.insert(index.end(), by_column[c].begin(), by_column[c].end());
    col_start[c + 1] = static_cast<CoinBigIndex>(index.size());
  }
  const std::vector<double> value(index.size(), 1.0), lb(columns, 0.0), ub(columns, 1.0);
  std::vector<double> row_lb(nrows, 1.0), row_ub(nrows, 1e30);
  for (int i = static_cast<int>(rows.size()); i < nrows; ++i) row_lb[i] = -1e30, row_ub[i] = 1.0;

  std::unique_ptr<Cbc_Model, void (*)(Cbc_Model*)> model(Cbc_newModel(), Cbc_deleteModel);
  Cbc_loadProblem(model.get(), columns, nrows, col_start.data(), index.data(), value.data(),
                  lb.data(), ub.data(), obj.data(), row_lb.data(), row_ub.data());
  for (int c = 0; c < columns; ++c) Cbc_setInteger(model.get(), c);
  Cbc_setObjSense(model.get(), 1);
  Cbc_setLogLevel(model.get(), 0);
  Cbc_setParameter(model.get(), "threads", "1");
  Cbc_setMaximumSeconds(model.get(), std::max(0.5, seconds));

  std::vector<char> in_start(columns, 0);
  for (int c : start) in_start[c] = 1;
  const bool start_covers = !start.empty() && feasible(rows, packing, in_start);
  if (start_covers) {
    std::vector<int> idx(columns);
    std::vector<double> val(columns);
    for (int c = 0; c < columns; ++c) idx[c] = c, val[c] = in_start[c];
    Cbc_setMIPStartI(model.get(), columns, idx.data(), val.data());
  }
  Cbc_solve(model.get());
  const double* x = Cbc_bestSolution(model.get());
  std::vector<char> in(columns, 0);
  if (x) {
    for (int c = 0; c < columns; ++c) in[c] = x[c] > 0.5;
  }
  if (!x || !feasible(rows, packing, in)) {
    if (!start_covers) throw Error("internal error: the set-cover program found no cover");
    in = in_start;
  }
  for (int c = 0; c < columns; ++c)
    if (in[c]) result.chosen.push_back(c);
  result.optimal = Cbc_isProvenOptimal(model.get()) != 0 && x != nullptr;
  return result;
}

}  // namespace

}  // namespace guardspeed::cover
