// What each platform of the on-target test runtime provides (host, M-profile, R-profile).
#pragma once

namespace bluefoot::target_test {

/// Write one line of text and a newline to the test's output.
void platform_write_line(const char* text);
/// Run the test program; returns the exit code (0 = every expectation held).
int run_all();

}  // namespace bluefoot::target_test
