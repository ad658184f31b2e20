// Solves a floor plan through the installed library and prints what a user reads from it. It
// includes glibc's <error.h> too: only include/ is on the include path, so guardspeed's error.h
// (installed as <guardspeed/error.h>) cannot shadow it.
#include <error.h>
#include <guardspeed/guardspeed.h>
#include <guardspeed/report/write_certificate.h>
#include <guardspeed/report/write_front.h>
#include <guardspeed/report/write_geojson.h>
#include <guardspeed/report/write_html.h>

#include <iostream>
#include <sstream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer FILE\n";
    return 1;
  }
  try {
    guardspeed::SolveOptions options;
    options.evader_speed = 2.0;
    const guardspeed::Report r = guardspeed::solve_file(argv[1], options);
    (void)error_message_count;  // glibc's <error.h>, not guardspeed's
    std::ostringstream geojson;
    guardspeed::write_geojson(r, geojson);
    if (geojson.str().find("FeatureCollection") == std::string::npos) return 3;
    std::ostringstream page;
    guardspeed::write_html(r, nullptr, page);
    if (page.str().find("guardspeed-viewer/1") == std::string::npos) return 3;
    std::cout << "guardspeed " << guardspeed::version() << ": " << r.guards_total << " guards, V_g* = "
              << r.speed_ratio * r.evader_speed << ", " << (r.proved() ? "proved" : "not proved") << ", "
              << guardspeed::report_to_json(r)["cells"].size() << " cells\n";
    return r.proved() ? 0 : 2;
  } catch (const guardspeed::Error& e) {
    std::cerr << "consumer: " << e.what() << "\n";
    return 1;
  }
}
