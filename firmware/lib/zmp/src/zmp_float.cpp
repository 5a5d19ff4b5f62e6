// Explicit float32 instantiations of the ZMP templates, compiled once per target.
#include "bluefoot/zmp/zmp.h"

namespace bluefoot {
namespace zmp {

template Vec3f zmp_static<float>(const RobotModel&, const TrunkPose&, const float*, const float*,
                                 const Vec3f&, const Vec3f&, const Vec3f&, Vec3f*);
template Vec3f zmp_support_center<float>(const Vec3f*, const float*);
template float zmp_support_margin<float>(const Vec3f*, const float*, float, const Vec3f&, int*);
template void zmp_reach_force<float>(const ZmpModel&, const RobotModel&, const TrunkPose&,
                                     const Vec3f*, float*);
template void zmp_update<float>(const ZmpModel&, const RobotModel&, ZmpState&, const ZmpInput&,
                                float, ZmpOutput&);

}  // namespace zmp
}  // namespace bluefoot
