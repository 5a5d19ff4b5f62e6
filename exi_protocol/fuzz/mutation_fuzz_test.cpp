// Deterministic mutation fuzz loop over the stream decoder (run by ctest with AddressSanitizer and
// UBSan): `exi_mutation_fuzz [inputs] [seed]`, default 1,000,000 inputs, seed 1. Each input is one
// to three valid frames, mutated 1-4 times by structure-aware and blind operators; some mutations
// repair the header CRC or the frame CRC afterwards so that the deeper checks are reached too.
#include <cstdio>
#include <cstdlib>
#include <random>

#include "fuzz_check_test.h"

namespace bluefoot::exi::fuzz {
namespace {

using testing::Bytes;

void fix_header_crc(Bytes* b, size_t at) {
  if (at + kHeaderSize <= b->size()) {
    wire::put_u16(&(*b)[at + 8], crc16_ccitt_false(b->data() + at, 8));
  }
}

void fix_frame_crc(Bytes* b, size_t at) {
  if (at + kHeaderSize > b->size()) {
    return;
  }
  const size_t end = at + kHeaderSize + (*b)[at + 5];
  if (end + kCrcSize <= b->size()) {
    wire::put_u16(&(*b)[end], crc16_ccitt_false(b->data() + at, end - at));
  }
}

void mutate(Bytes* b, std::mt19937& rng) {
  std::uniform_int_distribution<int> byte(0, 255);
  auto pos = [&](size_t n) { return n == 0 ? size_t{0} : rng() % n; };
  switch (rng() % 10) {
    case 0:  // flip one bit
      if (!b->empty()) {
        const size_t i = pos(b->size());
        (*b)[i] = static_cast<uint8_t>((*b)[i] ^ (1u << (rng() % 8)));
      }
      break;
    case 1:  // overwrite one byte
      if (!b->empty()) {
        (*b)[pos(b->size())] = static_cast<uint8_t>(byte(rng));
      }
      break;
    case 2:  // insert random bytes
      b->insert(b->begin() + static_cast<long>(pos(b->size() + 1)), 1 + rng() % 8,
                static_cast<uint8_t>(byte(rng)));
      break;
    case 3:  // delete a run
      if (!b->empty()) {
        const size_t at = pos(b->size());
        const size_t len = std::min(b->size() - at, size_t{1} + rng() % 16);
        b->erase(b->begin() + static_cast<long>(at), b->begin() + static_cast<long>(at + len));
      }
      break;
    case 4:  // truncate
      b->resize(pos(b->size() + 1));
      break;
    case 5:  // a false sync somewhere
      b->insert(b->begin() + static_cast<long>(pos(b->size() + 1)), {kSync0, kSync1});
      break;
    case 6:  // any header field of the first frame, header CRC repaired (reaches the later checks)
      if (b->size() >= kHeaderSize) {
        (*b)[2 + rng() % 6] = static_cast<uint8_t>(byte(rng));
        fix_header_crc(b, 0);
      }
      break;
    case 7:  // payload byte changed and both CRCs repaired (reaches bad_value and decode)
      if (b->size() > kHeaderSize) {
        (*b)[kHeaderSize + pos(b->size() - kHeaderSize)] = static_cast<uint8_t>(byte(rng));
        fix_frame_crc(b, 0);
      }
      break;
    case 8:  // duplicate a chunk
      if (!b->empty()) {
        const size_t at = pos(b->size());
        const size_t len = std::min(b->size() - at, size_t{1} + rng() % 32);
        const Bytes chunk(b->begin() + static_cast<long>(at),
                          b->begin() + static_cast<long>(at + len));
        b->insert(b->begin() + static_cast<long>(pos(b->size() + 1)), chunk.begin(), chunk.end());
      }
      break;
    default:  // length byte changed, header CRC repaired (length vs. type and oversize paths)
      if (b->size() >= kHeaderSize) {
        (*b)[5] = static_cast<uint8_t>(byte(rng));
        fix_header_crc(b, 0);
      }
      break;
  }
}

}  // namespace
}  // namespace bluefoot::exi::fuzz

int main(int argc, char** argv) {
  using namespace bluefoot::exi;
  const size_t inputs = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 1000000;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::strtoul(argv[2], nullptr, 10)) : 1;
  std::mt19937 rng(seed);
  fuzz::Totals totals;
  for (size_t i = 0; i < inputs; ++i) {
    testing::Bytes input;
    const size_t frames = 1 + rng() % 3;
    for (size_t k = 0; k < frames; ++k) {
      const testing::Bytes f =
          testing::random_frame(type_at(rng() % kTypeCount), static_cast<uint8_t>(k), rng);
      input.insert(input.end(), f.begin(), f.end());
    }
    const size_t mutations = rng() % 5;  // 0 keeps some inputs valid
    for (size_t m = 0; m < mutations; ++m) {
      fuzz::mutate(&input, rng);
    }
    fuzz::check_input(input.data(), input.size(), &totals);
  }
  std::printf("exi mutation fuzz: %zu inputs, %zu bytes, %zu frames delivered, %zu rejected\n",
              totals.inputs, totals.bytes, totals.delivered, totals.rejected);
  // The loop must actually exercise both outcomes, or it proves nothing.
  return totals.inputs == inputs && totals.delivered > inputs / 4 && totals.rejected > inputs / 4
             ? 0
             : 1;
}
