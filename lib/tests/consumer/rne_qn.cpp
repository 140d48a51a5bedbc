// tau_2 of the Puma 560 at qn with zero velocity and acceleration: the lecture's 31.6399.
#include <cstdio>

#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/model/eigen_layout.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/util/number_format.hpp"

int main() {
  // Built with flags that change Eigen's layout (-march=native), this program and lib disagree.
  if (dynlab::library_eigen_layout() != dynlab::caller_eigen_layout()) {
    std::fprintf(stderr, "rne_qn: compiled with Eigen alignment %zu, dynlab with %zu: use the same -march\n",
                 dynlab::caller_eigen_layout().max_static_align, dynlab::library_eigen_layout().max_static_align);
    return 2;
  }
  const dynlab::Robot robot = dynlab::load_robot("puma560").robot;
  const dynlab::Model puma(robot);
  const dynlab::VecX qz = dynlab::VecX::Zero(robot.n());
  const dynlab::VecX tau = dynlab::rne(puma, *robot.configuration("qn"), qz, qz);
  std::printf("rne(qn) = %s\n", dynlab::format_number(tau(1)).c_str());
  return 0;
}
