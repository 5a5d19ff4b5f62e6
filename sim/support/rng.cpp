#include "support/rng.h"

namespace bluefoot::sim {

uint64_t derive_seed(uint64_t run_seed, const char* stream_name) {
  // FNV-1a over the name, mixed with the run seed by splitmix64.
  uint64_t h = 1469598103934665603ull;
  for (const char* c = stream_name; *c != '\0'; ++c) {
    h = (h ^ static_cast<unsigned char>(*c)) * 1099511628211ull;
  }
  uint64_t z = run_seed + 0x9e3779b97f4a7c15ull + h;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace bluefoot::sim
