#pragma once
// Table 1, basic level: Forward, Backoff, Turn Left, Turn Right, Grasp, Release.
// Each is a direct mapping to motor powers.
#include "core/readings.hpp"

namespace forager::basic {

constexpr MotorCommand forward(int left, int right) { return {left, right, 0}; }
constexpr MotorCommand forward(int power) { return forward(power, power); }
constexpr MotorCommand backoff(int power) { return {-power, -power, 0}; }
constexpr MotorCommand turn_left(int power) { return {-power, power, 0}; }
constexpr MotorCommand turn_right(int power) { return {power, -power, 0}; }
// Motor C drives the gripper: positive closes it on the object, negative opens it.
constexpr MotorCommand grasp(int power) { return {0, 0, power}; }
constexpr MotorCommand release(int power) { return {0, 0, -power}; }

} // namespace forager::basic
