// Explicit float32 instantiations of the foothold templates, compiled once per target.
#include "bluefoot/foothold/foothold.h"

namespace bluefoot {
namespace foothold {

template void foothold_reset<float>(const FootholdModel&, FootholdState&);
template void foothold_update<float>(const FootholdModel&, FootholdState&, const FootholdInput&,
                                     float, FootholdOutput&);
template void foothold_schedule_from_cpg<float>(const cpg::CpgOutput&, FootholdInput&);
template TrunkPose foothold_trunk_pose<float>(const FootholdState&, const float*, float, float,
                                              float);
template void foothold_feet_in_body<float>(const TrunkPose&, const Vec3f*, Vec3f*);
template bool foothold_all_down<float>(const FootholdState&);
template float foothold_step_height_m<float>(const FootholdModel&, float, float);

}  // namespace foothold
}  // namespace bluefoot
