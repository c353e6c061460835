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
include(GraspdbHands)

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
if(TARGET graspdb_urdf)
  install(TARGETS graspdb_urdf EXPORT graspdbTargets)
  set_target_properties(graspdb_urdf PROPERTIES EXPORT_NAME urdf)
  set(GRASPDB_HAS_URDFDOM ON)
else()
  set(GRASPDB_HAS_URDFDOM OFF)
endif()
install(DIRECTORY include/graspdb DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(GRASPDB_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/graspdb/cmake)
install(EXPORT graspdbTargets NAMESPACE graspdb:: DESTINATION ${GRASPDB_CMAKE_DIR})
# The CLI's sources (graspdb_add_cli builds a user's own CLI from them) and the bundled data.
set(GRASPDB_CLI_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/graspdb/cli)
set(GRASPDB_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/graspdb/data)
configure_package_config_file(cmake/graspdbConfig.cmake.in
  ${PROJECT_BINARY_DIR}/graspdbConfig.cmake
  INSTALL_DESTINATION ${GRASPDB_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR GRASPDB_CLI_INSTALL_DIR GRASPDB_DATA_INSTALL_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/graspdbConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/graspdbConfig.cmake
              ${PROJECT_BINARY_DIR}/graspdbConfigVersion.cmake
              cmake/GraspdbPrecompiledHands.cmake
              cmake/GraspdbHands.cmake
        DESTINATION ${GRASPDB_CMAKE_DIR})

# The project's own tests, examples and benchmarks compile the registered hands' algorithms
# once, here (graspdb_add_executable links it; a source opts in by including the header).
if(GRASPDB_BUILD_TESTS OR GRASPDB_BUILD_EXAMPLES OR GRASPDB_BUILD_BENCHMARKS)
  graspdb_add_precompiled_hands(graspdb_precompiled_hands)
  graspdb_set_warnings(graspdb_precompiled_hands)
  graspdb_set_sanitizers(graspdb_precompiled_hands)
endif()

# The hand-policy generator (`graspdb-hand-policy`, the CLI's `hand-policy` on its own: CMake's
# graspdb_add_hand runs it at build time) and the hands that ship, generated from their URDFs
# (examples/data/hands/, licences beside) and compiled once in graspdb_shipped_hands.
set(GRASPDB_SHIPPED_HANDS "")
if(TARGET graspdb::urdf AND (GRASPDB_BUILD_TESTS OR GRASPDB_BUILD_EXAMPLES OR GRASPDB_BUILD_BENCHMARKS))
  set(cli_dir ${PROJECT_SOURCE_DIR}/examples/cli)
  add_executable(graspdb_hand_policy ${cli_dir}/tools/graspdb_hand_policy.cpp ${cli_dir}/hand_policy.cpp)
  target_link_libraries(graspdb_hand_policy PRIVATE graspdb::urdf)
  target_compile_definitions(graspdb_hand_policy PRIVATE GRASPDB_CLI_HAS_URDFDOM=1)
  set_target_properties(graspdb_hand_policy PROPERTIES OUTPUT_NAME graspdb-hand-policy EXPORT_NAME hand_policy)
  graspdb_set_warnings(graspdb_hand_policy)
  graspdb_set_sanitizers(graspdb_hand_policy)
  add_executable(graspdb::hand_policy ALIAS graspdb_hand_policy)
  install(TARGETS graspdb_hand_policy EXPORT graspdbTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  set(GRASPDB_HAND_POLICY_COMMAND graspdb_hand_policy)
  set(hands_dir ${PROJECT_SOURCE_DIR}/examples/data/hands)
  graspdb_add_hand(graspdb_shipped_hand_policies franka-hand URDF ${hands_dir}/franka-hand/franka_hand.urdf)
  graspdb_add_hand(graspdb_shipped_hand_policies allegro URDF ${hands_dir}/allegro-right/allegro_hand_right.urdf
                   CONFIG ${hands_dir}/allegro-right/allegro.json)
  graspdb_add_hand(graspdb_shipped_hand_policies leap URDF ${hands_dir}/leap-right/leap_hand_right.urdf
                   CONFIG ${hands_dir}/leap-right/leap.json)
  graspdb_add_hand(graspdb_shipped_hand_policies barrett-urdf URDF ${hands_dir}/barrett-bh8-280/bhand_model.urdf
                   CONFIG ${hands_dir}/barrett-bh8-280/barrett-urdf.json)
  set(GRASPDB_SHIPPED_HANDS franka-hand allegro leap barrett-urdf)
  graspdb_add_precompiled_hands(graspdb_shipped_hands HANDS ${GRASPDB_SHIPPED_HANDS}
                                BUILTIN graspdb_precompiled_hands)
  # Built for what links it (the CLI, the URDF tests, the hand benchmarks), not on its own: a
  # filtered test build (CI's ThreadSanitizer stage) has none of them.
  set_target_properties(graspdb_shipped_hands PROPERTIES EXCLUDE_FROM_ALL ON)
  graspdb_set_warnings(graspdb_shipped_hands)
  graspdb_set_sanitizers(graspdb_shipped_hands)
elseif(NOT TARGET graspdb::urdf)
  message(STATUS "urdfdom not found: no hand-policy generator, and the CLI ships without the URDF hands")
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
