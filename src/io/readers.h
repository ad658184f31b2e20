#pragma once
/// @file readers.h
/// One parser per floor-plan format: text in, exact ring out. `where` names the file in errors.
#include <string>

#include "types.h"

namespace guardspeed {

/// AGPLIB `.pol` (`n x1 y1 ...`, rationals p/q); a following hole count > 0 is rejected.
std::vector<Point> parse_pol(const std::string& text, const std::string& where);
/// CGAL `Polygon_2` stream `.poly` (`n x1 y1 ...`, decimals); extra rings are holes: rejected.
std::vector<Point> parse_cgal_poly(const std::string& text, const std::string& where);
/// WKT `POLYGON((x y, ...))`; a second ring is a hole: rejected.
std::vector<Point> parse_wkt(const std::string& text, const std::string& where);
/// GeoJSON Polygon, or a Feature / FeatureCollection holding exactly one.
std::vector<Point> parse_geojson(const std::string& text, const std::string& where);
/// CSV contour `x0,y0,x1,y1,...` with y pointing down (Interesting Polygon Archive): y is negated.
std::vector<Point> parse_csv(const std::string& text, const std::string& where);
/// GraphML: nodes carry coordinates, edges form one cycle in any order.
std::vector<Point> parse_graphml(const std::string& text, const std::string& where);

/// The message for any ring after the first.
std::string holes_message(const std::string& where);

}  // namespace guardspeed
