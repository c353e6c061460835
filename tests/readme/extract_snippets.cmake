# Writes every ```cpp block of a Markdown file into one C++ translation unit, each block as it
# is written, so one compile checks them all and one run executes them all.
#   cmake -DREADME=README.md -DOUTPUT=snippets.cpp -P extract_snippets.cmake
#
# A block's #include lines go to the top of the unit; the rest goes into a namespace of its
# own, `readme_line_<N>` (N: the line of the block's opening fence), with #line directives so
# compiler messages name README.md's lines. A block that defines a type (a line starting with
# `struct`, `class`, `template`, `namespace`, `union` or `enum` at column 0) stays at namespace
# scope: a type with static members cannot be local to a function. Any other block is the body
# of `void run()`, which main() calls in the file's order after printing
# `== README.md:<N>` on stdout, so a checker can tell each block's output apart.

if(NOT DEFINED README OR NOT DEFINED OUTPUT)
  message(FATAL_ERROR "usage: cmake -DREADME=FILE.md -DOUTPUT=FILE.cpp -P extract_snippets.cmake")
endif()
get_filename_component(README_NAME ${README} NAME)
include(${CMAKE_CURRENT_LIST_DIR}/markdown_lines.cmake)
markdown_lines(${README} lines)

set(includes "")
set(units "")
set(runs "")
set(number 0)
set(inside FALSE)
foreach(line IN LISTS lines)
  math(EXPR number "${number} + 1")
  if(NOT inside)
    if(line MATCHES "^```cpp *$")
      set(inside TRUE)
      set(fence ${number})
      set(body "")
      set(namespace_scope FALSE)
      set(next_line 0)
    endif()
    continue()
  endif()
  if(line MATCHES "^``` *$")
    set(inside FALSE)
    set(unit "namespace readme_line_${fence} {\n")
    if(NOT namespace_scope)
      string(APPEND unit "void run() {\n")
      string(APPEND runs "  std::printf(\"== ${README_NAME}:${fence}\\n\");\n"
                         "  std::fflush(stdout);\n"
                         "  readme_line_${fence}::run();\n")
    endif()
    string(APPEND unit "${body}")
    if(NOT namespace_scope)
      string(APPEND unit "}\n")
    endif()
    string(APPEND unit "}  // namespace readme_line_${fence}\n\n")
    string(APPEND units "${unit}")
    continue()
  endif()
  if(line MATCHES "^#include ")
    list(FIND includes "${line}" seen)
    if(seen EQUAL -1)
      list(APPEND includes "${line}")
    endif()
    continue()
  endif()
  if(line MATCHES "^(struct|class|template|namespace|union|enum)[ <]")
    set(namespace_scope TRUE)
  endif()
  if(NOT number EQUAL next_line)
    string(APPEND body "#line ${number} \"${README}\"\n")
  endif()
  math(EXPR next_line "${number} + 1")
  string(APPEND body "${line}\n")
endforeach()
if(inside)
  message(FATAL_ERROR "${README}:${fence}: the ```cpp block is never closed")
endif()

set(source "// Generated from ${README_NAME} by tests/readme/extract_snippets.cmake: edit the README.\n")
foreach(line IN LISTS includes)
  string(APPEND source "${line}\n")
endforeach()
string(APPEND source "\n${units}#include <cstdio>\n\nint main() {\n${runs}}\n")
markdown_restore(source "${source}")
# Rewrite only on change, so an unrelated README edit does not force a recompile.
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
  if(old STREQUAL source)
    return()
  endif()
endif()
file(WRITE ${OUTPUT} "${source}")
