// Replays the regression corpus (fuzz/regression/<target>/<input>) through the fuzz targets in an
// ordinary build, so that every input a fuzzer once crashed on stays fixed. Exit 0 when every
// input ran (bad input is fine; a crash ends the process, and the test fails).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

#include "fuzz_targets.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_replay DIR (holding one folder per target)\n";
    return 1;
  }
  int inputs = 0;
  for (const auto& dir : std::filesystem::directory_iterator(argv[1])) {
    if (!dir.is_directory()) continue;
    const std::string target = dir.path().filename().string();
    if (!guardspeed::fuzz::known_target(target)) {
      std::cerr << "fuzz_replay: unknown target folder " << dir.path() << "\n";
      return 1;
    }
    for (const auto& f : std::filesystem::directory_iterator(dir.path())) {
      if (!f.is_regular_file() || f.path().filename().string().rfind('.', 0) == 0) continue;
      std::ifstream in(f.path(), std::ios::binary);
      const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      guardspeed::fuzz::run_target(target, reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      ++inputs;
    }
  }
  std::cout << "fuzz_replay: " << inputs << " inputs replayed, none crashed\n";
  return inputs > 0 ? 0 : 1;
}
