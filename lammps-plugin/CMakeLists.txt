# chuteplugin.so: the LAMMPS styles, thin adapters over the core.
#
# LAMMPS_SOURCE_DIR  the LAMMPS tree (holding src/ and cmake/), e.g. from `apt-get source lammps`
# LAMMPS_BUILD_DIR   the CMake build folder of the lmp that will load the plugin; its CMakeCache
#                    gives the settings the plugin must share with it (integer sizes, exceptions,
#                    MPI). Without it, LAMMPS_SIZES / LAMMPS_EXCEPTIONS / LAMMPS_MPI must be set.
# LAMMPS_EXECUTABLE  that lmp; build/lmp will point at it.
set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree (folder with src/ and cmake/)")
set(LAMMPS_BUILD_DIR "" CACHE PATH "CMake build folder of the host LAMMPS")
set(LAMMPS_EXECUTABLE "" CACHE FILEPATH "The lmp executable that loads the plugin")

if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/src/lammps.h")
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR='${LAMMPS_SOURCE_DIR}' is not a LAMMPS source tree "
    "(no src/lammps.h). Run ./setup.sh, or pass -DLAMMPS_SOURCE_DIR=/path/to/lammps, or "
    "-DCHUTECORR_BUILD_PLUGIN=OFF.")
endif()
set(lammps_src ${LAMMPS_SOURCE_DIR}/src)

# Settings that must match the host lmp, read from its build cache when there is one.
function(lammps_cache_value var out default)
  set(value "${default}")
  if(EXISTS "${LAMMPS_BUILD_DIR}/CMakeCache.txt")
    file(STRINGS "${LAMMPS_BUILD_DIR}/CMakeCache.txt" line REGEX "^${var}:[A-Z]+=")
    if(line)
      string(REGEX REPLACE "^${var}:[A-Z]+=" "" value "${line}")
    endif()
  endif()
  set(${out} "${value}" PARENT_SCOPE)
endfunction()
lammps_cache_value(LAMMPS_SIZES host_sizes smallbig)
lammps_cache_value(LAMMPS_EXCEPTIONS host_exceptions off)
lammps_cache_value(BUILD_MPI host_mpi on)
set(LAMMPS_SIZES "${host_sizes}" CACHE STRING "integer sizes of the host LAMMPS")
set(LAMMPS_EXCEPTIONS "${host_exceptions}" CACHE BOOL "host LAMMPS built with LAMMPS_EXCEPTIONS")
set(LAMMPS_MPI "${host_mpi}" CACHE BOOL "host LAMMPS built with MPI")

# YYYYMMDD of the host version, for #if guards around API changes (LAMMPS has no such macro).
file(STRINGS "${lammps_src}/version.h" version_line REGEX "define LAMMPS_VERSION ")
string(REGEX MATCH "\"([0-9]+) ([A-Za-z]+) ([0-9]+)\"" _ "${version_line}")
set(lmp_day ${CMAKE_MATCH_1})
set(lmp_year ${CMAKE_MATCH_3})
set(months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
list(FIND months "${CMAKE_MATCH_2}" lmp_month)
math(EXPR lmp_month "${lmp_month} + 1")
math(EXPR LAMMPS_VERSION_NUMBER "${lmp_year} * 10000 + ${lmp_month} * 100 + ${lmp_day}")
message(STATUS "chutecorr: LAMMPS ${LAMMPS_VERSION_NUMBER} from ${LAMMPS_SOURCE_DIR}, sizes "
  "${LAMMPS_SIZES}, exceptions ${LAMMPS_EXCEPTIONS}, MPI ${LAMMPS_MPI}")

# The styles, compiled once; chuteplugin.cpp (the registration and its version check) per module.
add_library(chuteplugin_styles OBJECT
  contact_law.cpp
  fix_chute_base.cpp
  fix_chute_base_parse.cpp
  fix_chute_base_scene.cpp
  fix_chute_base_monitor.cpp
  fix_chute_history.cpp
  compute_chute_layer.cpp
  compute_chute_corr.cpp
  fix_chute_h5.cpp
  command_chute_numbers.cpp
  command_chute_choice.cpp
)
string(TOUPPER "${LAMMPS_SIZES}" sizes_upper)
function(chutecorr_lammps_settings target)
  target_compile_definitions(${target} PRIVATE LAMMPS_${sizes_upper})
  if(LAMMPS_EXCEPTIONS)
    target_compile_definitions(${target} PRIVATE LAMMPS_EXCEPTIONS)
  endif()
  target_include_directories(${target} PRIVATE ${lammps_src} ${CMAKE_CURRENT_SOURCE_DIR})
  if(LAMMPS_MPI)
    target_link_libraries(${target} PRIVATE MPI::MPI_CXX)
  else()
    target_include_directories(${target} PRIVATE ${lammps_src}/STUBS)
  endif()
  target_link_libraries(${target} PRIVATE chutecorr_core)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
endfunction()
chutecorr_lammps_settings(chuteplugin_styles)
target_compile_definitions(chuteplugin_styles PRIVATE
  CHUTECORR_LAMMPS_VERSION_NUMBER=${LAMMPS_VERSION_NUMBER})

add_library(chuteplugin MODULE chuteplugin.cpp $<TARGET_OBJECTS:chuteplugin_styles>)
chutecorr_lammps_settings(chuteplugin)
target_compile_definitions(chuteplugin PRIVATE
  CHUTECORR_LAMMPS_VERSION_NUMBER=${LAMMPS_VERSION_NUMBER})
# For the tests: the same plugin claiming to be built for another LAMMPS (its load must refuse).
if(CHUTECORR_BUILD_TESTS)
  add_library(chuteplugin_skew MODULE chuteplugin.cpp $<TARGET_OBJECTS:chuteplugin_styles>)
  chutecorr_lammps_settings(chuteplugin_skew)
  target_compile_definitions(chuteplugin_skew PRIVATE CHUTECORR_LAMMPS_VERSION_NUMBER=19990101)
  set_target_properties(chuteplugin_skew PROPERTIES PREFIX "" SUFFIX ".so"
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
endif()
# Symbols of LAMMPS itself are resolved from the host lmp when the plugin is loaded.
set_target_properties(chuteplugin PROPERTIES PREFIX "" SUFFIX ".so"
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS chuteplugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/chutecorr)

# build/lmp: the LAMMPS this plugin was built for.
if(LAMMPS_EXECUTABLE)
  if(NOT EXISTS "${LAMMPS_EXECUTABLE}")
    message(FATAL_ERROR "LAMMPS_EXECUTABLE='${LAMMPS_EXECUTABLE}' does not exist")
  endif()
  file(CREATE_LINK "${LAMMPS_EXECUTABLE}" ${CMAKE_BINARY_DIR}/lmp SYMBOLIC)
endif()

# The authors' base: LAMMPS's own benchmark data file bench/data.chute (from the paper's group),
# copied next to lmp so that inputs and tests can name it as build/data.chute (fix chute/base
# bfile). Every LAMMPS source tree ships it.
if(EXISTS "${LAMMPS_SOURCE_DIR}/bench/data.chute")
  configure_file("${LAMMPS_SOURCE_DIR}/bench/data.chute" "${CMAKE_BINARY_DIR}/data.chute" COPYONLY)
else()
  message(WARNING "chutecorr: ${LAMMPS_SOURCE_DIR} has no bench/data.chute; build/data.chute "
    "(the authors' base) will be missing")
endif()
