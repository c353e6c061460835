# A text file as a CMake list of its lines. CMake lists split on ';' and treat '\' and '[' ']'
# specially, so those characters are hidden while the text is a list: pass each line through
# markdown_restore() before using its text.
function(markdown_lines file out)
  file(READ ${file} text)
  string(REPLACE "\\" "@MD_BACKSLASH@" text "${text}")
  string(REPLACE ";" "@MD_SEMICOLON@" text "${text}")
  string(REPLACE "[" "@MD_OPEN@" text "${text}")
  string(REPLACE "]" "@MD_CLOSE@" text "${text}")
  string(REPLACE "\n" ";" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

function(markdown_restore out text)
  string(REPLACE "@MD_CLOSE@" "]" text "${text}")
  string(REPLACE "@MD_OPEN@" "[" text "${text}")
  string(REPLACE "@MD_SEMICOLON@" ";" text "${text}")
  string(REPLACE "@MD_BACKSLASH@" "\\" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()
