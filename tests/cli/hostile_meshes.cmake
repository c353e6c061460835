# Hostile and careless input (README, "Reliability"), as a user meets it through the CLI:
# meshes in every format at magnitudes beyond those the toolkit computes with and at their
# edges, the same through --scale, meshes without area, files without an end (devices, pipes,
# FIFOs), a zero approach, a zero time limit. Each is refused with one line naming the file and
# the reason (exit 1), or computed with finite values.
set(hostile ${CMAKE_CURRENT_BINARY_DIR}/hostile)
file(MAKE_DIRECTORY ${hostile})

# The corner tetrahedron of leg LEG (volume LEG^3 / 6) as NAME.off, .obj, .ply and .stl (ASCII).
function(hostile_tetrahedron name leg)
  set(v0 "0 0 0")
  set(v1 "${leg} 0 0")
  set(v2 "0 ${leg} 0")
  set(v3 "0 0 ${leg}")
  set(faces "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
  file(WRITE ${hostile}/${name}.off "OFF\n4 4 0\n${v0}\n${v1}\n${v2}\n${v3}\n${faces}")
  file(WRITE ${hostile}/${name}.obj
       "v ${v0}\nv ${v1}\nv ${v2}\nv ${v3}\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n")
  file(WRITE ${hostile}/${name}.ply
       "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
       "property double z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
       "${v0}\n${v1}\n${v2}\n${v3}\n${faces}")
  set(stl "solid ${name}\n")
  foreach(facet "v0;v2;v1" "v0;v1;v3" "v0;v3;v2" "v1;v2;v3")
    string(APPEND stl "facet normal 0 0 0\nouter loop\n")
    foreach(corner IN LISTS facet)
      string(APPEND stl "vertex ${${corner}}\n")
    endforeach()
    string(APPEND stl "endloop\nendfacet\n")
  endforeach()
  file(WRITE ${hostile}/${name}.stl "${stl}endsolid ${name}\n")
endfunction()
hostile_tetrahedron(huge_1e77 1e77)
hostile_tetrahedron(huge_1e35 1e35)
hostile_tetrahedron(huge_1e31 1e31)
hostile_tetrahedron(large_1e29 1e29)
hostile_tetrahedron(small_1e-29 1e-29)
hostile_tetrahedron(dust_1e-31 1e-31)
file(WRITE ${hostile}/flat.off "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n")

set(beyond_limit "is beyond the largest supported magnitude, 1e\\+30 m: the mass properties \\(up to length\\^5\\) would overflow\n$")
set(below_limit "is below the smallest supported, 1e-30 m: its areas and moments \\(down to length\\^5\\) would underflow\n$")

# Magnitudes: 1e77 m (minutes of quadrature, then NaN with exit 0, before the rule) in every
# format; 1e31 m, just beyond; STL's float32 holds 1e35 m. Vertex 1 holds the largest
# coordinate (the STL reader welds corners into its own vertex order).
foreach(format off obj ply)
  graspdb_cli_test(hostile_massprops_1e77_${format} 1 ARGS massprops ${hostile}/huge_1e77.${format}
    STDERR "^graspdb massprops: [^\n]*huge_1e77.${format}: vertex 1: coordinate 1e\\+77 m ${beyond_limit}")
endforeach()
graspdb_cli_test(hostile_massprops_1e35_stl 1 ARGS massprops ${hostile}/huge_1e35.stl
  STDERR "^graspdb massprops: [^\n]*huge_1e35.stl: vertex [0-9]: coordinate 1e\\+35 m ${beyond_limit}")
graspdb_cli_test(hostile_massprops_1e31 1 ARGS massprops ${hostile}/huge_1e31.obj --json
  STDERR "huge_1e31.obj: vertex 1: coordinate 1e\\+31 m ${beyond_limit}")
graspdb_cli_test(hostile_massprops_1e-31 1 ARGS massprops ${hostile}/dust_1e-31.ply
  STDERR "^graspdb massprops: [^\n]*dust_1e-31.ply: size 1e-31 m ${below_limit}")
# Inside the range every value is finite: volumes 1e87 / 6 and 1e-87 / 6, no null anywhere.
set(finite "[-0-9.e+]+")
set(finite_vector "\\[${finite},${finite},${finite}\\]")
graspdb_cli_test(hostile_massprops_1e29_finite 0 ARGS massprops ${hostile}/large_1e29.off --json
  STDOUT "^{\"mesh\":[^,]*,\"scale\":1,\"volume\":1.6666666666666[0-9]*e\\+86,\"area\":${finite},\"center_of_mass\":${finite_vector},\"approximate_radius\":${finite},\"max_radius\":${finite},\"principal_axes\":\\[${finite_vector},${finite_vector},${finite_vector}\\],\"principal_moments\":${finite_vector},")
graspdb_cli_test(hostile_massprops_1e-29_finite 0 ARGS massprops ${hostile}/small_1e-29.stl --json
  STDOUT "\"volume\":1.666666[0-9]*e-88,\"area\":${finite},\"center_of_mass\":${finite_vector},\"approximate_radius\":${finite},\"max_radius\":${finite},\"principal_axes\":\\[${finite_vector},${finite_vector},${finite_vector}\\],\"principal_moments\":${finite_vector},")

# The same through --scale: the message names the scale, the file's own mesh being fine.
graspdb_cli_test(hostile_massprops_scale_1e80 1 ARGS massprops ${data}/cube.off --scale 1e80
  STDERR "^graspdb massprops: [^\n]*cube.off: vertex 0 at --scale 1e\\+80: coordinate 1e\\+80 m ${beyond_limit}")
graspdb_cli_test(hostile_massprops_scale_1e300 1 ARGS massprops ${data}/cube.off --scale 1e300
  STDERR "cube.off: vertex 0 at --scale 1e\\+300: coordinate 1e\\+300 m ${beyond_limit}")
graspdb_cli_test(hostile_massprops_scale_1e-300 1 ARGS massprops ${data}/cube.off --scale 1e-300
  STDERR "cube.off: at --scale 1e-300: size 2e-300 m ${below_limit}")

# Every other subcommand that reads a mesh refuses it the same way, at once.
graspdb_cli_test(hostile_descriptor_1e77 1 ARGS descriptor ${hostile}/huge_1e77.off
  STDERR "^graspdb descriptor: [^\n]*huge_1e77.off: vertex 1: coordinate 1e\\+77 m ${beyond_limit}")
graspdb_cli_test(hostile_grasp_1e77 1 ARGS grasp ${hostile}/huge_1e77.ply --hand barrett-rubber
  --pose 0,0,0.2,0,1,0,0 --any-size
  STDERR "^graspdb grasp: [^\n]*huge_1e77.ply: vertex 1: coordinate 1e\\+77 m ${beyond_limit}")
graspdb_cli_test(hostile_eigengrasp_1e77 1 ARGS eigengrasp ${hostile}/huge_1e77.obj --hand human
  --time-limit 5 --any-size
  STDERR "^graspdb eigengrasp: [^\n]*huge_1e77.obj: vertex 1: coordinate 1e\\+77 m ${beyond_limit}")
graspdb_cli_test(hostile_grasp_scale_1e80 1 ARGS grasp ${data}/sphere.off --scale 1e80
  --hand barrett-rubber --pose 0,0,0.2,0,1,0,0 --any-size
  STDERR "sphere.off: vertex [0-9]+ at --scale 1e\\+80: coordinate 5e\\+79 m ${beyond_limit}")
graspdb_cli_test(hostile_eigengrasp_scale_1e-300 1 ARGS eigengrasp ${data}/sphere.off --scale 1e-300
  --hand human --time-limit 5 --any-size
  STDERR "sphere.off: at --scale 1e-300: size 1e-300 m ${below_limit}")

# A mesh without area is named, by every subcommand.
graspdb_cli_test(hostile_massprops_flat 1 ARGS massprops ${hostile}/flat.off
  STDERR "^graspdb massprops: [^\n]*flat.off: has no triangle of positive area\n$")
graspdb_cli_test(hostile_descriptor_flat 1 ARGS descriptor ${hostile}/flat.off
  STDERR "^graspdb descriptor: [^\n]*flat.off: has no triangle of positive area\n$")

# Files without an end: a device is read up to 256 MiB and refused by name (it used to grow
# until memory ran out and die with a bare std::bad_alloc), through the mesh readers and the
# contact reader; a pipe and a FIFO that end are read whole.
set(endless "/dev/zero: is not a regular file and gives more than 256 MiB, the most read from a pipe, FIFO or device: refused\n$")
graspdb_cli_test(hostile_massprops_dev_zero 1 ARGS massprops /dev/zero
  STDERR "^graspdb massprops: ${endless}")
graspdb_cli_test(hostile_quality_dev_zero 1 ARGS quality /dev/zero STDERR "^graspdb quality: ${endless}")
foreach(kind pipe fifo)
  add_test(NAME cli.hostile_massprops_from_${kind}
           COMMAND ${CMAKE_COMMAND} -DGRASPDB=$<TARGET_FILE:graspdb_cli> -DKIND=${kind}
                   -DMESH=${data}/cube.off -DFIFO=${hostile}/cube.fifo
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/pipe_input.cmake)
  set_tests_properties(cli.hostile_massprops_from_${kind} PROPERTIES LABELS cli)
endforeach()
set_tests_properties(cli.hostile_massprops_from_fifo PROPERTIES RESOURCE_LOCK hostile_fifo)

# A zero approach moves nothing and touches nothing from a pose 16 cm clear of the ball: "no
# contact" (it said "contact"); the full approach touches it.
set(ball_grasp grasp ${data}/sphere.off --scale 0.08 --hand barrett-rubber --pose 0,0,0.2,0,1,0,0
  --eigen 0,-2)
graspdb_cli_test(hostile_grasp_zero_approach 0 ARGS ${ball_grasp} --approach 0
  STDOUT "approached 0.0000 m \\(no contact\\)\n")
graspdb_cli_test(hostile_grasp_zero_approach_json 0 ARGS ${ball_grasp} --approach 0 --json
  STDOUT "\"approach_distance\":0,\"approach_contact\":false,")
graspdb_cli_test(hostile_grasp_full_approach 0 ARGS ${ball_grasp}
  STDOUT "approached 0\\.[0-9]+ m \\(contact\\)\n")

# A time limit counts from the command's start: at 0, loading uses it up and not one grasp
# is evaluated.
graspdb_cli_test(hostile_eigengrasp_zero_time_limit 0 ARGS eigengrasp ${data}/sphere.off --scale 0.08
  --hand barrett-rubber --time-limit 0 --json
  STDOUT "\"grasps\":\\[\\],\"evaluations\":0,.*\"status\":\"time_limit\",")

# Contacts (graspdb quality): every wrench component finite and at most 1e30, or the row is
# refused. The cube's face-centre contacts (epsilon mu / sqrt 3 with 4 edges) written at other
# magnitudes: positions and torque radius scaled together keep every wrench, and normals of any
# finite length are normalised to the same directions.
function(hostile_cube_contacts name position normal mu)
  set(text "px,py,pz,nx,ny,nz,mu\n")
  foreach(axis 0 1 2)
    foreach(sign "" "-")
      set(p 0 0 0)
      set(n 0 0 0)
      list(REMOVE_AT p ${axis})
      list(INSERT p ${axis} "${sign}${position}")
      list(REMOVE_AT n ${axis})
      if(sign STREQUAL "-")
        list(INSERT n ${axis} "${normal}")
      else()
        list(INSERT n ${axis} "-${normal}")
      endif()
      list(JOIN p "," p)
      list(JOIN n "," n)
      string(APPEND text "${p},${n},${mu}\n")
    endforeach()
  endforeach()
  file(WRITE ${hostile}/${name}.csv "${text}")
endfunction()
hostile_cube_contacts(contacts_1e29 1e29 1 0.5)
hostile_cube_contacts(contacts_1e40 1e40 1 0.5)
hostile_cube_contacts(contacts_long_normals 1 1e300 0.5)
hostile_cube_contacts(contacts_short_normals 1 1e-300 0.5)
hostile_cube_contacts(contacts_huge_mu 1 1 1e40)
set(cube_epsilon "\"epsilon\":0\\.28867513459[0-9]*,")
graspdb_cli_test(hostile_quality_large_scaled_radius 0 ARGS quality ${hostile}/contacts_1e29.csv
  --edges 4 --radius 1e29 --json STDOUT "${cube_epsilon}")
graspdb_cli_test(hostile_quality_long_normals 0 ARGS quality ${hostile}/contacts_long_normals.csv
  --edges 4 --json STDOUT "${cube_epsilon}")
graspdb_cli_test(hostile_quality_short_normals 0 ARGS quality ${hostile}/contacts_short_normals.csv
  --edges 4 --json STDOUT "${cube_epsilon}")
set(beyond "beyond the largest supported magnitude, 1e\\+30")
graspdb_cli_test(hostile_quality_huge_positions 1 ARGS quality ${hostile}/contacts_1e40.csv
  STDERR "contacts_1e40.csv: row 1: its wrench reaches [^ ]+ \\(\\|p - center\\| / radius = 1e\\+40, mu = 0.5\\): ${beyond}")
graspdb_cli_test(hostile_quality_tiny_radius 1 ARGS quality ${contacts}/cube_faces.csv --radius 1e-300
  STDERR "cube_faces.csv: row 1: its wrench reaches [^ ]+ \\(\\|p - center\\| / radius = 1e\\+300, mu = 0.5\\): ${beyond}")
graspdb_cli_test(hostile_quality_huge_mu 1 ARGS quality ${hostile}/contacts_huge_mu.csv
  STDERR "contacts_huge_mu.csv: row 1: its wrench reaches [^ ]+ \\(\\|p - center\\| / radius = 1, mu = 1e\\+40\\): ${beyond}")
