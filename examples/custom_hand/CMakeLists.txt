# The custom-hand example: a hand policy in one header (three_finger_gripper.hpp) and a
# program that grasps with it. Inside the graspdb build this makes example_custom_hand and
# its test; on its own it is a user's project against an installed graspdb:
#   cmake -S examples/custom_hand -B build -DCMAKE_PREFIX_PATH=<graspdb prefix>
#   cmake --build build && build/custom_hand
cmake_minimum_required(VERSION 3.21)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  project(custom_hand LANGUAGES CXX)
  find_package(graspdb CONFIG REQUIRED)
  add_executable(custom_hand main.cpp)
  target_link_libraries(custom_hand PRIVATE graspdb::graspdb)
  return()
endif()

graspdb_add_executable(example_custom_hand main.cpp)
if(GRASPDB_BUILD_TESTS)
  add_test(NAME example.custom_hand COMMAND example_custom_hand)
  set_tests_properties(example.custom_hand PROPERTIES LABELS examples)
  # The same sources built as a separate project against the installed package.
  add_test(NAME downstream.custom_hand
           COMMAND ${CMAKE_COMMAND}
             -DGRASPDB_BUILD_DIR=${PROJECT_BINARY_DIR}
             -DDOWNSTREAM_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
             -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream-work
             -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
             -DAPP=custom_hand
             -P ${PROJECT_SOURCE_DIR}/tests/downstream/run.cmake)
  set_tests_properties(downstream.custom_hand PROPERTIES LABELS downstream COST 500)
endif()
