# Shared by install_consumer.cmake and pip_install.cmake.

# run(COMMAND...): runs a command; stops the test with its output when it fails. Sets `out`.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

# The environment of every check of an installed package: nothing of the build on the path, no
# user site-packages (where an old decel.pth may point at some build), no overrides.
set(clean_env ${CMAKE_COMMAND} -E env --unset=PYTHONPATH --unset=DECEL_BINARY
    --unset=DECEL_PYTHON PYTHONNOUSERSITE=1)

# check_installed_python(PREFIX SITE PYTHON [EXTRA_ENV...]): with the package installed in SITE
# (an absolute folder) and the command in PREFIX/bin, the package imports from SITE, finds
# PREFIX/bin/decel and runs drop.yaml to its closed form (check_python.py); the installed
# command runs the deck and its report starts PYTHON with PYTHONPATH = SITE, found by itself.
function(check_installed_python prefix site python)
  run(${clean_env} ${ARGN} ${python} ${SOURCE_DIR}/tests/install/check_python.py ${prefix})
  message(STATUS "${out}")
  set(probe ${WORK_DIR}/python_probe.sh)
  file(WRITE ${probe} "#!/bin/sh\nprintf '%s' \"$PYTHONPATH\" > '${WORK_DIR}/report_pythonpath.txt'\nexec '${python}' \"$@\"\n")
  file(CHMOD ${probe} PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
  run(${clean_env} ${prefix}/bin/decel run ${SOURCE_DIR}/tests/install/drop.yaml
      -o ${WORK_DIR}/run -q)
  run(${clean_env} DECEL_PYTHON=${probe} ${prefix}/bin/decel report ${WORK_DIR}/run)
  if(NOT EXISTS ${WORK_DIR}/run/report/index.html)
    message(FATAL_ERROR "the installed decel report wrote no ${WORK_DIR}/run/report/index.html")
  endif()
  file(READ ${WORK_DIR}/report_pythonpath.txt report_path)
  file(REAL_PATH ${site} want)
  file(REAL_PATH "${report_path}" got)
  if(NOT got STREQUAL want)
    message(FATAL_ERROR "the installed decel report used PYTHONPATH '${report_path}', not ${want}")
  endif()
endfunction()
