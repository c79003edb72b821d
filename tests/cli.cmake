# Tests of the `hydrolink` command line itself: exit codes and messages of the real binary.
# Included at the end of tests/CMakeLists.txt. All tests here have the label `unit`.
#
# tests/check_exit.cmake runs one command and checks its exit code and output:
#   cmake -P check_exit.cmake CODE stdout|stderr|both REGEX... -- COMMAND...

set(_cli_check ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exit.cmake)
set(_cli_bin $<TARGET_FILE:hydrolink>)
set(_cli_worlds ${CMAKE_CURRENT_SOURCE_DIR}/worlds)
set(_cli_tmp ${CMAKE_CURRENT_BINARY_DIR}/cli_out)

# Escapes the CMake regex special characters in `text`.
function(_cli_regex_escape out text)
  string(REGEX REPLACE "([][.*+?^$()|\\\\])" "\\\\\\1" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# _cli_test(NAME CODE STREAM REGEX... -- COMMAND...)
function(_cli_test name)
  add_test(NAME ${name} COMMAND ${_cli_check} ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS unit TIMEOUT 120)
endfunction()

# --- Bad worlds: every `file.sdf: <element>` line of tests/worlds/bad/README.md -------------
set(_cli_bad ${_cli_worlds}/bad)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_cli_bad}/README.md)
file(STRINGS ${_cli_bad}/README.md _cli_bad_lines REGEX "^[^ ]+\\.sdf: ")
set(_cli_bad_listed "")
foreach(line IN LISTS _cli_bad_lines)
  if(NOT line MATCHES "^([A-Za-z0-9_.-]+\\.sdf): (<[^<> ]+>)(.*)$")
    message(WARNING "tests/worlds/bad/README.md: cannot parse '${line}' (expected 'file.sdf: <element>')")
    continue()
  endif()
  set(file ${CMAKE_MATCH_1})
  set(element ${CMAKE_MATCH_2})
  if(NOT "${CMAKE_MATCH_3}" STREQUAL "")
    message(WARNING "tests/worlds/bad/README.md: '${line}': text after the element "
                    "'${element}' ignored ('${CMAKE_MATCH_3}')")
  endif()
  if(NOT EXISTS ${_cli_bad}/${file})
    message(WARNING "tests/worlds/bad/README.md lists ${file}, which does not exist")
  endif()
  list(APPEND _cli_bad_listed ${file})
  _cli_regex_escape(regexes "${element}")
  if(file STREQUAL "missing_mesh.sdf")
    _cli_regex_escape(uri "model://x/missing.stl")
    list(APPEND regexes "${uri}")
  endif()
  string(REGEX REPLACE "\\.sdf$" "" stem ${file})
  _cli_test(cli.bad.${stem}.info 2 stderr ${regexes} -- ${_cli_bin} info ${_cli_bad}/${file})
  _cli_test(cli.bad.${stem}.run 2 stderr ${regexes} --
            ${_cli_bin} run ${_cli_bad}/${file} --out ${_cli_tmp}/bad_${stem} --quiet)
endforeach()
file(GLOB _cli_bad_files RELATIVE ${_cli_bad} ${_cli_bad}/*.sdf)
foreach(file IN LISTS _cli_bad_files)
  if(NOT file IN_LIST _cli_bad_listed)
    message(WARNING "tests/worlds/bad/${file} is not listed in tests/worlds/bad/README.md: untested")
  endif()
endforeach()

# --- Command line errors and help -------------------------------------------------------------
_cli_test(cli.missing_world_file.info 2 stderr "/nonexistent/no_such_world\\.sdf" "no such file" --
          ${_cli_bin} info /nonexistent/no_such_world.sdf)
_cli_test(cli.missing_world_file.run 2 stderr "/nonexistent/no_such_world\\.sdf" "no such file" --
          ${_cli_bin} run /nonexistent/no_such_world.sdf --out ${_cli_tmp}/missing --quiet)
_cli_test(cli.run_without_world 2 stderr "world" -- ${_cli_bin} run)
_cli_test(cli.run_unknown_option 2 stderr "--bogus" --
          ${_cli_bin} run ${_cli_worlds}/tiny_tank.sdf --out ${_cli_tmp}/bogus --quiet --bogus)
_cli_test(cli.no_subcommand 2 stderr "ubcommand" -- ${_cli_bin})
_cli_test(cli.help 0 stdout "Usage:" "run" "info" -- ${_cli_bin} --help)
_cli_test(cli.run_help 0 stdout "Usage:.* run" "--until" "--out" "--threads" "--quiet" --
          ${_cli_bin} run --help)
_cli_test(cli.info_help 0 stdout "Usage:.* info" "world" -- ${_cli_bin} info --help)

# --- Good worlds ------------------------------------------------------------------------------
_cli_test(cli.info_dam_break 0 stdout "fluid particles" --
          ${_cli_bin} info ${PROJECT_SOURCE_DIR}/worlds/dam_break.sdf)
_cli_test(cli.info_tiny_tank 0 stdout "fluid particles +2000 " --
          ${_cli_bin} info ${_cli_worlds}/tiny_tank.sdf)
_cli_test(cli.info_dam_break_box 0 stdout "model 'box'" "link 'body': mass 0.896 kg" --
          ${_cli_bin} info ${PROJECT_SOURCE_DIR}/worlds/dam_break_box.sdf)
_cli_test(cli.info_viscous_dam_break 0 stdout "viscosity: implicit .auto: nu dt" --
          ${_cli_bin} info ${PROJECT_SOURCE_DIR}/worlds/viscous_dam_break.sdf)
_cli_test(cli.info_printing 0 stdout "emitter of 'paste': circle 0.004 m" "link printer::nozzle"
          "12 particles a layer" -- ${_cli_bin} info ${PROJECT_SOURCE_DIR}/worlds/printing.sdf)
_cli_test(cli.info_honey_pour 0 stdout "shape.s., 1 emitter" "emitter of 'honey'" --
          ${_cli_bin} info ${PROJECT_SOURCE_DIR}/worlds/honey_pour.sdf)
_cli_test(cli.info_pour_cup 0 stdout "meshes/cup.obj" "arm::wrist: revolute" --
          ${_cli_bin} info ${PROJECT_SOURCE_DIR}/worlds/pour_cup.sdf)
_cli_test(cli.info_amphibot_soft_fin 0 stdout "solid 'fin': 42 particles .6 held." "6 held particles carried by links"
          -- ${_cli_bin} info ${PROJECT_SOURCE_DIR}/worlds/amphibot_soft_fin.sdf)
_cli_test(cli.info_elastic_gate 0 stdout "solid 'gate': 2272 particles .224 held." "fluid particles +71680"
          -- ${_cli_bin} info ${PROJECT_SOURCE_DIR}/worlds/elastic_gate.sdf)
_cli_test(cli.info_soft_grasp 0 stdout "solid 'ball': 552 particles .0 held.*friction 0.8, creep speed 0.001 m/s"
          "gripper::right: prismatic, parent 'palm'"
          -- ${_cli_bin} info ${PROJECT_SOURCE_DIR}/worlds/soft_grasp.sdf)
# A run publishing live topics finishes like any other (the topics: test_transport).
_cli_test(cli.run_publishing 0 stderr "" --
          ${_cli_bin} run ${PROJECT_SOURCE_DIR}/worlds/floating_box.sdf --until 0.1 --publish 50
          --out ${_cli_tmp}/publishing --quiet)
set_tests_properties(cli.run_publishing PROPERTIES
                     ENVIRONMENT "IGN_IP=127.0.0.1;IGN_PARTITION=hydrolink_cli_publishing")
_cli_test(cli.run_publish_rate_not_positive 2 stderr "--publish" --
          ${_cli_bin} run ${_cli_worlds}/tiny_tank.sdf --publish 0 --out ${_cli_tmp}/p0 --quiet)

# Bad command lines: a plain message, exit code 2.
file(WRITE ${_cli_tmp}/a_file "")
_cli_test(cli.out_is_a_file 2 stderr "--out .*a_file: exists and is not a directory" --
          ${_cli_bin} run ${_cli_worlds}/tiny_tank.sdf --out ${_cli_tmp}/a_file --quiet)
_cli_test(cli.until_negative 2 stderr "--until: must be a positive number, got -1" --
          ${_cli_bin} run ${_cli_worlds}/tiny_tank.sdf --until -1 --out ${_cli_tmp}/neg --quiet)
# --max-particles overrides the world's limit, both ways.
_cli_test(cli.max_particles_lowered 2 stderr
          "--max-particles: <max_particles>: the fluid blocks and shapes hold up to 2000 particles" --
          ${_cli_bin} info ${_cli_worlds}/tiny_tank.sdf --max-particles 1999)
_cli_test(cli.max_particles_raised 0 stdout "fluid particles +2000" --
          ${_cli_bin} info ${_cli_bad}/too_many_particles.sdf --max-particles 2000)

# _cli_script(NAME SCRIPT TIMEOUT): bash tests/SCRIPT HYDROLINK tests/worlds/tiny_tank.sdf.
function(_cli_script name script timeout)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${_cli_bin}
           ${_cli_worlds}/tiny_tank.sdf)
  set_tests_properties(${name} PROPERTIES LABELS unit TIMEOUT ${timeout}
                       ENVIRONMENT OMP_NUM_THREADS=1)
endfunction()

# `hydrolink render`: an MP4 and PNG files of a short run, and its bad requests (exit 2).
_cli_script(cli.render render.sh 120)
# `hydrolink view`: the replay page in headless Chromium, and paths outside the page (404).
_cli_script(cli.view view.sh 180)
# The same on a world with an elastic solid and no fluid: the solid drawn where it is (six
# frames, 0.1 s: the sanitizers' build takes two minutes for 0.2 s of the beam).
add_test(NAME cli.view_solid COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/view.sh ${_cli_bin}
         ${CMAKE_SOURCE_DIR}/worlds/cantilever.sdf)
set_tests_properties(cli.view_solid PROPERTIES LABELS unit TIMEOUT 180
                     ENVIRONMENT "OMP_NUM_THREADS=1;VIEW_UNTIL=0.1")
# `hydrolink run --view`: the live page in headless Chromium, two clients, a garbage frame, a
# client that never reads; the frames byte-identical to a run without viewer.
_cli_script(cli.live_view live_view.sh 300)
# SIGINT / SIGTERM: exit 130 / 143, summary and a checkpoint that --resume accepts.
_cli_script(cli.interrupt interrupt.sh 180)
# The command line's OpenMP wait setting, as summary.json reports it.
_cli_script(cli.openmp_wait openmp_wait.sh 120)

# A diverging run exits with 3 and says when, where and which check caught it: one world per
# check (tests/worlds/diverge*.sdf say how each blows up).
_cli_test(cli.diverge 3 stderr "diverged at t = [0-9]" "wall check" "particle [0-9]+"
          "static collision 'floor'" -- ${_cli_bin} run ${_cli_worlds}/diverge.sdf --out ${_cli_tmp}/diverge --quiet)
_cli_test(cli.diverge_speed 3 stderr "diverged at t = 0.2" "speed check" "particle [0-9]+" --
          ${_cli_bin} run ${_cli_worlds}/diverge_speed.sdf --out ${_cli_tmp}/diverge_speed --quiet)
_cli_test(cli.diverge_energy 3 stderr "diverged at t = [0-9]" "energy check" --
          ${_cli_bin} run ${_cli_worlds}/diverge_energy.sdf --out ${_cli_tmp}/diverge_energy --quiet)
_cli_test(cli.diverge_time_step 3 stderr "diverged at t = 0.6" "time step check" "200 steps" --
          ${_cli_bin} run ${_cli_worlds}/diverge_time_step.sdf --out ${_cli_tmp}/diverge_ts --quiet)
set_tests_properties(cli.diverge cli.diverge_speed cli.diverge_energy cli.diverge_time_step
                     PROPERTIES TIMEOUT 120)

# Same world, same output, whatever the number of threads.
add_test(NAME cli.determinism
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh ${_cli_bin} ${_cli_worlds}/tiny_tank.sdf 0.05)
set_tests_properties(cli.determinism PROPERTIES LABELS unit TIMEOUT 600)
add_test(NAME cli.determinism_moving_body
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh ${_cli_bin}
                 ${PROJECT_SOURCE_DIR}/worlds/floating_box.sdf 0.2)
set_tests_properties(cli.determinism_moving_body PROPERTIES LABELS unit TIMEOUT 600)
# The implicit viscosity solve (conjugate gradients, fixed-block reductions) over several blocks.
add_test(NAME cli.determinism_implicit_viscosity
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh ${_cli_bin}
                 ${_cli_worlds}/viscous_tank.sdf 0.02)
set_tests_properties(cli.determinism_implicit_viscosity PROPERTIES LABELS unit TIMEOUT 600)
# DFSPH's density solve by conjugate gradient (fixed-block reductions) with a moving body.
add_test(NAME cli.determinism_density_cg
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh ${_cli_bin}
                 ${_cli_worlds}/floating_box_cg.sdf 0.2)
set_tests_properties(cli.determinism_density_cg PROPERTIES LABELS unit TIMEOUT 600)
# Particles entering through an emitter (driven layers, growing arrays) into an implicit solve.
add_test(NAME cli.determinism_emitter
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh ${_cli_bin}
                 ${PROJECT_SOURCE_DIR}/worlds/honey_pour.sdf 0.15)
set_tests_properties(cli.determinism_emitter PROPERTIES LABELS unit TIMEOUT 600)
# A full disk stops a run with exit code 4 and no partial file.
add_test(NAME cli.full_disk
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/full_disk.sh ${_cli_bin} ${_cli_worlds}/tiny_tank.sdf)
set_tests_properties(cli.full_disk PROPERTIES LABELS unit TIMEOUT 180 SKIP_RETURN_CODE 77
                     ENVIRONMENT OMP_NUM_THREADS=1)
# SIGKILL during a run leaves only whole frames.
add_test(NAME cli.kill_mid_write
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_mid_write.sh ${_cli_bin}
                 ${PROJECT_SOURCE_DIR}/worlds/floating_box.sdf 5)
set_tests_properties(cli.kill_mid_write PROPERTIES LABELS unit TIMEOUT 120
                     ENVIRONMENT OMP_NUM_THREADS=1)
# Checkpoint and resume: byte-identical frames for the swimming robot (moving links, a
# controller), the checkpoint taken while the wave runs; bad checkpoints exit 2.
add_test(NAME cli.resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/resume.sh ${_cli_bin}
                 ${PROJECT_SOURCE_DIR}/worlds/amphibot_forward.sdf
                 ${PROJECT_SOURCE_DIR}/worlds/floating_box.sdf 0.4 0.25)
set_tests_properties(cli.resume PROPERTIES LABELS validation TIMEOUT 600
                     ENVIRONMENT OMP_NUM_THREADS=1)
# ... for an elastic solid in the fluid (its positions and velocities are in the checkpoint) ...
add_test(NAME cli.resume_solids
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/resume.sh ${_cli_bin}
                 ${PROJECT_SOURCE_DIR}/worlds/soft_cube.sdf ${_cli_worlds}/tiny_tank.sdf 0.2 0.1)
set_tests_properties(cli.resume_solids PROPERTIES LABELS unit TIMEOUT 300
                     ENVIRONMENT OMP_NUM_THREADS=1)
# ... for a solid a link carries (the link's state is the rigid engine's) ...
add_test(NAME cli.resume_carried_solid
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/resume.sh ${_cli_bin}
                 ${PROJECT_SOURCE_DIR}/worlds/amphibot_soft_fin.sdf ${_cli_worlds}/tiny_tank.sdf
                 0.1 0.05)
set_tests_properties(cli.resume_carried_solid PROPERTIES LABELS unit TIMEOUT 300
                     ENVIRONMENT OMP_NUM_THREADS=1)
# ... and for a solid touching a moving link (no contact state is kept between steps).
add_test(NAME cli.resume_solid_link_contact
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/resume.sh ${_cli_bin}
                 ${_cli_worlds}/lid_on_cube.sdf ${_cli_worlds}/tiny_tank.sdf 0.1 0.05)
set_tests_properties(cli.resume_solid_link_contact PROPERTIES LABELS unit TIMEOUT 300
                     ENVIRONMENT OMP_NUM_THREADS=1)
# ... and for the implicit viscosity solve, whose warm start is in the checkpoint.
add_test(NAME cli.resume_implicit_viscosity
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/resume.sh ${_cli_bin}
                 ${_cli_worlds}/viscous_tank.sdf ${_cli_worlds}/tiny_tank.sdf 0.04 0.02)
set_tests_properties(cli.resume_implicit_viscosity PROPERTIES LABELS unit TIMEOUT 600
                     ENVIRONMENT OMP_NUM_THREADS=1)

# These run the simulation with several threads. With OpenMP's default (spinning) wait policy,
# threads that wait at a barrier spin; when ctest -j runs other tests on the same cores, a run
# can then take 20 times longer. Passive waiting changes no result, only the time.
set_tests_properties(cli.diverge cli.determinism cli.determinism_moving_body
                     cli.determinism_implicit_viscosity cli.determinism_emitter
                     PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=passive)

# The parameter tables of docs/world-format.md are the declarations' (hydrolink parameters).
add_test(NAME cli.doc_parameters
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/doc_parameters.sh ${_cli_bin}
                 ${PROJECT_SOURCE_DIR}/docs/world-format.md)
set_tests_properties(cli.doc_parameters PROPERTIES LABELS unit)
