find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest executable per module, `test_<module>`, from the files of its folder
# (tests/<module>/ mirrors include/graspdb/<module>/). Its sources compile as one unity
# translation unit: the toolkit is header-only, so every file parses, instantiates and emits
# much the same code, and one unit per module pays for it once (GCC 12 -O3: 380 s of CPU for
# the suite's units, against 643 s in batches of four files). A file's helpers live in an
# anonymous namespace and must not share a name with another file's of the same module.
# GRASPDB_TEST_FILTER, a regular expression on `<module>/<file stem>`, builds only the files it
# matches (CI's ThreadSanitizer stage builds only the thread-count tests).
set(GRASPDB_TEST_FILTER "" CACHE STRING "Build only the test files whose <module>/<stem> matches")
set(GRASPDB_TEST_UNITY_BATCH 0 CACHE STRING
    "Test files per unity translation unit (0: the whole module; 1: no unity build)")
include(support/suite_tests.cmake)
file(GLOB GRASPDB_TEST_MODULES LIST_DIRECTORIES true RELATIVE ${PROJECT_SOURCE_DIR}/include/graspdb
     ${PROJECT_SOURCE_DIR}/include/graspdb/*)
# One module tests the CLI's code rather than a library module: browser, its headless Chromium
# client (examples/cli/chromium.hpp) and the viewer page `graspdb view` writes, shown in it.
if(TARGET graspdb_cli)
  list(APPEND GRASPDB_TEST_MODULES browser)
endif()
# Another tests the URDF reader (hand/urdf/), apart from hand's because it needs urdfdom.
if(TARGET graspdb::urdf)
  list(APPEND GRASPDB_TEST_MODULES urdf)
endif()
foreach(module IN LISTS GRASPDB_TEST_MODULES)
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${module})
    continue()
  endif()
  file(GLOB candidates CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  set(sources)
  foreach(source IN LISTS candidates)
    get_filename_component(stem ${source} NAME_WE)
    if(GRASPDB_TEST_FILTER STREQUAL "" OR "${module}/${stem}" MATCHES "${GRASPDB_TEST_FILTER}")
      list(APPEND sources ${source})
    endif()
  endforeach()
  if(NOT sources)
    continue()
  endif()
  set(target test_${module})
  graspdb_add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE GTest::gtest_main GTest::gmock)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE
    GRASPDB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    GRASPDB_EXAMPLES_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/data")
  set_target_properties(${target} PROPERTIES
    UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${GRASPDB_TEST_UNITY_BATCH})
  if(module STREQUAL "browser")
    graspdb_add_suite_tests(${target} ${module} SKIPS_SHOWN)
  else()
    graspdb_add_suite_tests(${target} ${module})
  endif()
endforeach()

# The URDF tests read the generated hands (the shipped ones, compiled once in
# graspdb_shipped_hands) and a test gripper generated here, against their URDFs.
if(TARGET test_urdf)
  target_link_libraries(test_urdf PRIVATE graspdb::urdf graspdb_shipped_hands)
  graspdb_add_hand(test_urdf test-gripper URDF ${CMAKE_CURRENT_SOURCE_DIR}/data/urdf/generator/gripper.urdf
                   CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/data/urdf/generator/gripper.json)
endif()

# The custom-hand test includes the example's hand header (examples/custom_hand/).
if(TARGET test_hand)
  target_include_directories(test_hand PRIVATE ${PROJECT_SOURCE_DIR}/examples)
endif()

# The exchange tests read the written JSON back with the CLI's reader (examples/cli/).
if(TARGET test_exchange)
  target_include_directories(test_exchange PRIVATE ${PROJECT_SOURCE_DIR}/examples)
endif()

# The browser tests include the CLI's headers and run the built CLI for their pages.
if(TARGET test_browser)
  target_include_directories(test_browser PRIVATE ${PROJECT_SOURCE_DIR}/examples)
  target_compile_definitions(test_browser PRIVATE GRASPDB_CLI="$<TARGET_FILE:graspdb_cli>")
  add_dependencies(test_browser graspdb_cli)
endif()

# The builder's crash-safety test kills a real `graspdb build` process.
if(TARGET test_database AND TARGET graspdb_cli)
  target_compile_definitions(test_database PRIVATE GRASPDB_CLI="$<TARGET_FILE:graspdb_cli>")
  add_dependencies(test_database graspdb_cli)
endif()

# A filtered build holds only the chosen test files.
if(NOT GRASPDB_TEST_FILTER STREQUAL "")
  return()
endif()

# The installed package, used from a separate project exactly as a user would.
add_test(NAME downstream.find_package
         COMMAND ${CMAKE_COMMAND}
           -DGRASPDB_BUILD_DIR=${PROJECT_BINARY_DIR}
           -DDOWNSTREAM_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/downstream
           -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream-work
           -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
           -DDOWNSTREAM_CLI=$<BOOL:$<TARGET_EXISTS:graspdb_hand_policy>>
           -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run.cmake)
# The longest entry (it builds a whole CLI): started first, beside the rest of the suite.
set_tests_properties(downstream.find_package PROPERTIES LABELS downstream COST 1000)

if(TARGET graspdb_cli)
  add_subdirectory(cli)
endif()

# Every public header compiles on its own: one translation unit per header, checked with
# -fsyntax-only (tests/support/syntax_only.sh: parsing and template checking, no code), so a
# missing include fails the build. Which compiler checks is immaterial to what it proves, and
# clang's front end does it in half GCC's time (database/builder.hpp: 17 s against 34 s), so by
# default only a clang build checks; CI's clang sanitizer build does.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(graspdb_check_headers_default ON)
else()
  set(graspdb_check_headers_default OFF)
endif()
option(GRASPDB_CHECK_STANDALONE_HEADERS "Check that every public header compiles on its own"
       ${graspdb_check_headers_default})
if(GRASPDB_CHECK_STANDALONE_HEADERS)
  file(GLOB_RECURSE GRASPDB_PUBLIC_HEADERS CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
       ${PROJECT_SOURCE_DIR}/include/graspdb/*.hpp)
  if(NOT TARGET graspdb::urdf)
    list(REMOVE_ITEM GRASPDB_PUBLIC_HEADERS ${GRASPDB_URDFDOM_HEADERS})
  endif()
  set(header_units)
  foreach(header IN LISTS GRASPDB_PUBLIC_HEADERS)
    string(MAKE_C_IDENTIFIER ${header} unit)
    set(unit_file ${CMAKE_CURRENT_BINARY_DIR}/standalone_headers/${unit}.cpp)
    file(CONFIGURE OUTPUT ${unit_file} CONTENT "#include <${header}>\n")
    list(APPEND header_units ${unit_file})
  endforeach()
  add_library(test_standalone_headers OBJECT ${header_units})
  target_link_libraries(test_standalone_headers PRIVATE graspdb::graspdb)
  if(TARGET graspdb::urdf)
    target_link_libraries(test_standalone_headers PRIVATE graspdb::urdf)
  endif()
  graspdb_set_warnings(test_standalone_headers)
  set_target_properties(test_standalone_headers PROPERTIES
    CXX_COMPILER_LAUNCHER ${CMAKE_CURRENT_SOURCE_DIR}/support/syntax_only.sh)
endif()

# The include layering (module order, detail/ headers, the CLI on public headers only).
include(support/layering_tests.cmake)

# Every C++ snippet of README.md compiles and runs as written.
include(readme/snippets.cmake)
