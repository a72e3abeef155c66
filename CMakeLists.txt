cmake_minimum_required(VERSION 3.22)
project(decel VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)
# Build and install trees carry the same RUNPATH, the directories of the external shared
# libraries (the project's own libraries are static): nothing is rewritten at install, so
# CMake does not pad the build tree's RUNPATH with an empty entry (a trailing ':'), which
# would make the dynamic loader search the current directory for shared libraries.
set(CMAKE_BUILD_WITH_INSTALL_RPATH ON)
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

option(DECEL_BENCH "Build the benchmarks in bench/" OFF)
option(DECEL_TESTS "Build the tests" ON)
if(DEFINED ENV{DECEL_WERROR})
  set(DECEL_WERROR_DEFAULT $ENV{DECEL_WERROR})
else()
  set(DECEL_WERROR_DEFAULT OFF)
endif()
option(DECEL_WERROR "Treat warnings as errors" ${DECEL_WERROR_DEFAULT})

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 QUIET)

# A statically linked `decel` (start-up, below; bench/README.md "decel run start-up and the
# point-mass case"): decel_dep(VAR SHARED STATIC) sets VAR to a third-party dependency that is
# STATIC (a target or archive, or nothing) for the target being linked when that target has the
# property DECEL_STATIC_LINK, and SHARED for every other target and in an install.
function(decel_dep var shared static)
  set(${var} "$<BUILD_INTERFACE:$<IF:$<BOOL:$<TARGET_PROPERTY:DECEL_STATIC_LINK>>,${static},${shared}>>"
      "$<INSTALL_INTERFACE:${shared}>" PARENT_SCOPE)
endfunction()

add_library(decel_warnings INTERFACE)
target_compile_options(decel_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wunused -Woverloaded-virtual
  -Wconversion -Wno-sign-conversion -Wdouble-promotion -Wformat=2)
if(DECEL_WERROR)
  target_compile_options(decel_warnings INTERFACE -Werror)
endif()

# One static library per layer (docs/architecture: nothing lower includes anything higher).
# Each is also decel::<layer> (the name it has in an install's CMake package, docs/install.md).
function(decel_layer name)
  cmake_parse_arguments(L "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/decel/${name}/*.cc)
  set(inc $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(srcs)
    add_library(decel_${name} STATIC ${srcs})
    target_include_directories(decel_${name} PUBLIC ${inc})
    target_link_libraries(decel_${name} PUBLIC ${L_DEPS} PRIVATE $<BUILD_INTERFACE:decel_warnings>)
  else()
    add_library(decel_${name} INTERFACE)
    target_include_directories(decel_${name} INTERFACE ${inc})
    target_link_libraries(decel_${name} INTERFACE ${L_DEPS})
  endif()
  set_target_properties(decel_${name} PROPERTIES EXPORT_NAME ${name})
  add_library(decel::${name} ALIAS decel_${name})
endfunction()

# fmt header-only: nothing of it to load at start-up, and no archive needed for a static link.
decel_layer(core DEPS Eigen3::Eigen fmt::fmt-header-only)
decel_layer(env DEPS decel_core)
decel_layer(aero DEPS decel_env)
decel_layer(dynamics DEPS decel_aero)
decel_layer(decelerator DEPS decel_dynamics)
decel_layer(special DEPS decel_decelerator)
decel_layer(events DEPS decel_special)
decel_layer(sim DEPS decel_events)
find_package(SUNDIALS CONFIG QUIET COMPONENTS cvode nvecserial sunlinsoldense sunmatrixdense)
if(SUNDIALS_FOUND AND TARGET SUNDIALS::cvode)
  set(decel_sundials)
  foreach(c cvode nvecserial sunlinsoldense sunmatrixdense)
    if(TARGET SUNDIALS::${c}_static)
      # The archive alone: Debian's sunlinsoldense_static target links sunmatrixdense_shared.
      decel_dep(dep SUNDIALS::${c} $<TARGET_FILE:SUNDIALS::${c}_static>)
    else()
      set(dep SUNDIALS::${c})
      set(DECEL_STATIC_CLI_MISSING "SUNDIALS::${c}_static")
    endif()
    list(APPEND decel_sundials ${dep})
  endforeach()
  target_link_libraries(decel_sim PUBLIC ${decel_sundials})
  target_compile_definitions(decel_sim PRIVATE DECEL_HAVE_SUNDIALS=1)
  message(STATUS "decel: SUNDIALS CVODE found: integrator method bdf available")
endif()
decel_layer(mc DEPS decel_sim)
# The design-study optimiser (mc/optimizer.cc, docs/studies.md): NLopt (libnlopt-cxx-dev).
find_package(NLopt REQUIRED CONFIG)
# The static `decel` does not run studies (they run in decel-mc): no NLopt there.
decel_dep(decel_nlopt NLopt::nlopt "")
target_link_libraries(decel_mc PRIVATE ${decel_nlopt})
find_library(DECEL_YAML_CPP_ARCHIVE libyaml-cpp.a)
if(DECEL_YAML_CPP_ARCHIVE)
  decel_dep(decel_yaml yaml-cpp ${DECEL_YAML_CPP_ARCHIVE})
else()
  set(decel_yaml yaml-cpp)
  set(DECEL_STATIC_CLI_MISSING libyaml-cpp.a)
endif()
decel_layer(io DEPS decel_mc ${decel_yaml} nlohmann_json::nlohmann_json)
target_compile_definitions(decel_io PRIVATE DECEL_VERSION_STRING="${PROJECT_VERSION}")
# Decel inside another simulation (docs/coupling.md): the C++ coupling layer above io, and the C
# API over it (decel/decel.h, the header-only C++ wrapper decel/decel.hpp), decel::decel_c.
decel_layer(coupling DEPS decel_io)
add_library(decel_c STATIC ${CMAKE_SOURCE_DIR}/bindings/c/decel_c.cc)
target_include_directories(decel_c PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/bindings/c/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(decel_c PUBLIC decel_coupling PRIVATE $<BUILD_INTERFACE:decel_warnings>)
target_compile_definitions(decel_c PRIVATE DECEL_VERSION_STRING="${PROJECT_VERSION}")
set_target_properties(decel_c PROPERTIES EXPORT_NAME decel_c)
add_library(decel::decel_c ALIAS decel_c)

# Optional: per-case campaign histories in HDF5 (C API) and campaigns across MPI ranks
# (docs/monte_carlo.md). Each is on when its library is found.
include(CheckLanguage)
check_language(C)
if(CMAKE_C_COMPILER)
  enable_language(C)  # FindHDF5 test-compiles a C program
  find_package(HDF5 QUIET COMPONENTS C)
endif()
option(DECEL_HDF5 "Campaign histories in HDF5 (libhdf5-dev)" ${HDF5_FOUND})
if(DECEL_HDF5)
  find_package(HDF5 REQUIRED COMPONENTS C)
  # FindHDF5's imported target (include folders, definitions, libraries): an install's
  # package finds it again (cmake/decelConfig.cmake.in) instead of recording this machine's paths.
  # Not in the static `decel`, whose campaign histories are compiled without HDF5 (below).
  decel_dep(decel_hdf5 HDF5::HDF5 "")
  target_link_libraries(decel_io PUBLIC ${decel_hdf5})
  target_compile_definitions(decel_io PUBLIC DECEL_HAVE_HDF5=1)
endif()
find_package(MPI QUIET COMPONENTS CXX)
option(DECEL_MPI "decel mc across MPI ranks (OpenMPI)" ${MPI_CXX_FOUND})

add_executable(decel apps/decel/main.cc apps/decel/mc_command.cc apps/decel/study_command.cc)
target_link_libraries(decel PRIVATE decel_io decel_warnings)
if(CLI11_FOUND)
  target_link_libraries(decel PRIVATE CLI11::CLI11)
endif()
target_compile_definitions(decel PRIVATE DECEL_VERSION="${PROJECT_VERSION}")
if(DECEL_MPI)
  # MPI goes into decel-mc (below: start-up), not into decel.
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

# Everything a program that uses the engine needs: decel::decel (the top layer and, through it,
# every lower one and the third-party libraries).
add_library(decel_all INTERFACE)
target_link_libraries(decel_all INTERFACE decel_io decel_c)
set_target_properties(decel_all PROPERTIES EXPORT_NAME decel)
add_library(decel::decel ALIAS decel_all)
set_target_properties(decel PROPERTIES EXPORT_NAME cli)

# cmake --install: the command, the layer libraries, the public headers (decel/<layer>/*.h)
# and the CMake package (find_package(decel CONFIG) → decel::decel, decel::cli). docs/install.md.
set(DECEL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/decel)
set(decel_layers core env aero dynamics decelerator special events sim mc io coupling)
list(TRANSFORM decel_layers PREPEND decel_ OUTPUT_VARIABLE decel_layer_targets)
install(TARGETS decel ${decel_layer_targets} decel_c decel_all EXPORT decelTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/src/decel DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_SOURCE_DIR}/bindings/c/include/decel/decel.h
  ${CMAKE_SOURCE_DIR}/bindings/c/include/decel/decel.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/decel)
install(EXPORT decelTargets NAMESPACE decel:: DESTINATION ${DECEL_CMAKE_DIR})
include(CMakePackageConfigHelpers)
set(DECEL_WITH_SUNDIALS OFF)
if(TARGET SUNDIALS::cvode)
  set(DECEL_WITH_SUNDIALS ON)
endif()
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/decelConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/decelConfig.cmake INSTALL_DESTINATION ${DECEL_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_BINDIR)
# 0.x: a minor version may change the API.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/decelConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/decelConfig.cmake
  ${CMAKE_BINARY_DIR}/cmake/decelConfigVersion.cmake DESTINATION ${DECEL_CMAKE_DIR})

if(DECEL_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test_tmp)
  # One test executable per layer folder of tests/, plus verification/.
  file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/tests/*)
  foreach(dir ${test_dirs} ${CMAKE_SOURCE_DIR}/verification)
    if(IS_DIRECTORY ${dir})
      get_filename_component(layer ${dir} NAME)
      file(GLOB_RECURSE tsrcs CONFIGURE_DEPENDS ${dir}/*_test.cc)
      if(tsrcs)
        add_executable(test_${layer} ${tsrcs})
        target_link_libraries(test_${layer} PRIVATE decel_io GTest::gtest_main decel_warnings)
        target_include_directories(test_${layer} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
        target_compile_definitions(test_${layer} PRIVATE
          DECEL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
          DECEL_NESC_DATA_DIR="${CMAKE_SOURCE_DIR}/verification/nesc/data"
          DECEL_BINARY="$<TARGET_FILE:decel>")
        add_dependencies(test_${layer} decel)
        # Each build folder's tests write under their own temporary folder (gtest's
        # TempDir() reads TEST_TMPDIR), so checkouts testing side by side do not collide.
        gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60
          WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
          PROPERTIES ENVIRONMENT "TEST_TMPDIR=${CMAKE_BINARY_DIR}/test_tmp/")
      endif()
    endif()
  endforeach()
endif()

# The coupling API (docs/coupling.md): its tests link it; the C API from a program compiled as C.
if(DECEL_TESTS AND TARGET test_coupling)
  target_link_libraries(test_coupling PRIVATE decel_c)
  if(CMAKE_C_COMPILER)
    add_executable(test_coupling_c tests/coupling/c_api_test.c)
    set_target_properties(test_coupling_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
      LINKER_LANGUAGE CXX)
    target_compile_options(test_coupling_c PRIVATE -Wall -Wextra -Wpedantic
      $<$<BOOL:${DECEL_WERROR}>:-Werror>)
    target_link_libraries(test_coupling_c PRIVATE decel_c)
    add_test(NAME coupling_c_api COMMAND test_coupling_c)
  endif()
endif()

# decel mc on 2 MPI ranks against one process (tests/mc/mpi_ranks.cmake).
if(DECEL_TESTS AND DECEL_MPI)
  add_test(NAME mc_mpi_two_ranks COMMAND ${CMAKE_COMMAND} -DDECEL=$<TARGET_FILE:decel>
    -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DDECK=${CMAKE_SOURCE_DIR}/tests/mc/trivial_mc.yaml
    -DOUT=${CMAKE_BINARY_DIR}/mc_mpi_test -DHDF5=${DECEL_HDF5}
    -P ${CMAKE_SOURCE_DIR}/tests/mc/mpi_ranks.cmake)
endif()

if(DECEL_BENCH)
  add_subdirectory(bench)
endif()

# The Python package (pybind11), when its folder and pybind11 are present.
if(EXISTS ${CMAKE_SOURCE_DIR}/bindings/python/CMakeLists.txt)
  add_subdirectory(bindings/python)
endif()

# Start-up of `decel` (bench/README.md "Simple descent"): MPI and HDF5 bring about 40 shared
# libraries (OpenMPI, hwloc, libevent; curl, TLS, Kerberos, LDAP through libhdf5) whose loading
# and relocation cost ≈ 15 ms a process. Only the campaign commands use them, so with either
# library they are built into `decel-mc` (the same sources and definitions as `decel`, plus MPI),
# and `decel` is linked without them (its campaign histories compiled without HDF5, libhdf5
# dropped by --as-needed) and re-executes `decel-mc` beside it for mc, merge and replay, and for
# study (NLopt, main.cc: DECEL_CLI_LEAN).
if(DECEL_MPI OR DECEL_HDF5)
  get_target_property(decel_cli_sources decel SOURCES)
  get_target_property(decel_cli_definitions decel COMPILE_DEFINITIONS)
  add_executable(decel_mc_cli ${decel_cli_sources})
  set_target_properties(decel_mc_cli PROPERTIES OUTPUT_NAME decel-mc)
  target_compile_definitions(decel_mc_cli PRIVATE ${decel_cli_definitions})
  target_link_libraries(decel_mc_cli PRIVATE decel_io decel_warnings)
  if(CLI11_FOUND)
    target_link_libraries(decel_mc_cli PRIVATE CLI11::CLI11)
  endif()
  if(DECEL_MPI)
    target_link_libraries(decel_mc_cli PRIVATE MPI::MPI_CXX)
    target_compile_definitions(decel_mc_cli PRIVATE DECEL_HAVE_MPI=1)
  endif()
  target_sources(decel PRIVATE src/decel/io/campaign_histories.cc)
  target_compile_definitions(decel PRIVATE DECEL_CLI_LEAN=1 DECEL_MC_EXECUTABLE="decel-mc")
  target_link_options(decel PRIVATE LINKER:--as-needed)
  add_dependencies(decel decel_mc_cli)
  install(TARGETS decel_mc_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# With the campaign commands and the study in decel-mc, `decel` needs only libraries that
# Debian also ships as archives (libstdc++, glibc, yaml-cpp, SUNDIALS; fmt is header-only), so
# it is linked statically: no dynamic loader, no shared library to map, relocate and bind, about
# half the start-up of the dynamically linked command (bench/README.md "decel run start-up and the
# point-mass case"). A static PIE: its unwinder finds frames through PT_GNU_EH_FRAME's sorted
# table, where a non-PIE static program registers its .eh_frame and sorts every FDE at the first
# exception thrown (≈ 2 ms here; `decel --version` throws one). Off under sanitizers (they need
# the shared runtime) or when an archive is missing; -DDECEL_STATIC_CLI=OFF links it as before.
set(decel_static_default OFF)
if((DECEL_MPI OR DECEL_HDF5) AND NOT DECEL_STATIC_CLI_MISSING AND
   NOT "${CMAKE_CXX_FLAGS} ${CMAKE_EXE_LINKER_FLAGS}" MATCHES "-fsanitize")
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_LINK_OPTIONS -static-pie)
  check_cxx_source_compiles("#include <iostream>\nint main() { std::cout << 1; }"
                            DECEL_STATIC_PIE_LINK_WORKS)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  set(decel_static_default ${DECEL_STATIC_PIE_LINK_WORKS})
endif()
option(DECEL_STATIC_CLI "Link the decel command statically (needs decel-mc: MPI or HDF5)"
       ${decel_static_default})
if(DECEL_STATIC_CLI)
  if(NOT (DECEL_MPI OR DECEL_HDF5) OR DECEL_STATIC_CLI_MISSING)
    message(FATAL_ERROR "DECEL_STATIC_CLI needs decel-mc (MPI or HDF5) and the archives "
                        "(missing: ${DECEL_STATIC_CLI_MISSING})")
  endif()
  set_target_properties(decel PROPERTIES DECEL_STATIC_LINK ON)
  target_link_options(decel PRIVATE -static-pie)
  message(STATUS "decel: the decel command is linked statically")
endif()

# Install into a prefix under the build folder, build a program against it with
# find_package(decel), run it, and use the installed command and Python package
# (tests/install/install_consumer.cmake).
if(DECEL_TESTS)
  add_test(NAME install_consumer COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_BINARY_DIR}/install_test -DCONFIG=$<CONFIG>
    -DCXX=${CMAKE_CXX_COMPILER} -DGENERATOR=${CMAKE_GENERATOR}
    -DPYTHON=${DECEL_TEST_PYTHON} -DPYTHON_INSTALL_DIR=${DECEL_PYTHON_INSTALL_DIR}
    -P ${CMAKE_SOURCE_DIR}/tests/install/install_consumer.cmake)
  set_tests_properties(install_consumer PROPERTIES TIMEOUT 600)
endif()
