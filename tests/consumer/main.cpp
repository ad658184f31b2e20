// Solves a floor plan through the installed library and prints what a user reads from it.
#include <guardspeed/guardspeed.h>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer FILE\n";
    return 1;
  }
  try {
    guardspeed::SolveOptions options;
    options.evader_speed = 2.0;
    const guardspeed::Report r = guardspeed::solve_file(argv[1], options);
    std::cout << "guardspeed " << guardspeed::version() << ": " << r.guards_total << " guards, V_g* = "
              << r.speed_ratio * r.evader_speed << ", " << (r.proved() ? "proved" : "not proved") << ", "
              << guardspeed::report_to_json(r)["cells"].size() << " cells\n";
    return r.proved() ? 0 : 2;
  } catch (const guardspeed::Error& e) {
    std::cerr << "consumer: " << e.what() << "\n";
    return 1;
  }
}
