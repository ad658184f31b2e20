#pragma once
/// @file readers.h
/// One parser per floor-plan format: text in, exact rings out. `where` names the file in errors.
/// Each returns the outer ring; inner rings (holes) go to `*holes`, or are an error (holes_message)
/// when `holes` is null.
#include <string>

#include "types.h"

namespace guardspeed {

using Rings = std::vector<std::vector<Point>>;

/// AGPLIB `.pol` (`n x1 y1 ...`, rationals p/q), optionally followed by `h` and, per hole,
/// `m x1 y1 ...` (POL-H).
std::vector<Point> parse_pol(const std::string& text, const std::string& where, Rings* holes = nullptr);
/// CGAL `Polygon_2` stream `.poly` (`n x1 y1 ...`, decimals); the same hole layout as POL-H.
std::vector<Point> parse_cgal_poly(const std::string& text, const std::string& where, Rings* holes = nullptr);
/// WKT `POLYGON((x y, ...), (hole), ...)`.
/// WKT or PostGIS EWKT: an optional `SRID=n;` prefix, `POLYGON`, `POLYGON Z`, `M` or `ZM` (the
/// extra ordinates are dropped, with a note in `notes`), or a one-part `MULTIPOLYGON`.
std::vector<Point> parse_wkt(const std::string& text, const std::string& where, Rings* holes = nullptr,
                             std::vector<std::string>* notes = nullptr);
/// GeoJSON Polygon (rings after the first are holes), or a Feature / FeatureCollection holding
/// exactly one.
std::vector<Point> parse_geojson(const std::string& text, const std::string& where, Rings* holes = nullptr);
/// CSV contour `x0,y0,x1,y1,...` with y pointing down (Interesting Polygon Archive): y is negated.
/// One ring per line: the first is the outer ring, the others holes.
std::vector<Point> parse_csv(const std::string& text, const std::string& where, Rings* holes = nullptr);
/// GraphML: nodes carry coordinates, edges form cycles in any order; the cycle of largest area
/// is the outer wall, the others holes.
std::vector<Point> parse_graphml(const std::string& text, const std::string& where, Rings* holes = nullptr);

/// The message for any ring after the first.
std::string holes_message(const std::string& where);

}  // namespace guardspeed
