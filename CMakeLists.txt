cmake_minimum_required(VERSION 3.21)
project(graspdb VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only C++20 toolkit for grasp planning and grasp databases")

include(CMakeDependentOption)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(GRASPDB_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(GRASPDB_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(GRASPDB_BUILD_EXAMPLES "Build the examples and the graspdb CLI" ${PROJECT_IS_TOP_LEVEL})
option(GRASPDB_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
set(GRASPDB_SANITIZE "" CACHE STRING "Sanitizers for the project's own targets, e.g. address,undefined")

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GraspdbWarnings)
include(GraspdbSanitizers)
include(GraspdbPrecompiledHands)

# The toolkit's dependencies: every one of them is a Debian package (see README.md).
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(ccd REQUIRED CONFIG)
find_package(NLopt REQUIRED CONFIG)
find_package(Qhull REQUIRED CONFIG)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)

add_library(graspdb INTERFACE)
add_library(graspdb::graspdb ALIAS graspdb)
target_compile_features(graspdb INTERFACE cxx_std_20)
target_include_directories(graspdb INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(graspdb INTERFACE
  Eigen3::Eigen ccd NLopt::nlopt Qhull::qhull_r SQLite::SQLite3 Threads::Threads)

# Reading a hand's URDF (graspdb/hand/urdf/read_urdf_hand.hpp) needs urdfdom (Debian's
# liburdfdom-dev); without it everything else builds and the URDF tests are left out.
find_package(urdfdom QUIET CONFIG)
if(urdfdom_FOUND AND TARGET urdfdom::urdfdom_model)
  add_library(graspdb_urdf INTERFACE)
  add_library(graspdb::urdf ALIAS graspdb_urdf)
  target_link_libraries(graspdb_urdf INTERFACE graspdb urdfdom::urdfdom_model)
else()
  message(STATUS "urdfdom not found: the URDF hand reader and its tests are not built")
endif()
# The headers that include urdfdom's: the standalone-header check compiles them only with it.
set(GRASPDB_URDFDOM_HEADERS graspdb/hand/urdf/read_urdf_hand.hpp
    graspdb/hand/urdf/detail/urdfdom_model.hpp)

install(TARGETS graspdb EXPORT graspdbTargets)
install(DIRECTORY include/graspdb DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(GRASPDB_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/graspdb/cmake)
install(EXPORT graspdbTargets NAMESPACE graspdb:: DESTINATION ${GRASPDB_CMAKE_DIR})
configure_package_config_file(cmake/graspdbConfig.cmake.in
  ${PROJECT_BINARY_DIR}/graspdbConfig.cmake
  INSTALL_DESTINATION ${GRASPDB_CMAKE_DIR} PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/graspdbConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/graspdbConfig.cmake
              ${PROJECT_BINARY_DIR}/graspdbConfigVersion.cmake
              cmake/GraspdbPrecompiledHands.cmake
        DESTINATION ${GRASPDB_CMAKE_DIR})

# The project's own tests, examples and benchmarks compile the registered hands' algorithms
# once, here (graspdb_add_executable links it; a source opts in by including the header).
if(GRASPDB_BUILD_TESTS OR GRASPDB_BUILD_EXAMPLES OR GRASPDB_BUILD_BENCHMARKS)
  graspdb_add_precompiled_hands(graspdb_precompiled_hands)
  graspdb_set_warnings(graspdb_precompiled_hands)
  graspdb_set_sanitizers(graspdb_precompiled_hands)
endif()

if(GRASPDB_BUILD_TESTS)
  enable_testing()
endif()
# In this order a parallel build starts the longest units (the CLI, the test modules) early
# and ends on the benchmarks' short ones, so no core idles at the end.
if(GRASPDB_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(GRASPDB_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(GRASPDB_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(GRASPDB_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
