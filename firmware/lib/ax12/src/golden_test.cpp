// The golden vectors (golden/vectors.txt) that tools/bluefoot ax12 checks too: the C++ encoders
// and parser must give exactly the bytes and verdicts listed there.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bluefoot/ax12/parser.h"
#include "bluefoot/ax12/protocol.h"

namespace bluefoot::ax12 {
namespace {

std::vector<uint8_t> hex_bytes(const std::string& s) {
  std::vector<uint8_t> out;
  std::istringstream in(s);
  std::string tok;
  while (in >> tok) {
    out.push_back(static_cast<uint8_t>(std::stoul(tok, nullptr, 16)));
  }
  return out;
}

std::vector<int> numbers(std::istringstream& in) {
  std::vector<int> v;
  std::string tok;
  while (in >> tok) {
    v.push_back(std::stoi(tok, nullptr, 0));
  }
  return v;
}

std::vector<uint8_t> encode_line(const std::string& op, std::istringstream& args) {
  uint8_t out[kMaxPacket];
  size_t n = 0;
  if (op == "sync-write") {
    int addr = 0;
    int len = 0;
    args >> addr >> len;
    std::vector<uint8_t> ids;
    std::vector<uint8_t> data;
    std::string tok;
    while (args >> tok) {
      const size_t colon = tok.find(':');
      ids.push_back(static_cast<uint8_t>(std::stoi(tok.substr(0, colon), nullptr, 0)));
      std::istringstream bytes(tok.substr(colon + 1));
      std::string b;
      while (std::getline(bytes, b, ',')) {
        data.push_back(static_cast<uint8_t>(std::stoi(b, nullptr, 0)));
      }
    }
    n = encode_sync_write(static_cast<uint8_t>(addr), static_cast<uint8_t>(len), ids.data(),
                          data.data(), ids.size(), out, sizeof out);
    return {out, out + n};
  }
  const std::vector<int> v = numbers(args);
  std::vector<uint8_t> rest;
  for (size_t i = 2; i < v.size(); ++i) {
    rest.push_back(static_cast<uint8_t>(v[i]));
  }
  const auto id = static_cast<uint8_t>(v.at(0));
  if (op == "ping") {
    n = encode_ping(id, out, sizeof out);
  } else if (op == "read") {
    n = encode_read(id, static_cast<uint8_t>(v.at(1)), static_cast<uint8_t>(v.at(2)), out,
                    sizeof out);
  } else if (op == "write") {
    n = encode_write(id, static_cast<uint8_t>(v.at(1)), rest.data(), rest.size(), out, sizeof out);
  } else if (op == "status") {
    n = encode_status(id, static_cast<uint8_t>(v.at(1)), rest.data(), rest.size(), out, sizeof out);
  }
  return {out, out + n};
}

TEST(Ax12Golden, EveryVectorMatches) {
  std::ifstream f(AX12_GOLDEN_FILE);
  ASSERT_TRUE(f.good()) << AX12_GOLDEN_FILE;
  std::string line;
  int encodes = 0;
  int decodes = 0;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') {
      continue;
    }
    const size_t eq = line.find(" = ");
    ASSERT_NE(eq, std::string::npos) << line;
    std::istringstream lhs(line.substr(0, eq));
    const std::string rhs = line.substr(eq + 3);
    std::string op;
    lhs >> op;
    if (op == "decode") {
      std::string hex;
      std::getline(lhs, hex);
      const std::vector<uint8_t> b = hex_bytes(hex);
      Packet p{};
      const ParseError e = parse_packet(b.data(), b.size(), &p);
      std::string got = parse_error_name(e);
      if (e == ParseError::kOk || e == ParseError::kBadChecksum) {
        got += classify(p) == PacketKind::kInstruction ? " instruction" : " status";
      }
      EXPECT_EQ(got, rhs) << line;
      ++decodes;
    } else {
      EXPECT_EQ(encode_line(op, lhs), hex_bytes(rhs)) << line;
      ++encodes;
    }
  }
  EXPECT_GE(encodes, 15);
  EXPECT_GE(decodes, 15);
}

}  // namespace
}  // namespace bluefoot::ax12
