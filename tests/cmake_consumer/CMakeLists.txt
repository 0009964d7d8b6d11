# A separate project that uses an installed chairnav the way a C++ user would.
cmake_minimum_required(VERSION 3.16)
project(chairnav_consumer LANGUAGES CXX)
find_package(chairnav CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE chairnav::chairnav)
