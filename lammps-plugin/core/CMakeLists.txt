# The LAMMPS-free numerical core: one implementation of each equation, linked by the plugin and
# by fitcorr, unit-tested without LAMMPS.
add_library(chutecorr_core STATIC
  overlap_grid.cpp
  packing.cpp
  steady_state.cpp
  layer.cpp
  correlation.cpp
  correlation_kernels.cpp
  runfile.cpp
  profile.cpp
  fit.cpp
  analysis.cpp
)
target_include_directories(chutecorr_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(chutecorr_core PUBLIC Eigen3::Eigen PkgConfig::FFTW3 ${HDF5_C_LIBRARIES})
target_include_directories(chutecorr_core PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_compile_options(chutecorr_core PRIVATE -Wall -Wextra)
