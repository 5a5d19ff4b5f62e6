// The two check macros of the firmware (docs/firmware.md, "Checks"): BF_CHECK stays on in release
// builds, BF_DCHECK only in debug builds. A failed check calls bluefoot_check_failed(), which each
// port defines: the chips enter their safe state, the host makes the test or the simulated
// processor fail loudly. No exceptions anywhere.
#pragma once

extern "C" void bluefoot_check_failed(const char* file, int line, const char* expr);

#define BF_CHECK(cond)                                    \
  do {                                                    \
    if (!(cond)) {                                        \
      ::bluefoot_check_failed(__FILE__, __LINE__, #cond); \
    }                                                     \
  } while (0)

#ifdef NDEBUG
#define BF_DCHECK(cond) \
  do {                  \
    (void)sizeof(cond); \
  } while (0)
#else
#define BF_DCHECK(cond) BF_CHECK(cond)
#endif
