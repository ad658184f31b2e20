#pragma once
/// @file read_polygon.h
/// Stage 1, parse: a floor-plan file in any supported format to an exact ring.
#include <cstddef>
#include <optional>
#include <string>

#include "types.h"

namespace guardspeed {

/// Floor plans of more vertices than this are refused (a larger plan needs more than 1 GiB and
/// minutes; see the README's limits).
constexpr std::size_t kMaxInputVertices = 1000000;

/// The format named by `name` (`pol`, `poly`, `wkt`, `geojson`, `csv`, `graphml`).
/// Throws Error on an unknown name.
InputFormat parse_format_name(const std::string& name);
/// The canonical name of a format.
std::string format_name(InputFormat format);
/// The format implied by a file name's extension (`.graphml.xz` included), if any.
std::optional<InputFormat> format_from_extension(const std::string& path);

/// Reads `path` exactly (no rounding). `format` overrides the extension.
/// Files ending in `.xz` are decompressed first.
/// @throws Error naming the file and the problem (missing, empty, malformed, holes, ...).
RawPolygon read_polygon(const std::string& path, std::optional<InputFormat> format = {});

/// Parses text already in memory; `where` names it in errors.
/// Inputs (files, standard input, decompressed data) of more bytes than this are refused.
constexpr std::size_t kMaxInputBytes = std::size_t{512} << 20;  // 512 MiB

/// The bytes of an .xz file decompressed, refusing more than 512 MiB or 200 times the input (an
/// xz bomb) with an Error naming `where`.
std::string decompress_xz(const std::string& data, const std::string& where);

RawPolygon parse_polygon_text(const std::string& text, InputFormat format, const std::string& where);

}  // namespace guardspeed
