# The include layering of graspdb, checked from the sources' #include lines:
#
#   cmake -DINCLUDE_DIR=<dir holding graspdb/> [-DEXAMPLES_DIR=<dir>] [-DCLI_DIR=<dir>]
#         [-DEXPECTED=<file>] -P check_layering.cmake
#
# - A header of a module includes headers of its own module and of the modules before it,
#   never after: core < geometry < collision < contact < quality < hand < shape < dataset <
#   planner < database < exchange. testing/ may include any module; no module includes testing/. The
#   headers at the top level (graspdb.hpp, precompiled_hands.hpp) may include anything.
# - Only a module's own headers include its detail/ headers (at any depth: geometry/io/detail/
#   belongs to geometry).
# - Library headers name graspdb headers by their full path (`graspdb/...`), so that every
#   include is seen here.
# - Every source under EXAMPLES_DIR includes public headers only, and the sources under
#   CLI_DIR (the graspdb command) call nothing in a `detail` namespace.
#
# Each violation is printed as `path:line: reason`, the path relative to BASE_DIR (default:
# the parent of INCLUDE_DIR), and the script fails. With EXPECTED (a file of such lines, `#`
# starting a comment) it passes exactly when the violations found are the ones listed: that is
# how the checker's own test runs it on a tree of deliberate violations.
cmake_minimum_required(VERSION 3.21)

set(module_order core geometry collision contact quality hand shape dataset planner database exchange)
list(JOIN module_order " < " order_text)

if(NOT DEFINED INCLUDE_DIR OR NOT IS_DIRECTORY "${INCLUDE_DIR}/graspdb")
  message(FATAL_ERROR "INCLUDE_DIR must name a directory holding graspdb/ (got '${INCLUDE_DIR}')")
endif()
if(NOT DEFINED BASE_DIR)
  get_filename_component(BASE_DIR "${INCLUDE_DIR}" DIRECTORY)
endif()

set(violations)

# The lines of `path` into `out_var` as a list, with the characters a CMake list cannot carry
# (`;`, `[`, `]`, `\`) turned into spaces; element i is line i + 1.
function(read_lines path out_var)
  file(READ "${path}" text)
  string(REGEX REPLACE "[][;\\\\]" " " text "${text}")
  string(REPLACE "\n" ";" lines "${text}")
  set(${out_var} "${lines}" PARENT_SCOPE)
endfunction()

macro(add_violation path line reason)
  file(RELATIVE_PATH shown "${BASE_DIR}" "${path}")
  list(APPEND violations "${shown}:${line}: ${reason}")
endmacro()

# The module of a path relative to graspdb/ (`hand/autograsp.hpp` -> hand), or `top` for a
# file directly in graspdb/.
function(module_of relative out_var)
  if(relative MATCHES "^([^/]+)/")
    set(${out_var} "${CMAKE_MATCH_1}" PARENT_SCOPE)
  else()
    set(${out_var} top PARENT_SCOPE)
  endif()
endfunction()

# Why module `from` may not include the graspdb header `target`, or an empty reason.
function(layering_reason from target out_var)
  set(reason "")
  module_of("${target}" to)
  list(FIND module_order "${from}" from_rank)
  list(FIND module_order "${to}" to_rank)
  if(from STREQUAL "top")
    # The umbrella and the precompiled-hands header gather everything.
  elseif(to STREQUAL "top")
    set(reason "a module includes no top-level header (graspdb/${target})")
  elseif(to STREQUAL "testing" AND NOT from STREQUAL "testing")
    set(reason "no module includes testing/ (graspdb/${target})")
  elseif(NOT to STREQUAL "testing" AND to_rank EQUAL -1)
    set(reason "graspdb/${target} is in no module of the order (${order_text})")
  elseif(NOT from STREQUAL to AND target MATCHES "/detail/")
    set(reason "${from}/ includes another module's detail/ header graspdb/${target}")
  elseif(from_rank GREATER -1 AND to_rank GREATER from_rank)
    set(reason
        "${from}/ includes graspdb/${target} of the later module ${to}/ (order: ${order_text})")
  endif()
  set(${out_var} "${reason}" PARENT_SCOPE)
endfunction()

set(include_pattern "^[ \t]*#[ \t]*include[ \t]*([<\"])([^>\"]+)[>\"]")

# The library's headers.
file(GLOB_RECURSE headers LIST_DIRECTORIES false "${INCLUDE_DIR}/graspdb/*")
list(SORT headers)
foreach(header IN LISTS headers)
  file(RELATIVE_PATH relative "${INCLUDE_DIR}/graspdb" "${header}")
  module_of("${relative}" from)
  if(NOT from STREQUAL "top" AND NOT from STREQUAL "testing")
    list(FIND module_order "${from}" rank)
    if(rank EQUAL -1)
      add_violation("${header}" 1 "${from}/ is in no module of the order (${order_text})")
    endif()
  endif()
  read_lines("${header}" lines)
  set(number 0)
  foreach(line IN LISTS lines)
    math(EXPR number "${number} + 1")
    if(NOT line MATCHES "${include_pattern}")
      continue()
    endif()
    set(delimiter "${CMAKE_MATCH_1}")
    set(name "${CMAKE_MATCH_2}")
    if(name MATCHES "^graspdb/(.+)$")
      layering_reason("${from}" "${CMAKE_MATCH_1}" reason)
      if(reason)
        add_violation("${header}" ${number} "${reason}")
      endif()
    elseif(delimiter STREQUAL "\"")
      add_violation("${header}" ${number}
                    "include graspdb headers by their full path, <graspdb/...> (got \"${name}\")")
    endif()
  endforeach()
endforeach()

# The examples and the CLI.
if(DEFINED EXAMPLES_DIR)
  file(GLOB_RECURSE sources LIST_DIRECTORIES false "${EXAMPLES_DIR}/*.hpp" "${EXAMPLES_DIR}/*.cpp")
  list(SORT sources)
  foreach(source IN LISTS sources)
    read_lines("${source}" lines)
    set(number 0)
    foreach(line IN LISTS lines)
      math(EXPR number "${number} + 1")
      if(line MATCHES "${include_pattern}")
        set(name "${CMAKE_MATCH_2}")
        if(name MATCHES "^graspdb/.*/detail/")
          add_violation("${source}" ${number} "examples include public headers only (${name})")
        endif()
      endif()
    endforeach()
  endforeach()
endif()
if(DEFINED CLI_DIR)
  file(GLOB_RECURSE sources LIST_DIRECTORIES false "${CLI_DIR}/*.hpp" "${CLI_DIR}/*.cpp")
  list(SORT sources)
  foreach(source IN LISTS sources)
    read_lines("${source}" lines)
    set(number 0)
    foreach(line IN LISTS lines)
      math(EXPR number "${number} + 1")
      string(REGEX REPLACE "//.*$" "" code "${line}")
      if(code MATCHES "(^|[^A-Za-z0-9_])detail::")
        add_violation("${source}" ${number} "the CLI calls public functions only (a detail:: name)")
      endif()
    endforeach()
  endforeach()
endif()

list(LENGTH violations count)
if(DEFINED EXPECTED)
  read_lines("${EXPECTED}" expected_lines)
  set(expected)
  foreach(line IN LISTS expected_lines)
    string(STRIP "${line}" line)
    if(line AND NOT line MATCHES "^#")
      list(APPEND expected "${line}")
    endif()
  endforeach()
  set(missing ${expected})
  set(unexpected ${violations})
  list(REMOVE_ITEM missing ${violations})
  list(REMOVE_ITEM unexpected ${expected})
  if(missing OR unexpected)
    list(JOIN missing "\n  " missing_text)
    list(JOIN unexpected "\n  " unexpected_text)
    message(FATAL_ERROR "violations expected but not found:\n  ${missing_text}\n"
                        "violations found but not expected:\n  ${unexpected_text}")
  endif()
  message(STATUS "the ${count} expected violations were found")
elseif(count GREATER 0)
  foreach(violation IN LISTS violations)
    message("${violation}")
  endforeach()
  message(FATAL_ERROR "${count} layering violations (listed above)")
else()
  message(STATUS "layering holds")
endif()
