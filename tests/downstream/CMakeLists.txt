cmake_minimum_required(VERSION 3.21)
project(graspdb_downstream LANGUAGES CXX)
find_package(graspdb CONFIG REQUIRED)
add_executable(downstream_app main.cpp)
target_link_libraries(downstream_app PRIVATE graspdb::graspdb)
# The package also ships the helper that compiles the registered hands once (not built here:
# the in-tree build uses the same function for its tests).
if(NOT COMMAND graspdb_add_precompiled_hands)
  message(FATAL_ERROR "find_package(graspdb) did not define graspdb_add_precompiled_hands()")
endif()
# A hand of the user's own, from its URDF, and a graspdb CLI that knows it by name
# (run.cmake plans and stores grasps with it).
if(DOWNSTREAM_CLI)
  graspdb_add_hand(downstream_hands two-finger URDF ${CMAKE_CURRENT_SOURCE_DIR}/two_finger.urdf)
  graspdb_add_cli(downstream_graspdb HANDS two-finger)
endif()
