cmake_minimum_required(VERSION 3.16)
project(chutecorr VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the core is linked into the plugin (a shared object)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
include(GNUInstallDirs)

option(CHUTECORR_BUILD_PLUGIN "Build the LAMMPS plugin (needs LAMMPS_SOURCE_DIR)" ON)
option(CHUTECORR_BUILD_TESTS "Build the tests" ON)
# AddressSanitizer for the core and the plugin (a build folder of its own, outside the default CI
# path): cmake -S . -B build-asan -DCHUTECORR_ASAN=ON ...; ctest -R Migration. The host lmp is not
# instrumented, so the LAMMPS tests preload the sanitizer's runtime into it.
option(CHUTECORR_ASAN "Build core and plugin with AddressSanitizer" OFF)
if(CHUTECORR_ASAN)
  add_compile_options(-fsanitize=address -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE CHUTECORR_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()

# Dependencies: Debian packages only (setup.sh installs them).
find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

configure_file(lammps-plugin/core/chutecorr_version.h.in
               ${CMAKE_BINARY_DIR}/generated/chutecorr_version.h @ONLY)

add_subdirectory(lammps-plugin/core)
if(CHUTECORR_BUILD_PLUGIN)
  add_subdirectory(lammps-plugin)
endif()
add_subdirectory(postproc)
add_subdirectory(bench)

if(CHUTECORR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
