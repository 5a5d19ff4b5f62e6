// The platform-independent half of the on-target test runtime: counting and formatting. Output
// goes through the platform's write_text() (stdout on the host, semihosting on the target).
#include "bluefoot/target_test/target_test.h"

#include <cstring>

#include "target_test_platform.h"

namespace bluefoot::target_test {
namespace {

int g_checks = 0;
int g_failures = 0;

/// A fixed line buffer: no heap, no printf (newlib's float printf pulls in malloc).
class Line {
 public:
  Line& text(const char* s) {
    while (*s != '\0' && len_ + 1 < sizeof(buf_)) {
      buf_[len_++] = *s++;
    }
    buf_[len_] = '\0';
    return *this;
  }
  Line& dec(int64_t v) {
    if (v < 0) {
      text("-");
      return udec(static_cast<uint64_t>(-(v + 1)) + 1U);  // -(v + 1) cannot overflow at INT64_MIN
    }
    return udec(static_cast<uint64_t>(v));
  }
  Line& udec(uint64_t u) {
    char tmp[24];
    int n = 0;
    do {
      tmp[n++] = static_cast<char>('0' + static_cast<int>(u % 10U));
      u /= 10U;
    } while (u != 0U && n < 22);
    char out[24];
    for (int i = 0; i < n; ++i) {
      out[i] = tmp[n - 1 - i];
    }
    out[n] = '\0';
    return text(out);
  }
  Line& hex32(uint32_t v) {
    char out[11] = "0x";
    for (int i = 0; i < 8; ++i) {
      const uint32_t nib = (v >> (28 - 4 * i)) & 0xFU;
      out[2 + i] = static_cast<char>(nib < 10U ? '0' + nib : 'a' + nib - 10U);
    }
    out[10] = '\0';
    return text(out);
  }
  Line& f32(float v) {
    uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof(bits));
    return hex32(bits);
  }
  void emit() { print_line(buf_); }

 private:
  char buf_[200] = {};
  size_t len_ = 0;
};

}  // namespace

void expect(bool ok, const char* expr, const char* file, int line) {
  ++g_checks;
  if (!ok) {
    ++g_failures;
    Line().text("FAIL ").text(file).text(":").dec(line).text(": ").text(expr).emit();
  }
}

void expect_near(float actual, float expected, float tol, const char* expr, const char* file,
                 int line) {
  const float diff = actual > expected ? actual - expected : expected - actual;
  // NaN compares false, so a NaN never passes.
  const bool ok = diff <= tol;
  ++g_checks;
  if (!ok) {
    ++g_failures;
    Line()
        .text("FAIL ")
        .text(file)
        .text(":")
        .dec(line)
        .text(": ")
        .text(expr)
        .text(" bits ")
        .f32(actual)
        .text(" expected bits ")
        .f32(expected)
        .emit();
  }
}

void report_value(const char* name, float value) {
  Line().text("VALUE ").text(name).text(" ").f32(value).emit();
}

void report_int(const char* name, int32_t value) {
  Line().text("INT ").text(name).text(" ").dec(value).emit();
}

void report_bench(const char* name, uint64_t count) {
  Line().text("BENCH ").text(name).text(" ").udec(count).emit();
}

void print_line(const char* text) {
  platform_write_line(text);
}

int failures() {
  return g_failures;
}
int checks() {
  return g_checks;
}

}  // namespace bluefoot::target_test

namespace bluefoot::target_test {

int run_all() {
  bluefoot_target_test_run();
  Line().text("RESULT checks=").dec(g_checks).text(" failures=").dec(g_failures).emit();
  // A test that checks nothing proves nothing: count it as a failure.
  if (g_checks == 0) {
    return 1;
  }
  return g_failures > 255 ? 255 : g_failures;
}

}  // namespace bluefoot::target_test
