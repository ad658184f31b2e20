// Floor plans through GDAL/OGR (in the plugin): one layer's polygons, or a DXF drawing's closed
// outlines (nested into plans by the caller, exactly). Doubles are taken exactly.
#include "gdal/read_layer.h"

#include <gdal.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <set>

#include "error.h"

namespace guardspeed::gdal {

namespace {

void register_gdal() {
  static std::once_flag once;
  std::call_once(once, [] {
    GDALAllRegister();
    // GDAL's own messages go nowhere: each failure becomes one Error line of ours.
    CPLSetErrorHandler(CPLQuietErrorHandler);
  });
}

std::string last_gdal_error() {
  const char* m = CPLGetLastErrorMsg();
  return m && *m ? std::string(" (") + one_line(m, 200) + ")" : std::string();
}

/// "EPSG:n", the units and the name of a layer's CRS; geographic refused by the caller.
CrsFacts facts_of(const OGRSpatialReference& srs, std::string* crs) {
  CrsFacts f;
  f.geographic = srs.IsGeographic();
  if (const char* name = srs.GetName()) f.name = name;
  if (srs.IsProjected() || srs.IsLocal()) {
    const double to_metre = srs.GetLinearUnits(nullptr);
    if (std::abs(to_metre - 1) < 1e-12) f.units = "m";
    else if (std::abs(to_metre - 0.3048) < 1e-9 || std::abs(to_metre - 1200.0 / 3937) < 1e-9) f.units = "ft";
  }
  if (crs) {
    const auto code_of = [](const OGRSpatialReference& s) -> std::string {
      const char* auth = s.GetAuthorityName(nullptr);
      const char* code = s.GetAuthorityCode(nullptr);
      if (auth && code && std::string(auth) == "EPSG") return std::string("EPSG:") + code;
      return "";
    };
    *crs = code_of(srs);
    if (crs->empty()) {
      std::unique_ptr<OGRSpatialReference> copy(srs.Clone());
      if (copy->AutoIdentifyEPSG() == OGRERR_NONE) *crs = code_of(*copy);
    }
  }
  return f;
}

std::vector<Point> ring_points(const OGRSimpleCurve& c, const std::string& at) {
  std::vector<Point> ring;
  ring.reserve(static_cast<std::size_t>(c.getNumPoints()));
  for (int i = 0; i < c.getNumPoints(); ++i) {
    const double x = c.getX(i), y = c.getY(i);
    if (!std::isfinite(x) || !std::isfinite(y))
      throw Error(at + ": vertex " + std::to_string(i) + " is not a finite number");
    ring.push_back({Rational(x), Rational(y)});
  }
  return ring;
}

RawPolygon polygon_plan(const OGRPolygon& p, const std::string& at) {
  RawPolygon plan;
  if (p.IsEmpty()) throw Error(at + ": an empty polygon");
  plan.ring = ring_points(*p.getExteriorRing(), at);
  for (int i = 0; i < p.getNumInteriorRings(); ++i)
    plan.holes.push_back(ring_points(*p.getInteriorRing(i), at + ": hole " + std::to_string(i + 1)));
  return plan;
}

std::string layer_names(GDALDataset& ds) {
  std::string names;
  for (int i = 0; i < ds.GetLayerCount() && i < 8; ++i)
    names += std::string(i ? ", " : "") + ds.GetLayer(i)->GetName();
  if (ds.GetLayerCount() > 8) names += ", ...";
  return names;
}

}  // namespace

const char* gdal_release() {
  register_gdal();
  return GDALVersionInfo("RELEASE_NAME");
}

bool known_crs_facts(const std::string& crs, CrsFacts& out) {
  register_gdal();
  OGRSpatialReference srs;
  OGRErr e = OGRERR_FAILURE;
  if (crs.rfind("EPSG:", 0) == 0) {
    try {
      e = srs.importFromEPSG(std::stoi(crs.substr(5)));
    } catch (const std::exception&) {
      return false;
    }
  } else if (crs == "OGC:CRS84") {
    e = srs.SetWellKnownGeogCS("CRS84");
  }
  if (e != OGRERR_NONE) return false;
  out = facts_of(srs, nullptr);
  return true;
}

void read_layer(const std::string& path, const InputSelection& selection, LayerRead& result) {
  register_gdal();
  CPLErrorReset();
  GDALDatasetUniquePtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR));
  if (!ds) throw Error(path + ": GDAL cannot open it as vector data" + last_gdal_error());
  const std::string driver = ds->GetDriver() ? ds->GetDriver()->GetDescription() : "";
  const bool dxf = driver == "DXF";
  OGRLayer* layer = nullptr;
  if (ds->GetLayerCount() == 0) throw Error(path + ": no layer (" + driver + ")");
  if (dxf) {
    layer = ds->GetLayer(0);
  } else if (!selection.layer.empty()) {
    layer = ds->GetLayerByName(selection.layer.c_str());
    if (!layer)
      throw Error(path + ": no layer '" + one_line(selection.layer, 60) + "' (layers: " + layer_names(*ds) + ")");
  } else if (ds->GetLayerCount() == 1) {
    layer = ds->GetLayer(0);
  } else {
    throw Error(path + ": holds " + std::to_string(ds->GetLayerCount()) + " layers (" + layer_names(*ds) +
                "); pick one with --layer");
  }
  const std::string layer_name = layer->GetName();
  const std::string where = dxf ? path : path + ": layer " + layer_name;
  std::string crs, units;
  if (const OGRSpatialReference* srs = layer->GetSpatialRef()) {
    const CrsFacts f = facts_of(*srs, &crs);
    if (f.geographic)
      throw Error(where + ": the coordinates are in a geographic CRS (" + (crs.empty() ? f.name : crs + ", " + f.name) +
                  ": degrees of longitude and latitude, not lengths); project it first (ogr2ogr -t_srs EPSG:<a "
                  "projected CRS>), or if the CRS is mislabelled assign the right one (ogr2ogr -a_srs)");
    units = f.units;
  }
  int name_index = -1;
  if (!selection.name_field.empty()) {
    name_index = layer->GetLayerDefn()->GetFieldIndex(selection.name_field.c_str());
    if (name_index < 0) {
      std::string fields;
      for (int i = 0; i < layer->GetLayerDefn()->GetFieldCount() && i < 12; ++i)
        fields += std::string(i ? ", " : "") + layer->GetLayerDefn()->GetFieldDefn(i)->GetNameRef();
      throw Error(where + ": no field '" + one_line(selection.name_field, 60) + "' to name plans by (--name-field; fields: " +
                  (fields.empty() ? std::string("none") : fields) + ")");
    }
  }
  if (!selection.where.empty()) {
    CPLErrorReset();
    if (layer->SetAttributeFilter(selection.where.c_str()) != OGRERR_NONE)
      throw Error(where + ": bad --where '" + one_line(selection.where, 80) + "'" + last_gdal_error());
  }
  std::vector<RawPolygon> plans;
  std::vector<Outline> outlines;
  std::set<std::string> drawing_layers;
  bool dropped_z = false, curves = false;
  int passed_over = 0;
  long long index = 0;
  layer->ResetReading();
  for (auto& feature : *layer) {
    const long long fid = feature->GetFID() == OGRNullFID ? index : feature->GetFID();
    ++index;
    std::string name = std::to_string(fid);
    std::string at = where + ": feature " + name;
    if (dxf) {
      const std::string on = feature->GetFieldAsString("Layer");
      drawing_layers.insert(on);
      if (!selection.layer.empty() && on != selection.layer) continue;
      name = feature->GetFieldAsString("EntityHandle");
      std::string kind = feature->GetFieldAsString("SubClasses");
      if (const auto colon = kind.rfind(':'); colon != std::string::npos) kind = kind.substr(colon + 1);
      at = path + ": entity " + name + " (" + kind + " on layer " + on + ")";
    } else if (name_index >= 0) {
      if (!feature->IsFieldSetAndNotNull(name_index))
        throw Error(at + ": no value in field '" + selection.name_field + "' to name it by (--name-field)");
      name = feature->GetFieldAsString(name_index);
      at = where + ": feature " + name;
    }
    const OGRGeometry* g = feature->GetGeometryRef();
    if (!g || g->IsEmpty()) {
      if (dxf) {
        ++passed_over;
        continue;
      }
      throw Error(at + " has no geometry");
    }
    std::unique_ptr<OGRGeometry> linear;
    if (g->hasCurveGeometry()) {
      linear.reset(g->getLinearGeometry());
      g = linear.get();
      curves = true;
    }
    if (g->IsMeasured()) dropped_z = true;
    if (g->Is3D()) {  // DXF gives every entity a z, mostly 0: only heights that are there are dropped
      OGREnvelope3D box;
      g->getEnvelope(&box);
      dropped_z |= box.MinZ != 0 || box.MaxZ != 0;
    }
    // DXF: a closed line or a polygon is an outline; members of collections (blocks) likewise.
    std::vector<const OGRGeometry*> todo{g};
    int part = 0;
    const int parts = wkbFlatten(g->getGeometryType()) == wkbMultiPolygon ? g->toMultiPolygon()->getNumGeometries() : 1;
    while (!todo.empty()) {
      const OGRGeometry* h = todo.back();
      todo.pop_back();
      const OGRwkbGeometryType type = wkbFlatten(h->getGeometryType());
      if (type == wkbPolygon) {
        if (dxf) {
          const OGRPolygon* p = h->toPolygon();
          outlines.push_back({name, ring_points(*p->getExteriorRing(), at)});
          for (int i = 0; i < p->getNumInteriorRings(); ++i) outlines.push_back({name, ring_points(*p->getInteriorRing(i), at)});
        } else {
          ++part;
          const std::string part_name = parts == 1 ? name : name + "." + std::to_string(part);
          plans.push_back(polygon_plan(*h->toPolygon(), parts == 1 ? at : at + " part " + std::to_string(part)));
          plans.back().name = part_name;
        }
      } else if (type == wkbMultiPolygon && !dxf) {
        const OGRMultiPolygon* m = h->toMultiPolygon();
        for (int i = m->getNumGeometries(); i-- > 0;) todo.push_back(m->getGeometryRef(i));
      } else if (dxf && (type == wkbMultiPolygon || type == wkbMultiLineString || type == wkbGeometryCollection)) {
        const OGRGeometryCollection* c = h->toGeometryCollection();
        for (int i = c->getNumGeometries(); i-- > 0;) todo.push_back(c->getGeometryRef(i));
      } else if (dxf && type == wkbLineString) {
        const OGRLineString* l = h->toLineString();
        std::vector<Point> ring = ring_points(*l, at);
        if (ring.size() < 4 || ring.front() != ring.back())
          throw Error(at + ": an open line or polyline (" + std::to_string(ring.size()) +
                      " vertices); wall outlines must be closed (close it, or pick the walls' layer with --layer)");
        outlines.push_back({name, std::move(ring)});
      } else if (dxf && (type == wkbPoint || type == wkbMultiPoint)) {
        ++passed_over;
      } else {
        throw Error(at + ": a " + OGRGeometryTypeToName(h->getGeometryType()) + ", not a polygon");
      }
    }
  }
  // Some drivers (GeoPackage: SQLite) check the filter only while reading.
  if (!selection.where.empty() && CPLGetLastErrorType() == CE_Failure)
    throw Error(where + ": bad --where '" + one_line(selection.where, 80) + "'" + last_gdal_error());
  if (dxf) {
    if (!selection.layer.empty() && !drawing_layers.count(selection.layer)) {
      std::string names;
      for (const std::string& l : drawing_layers) names += (names.empty() ? "" : ", ") + l;
      throw Error(path + ": no layer '" + one_line(selection.layer, 60) + "' in the drawing (layers: " +
                  (names.empty() ? std::string("none") : names) + ")");
    }
    if (outlines.empty())
      throw Error(path + ": no closed outline" +
                  (selection.layer.empty() ? std::string(" in the drawing") : " on layer " + selection.layer) +
                  " (walls are closed LWPOLYLINE or POLYLINE entities)");
  } else if (plans.empty()) {
    throw Error(where + ": no polygon to plan" +
                (selection.where.empty() ? std::string() : " (no feature matches --where " + one_line(selection.where, 80) + ")"));
  }
  std::vector<std::string> notes{"read through GDAL's " + driver + " driver" +
                                 (dxf ? "" : ", layer " + layer_name)};
  if (dropped_z) notes.push_back("heights (z) and measures (m) were dropped; the plan is 2-D");
  if (curves) notes.push_back("curves (arcs, bulges) were approximated by straight segments");
  if (passed_over)
    notes.push_back(std::to_string(passed_over) + " entities without an outline (points, text, empty) were passed over");
  result.plans = std::move(plans);
  result.outlines = std::move(outlines);
  result.drawing = dxf;
  result.crs = crs;
  result.units = units;
  result.notes = std::move(notes);
}

}  // namespace guardspeed::gdal
