# Integration tests: drive build/lmp with the plugin, serially and under mpirun.
# CHUTECORR_FOREIGN_PLUGIN: a chuteplugin.so built for another LAMMPS version, whose load into this
# one must fail clearly (.ci/run passes the first suite's plugin to the second).
set(CHUTECORR_FOREIGN_PLUGIN "" CACHE FILEPATH "a chuteplugin.so of another LAMMPS version")
add_executable(lammps_tests
  lmp_runner.cpp
  test_plugin.cpp
  test_chute_base.cpp
  test_measurement.cpp
  test_input_script.cpp
  test_hostile.cpp
  test_restart_records.cpp
)
target_include_directories(lammps_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(lammps_tests PRIVATE
  CHUTECORR_LMP="${CMAKE_BINARY_DIR}/lmp"
  CHUTECORR_PLUGIN="${CMAKE_BINARY_DIR}/chuteplugin.so"
  CHUTECORR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CHUTECORR_MPIEXEC="${MPIEXEC_EXECUTABLE}"
  CHUTECORR_FITCORR="${CMAKE_BINARY_DIR}/fitcorr"
  CHUTECORR_DATA_CHUTE="${CMAKE_BINARY_DIR}/data.chute"
  CHUTECORR_SKEW_PLUGIN="${CMAKE_BINARY_DIR}/tests/chuteplugin_skew.so"
  CHUTECORR_FOREIGN_PLUGIN="${CHUTECORR_FOREIGN_PLUGIN}"
  CHUTECORR_ASAN_RUNTIME="${CHUTECORR_ASAN_RUNTIME}")
target_link_libraries(lammps_tests PRIVATE chutecorr_core GTest::gtest_main)
add_dependencies(lammps_tests chuteplugin chuteplugin_skew fitcorr)
gtest_discover_tests(lammps_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
