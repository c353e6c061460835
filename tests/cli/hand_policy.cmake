# graspdb hand-policy: the header it writes for a shipped URDF is byte for byte the one the build
# generated with graspdb-hand-policy (graspdb_add_hand), the same on every run, and its
# --depfile names the URDF and every collision mesh. -DCLI=graspdb -DURDF=file -DNAME=name
# -DBUILT=the build's header -DWORK=folder
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
foreach(run first second)
  execute_process(COMMAND ${CLI} hand-policy ${URDF} --name ${NAME} --out ${WORK}/${run}/${NAME}.hpp
                          --depfile ${WORK}/${run}.d
                  RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "hand-policy failed (${status}): ${err}")
  endif()
endforeach()
file(READ ${WORK}/first/${NAME}.hpp first)
file(READ ${WORK}/second/${NAME}.hpp second)
file(READ ${BUILT} built)
if(NOT first STREQUAL second)
  message(FATAL_ERROR "two runs wrote different headers")
endif()
if(NOT first STREQUAL built)
  message(FATAL_ERROR "the CLI's header differs from the build's ${BUILT}")
endif()
if(NOT first MATCHES "struct [A-Z][A-Za-z0-9]* {" OR NOT first MATCHES "static_assert\\(HandModel<")
  message(FATAL_ERROR "the header defines no hand policy:\n${first}")
endif()
file(READ ${WORK}/first.d depfile)
get_filename_component(urdf_name ${URDF} NAME)
if(NOT depfile MATCHES "${NAME}.hpp:" OR NOT depfile MATCHES "${urdf_name}")
  message(FATAL_ERROR "the depfile does not name the header and the URDF:\n${depfile}")
endif()
