// tau_2 of the Puma 560 at qn with zero velocity and acceleration: the lecture's 31.6399.
#include <cstdio>

#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/util/number_format.hpp"

int main() {
  const dynlab::Robot robot = dynlab::load_robot("puma560").robot;
  const dynlab::Model puma(robot);
  const dynlab::VecX qz = dynlab::VecX::Zero(robot.n());
  const dynlab::VecX tau = dynlab::rne(puma, *robot.configuration("qn"), qz, qz);
  std::printf("rne(qn) = %s\n", dynlab::format_number(tau(1)).c_str());
  return 0;
}
