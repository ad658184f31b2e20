#pragma once
/// @file read_polygon.h
/// Stage 1, parse: a floor-plan file in any supported format to an exact ring.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "types.h"

namespace guardspeed {

/// Floor plans of more vertices than this are refused (a larger plan needs more than 1 GiB and
/// minutes; see the README's limits).
constexpr std::size_t kMaxInputVertices = 1000000;

/// Which plans of a file of many are read.
struct InputSelection {
  /// The layer of a GIS file (GeoPackage, a GDAL data source of many layers); for DXF, the
  /// drawing's layer whose closed outlines are the walls. Empty: the only layer (DXF: every layer).
  std::string layer;
  /// One plan by name (a feature's id or --name-field value; NAME picks all parts NAME.k of a
  /// multi-part feature). Empty: every plan.
  std::string feature;
  /// The attribute naming each plan (a GeoJSON property, a GIS field). Empty: the feature id.
  std::string name_field;
  /// An attribute filter in OGR SQL (`storey = 2 AND use = 'office'`), GIS sources only.
  std::string where;
};

/// The format named by `name` (`pol`, `poly`, `wkt`, `geojson`, `csv`, `graphml`, `gdal`).
/// Throws Error on an unknown name.
InputFormat parse_format_name(const std::string& name);
/// The canonical name of a format.
std::string format_name(InputFormat format);
/// The format implied by a file name's extension (`.graphml.xz` included), if any.
std::optional<InputFormat> format_from_extension(const std::string& path);

/// Reads the one plan in `path` exactly (no rounding; a file of many is an Error). `format`
/// overrides the extension.
/// Files ending in `.xz` are decompressed first.
/// @throws Error naming the file and the problem (missing, empty, malformed, holes, ...).
RawPolygon read_polygon(const std::string& path, std::optional<InputFormat> format = {});

/// Parses text already in memory; `where` names it in errors.
/// Inputs (files, standard input, decompressed data) of more bytes than this are refused.
constexpr std::size_t kMaxInputBytes = std::size_t{512} << 20;  // 512 MiB

/// The bytes of an .xz file decompressed, refusing more than 512 MiB or 200 times the input (an
/// xz bomb) with an Error naming `where`.
std::string decompress_xz(const std::string& data, const std::string& where);

/// The message for a file holding more than one plan where one is expected.
std::string many_plans_message(const std::string& where, const std::vector<RawPolygon>& plans);

/// The one plan in `text`; a text holding many is an Error (many_plans_message).
RawPolygon parse_polygon_text(const std::string& text, InputFormat format, const std::string& where);

/// Every plan in `text` (GeoJSON collections and MULTIPOLYGON parts are many; the other text
/// formats one), narrowed by `selection`. @throws Error naming `where`, the plan and the problem.
std::vector<RawPolygon> parse_plans_text(const std::string& text, InputFormat format, const std::string& where,
                                         const InputSelection& selection = {});

/// Every plan in `path`: as parse_plans_text, and through GDAL for GIS formats (GeoPackage,
/// Shapefile, FlatGeobuf, KML, GML, DXF; `gdal` for any other GDAL vector source).
std::vector<RawPolygon> read_plans(const std::string& path, std::optional<InputFormat> format = {},
                                   const InputSelection& selection = {});

}  // namespace guardspeed
