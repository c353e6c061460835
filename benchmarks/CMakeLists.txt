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
# Each writes its JSON into GRASPDB_BENCHMARK_RESULTS_DIR (the build folder's
# benchmarks/results unless told otherwise; `--out FILE` overrides it per run). The checked-in
# figures in benchmarks/results/ change only when a run is pointed there on purpose.
set(GRASPDB_BENCHMARK_RESULTS_DIR ${CMAKE_CURRENT_BINARY_DIR}/results CACHE PATH
    "Where the pipeline benchmarks write their JSON results")
file(MAKE_DIRECTORY ${GRASPDB_BENCHMARK_RESULTS_DIR})
foreach(stem eigengrasp database_planner database)
  graspdb_add_executable(pipeline_${stem} ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/${stem}.cpp)
  target_compile_definitions(pipeline_${stem} PRIVATE
    GRASPDB_EXAMPLES_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/data"
    GRASPDB_RESULTS_DIR="${GRASPDB_BENCHMARK_RESULTS_DIR}")
endforeach()

# The hand kernels and the eigengrasp pipeline run on the shipped URDF hands too
# (`--hands franka-hand,allegro`), compiled once in graspdb_shipped_hands.
if(TARGET graspdb_shipped_hands)
  target_link_libraries(bench_hand PRIVATE graspdb_shipped_hands)
  target_link_libraries(pipeline_eigengrasp PRIVATE graspdb_shipped_hands)
endif()
