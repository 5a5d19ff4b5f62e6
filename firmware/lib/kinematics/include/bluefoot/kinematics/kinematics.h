// The BlueFoot kinematics library (thesis 4.1, 5.4): include this one header.
//   leg_fk.h        eq. 4.1-4.9   forward kinematics, hip and world frames, link frames
//   leg_ik.h        eq. 4.10-4.11 inverse kinematics with status and fallback
//   leg_velocity.h  eq. 4.12-4.14 Jacobian, foot velocities, damped least squares
//   cog.h           eq. 5.11      centre of gravity and point masses
// All functions are templates on the scalar; the library instantiates them for float (the
// firmware's type), the host tests also use double.
#pragma once

#include "bluefoot/kinematics/cog.h"
#include "bluefoot/kinematics/leg_fk.h"
#include "bluefoot/kinematics/leg_ik.h"
#include "bluefoot/kinematics/leg_velocity.h"
#include "bluefoot/kinematics/types.h"
