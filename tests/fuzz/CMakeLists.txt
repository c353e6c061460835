# libFuzzer targets, one per reader (the mesh formats, the CGDB text): fuzz_<format>, seeded
# from corpus/<format>/. Needs clang with compiler-rt.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GRASPDB_BUILD_FUZZERS needs clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()
file(GLOB GRASPDB_FUZZERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS GRASPDB_FUZZERS)
  get_filename_component(stem ${source} NAME_WE)
  add_executable(${stem} ${source})
  target_link_libraries(${stem} PRIVATE graspdb::graspdb)
  graspdb_set_warnings(${stem})
  target_compile_options(${stem} PRIVATE -fsanitize=fuzzer,address,undefined -g -O1)
  target_link_options(${stem} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
