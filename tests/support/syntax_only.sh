#!/bin/sh
# Compiler launcher for the standalone-header check: runs the compile command with
# -fsyntax-only (parsing and template checking, no code generation) and then creates the
# object file the build system expects, so an unchanged header is not checked again.
output=
previous=
for argument in "$@"; do
  [ "$previous" = "-o" ] && output=$argument
  previous=$argument
done
"$@" -fsyntax-only || exit $?
[ -n "$output" ] && : > "$output"
