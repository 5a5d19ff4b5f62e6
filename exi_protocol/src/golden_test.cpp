// The golden vectors (golden/vectors.json) shared with the Python tests: C++ encodes every
// vector's fields to exactly its bytes, and decodes its bytes to exactly its fields.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "bluefoot/exi/stream_decoder.h"
#include "random_packets_test.h"

namespace bluefoot::exi {
namespace {

using nlohmann::json;
using testing::Bytes;

Bytes from_hex(const std::string& h) {
  Bytes out;
  for (size_t i = 0; i + 1 < h.size(); i += 2) {
    out.push_back(static_cast<uint8_t>(std::stoi(h.substr(i, 2), nullptr, 16)));
  }
  return out;
}

template <typename T>
void set_scalar(T* dst, const json& v) {
  *dst = v.get<T>();
}

// Field setters from JSON, one per wire field name, written against the generated structs.
void fill_status(StatusVector* s, const json& f) {
  set_scalar(&s->master_toggles, f.at("master_toggles"));
  set_scalar(&s->power_toggles, f.at("power_toggles"));
  set_scalar(&s->battery_voltage_dV, f.at("battery_voltage_dV"));
  set_scalar(&s->power_faults, f.at("power_faults"));
  set_scalar(&s->feedback_toggles, f.at("feedback_toggles"));
  set_scalar(&s->network_info, f.at("network_info"));
}

template <typename T, size_t N>
void fill_array(T (&dst)[N], const json& v) {
  ASSERT_EQ(v.size(), N);
  for (size_t i = 0; i < N; ++i) {
    dst[i] = v[i].get<T>();
  }
}

template <size_t N>
void fill_text(char (&dst)[N], uint8_t* len, const json& hex) {
  const Bytes b = from_hex(hex.get<std::string>());
  ASSERT_LE(b.size(), N);
  *len = static_cast<uint8_t>(b.size());
  if (!b.empty()) {
    std::memcpy(dst, b.data(), b.size());
  }
}

// Builds the typed struct of vector `v` and encodes it; returns the bytes (empty if unknown).
Bytes encode_vector(const json& v) {
  const std::string type = v.at("type");
  const json& f = v.at("fields");
  const auto seq = v.at("seq").get<uint8_t>();
  Bytes out(kMaxFrame);
  size_t n = 0;
  if (type == "GsToTm4c") {
    GsToTm4c p{};
    fill_status(&p.status, f);
    fill_text(p.script, &p.script_len, v.at("text_hex").at("script"));
    n = encode(p, seq, out.data(), out.size());
  } else if (type == "Tm4cToRm48Script") {
    Tm4cToRm48Script p{};
    fill_status(&p.status, f);
    fill_text(p.script, &p.script_len, v.at("text_hex").at("script"));
    n = encode(p, seq, out.data(), out.size());
  } else if (type == "Tm4cToGs") {
    Tm4cToGs p{};
    fill_status(&p.status, f);
    fill_array(p.joint_position_100urad, f.at("joint_position_100urad"));
    n = encode(p, seq, out.data(), out.size());
  } else if (type == "Tm4cToRm48") {
    Tm4cToRm48 p{};
    fill_status(&p.status, f);
    fill_array(p.joint_position_100urad, f.at("joint_position_100urad"));
    n = encode(p, seq, out.data(), out.size());
  } else if (type == "Rm48ToTm4c") {
    Rm48ToTm4c p{};
    fill_status(&p.status, f);
    fill_array(p.joint_command_100urad, f.at("joint_command_100urad"));
    n = encode(p, seq, out.data(), out.size());
  } else if (type == "Rm48ToOdroid") {
    Rm48ToOdroid p{};
    fill_status(&p.status, f);
    fill_array(p.orientation_rad, f.at("orientation_rad"));
    fill_array(p.angular_rate_radps, f.at("angular_rate_radps"));
    fill_array(p.trunk_position_m, f.at("trunk_position_m"));
    fill_array(p.foot_position_m, f.at("foot_position_m"));
    n = encode(p, seq, out.data(), out.size());
  } else if (type == "OdroidToRm48") {
    OdroidToRm48 p{};
    fill_status(&p.status, f);
    set_scalar(&p.forward_velocity_mps, f.at("forward_velocity_mps"));
    set_scalar(&p.turning_rate_radps, f.at("turning_rate_radps"));
    fill_array(p.trunk_pose_rad, f.at("trunk_pose_rad"));
    fill_array(p.foothold_m, f.at("foothold_m"));
    fill_array(p.trunk_position_m, f.at("trunk_position_m"));
    n = encode(p, seq, out.data(), out.size());
  }
  out.resize(n);
  return out;
}

json load_vectors() {
  std::ifstream in(BLUEFOOT_EXI_GOLDEN);
  EXPECT_TRUE(in.good()) << BLUEFOOT_EXI_GOLDEN;
  return json::parse(in);
}

TEST(Golden, EveryTypeHasVectors) {
  const json doc = load_vectors();
  for (size_t i = 0; i < kTypeCount; ++i) {
    size_t n = 0;
    for (const json& v : doc.at("vectors")) {
      n += v.at("type") == type_at(i).name ? 1 : 0;
    }
    EXPECT_GE(n, 2u) << type_at(i).name;
  }
  EXPECT_EQ(doc.at("crc_check_value").get<std::string>(), "0x29B1");
}

TEST(Golden, CppEncodesEveryVectorToItsBytes) {
  const json doc = load_vectors();  // kept alive: a range-for over a temporary's member dangles
  for (const json& v : doc.at("vectors")) {
    EXPECT_EQ(encode_vector(v), from_hex(v.at("hex"))) << v.at("name");
  }
}

TEST(Golden, CppDecodesEveryVectorToItsFields) {
  const json doc = load_vectors();
  Bytes stream;
  for (const json& v : doc.at("vectors")) {
    const Bytes b = from_hex(v.at("hex"));
    stream.insert(stream.end(), b.begin(), b.end());
  }
  testing::Collector got;
  StreamDecoder dec(&testing::Collector::on_frame, &got);
  dec.push(stream.data(), stream.size());
  ASSERT_EQ(got.frames.size(), doc.at("vectors").size());
  size_t i = 0;
  for (const json& v : doc.at("vectors")) {
    const Bytes& f = got.frames[i++];
    const TypeInfo* t = find_type(f[3]);
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->name, v.at("type").get<std::string>());
    EXPECT_EQ(f[4], v.at("seq").get<int>());
    // Every field of the decoded frame equals the vector's value (floats bit for bit).
    const json& fields = v.at("fields");
    const uint8_t* q = f.data() + kHeaderSize;
    for (size_t k = 0; k < t->field_count; ++k) {
      const FieldInfo& fi = t->fields[k];
      if (fi.type == WireType::kText) {
        const Bytes text(q + fi.offset, f.data() + f.size() - kCrcSize);
        EXPECT_EQ(text, from_hex(v.at("text_hex").at(fi.name))) << v.at("name");
        continue;
      }
      const json& want = fields.at(fi.name);
      for (size_t e = 0; e < fi.count; ++e) {
        const json& w = want.is_array() ? want.at(e) : want;
        const uint8_t* at = q + fi.offset;
        switch (fi.type) {
          case WireType::kU8:
            EXPECT_EQ(wire::get_u8(at + e), w.get<int>()) << fi.name;
            break;
          case WireType::kU16:
            EXPECT_EQ(wire::get_u16(at + 2 * e), w.get<int>()) << fi.name;
            break;
          case WireType::kI16:
            EXPECT_EQ(wire::get_i16(at + 2 * e), w.get<int>()) << fi.name;
            break;
          case WireType::kU32:
            EXPECT_EQ(wire::get_u32(at + 4 * e), w.get<uint32_t>()) << fi.name;
            break;
          case WireType::kF32:
            EXPECT_EQ(wire::get_f32(at + 4 * e), w.get<float>()) << fi.name;
            break;
          case WireType::kText:
            break;
        }
      }
    }
  }
  EXPECT_EQ(dec.counters().delivered, doc.at("vectors").size());
}

// The damaged stream of the golden file: the C++ decoder delivers the same frames as the Python
// one and ends with the same counters, kind by kind.
TEST(Golden, DamagedStreamGivesTheSameFramesAndCountersAsPython) {
  const json doc = load_vectors();
  const json& s = doc.at("stream");
  std::map<std::string, Bytes> by_name;
  for (const json& v : doc.at("vectors")) {
    by_name[v.at("name")] = from_hex(v.at("hex"));
  }
  const Bytes stream = from_hex(s.at("hex"));
  testing::Collector got;
  StreamDecoder dec(&testing::Collector::on_frame, &got);
  dec.push(stream.data(), stream.size());
  ASSERT_EQ(got.frames.size(), s.at("delivered").size());
  for (size_t i = 0; i < got.frames.size(); ++i) {
    EXPECT_EQ(got.frames[i], by_name.at(s.at("delivered").at(i))) << i;
  }
  const json& want = s.at("counters");
  const DecoderCounters& c = dec.counters();
  EXPECT_EQ(c.delivered, want.at("delivered").get<uint32_t>());
  EXPECT_EQ(c.bad_header_crc, want.at("bad_header_crc").get<uint32_t>());
  EXPECT_EQ(c.version_mismatch, want.at("version_mismatch").get<uint32_t>());
  EXPECT_EQ(c.oversize, want.at("oversize").get<uint32_t>());
  EXPECT_EQ(c.unknown_type, want.at("unknown_type").get<uint32_t>());
  EXPECT_EQ(c.schema_mismatch, want.at("schema_mismatch").get<uint32_t>());
  EXPECT_EQ(c.bad_length, want.at("bad_length").get<uint32_t>());
  EXPECT_EQ(c.bad_crc, want.at("bad_crc").get<uint32_t>());
  EXPECT_EQ(c.bad_value, want.at("bad_value").get<uint32_t>());
  EXPECT_EQ(c.seq_gaps, want.at("seq_gaps").get<uint32_t>());
  EXPECT_EQ(c.seq_resets, want.at("seq_resets").get<uint32_t>());
  EXPECT_EQ(c.discarded_bytes, want.at("discarded_bytes").get<uint32_t>());
  EXPECT_EQ(dec.buffered(), want.at("buffered_bytes").get<size_t>());
  EXPECT_GT(c.bad_crc + c.bad_header_crc, 10u);  // the stream really is damaged
}

}  // namespace
}  // namespace bluefoot::exi
