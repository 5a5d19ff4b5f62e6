// Explicit float32 instantiations of the kinematics templates: the firmware's code, compiled (and
// warning-checked) once per target, so the chip builds prove the library builds without a heap.
#include "bluefoot/kinematics/kinematics.h"

namespace bluefoot {

template Mat3f rotation_rpy<float>(const Vec3f&);
template Pose trunk_transform<float>(const TrunkPose&);
template Pose hip_transform<float>(const RobotModel&, int, const TrunkPose&);
template void leg_fk_hip<float>(const RobotModel&, const float*, LegPoints&);
template Vec3f leg_foot_hip<float>(const RobotModel&, const float*);
template void leg_fk_world<float>(const RobotModel&, int, const TrunkPose&, const float*,
                                  LegPoints&);
template void robot_fk_world<float>(const RobotModel&, const TrunkPose&, const float*,
                                    RobotPoints&);
template void leg_link_frames_world<float>(const RobotModel&, int, const TrunkPose&, const float*,
                                           Pose*);
template void leg_ankle_reach<float>(const RobotModel&, float&, float&);
template IkResult leg_ik_hip<float>(const RobotModel&, const Vec3f&, float);
template IkResult leg_ik_world<float>(const RobotModel&, int, const TrunkPose&, const Vec3f&,
                                      float);
template std::uint8_t robot_ik_world<float>(const RobotModel&, const TrunkPose&, const Vec3f*,
                                            const float*, float*, IkResult*);
template LegJacobian leg_jacobian_hip<float>(const RobotModel&, const float*);
template Vec3f foot_velocity_hip<float>(const RobotModel&, int, const TrunkPose&, const TrunkTwist&,
                                        const Vec3f&, const Vec3f&);
template Vec3f foot_angular_velocity_hip<float>(const RobotModel&, int, const TrunkPose&,
                                                const TrunkTwist&, const Vec3f&);
template std::uint8_t joint_velocities_dls<float>(const LegJacobian&, const Vec6T<float>&,
                                                  const Vec6T<float>&, float, Vec4T<float>&);
template std::uint8_t joint_velocities_foot_gamma<float>(const RobotModel&, const float*,
                                                         const Vec3f&, float, float, Vec4T<float>&);
template Vec3f trunk_mass_point_world<float>(const RobotModel&, const TrunkPose&);
template void leg_mass_points_world<float>(const RobotModel&, int, const TrunkPose&, const float*,
                                           LegMassPoints&);
template Vec3f robot_cog_world<float>(const RobotModel&, const TrunkPose&, const float*, float*);

}  // namespace bluefoot
