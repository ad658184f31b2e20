#pragma once
// The benchmarks' polygon instances: GUARDSPEED_DATA_DIR (tests/data/polygons by default). A
// benchmark with no data is an error, not an empty table.
#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace guardspeed::bench {

/// Exits with status 1 and one line when the data folder holds no AGPLIB instances.
inline void require_data(const char* program) {
  const std::filesystem::path dir = std::filesystem::path(GUARDSPEED_DATA_DIR) / "agplib";
  if (!std::filesystem::is_directory(dir) || std::filesystem::is_empty(dir)) {
    std::cerr << program << ": error: no polygon instances in " << GUARDSPEED_DATA_DIR
              << " (configure with -DGUARDSPEED_DATA_DIR=...)\n";
    std::exit(1);
  }
}

}  // namespace guardspeed::bench
