// World::reset over many runs (issue 14): the resident memory after 100 resets and after N, and, run
// under valgrind by bench/reset_memory.sh, no leak and no invalid access. Each reset takes another
// turbulence seed and wake mass, and every seventh set is refused (sigma.x < 0).
#include <refueling.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

long resident_kib() {
  std::FILE* status = std::fopen("/proc/self/status", "r");
  char line[256];
  long kib = -1;
  while (status != 0 && std::fgets(line, sizeof line, status) != 0) {
    if (std::strncmp(line, "VmRSS:", 6) == 0) kib = std::strtol(line + 6, 0, 10);
  }
  if (status != 0) std::fclose(status);
  return kib;
}

}  // namespace

int main(int argc, char** argv) {
  const int resets = argc > 1 ? std::atoi(argv[1]) : 10000;
  refueling::World world;
  refueling::Parameters parameters;
  worldc::Status status;
  int refused = 0;
  long after_100 = 0;
  for (int i = 0; i < resets; ++i) {
    parameters.Turbulence.seed = static_cast<unsigned long>(i);
    parameters.TankerVortices.mass = 100000.0 + i;
    parameters.Turbulence.sigma.x = i % 7 == 0 ? -1.0 : 1.0;
    world.reset(parameters, status);
    refused += status.is_ok() ? 0 : 1;
    if (i == 99) after_100 = resident_kib();
  }
  std::printf("resets %d refused %d resident_kib_after_100 %ld resident_kib_after_all %ld\n", resets, refused, after_100,
              resident_kib());
  return 0;
}
