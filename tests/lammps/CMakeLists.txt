# Integration tests: drive build/lmp with the plugin, serially and under mpirun.
add_executable(lammps_tests
  lmp_runner.cpp
  test_plugin.cpp
  test_chute_base.cpp
  test_measurement.cpp
)
target_include_directories(lammps_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(lammps_tests PRIVATE
  CHUTECORR_LMP="${CMAKE_BINARY_DIR}/lmp"
  CHUTECORR_PLUGIN="${CMAKE_BINARY_DIR}/chuteplugin.so"
  CHUTECORR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CHUTECORR_MPIEXEC="${MPIEXEC_EXECUTABLE}"
  CHUTECORR_FITCORR="${CMAKE_BINARY_DIR}/fitcorr")
target_link_libraries(lammps_tests PRIVATE chutecorr_core GTest::gtest_main)
add_dependencies(lammps_tests chuteplugin fitcorr)
gtest_discover_tests(lammps_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
