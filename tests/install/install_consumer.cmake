# ctest install_consumer: installs the build into a fresh prefix under the build folder, then
# configures, builds and runs tests/install (a program using find_package(decel) and
# decel::decel) against that prefix alone, and runs the installed command and Python package.
# Arguments: BUILD_DIR SOURCE_DIR WORK_DIR CONFIG CXX GENERATOR; PYTHON (the interpreter the
# package was built for, empty without the C++ module) and PYTHON_INSTALL_DIR.
cmake_minimum_required(VERSION 3.22)

include(${CMAKE_CURRENT_LIST_DIR}/common.cmake)

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

if(CONFIG)
  set(config_args --config ${CONFIG})
endif()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} ${config_args})

# What the prefix must hold.
foreach(f bin/decel include/decel/io/deck.h include/decel/core/diagnostics.h
          include/decel/sim/run.h lib/cmake/decel/decelConfig.cmake
          lib/cmake/decel/decelConfigVersion.cmake lib/cmake/decel/decelTargets.cmake)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "install: ${prefix}/${f} missing")
  endif()
endforeach()
foreach(layer core env aero dynamics decelerator events sim mc io)
  file(GLOB lib ${prefix}/lib*/libdecel_${layer}.a)
  if(NOT lib)
    message(FATAL_ERROR "install: libdecel_${layer}.a missing")
  endif()
endforeach()
# No executable or module, installed or in the build tree, may carry an empty RUNPATH entry
# (a leading, trailing or doubled ':'): the dynamic loader would then search the current
# directory for shared libraries.
find_program(readelf readelf)
if(readelf)
  file(GLOB_RECURSE installed ${prefix}/bin/* ${prefix}/lib/*.so)
  file(GLOB built ${BUILD_DIR}/decel ${BUILD_DIR}/decel-mc ${BUILD_DIR}/python/decel/*.so)
  set(elves ${installed} ${built})
  foreach(f ${elves})
    execute_process(COMMAND ${readelf} -d ${f} OUTPUT_VARIABLE dyn ERROR_QUIET)
    if(dyn MATCHES "R(UN)?PATH\\)[^[]*\\[([^]]*)\\]")
      set(path "${CMAKE_MATCH_2}")
      if(path MATCHES "^:" OR path MATCHES ":$" OR path MATCHES "::")
        message(FATAL_ERROR "${f}: RUNPATH '${path}' has an empty entry")
      endif()
    endif()
  endforeach()
endif()

# No path of the source or build tree may be left in the package files.
file(GLOB pkg_files ${prefix}/lib/cmake/decel/*.cmake)
foreach(f ${pkg_files})
  file(READ ${f} text)
  foreach(tree ${SOURCE_DIR} ${BUILD_DIR})
    string(FIND "${text}" "${tree}/" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "install: ${f} refers to ${tree}")
    endif()
  endforeach()
endforeach()

# The consumer, configured with only the prefix to find Decel in.
set(cbuild ${WORK_DIR}/consumer)
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install -B ${cbuild} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${cbuild} ${config_args})
set(exe ${cbuild}/consumer)
if(NOT EXISTS ${exe})
  set(exe ${cbuild}/${CONFIG}/consumer)  # a multi-configuration generator
endif()
run(${exe} ${SOURCE_DIR}/tests/install/drop.yaml)
message(STATUS "${out}")

# decel::cli is the installed command.
file(STRINGS ${cbuild}/decel_cli.txt cli)
if(NOT cli STREQUAL "${prefix}/bin/decel")
  message(FATAL_ERROR "decel::cli is ${cli}, not ${prefix}/bin/decel")
endif()
run(${cli} --version)

# The coupling API (docs/coupling.md): its headers and library, and examples/coupling (a host
# aircraft simulation) built against the prefix alone and run. Its physical result: the
# parachute pitches the aircraft out of the locked-in deep stall (alpha below the 16 deg stall
# within 10 s of the mortar firing, where alone it stays at its 40 deg trim), the load it
# returns matches the canopy's steady drag 1/2 rho V^2 CdS at the tail's airspeed to 10 %, and
# after the canopy is jettisoned the aircraft flies in attached flow.
foreach(f include/decel/decel.h include/decel/decel.hpp include/decel/coupling/coupling.h)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "install: ${prefix}/${f} missing")
  endif()
endforeach()
set(ebuild ${WORK_DIR}/coupling_example)
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/coupling -B ${ebuild} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${ebuild} ${config_args})
set(eexe ${ebuild}/deep_stall)
if(NOT EXISTS ${eexe})
  set(eexe ${ebuild}/${CONFIG}/deep_stall)
endif()
run(${eexe} ${SOURCE_DIR}/examples/coupling/spin_chute.yaml)
string(REGEX MATCH "RESULT recovery_time_s=([-0-9.]+) drag_ratio=([-0-9.]+) final_alpha_deg=([-0-9.]+) locked_alpha_deg=([-0-9.]+)"
       result "${out}")
if(NOT result)
  message(FATAL_ERROR "deep_stall printed no RESULT line:\n${out}")
endif()
set(rec ${CMAKE_MATCH_1})
set(ratio ${CMAKE_MATCH_2})
set(final ${CMAKE_MATCH_3})
set(locked ${CMAKE_MATCH_4})
message(STATUS "deep_stall: ${result}")
if(rec LESS 0 OR rec GREATER 10)
  message(FATAL_ERROR "deep_stall: no recovery below the stall within 10 s (${rec} s)\n${out}")
endif()
if(locked LESS 35)
  message(FATAL_ERROR "deep_stall: without the parachute the aircraft left its deep stall (${locked} deg)")
endif()
if(ratio LESS 0.9 OR ratio GREATER 1.1)
  message(FATAL_ERROR "deep_stall: load / (1/2 rho V^2 CdS) = ${ratio}, not within 10 % of 1\n${out}")
endif()
if(final LESS -5 OR final GREATER 16)
  message(FATAL_ERROR "deep_stall: final alpha ${final} deg is not attached flow\n${out}")
endif()

if(NOT PYTHON)
  message(STATUS "no Python module in this build: the installed package is not checked")
  return()
endif()
# The installed package (on PYTHONPATH, as for a prefix that is no venv) and command.
if(IS_ABSOLUTE "${PYTHON_INSTALL_DIR}")
  message(STATUS "the package is installed outside the prefix (${PYTHON_INSTALL_DIR}): not checked")
  return()
endif()
check_installed_python(${prefix} ${prefix}/${PYTHON_INSTALL_DIR} ${PYTHON}
                       PYTHONPATH=${prefix}/${PYTHON_INSTALL_DIR})
