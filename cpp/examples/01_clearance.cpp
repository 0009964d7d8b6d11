// Builds a small world, rasterises it and prints clearances along a straight drive.
#include <cstdio>

#include "chairnav/grid.hpp"
#include "chairnav/kinematics.hpp"
#include "chairnav/world.hpp"

int main() {
  using namespace chairnav;
  World world;
  world.add_box({2.0, 0.0}, {1.0, 3.0}, 0.3);
  world.add_circle({-2.0, 2.0}, 0.8, /*known=*/false);
  const Footprint chair = Footprint::rectangle();
  const OccupancyGrid grid = OccupancyGrid::from_world(world, {{-5, -5}, {5, 5}}, 0.1, true);
  std::printf("grid %dx%d, %zu blocked cells\n", grid.rows(), grid.cols(), grid.blocked_count());
  const Unicycle chair_model;
  Pose2 pose(-3.0, -0.5, 0.0);
  for (int k = 0; k < 5; ++k) {
    std::printf("pose (%.2f, %.2f, %.2f) clearance %.3f m\n", pose.x, pose.y, pose.theta,
                world.clearance(chair, pose));
    pose = chair_model.step(pose, {0.8, 0.1}, 1.0);
  }
  return 0;
}
