find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(core_tests
  unit/test_packing.cpp
  unit/test_steady_state.cpp
  unit/test_layer.cpp
  unit/test_correlation.cpp
)
target_link_libraries(core_tests PRIVATE chutecorr_core GTest::gtest_main)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

if(CHUTECORR_BUILD_PLUGIN AND LAMMPS_EXECUTABLE)
  add_subdirectory(lammps)
endif()
