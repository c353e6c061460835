find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file, so heavy template instantiations compile in parallel and a
# module's tests are built only from its own folder. Every folder mirrors include/graspdb/.
file(GLOB GRASPDB_TEST_MODULES LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(REMOVE_ITEM GRASPDB_TEST_MODULES downstream fuzz data cli support CMakeLists.txt)
foreach(module IN LISTS GRASPDB_TEST_MODULES)
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${module})
    continue()
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  foreach(source IN LISTS sources)
    get_filename_component(stem ${source} NAME_WE)
    set(target test_${module}_${stem})
    graspdb_add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE GTest::gtest_main GTest::gmock)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${target} PRIVATE
      GRASPDB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
      GRASPDB_EXAMPLES_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/data")
    # ctest runs each discovered case in a process of its own, which would repeat a suite's
    # shared fixture (a planner run, a database build) once per case: a file with such a
    # fixture is one ctest entry, `<module>.<stem>`, running all its cases in one process.
    file(READ ${source} text)
    if(text MATCHES "SetUpTestSuite")
      add_test(NAME ${module}.${stem} COMMAND ${target})
      set_tests_properties(${module}.${stem} PROPERTIES LABELS ${module})
    else()
      gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST
                           PROPERTIES LABELS ${module})
    endif()
  endforeach()
endforeach()

# The custom-hand test includes the example's hand header (examples/custom_hand/).
if(TARGET test_hand_custom_hand)
  target_include_directories(test_hand_custom_hand PRIVATE ${PROJECT_SOURCE_DIR}/examples)
endif()

# The builder's crash-safety test kills a real `graspdb build` process.
if(TARGET test_database_builder_resume AND TARGET graspdb_cli)
  target_compile_definitions(test_database_builder_resume PRIVATE
    GRASPDB_CLI="$<TARGET_FILE:graspdb_cli>")
  add_dependencies(test_database_builder_resume graspdb_cli)
endif()

# The installed package, used from a separate project exactly as a user would.
add_test(NAME downstream.find_package
         COMMAND ${CMAKE_COMMAND}
           -DGRASPDB_BUILD_DIR=${PROJECT_BINARY_DIR}
           -DDOWNSTREAM_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/downstream
           -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream-work
           -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run.cmake)
set_tests_properties(downstream.find_package PROPERTIES LABELS downstream)

if(TARGET graspdb_cli)
  add_subdirectory(cli)
endif()

# Every public header compiles on its own: one translation unit per header, compiled only
# (an object library), so a missing include fails the build. A sanitizer build has nothing
# to add to that check and skips it.
if(NOT GRASPDB_SANITIZE)
  file(GLOB_RECURSE GRASPDB_PUBLIC_HEADERS CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
       ${PROJECT_SOURCE_DIR}/include/graspdb/*.hpp)
  set(header_units)
  foreach(header IN LISTS GRASPDB_PUBLIC_HEADERS)
    string(MAKE_C_IDENTIFIER ${header} unit)
    set(unit_file ${CMAKE_CURRENT_BINARY_DIR}/standalone_headers/${unit}.cpp)
    file(CONFIGURE OUTPUT ${unit_file} CONTENT "#include <${header}>\n")
    list(APPEND header_units ${unit_file})
  endforeach()
  add_library(test_standalone_headers OBJECT ${header_units})
  target_link_libraries(test_standalone_headers PRIVATE graspdb::graspdb)
  graspdb_set_warnings(test_standalone_headers)
endif()

# The include layering (module order, detail/ headers, the CLI on public headers only).
include(support/layering_tests.cmake)

# Every C++ snippet of README.md compiles and runs as written.
include(readme/snippets.cmake)
