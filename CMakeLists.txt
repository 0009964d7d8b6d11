cmake_minimum_required(VERSION 3.21)  # PROJECT_IS_TOP_LEVEL
# The only place the version is written; pyproject.toml and chairnav.__version__ read it from here.
project(chairnav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CHAIRNAV_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(CHAIRNAV_BUILD_PYTHON "Build the pybind11 module chairnav._core" OFF)
option(CHAIRNAV_BUILD_EXAMPLES "Build the C++ examples" ${PROJECT_IS_TOP_LEVEL})
option(CHAIRNAV_ENABLE_SANITIZERS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl 0.7 REQUIRED)

if(CHAIRNAV_ENABLE_SANITIZERS)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

add_library(chairnav
  cpp/src/geometry.cpp
  cpp/src/footprint.cpp
  cpp/src/world.cpp
  cpp/src/grid.cpp
  cpp/src/kinematics.cpp
  cpp/src/astar.cpp
  cpp/src/dstar_lite.cpp
  cpp/src/waypoints.cpp
  cpp/src/pso.cpp
  cpp/src/local_planner.cpp
  cpp/src/analytic_clearance.cpp
  cpp/src/fcl_clearance.cpp
  cpp/src/planner_params.cpp
  cpp/src/planner_registry.cpp
  cpp/src/pso_planner.cpp
  cpp/src/potential_field_planner.cpp
  cpp/src/dwa_planner.cpp
  cpp/src/pure_pursuit_planner.cpp
  cpp/src/sensor.cpp
  cpp/src/metrics.cpp
  cpp/src/velocity_smoother.cpp
  cpp/src/obstacle_distance.cpp
  cpp/src/perceived_map.cpp
  cpp/src/global_path.cpp
  cpp/src/safety_stop.cpp
  cpp/src/recovery.cpp
  cpp/src/refined_path.cpp
  cpp/src/path_tracker.cpp
  cpp/src/navigator_core.cpp
  cpp/src/navigator.cpp
  cpp/src/footprint_search.cpp
)
add_library(chairnav::chairnav ALIAS chairnav)
target_compile_features(chairnav PUBLIC cxx_std_17)
target_include_directories(chairnav PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/cpp/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Internal headers (search queues, padded grids, planner helpers) live beside the sources and are
# not installed; the tests of those internals add this directory themselves.
target_include_directories(chairnav PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cpp/src)
target_link_libraries(chairnav PUBLIC Eigen3::Eigen PRIVATE fcl)
target_compile_options(chairnav PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(chairnav PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(CHAIRNAV_BUILD_PYTHON)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG REQUIRED)
  pybind11_add_module(_core
    bindings/module.cpp
    bindings/bind_core.cpp
    bindings/bind_planning.cpp
    bindings/bind_local.cpp
    bindings/bind_navigation.cpp
    bindings/bind_smoothing.cpp
    bindings/bind_footprint_search.cpp
    bindings/guard.cpp)
  target_link_libraries(_core PRIVATE chairnav::chairnav)
  target_compile_options(_core PRIVATE -Wall -Wextra -Wpedantic)
  target_compile_definitions(_core PRIVATE CHAIRNAV_VERSION="${PROJECT_VERSION}")
  install(TARGETS _core LIBRARY DESTINATION chairnav COMPONENT python)
endif()

if(CHAIRNAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()

if(CHAIRNAV_BUILD_EXAMPLES)
  add_subdirectory(cpp/examples)
endif()

# Install + export for find_package(chairnav CONFIG). The wheel installs only the python component.
if(NOT SKBUILD)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  install(TARGETS chairnav EXPORT chairnavTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY cpp/include/chairnav DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT chairnavTargets NAMESPACE chairnav::
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/chairnav)
  configure_package_config_file(cmake/chairnavConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/chairnavConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/chairnav)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/chairnavConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/chairnavConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/chairnavConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/chairnav)
endif()
