#include "fuzz_targets.h"

#include <cstdlib>
#include <optional>

#include "error.h"
#include "io/nest_outlines.h"
#include "io/read_polygon.h"
#include "io/validate_polygon.h"
#include "pipeline.h"

namespace guardspeed::fuzz {

bool known_target(const std::string& t) {
  for (const char* k : {"pol", "poly", "wkt", "geojson", "csv", "graphml", "graphml_xz", "pipeline", "cover", "outlines"})
    if (t == k) return true;
  return false;
}

namespace {

/// The floor in `text` (its first byte picks WKT or AGPLIB), or nothing when it has more than
/// `max_vertices` vertices (holes included).
std::optional<Polygon> small_floor(const std::string& text, std::size_t max_vertices) {
  if (text.empty()) return std::nullopt;
  const InputFormat format = (text[0] & 1) ? InputFormat::kWkt : InputFormat::kPol;
  Polygon polygon = validate_polygon(parse_polygon_text(text.substr(1), format, "<fuzz>"));
  std::size_t vertices = polygon.vertices.size();
  for (const auto& hole : polygon.holes) vertices += hole.size();
  if (vertices > max_vertices) return std::nullopt;
  return polygon;
}

/// Options that keep one input's proof small.
SolveOptions small_proof_options() {
  SolveOptions o;
  o.verify_options.proof.max_subcells = 2000;
  o.verify_options.grid_samples = 64;
  o.merge = MergeMethod::kGreedy;
  return o;
}

}  // namespace

void run_target(const std::string& target, const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    if (target == "pipeline") {
      // The first byte picks the format (WKT or AGPLIB); small polygons only (holes included), proof
      // limited.
      std::optional<Polygon> polygon = small_floor(text, 40);
      if (polygon) (void)solve_polygon(std::move(*polygon), small_proof_options());
      return;
    }
    if (target == "cover") {
      // The static cover (the art gallery problem) of a small floor, holes included: a cover it
      // delivers must pass its own independent re-check (check_cover_proof), else abort.
      std::optional<Polygon> polygon = small_floor(text, 30);
      if (!polygon) return;
      SolveOptions o = small_proof_options();
      o.plan = PlanChoice::kCover;
      o.cover.max_iterations = 20;
      o.cover.ilp_seconds = 1;
      o.cover.time_limit_seconds = 5;  // then the cell plan, said in the report: within libFuzzer's 20 s
      o.threads = 1;
      const Report r = solve_polygon(std::move(*polygon), o);
      if (r.cover_delivered && !r.cover_check.empty()) std::abort();  // a delivered cover that is not proved
      if (r.cover_delivered && r.static_cover && r.guards_total < r.static_cover->lower_bound()) std::abort();
      return;
    }
    if (target == "outlines") {
      // A drawing's closed outlines (DXF walls): byte pairs are small integer vertices, a 0x80
      // byte ends an outline. Nesting either refuses them or puts every outline in one plan.
      std::vector<Outline> outlines(1);
      for (std::size_t i = 0; i < size && outlines.size() < 40; ++i) {
        if (data[i] == 0x80) {
          outlines.push_back({std::to_string(outlines.size()), {}});
          continue;
        }
        if (i + 1 == size) break;
        const int x = static_cast<std::int8_t>(data[i]) % 16, y = static_cast<std::int8_t>(data[i + 1]) % 16;
        outlines.back().ring.push_back({Rational(x), Rational(y)});
        ++i;
      }
      std::size_t rings = outlines.size();
      const std::vector<RawPolygon> plans = nest_outlines(std::move(outlines), "<fuzz>");
      std::size_t placed = 0;
      for (const RawPolygon& p : plans) placed += 1 + p.holes.size();
      if (placed != rings) std::abort();  // an outline lost or counted twice
      for (const RawPolygon& p : plans) (void)validate_polygon(p);
      return;
    }
    const std::string format = target == "graphml_xz" ? "graphml" : target;
    const std::string body = target == "graphml_xz" ? decompress_xz(text, "<fuzz>") : text;
    // Every plan of the text (collections and MULTIPOLYGON parts are many), each validated.
    for (RawPolygon& plan : parse_plans_text(body, parse_format_name(format), "<fuzz>"))
      (void)validate_polygon(std::move(plan));
  } catch (const Error&) {
    // bad input, said in one line: fine
  }
}

}  // namespace guardspeed::fuzz
