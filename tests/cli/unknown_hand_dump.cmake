# Copies the CGDB text dump SOURCE to DEST with its second hand renamed to NAME, a hand this
# graspdb does not know (a user's own, say): `graspdb stats` must still list it with its counts.
#   -DSOURCE=dir -DDEST=dir -DNAME=hand-name
file(REMOVE_RECURSE "${DEST}")
file(COPY "${SOURCE}/" DESTINATION "${DEST}")
file(READ "${DEST}/hand.txt" hands)
string(REPLACE "\n2\thuman\n" "\n2\t${NAME}\n" renamed "${hands}")
if(renamed STREQUAL hands)
  message(FATAL_ERROR "${SOURCE}/hand.txt has no hand 2 named human:\n${hands}")
endif()
file(WRITE "${DEST}/hand.txt" "${renamed}")
