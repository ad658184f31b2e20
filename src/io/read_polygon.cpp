#include "io/read_polygon.h"

#include <lzma.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "error.h"
#include "io/read_gdal.h"
#include "io/readers.h"
#include "io/sha256.h"

namespace guardspeed {

namespace {

constexpr std::uintmax_t kMaxFileBytes = kMaxInputBytes;
// An .xz file may expand to at most this many times its size (floor plans compress 5-20x; a file
// of one repeated byte, an "xz bomb", thousands of times), and never past 512 MiB.
constexpr std::uintmax_t kMaxXzRatio = 200;
constexpr std::uintmax_t kMinXzLimit = 16ull << 20;  // small files may always expand to 16 MiB

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(), [](char want, char have) {
           return want == std::tolower(static_cast<unsigned char>(have));
         });
}

std::string read_file_bytes(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    throw Error(path + ": cannot open (no such file)");
  if (std::filesystem::is_directory(status)) throw Error(path + ": is a directory, not a file");
  // A FIFO would block with no writer and a device (/dev/zero) never ends: regular files only.
  if (!std::filesystem::is_regular_file(status))
    throw Error(path + ": not a regular file (a FIFO, socket or device); pipe it to standard input as '-' instead");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open (" + std::strerror(errno) + ")");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxFileBytes) throw Error(path + ": file is larger than 512 MiB");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw Error(path + ": read error");
  return buffer.str();
}

std::string xz_decompress(const std::string& data, const std::string& where) {
  lzma_stream strm = LZMA_STREAM_INIT;
  if (lzma_stream_decoder(&strm, UINT64_MAX, LZMA_CONCATENATED) != LZMA_OK)
    throw Error(where + ": cannot start the xz decoder");
  const std::uintmax_t limit = std::min<std::uintmax_t>(
      kMaxFileBytes, std::max<std::uintmax_t>(kMinXzLimit, kMaxXzRatio * data.size()));
  std::string out;
  std::vector<uint8_t> chunk(1 << 16);
  strm.next_in = reinterpret_cast<const uint8_t*>(data.data());
  strm.avail_in = data.size();
  lzma_ret ret = LZMA_OK;
  while (ret == LZMA_OK) {
    strm.next_out = chunk.data();
    strm.avail_out = chunk.size();
    ret = lzma_code(&strm, LZMA_FINISH);
    out.append(reinterpret_cast<const char*>(chunk.data()), chunk.size() - strm.avail_out);
    if (out.size() > limit) {
      lzma_end(&strm);
      throw Error(where + ": decompresses to more than " + std::to_string(limit >> 20) + " MiB (" +
                  (limit == kMaxFileBytes ? std::string("the 512 MiB limit")
                                          : "over " + std::to_string(kMaxXzRatio) + " times its size: an xz bomb?") +
                  ")");
    }
  }
  lzma_end(&strm);
  if (ret != LZMA_STREAM_END) throw Error(where + ": not a valid xz file (corrupt or truncated)");
  return out;
}

}  // namespace

InputFormat parse_format_name(const std::string& name) {
  if (name == "pol") return InputFormat::kPol;
  if (name == "poly") return InputFormat::kPoly;
  if (name == "wkt") return InputFormat::kWkt;
  if (name == "geojson" || name == "json") return InputFormat::kGeoJson;
  if (name == "csv") return InputFormat::kCsv;
  if (name == "graphml") return InputFormat::kGraphml;
  if (name == "gdal") return InputFormat::kGdal;
  throw Error("unknown format '" + name + "' (expected pol, poly, wkt, geojson, csv, graphml or gdal)");
}

std::string format_name(InputFormat format) {
  switch (format) {
    case InputFormat::kPol: return "pol";
    case InputFormat::kPoly: return "poly";
    case InputFormat::kWkt: return "wkt";
    case InputFormat::kGeoJson: return "geojson";
    case InputFormat::kCsv: return "csv";
    case InputFormat::kGraphml: return "graphml";
    case InputFormat::kGdal: return "gdal";
  }
  return "?";
}

std::optional<InputFormat> format_from_extension(const std::string& path) {
  std::string p = path;
  if (ends_with(p, ".xz")) p.resize(p.size() - 3);
  if (ends_with(p, ".pol")) return InputFormat::kPol;
  if (ends_with(p, ".poly")) return InputFormat::kPoly;
  if (ends_with(p, ".wkt")) return InputFormat::kWkt;
  if (ends_with(p, ".geojson") || ends_with(p, ".json")) return InputFormat::kGeoJson;
  if (ends_with(p, ".csv")) return InputFormat::kCsv;
  if (ends_with(p, ".graphml")) return InputFormat::kGraphml;
  if (p.size() == path.size())
    for (const char* gis : {".gpkg", ".shp", ".fgb", ".kml", ".gml", ".dxf", ".sqlite"})
      if (ends_with(p, gis)) return InputFormat::kGdal;
  return std::nullopt;
}

std::string decompress_xz(const std::string& data, const std::string& where) { return xz_decompress(data, where); }

namespace {

/// The first `most` plans' names, "a, b, c, ..." (each made one line and cut at 40 characters).
std::string plan_names(const std::vector<RawPolygon>& plans, std::size_t most) {
  std::string names;
  for (std::size_t i = 0; i < plans.size() && i < most; ++i) names += (i ? ", " : "") + one_line(plans[i].name).substr(0, 40);
  if (plans.size() > most) names += ", ...";
  return names;
}

}  // namespace

std::string many_plans_message(const std::string& where, const std::vector<RawPolygon>& plans) {
  if (plans.empty()) return where + ": no polygon to plan";
  const std::string names = plan_names(plans, 5);
  return where + ": holds " + std::to_string(plans.size()) + " plans (" + names +
         "); solve and batch plan each, the other commands one: pick it with --feature NAME";
}

namespace {

/// The plans `selection.feature` names: NAME itself, or the parts NAME.1, NAME.2, ... of NAME.
std::vector<RawPolygon> select_plans(std::vector<RawPolygon> plans, const InputSelection& selection,
                                     const std::string& where) {
  if (plans.empty()) throw Error(where + ": no polygon to plan");
  {
    std::set<std::string> seen;
    for (const RawPolygon& p : plans)
      if (plans.size() > 1 && !seen.insert(p.name).second)
        throw Error(where + ": two plans are named '" + one_line(p.name).substr(0, 60) + "'" +
                    (selection.name_field.empty() ? std::string(" (give --name-field a property whose values are unique)")
                                                  : " by --name-field " + selection.name_field + "; names must be unique"));
  }
  if (selection.feature.empty()) return plans;
  std::vector<RawPolygon> picked;
  for (RawPolygon& p : plans)
    if (p.name == selection.feature ||
        (p.name.size() > selection.feature.size() && p.name.compare(0, selection.feature.size(), selection.feature) == 0 &&
         p.name[selection.feature.size()] == '.' &&
         p.name.find_first_not_of("0123456789", selection.feature.size() + 1) == std::string::npos))
      picked.push_back(std::move(p));
  if (picked.empty())
    throw Error(where + ": no plan named '" + one_line(selection.feature).substr(0, 60) + "' (--feature; the plans: " +
                plan_names(plans, 8) + ")");
  return picked;
}

/// Vertices as planned: a ring's closing vertex (a repeat of its first, as WKT, GeoJSON and CSV
/// write it) does not count.
void check_size(const RawPolygon& raw, const std::string& where) {
  const auto count = [](const std::vector<Point>& ring) {
    return ring.size() - (ring.size() > 1 && ring.front() == ring.back() ? 1 : 0);
  };
  std::size_t vertices = count(raw.ring);
  for (const auto& hole : raw.holes) vertices += count(hole);
  if (vertices > kMaxInputVertices)
    throw Error(where + (raw.name.empty() ? "" : ": plan " + raw.name) + ": " + std::to_string(vertices) +
                " vertices; at most " + std::to_string(kMaxInputVertices) + " are planned");
}

/// The input's CRS, one per file (a GeoJSON's crs member, a layer's): a geographic one (degrees) is
/// refused; a projected one gives the units. Looked up once, not per plan.
void check_crs(std::vector<RawPolygon>& plans, const std::string& where) {
  if (plans.empty() || plans.front().crs.empty()) return;
  const std::string crs = plans.front().crs;
  const CrsFacts facts = crs_facts(crs);
  if (facts.geographic)
    throw Error(where + ": the coordinates are in a geographic CRS (" + crs + (facts.name.empty() ? "" : ", " + facts.name) +
                ": degrees of longitude and latitude, not lengths); project it first (ogr2ogr -t_srs EPSG:<a "
                "projected CRS>), or if the CRS is mislabelled assign the right one (ogr2ogr -a_srs)");
  for (RawPolygon& raw : plans) {
    if (raw.crs != crs) continue;
    if (raw.units.empty()) raw.units = facts.units;
    if (crs.rfind("EPSG:", 0) != 0) raw.crs.clear();  // a CRS without an EPSG code: its units only
  }
}

/// Every plan of a file as read: named by its source, in its format, within the size limit, its
/// CRS checked.
void finish_plans(std::vector<RawPolygon>& plans, const std::string& where, InputFormat format) {
  for (RawPolygon& raw : plans) {
    raw.source = where;
    raw.format = format;
    check_size(raw, where);
  }
  check_crs(plans, where);
}

}  // namespace

std::vector<RawPolygon> parse_plans_text(const std::string& text, InputFormat format, const std::string& where,
                                         const InputSelection& selection) {
  if (text.size() > kMaxFileBytes) throw Error(where + ": input is larger than 512 MiB");
  // A UTF-8 byte order mark (editors on Windows write one) is not part of the text.
  const std::string_view body =
      text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? std::string_view(text).substr(3) : std::string_view(text);
  const std::string unmarked = body.size() == text.size() ? std::string() : std::string(body);
  const std::string& t = body.size() == text.size() ? text : unmarked;
  std::vector<RawPolygon> plans;
  std::vector<std::string> notes;
  if (format == InputFormat::kGeoJson) {
    plans = parse_geojson_plans(t, where, selection.name_field);
  } else if (format == InputFormat::kWkt) {
    plans = parse_wkt_plans(t, where, &notes);
  } else {
    RawPolygon raw;
    switch (format) {
      case InputFormat::kPol: raw.ring = parse_pol(t, where, &raw.holes); break;
      case InputFormat::kPoly: raw.ring = parse_cgal_poly(t, where, &raw.holes); break;
      case InputFormat::kCsv: raw.ring = parse_csv(t, where, &raw.holes); break;
      case InputFormat::kGraphml: raw.ring = parse_graphml(t, where, &raw.holes); break;
      case InputFormat::kGdal:
        throw Error(where + ": GIS data sources (GDAL) are read from files, not from standard input");
      default: break;
    }
    plans.push_back(std::move(raw));
  }
  if (!selection.layer.empty())
    throw Error(where + ": --layer is for GIS files with layers (GeoPackage, DXF, ...); a " + format_name(format) +
                " file has none");
  if (!selection.where.empty())
    throw Error(where + ": --where filters GIS sources read through GDAL; a " + format_name(format) +
                " file is read by guardspeed's own reader (add --format gdal to read it through GDAL)");
  plans = select_plans(std::move(plans), selection, where);
  for (RawPolygon& raw : plans) raw.notes.insert(raw.notes.end(), notes.begin(), notes.end());
  finish_plans(plans, where, format);
  return plans;
}

RawPolygon parse_polygon_text(const std::string& text, InputFormat format, const std::string& where) {
  std::vector<RawPolygon> plans = parse_plans_text(text, format, where);
  if (plans.size() != 1) throw Error(many_plans_message(where, plans));
  return std::move(plans[0]);
}

std::vector<RawPolygon> read_plans(const std::string& path, std::optional<InputFormat> format,
                                   const InputSelection& selection) {
  if (path.find('\0') != std::string::npos)
    throw Error(one_line(path) + ": a file name with a NUL character (no file has such a name)");
  if (!format) format = format_from_extension(path);
  if (!format)
    throw Error(path + ": unknown format (extension not one of .pol .poly .wkt .geojson .json "
                       ".csv .graphml[.xz], or through GDAL .gpkg .shp .fgb .kml .gml .dxf; use --format)");
  if (*format == InputFormat::kGdal) {
    std::string digest;
    {
      const std::string bytes = read_file_bytes(path);
      if (bytes.empty()) throw Error(path + ": empty file");
      digest = sha256_hex(bytes);
    }
    std::vector<RawPolygon> plans = select_plans(read_gdal(path, selection), selection, path);
    finish_plans(plans, path, InputFormat::kGdal);
    for (RawPolygon& raw : plans) raw.sha256 = digest;
    return plans;
  }
  std::string text = read_file_bytes(path);
  if (text.empty()) throw Error(path + ": empty file");
  const std::string digest = sha256_hex(text);
  if (ends_with(path, ".xz")) text = xz_decompress(text, path);
  if (text.find('\0') != std::string::npos) throw Error(path + ": binary data, not a text floor plan");
  std::vector<RawPolygon> plans = parse_plans_text(text, *format, path, selection);
  for (RawPolygon& raw : plans) raw.sha256 = digest;
  return plans;
}

RawPolygon read_polygon(const std::string& path, std::optional<InputFormat> format) {
  std::vector<RawPolygon> plans = read_plans(path, format);
  if (plans.size() != 1) throw Error(many_plans_message(path, plans));
  return std::move(plans[0]);
}

}  // namespace guardspeed
