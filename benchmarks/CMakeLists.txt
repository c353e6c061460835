find_package(benchmark REQUIRED)
# FCL is the reference a user would otherwise pick for collision queries; benchmarks that
# compare against it are built only when it is installed (Debian libfcl-dev).
find_package(fcl CONFIG QUIET)

# One executable per kernel family: bench_<file stem>.
file(GLOB GRASPDB_MICRO_BENCHMARKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/micro/*.cpp)
foreach(source IN LISTS GRASPDB_MICRO_BENCHMARKS)
  get_filename_component(stem ${source} NAME_WE)
  graspdb_add_executable(bench_${stem} ${source})
  target_link_libraries(bench_${stem} PRIVATE benchmark::benchmark)
  target_compile_definitions(bench_${stem} PRIVATE
    GRASPDB_EXAMPLES_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/data")
  if(fcl_FOUND)
    target_link_libraries(bench_${stem} PRIVATE fcl)
    target_compile_definitions(bench_${stem} PRIVATE GRASPDB_HAVE_FCL=1)
  endif()
endforeach()

# Whole-pipeline benchmarks (plain executables, run by hand, not by ctest): pipeline_<stem>.
graspdb_add_executable(pipeline_eigengrasp ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/eigengrasp.cpp)
target_compile_definitions(pipeline_eigengrasp PRIVATE
  GRASPDB_EXAMPLES_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/data"
  GRASPDB_RESULTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/results")
graspdb_add_executable(pipeline_database_planner ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/database_planner.cpp)
target_compile_definitions(pipeline_database_planner PRIVATE
  GRASPDB_RESULTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/results")
graspdb_add_executable(pipeline_database ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/database.cpp)
target_compile_definitions(pipeline_database PRIVATE
  GRASPDB_RESULTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/results")
