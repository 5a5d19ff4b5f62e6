// The gait libraries allocate nothing: every heap entry point is hooked (operator new/delete
// replaced here, malloc/calloc/realloc/aligned_alloc/posix_memalign wrapped by the linker, see
// CMakeLists.txt) and counted while the CPG, foothold and ZMP updates run.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdlib>
#include <new>

#include "bluefoot/cpg/cpg.h"
#include "bluefoot/cpg/cpg_model.h"
#include "bluefoot/foothold/foothold.h"
#include "bluefoot/foothold/foothold_model.h"
#include "bluefoot/kinematics/kinematics.h"
#include "bluefoot/zmp/zmp.h"
#include "bluefoot/zmp/zmp_model.h"

namespace {
bool g_armed = false;
int g_allocations = 0;
void note() {
  if (g_armed) {
    ++g_allocations;
  }
}
}  // namespace

extern "C" {
void* __real_malloc(std::size_t);
void* __real_calloc(std::size_t, std::size_t);
void* __real_realloc(void*, std::size_t);
void* __real_aligned_alloc(std::size_t, std::size_t);
int __real_posix_memalign(void**, std::size_t, std::size_t);
void* __wrap_malloc(std::size_t n) {
  note();
  return __real_malloc(n);
}
void* __wrap_calloc(std::size_t n, std::size_t s) {
  note();
  return __real_calloc(n, s);
}
void* __wrap_realloc(void* p, std::size_t n) {
  note();
  return __real_realloc(p, n);
}
void* __wrap_aligned_alloc(std::size_t a, std::size_t n) {
  note();
  return __real_aligned_alloc(a, n);
}
int __wrap_posix_memalign(void** p, std::size_t a, std::size_t n) {
  note();
  return __real_posix_memalign(p, a, n);
}
}

void* operator new(std::size_t n) {
  note();
  void* p = __real_malloc(n == 0 ? 1 : n);
  if (p == nullptr) {
    std::abort();
  }
  return p;
}
void* operator new[](std::size_t n) {
  return operator new(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  note();
  void* p = nullptr;
  if (__real_posix_memalign(&p, static_cast<std::size_t>(a), n == 0 ? 1 : n) != 0) {
    std::abort();
  }
  return p;
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return operator new(n, a);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}

namespace bluefoot {
namespace {

struct Armed {
  Armed() {
    g_allocations = 0;
    g_armed = true;
  }
  ~Armed() { g_armed = false; }
};

TEST(GaitNoAlloc, TheHookSeesAllocations) {
  int seen = 0;
  {
    Armed a;
    int* volatile p = new int(3);
    delete p;
    void* volatile q = std::malloc(16);
    std::free(q);
    seen = g_allocations;
  }
  EXPECT_EQ(seen, 2);
}

TEST(GaitNoAlloc, OneSecondOfTheGaitLoopAllocatesNothing) {
  const RobotModel& robot = bluefoot_default_model();
  const cpg::CpgModel cm = cpg::cpg_default_model(robot);
  const foothold::FootholdModel fm = foothold::foothold_default_model(robot);
  const zmp::ZmpModel zm = zmp::zmp_default_model();
  cpg::CpgState cs;
  foothold::FootholdState fs;
  zmp::ZmpState zs;
  int seen = -1;
  float sink = 0.0f;
  {
    Armed a;
    cpg::cpg_reset(cm, cs, cpg::Gait::kTrot, 0.0f);
    foothold::foothold_reset(fm, fs);
    zmp::zmp_reset(zs);
    for (int k = 0; k < 100; ++k) {
      cpg::CpgInput ci;
      ci.gait = k < 50 ? cpg::Gait::kTrot : cpg::Gait::kWalk;  // includes a gait change
      ci.speed_mps = 0.1f;
      ci.reflex_enabled = true;
      ci.trunk_rate_radps[0] = 0.5f;
      cpg::CpgOutput co;
      cpg::cpg_update(cm, cs, ci, 0.01f, co);
      foothold::FootholdInput fi;
      fi.velocity_mps[0] = 0.1f;
      foothold::foothold_schedule_from_cpg(co, fi);
      foothold::FootholdOutput fo;
      foothold::foothold_update(fm, fs, fi, 0.01f, fo);
      const TrunkPose trunk = foothold::foothold_trunk_pose(fs, zs.offset_m, 0.13f, 0.0f, 0.0f);
      zmp::ZmpInput zi;
      zi.trunk = trunk;
      const float gamma[kLegCount] = {-1.5708f, -1.5708f, -1.5708f, -1.5708f};
      IkResult ik[kLegCount];
      robot_ik_world<float>(robot, trunk, fo.foot_m, gamma, zi.q_rad, ik);
      for (int i = 0; i < kLegCount; ++i) {
        zi.foot_m[i] = fo.foot_m[i];
        zi.support_weight[i] = cpg::cpg_support_weight(cm, cs, i, zm.support_lead_cycles);
      }
      zmp::ZmpOutput zo;
      zmp::zmp_update(zm, robot, zs, zi, 0.01f, zo);
      sink += zo.offset_m[0] + fo.foot_m[1](2) + co.y2[3];
    }
    seen = g_allocations;
  }
  EXPECT_EQ(seen, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace bluefoot
