# ctest python_pip_install: `pip install --no-build-isolation --no-index .` of the source tree
# into a fresh venv (with Debian's site-packages for numpy, matplotlib, setuptools and wheel)
# under the build folder, reusing this build (DECEL_BUILD_DIR); then the venv's package and
# `decel` command must work on their own (common.cmake). Nothing is downloaded (--no-index) and
# nothing is written outside WORK_DIR and the venv (--no-cache-dir).
# Arguments: BUILD_DIR SOURCE_DIR WORK_DIR PYTHON.
cmake_minimum_required(VERSION 3.22)
include(${CMAKE_CURRENT_LIST_DIR}/common.cmake)

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(venv ${WORK_DIR}/venv)
run(${clean_env} ${PYTHON} -m venv --system-site-packages ${venv})
run(${clean_env} DECEL_BUILD_DIR=${BUILD_DIR} DECEL_PIP_BUILD_BASE=${WORK_DIR}/stage
    ${venv}/bin/python -m pip install --no-build-isolation --no-index --no-cache-dir
    --disable-pip-version-check ${SOURCE_DIR})
# (No ';' in an argument of run(): CMake would split it.)
run(${venv}/bin/python -c "print(__import__('sysconfig').get_path('platlib'), end='')")
set(site ${out})
check_installed_python(${venv} ${site} ${venv}/bin/python)
