# The LAMMPS-free numerical core: one implementation of each equation, linked by the plugin and
# by fitcorr, unit-tested without LAMMPS. What only fitcorr uses (the analysis, the fits, the
# blocking analysis) is in postproc/.
add_library(chutecorr_core STATIC
  overlap_grid.cpp
  packing.cpp
  base_file.cpp
  steady_state.cpp
  stationarity.cpp
  keyword_args.cpp
  number_word.cpp
  restart_record.cpp
  layer.cpp
  correlation.cpp
  correlation_kernels.cpp
  correlation_fft.cpp
  block.cpp
  hdf5_io.cpp
  runfile.cpp
  runfile_writer.cpp
  memory_budget.cpp
  run_description.cpp
  profile.cpp
  breathing.cpp
)
target_include_directories(chutecorr_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(chutecorr_core PUBLIC PkgConfig::FFTW3 ${HDF5_C_LIBRARIES})
target_include_directories(chutecorr_core PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_compile_options(chutecorr_core PRIVATE -Wall -Wextra)

# The deposition loop of the fft kernel vectorises with the machine's full vector width. The core
# is always built on the machine that runs it (setup.sh), so this is safe by default.
option(CHUTECORR_NATIVE "Compile the numerical core for this machine's CPU (-march=native)" ON)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native CHUTECORR_HAS_MARCH_NATIVE)
if(CHUTECORR_NATIVE AND CHUTECORR_HAS_MARCH_NATIVE)
  target_compile_options(chutecorr_core PRIVATE -march=native)
endif()

