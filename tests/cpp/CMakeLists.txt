find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per unit; every TEST is its own ctest entry.
set(CHAIRNAV_TEST_UNITS
  geometry
  footprint
  world
  grid
  kinematics
  dstar_lite
  search_queues
  waypoints
  pso
  local_planners
  pure_pursuit_planner
  sensor
  metrics
  velocity_smoother
  navigator
  planner_registry
  recovery
  refined_path
  path_tracker
  footprint_search
)

foreach(unit IN LISTS CHAIRNAV_TEST_UNITS)
  add_executable(test_${unit} test_${unit}.cpp)
  target_link_libraries(test_${unit} PRIVATE chairnav::chairnav GTest::gtest GTest::gtest_main)
  target_compile_options(test_${unit} PRIVATE -Wall -Wextra -Wpedantic)
  # Some tests check internals (queues, planner helpers) whose headers are not installed.
  target_include_directories(test_${unit} PRIVATE ${PROJECT_SOURCE_DIR}/cpp/src)
  gtest_discover_tests(test_${unit} DISCOVERY_TIMEOUT 60)
endforeach()
