#pragma once
/// @file readers.h
/// One parser per floor-plan format: text in, exact rings out. `where` names the file in errors.
/// Each returns the outer ring; inner rings (holes) go to `*holes`, or are an error (holes_message)
/// when `holes` is null.
#include <string>

#include "io/read_polygon.h"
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
/// exactly one (many: an Error, many_plans_message).
std::vector<Point> parse_geojson(const std::string& text, const std::string& where, Rings* holes = nullptr);
/// CSV contour `x0,y0,x1,y1,...` with y pointing down (Interesting Polygon Archive): y is negated.
/// One ring per line: the first is the outer ring, the others holes. Or, when every row holds one
/// pair: one vertex `x,y` per row (y up, as written), an optional header row such as `x,y`, and
/// rings separated by blank rows.
std::vector<Point> parse_csv(const std::string& text, const std::string& where, Rings* holes = nullptr);
/// GraphML: nodes carry coordinates, edges form cycles in any order; the cycle of largest area
/// is the outer wall, the others holes.
std::vector<Point> parse_graphml(const std::string& text, const std::string& where, Rings* holes = nullptr);

/// Every plan of a GeoJSON document, each with its rings and name: a Polygon (no name), a
/// MultiPolygon (its parts, named 1, 2, ...), a Feature, or a FeatureCollection (each feature; named
/// by the `name_field` property, else its "id", else its index from 0; a MultiPolygon feature's
/// parts NAME.1, NAME.2, ...). A legacy "crs" member goes to each plan's `crs` ("EPSG:n").
std::vector<RawPolygon> parse_geojson_plans(const std::string& text, const std::string& where,
                                            const std::string& name_field = "");
/// Every plan of a WKT text: a POLYGON (no name) or the parts of a MULTIPOLYGON (named 1, 2, ...).
std::vector<RawPolygon> parse_wkt_plans(const std::string& text, const std::string& where,
                                        std::vector<std::string>* notes = nullptr);

/// The message for any ring after the first.
std::string holes_message(const std::string& where);

}  // namespace guardspeed
